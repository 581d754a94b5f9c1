use polygrasp_geometry::GeometryError;
use thiserror::Error;

/// What can be wrong with a grasp.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ClosureError {
    /// A contact's edge or parameter is invalid on this polygon.
    #[error("contact {index}: {source}")]
    Contact {
        /// The contact, counted from 0 in the order given.
        index: usize,
        /// What is wrong with its place.
        source: GeometryError,
    },
    /// A frictional contact's coefficient is outside `MU_MIN..=MU_MAX` or not finite.
    #[error("contact {index}: mu {}", crate::model::check_mu(*mu).err().unwrap_or_default())]
    InvalidMu {
        /// The contact, counted from 0.
        index: usize,
        /// The coefficient given.
        mu: f64,
    },
    /// The center about which moments are taken is not finite.
    #[error("the center has a coordinate that is not a finite number")]
    NonFiniteCenter,
    /// The L-inf epsilon enumerates every sum of one primitive force per contact; more contacts
    /// than this make that enumeration too large.
    #[error("the L-inf epsilon supports at most {max} contacts, the grasp has {found}")]
    TooManyContactsForLinf {
        /// The limit.
        max: usize,
        /// The number of contacts.
        found: usize,
    },
    /// A task set that cannot be used.
    #[error("{message}")]
    Task {
        /// What is wrong with it.
        message: String,
    },
}
