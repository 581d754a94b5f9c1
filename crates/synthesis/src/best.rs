//! The grasp of largest L1 epsilon, found by branch and bound, with a certified upper bound.
//!
//! The search space is every assignment of the fingers to edges (each finger's domain; when
//! every finger may go anywhere, fingers with the same model are interchangeable, so only
//! assignments whose edges do not decrease among them are searched) times the box `[0, 1]^k` of
//! their edge parameters. Boxes are kept in a queue by their upper bound ([`crate::bound`]: the
//! support function at the box's middle, widened by how far each finger's moment can move, and
//! the inner radius of the forces alone); the box of largest bound is split in two across the
//! finger whose arc is longest, and each half's middle is a candidate grasp. The search ends when
//! no box's bound exceeds the best epsilon found by more than the gap `T`: then `upper_bound`
//! (the largest bound left, or of a box set aside) is certified, `upper_bound - epsilon <= T`.
//! With disc fingers or a spacing, only candidates that satisfy them count, and a box in which
//! no placement can (a finger's range outside its reachable set, or two fingers' ranges always
//! too close: exact, distances being convex) is dropped.
//!
//! Boxes are processed in batches of [`BATCH`] in parallel, in an order fixed by the queue
//! alone, so the result is the same for any number of threads.
//!
//! **Parts of many edges.** The count of assignments is not the size of the search: beyond
//! [`CHAIN_ABOVE`] assignments, the search starts from one node in which each finger may be
//! anywhere on its domain, a *chain* of consecutive edges, bounded at once by [`crate::chain`]
//! (the support function over every primitive wrench a finger can have on its chain), and splits
//! the chain of largest *spread* (its length over rho plus the turn of the normal inside it, what
//! loosens the bound) where its spread is halved, so that chains are cut at corners first,
//! best-first with the boxes, until every finger has one edge, where the boxes above take over. A chain tuple whose cones leave a
//! half-turn gap is bounded by 0 and dropped whole; interchangeable fingers keep only tuples in
//! which their edges can still be non-decreasing. With `time_limit` the search also stops when
//! the time is up: `complete` is then false and `upper_bound` is the bound certified so far.

use crate::bound::{box_bound, force_bound};
use crate::hand::MAX_FINGERS;
use crate::problem::Problem;
use crate::SynthesisError;
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::Vector;
use polygrasp_region::set;
use rayon::prelude::*;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The default gap between the best epsilon and the certified bound.
pub const DEFAULT_GAP: f64 = 1e-3;
/// The default largest number of boxes to evaluate (about 20 seconds on two cores; the queue
/// of a real outline holds a few hundred thousand of them at most).
pub const DEFAULT_MAX_BOXES: u64 = 20_000_000;
/// The time limit the command line and Python give `best` and `regions` unless told otherwise, in
/// seconds: an anytime answer within a minute on any part (the library's default is none).
pub const DEFAULT_TIME_LIMIT: f64 = 60.0;
/// The most boxes the queue holds (136 bytes each, in [`crate::queue::QUEUE_BYTES`]: 256 MiB,
/// 1,973,790 boxes); the search stops there, incomplete, whatever the budget, and where the
/// memory for them cannot be had.
pub const MAX_QUEUE: usize = crate::queue::max_len::<Node>();
/// The most boxes a search may be allowed (a box in the queue takes about 100 bytes).
pub const MAX_BOXES: u64 = 50_000_000;
/// Boxes split at once, in parallel.
pub const BATCH: usize = 64;
/// Beyond this many edge assignments the search starts from chains (see the module's doc);
/// below, from every assignment, as it always did.
pub const CHAIN_ABOVE: u128 = 20_000;

/// How close to get, and how much to spend.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct BestOptions {
    /// Stop when the certified bound is within this of the best epsilon found.
    pub gap: f64,
    /// Stop after evaluating this many boxes.
    pub max_boxes: u64,
    /// Stop when this much time has passed (checked between batches).
    pub time_limit: Option<std::time::Duration>,
}

