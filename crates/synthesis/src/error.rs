//! The synthesis crate's errors.

use thiserror::Error;

/// What can be wrong with a synthesis problem.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SynthesisError {
    /// A letter of the models string other than `F` or `N`.
    #[error("unknown letter '{letter}' for finger {}: use F (frictional) or N (frictionless), one letter per finger, e.g. FFN", finger + 1)]
    Letter {
        /// The letter.
        letter: char,
        /// Its finger (an index, from 0; messages count from 1).
        finger: usize,
    },
    /// Too few or too many fingers.
    #[error("a hand has 2 to 5 fingers, got {found}")]
    Fingers {
        /// How many were given.
        found: usize,
    },
    /// Frictional fingers without a coefficient.
    #[error("frictional fingers need a mu: give --mu or the file's mu")]
    NoMu,
    /// A coefficient out of range.
    #[error("mu {message}")]
    Mu {
        /// What is wrong with it.
        message: String,
    },
    /// One edge per finger was given, but not as many as there are fingers.
    #[error("one edge per finger: the hand has {fingers} fingers, {found} edges were given")]
    EdgeCount {
        /// Fingers of the hand.
        fingers: usize,
        /// Edges given.
        found: usize,
    },
    /// An edge out of range.
    #[error("edge {edge} is out of range: the polygon has {count} edges (0 to {})", count - 1)]
    Edge {
        /// The edge.
        edge: usize,
        /// How many edges the polygon has.
        count: usize,
    },
    /// A finger radius or a spacing that cannot be used.
    #[error(transparent)]
    Reach(#[from] polygrasp_region::RegionError),
    /// A required epsilon that is negative or not finite.
    #[error("must be a finite number >= 0, got {}", polygrasp_geometry::Short(*.value))]
    MinEpsilon {
        /// The value.
        value: f64,
    },
    /// A search too large to run, refused before it starts.
    #[error("{message}")]
    TooLarge {
        /// What is too large, with the estimate and the flag that bounds it.
        message: String,
    },
}
