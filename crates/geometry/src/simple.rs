//! Is a closed vertex chain a simple polygon? A Shamos–Hoey sweep with exact orientation
//! predicates (Shewchuk's adaptive `orient2d`, through the `robust` crate), so that
//! touching and crossing are decided exactly on the given coordinates.

use crate::Point;
use robust::{orient2d, Coord};
use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::ops::Bound::{Excluded, Unbounded};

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

/// A pair of edges `(i, j)`, `i < j`, of the closed chain that meet other than at a shared vertex
/// of neighbours, or `None` for a simple polygon. Edge `i` runs from `v[i]` to `v[i+1]`.
///
/// A Shamos–Hoey sweep, `O(n log n)` on every input: edges enter an ordered set of the edges
/// crossing a vertical sweep line at their left end and leave it at their right end (ends sorted
/// by x, then y; at one point, entries first), and each edge is tested exactly
/// ([`segments_meet`]) against its neighbours in the set when it enters, and its two neighbours
/// against each other when it leaves. Until the first meeting the edges are disjoint, so their
/// order along the sweep line is a consistent order, decided by exact orientations; the first
/// meeting is always between two edges that are neighbours at some event before the sweep
/// passes it, which is why no other pair needs a test. Edges through one point (a vertex
/// shared by more than two edges, a vertex on another edge) are ordered there by their other
/// ends, so two of them that are not neighbours in the chain become neighbours in the set.
pub(crate) fn first_crossing(v: &[Point]) -> Option<(usize, usize)> {
    let n = v.len();
    for i in 0..n {
        let (a, b) = (&v[i], &v[(i + 1) % n]);
        let c = &v[(i + 2) % n];
        if n > 2 && folds_back(a, b, c) {
            let j = (i + 1) % n;
            return Some((i.min(j), i.max(j)));
        }
    }
    let ends: Vec<(Point, Point)> = (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            if (a.x, a.y) <= (b.x, b.y) {
                (a, b)
            } else {
                (b, a)
            }
        })
        .collect();
    // Events: (edge, entering), ordered by point, entries before exits at one point.
    let mut events: Vec<(usize, bool)> = (0..n).flat_map(|i| [(i, true), (i, false)]).collect();
    let at = |&(i, enter): &(usize, bool)| if enter { ends[i].0 } else { ends[i].1 };
    events.sort_by(|x, y| {
        let (p, q) = (at(x), at(y));
        p.x.total_cmp(&q.x)
            .then(p.y.total_cmp(&q.y))
            .then(y.1.cmp(&x.1))
            .then(x.0.cmp(&y.0))
    });
    let meet = |i: usize, j: usize| {
        let adjacent = (i + 1) % n == j || (j + 1) % n == i;
        !adjacent && segments_meet(&ends[i].0, &ends[i].1, &ends[j].0, &ends[j].1)
    };
    let pair = |i: usize, j: usize| Some((i.min(j), i.max(j)));
    // The ordered set's comparisons read the edges from this thread's sweep.
    let saved = SWEEP.replace(ends.clone());
    let mut active: BTreeSet<Active> = BTreeSet::new();
    let mut found = None;
    for &(edge, enter) in &events {
        let me = Active(edge);
        let below = active.range(..me).next_back().map(|a| a.0);
        let above = active.range((Excluded(me), Unbounded)).next().map(|a| a.0);
        if enter {
            if let Some(other) = [below, above]
                .into_iter()
                .flatten()
                .find(|&o| meet(edge, o))
            {
                found = pair(edge, other);
                break;
            }
            active.insert(me);
        } else {
            active.remove(&me);
            if let (Some(b), Some(a)) = (below, above) {
                if meet(a, b) {
                    found = pair(a, b);
                    break;
                }
            }
        }
    }
    SWEEP.set(saved);
    found
}

thread_local! {
    /// The edges of the sweep under way on this thread (left end first), for [`Active`]'s order.
    static SWEEP: RefCell<Vec<(Point, Point)>> = const { RefCell::new(Vec::new()) };
}

/// An edge in the sweep's ordered set, ordered along the sweep line (see [`order`]).
#[derive(Clone, Copy, PartialEq, Eq)]
struct Active(usize);

