//! `check`: the verdict, epsilon and configuration of a scene's grasp, and what is asked beside
//! them (critical friction, position tolerance, task scale, metrics, reach).

use super::Method;
use super::VerbError;
use crate::closure::task::{task_scale, ForceBound};
use crate::closure::{CheckOptions, CheckReport, ClosureError, EpsilonMetric, Verdict};
use crate::scene::Scene;
use serde::Serialize;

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
    /// No contact closer than this to a vertex, along its edge (`--edge-margin`).
    pub edge_margin: Option<f64>,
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
            edge_margin: None,
        }
    }
}

/// Checks the scene's grasp: its record (as `check --json` prints it) and its verdict.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::check::{check, CheckRequest};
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
    if let Some(reach) = super::reach_if(
        scene,
        request.finger_radius,
        request.min_spacing,
        request.edge_margin,
    )? {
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
        // With closure the scale is positive; where it holds by a margin below the rounding of
        // the unit normals the wrench set on rounded wrenches may touch the origin: reported as
        // the smallest positive float, as epsilon is.
        let scale = if record.closure {
            t.scale.max(f64::MIN_POSITIVE)
        } else {
            t.scale
        };
        record.task_scale = Some(scale);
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
            request.edge_margin.unwrap_or(0.0),
        )
        .ok_or_else(|| {
            VerbError::scene(format!(
                "--tolerance: the position tolerance covers grasps of three contacts, the scene has {}",
                scene.contacts.len()
            ))
        })?;
        record.position_tolerance = Some(t.delta);
        record.position_tolerance_tight = Some(t.tight);
        record.position_tolerance_upper = Some(t.upper);
        record.position_tolerance_counterexample = t.counterexample.map(|c| c.to_vec());
        record.tolerance_epsilon = request.tolerance_epsilon;
    }
    if request.critical_mu {
        record.critical_mu =
            Some(crate::closure::critical::critical_mu(&scene.polygon, &scene.grasp).value());
    }
    Ok((record, report.verdict))
}

/// The paper's analysis of a grasp, as reported by `--explain`.
#[derive(Debug, Clone, Serialize)]
pub struct ExplainRecord {
    /// The paper's test's own verdict.
    pub verdict: &'static str,
    /// The models as the paper's letters (`FNN`, ...).
    pub combination: String,
    /// The equations that apply.
    pub equations: Vec<&'static str>,
    /// The pivot columns of `W` and the appendix formula they amount to.
    pub pivots: String,
    /// The free parameters `k` of the internal forces.
    pub parameters: usize,
    /// The best normalised margin of eq. (2) over them.
    pub margin: f64,
    /// The witness internal force per finger (`a_h`, `d_h`), largest `a_h` 1.
    pub witness: Option<Vec<WitnessRecord>>,
    /// Eq. (2) at the witness, or at the best try.
    pub inequalities: Vec<InequalityRecord>,
    /// Why not, when there is no closure.
    pub reason: Option<String>,
}

/// One finger's share of the witness internal force.
#[derive(Debug, Clone, Serialize)]
pub struct WitnessRecord {
    /// The finger, from 1.
    pub finger: usize,
    /// The normal component `a_h`.
    pub a_h: f64,
    /// The tangential component `d_h`.
    pub d_h: f64,
}

/// One inequality of eq. (2), evaluated.
#[derive(Debug, Clone, Serialize)]
pub struct InequalityRecord {
    /// In the paper's symbols.
    pub inequality: String,
    /// Left side.
    pub lhs: f64,
    /// Right side.
    pub rhs: f64,
    /// Whether it holds.
    pub holds: bool,
}

/// Makes the record of the paper's analysis.
pub fn explain_record(p: &polygrasp_closure::paper::PaperReport) -> ExplainRecord {
    ExplainRecord {
        verdict: p.verdict.as_str(),
        combination: p.combination.clone(),
        equations: p.equations.clone(),
        pivots: p.pivots.clone(),
        parameters: p.parameters,
        margin: p.margin,
        witness: p.witness.as_ref().map(|w| {
            w.iter()
                .enumerate()
                .map(|(i, &(a_h, d_h))| WitnessRecord {
                    finger: i + 1,
                    a_h,
                    d_h,
                })
                .collect()
        }),
        inequalities: p
            .inequalities
            .iter()
            .map(|q| InequalityRecord {
                inequality: q.text.clone(),
                lhs: q.lhs,
                rhs: q.rhs,
                holds: q.holds,
            })
            .collect(),
        reason: p.reason.clone(),
    }
}

