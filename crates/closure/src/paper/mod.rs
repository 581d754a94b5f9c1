//! The paper's mathematics: its contact matrix (eq. 3), the null spaces of Appendix A, and a
//! closure test built on them that shares no decision code with [`crate::hull`], so that the two
//! check each other.

pub mod appendix;
pub mod cone;
mod decide;
pub mod forms;

pub use decide::{
    paper_check, paper_verdict, paper_verdict_in_floats, Inequality, PaperReport, PAPER_TOL,
};
