//! The record of `plan`: the moves, or the reason there is no plan.

use serde::Serialize;

/// A finger's place in a plan record.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct StopRecord {
    /// The edge.
    pub edge: usize,
    /// The edge parameter.
    pub s: f64,
}

impl From<polygrasp_region::plan::Stop> for StopRecord {
    fn from(s: polygrasp_region::plan::Stop) -> Self {
        StopRecord {
            edge: s.edge,
            s: s.s,
        }
    }
}

/// One move of a plan record (the contract's `kind`, `finger`, `from`, `to`).
#[derive(Debug, Clone, Serialize)]
pub struct MoveRecord {
    /// `slide`, `lift` or `place`.
    pub kind: &'static str,
    /// The finger, from 1.
    pub finger: usize,
    /// Where the finger was.
    pub from: StopRecord,
    /// Where it is after the move.
    pub to: StopRecord,
    /// The arc length swept (0 for a lift or a place).
    pub swept: f64,
    /// The exact interval licensing the move: the slide set's interval holding the whole
    /// segment, or the closure set's interval holding the placed contact; null for a lift.
    pub interval: Option<[f64; 2]>,
}

/// What `plan` prints.
#[derive(Debug, Clone, Serialize)]
pub struct PlanRecord {
    /// Whether a plan was found.
    pub found: bool,
    /// Why not, when none was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// The moves, in order.
    pub moves: Vec<MoveRecord>,
    /// The total arc length swept.
    pub swept: f64,
    /// The start places, finger 1 first.
    pub start: Vec<StopRecord>,
    /// The goal places.
    pub goal: Vec<StopRecord>,
    /// The wrench every instant applies, when asked for (else closure is kept).
    pub wrench: Option<[f64; 3]>,
    /// How many grasps the search expanded.
    pub expanded: usize,
}

/// Makes the record of a plan.
pub fn plan_record<const K: usize>(
    plan: &polygrasp_region::plan::Plan<K>,
    goal: &[polygrasp_region::plan::Stop; K],
    wrench: Option<[f64; 3]>,
) -> PlanRecord {
    PlanRecord {
        found: plan.found(),
        reason: plan.reason.as_ref().map(|r| r.to_string()),
        moves: plan
            .moves
            .iter()
            .map(|m| MoveRecord {
                kind: m.kind.as_str(),
                finger: m.finger + 1,
                from: m.from.into(),
                to: m.to.into(),
                swept: m.swept,
                interval: m.interval.map(|iv| [iv.lo, iv.hi]),
            })
            .collect(),
        swept: plan.swept,
        start: plan.states[0].iter().map(|&s| s.into()).collect(),
        goal: goal.iter().map(|&s| s.into()).collect(),
        wrench,
        expanded: plan.expanded,
    }
}
