//! Planar simple polygons for polygrasp: validation, counter-clockwise normalisation, edges and
//! their parameterisation, the area centroid, and the projections the closure analysis needs.
//!
//! Conventions (the paper's eq. 1, and DESIGN §1):
//! - vertices are counter-clockwise once a [`Polygon`] is built (a clockwise input is reversed,
//!   and [`Polygon::was_reversed`] says so); edge `i` runs from vertex `i` to vertex `i + 1 mod n`;
//! - a point of edge `i` is `v_i + s (v_{i+1} - v_i)`, with the edge parameter `s` in `(0, 1)`;
//! - the inward normal of an edge with unit direction `u` is `n = (-u_y, u_x)` (the left normal,
//!   which points into a counter-clockwise polygon), and its tangent is `t = (n_y, -n_x)`, which for
//!   a counter-clockwise polygon equals `u`.
//!
//! One vector type serves the whole workspace: nalgebra's, through parry2d-f64's re-export
//! [`na`], in `f64`.

mod edge;
mod error;
mod polygon;
mod project;
mod simple;

pub use edge::Edge;
pub use error::GeometryError;
pub use parry2d_f64::na;
pub use polygon::{check_parameter, Polygon, COORD_MAX, SIZE_MIN, ZERO_LENGTH_REL};
pub use project::{line_crosses_line, line_crosses_segment, normal_foot};

/// A point of the plane.
pub type Point = na::Point2<f64>;
/// A vector of the plane.
pub type Vector = na::Vector2<f64>;

/// A number as a message or a text report prints it: the shortest form that reads back exactly,
/// in scientific notation when it is tiny or huge (a subnormal `s` or a `mu` of `4e97` would
/// otherwise print a hundred digits or more).
///
/// ```
/// use polygrasp_geometry::Short;
/// assert_eq!(Short(0.25).to_string(), "0.25");
/// assert_eq!(Short(5e-324).to_string(), "5e-324");
/// assert_eq!(Short(4.4e97).to_string(), "4.4e97");
/// assert_eq!(Short(-2.0).to_string(), "-2");
/// ```
pub struct Short(pub f64);

impl std::fmt::Display for Short {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        if x.is_finite() && x != 0.0 && !(1e-6..1e16).contains(&x.abs()) {
            write!(f, "{x:e}")
        } else {
            write!(f, "{x}")
        }
    }
}

/// A number to a fixed count of decimals (`Fixed(x, 6)` as `{:.6}` writes it), without the minus
/// sign of a value that rounds to zero: `0.000000`, never `-0.000000`.
///
/// ```
/// use polygrasp_geometry::Fixed;
/// assert_eq!(Fixed(-1e-12, 6).to_string(), "0.000000");
/// assert_eq!(Fixed(-0.5, 3).to_string(), "-0.500");
/// assert_eq!(Fixed(2.0, 1).to_string(), "2.0");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fixed(pub f64, pub usize);

impl std::fmt::Display for Fixed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let text = format!("{:.*}", self.1, self.0);
        match text.strip_prefix('-') {
            Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => f.write_str(rest),
            _ => f.write_str(&text),
        }
    }
}

/// The planar cross product `a x b = a_x b_y - a_y b_x` (the paper's `⊗`, eq. 3.c).
#[inline]
pub fn cross(a: &Vector, b: &Vector) -> f64 {
    a.x * b.y - a.y * b.x
}