impl BestOptions {
    /// A time limit given in seconds, as the command line and Python take it: a number from 0
    /// (exclusive) to 1e9, or the message (after the flag's or keyword's name) saying it is not.
    ///
    /// ```
    /// use polygrasp_synthesis::BestOptions;
    /// assert_eq!(BestOptions::time_limit_of(2.5).unwrap().as_millis(), 2500);
    /// assert!(BestOptions::time_limit_of(-1.0).is_err());
    /// ```
    pub fn time_limit_of(seconds: f64) -> Result<std::time::Duration, String> {
        if seconds.is_finite() && seconds > 0.0 && seconds <= 1e9 {
            Ok(std::time::Duration::from_secs_f64(seconds))
        } else {
            Err(format!(
                "must be a number of seconds from 0 to 1e9, got {seconds}"
            ))
        }
    }

    /// Stop at `gap`, or after `max_boxes` boxes.
    pub fn new(gap: f64, max_boxes: u64) -> BestOptions {
        BestOptions {
            gap,
            max_boxes,
            time_limit: None,
        }
    }
}

impl Default for BestOptions {
    fn default() -> BestOptions {
        BestOptions {
            gap: DEFAULT_GAP,
            max_boxes: DEFAULT_MAX_BOXES,
            time_limit: None,
        }
    }
}

/// The best grasp found and how far it is proven to be from the best there is.
#[derive(Debug, Clone, PartialEq)]
pub struct Best {
    /// The grasp of largest epsilon found, finger 1 first; `None` when no placement with closure
    /// (and within the constraints) was found.
    pub contacts: Option<Vec<Contact>>,
    /// Its L1 epsilon, as `check` computes it (0 when there is none).
    pub epsilon: f64,
    /// A certified upper bound of L1 epsilon over every allowed placement.
    pub upper_bound: f64,
    /// Boxes evaluated.
    pub boxes: u64,
    /// Edge assignments searched.
    pub assignments: u64,
    /// Whether the gap was reached (else the box budget or the time limit ended the search first).
    pub complete: bool,
}