/// One contact as reported.
#[derive(Debug, Clone, Serialize)]
pub struct ContactRecord {
    /// Finger number, from 1.
    pub finger: usize,
    /// The edge.
    pub edge: usize,
    /// The edge parameter.
    pub s: f64,
    /// The contact point.
    pub point: [f64; 2],
    /// The inward unit normal.
    pub normal: [f64; 2],
    /// `frictional` or `frictionless`.
    pub model: &'static str,
    /// The coefficient of friction (`null` when frictionless).
    pub mu: Option<f64>,
}

/// The result of `check` for one scene (and of one good `batch` line).
#[derive(Debug, Clone, Serialize)]
pub struct CheckRecord {
    /// The batch line's `id`, echoed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub id: Option<Box<serde_json::value::RawValue>>,
    /// The scene's name.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// `closure`, `no-closure` or `boundary`.
    pub status: &'static str,
    /// Whether the status is `closure`.
    pub closure: bool,
    /// With `boundary`: the move that shows it (no closure at the grasp as written, closure after
    /// an arbitrarily small move of the named fingers or rise of `mu`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_reason: Option<String>,
    /// Ferrari–Canny epsilon; 0 without closure.
    pub epsilon: f64,
    /// `l1` or `linf`.
    pub epsilon_metric: &'static str,
    /// The configuration class of three contacts (`null` otherwise).
    pub configuration: Option<&'static str>,
    /// The normal force focus, or the modified one, where the class defines it.
    pub focus: Option<[f64; 2]>,
    /// The test that decided: `hull`.
    pub method: &'static str,
    /// The point moments are taken about.
    pub center: [f64; 2],
    /// The characteristic length torques are divided by.
    pub rho: f64,
    /// The contacts, finger 1 first.
    pub contacts: Vec<ContactRecord>,
    /// The paper's analysis, with `--explain`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub explain: Option<ExplainRecord>,
    /// Whether disc fingers (`--finger-radius`) and a spacing (`--min-spacing`) can be placed
    /// so, when asked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reach: Option<ReachRecord>,
    /// The critical coefficient of friction, when asked (`--critical-mu`): `0` when any
    /// `mu > 0` gives closure, `null` when none up to `1e6` does.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_mu: Option<Option<f64>>,
    /// The certified position tolerance, when asked (`--tolerance`, `--tolerance-epsilon`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub position_tolerance: Option<f64>,
    /// Whether `position_tolerance_upper` is within 1% above the tolerance (which is then within
    /// 1% of the true one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub position_tolerance_tight: Option<bool>,
    /// The smallest misplacement found to fail: some grasp with each finger within this of its
    /// place has no closure (or an epsilon below the one kept), so the true tolerance is below
    /// it; `null` when nothing up to the longest edge fails (the whole edges hold).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub position_tolerance_upper: Option<Option<f64>>,
    /// That grasp's contacts' `s` (finger 1 first), when what fails is closure.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub position_tolerance_counterexample: Option<Vec<f64>>,
    /// The epsilon the tolerance keeps (`--tolerance-epsilon`); closure when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerance_epsilon: Option<f64>,
    /// The largest multiple of the task set the grasp can apply within epsilon's force bounds,
    /// when a task is given (`--task`, `--task-wrench`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub task_scale: Option<f64>,
    /// The task wrench (from 1) that limits the task scale.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub task_limiting: Option<usize>,
    /// The quality metrics beside epsilon, when asked (`--metrics`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub metrics: Option<crate::closure::metrics::Metrics>,
}

