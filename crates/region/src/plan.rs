//! Regrasp planning: from one grasp to another without ever letting go (DESIGN §3), with three
//! fingers (the default) or any number `K` from two to five: finger gaiting.
//!
//! A state is `K` contacts. The moves:
//!
//! - **slide** one finger along its edge. It is frictionless while it slides (the paper's sliding
//!   finger, §3), so the whole closed segment it sweeps must lie in one open interval of its
//!   exact slide set with that model, the others fixed ([`Sweeper::closure_set`]). A frictionless
//!   finger's set lies inside the frictional one's (its one wrench is a positive combination of the
//!   two cone edges), so the grasp keeps closure with the finger's own model at both ends too;
//! - **lift** a finger when the other `K - 1` hold the object by themselves (with three fingers,
//!   two frictional fingers whose connecting line lies inside both cones, the paper's (37), or any
//!   pair the hull test passes), then **place** it anywhere, on any edge, where all `K` have
//!   closure again with its own model. A lift and its place are two moves.
//!
//! Fingers are points that never pass through or land on each other: a slide stops short of
//! another finger on its edge, and a place keeps off the others.
//!
//! With a [`Demand`] every instant must apply that wrench instead of having closure (one more
//! primitive wrench, see [`Demand`]); everything else is the same.
//!
//! **Optimality.** Plans are shortest in moves, then in swept length (the arc length the fingers
//! slide; a lifted finger sweeps nothing). Positions are continuous, so the search runs over a
//! graph built from the exact sets as it goes: a finger stops only at its goal, or a clearance
//! ([`CLEARANCE`], or a quarter of the piece when that is narrower) inside a *cut* of its edge.
//! The cuts of finger `i` on an edge, with the others at their current places or their goals,
//! are the ends of every exact set that finger `i`'s position decides: the closure set (where the
//! others may be placed), the slide sets of the others (where they may slide) and the holds of
//! the fingers left when one other is lifted (where it may be lifted). Between two consecutive cuts
//! nothing that a next move of another finger depends on changes. Pieces in which the same of
//! those sets hold (the same *signature*) offer the others the same next moves, so each signature
//! is one stop: the point of its pieces, a clearance in, nearest to the finger's way from where it
//! is to its goal; a slide skips the signature it starts in (going there changes nothing). The
//! search is A* on (moves, swept length) with the admissible count of moves still needed (one for
//! a finger on its goal's edge, two for a finger that must change edges), so the first plan it
//! completes is optimal over that graph. Intervals and cuts are exact; only the stops are chosen.
//! The finger that moved last is not moved next: two slides in a row are one slide (the others,
//! and so the slide set, are the same), a slide after a place could have been the place, and a
//! lift after a slide could have lifted from where the slide began; so that loses no plan.
//!
//! What this does not promise: a detour whose use appears only after a chain of several other
//! moves (a stop that matters for a finger two moves later, not the next) may be missed, since
//! the cuts are taken with the others where they are or at their goals.
//!
//! **Growth with `K`.** A finger's cuts on an edge come from the sets its place decides with the
//! others at their places or goals: with three fingers every combination of the other two's
//! places (four), each giving the closure set and the two slide sets, and for each of the two
//! that may be lifted the hold of the rest at its two places: at most 16 exact sweeps per finger
//! and edge. With more fingers the others are taken where they are, each alone at its goal, and
//! all at their goals (`K + 1` combinations, not `2^(K-1)`), and likewise for the holds: at most
//! `(K + 1) K + (K - 1) K` sweeps (32 for four fingers, 50 for five), each `O(K^3)` in the
//! wrenches, and so as many cuts. (So with more than three fingers the cuts are fewer than every
//! combination would give: a plan that needs two others at their goals and a third where it is
//! may take an extra move.) A grasp has `K` fingers to move; the stops of a finger
//! are at most one per signature of those sets. The sweep and node budgets ([`MAX_SWEEPS`],
//! [`MAX_NODES`]) bound the whole search whatever `K`.

use crate::reach::Reach;
use crate::set;
use crate::sweep::Sweeper;
use crate::{Interval, RegionError};
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::{ClosureError, Contact, ContactModel, Demand, Grasp};
use polygrasp_geometry::{check_parameter, Point, Polygon};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::rc::Rc;
use thiserror::Error;

/// How far inside a cut a finger stops, in edge parameter (a quarter of the piece when that is
/// narrower): plans stay clear of the boundaries of the exact sets by this much.
pub const CLEARANCE: f64 = 1e-3;