/// Finds the placement of largest L1 epsilon (see the module's doc).
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_synthesis::{best, BestOptions, Hand, Problem};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let problem = Problem::new(square, None, Hand::parse("FF", Some(0.5)).unwrap());
/// let found = best(&problem, &BestOptions::default()).unwrap();
/// assert!(found.complete && found.contacts.is_some());
/// assert!(found.epsilon > 0.0 && found.upper_bound - found.epsilon <= 1e-3);
/// ```
pub fn best(problem: &Problem, options: &BestOptions) -> Result<Best, SynthesisError> {
    if !(options.gap.is_finite() && options.gap > 0.0) {
        return Err(SynthesisError::TooLarge {
            message: format!(
                "the gap must be a finite number > 0, got {}",
                polygrasp_geometry::Short(options.gap)
            ),
        });
    }
    if options.max_boxes == 0 || options.max_boxes > MAX_BOXES {
        return Err(SynthesisError::TooLarge {
            message: format!(
                "the box budget must be from 1 to {MAX_BOXES}, got {}",
                options.max_boxes
            ),
        });
    }
    let roots_needed = first_boxes(problem);
    if options.max_boxes < roots_needed {
        return Err(SynthesisError::TooLarge {
            message: format!(
                "the box budget {} is below the {roots_needed} edge assignments the search starts from, one box each: give at least {roots_needed}",
                options.max_boxes
            ),
        });
    }
    let started = std::time::Instant::now();
    let k = problem.hand().fingers();
    let total: u128 = (0..k).map(|i| problem.domain(i).len() as u128).product();
    let chains = total > CHAIN_ABOVE;
    // Below CHAIN_ABOVE: every canonical assignment, one edge per finger, as the roots.
    let roots: Vec<Node> = if chains {
        let end = std::array::from_fn(|i| {
            if i < k {
                problem.domain(i).len() as u32
            } else {
                1
            }
        });
        vec![Node::root([0; MAX_FINGERS], end)]
    } else {
        assignments(problem)
            .iter()
            .map(|idx| {
                Node::root(
                    std::array::from_fn(|i| idx[i] as u32),
                    std::array::from_fn(|i| idx[i] as u32 + 1),
                )
            })
            .collect()
    };
    let leaf_roots = if chains { 0 } else { roots.len() as u64 };
    if !problem.hand().can_hold() {
        return Ok(Best {
            contacts: None,
            epsilon: 0.0,
            upper_bound: 0.0,
            boxes: 0,
            assignments: leaf_roots,
            complete: true,
        });
    }
    let search = Search {
        problem,
        k,
        rho: problem.rho(),
        spread: (0..k)
            .map(|i| {
                crate::chain::spread_prefix(problem.polygon(), problem.rho(), problem.domain(i))
            })
            .collect(),
        index: if chains {
            crate::chain_index::ChainIndex::new(
                problem.polygon(),
                &problem.center(),
                problem.rho(),
                problem.hand().models(),
            )
        } else {
            None
        },
    };
    let mut state = State {
        incumbent: None,
        best_epsilon: 0.0,
        set_aside: 0.0,
        queue: BinaryHeap::new(),
        seq: 0,
        boxes: 0,
        leaves: leaf_roots,
    };
    let evaluated: Vec<_> = roots.par_iter().map(|n| search.evaluate(n)).collect();
    state.absorb(roots.into_iter().zip(evaluated), options.gap);
    let complete = loop {
        match state.queue.peek() {
            None => break true,
            Some(top) if top.upper <= state.best_epsilon + options.gap => break true,
            _ => {}
        }
        if state.boxes >= options.max_boxes
            || polygrasp_region::interrupt::stop_requested()
            || !crate::queue::make_room(&mut state.queue, 2 * BATCH, MAX_QUEUE)
            || options
                .time_limit
                .is_some_and(|limit| started.elapsed() >= limit)
        {
            break false;
        }
        let mut batch = Vec::with_capacity(2 * BATCH);
        while batch.len() < 2 * BATCH {
            match state.queue.peek() {
                Some(top) if top.upper > state.best_epsilon + options.gap => {}
                _ => break,
            }
            let node = state.queue.pop().expect("peeked");
            let [a, b] = search.split(&node);
            state.leaves += u64::from(a.is_leaf(k) && !node.is_leaf(k));
            state.leaves += u64::from(b.is_leaf(k) && !node.is_leaf(k));
            batch.push(a);
            batch.push(b);
        }
        let evaluated: Vec<_> = batch.par_iter().map(|n| search.evaluate(n)).collect();
        state.absorb(batch.into_iter().zip(evaluated), options.gap);
    };

    let left = state.queue.peek().map_or(0.0, |n| n.upper);
    let upper_bound = state.best_epsilon.max(state.set_aside).max(left);
    let (contacts, epsilon) = match state.incumbent {
        Some(places) => {
            let places = &places[..k];
            let contacts = problem.contacts(places);
            let g = Grasp::new(problem.polygon(), Some(problem.center()), &contacts)
                .expect("a candidate is strictly inside its edges");
            let epsilon = epsilon_l1(&g);
            (Some(contacts), epsilon)
        }
        None => (None, 0.0),
    };
    Ok(Best {
        contacts,
        epsilon,
        upper_bound: upper_bound.max(epsilon),
        boxes: state.boxes,
        assignments: state.leaves,
        complete,
    })
}

/// The boxes a search evaluates before any split, so the least `max_boxes` it can honour: one
/// per edge assignment (below [`CHAIN_ABOVE`] of them), else one (the chains' root).
pub fn first_boxes(problem: &Problem) -> u64 {
    let k = problem.hand().fingers();
    let total: u128 = (0..k).map(|i| problem.domain(i).len() as u128).product();
    if total > CHAIN_ABOVE {
        1
    } else {
        assignments(problem).len() as u64
    }
}

