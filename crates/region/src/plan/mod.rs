//! Regrasp planning: from one grasp to another without ever letting go (DESIGN §3), with three
//! fingers (the default) or any number `K` from two to five: finger gaiting.
//!
//! A state is `K` contacts. The moves:
//!
//! - **slide** one finger along its edge. It is frictionless while it slides (the paper's sliding
//!   finger, §3), so the whole closed segment it sweeps must lie in one open interval of its
//!   exact slide set with that model, the others fixed ([`Sweeper::closure_set`](crate::sweep::Sweeper::closure_set)). A frictionless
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
use crate::Interval;
use polygrasp_closure::{Contact, Demand};
use polygrasp_geometry::{Point, Polygon};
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

/// The largest `--max-sweeps` accepted: the sets recalled take about 500 bytes a sweep, so
/// about 2 GB at this.
pub const SWEEPS_CEILING: usize = 4_000_000;

/// The largest `--max-nodes` accepted (the grasps kept stay within [`MAX_NODES`] whatever it is).
pub const EXPANSIONS_CEILING: usize = 10_000_000;

/// How much work a search may do before it stops, unfinished: grasps expanded and exact sweeps
/// made (the defaults [`MAX_EXPANSIONS`] and [`MAX_SWEEPS`]). A stop at either is
/// [`NoPlan::SearchLimit`] or [`NoPlan::WorkLimit`], not a proof that no plan exists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    /// Grasps expanded (`--max-nodes`).
    pub expansions: usize,
    /// Exact sweeps made (`--max-sweeps`).
    pub sweeps: usize,
}

impl Default for Budget {
    fn default() -> Budget {
        Budget {
            expansions: MAX_EXPANSIONS,
            sweeps: MAX_SWEEPS,
        }
    }
}

/// Where a finger is: an edge and an edge parameter.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// The edge.
    pub edge: usize,
    /// The edge parameter, in `(0, 1)`.
    pub s: f64,
}

/// What a move does (in JSON, feature `serde`: `slide`, `lift` or `place`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(rename_all = "lowercase")
)]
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

/// One move of a plan; in JSON (feature `serde`) the contract's `kind`, `finger` (counted from
/// 1 there, as everything a person reads), `from`, `to`, and its `swept` length and `interval`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Move {
    /// What it does.
    pub kind: MoveKind,
    /// The finger, an index from 0.
    #[cfg_attr(feature = "serde", serde(serialize_with = "counted_from_one"))]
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

/// A finger index written as people count fingers, from 1.
#[cfg(feature = "serde")]
fn counted_from_one<S: serde::Serializer>(
    finger: &usize,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    serializer.serialize_u64(*finger as u64 + 1)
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
    #[error("finger {} must go from edge {from} to edge {to}: sliding never leaves an edge, and {} in any grasp reached, so no finger can be lifted", finger + 1, holders_phrase(*holders))]
    NoLift {
        /// The finger (an index, from 0; messages count from 1).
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
        /// The sweep budget ([`Budget::sweeps`]).
        max_sweeps: usize,
        /// The most grasps kept, [`MAX_NODES`].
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
    /// The work the search may do ([`Budget::default`]: today's limits).
    pub budget: Budget,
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

    /// Whether the search stopped at its budget (of expansions, sweeps or grasps kept), before
    /// it found a plan or proved there is none.
    pub fn stopped_at_budget(&self) -> bool {
        matches!(
            self.reason,
            Some(NoPlan::SearchLimit { .. } | NoPlan::WorkLimit { .. })
        )
    }
}

mod planner;
mod search;
mod stops;

pub use search::plan;
