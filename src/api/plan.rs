//! `plan`: a regrasp plan from the scene's grasp to a goal, closure (or a wrench) kept at every
//! instant.

use super::VerbError;
use crate::region::plan::{plan as search, Move, Problem, Stop};
use crate::region::svg::Document;
use crate::region::RegionError;
use crate::scene::Scene;
use serde::Serialize;

/// What `plan` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanRequest {
    /// Each finger's goal (`--to`, one place per finger), and its text for messages.
    pub goal: (Vec<Stop>, String),
    /// A wrench to keep applied instead of closure (`--wrench`).
    pub wrench: Option<[f64; 3]>,
    /// The most moves (`--max-moves`, 1 to 64).
    pub max_moves: usize,
    /// Disc fingers of this radius (`--finger-radius`).
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (`--min-spacing`).
    pub min_spacing: Option<f64>,
    /// No contact closer than this to a vertex, along its edge (`--edge-margin`).
    pub edge_margin: Option<f64>,
    /// The search's work budget (`--max-nodes`, `--max-sweeps`; default today's limits).
    pub budget: crate::region::plan::Budget,
    /// The storyboard's title.
    pub figure: Option<String>,
}

/// Parses a goal `E:S,E:S,...` given to `--to`, one place per finger (the values are checked by
/// the planner, which names the finger).
pub fn parse_goal(text: &str) -> Result<Vec<Stop>, VerbError> {
    let bad = || {
        VerbError::flag(format!(
            "--to {text}: expected E:S,E:S,E:S, an edge and a parameter per finger, e.g. 0:0.5,2:0.5,4:0.5"
        ))
    };
    text.split(',')
        .map(|p| {
            let (e, s) = p.trim().split_once(':').ok_or_else(bad)?;
            Ok(Stop {
                edge: e.trim().parse().map_err(|_| bad())?,
                s: s.trim().parse().map_err(|_| bad())?,
            })
        })
        .collect()
}

/// The plan's record (as `plan --json` prints it) and its storyboard, for a grasp of two to five
/// fingers (finger gaiting: a finger lifts while the others hold).
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::plan::{parse_goal, plan, PlanRequest};
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}, {"edge": 3, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let goal = "0:0.4,1:0.5,3:0.5";
/// let request = PlanRequest {
///     goal: (parse_goal(goal).unwrap(), goal.to_string()),
///     wrench: None,
///     max_moves: 8,
///     finger_radius: None,
///     min_spacing: None,
///     edge_margin: None,
///     budget: Default::default(),
///     figure: None,
/// };
/// let (record, _) = plan(&scene, &request).unwrap();
/// assert!(record.found && record.complete);
/// // One exact sweep is not enough: stopped at the budget, which proves nothing.
/// let tight = PlanRequest {
///     budget: polygrasp::region::plan::Budget { sweeps: 1, ..Default::default() },
///     ..request
/// };
/// let (record, _) = plan(&scene, &tight).unwrap();
/// assert!(!record.found && !record.complete && record.stopped_by == Some("budget"));
/// ```
pub fn plan(scene: &Scene, request: &PlanRequest) -> Result<(PlanRecord, Document), VerbError> {
    if request.max_moves == 0 || request.max_moves > 64 {
        return Err(VerbError::flag(format!(
            "--max-moves: must be from 1 to 64, got {}",
            request.max_moves
        )));
    }
    if let Some(w) = request.wrench {
        super::check_wrench_flag(w)?;
    }
    super::require_fingers(scene, "plan")?;
    let k = scene.contacts.len();
    let (goal, text) = &request.goal;
    if goal.len() != k {
        return Err(VerbError::flag(format!(
            "--to {text}: the goal has {} places, the scene has {k} fingers: give one place per finger",
            goal.len()
        )));
    }
    match k {
        2 => plan_of::<2>(scene, request),
        3 => plan_of::<3>(scene, request),
        4 => plan_of::<4>(scene, request),
        _ => plan_of::<5>(scene, request),
    }
}

/// [`plan`] for `K` fingers: the record and the storyboard.
fn plan_of<const K: usize>(
    scene: &Scene,
    request: &PlanRequest,
) -> Result<(PlanRecord, Document), VerbError> {
    let reach = super::reach_if(
        scene,
        request.finger_radius,
        request.min_spacing,
        request.edge_margin,
    )?;
    let (goal, text) = &request.goal;
    let goal: [Stop; K] = std::array::from_fn(|f| goal[f]);
    let c = &scene.contacts;
    let problem = Problem::<K> {
        polygon: &scene.polygon,
        center: Some(scene.grasp.center()),
        start: std::array::from_fn(|f| c[f]),
        goal,
        demand: request.wrench.map(|w| {
            let [fx, fy, mz] = scene.polygon.given_wrench(w);
            crate::closure::Demand { fx, fy, mz }
        }),
        max_moves: request.max_moves,
        budget: request.budget,
        reach: reach.as_ref(),
    };
    let found = search(&problem).map_err(|e| match e {
        RegionError::Goal { .. }
        | RegionError::SharedPlace { which: "goal", .. }
        | RegionError::Unreachable { which: "goal", .. } => {
            VerbError::flag(format!("--to {text}: {e}"))
        }
        e => VerbError::scene(e),
    })?;
    let title = request.figure.clone().unwrap_or_default();
    let figure = crate::region::svg::plan_figure(
        &problem,
        &found,
        &title,
        request
            .wrench
            .map(|[fx, fy, mz]| crate::closure::Demand { fx, fy, mz })
            .as_ref(),
    );
    Ok((plan_record(&found, &goal, request.wrench), figure))
}

/// What `plan` prints.
#[derive(Debug, Clone, Serialize)]
pub struct PlanRecord {
    /// Whether a plan was found.
    pub found: bool,
    /// Why not, when none was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Whether the search ended by its own criterion: a plan, or a proof there is none within
    /// the moves; false when it stopped at its budget (`--max-nodes`, `--max-sweeps`, or the
    /// grasps it can keep), which proves nothing (exit 3).
    pub complete: bool,
    /// What stopped it early: `"budget"`; absent when complete.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped_by: Option<&'static str>,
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
        complete: !plan.stopped_at_budget(),
        stopped_by: plan.stopped_at_budget().then_some("budget"),
        moves: plan.moves.clone(),
        swept: plan.swept,
        start: plan.states[0].to_vec(),
        goal: goal.to_vec(),
        wrench,
        expanded: plan.expanded,
    }
}