/// The edge assignments to search, one edge per finger each (see the module's doc), as indices
/// into each finger's domain: every one, less those of interchangeable fingers whose edges
/// decrease. The search takes them as its roots below [`CHAIN_ABOVE`], and chains beyond.
pub fn assignments(problem: &Problem) -> Vec<[usize; MAX_FINGERS]> {
    let k = problem.hand().fingers();
    let models = problem.hand().models();
    let symmetric = problem.anywhere();
    // Interchangeable fingers: the same model, both anywhere.
    let tied = |i: usize, j: usize| symmetric && models[i] == models[j];
    let mut out = Vec::new();
    let mut idx = [0usize; MAX_FINGERS];
    'all: loop {
        let edges: [usize; MAX_FINGERS] =
            std::array::from_fn(|i| if i < k { problem.domain(i)[idx[i]] } else { 0 });
        if (0..k).all(|j| (0..j).all(|i| !tied(i, j) || edges[i] <= edges[j])) {
            out.push(idx);
        }
        // The next index, odometer-wise.
        for i in (0..k).rev() {
            idx[i] += 1;
            if idx[i] < problem.domain(i).len() {
                continue 'all;
            }
            idx[i] = 0;
        }
        break;
    }
    out
}

/// Where each finger may be, with the upper bound over it: the edges `first..end` of its domain
/// (indices into it), and on a single edge the box `lo..hi` of its parameter.
#[derive(Debug, Clone, Copy)]
struct Node {
    upper: f64,
    seq: u64,
    first: [u32; MAX_FINGERS],
    end: [u32; MAX_FINGERS],
    lo: [f64; MAX_FINGERS],
    hi: [f64; MAX_FINGERS],
}

impl Node {
    /// A root: finger `i` on the edges `first[i]..end[i]` of its domain, each box `[0, 1]`.
    fn root(first: [u32; MAX_FINGERS], end: [u32; MAX_FINGERS]) -> Node {
        Node {
            upper: f64::INFINITY,
            seq: 0,
            first,
            end,
            lo: [0.0; MAX_FINGERS],
            hi: [1.0; MAX_FINGERS],
        }
    }

    /// Whether every finger has one edge.
    fn is_leaf(&self, k: usize) -> bool {
        (0..k).all(|i| self.end[i] == self.first[i] + 1)
    }
}

impl PartialEq for Node {
    fn eq(&self, other: &Node) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, other: &Node) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Node {
    /// Largest bound first; among equal bounds the older box (a fixed order for any thread
    /// count).
    fn cmp(&self, other: &Node) -> Ordering {
        self.upper
            .total_cmp(&other.upper)
            .then_with(|| other.seq.cmp(&self.seq))
    }
}

/// What the evaluation of a box found.
#[derive(Debug, Clone, Copy)]
struct Evaluation {
    /// Epsilon at the middle, when the middle is an allowed placement.
    candidate: Option<f64>,
    /// That placement: each finger's edge and parameter.
    places: [(usize, f64); MAX_FINGERS],
    /// The box's upper bound, or `None` when no placement in it is allowed.
    upper: Option<f64>,
}

/// A node in which no placement is allowed.
const NONE: Evaluation = Evaluation {
    candidate: None,
    places: [(0, 0.0); MAX_FINGERS],
    upper: None,
};

struct Search<'a> {
    problem: &'a Problem,
    k: usize,
    rho: f64,
    /// The chain bound's trees (searches from chains).
    index: Option<crate::chain_index::ChainIndex>,
    /// Per finger, the running spread along its domain ([`crate::chain::spread_prefix`]).
    spread: Vec<Vec<f64>>,
}

