use thiserror::Error;

/// What can be wrong with a polygon or with a place on its boundary.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GeometryError {
    /// Fewer than three vertices.
    #[error("at least 3 vertices are needed, found {found}")]
    TooFewVertices {
        /// How many vertices were given.
        found: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {index} has a coordinate that is not a finite number")]
    NonFiniteVertex {
        /// The offending vertex, as given.
        index: usize,
    },
    /// A coordinate beyond [`COORD_MAX`](crate::COORD_MAX) in magnitude.
    #[error("vertex {index} has a coordinate of magnitude {value:e}, beyond 1e100: polygrasp works with coordinates up to 1e100 and polygons from 1e-100 to 1e100 across")]
    CoordinateOutOfRange {
        /// The offending vertex, as given.
        index: usize,
        /// The coordinate.
        value: f64,
    },
    /// A polygon smaller than [`SIZE_MIN`](crate::SIZE_MIN) across.
    #[error("the polygon is {size:e} across, below 1e-100: polygrasp works with polygons from 1e-100 to 1e100 across (scale the coordinates: every verdict is scale-free)")]
    TooSmall {
        /// Its bounding box's diagonal.
        size: f64,
    },
    /// Two consecutive vertices coincide (relative to the polygon's size).
    #[error("edge {edge} has zero length (vertices {edge} and {next} coincide)")]
    ZeroLengthEdge {
        /// The edge, numbered in the order given.
        edge: usize,
        /// The vertex after it.
        next: usize,
    },
    /// Two edges cross or touch, or an edge folds back onto its neighbour.
    #[error("edges {first} and {second} intersect: the polygon is not simple")]
    SelfIntersecting {
        /// One of the edges, numbered in the order given.
        first: usize,
        /// The other edge.
        second: usize,
    },
    /// The polygon encloses no area.
    #[error("the polygon has zero area")]
    ZeroArea,
    /// An edge index beyond the last edge.
    #[error("edge {edge} is out of range: the polygon has {count} edges (0 to {last})", last = count - 1)]
    EdgeOutOfRange {
        /// The index asked for.
        edge: usize,
        /// How many edges there are.
        count: usize,
    },
    /// An edge parameter at a vertex, outside `(0, 1)`, or not a number.
    #[error("{}", describe_parameter(*s))]
    ParameterOutOfRange {
        /// The parameter asked for.
        s: f64,
    },
}

fn describe_parameter(s: f64) -> String {
    if !s.is_finite() {
        format!("s = {s} is not a finite number")
    } else if s == 0.0 || s == 1.0 {
        format!("s = {s} is at a vertex, where there is no normal; give s strictly inside (0, 1)")
    } else {
        format!("s = {} is outside (0, 1)", crate::Short(s))
    }
}
