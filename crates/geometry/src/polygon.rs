use crate::{simple, Edge, GeometryError, Point};
use parry2d_f64::mass_properties::MassProperties;

/// Relative size below which an edge counts as having zero length, and an area as zero: edge
/// lengths are compared with `ZERO_LENGTH_REL * d` and areas with `ZERO_LENGTH_REL * d^2`, `d` the
/// diagonal of the polygon's bounding box, so the test means the same at every scale.
pub const ZERO_LENGTH_REL: f64 = 1e-12;

/// A simple polygon (convex or not) with its vertices in counter-clockwise order.
///
/// Edge `i` runs from vertex `i` to vertex `i + 1 mod n`; its points are `v_i + s (v_{i+1} - v_i)`
/// for the edge parameter `s`, and its inward normal is the unit left normal (see [`Edge`]).
/// A clockwise input is reversed (vertex `i` becomes vertex `n - 1 - i`), and
/// [`was_reversed`](Polygon::was_reversed) reports it; edge numbers always refer to the
/// counter-clockwise order.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    vertices: Vec<Point>,
    edges: Vec<Edge>,
    area: f64,
    centroid: Point,
    /// `max_radius` about the centroid, kept: the common torque scale, else `O(n)` a grasp.
    centroid_radius: f64,
    reversed: bool,
    mirror: bool,
    convex: bool,
}

/// The largest magnitude of a coordinate (of a vertex, a center, a wrench): squares and
/// products of coordinates stay far inside the range of `f64`, so no length overflows.
pub const COORD_MAX: f64 = 1e100;

/// The smallest polygon, across (its bounding box's diagonal): squared lengths stay far above
/// the subnormals, so no length underflows and every normal has unit length.
pub const SIZE_MIN: f64 = 1e-100;

