//! The integration tests of `polygrasp-closure`, one binary: each module is one concern (a file of
//! tests, named as before), the helpers in modules of their own. One binary links the tree once,
//! where a binary per file linked it once per file.

mod support;

mod agreement;
mod boundary;
mod closure;
mod degeneracy;
mod forces;
mod metrics;
mod task;
