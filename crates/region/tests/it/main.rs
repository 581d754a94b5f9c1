//! The integration tests of `polygrasp-region`, one binary: each module is one concern (a file of
//! tests, named as before), the helpers in modules of their own. One binary links the tree once,
//! where a binary per file linked it once per file.

mod paper41;
mod recheck;
#[path = "../../../closure/tests/it/support/mod.rs"]
mod support;

mod atlas;
mod certify;
mod gaiting;
mod map_fingers;
mod plan;
mod plan_reach;
mod reach;
mod segments;
mod slide;
mod slide_fingers;
mod terms;
