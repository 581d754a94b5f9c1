//! Fingers with a size: discs that must stay clear of the object and of each other, and a
//! smallest spacing of the contact points.
//!
//! A finger of radius `R` touching edge `i` at `p(s) = a + s (b - a)` from outside is the disc of
//! radius `R` centred at `c(s) = p(s) - R n` (`n` the inward unit normal). The placement is
//! allowed when the disc does not overlap the object's interior: when no point of the boundary
//! is closer than `R` to `c(s)` (the segment from `p(s)` to `c(s)` leaves the object, so the
//! centre is outside as long as nothing else of the boundary is within `R`).
//!
//! As `s` runs over the edge, `c(s)` runs over a segment parallel to it, and the boundary points
//! closer than `R` to it are those inside the capsules (the Minkowski sums of each other edge
//! with a disc of radius `R`): so the forbidden set of an edge is the union, over the other
//! edges, of the parameters where the segment of centres is inside a capsule, a finite union of
//! intervals, and the allowed set its complement, computed exactly (no sampling). Each capsule
//! is two balls and a rectangle, all convex: the segment's piece inside one of them is found by
//! two solid ray casts of parry2d-f64 (from `c(0)` forward and from `c(1)` backward). The finger's
//! own edge is at distance exactly `R` from every centre and is left out; so is the vertex an
//! adjacent edge shares with it (the centres are at distance at least `R` from it, touching it
//! only at the end).
//!
//! Between two fingers: the discs are clear of each other when their centres are at least `2R`
//! apart, and the contact points keep the spacing `D` when they are at least `D` apart. Given
//! the other finger, each is again a segment against a ball: one interval of the moving finger's
//! edge forbidden per other finger and condition.

use crate::set::{self, WHOLE};
use crate::Interval;
use crate::RegionError;
use parry2d_f64::query::{Ray, RayCast};
use parry2d_f64::shape::{Ball, Cuboid};
use polygrasp_geometry::{Point, Polygon, Vector};

/// Relative tolerance of touching: a disc that comes within `radius (1 - TOUCH)` of the object
/// (or of another disc, or contacts within `spacing (1 - TOUCH)`) overlaps; closer to touching
/// than that is touching, which is allowed (two walls exactly `2R` apart admit a disc between
/// them, as they should, whatever the rounding of the walls' coordinates).
pub const TOUCH: f64 = 1e-9;

/// The size of the fingers and the spacing of their contacts.
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::reach::Reach;
/// // A U: a notch of width 1 between two prongs.
/// let u = Polygon::from_coords(&[[0.0, 0.0], [3.0, 0.0], [3.0, 2.0], [2.0, 2.0],
///     [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]).unwrap();
/// // A finger of radius 0.6 cannot reach the notch's floor (edge 4, from (2,1) to (1,1)) ...
/// let wide = Reach::new(&u, 0.6, 0.0).unwrap();
/// assert!(wide.allowed(4).is_empty());
/// // ... one of radius 0.2 reaches its middle, not its corners.
/// let thin = Reach::new(&u, 0.2, 0.0).unwrap();
/// assert!(thin.is_clear(4, 0.5) && !thin.is_clear(4, 0.1));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Reach {
    radius: f64,
    spacing: f64,
    /// No contact closer than this to a vertex, along its edge.
    margin: f64,
    /// Per edge: the parameters where a disc touching the edge is clear of the object (and
    /// beyond the edge margin).
    allowed: Vec<Vec<Interval>>,
    /// Per edge: its end points and its offset (the segment of disc centres).
    edges: Vec<EdgeLine>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct EdgeLine {
    a: Point,
    b: Point,
    centre_a: Point,
    centre_b: Point,
}

/// Whether fingers at given places are reachable: each disc clear of the object, each pair of
/// discs clear of each other, and each pair of contacts far enough apart.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Reachability {
    /// Every condition holds.
    pub reachable: bool,
    /// Fingers (from 1) whose disc overlaps the object.
    pub blocked: Vec<usize>,
    /// Pairs of fingers (from 1) whose discs overlap.
    pub overlapping: Vec<(usize, usize)>,
    /// Pairs of fingers (from 1) whose contacts are closer than the spacing.
    pub too_close: Vec<(usize, usize)>,
    /// Fingers (from 1) closer to a vertex than the edge margin (`--edge-margin`).
    #[cfg_attr(feature = "serde", serde(skip_serializing_if = "Vec::is_empty"))]
    pub in_margin: Vec<usize>,
}

