//! Certified regions ranked by quality: independent contact regions in which every grasp has
//! closure *and* an epsilon of at least a required value, grown from the best grasp of their
//! edges, with a certified lower bound of epsilon over the whole region.
//!
//! A region is a box of three segments (see `polygrasp_region::certify`). Its epsilon lower
//! bound comes from [`crate::bound::lower_bound`] (epsilon is 1-Lipschitz in how far the fingers'
//! moments move) on a cover of the box: boxes are split, smallest bound first, until the
//! smallest bound is within [`LOWER_RESOLUTION`] of the smallest epsilon seen at a box's middle
//! (so the bound is certified and nearly tight) or [`LOWER_BUDGET`] boxes have been evaluated
//! (then it is certified and looser). The growth keeps "every grasp has epsilon >= E" by the
//! same cover, stopped as soon as it is decided either way.
//!
//! Seeds are the best grasps of their edges ([`crate::best()`] on each edge triple, to a gap of
//! [`SEED_GAP`]), not the longest regions: the region about the best grasp is where grasps are
//! good. Regions are ranked by their certified epsilon lower bound, then by their shortest
//! segment.

use crate::bound::{lower_bound, SLACK};
use crate::{best, BestOptions, Hand, Problem};
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, Grasp};
use polygrasp_region::certify::{grow_where, shortest, Region, Setup};
use polygrasp_region::reach::Reach;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// How close the certified lower bound of a region's epsilon gets to the smallest epsilon found
/// in it.
pub const LOWER_RESOLUTION: f64 = 1e-3;
/// The most boxes one lower bound evaluates.
pub const LOWER_BUDGET: usize = 4096;
/// The gap to which a seed is the best grasp of its edges.
pub const SEED_GAP: f64 = 1e-2;
/// Up to this much work (choices of edges, each weighted by [`tuple_work`]), `regions` without
/// `--top` lists every region there is; beyond, the best few (the search itself has no limit:
/// [`crate::region_search`]).
pub const MAX_TRIPLES: usize = 200_000;

/// The work of one choice of edges for `k` fingers relative to three fingers' (its `2^k` corners
/// and longer growth): 1.4, 5.8 and 13 ms a choice for three, four and five frictional fingers
/// on a 16-gon (`regions --time-limit 8`, 2026-12-24, AMD EPYC, 2 cores), so 4 for four fingers
/// and 9 for five.
pub const fn tuple_work(k: usize) -> usize {
    match k {
        0..=3 => 1,
        4 => 4,
        _ => 9,
    }
}

/// Whether every region of `count` choices of edges for `k` fingers is listed by default: their
/// work ([`tuple_work`]) at most [`MAX_TRIPLES`].
pub const fn lists_every_region(count: usize, k: usize) -> bool {
    count.saturating_mul(tuple_work(k)) <= MAX_TRIPLES
}
/// The box budget of a seed's search.
pub const SEED_BOXES: u64 = 20_000;

/// A certified region of `K` fingers (three by default) with its quality.
#[derive(Debug, Clone, PartialEq)]
pub struct QualityRegion<const K: usize = 3> {
    /// The region and its certificate.
    pub region: Region<K>,
    /// A certified lower bound of L1 epsilon over every grasp in it.
    pub epsilon_lower_bound: f64,
    /// The seed grasp's L1 epsilon.
    pub seed_epsilon: f64,
}

/// The smallest L1 epsilon over the box `lo..hi` of the setup's three fingers, bounded: a
/// certified lower bound and an upper one (an epsilon attained in the box). With `stop_below`
/// the search ends as soon as the answer to "is epsilon at least this everywhere" is known.
pub fn epsilon_range<const K: usize>(
    setup: &Setup<K>,
    lo: &[f64; K],
    hi: &[f64; K],
    stop_below: Option<f64>,
) -> (f64, f64) {
    let rho = setup
        .polygon
        .max_radius(&setup.center.unwrap_or_else(|| setup.polygon.centroid()));
    let lengths = setup.edges.map(|e| setup.polygon.edges()[e].length);
    let eval = |lo: [f64; K], hi: [f64; K]| -> Option<Cell<K>> {
        let s: [f64; K] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
        let contacts: Vec<Contact> = (0..K)
            .map(|i| Contact {
                edge: setup.edges[i],
                s: s[i],
                model: setup.models[i],
            })
            .collect();
        let g = Grasp::new(setup.polygon, setup.center, &contacts).ok()?;
        let eps = epsilon_l1(&g);
        let widest = (0..K)
            .map(|i| lengths[i] * 0.5 * (hi[i] - lo[i]) / rho)
            .fold(0.0, f64::max);
        Some(Cell {
            lower: lower_bound(eps, widest),
            eps,
            widest,
            lo,
            hi,
        })
    };
    let Some(first) = eval(*lo, *hi) else {
        return (0.0, 0.0);
    };
    let mut upper = first.eps;
    let mut heap = BinaryHeap::from([first]);
    let mut evaluated = 1;
    while let Some(cell) = heap.peek() {
        let smallest = cell.lower;
        if let Some(e) = stop_below {
            if smallest >= e || upper < e {
                return (smallest, upper);
            }
        }
        if smallest >= upper - LOWER_RESOLUTION || evaluated >= LOWER_BUDGET || cell.widest <= SLACK
        {
            return (smallest, upper);
        }
        let cell = heap.pop().expect("peeked");
        let i = (0..K)
            .max_by(|&a, &b| {
                (lengths[a] * (cell.hi[a] - cell.lo[a]))
                    .total_cmp(&(lengths[b] * (cell.hi[b] - cell.lo[b])))
            })
            .expect("at least one finger");
        let mid = 0.5 * (cell.lo[i] + cell.hi[i]);
        let (mut hi_a, mut lo_b) = (cell.hi, cell.lo);
        hi_a[i] = mid;
        lo_b[i] = mid;
        for (l, h) in [(cell.lo, hi_a), (lo_b, cell.hi)] {
            evaluated += 1;
            match eval(l, h) {
                Some(c) => {
                    upper = upper.min(c.eps);
                    heap.push(c);
                }
                None => return (0.0, upper),
            }
        }
    }
    (0.0, upper)
}

