//! The record of `plan`: the moves, or the reason there is no plan.

use polygrasp_region::plan::{Move, Stop};
use serde::Serialize;

/// What `plan` prints.
#[derive(Debug, Clone, Serialize)]
pub struct PlanRecord {
    /// Whether a plan was found.
    pub found: bool,
    /// Why not, when none was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// The moves, in order.
    pub moves: Vec<Move>,
    /// The total arc length swept.
    pub swept: f64,
    /// The start places, finger 1 first.
    pub start: Vec<Stop>,
    /// The goal places.
    pub goal: Vec<Stop>,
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
        moves: plan.moves.clone(),
        swept: plan.swept,
        start: plan.states[0].to_vec(),
        goal: goal.to_vec(),
        wrench,
        expanded: plan.expanded,
    }
}
