//! Is a closed vertex chain a simple polygon? A sweep over the edges' x-extents with exact
//! orientation predicates (Shewchuk's adaptive `orient2d`, through the `robust` crate), so that
//! touching and crossing are decided exactly on the given coordinates.

use crate::Point;
use robust::{orient2d, Coord};

fn coord(p: &Point) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

/// Sign of the orientation of `(a, b, c)`: positive when counter-clockwise, exactly.
fn orient(a: &Point, b: &Point, c: &Point) -> f64 {
    orient2d(coord(a), coord(b), coord(c))
}

/// Is `p`, known to be collinear with segment `ab`, within its closed bounding box?
fn on_segment(a: &Point, b: &Point, p: &Point) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

/// Do the closed segments `ab` and `cd` share a point?
fn segments_meet(a: &Point, b: &Point, c: &Point, d: &Point) -> bool {
    let d1 = orient(c, d, a);
    let d2 = orient(c, d, b);
    let d3 = orient(a, b, c);
    let d4 = orient(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// Adjacent edges `prev = (a, b)` and `next = (b, c)` overlap beyond their shared vertex when the
/// chain folds back on itself: `c` collinear with `ab` and on the same side of `b` as `a`.
fn folds_back(a: &Point, b: &Point, c: &Point) -> bool {
    orient(a, b, c) == 0.0 && (a - b).dot(&(c - b)) > 0.0
}

/// The first pair of edges `(i, j)`, `i < j`, of the closed chain that meet other than at a shared
/// vertex of neighbours, or `None` for a simple polygon. Edge `i` runs from `v[i]` to `v[i+1]`.
///
/// Edges are sorted by their smallest x and compared only with those whose x-extent overlaps, so
/// the cost is `O(n log n + k)` for `k` overlapping pairs (small for any reasonable polygon).
pub(crate) fn first_crossing(v: &[Point]) -> Option<(usize, usize)> {
    let n = v.len();
    let seg = |i: usize| (&v[i], &v[(i + 1) % n]);
    for i in 0..n {
        let (a, b) = seg(i);
        let c = &v[(i + 2) % n];
        if n > 2 && folds_back(a, b, c) {
            let j = (i + 1) % n;
            return Some((i.min(j), i.max(j)));
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    let xmin = |i: usize| v[i].x.min(v[(i + 1) % n].x);
    let xmax = |i: usize| v[i].x.max(v[(i + 1) % n].x);
    order.sort_by(|&p, &q| xmin(p).total_cmp(&xmin(q)));
    let mut found: Option<(usize, usize)> = None;
    for (pos, &i) in order.iter().enumerate() {
        let hi = xmax(i);
        for &j in &order[pos + 1..] {
            if xmin(j) > hi {
                break;
            }
            let adjacent = (i + 1) % n == j || (j + 1) % n == i;
            if adjacent {
                continue;
            }
            let (a, b) = seg(i);
            let (c, d) = seg(j);
            if segments_meet(a, b, c, d) {
                let pair = (i.min(j), i.max(j));
                found = Some(found.map_or(pair, |f| f.min(pair)));
            }
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(c: &[(f64, f64)]) -> Vec<Point> {
        c.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn a_bow_tie_crosses_itself() {
        let v = pts(&[(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)]);
        assert_eq!(first_crossing(&v), Some((0, 2)));
    }

    #[test]
    fn a_square_and_an_l_shape_are_simple() {
        assert_eq!(
            first_crossing(&pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])),
            None
        );
        let l = pts(&[
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ]);
        assert_eq!(first_crossing(&l), None);
    }

    #[test]
    fn a_vertex_touching_another_edge_is_not_simple() {
        // Vertex 3 at (1, 0) lies on edge 0 from (0,0) to (2,0).
        let v = pts(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (1.0, 0.0), (0.0, 2.0)]);
        assert!(first_crossing(&v).is_some());
    }

    #[test]
    fn a_spike_that_folds_back_is_not_simple() {
        let v = pts(&[(0.0, 0.0), (2.0, 0.0), (1.0, 0.0), (1.0, 1.0)]);
        assert!(first_crossing(&v).is_some());
    }
}
