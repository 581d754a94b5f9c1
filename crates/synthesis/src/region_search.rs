//! The best certified regions of a part of any number of edges, found best-first over *chains*
//! of consecutive edges, without enumerating every choice of edges.
//!
//! A region lies on one edge per finger, and its certified epsilon lower bound (the ranking's key,
//! [`crate::regions`]) is at most the epsilon of any grasp in it, so at most the largest epsilon
//! of any grasp on its edges, so at most the certified bound [`crate::chain::chain_bound`] of any
//! chain tuple that holds those edges. The search keeps chain tuples (finger `i` anywhere on a run
//! of consecutive edges) in a queue by that bound, splits the one of largest bound across its
//! chain of largest spread (as `best` does: corners first), and, when every finger has one edge, grows the region about the
//! best grasp of those edges ([`crate::regions::best_seed`], [`crate::regions::quality_region`]).
//! It stops when no tuple left can beat the `top`-th region found by more than the gap (its bound
//! is at most that region's lower bound plus `gap`): the regions listed are then certified the
//! `top` best to within the gap (no region not listed has a lower bound above the `top`-th's by
//! more than `gap`; with a gap of 0, one could at most tie). Tuples bounded below `min_epsilon`, or by 0 (their cones leave a
//! half-turn gap), or whose fingers' chains are out of reach, are dropped whole.
//!
//! Fingers with the same model are interchangeable: only tuples whose edges do not decrease among
//! them are searched. Two fingers may share an edge (two fingers on one long side of a bar, the
//! grasp a person would use); their region is certified as any other.
//! Tuples are taken in batches of [`BATCH`] in an order fixed by the queue alone, so the answer is
//! the same for any number of threads. With a time limit, the search stops when the time is up:
//! `complete` is then false and `unsearched_bound` bounds what was not searched.

use crate::chain::Chain;
use crate::chain_index::ChainIndex;
use crate::regions::{best_seed, quality_region, rank, QualityRegion};
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::certify::Setup;
use polygrasp_region::reach::Reach;
use polygrasp_region::set;
use rayon::prelude::*;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::collections::HashSet;
use std::time::{Duration, Instant};

/// Chain tuples taken from the queue at once (split or seeded in parallel).
pub const BATCH: usize = 16;
/// The most chain tuples of five fingers the queue holds (96 bytes each in
/// [`crate::queue::QUEUE_BYTES`], 256 MiB: 2,796,202; fewer fingers' tuples are smaller, and as
/// many more fit as fill the same bytes); the search stops there, incomplete, and where the
/// memory for them cannot be had.
pub const MAX_QUEUE: usize = crate::queue::max_len::<Node<{ crate::hand::MAX_FINGERS }>>();
/// The default gap to which the regions listed are certified the best (`best`'s).
pub const DEFAULT_GAP: f64 = crate::best::DEFAULT_GAP;

/// What to find.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// How many regions, best first.
    pub top: usize,
    /// Every grasp of a region has L1 epsilon at least this (0: closure only).
    pub min_epsilon: f64,
    /// The listed regions are the best to within this (see the module's doc; >= 0).
    pub gap: f64,
    /// Stop when this much time has passed (checked between batches).
    pub time_limit: Option<Duration>,
}

/// The regions found, best first, and how far the search went.
#[derive(Debug, Clone, PartialEq)]
pub struct TopRegions<const K: usize> {
    /// At most `top` regions, ranked as [`rank`] does.
    pub regions: Vec<QualityRegion<K>>,
    /// How many regions were grown (the listed ones among them).
    pub found: usize,
    /// Choices of edges whose region was sought.
    pub seeded: u64,
    /// Chain tuples bounded.
    pub bounded: u64,
    /// Whether the search ended by its own criterion (else the time limit ended it).
    pub complete: bool,
    /// A certified upper bound of epsilon over every grasp on a choice of edges not sought, so
    /// of the lower bound of every region not found: 0 when the search is complete and nothing
    /// was left (else the largest bound left).
    pub unsearched_bound: f64,
}

/// Each finger's chain: the edges `first..end` (consecutive numbers).
#[derive(Debug, Clone, Copy)]
struct Node<const K: usize> {
    upper: f64,
    seq: u64,
    first: [usize; K],
    end: [usize; K],
}

impl<const K: usize> Node<K> {
    fn is_leaf(&self) -> bool {
        (0..K).all(|i| self.end[i] == self.first[i] + 1)
    }
}

impl<const K: usize> PartialEq for Node<K> {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl<const K: usize> Eq for Node<K> {}
impl<const K: usize> PartialOrd for Node<K> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl<const K: usize> Ord for Node<K> {
    /// Largest bound first; among equal bounds the older tuple.
    fn cmp(&self, other: &Self) -> Ordering {
        self.upper
            .total_cmp(&other.upper)
            .then_with(|| other.seq.cmp(&self.seq))
    }
}

/// A node's bound and its representative grasp's edges and epsilon (when that is a canonical
/// choice with closure).
type Bounded<const K: usize> = (f64, Option<([usize; K], f64)>);

struct Search<'a, const K: usize> {
    polygon: &'a Polygon,
    models: [ContactModel; K],
    reach: &'a Reach,
    /// The moments' center, given or the centroid.
    c: polygrasp_geometry::Point,
    rho: f64,
    edges: Vec<usize>,
    index: Option<ChainIndex>,
    /// The running spread along the edges ([`crate::chain::spread_prefix`]).
    spread: Vec<f64>,
}