/// Within this of an end of the exact interval licensing a move, the move's end is confirmed by
/// the hull test at the point itself (see `Planner::firm`).
pub const EDGE_CHECK: f64 = 1e-9;

/// The default bound on the number of moves.
pub const DEFAULT_MAX_MOVES: usize = 10;

/// The search gives up after expanding this many grasps.
pub const MAX_EXPANSIONS: usize = 20_000;

/// The most exact sweeps (closure and slide sets computed, not recalled) a search makes: on a
/// polygon of many edges every grasp expanded sweeps every edge, so this, not the expansions,
/// bounds the time (about two seconds) and the memory (the sets recalled, about 250 MB) of a
/// search.
pub const MAX_SWEEPS: usize = 500_000;

/// The most grasps a search keeps (about 100 bytes each).
pub const MAX_NODES: usize = 2_000_000;

/// Where a finger is: an edge and an edge parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// The edge.
    pub edge: usize,
    /// The edge parameter, in `(0, 1)`.
    pub s: f64,
}

/// What a move does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MoveKind {
    /// The finger slides along its edge, frictionless.
    Slide,
    /// The finger leaves the object; the other two hold it.
    Lift,
    /// The lifted finger touches the object again.
    Place,
}

impl MoveKind {
    /// `slide`, `lift` or `place`, as the JSON output names it.
    pub fn as_str(&self) -> &'static str {
        match self {
            MoveKind::Slide => "slide",
            MoveKind::Lift => "lift",
            MoveKind::Place => "place",
        }
    }
}

/// One move of a plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Move {
    /// What it does.
    pub kind: MoveKind,
    /// The finger, from 0.
    pub finger: usize,
    /// Where the finger was (for a lift, where it leaves the object).
    pub from: Stop,
    /// Where it is after the move (for a lift, the same place: it is in the air).
    pub to: Stop,
    /// The arc length swept on the object: the slide's length, 0 for a lift or a place.
    pub swept: f64,
    /// The exact open interval that licenses the move: for a slide, the interval of the finger's
    /// frictionless slide set holding the whole segment; for a place, the interval of the closure
    /// set (the finger's own model) holding the new contact; either cut short at another finger
    /// on the same edge, which no finger passes or lands on. `None` for a lift.
    pub interval: Option<Interval>,
}

/// Why no plan was found.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum NoPlan {
    /// The starting grasp does not hold (has no closure, or cannot apply the wrench asked).
    #[error("the start grasp {}: there is nothing to keep", not_held(*wrench))]
    StartNotHeld {
        /// Whether a wrench was asked for instead of closure.
        wrench: bool,
    },
    /// The goal does not hold (has no closure, or cannot apply the wrench asked).
    #[error("the goal grasp {}: no plan can end there", not_held(*wrench))]
    GoalNotHeld {
        /// Whether a wrench was asked for instead of closure.
        wrench: bool,
    },
    /// A finger must change edges, and no lift is ever possible.
    #[error("finger {finger} must go from edge {from} to edge {to}: sliding never leaves an edge, and {} in any grasp reached, so no finger can be lifted", holders_phrase(*holders))]
    NoLift {
        /// The finger, from 1.
        finger: usize,
        /// Its start edge.
        from: usize,
        /// Its goal edge.
        to: usize,
        /// How many fingers must hold while one is lifted (all but one).
        holders: usize,
    },
    /// Every finger may stay on its edge, but slides cannot connect the grasps and nothing lifts.
    #[error("the fingers' slide sets do not connect the start to the goal, and {} in any grasp reached, so no finger can be lifted", holders_phrase(*holders))]
    Disconnected {
        /// How many fingers must hold while one is lifted (all but one).
        holders: usize,
    },
    /// No plan within the move bound.
    #[error(
        "no plan of at most {max_moves} moves keeps the object held from the start to the goal"
    )]
    TooManyMoves {
        /// The bound.
        max_moves: usize,
    },
    /// The search gave up.
    #[error("the search stopped after {expanded} grasps without reaching the goal")]
    SearchLimit {
        /// How many grasps were expanded.
        expanded: usize,
    },
    /// The search used up its budget of work.
    #[error("the search stopped at its budget ({sweeps} exact sweeps, {nodes} grasps kept, at most {max_sweeps} and {max_nodes}) after expanding {expanded} grasps, without reaching the goal")]
    WorkLimit {
        /// Sweeps made.
        sweeps: usize,
        /// Grasps kept.
        nodes: usize,
        /// The sweep budget, [`MAX_SWEEPS`].
        max_sweeps: usize,
        /// The node budget, [`MAX_NODES`].
        max_nodes: usize,
        /// Grasps expanded.
        expanded: usize,
    },
}

