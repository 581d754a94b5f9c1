//! `check`: the verdict, epsilon and configuration of a scene's grasp, and what is asked beside
//! them (critical friction, position tolerance, task scale, metrics, reach).

use super::VerbError;
use crate::closure::task::{task_scale, ForceBound};
use crate::closure::{CheckOptions, EpsilonMetric, Verdict};
use crate::report::{check_scene, CheckRecord, Method, ReachRecord, ReportError};
use crate::scene::Scene;

/// What `check` is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckRequest {
    /// The closure test (`--method`).
    pub method: Method,
    /// The epsilon's metric (`--epsilon`).
    pub epsilon: EpsilonMetric,
    /// The paper's explanation (`--explain`).
    pub explain: bool,
    /// Task wrenches (`--task`, `--task-wrench`), and the name errors give them.
    pub task: Option<(Vec<[f64; 3]>, String)>,
    /// The metrics beside epsilon (`--metrics`).
    pub metrics: bool,
    /// The position tolerance (`--tolerance`).
    pub tolerance: bool,
    /// The position tolerance keeping epsilon at least this (`--tolerance-epsilon`).
    pub tolerance_epsilon: Option<f64>,
    /// The critical friction (`--critical-mu`).
    pub critical_mu: bool,
    /// Disc fingers of this radius (`--finger-radius`).
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (`--min-spacing`).
    pub min_spacing: Option<f64>,
}

impl Default for CheckRequest {
    fn default() -> CheckRequest {
        CheckRequest {
            method: Method::Hull,
            epsilon: EpsilonMetric::L1,
            explain: false,
            task: None,
            metrics: false,
            tolerance: false,
            tolerance_epsilon: None,
            critical_mu: false,
            finger_radius: None,
            min_spacing: None,
        }
    }
}

/// Checks the scene's grasp: its record (as `check --json` prints it) and its verdict.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::verb::check::{check, CheckRequest};
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 1,
///                "contacts": [{"edge": 0, "s": 0.1}, {"edge": 2, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let request = CheckRequest { critical_mu: true, ..CheckRequest::default() };
/// let (record, _) = check(&scene, &request).unwrap();
/// assert!(record.closure);
/// // The contacts' line makes atan(0.4) with both normals: mu* = 0.4.
/// assert!((record.critical_mu.unwrap().unwrap() - 0.4).abs() < 1e-12);
/// ```
pub fn check(scene: &Scene, request: &CheckRequest) -> Result<(CheckRecord, Verdict), VerbError> {
    super::require_contacts(scene)?;
    let options = CheckOptions::with_metric(request.epsilon);
    let (mut record, report) = check_scene(scene, request.method, &options, request.explain)
        .map_err(|e| match e {
            ReportError::Closure(crate::closure::ClosureError::TooManyContactsForLinf {
                ..
            }) => VerbError::scene(format!("--epsilon linf: {e}")),
            e => VerbError::flag(e),
        })?;
    if let Some(reach) = super::reach_if(scene, request.finger_radius, request.min_spacing)? {
        let places: Vec<(usize, f64)> = scene.contacts.iter().map(|c| (c.edge, c.s)).collect();
        record.reach = Some(ReachRecord::new(&reach, &places));
    }
    if request.metrics {
        record.metrics = Some(crate::closure::metrics::metrics(&scene.grasp));
    }
    if let Some((task, name)) = &request.task {
        let bound = match request.epsilon {
            EpsilonMetric::L1 => ForceBound::L1,
            EpsilonMetric::LInf => ForceBound::LInf,
        };
        let task: Vec<[f64; 3]> = task
            .iter()
            .map(|&w| scene.polygon.given_wrench(w))
            .collect();
        let t = task_scale(&scene.grasp, &task, bound)
            .map_err(|e| VerbError::flag(format!("{name}: {e}")))?;
        record.task_scale = Some(t.scale);
        record.task_limiting = Some(t.limiting + 1);
    }
    if request.tolerance || request.tolerance_epsilon.is_some() {
        if let Some(e) = request.tolerance_epsilon {
            if !(e.is_finite() && e >= 0.0) {
                return Err(VerbError::flag(format!(
                    "--tolerance-epsilon {e}: must be a finite number >= 0"
                )));
            }
        }
        let t = crate::synthesis::tolerance::position_tolerance(
            &scene.polygon,
            &scene.grasp,
            request.tolerance_epsilon,
        )
        .ok_or_else(|| {
            VerbError::scene(format!(
                "--tolerance: the position tolerance covers grasps of three contacts, the scene has {}",
                scene.contacts.len()
            ))
        })?;
        record.position_tolerance = Some(t.delta);
        record.position_tolerance_tight = Some(t.tight);
        record.tolerance_epsilon = request.tolerance_epsilon;
    }
    if request.critical_mu {
        record.critical_mu =
            Some(crate::closure::critical::critical_mu(&scene.polygon, &scene.grasp).value());
    }
    Ok((record, report.verdict))
}
