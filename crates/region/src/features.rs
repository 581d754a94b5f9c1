//! A polygon's *features*: runs of consecutive edges along which the outward normal turns by less
//! than a given angle, what a person names when pointing at a part ("the flat", "the round end")
//! where an atlas of every edge triple of a traced outline would have millions of panels.
//!
//! The turns are read on a coarse outline first: the polygon simplified (Ramer-Douglas-Peucker,
//! keeping a subset of its vertices) to within [`COARSE`] of its bounding diagonal, so that the
//! sub-pixel zigzag of a traced outline (which turns a few degrees at every vertex, one way then
//! the other) does not add up to features. Each coarse edge stands for the run of edges between
//! its two vertices. On the coarse outline the boundary is cut at every *sharp* vertex, where the
//! normal turns by the angle or more; each run between sharp vertices (the whole boundary when there is none, from its vertex of largest
//! turn) whose total turn `T` (the sum of the turns' magnitudes at its inner vertices) is the
//! angle or more is cut again into `floor(T / angle) + 1` pieces of equal turn, each cut at the
//! inner vertex whose running turn is nearest its share. The simplification starts from the vertex
//! farthest from the centroid and the vertex farthest from that one, and the cuts read the turns
//! alone, the same from either end: features are the same under rigid motion, scaling,
//! renumbering and reversal of the vertices (but for exact ties of distance). A polygon whose every vertex is sharp (a hexagon at 25 degrees) has one
//! feature per edge.

use polygrasp_geometry::Polygon;

/// The default angle, in degrees: a traced part gets 10 to 40 features (a convex outline 15), a
/// polygon of the paper one per edge (the regular 12-gon turns 30 degrees a vertex).
pub const DEFAULT_FEATURE_ANGLE: f64 = 25.0;

/// The coarse outline's tolerance, as a share of the bounding diagonal.
pub const COARSE: f64 = 0.005;

/// How far inside its edge a place along a feature is kept, in edge parameter.
pub const INSIDE: f64 = 1e-9;

/// One feature: consecutive edges, in order along the boundary (it may wrap past the last
/// edge), and their total length.
#[derive(Debug, Clone, PartialEq)]
pub struct Feature {
    /// The edges, consecutive.
    pub edges: Vec<usize>,
    /// Their total length.
    pub length: f64,
}

impl Feature {
    /// The edge and its parameter at arc-length fraction `t` in `(0, 1)` along the feature: on
    /// a feature of one edge, that edge at `s = t`; else kept [`INSIDE`] from the edges' ends (a
    /// contact is strictly inside its edge).
    pub fn place(&self, polygon: &Polygon, t: f64) -> (usize, f64) {
        if let [e] = self.edges[..] {
            return (e, t);
        }
        let mut left = t.clamp(0.0, 1.0) * self.length;
        for &e in &self.edges {
            let l = polygon.edges()[e].length;
            if left < l {
                return (e, (left / l).clamp(INSIDE, 1.0 - INSIDE));
            }
            left -= l;
        }
        let last = *self.edges.last().expect("a feature has an edge");
        (last, 1.0 - INSIDE)
    }
}

/// The vertices (indices, increasing) of the coarse outline: Ramer-Douglas-Peucker to within
/// `tolerance`, from the vertex farthest from the centroid and the one farthest from it.
fn coarse(polygon: &Polygon, tolerance: f64) -> Vec<usize> {
    let v = polygon.vertices();
    let n = v.len();
    let c = polygon.centroid();
    let farthest = |from: &polygrasp_geometry::Point| {
        (0..n)
            .max_by(|&a, &b| {
                (v[a] - from)
                    .norm()
                    .total_cmp(&(v[b] - from).norm())
                    .then(b.cmp(&a))
            })
            .expect("a polygon has vertices")
    };
    let p0 = farthest(&c);
    let p1 = farthest(&v[p0]);
    let mut keep = vec![false; n];
    keep[p0] = true;
    keep[p1] = true;
    // Chains as (first, count of steps forward), cyclic.
    let mut stack = vec![(p0, (p1 + n - p0) % n), (p1, (p0 + n - p1) % n)];
    while let Some((a, steps)) = stack.pop() {
        if steps < 2 {
            continue;
        }
        let b = (a + steps) % n;
        let (pa, pb) = (v[a], v[b]);
        let d = pb - pa;
        let len = d.norm();
        let distance = |k: usize| {
            let q = v[(a + k) % n] - pa;
            if len > 0.0 {
                (d.x * q.y - d.y * q.x).abs() / len
            } else {
                q.norm()
            }
        };
        let (k, far) = (1..steps)
            .map(|k| (k, distance(k)))
            .max_by(|x, y| x.1.total_cmp(&y.1).then(y.0.cmp(&x.0)))
            .expect("a chain of two steps or more");
        if far > tolerance {
            keep[(a + k) % n] = true;
            stack.push((a, k));
            stack.push(((a + k) % n, steps - k));
        }
    }
    (0..n).filter(|&i| keep[i]).collect()
}