/// "no two fingers hold the object", for the fingers left when one is lifted.
/// What a grasp that does not hold lacks: closure, or the wrench asked for.
fn not_held(wrench: bool) -> &'static str {
    if wrench {
        "cannot apply the wrench"
    } else {
        "has no closure"
    }
}

fn holders_phrase(n: usize) -> String {
    match n {
        1 => "no finger holds the object alone".to_string(),
        n => format!("no {} fingers hold the object", count_word(n)),
    }
}

/// A count of fingers as the messages say it: `one` to `four`, then digits.
///
/// ```
/// assert_eq!(polygrasp_region::plan::count_word(3), "three");
/// assert_eq!(polygrasp_region::plan::count_word(7), "7");
/// ```
pub fn count_word(n: usize) -> String {
    match n {
        1 => "one".to_string(),
        2 => "two".to_string(),
        3 => "three".to_string(),
        4 => "four".to_string(),
        n => n.to_string(),
    }
}

/// A planning problem of `K` fingers (three by default).
#[derive(Debug, Clone)]
pub struct Problem<'a, const K: usize = 3> {
    /// The object.
    pub polygon: &'a Polygon,
    /// The center moments are taken about (the area centroid when `None`); it matters only to a
    /// demand's moment.
    pub center: Option<Point>,
    /// The fingers where they start, with their models (kept throughout, but for the
    /// frictionless slides).
    pub start: [Contact; K],
    /// Where the fingers should end, in the same order.
    pub goal: [Stop; K],
    /// A wrench every instant must apply, instead of closure.
    pub demand: Option<Demand>,
    /// The largest number of moves to consider.
    pub max_moves: usize,
    /// The fingers' size and spacing, when they have one: every place a finger stops at or
    /// slides through is then reachable (its disc clear of the object and of the fingers on the
    /// object, its contact spaced from theirs). `None`: point fingers.
    pub reach: Option<&'a Reach>,
}

/// A plan of `K` fingers (three by default), or why there is none.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan<const K: usize = 3> {
    /// The moves, in order (empty when the start is the goal, or when none was found).
    pub moves: Vec<Move>,
    /// The fingers' places before the first move and after each (a lifted finger is shown
    /// where it left the object).
    pub states: Vec<[Stop; K]>,
    /// The total arc length swept.
    pub swept: f64,
    /// Why there is no plan; `None` when one was found.
    pub reason: Option<NoPlan>,
    /// How many grasps the search expanded.
    pub expanded: usize,
}

impl<const K: usize> Plan<K> {
    /// Whether a plan was found.
    pub fn found(&self) -> bool {
        self.reason.is_none()
    }
}

/// A finger's place, quantised, for recognising a grasp met before: places less than `1e-10`
/// apart in `s` are one place (a start that close to its goal is at its goal).
type Key = (usize, i64);

fn key(p: &Stop) -> Key {
    (p.edge, (p.s * 1e10).round() as i64)
}

fn state_key<const K: usize>(st: &[Stop; K]) -> [Key; K] {
    std::array::from_fn(|f| key(&st[f]))
}

/// A key that is no finger's place: the slots of fingers a set does not depend on.
const ABSENT: Key = (usize::MAX, 0);

/// The sets a finger's place decides for the others (see [`Planner::context`]).
type Context = Rc<Vec<Vec<Interval>>>;

/// Which exact set of finger `i`'s position to compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Mode {
    /// All fingers, own models: the closure set.
    Static,
    /// All fingers, finger `j` frictionless: a slide set (of `i` itself when `j == i`).
    Sliding(usize),
    /// All fingers but `l` (lifted), own models: the hold of the others (with three fingers,
    /// the two-finger hold of `i` and the third).
    Without(usize),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct SetKey<const K: usize> {
    finger: usize,
    edge: usize,
    mode: Mode,
    /// The places of the fingers the set depends on, [`ABSENT`] for the others.
    others: [Key; K],
}

struct Planner<'a, const K: usize> {
    polygon: &'a Polygon,
    reach: Option<&'a Reach>,
    center: Point,
    models: [ContactModel; K],
    demand: Option<Demand>,
    goal: [Stop; K],
    sweeper: Sweeper,
    sets: HashMap<SetKey<K>, Vec<Interval>>,
    contexts: HashMap<(usize, usize, [Key; K]), Context>,
    holds: HashMap<(usize, [Key; K]), bool>,
    lifted: bool,
    /// Exact sweeps made (sets computed, not recalled).
    sweeps: usize,
}