impl Search<'_> {
    /// Interchangeable fingers (the same model, both anywhere) must have non-decreasing edges:
    /// whether some such choice is left in the node.
    fn canonical_possible(&self, node: &Node) -> bool {
        let p = self.problem;
        if !p.anywhere() {
            return true;
        }
        let models = p.hand().models();
        (0..self.k).all(|j| (0..j).all(|i| models[i] != models[j] || node.first[i] < node.end[j]))
    }

    fn evaluate(&self, node: &Node) -> Evaluation {
        if !self.canonical_possible(node) {
            return NONE;
        }
        if !node.is_leaf(self.k) {
            return self.evaluate_chains(node);
        }
        let p = self.problem;
        let edges: [usize; MAX_FINGERS] = std::array::from_fn(|i| {
            if i < self.k {
                p.domain(i)[node.first[i] as usize]
            } else {
                0
            }
        });
        let k = self.k;
        let reach = p.reach();
        // Boxes in which nothing is allowed.
        for i in 0..k {
            if !set::meets(reach.allowed(edges[i]), node.lo[i], node.hi[i]) {
                return NONE;
            }
            if reach.constrains_pairs() {
                for j in 0..i {
                    if reach.pair_never_ok(
                        edges[j],
                        (node.lo[j], node.hi[j]),
                        edges[i],
                        (node.lo[i], node.hi[i]),
                    ) {
                        return NONE;
                    }
                }
            }
        }
        let places: Vec<(usize, f64)> = (0..k)
            .map(|i| (edges[i], 0.5 * (node.lo[i] + node.hi[i])))
            .collect();
        let Some(g) = p.grasp(&places) else {
            return NONE;
        };
        let wrenches = g.primitive_wrenches();
        let w = wrenches.as_slice();
        let mut moves = Vec::with_capacity(w.len());
        let mut forces = Vec::with_capacity(w.len());
        for (i, c) in g.contacts().iter().enumerate() {
            let length = p.polygon().edges()[edges[i]].length;
            let delta = length * 0.5 * (node.hi[i] - node.lo[i]) / self.rho;
            for _ in 0..c.model.num_primitives() {
                moves.push(delta);
            }
        }
        for x in w {
            forces.push(Vector::new(x.x, x.y));
        }
        let bound = box_bound(w, &moves, force_bound(&forces));
        let allowed = places.iter().all(|&(e, s)| reach.is_clear(e, s))
            && (!reach.constrains_pairs()
                || (0..k).all(|i| (0..i).all(|j| reach.pair_ok(places[j], places[i]))));
        Evaluation {
            candidate: allowed.then_some(bound.epsilon),
            places: std::array::from_fn(|i| places.get(i).copied().unwrap_or((0, 0.0))),
            upper: Some(bound.upper),
        }
    }

    /// A node of chains: a certified bound over all of it ([`crate::chain`]) and the epsilon of
    /// its representative grasp (each finger at the middle edge of its chain, at the middle of
    /// its box), when that grasp is allowed.
    fn evaluate_chains(&self, node: &Node) -> Evaluation {
        let p = self.problem;
        let k = self.k;
        let reach = p.reach();
        let mut places = Vec::with_capacity(k);
        for i in 0..k {
            let edges = &p.domain(i)[node.first[i] as usize..node.end[i] as usize];
            if !edges
                .iter()
                .any(|&e| set::meets(reach.allowed(e), node.lo[i], node.hi[i]))
            {
                return NONE;
            }
            places.push((edges[edges.len() / 2], 0.5 * (node.lo[i] + node.hi[i])));
        }
        let grasp = p.grasp(&places);
        let wrenches = grasp.as_ref().map(|g| g.primitive_wrenches());
        let models = p.hand().models();
        let chains: Vec<crate::chain::Chain> = (0..k)
            .map(|i| crate::chain::Chain {
                edges: &p.domain(i)[node.first[i] as usize..node.end[i] as usize],
                lo: node.lo[i],
                hi: node.hi[i],
                model: models[i],
            })
            .collect();
        let upper = crate::chain_index::tuple_bound(
            self.index.as_ref(),
            p.polygon(),
            &p.center(),
            self.rho,
            &chains,
            wrenches.as_ref().map(|w| w.as_slice()),
        );
        let allowed = places.iter().all(|&(e, s)| reach.is_clear(e, s))
            && (!reach.constrains_pairs()
                || (0..k).all(|i| (0..i).all(|j| reach.pair_ok(places[j], places[i]))));
        let candidate = match &grasp {
            Some(g) if allowed => Some(epsilon_l1(g)),
            _ => None,
        };
        Evaluation {
            candidate,
            places: std::array::from_fn(|i| places.get(i).copied().unwrap_or((0, 0.0))),
            upper: Some(upper),
        }
    }

    /// The two halves of a node: of the chain of largest spread where its spread is halved, or
    /// of a box across the finger whose arc in it is longest.
    fn split(&self, node: &Node) -> [Node; 2] {
        let p = self.problem;
        let lengths = p.polygon().edges();
        if !node.is_leaf(self.k) {
            // The chain of largest spread (length over rho plus the normal's turn inside it),
            // cut where its spread is halved: chains are cut at corners first.
            let spread = |i: usize| -> f64 {
                crate::chain::spread(
                    &self.spread[i],
                    p.polygon(),
                    self.rho,
                    p.domain(i),
                    node.first[i] as usize,
                    node.end[i] as usize,
                )
            };
            let longest = (0..self.k)
                .filter(|&i| node.end[i] > node.first[i] + 1)
                .max_by(|&a, &b| spread(a).total_cmp(&spread(b)).then(b.cmp(&a)))
                .expect("a node of chains has one");
            let mid = crate::chain::cut(
                &self.spread[longest],
                node.first[longest] as usize,
                node.end[longest] as usize,
            ) as u32;
            let (mut a, mut b) = (*node, *node);
            a.end[longest] = mid;
            b.first[longest] = mid;
            return [a, b];
        }
        let edges: [usize; MAX_FINGERS] = std::array::from_fn(|i| {
            if i < self.k {
                p.domain(i)[node.first[i] as usize]
            } else {
                0
            }
        });
        let widest = (0..self.k)
            .max_by(|&a, &b| {
                let wa = (node.hi[a] - node.lo[a]) * lengths[edges[a]].length;
                let wb = (node.hi[b] - node.lo[b]) * lengths[edges[b]].length;
                wa.total_cmp(&wb).then(b.cmp(&a))
            })
            .expect("a hand has fingers");
        let mid = 0.5 * (node.lo[widest] + node.hi[widest]);
        let (mut a, mut b) = (*node, *node);
        a.hi[widest] = mid;
        b.lo[widest] = mid;
        [a, b]
    }
}

