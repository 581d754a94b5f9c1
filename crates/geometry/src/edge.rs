use crate::{Point, Vector};

/// One edge of a counter-clockwise polygon, from `a` to `b`.
///
/// `normal` is the inward unit normal `n = (-u_y, u_x)` and `tangent` is `t = (n_y, -n_x)`,
/// exactly as the paper's eq. (1) defines them; for a counter-clockwise polygon `t = u`, the unit
/// direction from `a` to `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// Start vertex (`s = 0`).
    pub a: Point,
    /// End vertex (`s = 1`).
    pub b: Point,
    /// Length `|b - a|`.
    pub length: f64,
    /// Inward unit normal.
    pub normal: Vector,
    /// Unit tangent `t = (n_y, -n_x)`.
    pub tangent: Vector,
}

impl Edge {
    /// The edge from `a` to `b`; `a != b` is the caller's promise.
    pub fn new(a: Point, b: Point) -> Edge {
        let d = b - a;
        let length = d.norm();
        let u = d / length;
        // `+ 0.0` turns a negative zero into zero, so an edge along +x has normal (0, 1).
        let normal = Vector::new(-u.y + 0.0, u.x + 0.0);
        let tangent = Vector::new(normal.y, -normal.x + 0.0);
        Edge {
            a,
            b,
            length,
            normal,
            tangent,
        }
    }

    /// The point `a + s (b - a)` for an edge parameter `s`.
    #[inline]
    pub fn point_at(&self, s: f64) -> Point {
        self.a + (self.b - self.a) * s
    }

    /// The edge parameter of the orthogonal projection of `p` onto the edge's line (any real).
    #[inline]
    pub fn parameter_of(&self, p: &Point) -> f64 {
        (p - self.a).dot(&self.tangent) / self.length
    }

    /// The angle of the inward normal, in radians in `(-pi, pi]`.
    pub fn normal_angle(&self) -> f64 {
        self.normal.y.atan2(self.normal.x)
    }
}
