use polygrasp_closure::ClosureError;
use thiserror::Error;

/// What can be wrong with a sweep.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum RegionError {
    /// A stop was requested ([`crate::interrupt`]) while the work ran.
    #[error("stopped at a request (an interrupt) before the work was done")]
    Stopped,
    /// A finger radius that is negative, not finite, or larger than the object.
    #[error("{message}")]
    Radius {
        /// What is wrong with it.
        message: String,
    },
    /// Work too large to do, refused before it starts.
    #[error("{message}")]
    TooLarge {
        /// What, the estimate, and the flag that bounds it.
        message: String,
    },
    /// An edge margin that is negative, not finite, or leaves no place on any edge.
    #[error("{message}")]
    Margin {
        /// What is wrong with it.
        message: String,
    },
    /// A contact spacing that is negative or not finite.
    #[error("must be a finite number >= 0, got {}", polygrasp_geometry::Short(*.value))]
    Spacing {
        /// The value.
        value: f64,
    },
    /// A finger number outside the grasp.
    #[error("finger {} does not exist: the grasp has fingers 1 to {count}", finger + 1)]
    FingerOutOfRange {
        /// The finger asked for (an index, from 0; messages count from 1).
        finger: usize,
        /// How many fingers the grasp has.
        count: usize,
    },
    /// A resolution of 0 or beyond the limit.
    #[error("{what}: must be from 1 to {max}, got {value}")]
    Resolution {
        /// The flag or option.
        what: &'static str,
        /// The value given.
        value: usize,
        /// The limit.
        max: usize,
    },
    /// A map's two fingers are one finger.
    #[error("the two mapped fingers must be different, got finger {} twice", finger + 1)]
    SameFinger {
        /// The finger (an index, from 0; messages count from 1).
        finger: usize,
    },
    /// A map of a grasp with fewer than two fingers.
    #[error("contacts: a map needs a grasp of at least two contacts, the scene has {found}")]
    TooFewContacts {
        /// How many there are.
        found: usize,
    },
    /// A goal place is invalid.
    #[error("goal of finger {}: {source}", finger + 1)]
    Goal {
        /// The finger (an index, from 0; messages count from 1).
        finger: usize,
        /// What is wrong.
        source: polygrasp_geometry::GeometryError,
    },
    /// A plan's start or goal that disc fingers cannot reach.
    #[error("{which}: {why}")]
    Unreachable {
        /// `start` or `goal`.
        which: &'static str,
        /// Which fingers, and why.
        why: String,
    },
    /// Two fingers of a plan's start or goal at one place (fingers are points that never
    /// coincide).
    #[error("{which}: fingers {a} and {b} are at the same place (edge {edge}, s {s})")]
    SharedPlace {
        /// `start` or `goal`.
        which: &'static str,
        /// The first finger, from 1.
        a: usize,
        /// The second finger, from 1.
        b: usize,
        /// The edge.
        edge: usize,
        /// The parameter.
        s: f64,
    },
    /// An edge or parameter is invalid.
    #[error(transparent)]
    Geometry(#[from] polygrasp_geometry::GeometryError),
    /// The grasp or a moved contact is invalid.
    #[error(transparent)]
    Closure(#[from] ClosureError),
}
