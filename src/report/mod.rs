//! The records the verbs return and the command line prints as JSON (the contract's fields of
//! DESIGN §5): one module per verb whose answer is composed from several results (the scene,
//! the report, the options). Results that are one library value serialize themselves: maps and
//! atlases (`region::map`), plans' moves and stops, regions' segments and certificates, samples
//! and best grasps. The command line's text rendering of each is its own (in
//! the `polygrasp` binary), so that this crate holds the data and its field names only.

mod check;
mod forces;
mod plan;
mod regions;
mod slide;

pub use check::*;
pub use forces::*;
pub use plan::*;
pub use regions::*;
pub use slide::*;

/// Which closure test decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The exact positive-spanning test on the primitive wrenches (DESIGN §3).
    #[default]
    Hull,
    /// The paper's test: rank 3 and an internal force meeting eq. (2), from Appendix A.
    Paper,
}

impl Method {
    /// `"hull"` or `"paper"`.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Hull => "hull",
            Method::Paper => "paper",
        }
    }
}