impl Reachability {
    /// What keeps the fingers from their places, in words (`reachable` when nothing does).
    pub fn describe(&self, reach: &Reach) -> String {
        if self.reachable {
            return "reachable".to_string();
        }
        let pairs = |v: &[(usize, usize)]| {
            v.iter()
                .map(|(a, b)| format!("{a} and {b}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut why = Vec::new();
        if !self.blocked.is_empty() {
            let f: Vec<String> = self.blocked.iter().map(|f| f.to_string()).collect();
            why.push(format!(
                "the disc of finger {} overlaps the object",
                f.join(", ")
            ));
        }
        if !self.in_margin.is_empty() {
            let f: Vec<String> = self.in_margin.iter().map(|f| f.to_string()).collect();
            why.push(format!(
                "finger {} is closer than {} to a vertex",
                f.join(", "),
                reach.edge_margin()
            ));
        }
        if !self.overlapping.is_empty() {
            why.push(format!(
                "the discs of fingers {} overlap",
                pairs(&self.overlapping)
            ));
        }
        if !self.too_close.is_empty() {
            why.push(format!(
                "fingers {} are closer than {}",
                pairs(&self.too_close),
                reach.spacing()
            ));
        }
        format!("not reachable: {}", why.join("; "))
    }
}

impl Reach {
    /// Point fingers with no spacing: every placement is allowed.
    pub fn points(polygon: &Polygon) -> Reach {
        Reach::new(polygon, 0.0, 0.0).expect("zero radius and spacing are valid")
    }

    /// Discs of radius `radius` (0 for point fingers) and a smallest contact spacing `spacing`
    /// (0 for none). Refuses a negative or non-finite value, and a radius larger than the
    /// object's bounding-box diagonal.
    pub fn new(polygon: &Polygon, radius: f64, spacing: f64) -> Result<Reach, RegionError> {
        if !(radius.is_finite() && radius >= 0.0) {
            return Err(RegionError::Radius {
                message: format!(
                    "must be a finite number >= 0, got {}",
                    polygrasp_geometry::Short(radius)
                ),
            });
        }
        if !(spacing.is_finite() && spacing >= 0.0) {
            return Err(RegionError::Spacing { value: spacing });
        }
        let diagonal = polygon.diagonal();
        if radius > diagonal {
            return Err(RegionError::Radius {
                message: format!(
                    "{} is larger than the object (its bounding box's diagonal is {diagonal:.6})",
                    polygrasp_geometry::Short(radius)
                ),
            });
        }
        let edges: Vec<EdgeLine> = polygon
            .edges()
            .iter()
            .map(|e| EdgeLine {
                a: e.a,
                b: e.b,
                centre_a: e.a - e.normal * radius,
                centre_b: e.b - e.normal * radius,
            })
            .collect();
        let allowed = (0..edges.len())
            .map(|i| {
                if radius == 0.0 {
                    vec![WHOLE]
                } else {
                    let shrunk = radius * (1.0 - TOUCH);
                    set::subtract(&[WHOLE], &blocked_by_object(polygon, &edges, i, shrunk))
                }
            })
            .collect();
        Ok(Reach {
            radius,
            spacing,
            margin: 0.0,
            allowed,
            edges,
        })
    }

    /// The same fingers kept at least `margin` (arc length) from every vertex along their edges
    /// (`--edge-margin`): each edge's allowed set cut to `[margin / length, 1 - margin / length]`
    /// (empty on an edge shorter than twice the margin). Refuses a negative or non-finite margin,
    /// and one that leaves no place on any edge.
    ///
    /// ```
    /// use polygrasp_geometry::Polygon;
    /// use polygrasp_region::reach::Reach;
    /// let bar = Polygon::from_coords(&[[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let reach = Reach::points(&bar).with_edge_margin(0.5).unwrap();
    /// // Half a unit from the ends: s from 0.125 on the long sides, 0.5 only on the short ones.
    /// assert!(reach.is_clear(0, 0.2) && !reach.is_clear(0, 0.1));
    /// assert!(reach.allowed(1).is_empty());
    /// assert!(Reach::points(&bar).with_edge_margin(2.0).is_err());
    /// ```
    pub fn with_edge_margin(mut self, margin: f64) -> Result<Reach, RegionError> {
        if !(margin.is_finite() && margin >= 0.0) {
            return Err(RegionError::Margin {
                message: format!(
                    "must be a finite number >= 0, got {}",
                    polygrasp_geometry::Short(margin)
                ),
            });
        }
        if margin == 0.0 {
            return Ok(self);
        }
        let longest = self
            .edges
            .iter()
            .map(|e| (e.b - e.a).norm())
            .fold(0.0, f64::max);
        if 2.0 * margin >= longest {
            return Err(RegionError::Margin {
                message: format!(
                    "leaves no place on any edge: the longest is {longest:.6}, less than twice the margin"
                ),
            });
        }
        for (allowed, e) in self.allowed.iter_mut().zip(&self.edges) {
            let t = margin / (e.b - e.a).norm();
            *allowed = if 2.0 * t >= 1.0 {
                Vec::new()
            } else {
                set::intersect(allowed, &[Interval { lo: t, hi: 1.0 - t }])
            };
        }
        self.margin = margin;
        Ok(self)
    }

    /// The edge margin: no contact closer than this to a vertex (0 for none).
    pub fn edge_margin(&self) -> f64 {
        self.margin
    }

    /// The finger radius.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The smallest contact spacing.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// Whether fingers constrain each other at all (a radius or a spacing).
    pub fn constrains_pairs(&self) -> bool {
        self.radius > 0.0 || self.spacing > 0.0
    }

    /// The open intervals of `s` on `edge` where a disc touching it is clear of the object.
    pub fn allowed(&self, edge: usize) -> &[Interval] {
        &self.allowed[edge]
    }

    /// Whether a disc touching `edge` at `s` is clear of the object.
    pub fn is_clear(&self, edge: usize, s: f64) -> bool {
        set::contains(&self.allowed[edge], s)
    }

    /// The contact point of `edge` at `s`.
    pub fn point(&self, edge: usize, s: f64) -> Point {
        let e = &self.edges[edge];
        e.a + (e.b - e.a) * s
    }

    /// The centre of the disc touching `edge` at `s`.
    pub fn centre(&self, edge: usize, s: f64) -> Point {
        let e = &self.edges[edge];
        e.centre_a + (e.centre_b - e.centre_a) * s
    }

    /// The parameters of `edge` forbidden to a finger by another finger at `(other_edge,
    /// other_s)`: its disc overlaps the other's, or its contact is closer than the spacing.
    /// Sorted and disjoint; empty for point fingers without spacing.
    pub fn excluded_by(&self, edge: usize, other_edge: usize, other_s: f64) -> Vec<Interval> {
        let e = &self.edges[edge];
        let mut cut = Vec::with_capacity(2);
        if self.radius > 0.0 {
            let c = self.centre(other_edge, other_s);
            let apart = 2.0 * self.radius * (1.0 - TOUCH);
            cut.extend(inside_ball(&e.centre_a, &e.centre_b, &c, apart));
        }
        if self.spacing > 0.0 {
            let p = self.point(other_edge, other_s);
            cut.extend(inside_ball(&e.a, &e.b, &p, self.spacing * (1.0 - TOUCH)));
        }
        set::union(cut)
    }

    /// Whether two fingers at these places respect each other: discs apart and contacts spaced.
    pub fn pair_ok(&self, (e1, s1): (usize, f64), (e2, s2): (usize, f64)) -> bool {
        !self.discs_overlap((e1, s1), (e2, s2)) && !self.too_close((e1, s1), (e2, s2))
    }

    fn discs_overlap(&self, (e1, s1): (usize, f64), (e2, s2): (usize, f64)) -> bool {
        self.radius > 0.0
            && (self.centre(e1, s1) - self.centre(e2, s2)).norm()
                < 2.0 * self.radius * (1.0 - TOUCH)
    }

    fn too_close(&self, (e1, s1): (usize, f64), (e2, s2): (usize, f64)) -> bool {
        self.spacing > 0.0
            && (self.point(e1, s1) - self.point(e2, s2)).norm() < self.spacing * (1.0 - TOUCH)
    }

    /// Whether no pair of placements in the boxes `s1 in [lo1, hi1]` on `e1` and `s2 in [lo2,
    /// hi2]` on `e2` respects the pair: the largest distance between two segments is at a pair
    /// of their end points (distance is convex), so this is exact.
    pub fn pair_never_ok(&self, e1: usize, r1: (f64, f64), e2: usize, r2: (f64, f64)) -> bool {
        let far = |f: &dyn Fn(usize, f64) -> Point| {
            let mut d: f64 = 0.0;
            for s1 in [r1.0, r1.1] {
                for s2 in [r2.0, r2.1] {
                    d = d.max((f(e1, s1) - f(e2, s2)).norm());
                }
            }
            d
        };
        (self.radius > 0.0 && far(&|e, s| self.centre(e, s)) < 2.0 * self.radius * (1.0 - TOUCH))
            || (self.spacing > 0.0 && far(&|e, s| self.point(e, s)) < self.spacing * (1.0 - TOUCH))
    }

    /// Whether every placement in the box `lo..hi` of edge parameters (one range per finger, on
    /// `edges`) is allowed: each finger's range inside one interval of its reachable set, and
    /// each pair of ranges apart everywhere (the distance between the two segments, by
    /// parry2d-f64, at least `2R` between the discs' centres and `D` between the contacts).
    pub fn box_ok(&self, edges: &[usize], lo: &[f64], hi: &[f64]) -> bool {
        let inside = (0..edges.len()).all(|i| {
            self.allowed[edges[i]]
                .iter()
                .any(|iv| iv.lo <= lo[i] && hi[i] <= iv.hi)
        });
        if !inside || !self.constrains_pairs() {
            return inside;
        }
        let seg = |f: &dyn Fn(usize, f64) -> Point, i: usize| {
            parry2d_f64::shape::Segment::new(f(edges[i], lo[i]), f(edges[i], hi[i]))
        };
        let apart = |f: &dyn Fn(usize, f64) -> Point, i: usize, j: usize| {
            parry2d_f64::query::details::distance_segment_segment(
                &parry2d_f64::math::Isometry::identity(),
                &seg(f, i),
                &seg(f, j),
            )
        };
        (0..edges.len()).all(|j| {
            (0..j).all(|i| {
                (self.radius == 0.0
                    || apart(&|e, s| self.centre(e, s), i, j) >= 2.0 * self.radius * (1.0 - TOUCH))
                    && (self.spacing == 0.0
                        || apart(&|e, s| self.point(e, s), i, j) >= self.spacing * (1.0 - TOUCH))
            })
        })
    }

    /// Whether fingers at `places` (edge and `s` each, finger 1 first) are reachable.
    pub fn check(&self, places: &[(usize, f64)]) -> Reachability {
        let mut r = Reachability::default();
        for (i, &(e, s)) in places.iter().enumerate() {
            if !self.is_clear(e, s) {
                let t = self
                    .edges
                    .get(e)
                    .map_or(0.0, |l| self.margin / (l.b - l.a).norm());
                if self.margin > 0.0 && (s <= t || s >= 1.0 - t) {
                    r.in_margin.push(i + 1);
                } else {
                    r.blocked.push(i + 1);
                }
            }
            for (j, &q) in places.iter().enumerate().skip(i + 1) {
                if self.discs_overlap((e, s), q) {
                    r.overlapping.push((i + 1, j + 1));
                }
                if self.too_close((e, s), q) {
                    r.too_close.push((i + 1, j + 1));
                }
            }
        }
        r.reachable = r.blocked.is_empty()
            && r.in_margin.is_empty()
            && r.overlapping.is_empty()
            && r.too_close.is_empty();
        r
    }
}

/// The parameters `t` in `[0, 1]` where `p + t (q - p)` lies in a convex shape, from two solid
/// ray casts: forward from `p` (the entry, 0 when `p` is inside) and backward from `q` (the
/// exit).
fn inside_convex(p: &Point, q: &Point, shape: &dyn RayCast) -> Option<Interval> {
    let d: Vector = q - p;
    let enter = shape.cast_local_ray(&Ray::new(*p, d), 1.0, true)?;
    let leave = shape.cast_local_ray(&Ray::new(*q, -d), 1.0, true)?;
    let iv = Interval {
        lo: enter,
        hi: 1.0 - leave,
    };
    (iv.hi > iv.lo).then_some(iv)
}

/// The parameters where the segment `p..q` is inside the ball of `radius` about `centre`.
fn inside_ball(p: &Point, q: &Point, centre: &Point, radius: f64) -> Option<Interval> {
    let o = centre.coords;
    inside_convex(&(p - o), &(q - o), &Ball::new(radius))
}

/// The parameters of edge `i` where the disc touching it overlaps the object: the segment of
/// centres inside the capsule of radius `radius` of some other edge (see the module's doc).
fn blocked_by_object(
    polygon: &Polygon,
    edges: &[EdgeLine],
    i: usize,
    radius: f64,
) -> Vec<Interval> {
    let n = edges.len();
    let (p, q) = (edges[i].centre_a, edges[i].centre_b);
    let mut cut = Vec::new();
    for (j, e) in polygon.edges().iter().enumerate() {
        if j == i {
            continue;
        }
        // The rectangle of the capsule, in the frame of edge j: x along it from its middle, y
        // along its inward normal.
        let mid = Point::from((e.a.coords + e.b.coords) * 0.5);
        let local = |x: &Point| {
            let d = x - mid;
            Point::new(d.dot(&e.tangent), d.dot(&e.normal))
        };
        let rect = Cuboid::new(Vector::new(0.5 * e.length, radius));
        cut.extend(inside_convex(&local(&p), &local(&q), &rect));
        // Its two balls, but not the vertex shared with edge i.
        if j != (i + 1) % n {
            cut.extend(inside_ball(&p, &q, &e.a, radius));
        }
        if (j + 1) % n != i {
            cut.extend(inside_ball(&p, &q, &e.b, radius));
        }
    }
    set::union(cut)
}