struct State {
    /// The best candidate: each finger's edge and parameter.
    incumbent: Option<[(usize, f64); MAX_FINGERS]>,
    best_epsilon: f64,
    /// The largest bound of a box set aside because it could not beat the best by the gap.
    set_aside: f64,
    queue: BinaryHeap<Node>,
    seq: u64,
    boxes: u64,
    /// Edge assignments reached (nodes with one edge per finger made).
    leaves: u64,
}

impl State {
    fn absorb(&mut self, evaluated: impl IntoIterator<Item = (Node, Evaluation)>, gap: f64) {
        let evaluated: Vec<(Node, Evaluation)> = evaluated.into_iter().collect();
        // Candidates first, so that every box of the batch is judged against the best of it.
        for (_, e) in &evaluated {
            self.boxes += 1;
            if let Some(eps) = e.candidate {
                if eps > self.best_epsilon || (self.incumbent.is_none() && eps > 0.0) {
                    self.best_epsilon = eps;
                    self.incumbent = Some(e.places);
                }
            }
        }
        for (mut node, e) in evaluated {
            let Some(upper) = e.upper else { continue };
            if upper <= self.best_epsilon + gap {
                self.set_aside = self.set_aside.max(upper);
                continue;
            }
            node.upper = upper;
            self.seq += 1;
            node.seq = self.seq;
            self.queue.push(node);
        }
    }
}
