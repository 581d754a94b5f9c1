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
/// The default largest number of boxes to evaluate.
pub const DEFAULT_MAX_BOXES: u64 = 2_000_000;
/// The most boxes a search may be allowed (a box in the queue takes about 100 bytes).
pub const MAX_BOXES: u64 = 50_000_000;
/// The most edge assignments a search takes on: beyond, give one edge per finger.
pub const MAX_ASSIGNMENTS: u64 = 2_000_000;
/// Boxes split at once, in parallel.
pub const BATCH: usize = 64;

/// How close to get, and how much to spend.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct BestOptions {
    /// Stop when the certified bound is within this of the best epsilon found.
    pub gap: f64,
    /// Stop after evaluating this many boxes.
    pub max_boxes: u64,
}

impl BestOptions {
    /// Stop at `gap`, or after `max_boxes` boxes.
    pub fn new(gap: f64, max_boxes: u64) -> BestOptions {
        BestOptions { gap, max_boxes }
    }
}

impl Default for BestOptions {
    fn default() -> BestOptions {
        BestOptions {
            gap: DEFAULT_GAP,
            max_boxes: DEFAULT_MAX_BOXES,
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
    /// Whether the gap was reached (else the box budget ended the search first).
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
            message: format!("the gap must be a finite number > 0, got {}", options.gap),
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
    let assignments = assignments(problem)?;
    let k = problem.hand().fingers();
    if !problem.hand().can_hold() {
        return Ok(Best {
            contacts: None,
            epsilon: 0.0,
            upper_bound: 0.0,
            boxes: 0,
            assignments: assignments.len() as u64,
            complete: true,
        });
    }
    let rho = problem.polygon().max_radius(&problem.center());
    let search = Search {
        problem,
        assignments: &assignments,
        k,
        rho,
    };
    let mut state = State {
        incumbent: None,
        best_epsilon: 0.0,
        set_aside: 0.0,
        queue: BinaryHeap::new(),
        seq: 0,
        boxes: 0,
    };
    let roots: Vec<Node> = (0..assignments.len())
        .map(|a| Node {
            upper: f64::INFINITY,
            seq: 0,
            assignment: a as u32,
            lo: [0.0; MAX_FINGERS],
            hi: [1.0; MAX_FINGERS],
        })
        .collect();
    let evaluated: Vec<_> = roots.par_iter().map(|n| search.evaluate(n)).collect();
    state.absorb(roots.into_iter().zip(evaluated), options.gap);
    let complete = loop {
        match state.queue.peek() {
            None => break true,
            Some(top) if top.upper <= state.best_epsilon + options.gap => break true,
            _ => {}
        }
        if state.boxes >= options.max_boxes {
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
            batch.push(a);
            batch.push(b);
        }
        let evaluated: Vec<_> = batch.par_iter().map(|n| search.evaluate(n)).collect();
        state.absorb(batch.into_iter().zip(evaluated), options.gap);
    };
    let left = state.queue.peek().map_or(0.0, |n| n.upper);
    let upper_bound = state.best_epsilon.max(state.set_aside).max(left);
    let (contacts, epsilon) = match state.incumbent {
        Some((a, s)) => {
            let places: Vec<(usize, f64)> = (0..k).map(|i| (assignments[a][i], s[i])).collect();
            let contacts = problem.contacts(&places);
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
        assignments: assignments.len() as u64,
        complete,
    })
}

/// The edge assignments to search, one edge per finger each (see the module's doc), or an error
/// when there are more than [`MAX_ASSIGNMENTS`].
pub fn assignments(problem: &Problem) -> Result<Vec<[usize; MAX_FINGERS]>, SynthesisError> {
    let k = problem.hand().fingers();
    let models = problem.hand().models();
    let total: u128 = (0..k).map(|i| problem.domain(i).len() as u128).product();
    let symmetric = problem.anywhere();
    // Interchangeable fingers: the same model, both anywhere.
    let tied = |i: usize, j: usize| symmetric && models[i] == models[j];
    let mut out = Vec::new();
    let mut idx = [0usize; MAX_FINGERS];
    let mut count: u128 = 0;
    'all: loop {
        count += 1;
        let edges: [usize; MAX_FINGERS] =
            std::array::from_fn(|i| if i < k { problem.domain(i)[idx[i]] } else { 0 });
        let canonical = (0..k).all(|j| (0..j).all(|i| !tied(i, j) || edges[i] <= edges[j]));
        if canonical {
            out.push(edges);
            if out.len() as u64 > MAX_ASSIGNMENTS {
                return Err(SynthesisError::TooLarge {
                    message: format!(
                        "more than {MAX_ASSIGNMENTS} assignments of fingers to edges ({total} in all): give one edge per finger with --edges"
                    ),
                });
            }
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
    debug_assert_eq!(count, total);
    Ok(out)
}

/// A box of edge parameters on one assignment, with its upper bound.
#[derive(Debug, Clone, Copy)]
struct Node {
    upper: f64,
    seq: u64,
    assignment: u32,
    lo: [f64; MAX_FINGERS],
    hi: [f64; MAX_FINGERS],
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
    /// The box's upper bound, or `None` when no placement in it is allowed.
    upper: Option<f64>,
}

struct Search<'a> {
    problem: &'a Problem,
    assignments: &'a [[usize; MAX_FINGERS]],
    k: usize,
    rho: f64,
}

impl Search<'_> {
    fn evaluate(&self, node: &Node) -> Evaluation {
        let p = self.problem;
        let edges = &self.assignments[node.assignment as usize];
        let k = self.k;
        let reach = p.reach();
        // Boxes in which nothing is allowed.
        for i in 0..k {
            if !set::meets(reach.allowed(edges[i]), node.lo[i], node.hi[i]) {
                return Evaluation {
                    candidate: None,
                    upper: None,
                };
            }
            if reach.constrains_pairs() {
                for j in 0..i {
                    if reach.pair_never_ok(
                        edges[j],
                        (node.lo[j], node.hi[j]),
                        edges[i],
                        (node.lo[i], node.hi[i]),
                    ) {
                        return Evaluation {
                            candidate: None,
                            upper: None,
                        };
                    }
                }
            }
        }
        let places: Vec<(usize, f64)> = (0..k)
            .map(|i| (edges[i], 0.5 * (node.lo[i] + node.hi[i])))
            .collect();
        let Some(g) = p.grasp(&places) else {
            return Evaluation {
                candidate: None,
                upper: None,
            };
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
            upper: Some(bound.upper),
        }
    }

    /// The two halves of a box, across the finger whose arc in it is longest.
    fn split(&self, node: &Node) -> [Node; 2] {
        let edges = &self.assignments[node.assignment as usize];
        let lengths = self.problem.polygon().edges();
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
    /// The best candidate: its assignment and edge parameters.
    incumbent: Option<(usize, [f64; MAX_FINGERS])>,
    best_epsilon: f64,
    /// The largest bound of a box set aside because it could not beat the best by the gap.
    set_aside: f64,
    queue: BinaryHeap<Node>,
    seq: u64,
    boxes: u64,
}

impl State {
    fn absorb(&mut self, evaluated: impl IntoIterator<Item = (Node, Evaluation)>, gap: f64) {
        let evaluated: Vec<(Node, Evaluation)> = evaluated.into_iter().collect();
        // Candidates first, so that every box of the batch is judged against the best of it.
        for (node, e) in &evaluated {
            self.boxes += 1;
            if let Some(eps) = e.candidate {
                if eps > self.best_epsilon || (self.incumbent.is_none() && eps > 0.0) {
                    self.best_epsilon = eps;
                    let mid = std::array::from_fn(|i| 0.5 * (node.lo[i] + node.hi[i]));
                    self.incumbent = Some((node.assignment as usize, mid));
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