/// The fingers other than `i` of `k`, in order.
fn others(i: usize, k: usize) -> Vec<usize> {
    (0..k).filter(|&f| f != i).collect()
}

/// The places of `fingers` a finger's cuts are taken with: every way of giving each one of its
/// places (`places[f]`: where it is, and its goal), the first finger's choice the outermost, for
/// up to two fingers (three-finger grasps); for more, where they are, each one alone at its goal,
/// and all at their goals (`fingers.len() + 2` ways instead of `2^fingers.len()`).
fn combinations<const K: usize>(
    st: &[Stop; K],
    fingers: &[usize],
    places: &[Vec<Stop>; K],
) -> Vec<[Stop; K]> {
    if fingers.len() > 2 {
        let mut out = vec![*st];
        for &f in fingers {
            if let Some(&goal) = places[f].get(1) {
                let mut one = *st;
                one[f] = goal;
                out.push(one);
            }
        }
        let mut all = *st;
        for &f in fingers {
            all[f] = *places[f].last().expect("a finger has a place");
        }
        if !out.contains(&all) {
            out.push(all);
        }
        return out;
    }
    let mut out = vec![*st];
    for &f in fingers {
        out = out
            .iter()
            .flat_map(|c| {
                places[f].iter().map(move |p| {
                    let mut next = *c;
                    next[f] = *p;
                    next
                })
            })
            .collect();
    }
    out
}