impl<const K: usize> Search<'_, K> {
    /// Whether some choice of edges in the node is canonical: not decreasing among
    /// interchangeable fingers (two fingers may share an edge).
    fn possible(&self, node: &Node<K>) -> bool {
        (0..K).all(|j| {
            (0..j).all(|i| self.models[i] != self.models[j] || node.first[i] < node.end[j])
        })
    }

    /// The node's certified bound and its representative grasp's edges and epsilon (when it is
    /// a canonical choice with closure), or `None` when nothing in the node can hold or be
    /// reached.
    fn bound(&self, node: &Node<K>) -> Option<Bounded<K>> {
        if !self.possible(node) {
            return None;
        }
        for i in 0..K {
            let chain = &self.edges[node.first[i]..node.end[i]];
            if !chain
                .iter()
                .any(|&e| set::meets(self.reach.allowed(e), 0.0, 1.0))
            {
                return None;
            }
        }
        let middle: [usize; K] =
            std::array::from_fn(|i| self.edges[(node.first[i] + node.end[i]) / 2]);
        let contacts: Vec<Contact> = (0..K)
            .map(|i| Contact {
                edge: middle[i],
                s: 0.5,
                model: self.models[i],
            })
            .collect();
        let representative = Grasp::in_frame(self.polygon, self.c, self.rho, &contacts).ok();
        let wrenches = representative.as_ref().map(|g| g.primitive_wrenches());
        let chains: Vec<Chain> = (0..K)
            .map(|i| Chain {
                edges: &self.edges[node.first[i]..node.end[i]],
                lo: 0.0,
                hi: 1.0,
                model: self.models[i],
            })
            .collect();
        let upper = crate::chain_index::tuple_bound(
            self.index.as_ref(),
            self.polygon,
            &self.c,
            self.rho,
            &chains,
            wrenches.as_ref().map(|w| w.as_slice()),
        );
        let leaf = Node {
            first: middle,
            end: middle.map(|e| e + 1),
            ..*node
        };
        let candidate = match &representative {
            Some(g) if self.possible(&leaf) => {
                let eps = epsilon_l1(g);
                (eps > 0.0).then_some((middle, eps))
            }
            _ => None,
        };
        (upper > 0.0).then_some((upper, candidate))
    }

    /// The two halves of a node: its chain of largest spread, cut where the spread is halved
    /// ([`crate::chain::cut`]: corners first).
    fn split(&self, node: &Node<K>) -> [Node<K>; 2] {
        let spread = |i: usize| {
            crate::chain::spread(
                &self.spread,
                self.polygon,
                self.rho,
                &self.edges,
                node.first[i],
                node.end[i],
            )
        };
        let longest = (0..K)
            .filter(|&i| node.end[i] > node.first[i] + 1)
            .max_by(|&a, &b| spread(a).total_cmp(&spread(b)).then(b.cmp(&a)))
            .expect("a node of chains has one");
        let mid = crate::chain::cut(&self.spread, node.first[longest], node.end[longest]);
        let (mut a, mut b) = (*node, *node);
        a.end[longest] = mid;
        b.first[longest] = mid;
        [a, b]
    }
}

