//! The integration tests of `polygrasp`, one binary: each module is one concern (a file of
//! tests, named as before), the helpers in modules of their own. One binary links the tree once,
//! where a binary per file linked it once per file.

/// The rational reference of closure on the input, shared with the closure crate's tests.
#[path = "../../crates/closure/tests/it/support/rational.rs"]
#[allow(dead_code, reason = "the epsilon reference is the closure crate's")]
mod rational;
mod util;

mod arrays;
mod catalogue;
mod cli;
mod critical;
mod figures;
mod golden;
mod hostile;
mod import;
mod layout;
mod numbering;
mod readme;
mod reference;
mod slide_reference;
mod synthesis_cli;