/// The features of `polygon` at `angle_deg` degrees (see the module's doc): each one's edges in
/// order along the boundary, the features in order of the vertex they start at.
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::features::features;
/// let regular = |n: usize| {
///     let v: Vec<[f64; 2]> = (0..n)
///         .map(|i| std::f64::consts::TAU * i as f64 / n as f64)
///         .map(|a| [a.cos(), a.sin()])
///         .collect();
///     Polygon::from_coords(&v).unwrap()
/// };
/// let hexagon = regular(6);
/// assert_eq!(features(&hexagon, 30.0).len(), 6);
/// // A 48-gon turns 7.5 degrees a vertex (and its coarse outline about 22.5): no vertex is sharp,
/// // the turn round it is cut into pieces of less than 25 degrees, about 360 / 25 of them.
/// let round = regular(48);
/// let f = features(&round, 25.0);
/// assert!((12..=16).contains(&f.len()), "{}", f.len());
/// assert_eq!(f.iter().map(|x| x.edges.len()).sum::<usize>(), 48);
/// ```
pub fn features(polygon: &Polygon, angle_deg: f64) -> Vec<Feature> {
    features_at(polygon, angle_deg, COARSE)
}

/// [`features`] with the coarse outline to within `coarse` of the bounding diagonal (in place of
/// [`COARSE`]).
pub fn features_at(polygon: &Polygon, angle_deg: f64, coarse_share: f64) -> Vec<Feature> {
    let n = polygon.num_edges();
    let angle = angle_deg.to_radians();
    let keep = coarse(polygon, coarse_share * polygon.diagonal());
    let m = keep.len();
    let v = polygon.vertices();
    // The coarse edges' directions, and the turn at each coarse vertex.
    let direction = |i: usize| v[keep[(i + 1) % m]] - v[keep[i]];
    let turns: Vec<f64> = (0..m)
        .map(|i| {
            let (a, b) = (direction((i + m - 1) % m), direction(i));
            (a.x * b.y - a.y * b.x).atan2(a.x * b.x + a.y * b.y).abs()
        })
        .collect();
    let starts = cuts(&turns, angle);
    let count = starts.len();
    (0..count)
        .map(|i| {
            let (a, b) = (keep[starts[i]], keep[starts[(i + 1) % count]]);
            let run = if count == 1 { n } else { (b + n - a) % n };
            let edges: Vec<usize> = (0..run).map(|k| (a + k) % n).collect();
            let length = edges.iter().map(|&e| polygon.edges()[e].length).sum();
            Feature { edges, length }
        })
        .collect()
}

/// The coarse vertices (indices into `turns`, increasing) where features start: the sharp ones
/// and the cuts of the runs between them (see the module's doc).
fn cuts(turns: &[f64], angle: f64) -> Vec<usize> {
    let n = turns.len();
    let mut starts: Vec<usize> = (0..n).filter(|&v| turns[v] >= angle).collect();
    let runs: Vec<(usize, usize)> = if starts.is_empty() {
        // One run round the whole boundary, from the vertex of largest turn.
        let first = (0..n)
            .max_by(|&a, &b| turns[a].total_cmp(&turns[b]).then(b.cmp(&a)))
            .expect("a polygon has vertices");
        starts.push(first);
        vec![(first, n)]
    } else {
        (0..starts.len())
            .map(|i| {
                let (a, b) = (starts[i], starts[(i + 1) % starts.len()]);
                (a, (b + n - a - 1) % n + 1)
            })
            .collect()
    };
    for (start, edges) in runs {
        // Inner vertices of the run: start + 1 .. start + edges - 1.
        let inner: Vec<usize> = (1..edges).map(|k| (start + k) % n).collect();
        let total: f64 = inner.iter().map(|&v| turns[v]).sum();
        if total < angle || inner.is_empty() {
            continue;
        }
        let pieces = (total / angle).floor() as usize + 1;
        let mut running = Vec::with_capacity(inner.len());
        let mut sum = 0.0;
        for &v in &inner {
            // The running turn at a vertex: half of its own turn counted, so that the same
            // vertex is nearest a share read from either end.
            running.push(sum + 0.5 * turns[v]);
            sum += turns[v];
        }
        for j in 1..pieces {
            let share = total * j as f64 / pieces as f64;
            let nearest = (0..inner.len())
                .min_by(|&a, &b| {
                    (running[a] - share)
                        .abs()
                        .total_cmp(&(running[b] - share).abs())
                        .then(a.cmp(&b))
                })
                .expect("a run of two edges or more");
            starts.push(inner[nearest]);
        }
    }
    starts.sort_unstable();
    starts.dedup();
    starts
}
