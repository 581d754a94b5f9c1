use polygrasp_closure::ClosureError;
use thiserror::Error;

/// What can be wrong with a sweep.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum RegionError {
    /// A finger number outside the grasp.
    #[error("finger {finger} does not exist: the grasp has fingers 1 to {count}")]
    FingerOutOfRange {
        /// The finger asked for, from 1.
        finger: usize,
        /// How many fingers the grasp has.
        count: usize,
    },
    /// An edge or parameter is invalid.
    #[error(transparent)]
    Geometry(#[from] polygrasp_geometry::GeometryError),
    /// The grasp or a moved contact is invalid.
    #[error(transparent)]
    Closure(#[from] ClosureError),
}
