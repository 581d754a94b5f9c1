//! `polygrasp check`: the verdict, epsilon and configuration, and what else is asked.

use super::fail::{fail, in_file, Fail};
use super::output::emit_record;
use super::scene_file::{load_scene, parse_wrench, read_scene_file, SceneArgs};
use clap::{Args, ValueEnum};
use polygrasp::closure::{EpsilonMetric, Verdict};
use polygrasp::report::Method;
use polygrasp::verb::check::{check, CheckRequest};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Clone, Copy, ValueEnum)]
pub enum MethodArg {
    /// The exact positive-spanning test on the primitive wrenches.
    Hull,
    /// The paper's test: rank 3 and an internal force meeting eq. (2), from Appendix A.
    Paper,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum MetricArg {
    /// Sum of normal forces bounded by 1.
    L1,
    /// Each normal force bounded by 1.
    Linf,
}

impl From<MetricArg> for EpsilonMetric {
    fn from(m: MetricArg) -> Self {
        match m {
            MetricArg::L1 => EpsilonMetric::L1,
            MetricArg::Linf => EpsilonMetric::LInf,
        }
    }
}

/// Flags of `check`.
#[derive(Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The closure test.
    #[arg(long, value_enum, default_value = "hull")]
    pub method: MethodArg,
    /// The Ferrari–Canny epsilon to report.
    #[arg(long, value_enum, default_value = "l1")]
    pub epsilon: MetricArg,
    /// Explain in the paper's terms: the configuration, the equations that apply, each
    /// inequality of eq. (2) with its numbers, and the witness internal force.
    #[arg(long)]
    pub explain: bool,
    /// A task set of wrenches, the vertices of a polytope: a JSON file {"wrenches": [[FX, FY, MZ],
    /// ...]}, moments about the center, the wrenches the fingers must apply. Reports the task
    /// scale: the largest multiple of the set the grasp can apply within epsilon's force bounds.
    #[arg(long, value_name = "FILE.json")]
    pub task: Option<PathBuf>,
    /// A task wrench FX,FY,MZ (repeatable), as --task's entries.
    #[arg(
        long = "task-wrench",
        value_name = "FX,FY,MZ",
        allow_hyphen_values = true
    )]
    pub task_wrenches: Vec<String>,
    /// Also report the metrics beside epsilon: the grasp wrench space's volume, the grasp
    /// matrix's smallest singular value and its isotropy index.
    #[arg(long)]
    pub metrics: bool,
    /// Also report the position tolerance: the largest arc length every finger may move along its
    /// edge, either way, with closure kept everywhere (certified; three contacts).
    #[arg(long)]
    pub tolerance: bool,
    /// The position tolerance keeping L1 epsilon at least E instead of closure.
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    pub tolerance_epsilon: Option<f64>,
    /// Also report the critical coefficient of friction: the least mu, shared by every
    /// frictional contact, with closure (exact: a root of the determinants' cubics in mu).
    #[arg(long)]
    pub critical_mu: bool,
    /// Also say whether disc fingers of this radius can touch the contacts from outside, clear of
    /// the object and of each other.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub finger_radius: Option<f64>,
    /// Also say whether the contact points are at least this far apart.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub min_spacing: Option<f64>,
}

/// Runs `check`: exit 0 with closure, 1 without or at the boundary.
pub fn run(a: CheckArgs) -> Result<ExitCode, Fail> {
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let mut task: Vec<[f64; 3]> = Vec::new();
    if let Some(path) = &a.task {
        task.extend(read_task(path)?);
    }
    for w in &a.task_wrenches {
        task.push(
            parse_wrench(w).map_err(|Fail(m)| fail(m.replacen("--wrench", "--task-wrench", 1)))?,
        );
    }
    let task_name = a.task.as_ref().map_or("--task-wrench".to_string(), |p| {
        format!("--task {}", p.display())
    });
    let request = CheckRequest {
        method: match a.method {
            MethodArg::Hull => Method::Hull,
            MethodArg::Paper => Method::Paper,
        },
        epsilon: a.epsilon.into(),
        explain: a.explain,
        task: (a.task.is_some() || !a.task_wrenches.is_empty()).then_some((task, task_name)),
        metrics: a.metrics,
        tolerance: a.tolerance,
        tolerance_epsilon: a.tolerance_epsilon,
        critical_mu: a.critical_mu,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
    };
    let (record, verdict) = check(&scene, &request).map_err(|e| in_file(&e, &file))?;
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(if verdict == Verdict::Closure {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Reads a task file: `{"wrenches": [[FX, FY, MZ], ...]}`, at least one, finite, within 1e100.
fn read_task(path: &Path) -> Result<Vec<[f64; 3]>, Fail> {
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Task {
        wrenches: Vec<[f64; 3]>,
    }
    let name = path.display();
    let text = read_scene_file(path)?;
    let task: Task = serde_json::from_str(text.trim_start_matches('\u{feff}'))
        .map_err(|e| fail(format!("--task {name}: {e}")))?;
    if task.wrenches.is_empty() {
        return Err(fail(format!(
            "--task {name}: wrenches: the task set has no wrench"
        )));
    }
    for (i, w) in task.wrenches.iter().enumerate() {
        polygrasp::verb::check_wrench(&format!("--task {name}: wrenches[{i}]"), *w)
            .map_err(fail)?;
    }
    Ok(task.wrenches)
}