impl PartialOrd for Active {
    fn partial_cmp(&self, other: &Active) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Active {
    fn cmp(&self, other: &Active) -> Ordering {
        SWEEP.with_borrow(|ends| order(ends, self.0, other.0))
    }
}

/// The order of edges `i` and `j` along the sweep line where both cross it, `Less` when `i` is
/// below: valid while they do not meet, which is all the sweep needs. The edge that starts later
/// is judged against the other's line, by the exact orientation of its left end (of its right
/// end when the left one is on that line).
fn order(ends: &[(Point, Point)], i: usize, j: usize) -> Ordering {
    if i == j {
        return Ordering::Equal;
    }
    let (a, b) = (ends[i], ends[j]);
    let j_later = (b.0.x, b.0.y) >= (a.0.x, a.0.y);
    let ((p0, p1), (q0, q1)) = if j_later { (a, b) } else { (b, a) };
    // (A vertical edge has left the set before an edge starting above it on its line enters:
    // events at one x come in order of y.)
    let mut o = orient(&p0, &p1, &q0);
    if o == 0.0 {
        o = orient(&p0, &p1, &q1);
    }
    if o == 0.0 {
        // Collinear and touching: neighbours either way, and their test reports them.
        return i.cmp(&j);
    }
    // `o > 0`: the later edge is above the earlier one.
    let later_above = o > 0.0;
    if j_later == later_above {
        Ordering::Less
    } else {
        Ordering::Greater
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pair of non-neighbouring edges tested: the quadratic oracle.
    fn brute(v: &[Point]) -> bool {
        let n = v.len();
        for i in 0..n {
            if n > 2 && folds_back(&v[i], &v[(i + 1) % n], &v[(i + 2) % n]) {
                return true;
            }
        }
        (0..n).any(|i| {
            (i + 1..n).any(|j| {
                let adjacent = (i + 1) % n == j || (j + 1) % n == i;
                !adjacent && segments_meet(&v[i], &v[(i + 1) % n], &v[j], &v[(j + 1) % n])
            })
        })
    }

    /// On small integer grids, where collinear edges, vertical edges, vertices on edges and
    /// repeated vertices are common, the sweep finds a meeting exactly when the oracle (every
    /// pair) does, and the pair it names does meet: 200,000 random polygons drawn, the 158,526
    /// without a repeated consecutive vertex (refused before the sweep) compared.
    #[test]
    fn the_sweep_agrees_with_every_pair_on_degenerate_grid_polygons() {
        let mut seed = 0x9e3779b97f4a7c15u64;
        let mut next = |m: u64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed % m
        };
        let (mut simple, mut not) = (0, 0);
        for trial in 0..200_000 {
            let n = 3 + next(8) as usize;
            let side = if trial % 2 == 0 { 4 } else { 9 };
            let v: Vec<Point> = (0..n)
                .map(|_| Point::new(next(side) as f64, next(side) as f64))
                .collect();
            // Repeated consecutive vertices are refused before the sweep; skip them here.
            if (0..n).any(|i| v[i] == v[(i + 1) % n]) {
                continue;
            }
            let expected = brute(&v);
            let got = first_crossing(&v);
            assert_eq!(got.is_some(), expected, "{v:?}: sweep {got:?}");
            if let Some((i, j)) = got {
                let adjacent = (i + 1) % n == j || (j + 1) % n == i;
                let fold = adjacent
                    && (folds_back(&v[i], &v[(i + 1) % n], &v[(i + 2) % n])
                        || folds_back(&v[j], &v[(j + 1) % n], &v[(j + 2) % n]));
                assert!(
                    fold || segments_meet(&v[i], &v[(i + 1) % n], &v[j], &v[(j + 1) % n]),
                    "{v:?}: {i} {j}"
                );
                not += 1;
            } else {
                simple += 1;
            }
        }
        // Of the 200,000 trials, those without a repeated vertex are compared: 158,526, of which
        // 36,194 simple and 122,332 not (the generator is fixed, so the counts are exact).
        assert_eq!(
            (simple, not),
            (36_194, 122_332),
            "(simple, not simple) compared"
        );
    }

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