/// Whether every grasp of the box `lo..hi` has epsilon at least `e`, by [`epsilon_range`]'s
/// certified cover: `Some(true)` when its lower bound reaches `e`, `Some(false)` when a grasp of
/// the box is below it, `None` when its budget ends first.
pub fn epsilon_at_least<const K: usize>(
    setup: &Setup<K>,
    lo: &[f64; K],
    hi: &[f64; K],
    e: f64,
) -> Option<bool> {
    let (lower, upper) = epsilon_range(setup, lo, hi, Some(e));
    if lower >= e {
        Some(true)
    } else if upper < e {
        Some(false)
    } else {
        None
    }
}

/// A box of the cover, smallest lower bound first out of the heap.
struct Cell<const K: usize> {
    lower: f64,
    eps: f64,
    widest: f64,
    lo: [f64; K],
    hi: [f64; K],
}

impl<const K: usize> PartialEq for Cell<K> {
    fn eq(&self, other: &Cell<K>) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl<const K: usize> Eq for Cell<K> {}
impl<const K: usize> PartialOrd for Cell<K> {
    fn partial_cmp(&self, other: &Cell<K>) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl<const K: usize> Ord for Cell<K> {
    fn cmp(&self, other: &Cell<K>) -> Ordering {
        other.lower.total_cmp(&self.lower)
    }
}

/// The best grasp on the setup's edges within `reach` (to [`SEED_GAP`]), as a seed: its edge
/// parameters and epsilon.
pub fn best_seed<const K: usize>(setup: &Setup<K>, reach: &Reach) -> Option<([f64; K], f64)> {
    let hand = Hand::new(setup.models.to_vec()).ok()?;
    let problem = Problem::new(setup.polygon.clone(), setup.center, hand)
        .on_edges(&setup.edges)
        .ok()?
        .with_given_reach(reach.clone());
    let options = BestOptions::new(SEED_GAP, SEED_BOXES);
    let found = best(&problem, &options).ok()?;
    let contacts = found.contacts?;
    Some((std::array::from_fn(|i| contacts[i].s), found.epsilon))
}

/// The maximal certified region about `seed` in which every grasp has epsilon at least
/// `min_epsilon` and every place is within `reach`, with its certified epsilon lower bound.
pub fn quality_region<const K: usize>(
    setup: &Setup<K>,
    seed: [f64; K],
    min_epsilon: f64,
    reach: &Reach,
) -> Option<QualityRegion<K>> {
    let accept = |lo: &[f64; K], hi: &[f64; K]| -> Option<bool> {
        if !reach.box_ok(&setup.edges, lo, hi) {
            // Not every place of the box is reachable (the reachable sets are exact).
            return Some(false);
        }
        if min_epsilon <= 0.0 {
            return Some(true);
        }
        epsilon_at_least(setup, lo, hi, min_epsilon)
    };
    let region = grow_where(setup, seed, &accept)?;
    let lo = region.segments.map(|s| s.lo);
    let hi = region.segments.map(|s| s.hi);
    let (mut lower, _) = epsilon_range(setup, &lo, &hi, None);
    if min_epsilon > 0.0 {
        // The growth certified `min_epsilon` on each piece of this box (the cube it began with
        // and each slab a face added), so on the box: a bound the search over the whole box, to
        // a resolution, may not reach again. Keep the better of the two.
        lower = lower.max(min_epsilon);
    }
    let seed_epsilon = epsilon_range(setup, &seed, &seed, None).1;
    Some(QualityRegion {
        region,
        epsilon_lower_bound: lower,
        seed_epsilon,
    })
}

/// Sorts regions best first: by their best grasp's epsilon (the seed's: the best grasp of their
/// edges, to [`SEED_GAP`]), then by shortest segment, then by their edges (regions equal to the
/// last bit). A maximal region reaches where closure (or the required epsilon) ends, so its
/// certified lower bound is that of the edge of the set, about the same for every region: the
/// quality of a region is that of the grasps it is grown about, and its size.
pub fn rank<const K: usize>(
    regions: &mut [QualityRegion<K>],
    setup_polygon: &polygrasp_geometry::Polygon,
) {
    let edges = |r: &QualityRegion<K>| r.region.segments.map(|s| s.edge);
    regions.sort_by(|a, b| {
        b.seed_epsilon
            .total_cmp(&a.seed_epsilon)
            .then_with(|| {
                shortest(&b.region, setup_polygon).total_cmp(&shortest(&a.region, setup_polygon))
            })
            .then_with(|| edges(a).cmp(&edges(b)))
    });
}