/// The `top` best certified regions (see the module's doc); `progress` is called with the
/// number of choices of edges sought so far.
///
/// ```
/// use polygrasp_closure::ContactModel;
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::reach::Reach;
/// use polygrasp_synthesis::region_search::{top_regions, SearchOptions};
/// let v: Vec<[f64; 2]> = (0..6)
///     .map(|i| std::f64::consts::TAU * i as f64 / 6.0)
///     .map(|a| [a.cos(), a.sin()])
///     .collect();
/// let hexagon = Polygon::from_coords(&v).unwrap();
/// let f = ContactModel::Frictional { mu: 0.5 };
/// let options = SearchOptions { top: 2, min_epsilon: 0.0, gap: 0.0, time_limit: None };
/// let found = top_regions(&hexagon, None, [f, f, f], &Reach::points(&hexagon), &options, &|_| {});
/// assert!(found.complete && found.regions.len() == 2);
/// // The two best put two fingers on one side and the third on the opposite side (a better
/// // grasp than one finger on each alternate side), and nothing unsought could beat them.
/// for r in &found.regions {
///     let [a, b, c] = r.region.segments.map(|s| s.edge);
///     assert!((a == b && c == (a + 3) % 6) || (b == c && a == (b + 3) % 6), "{a} {b} {c}");
/// }
/// assert!(found.unsearched_bound <= found.regions[1].seed_epsilon);
/// ```
pub fn top_regions<const K: usize>(
    polygon: &Polygon,
    center: Option<polygrasp_geometry::Point>,
    models: [ContactModel; K],
    reach: &Reach,
    options: &SearchOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> TopRegions<K> {
    let started = Instant::now();
    let n = polygon.num_edges();
    let c = center.unwrap_or_else(|| polygon.centroid());
    let rho = polygon.max_radius(&c);
    let edges: Vec<usize> = (0..n).collect();
    let search = Search {
        polygon,
        models,
        reach,
        c,
        rho,
        spread: crate::chain::spread_prefix(polygon, rho, &edges),
        edges,
        index: ChainIndex::new(polygon, &c, rho, &models),
    };
    let top = options.top.max(1);
    let fingers_can_hold = models.iter().map(|m| m.num_primitives()).sum::<usize>() >= 4;
    let mut found: Vec<QualityRegion<K>> = Vec::new();
    let mut grown = 0usize;
    let mut heap = BinaryHeap::new();
    let mut seq = 0u64;
    let mut bounded = 1u64;
    let root = Node {
        upper: 0.0,
        seq: 0,
        first: [0; K],
        end: [n; K],
    };
    if K <= n && fingers_can_hold {
        if let Some((upper, _)) = search.bound(&root) {
            heap.push(Node { upper, ..root });
        }
    }
    let mut seeded = 0u64;
    let mut sought: HashSet<[usize; K]> = HashSet::new();
    // The best representative grasp of the last batch whose edges were not sought: sought next
    // (a dive: good regions are found early, the threshold rises, and an answer cut short by the
    // time limit holds good regions).
    let mut dive: Option<([usize; K], f64)> = None;
    // A tuple is worth taking when its bound can beat the `top`-th region and reach the floor.
    let threshold = |found: &[QualityRegion<K>]| -> f64 {
        if found.len() >= top {
            found[top - 1].seed_epsilon + options.gap
        } else {
            f64::NEG_INFINITY
        }
    };
    let worth = |upper: f64, found: &[QualityRegion<K>]| {
        upper > threshold(found) && upper >= options.min_epsilon
    };
    let complete = loop {
        match heap.peek() {
            Some(node) if worth(node.upper, &found) => {}
            _ => break true,
        }
        if polygrasp_region::interrupt::stop_requested()
            || !crate::queue::make_room(&mut heap, 2 * BATCH, crate::queue::max_len::<Node<K>>())
            || options
                .time_limit
                .is_some_and(|limit| started.elapsed() >= limit)
        {
            break false;
        }
        let mut batch = Vec::with_capacity(BATCH + 1);
        if let Some((edges, eps)) = dive.take() {
            if worth(eps, &found) && !sought.contains(&edges) {
                batch.push(Node {
                    upper: eps,
                    seq: 0,
                    first: edges,
                    end: edges.map(|e| e + 1),
                });
            }
        }
        while batch.len() < BATCH {
            match heap.peek() {
                Some(node) if worth(node.upper, &found) => batch.push(heap.pop().expect("peeked")),
                _ => break,
            }
        }
        // Each choice of edges is sought once (a dive may have taken it already).
        let mut taken = HashSet::new();
        batch.retain(|node| {
            !node.is_leaf() || (!sought.contains(&node.first) && taken.insert(node.first))
        });
        enum Outcome<const K: usize> {
            Split(Vec<(Node<K>, Option<Bounded<K>>)>),
            Seeded([usize; K], Option<QualityRegion<K>>),
        }
        let outcomes: Vec<Outcome<K>> = batch
            .par_iter()
            .map(|node| {
                if node.is_leaf() {
                    let setup = Setup {
                        polygon,
                        center,
                        edges: node.first,
                        models,
                    };
                    let region = best_seed(&setup, reach).and_then(|(seed, _)| {
                        quality_region(&setup, seed, options.min_epsilon, reach)
                    });
                    Outcome::Seeded(node.first, region)
                } else {
                    Outcome::Split(
                        search
                            .split(node)
                            .into_iter()
                            .map(|child| {
                                let bounded = search.bound(&child);
                                (child, bounded)
                            })
                            .collect(),
                    )
                }
            })
            .collect();
        for outcome in outcomes {
            match outcome {
                Outcome::Split(children) => {
                    for (child, bounded_child) in children {
                        bounded += 1;
                        if let Some((upper, candidate)) = bounded_child {
                            seq += 1;
                            heap.push(Node {
                                upper,
                                seq,
                                ..child
                            });
                            if let Some((edges, eps)) = candidate {
                                if !sought.contains(&edges)
                                    && dive.is_none_or(|(_, best)| eps > best)
                                {
                                    dive = Some((edges, eps));
                                }
                            }
                        }
                    }
                }
                Outcome::Seeded(edges, region) => {
                    seeded += 1;
                    sought.insert(edges);
                    progress(seeded as usize);
                    if let Some(region) = region {
                        grown += 1;
                        found.push(region);
                        rank(&mut found, polygon);
                        found.truncate(top);
                    }
                }
            }
        }
    };
    let unsearched_bound = heap
        .iter()
        .filter(|node| node.upper >= options.min_epsilon)
        .map(|node| node.upper)
        .fold(0.0, f64::max);
    TopRegions {
        regions: found,
        found: grown,
        seeded,
        bounded,
        complete,
        unsearched_bound,
    }
}