impl<const K: usize> Planner<'_, K> {
    fn grasp(&self, contacts: &[Contact]) -> Result<Grasp, ClosureError> {
        Ok(Grasp::new(self.polygon, Some(self.center), contacts)?.with_demand(self.demand))
    }

    fn verdict(&self, contacts: &[Contact]) -> bool {
        self.grasp(contacts)
            .map(|g| hull::verdict(&g, HULL_TOL) == Verdict::Closure)
            .unwrap_or(false)
    }

    fn contacts(&self, st: &[Stop; K]) -> [Contact; K] {
        std::array::from_fn(|f| Contact {
            edge: st[f].edge,
            s: st[f].s,
            model: self.models[f],
        })
    }

    /// The exact set of finger `i` on `edge` in `mode`, the others at `st`: open intervals
    /// (undecided pieces count as outside).
    fn set(&mut self, i: usize, edge: usize, mode: Mode, st: &[Stop; K]) -> Vec<Interval> {
        // The fingers present beside `i`, in order: all others, or all but a lifted one.
        let present: Vec<usize> = others(i, K)
            .into_iter()
            .filter(|&f| mode != Mode::Without(f))
            .collect();
        let mut others_key = [ABSENT; K];
        for (slot, &f) in others_key.iter_mut().zip(&present) {
            *slot = key(&st[f]);
        }
        let at = SetKey {
            finger: i,
            edge,
            mode,
            others: others_key,
        };
        if let Some(v) = self.sets.get(&at) {
            return v.clone();
        }
        let mut contacts: Vec<Contact> = Vec::with_capacity(K);
        let moving;
        match mode {
            Mode::Without(_) => {
                contacts.push(Contact {
                    edge,
                    s: 0.5,
                    model: self.models[i],
                });
                let all = self.contacts(st);
                contacts.extend(present.iter().map(|&f| all[f]));
                moving = 0;
            }
            Mode::Static | Mode::Sliding(_) => {
                contacts.extend(self.contacts(st));
                contacts[i].edge = edge;
                contacts[i].s = 0.5;
                if let Mode::Sliding(j) = mode {
                    contacts[j].model = ContactModel::Frictionless;
                }
                moving = i;
            }
        }
        self.sweeps += 1;
        let mut intervals = match self.grasp(&contacts) {
            Ok(mut g) => self.sweeper.closure_set(&mut g, moving).intervals,
            Err(_) => Vec::new(),
        };
        if let Some(reach) = self.reach {
            // Only where the finger can be: its disc clear of the object and of the fingers on
            // the object (all but a lifted one), its contact spaced from theirs. Exact intervals.
            intervals = set::intersect(&intervals, reach.allowed(edge));
            for &o in &present {
                intervals =
                    set::subtract(&intervals, &reach.excluded_by(edge, st[o].edge, st[o].s));
            }
        }
        self.sets.insert(at, intervals.clone());
        intervals
    }

    /// The sets finger `i`'s place on `edge` decides for the others, with them at `st` or at
    /// their goals (see the module's doc): the closure set (where the others may be placed), the
    /// slide sets of the others, and the holds of the fingers left when one other is lifted.
    fn context(&mut self, i: usize, edge: usize, st: &[Stop; K]) -> Context {
        let mut at_key = state_key(st);
        at_key[i] = ABSENT;
        let at = (i, edge, at_key);
        if let Some(v) = self.contexts.get(&at) {
            return Rc::clone(v);
        }
        let others = others(i, K);
        let places: [Vec<Stop>; K] = std::array::from_fn(|f| {
            let mut p = vec![st[f]];
            if key(&self.goal[f]) != key(&st[f]) {
                p.push(self.goal[f]);
            }
            p
        });
        let mut out = Vec::new();
        for combo in combinations(st, &others, &places) {
            out.push(self.set(i, edge, Mode::Static, &combo));
            for &j in &others {
                out.push(self.set(i, edge, Mode::Sliding(j), &combo));
            }
        }
        for &lifted in &others {
            let present: Vec<usize> = others.iter().copied().filter(|&f| f != lifted).collect();
            for combo in combinations(st, &present, &places) {
                out.push(self.set(i, edge, Mode::Without(lifted), &combo));
            }
        }
        let out = Rc::new(out);
        self.contexts.insert(at, Rc::clone(&out));
        out
    }

    /// The stops of finger `i` inside the open interval `within` of `edge`: its goal when there,
    /// and one stop for each distinct *signature* among the pieces between consecutive cuts
    /// (which of the [`context`](Planner::context) sets hold the piece): pieces with one
    /// signature offer the other fingers the same next moves. The stop of a signature is the
    /// point, a clearance inside its pieces, nearest to the span from `near.0` to `near.1` (the
    /// finger's place and its goal; the piece's middle when neither is on this edge). A slide
    /// (`from` given) skips the signature of the piece it starts in: going there changes nothing.
    fn stops(
        &mut self,
        i: usize,
        edge: usize,
        within: Interval,
        st: &[Stop; K],
        from: Option<f64>,
    ) -> Vec<f64> {
        let sets = self.context(i, edge, st);
        let mut bounds = vec![within.lo];
        for set in sets.iter() {
            for iv in set {
                for c in [iv.lo, iv.hi] {
                    if within.contains(c) {
                        bounds.push(c);
                    }
                }
            }
        }
        bounds.push(within.hi);
        bounds.sort_by(f64::total_cmp);
        bounds.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);
        let signature = |s: f64| -> u64 {
            sets.iter()
                .enumerate()
                .filter(|(_, set)| set.iter().any(|iv| iv.contains(s)))
                .fold(0, |acc, (n, _)| acc | (1 << n))
        };
        let mut span: Vec<f64> = Vec::new();
        if st[i].edge == edge {
            span.push(st[i].s);
        }
        if self.goal[i].edge == edge {
            span.push(self.goal[i].s);
        }
        let (lo, hi) = match span.as_slice() {
            [] => (f64::NAN, f64::NAN),
            _ => (
                span.iter().copied().fold(f64::INFINITY, f64::min),
                span.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
        };
        let skip = from.map(signature);
        // Per signature: the stop and its distance to the span.
        let mut best: Vec<(u64, f64, f64)> = Vec::new();
        for w in bounds.windows(2) {
            let d = CLEARANCE.min(0.25 * (w[1] - w[0]));
            if d <= 0.0 {
                continue;
            }
            let (a, b) = (w[0] + d, w[1] - d);
            let sig = signature(0.5 * (w[0] + w[1]));
            if Some(sig) == skip {
                continue;
            }
            let (t, dist) = if lo.is_nan() {
                (0.5 * (a + b), 0.0)
            } else {
                let t = lo.max(a).min(hi.min(b).max(a));
                let t = t.clamp(a, b);
                (
                    t,
                    if t < lo {
                        lo - t
                    } else if t > hi {
                        t - hi
                    } else {
                        0.0
                    },
                )
            };
            match best.iter_mut().find(|e| e.0 == sig) {
                Some(e) if dist < e.2 => *e = (sig, t, dist),
                Some(_) => {}
                None => best.push((sig, t, dist)),
            }
        }
        let mut out = Vec::new();
        if self.goal[i].edge == edge && within.contains(self.goal[i].s) {
            out.push(self.goal[i].s);
        }
        out.extend(best.into_iter().map(|e| e.1));
        // Distinct by key, and never the goal's key but at the goal itself: a grasp is known by
        // its key, so a stop a rounding away from the goal would pass for it (the fuzzer found
        // a plan ending 1e-12 off its goal).
        let goal = (self.goal[i].edge == edge).then(|| key(&self.goal[i]).1);
        let mut seen: Vec<i64> = Vec::new();
        out.retain(|&s| {
            let q = key(&Stop { edge, s }).1;
            let new = s > 0.0
                && s < 1.0
                && !seen.contains(&q)
                && from.map(|f| key(&Stop { edge, s: f }).1) != Some(q)
                && (goal != Some(q) || s == self.goal[i].s);
            seen.push(q);
            new
        });
        out
    }

    /// Whether the fingers other than `i` hold the object by themselves.
    fn others_hold(&mut self, i: usize, st: &[Stop; K]) -> bool {
        let mut k = state_key(st);
        k[i] = ABSENT;
        let at = (i, k);
        if let Some(&v) = self.holds.get(&at) {
            return v;
        }
        let c = self.contacts(st);
        let rest: Vec<Contact> = others(i, K).into_iter().map(|f| c[f]).collect();
        let v = self.verdict(&rest);
        self.holds.insert(at, v);
        v
    }

    fn edge_length(&self, edge: usize) -> f64 {
        let e = &self.polygon.edges()[edge];
        (e.b - e.a).norm()
    }

    /// Whether finger `i` at `s` on `edge` is firmly inside the exact interval `within`: beyond
    /// [`EDGE_CHECK`] of its ends, or else confirmed by the hull test at that very point
    /// (frictionless when `sliding`). An interval's ends are roots found in floating point, so a
    /// start or a goal exactly on the boundary of a set may round to either side of it (the
    /// fuzzer found a start at `s = 0.25` with the interval starting at `0.24999999999999997`).
    fn firm(
        &self,
        i: usize,
        edge: usize,
        s: f64,
        within: Interval,
        st: &[Stop; K],
        sliding: bool,
    ) -> bool {
        if s - within.lo > EDGE_CHECK && within.hi - s > EDGE_CHECK {
            return true;
        }
        let mut c = self.contacts(st);
        c[i].edge = edge;
        c[i].s = s;
        if sliding {
            c[i].model = ContactModel::Frictionless;
        }
        self.verdict(&c)
    }

    /// The pieces of `within` free of the other fingers on `edge`: fingers never pass through or
    /// land on each other.
    fn free(&self, i: usize, edge: usize, within: Interval, st: &[Stop; K]) -> Vec<Interval> {
        let mut ends = vec![within.lo];
        let mut inside: Vec<f64> = others(i, K)
            .into_iter()
            .filter(|&j| st[j].edge == edge && within.contains(st[j].s))
            .map(|j| st[j].s)
            .collect();
        inside.sort_by(f64::total_cmp);
        ends.extend(inside);
        ends.push(within.hi);
        ends.windows(2)
            .filter(|w| w[1] > w[0])
            .map(|w| Interval { lo: w[0], hi: w[1] })
            .collect()
    }

    /// Every move (or lift and place) out of `st`, but of finger `last`: moving the finger that
    /// moved last again is never needed (two slides in a row are one slide, since the others
    /// and so the slide set are the same; a slide after a place could have been the place; a
    /// lift after a slide could have lifted from where the slide began).
    fn successors(&mut self, st: &[Stop; K], last: Option<usize>) -> Vec<(Vec<Move>, [Stop; K])> {
        let mut out = Vec::new();
        for i in 0..K {
            if last == Some(i) {
                continue;
            }
            let here = st[i];
            let slide = self.set(i, here.edge, Mode::Sliding(i), st);
            // The interval holding the finger, firmly, cut short at the fingers beside it.
            let within = slide
                .iter()
                .find(|iv| iv.contains(here.s))
                .filter(|&&iv| self.firm(i, here.edge, here.s, iv, st, true))
                .and_then(|&iv| {
                    let pieces = self.free(i, here.edge, iv, st);
                    pieces.into_iter().find(|p| p.contains(here.s))
                });
            if let Some(within) = within {
                let length = self.edge_length(here.edge);
                for t in self.stops(i, here.edge, within, st, Some(here.s)) {
                    if key(&Stop {
                        edge: here.edge,
                        s: t,
                    }) == key(&here)
                        || !self.firm(i, here.edge, t, within, st, true)
                    {
                        continue;
                    }
                    let to = Stop {
                        edge: here.edge,
                        s: t,
                    };
                    let mut next = *st;
                    next[i] = to;
                    let m = Move {
                        kind: MoveKind::Slide,
                        finger: i,
                        from: here,
                        to,
                        swept: (t - here.s).abs() * length,
                        interval: Some(within),
                    };
                    out.push((vec![m], next));
                }
            }
            if !self.others_hold(i, st) {
                continue;
            }
            self.lifted = true;
            for edge in 0..self.polygon.num_edges() {
                let sets = self.set(i, edge, Mode::Static, st);
                let free: Vec<Interval> = sets
                    .iter()
                    .flat_map(|&iv| self.free(i, edge, iv, st))
                    .collect();
                for within in free {
                    for t in self.stops(i, edge, within, st, None) {
                        let to = Stop { edge, s: t };
                        if key(&to) == key(&here) || !self.firm(i, edge, t, within, st, false) {
                            continue;
                        }
                        let mut next = *st;
                        next[i] = to;
                        let lift = Move {
                            kind: MoveKind::Lift,
                            finger: i,
                            from: here,
                            to: here,
                            swept: 0.0,
                            interval: None,
                        };
                        let place = Move {
                            kind: MoveKind::Place,
                            finger: i,
                            from: here,
                            to,
                            swept: 0.0,
                            interval: Some(within),
                        };
                        out.push((vec![lift, place], next));
                    }
                }
            }
        }
        out
    }

    /// The admissible count of moves still needed.
    fn moves_needed(&self, st: &[Stop; K]) -> usize {
        (0..K)
            .map(|f| {
                if key(&st[f]) == key(&self.goal[f]) {
                    0
                } else if st[f].edge == self.goal[f].edge {
                    1
                } else {
                    2
                }
            })
            .sum()
    }
}

