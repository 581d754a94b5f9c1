//! The integration tests of `polygrasp-closure`, one binary: each module is one concern (a file of
//! tests, named as before), the helpers in modules of their own. One binary links the tree once,
//! where a binary per file linked it once per file.

/// The rational reference of exactness (its own file: the region crate includes `support`).
#[path = "support/rational.rs"]
mod rational;
mod support;

mod agreement;
mod boundary;
mod closure;
mod degeneracy;
mod exactness;
mod forces;
mod metrics;
mod parallel;
mod task;