/// Whether the contacts are reachable by disc fingers of a radius, spaced at least so far.
#[derive(Debug, Clone, Serialize)]
pub struct ReachRecord {
    /// The finger radius.
    pub finger_radius: f64,
    /// The smallest spacing of the contact points.
    pub min_spacing: f64,
    /// The edge margin (`--edge-margin`; 0 for none).
    pub edge_margin: f64,
    /// Whether every condition holds, and which fail.
    #[serde(flatten)]
    pub reachability: polygrasp_region::reach::Reachability,
    /// The same in words.
    #[serde(skip)]
    pub words: String,
}

impl ReachRecord {
    /// The reachability of `places` by `reach`.
    pub fn new(reach: &polygrasp_region::reach::Reach, places: &[(usize, f64)]) -> ReachRecord {
        let reachability = reach.check(places);
        ReachRecord {
            finger_radius: reach.radius(),
            min_spacing: reach.spacing(),
            edge_margin: reach.edge_margin(),
            words: reachability.describe(reach),
            reachability,
        }
    }
}

/// What can stop a check.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ReportError {
    /// The paper's test was asked of a grasp it does not cover.
    #[error("the paper's test (--method paper, --explain) covers two or three contacts, the grasp has {found}: use --method hull")]
    PaperNeedsThreeContacts {
        /// How many contacts there are.
        found: usize,
    },
    /// The closure crate refused.
    #[error(transparent)]
    Closure(#[from] ClosureError),
}

/// The most contacts the paper's test covers (its families of internal forces have at most
/// three parameters).
pub const PAPER_MAX_CONTACTS: usize = 3;

/// Checks a scene's grasp by `method` and makes its record; with `explain`, the paper's analysis
/// too. The paper's test covers up to [`PAPER_MAX_CONTACTS`] contacts.
pub fn check_scene(
    scene: &Scene,
    method: Method,
    options: &CheckOptions,
    explain: bool,
) -> Result<(CheckRecord, CheckReport), ReportError> {
    let m = scene.grasp.contacts().len();
    if (method == Method::Paper || explain) && m > PAPER_MAX_CONTACTS {
        return Err(ReportError::PaperNeedsThreeContacts { found: m });
    }
    let mut report = crate::closure::check(&scene.grasp, options)?;
    let paper = (method == Method::Paper || explain)
        .then(|| polygrasp_closure::paper::paper_check(&scene.grasp));
    if method == Method::Paper {
        let v = paper
            .as_ref()
            .expect("computed for the paper's method")
            .verdict;
        if v == polygrasp_closure::Verdict::NoClosure {
            report.epsilon = 0.0;
        }
        report.verdict = v;
    }
    let g = &scene.grasp;
    // Points and vectors in the file's frame (a clockwise file is computed on as its mirror).
    let given = |p: crate::geometry::Point| {
        let q = scene.polygon.given_point(p);
        [q.x, q.y]
    };
    let given_vector = |v: crate::geometry::Vector| {
        let w = scene.polygon.given_vector(v);
        [w.x, w.y]
    };
    let contacts = g
        .contacts()
        .iter()
        .enumerate()
        .map(|(i, c)| ContactRecord {
            finger: i + 1,
            edge: c.edge,
            s: c.s,
            point: given(c.point),
            normal: given_vector(c.normal),
            model: c.model.name(),
            mu: c.model.mu(),
        })
        .collect();
    let record = CheckRecord {
        id: scene.id.clone(),
        name: scene.name.clone(),
        status: report.verdict.as_str(),
        closure: report.verdict.is_closure(),
        boundary_reason: (report.verdict == crate::closure::Verdict::Boundary)
            .then(|| crate::closure::input::boundary_move(g))
            .flatten()
            .map(|m| m.to_string()),
        epsilon: report.epsilon,
        epsilon_metric: report.metric.name(),
        configuration: report.configuration.map(|c| c.name()),
        focus: report.configuration.and_then(|c| c.focus()).map(given),
        method: method.name(),
        center: given(g.center()),
        rho: g.rho(),
        contacts,
        explain: if explain {
            paper.as_ref().map(explain_record)
        } else {
            None
        },
        reach: None,
        critical_mu: None,
        position_tolerance: None,
        position_tolerance_tight: None,
        position_tolerance_upper: None,
        position_tolerance_counterexample: None,
        tolerance_epsilon: None,
        metrics: None,
        task_scale: None,
        task_limiting: None,
    };
    Ok((record, report))
}