/// A node of the search: its priority is (moves + moves still needed, swept length), then the
/// deeper first.
struct Open {
    f: usize,
    moves: usize,
    swept: f64,
    node: usize,
}

impl PartialEq for Open {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // Reversed: the heap pops the smallest.
        other
            .f
            .cmp(&self.f)
            .then(other.swept.total_cmp(&self.swept))
            .then(self.moves.cmp(&other.moves))
            .then(other.node.cmp(&self.node))
    }
}

struct Node<const K: usize> {
    state: [Stop; K],
    parent: Option<usize>,
    via: Vec<Move>,
    moves: usize,
    swept: f64,
}

/// Plans a regrasp (see the module's doc). Errors are bad input: a start contact or goal place
/// that is invalid, a frictional finger without a valid `mu`, or two fingers of the start or the
/// goal at one place.
pub fn plan<const K: usize>(problem: &Problem<K>) -> Result<Plan<K>, RegionError> {
    let polygon = problem.polygon;
    let center = problem.center.unwrap_or_else(|| polygon.centroid());
    // Validates the start contacts (edge, s, mu) with the messages every verb uses.
    Grasp::new(polygon, Some(center), &problem.start)?;
    for (f, g) in problem.goal.iter().enumerate() {
        polygon
            .edge(g.edge)
            .and_then(|_| check_parameter(g.s))
            .map_err(|source| RegionError::Goal {
                finger: f + 1,
                source,
            })?;
    }
    let start_places: [Stop; K] = std::array::from_fn(|f| Stop {
        edge: problem.start[f].edge,
        s: problem.start[f].s,
    });
    for (which, places) in [("start", &start_places), ("goal", &problem.goal)] {
        for a in 0..K {
            for b in a + 1..K {
                if key(&places[a]) == key(&places[b]) {
                    return Err(RegionError::SharedPlace {
                        which,
                        a: a + 1,
                        b: b + 1,
                        edge: places[a].edge,
                        s: places[a].s,
                    });
                }
            }
        }
    }
    if let Some(reach) = problem.reach {
        for (which, places) in [("start", &start_places), ("goal", &problem.goal)] {
            let p: Vec<(usize, f64)> = places.iter().map(|st| (st.edge, st.s)).collect();
            let r = reach.check(&p);
            if !r.reachable {
                return Err(RegionError::Unreachable {
                    which,
                    why: r.describe(reach),
                });
            }
        }
    }
    let mut planner = Planner {
        polygon,
        reach: problem.reach,
        center,
        models: std::array::from_fn(|f| problem.start[f].model),
        demand: problem.demand,
        goal: problem.goal,
        sweeper: Sweeper::new(),
        sets: HashMap::new(),
        contexts: HashMap::new(),
        holds: HashMap::new(),
        lifted: false,
        sweeps: 0,
    };
    let start: [Stop; K] = std::array::from_fn(|f| Stop {
        edge: problem.start[f].edge,
        s: problem.start[f].s,
    });
    let fail = |reason: NoPlan, expanded: usize| Plan {
        moves: Vec::new(),
        states: vec![start],
        swept: 0.0,
        reason: Some(reason),
        expanded,
    };
    let wrench = problem.demand.is_some();
    if !planner.verdict(&planner.contacts(&start)) {
        return Ok(fail(NoPlan::StartNotHeld { wrench }, 0));
    }
    if !planner.verdict(&planner.contacts(&problem.goal)) {
        return Ok(fail(NoPlan::GoalNotHeld { wrench }, 0));
    }
    let goal_key = state_key(&problem.goal);
    let mut nodes = vec![Node {
        state: start,
        parent: None,
        via: Vec::new(),
        moves: 0,
        swept: 0.0,
    }];
    let mut best: HashMap<[Key; K], (usize, f64)> = HashMap::new();
    best.insert(state_key(&start), (0, 0.0));
    let mut open = BinaryHeap::new();
    open.push(Open {
        f: planner.moves_needed(&start),
        moves: 0,
        swept: 0.0,
        node: 0,
    });
    let mut closed: std::collections::HashSet<[Key; K]> = std::collections::HashSet::new();
    let mut expanded = 0;
    while let Some(Open { node, .. }) = open.pop() {
        let st = nodes[node].state;
        let k = state_key(&st);
        if !closed.insert(k) {
            continue;
        }
        if k == goal_key {
            return Ok(finish(&nodes, node, expanded));
        }
        expanded += 1;
        if expanded > MAX_EXPANSIONS {
            return Ok(fail(NoPlan::SearchLimit { expanded }, expanded));
        }
        let (moves, swept) = (nodes[node].moves, nodes[node].swept);
        let last = nodes[node].via.last().map(|m| m.finger);
        for (via, next) in planner.successors(&st, last) {
            let nk = state_key(&next);
            if closed.contains(&nk) {
                continue;
            }
            let m = moves + via.len();
            let f = m + planner.moves_needed(&next);
            if f > problem.max_moves {
                continue;
            }
            let w = swept + via.iter().map(|v| v.swept).sum::<f64>();
            if let Some(&(bm, bw)) = best.get(&nk) {
                if (bm, bw) <= (m, w) {
                    continue;
                }
            }
            best.insert(nk, (m, w));
            nodes.push(Node {
                state: next,
                parent: Some(node),
                via,
                moves: m,
                swept: w,
            });
            open.push(Open {
                f,
                moves: m,
                swept: w,
                node: nodes.len() - 1,
            });
        }
        if planner.sweeps > MAX_SWEEPS || nodes.len() > MAX_NODES {
            let reason = NoPlan::WorkLimit {
                sweeps: planner.sweeps,
                nodes: nodes.len(),
                max_sweeps: MAX_SWEEPS,
                max_nodes: MAX_NODES,
                expanded,
            };
            return Ok(fail(reason, expanded));
        }
    }
    let reason = match (0..K).find(|&f| start[f].edge != problem.goal[f].edge) {
        Some(f) if !planner.lifted => NoPlan::NoLift {
            finger: f + 1,
            from: start[f].edge,
            to: problem.goal[f].edge,
            holders: K - 1,
        },
        None if !planner.lifted => NoPlan::Disconnected { holders: K - 1 },
        _ => NoPlan::TooManyMoves {
            max_moves: problem.max_moves,
        },
    };
    Ok(fail(reason, expanded))
}

fn finish<const K: usize>(nodes: &[Node<K>], last: usize, expanded: usize) -> Plan<K> {
    let mut chain = vec![last];
    let mut n = last;
    while let Some(p) = nodes[n].parent {
        chain.push(p);
        n = p;
    }
    chain.reverse();
    let mut moves = Vec::new();
    let mut states = vec![nodes[chain[0]].state];
    for &n in &chain[1..] {
        let mut st = states[states.len() - 1];
        for m in &nodes[n].via {
            st[m.finger] = m.to;
            moves.push(*m);
            states.push(st);
        }
    }
    Plan {
        swept: moves.iter().map(|m| m.swept).sum(),
        moves,
        states,
        reason: None,
        expanded,
    }
}
