//! The integration tests of `polygrasp-synthesis`, one binary: each module is one concern (a file of
//! tests, named as before), the helpers in modules of their own. One binary links the tree once,
//! where a binary per file linked it once per file.

/// The rational reference of exactness (the verdict is what these tests use of it).
#[allow(dead_code)]
#[path = "../../../closure/tests/it/support/rational.rs"]
mod rational;
#[path = "../../../closure/tests/it/support/mod.rs"]
mod support;

mod best;
mod region_search;
mod regions;
mod regions_fingers;
mod sample;
mod tolerance;