impl Polygon {
    /// Validates and normalises a vertex list: at least 3 finite vertices within
    /// [`COORD_MAX`], at least [`SIZE_MIN`] across, no zero-length edge,
    /// no two edges that meet other than neighbours at their shared vertex (decided with exact
    /// predicates), non-zero area. Collinear consecutive vertices are allowed.
    pub fn new(mut vertices: Vec<Point>) -> Result<Polygon, GeometryError> {
        let n = vertices.len();
        if n < 3 {
            return Err(GeometryError::TooFewVertices { found: n });
        }
        if let Some(index) = vertices
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite()))
        {
            return Err(GeometryError::NonFiniteVertex { index });
        }
        if let Some(index) = vertices
            .iter()
            .position(|p| p.x.abs() > COORD_MAX || p.y.abs() > COORD_MAX)
        {
            let p = vertices[index];
            return Err(GeometryError::CoordinateOutOfRange {
                index,
                value: if p.x.abs() > COORD_MAX { p.x } else { p.y },
            });
        }
        let (lo, hi) = vertices
            .iter()
            .fold((vertices[0], vertices[0]), |(lo, hi), p| {
                (lo.inf(p), hi.sup(p))
            });
        // hypot: a plain norm would square a size of 1e-162 into the subnormals.
        let diag = (hi - lo).x.hypot((hi - lo).y);
        if diag < SIZE_MIN {
            return Err(GeometryError::TooSmall { size: diag });
        }
        for i in 0..n {
            let next = (i + 1) % n;
            if (vertices[next] - vertices[i]).norm() <= ZERO_LENGTH_REL * diag {
                return Err(GeometryError::ZeroLengthEdge { edge: i, next });
            }
        }
        if let Some((first, second)) = simple::first_crossing(&vertices) {
            return Err(GeometryError::SelfIntersecting { first, second });
        }
        let signed = signed_area(&vertices);
        if signed.abs() <= ZERO_LENGTH_REL * diag * diag {
            return Err(GeometryError::ZeroArea);
        }
        let reversed = signed < 0.0;
        if reversed {
            vertices.reverse();
        }
        let mut polygon = Polygon::counter_clockwise(vertices, signed.abs());
        polygon.reversed = reversed;
        Ok(polygon)
    }

    /// The polygon of validated, counter-clockwise `vertices` enclosing `area`: its edges,
    /// convexity and centroid.
    fn counter_clockwise(vertices: Vec<Point>, area: f64) -> Polygon {
        let n = vertices.len();
        let edges: Vec<Edge> = (0..n)
            .map(|i| Edge::new(vertices[i], vertices[(i + 1) % n]))
            .collect();
        let convex = (0..n).all(|i| {
            let e = &edges[i];
            let f = &edges[(i + 1) % n];
            crate::cross(&e.tangent, &f.tangent) >= 0.0
        });
        let centroid = area_centroid(&vertices);
        let centroid_radius = farthest(&vertices, &centroid);
        Polygon {
            vertices,
            edges,
            area,
            centroid,
            centroid_radius,
            reversed: false,
            mirror: false,
            convex,
        }
    }

    /// Builds a polygon that keeps the given numbering: edge `i` runs from the given vertex `i`
    /// to vertex `i + 1`, and `s` runs the same way, whichever way the vertices turn. A
    /// counter-clockwise list is taken as [`Polygon::new`] takes it; a clockwise one is
    /// mirrored (`x -> -x`), which turns it counter-clockwise without renumbering anything, and
    /// [`is_mirror`](Polygon::is_mirror) says so. Every closure verdict, epsilon, slide interval
    /// and plan is the same in the mirror (a reflection maps wrenches linearly and keeps their
    /// norms); points, vectors and wrenches go back to the given frame with
    /// [`given_point`](Polygon::given_point), [`given_vector`](Polygon::given_vector) and
    /// [`given_wrench`](Polygon::given_wrench), which are their own inverses.
    ///
    /// ```
    /// use polygrasp_geometry::{Point, Polygon};
    /// // Clockwise: edge 0 runs from (0, 0) up to (0, 1), as given.
    /// let square = Polygon::numbered_as_given(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]])?;
    /// assert!(square.is_mirror() && !square.was_reversed());
    /// let p = square.contact_point(0, 0.25)?;
    /// assert_eq!(square.given_point(p), Point::new(0.0, 0.25));
    /// // The inward normal of edge 0 points to +x in the given frame.
    /// assert_eq!(square.given_vector(square.edges()[0].normal).x, 1.0);
    /// # Ok::<(), polygrasp_geometry::GeometryError>(())
    /// ```
    pub fn numbered_as_given(coords: &[[f64; 2]]) -> Result<Polygon, GeometryError> {
        let polygon = Polygon::from_coords(coords)?;
        if !polygon.reversed {
            return Ok(polygon);
        }
        // Validated already: a reflection keeps simplicity, lengths and area, and turns the
        // clockwise list counter-clockwise as it stands.
        let mirrored = coords
            .iter()
            .map(|c| Point::new(0.0 - c[0], c[1]))
            .collect();
        let mut mirror = Polygon::counter_clockwise(mirrored, polygon.area);
        debug_assert!(signed_area(&mirror.vertices) > 0.0);
        mirror.mirror = true;
        Ok(mirror)
    }

    /// Whether this polygon is the mirror image (`x -> -x`) of the vertices it was given
    /// ([`Polygon::numbered_as_given`] on a clockwise list).
    pub fn is_mirror(&self) -> bool {
        self.mirror
    }

    /// A point of this polygon's frame in the frame its vertices were given in (and back).
    pub fn given_point(&self, p: Point) -> Point {
        if self.mirror {
            Point::new(0.0 - p.x, p.y)
        } else {
            p
        }
    }

    /// A vector of this polygon's frame in the frame its vertices were given in (and back).
    pub fn given_vector(&self, v: crate::Vector) -> crate::Vector {
        if self.mirror {
            crate::Vector::new(0.0 - v.x, v.y)
        } else {
            v
        }
    }

    /// A wrench `(f_x, f_y, m_z)` of this polygon's frame in the frame its vertices were given
    /// in (and back): a mirror negates `f_x` and the moment. (Negation as `0 - x` here and above,
    /// so that a zero stays `0`, never `-0`.)
    pub fn given_wrench(&self, w: [f64; 3]) -> [f64; 3] {
        if self.mirror {
            [0.0 - w[0], w[1], 0.0 - w[2]]
        } else {
            w
        }
    }

    /// Builds a polygon from coordinate pairs; see [`Polygon::new`].
    pub fn from_coords(coords: &[[f64; 2]]) -> Result<Polygon, GeometryError> {
        Polygon::new(coords.iter().map(|c| Point::new(c[0], c[1])).collect())
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// The edges, edge `i` from vertex `i` to vertex `i + 1 mod n`.
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// The number of edges (equal to the number of vertices).
    pub fn num_edges(&self) -> usize {
        self.edges.len()
    }

    /// Edge `i`, or an error naming the range.
    pub fn edge(&self, i: usize) -> Result<&Edge, GeometryError> {
        self.edges.get(i).ok_or(GeometryError::EdgeOutOfRange {
            edge: i,
            count: self.edges.len(),
        })
    }

    /// The point at parameter `s` of edge `i`, refusing an edge out of range and an `s` that is
    /// not strictly inside `(0, 1)` (a vertex has no normal).
    pub fn contact_point(&self, i: usize, s: f64) -> Result<Point, GeometryError> {
        let edge = self.edge(i)?;
        check_parameter(s)?;
        Ok(edge.point_at(s))
    }

    /// The enclosed area.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The area centroid (the mass center of a uniform plate), from parry2d-f64's mass
    /// properties of the triangle fan at vertex 0: triangles that turn counter-clockwise are
    /// added, the others subtracted, which holds for convex and non-convex polygons alike.
    pub fn centroid(&self) -> Point {
        self.centroid
    }

    /// Whether the vertices were given clockwise and were reversed.
    pub fn was_reversed(&self) -> bool {
        self.reversed
    }

    /// Whether the polygon is convex (collinear vertices allowed).
    pub fn is_convex(&self) -> bool {
        self.convex
    }

    /// The diagonal of the bounding box of the vertices: the polygon's size, what scale-free
    /// tolerances are fractions of.
    ///
    /// ```
    /// use polygrasp_geometry::Polygon;
    /// let r = Polygon::from_coords(&[[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]]).unwrap();
    /// assert_eq!(r.diagonal(), 5.0);
    /// ```
    pub fn diagonal(&self) -> f64 {
        let v = &self.vertices;
        let (lo, hi) = v
            .iter()
            .fold((v[0], v[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
        (hi - lo).norm()
    }

    /// The largest distance from `center` to a vertex: the characteristic length by which
    /// torques are divided (DESIGN §3).
    pub fn max_radius(&self, center: &Point) -> f64 {
        if *center == self.centroid {
            self.centroid_radius
        } else {
            farthest(&self.vertices, center)
        }
    }
}

/// Refuses an edge parameter outside the open interval `(0, 1)` (or not finite).
pub fn check_parameter(s: f64) -> Result<(), GeometryError> {
    if s > 0.0 && s < 1.0 {
        Ok(())
    } else {
        Err(GeometryError::ParameterOutOfRange { s })
    }
}

fn signed_area(v: &[Point]) -> f64 {
    let n = v.len();
    let o = v[0];
    (1..n - 1)
        .map(|i| crate::cross(&(v[i] - o), &(v[i + 1] - o)))
        .sum::<f64>()
        * 0.5
}

/// The largest distance from `center` to a vertex.
fn farthest(vertices: &[Point], center: &Point) -> f64 {
    vertices
        .iter()
        .map(|v| (v - center).norm())
        .fold(0.0, f64::max)
}

fn area_centroid(v: &[Point]) -> Point {
    let o = v[0];
    let mut added: MassProperties = parry2d_f64::na::zero();
    let mut removed: MassProperties = parry2d_f64::na::zero();
    for i in 1..v.len() - 1 {
        let tri = MassProperties::from_triangle(1.0, &o, &v[i], &v[i + 1]);
        if crate::cross(&(v[i] - o), &(v[i + 1] - o)) >= 0.0 {
            added += tri;
        } else {
            removed += tri;
        }
    }
    (added - removed).local_com
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(c: &[[f64; 2]]) -> Result<Polygon, GeometryError> {
        Polygon::from_coords(c)
    }

    #[test]
    fn a_clockwise_square_is_reversed_and_its_normals_point_inward() {
        let p = poly(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]).unwrap();
        assert!(p.was_reversed());
        assert_eq!(p.vertices()[0], Point::new(1.0, 0.0));
        // Edge 0 now runs (1,0) -> (1,1): the right side, whose inward normal is -x.
        let e = p.edge(0).unwrap();
        assert_eq!(e.normal, crate::Vector::new(-1.0, 0.0));
        assert_eq!(e.tangent, crate::Vector::new(0.0, 1.0));
        assert_eq!(p.area(), 1.0);
        assert!(p.is_convex());
    }

    #[test]
    fn the_centroid_of_an_l_shape_is_the_area_weighted_mean() {
        // Unit squares at (0.5,0.5), (1.5,0.5), (0.5,1.5): centroid (5/6, 5/6).
        let p = poly(&[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ])
        .unwrap();
        assert!((p.centroid() - Point::new(5.0 / 6.0, 5.0 / 6.0)).norm() < 1e-14);
        assert_eq!(p.area(), 3.0);
        assert!(!p.is_convex());
    }

    #[test]
    fn a_fan_with_negative_triangles_first_still_gives_the_centroid() {
        // Non-convex: the fan at vertex 0 meets a reflex vertex early.
        let v = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [2.0, 3.0], [0.0, 3.0]];
        let p = poly(&v).unwrap();
        // Shoelace centroid, computed independently.
        let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 0..v.len() {
            let (x0, y0) = (v[i][0], v[i][1]);
            let (x1, y1) = (v[(i + 1) % v.len()][0], v[(i + 1) % v.len()][1]);
            let w = x0 * y1 - x1 * y0;
            a += w / 2.0;
            cx += (x0 + x1) * w;
            cy += (y0 + y1) * w;
        }
        let c = Point::new(cx / (6.0 * a), cy / (6.0 * a));
        assert!((p.centroid() - c).norm() < 1e-14, "{} vs {c}", p.centroid());
    }

    #[test]
    fn bad_polygons_are_refused_with_the_reason() {
        assert_eq!(
            poly(&[[0.0, 0.0], [1.0, 0.0]]),
            Err(GeometryError::TooFewVertices { found: 2 })
        );
        assert_eq!(
            poly(&[[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]),
            Err(GeometryError::NonFiniteVertex { index: 1 })
        );
        assert_eq!(
            poly(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]]),
            Err(GeometryError::ZeroLengthEdge { edge: 1, next: 2 })
        );
        assert_eq!(
            poly(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]),
            Err(GeometryError::SelfIntersecting {
                first: 1,
                second: 2
            })
        );
        assert_eq!(
            poly(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]),
            Err(GeometryError::SelfIntersecting {
                first: 0,
                second: 2
            })
        );
        let p = poly(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]).unwrap();
        assert_eq!(
            p.contact_point(3, 0.5),
            Err(GeometryError::EdgeOutOfRange { edge: 3, count: 3 })
        );
        assert_eq!(
            p.contact_point(0, 1.0),
            Err(GeometryError::ParameterOutOfRange { s: 1.0 })
        );
        assert_eq!(
            GeometryError::ParameterOutOfRange { s: 0.0 }.to_string(),
            "s = 0 is at a vertex, where there is no normal; give s strictly inside (0, 1)"
        );
        assert_eq!(p.contact_point(0, 0.25).unwrap(), Point::new(0.25, 0.0));
    }
}
