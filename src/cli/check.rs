//! `polygrasp check`: the verdict, epsilon and configuration, and what else is asked.

use super::fail::{fail, in_file, Fail};
use super::output::emit_record;
use super::output::Text;
use super::scene_file::{load_scene, parse_wrench, read_scene_file, SceneArgs};
use clap::{Args, ValueEnum};
use polygrasp::api::check::{check, CheckRequest};
use polygrasp::api::check::{CheckRecord, ExplainRecord, ReachRecord};
use polygrasp::api::Method;
use polygrasp::closure::{EpsilonMetric, Verdict};
use polygrasp::geometry::Short;
use std::fmt::Write as _;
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
    /// No contact closer than D to a vertex, along its edge (a finger cannot stand on a
    /// corner): also say whether the contacts keep it, and keep --tolerance's cube to it.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub edge_margin: Option<f64>,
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
        edge_margin: a.edge_margin,
    };
    let (record, verdict) = check(&scene, &request).map_err(|e| in_file(&e, &file))?;
    emit_record(a.scene.json, &record)?;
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
        polygrasp::api::check_wrench(&format!("--task {name}: wrenches[{i}]"), *w).map_err(fail)?;
    }
    Ok(task.wrenches)
}

impl Text for ReachRecord {
    fn text(&self) -> String {
        format!(
            "  reach          {} (finger radius {}, spacing {})\n",
            self.words,
            polygrasp::geometry::Short(self.finger_radius),
            polygrasp::geometry::Short(self.min_spacing)
        )
    }
}

impl Text for ExplainRecord {
    fn text(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "explain (the paper's test: {}), models {}",
            self.verdict, self.combination
        );
        for e in &self.equations {
            let _ = writeln!(out, "  {e}");
        }
        let _ = writeln!(
            out,
            "  null space of W from pivots {}: {} parameter{} k",
            self.pivots,
            self.parameters,
            if self.parameters == 1 { "" } else { "s" }
        );
        let _ = writeln!(out, "  best margin of eq. (2) over k: {:.6e}", self.margin);
        for q in &self.inequalities {
            let _ = writeln!(
                out,
                "    {:<22} {:>12.6} vs {:>12.6}  {}",
                q.inequality,
                q.lhs,
                q.rhs,
                if q.holds { "holds" } else { "fails" }
            );
        }
        if let Some(w) = &self.witness {
            let parts: Vec<String> = w
                .iter()
                .map(|f| {
                    format!(
                        "(a_h{0}, d_h{0}) = ({1:.6}, {2:.6})",
                        f.finger, f.a_h, f.d_h
                    )
                })
                .collect();
            let _ = writeln!(out, "  witness internal force: {}", parts.join(", "));
        }
        if let Some(r) = &self.reason {
            let _ = writeln!(out, "  {r}");
        }
        out
    }
}

impl Text for CheckRecord {
    fn text(&self) -> String {
        let mut out = String::new();
        let title = self.name.as_deref().unwrap_or("grasp");
        let _ = writeln!(out, "{title}: {}", self.status);
        if let Some(why) = &self.boundary_reason {
            let _ = writeln!(out, "  boundary       no closure here, but {why}");
        }
        let _ = writeln!(
            out,
            "  epsilon        {:.6} ({})",
            self.epsilon,
            self.epsilon_metric.to_uppercase()
        );
        if let Some(c) = self.configuration {
            match self.focus {
                Some([x, y]) => {
                    let label = if c == "normal-force-focus" {
                        "focus"
                    } else {
                        "modified focus"
                    };
                    let _ = writeln!(out, "  configuration  {c}, {label} ({x:.6}, {y:.6})");
                }
                None => {
                    let _ = writeln!(out, "  configuration  {c}");
                }
            }
        }
        let _ = writeln!(out, "  method         {}", self.method);
        let _ = writeln!(
            out,
            "  moments about  ({:.6}, {:.6}), torques over rho = {:.6}",
            self.center[0], self.center[1], self.rho
        );
        let _ = writeln!(out, "  contacts");
        for c in &self.contacts {
            let model = match c.mu {
                Some(mu) => format!("frictional, mu {mu}"),
                None => "frictionless".to_string(),
            };
            let _ = writeln!(
                out,
                "    {}  edge {}  s {}  point ({:.6}, {:.6})  normal ({:.6}, {:.6})  {model}",
                c.finger,
                c.edge,
                Short(c.s),
                c.point[0],
                c.point[1],
                c.normal[0],
                c.normal[1]
            );
        }
        if let Some(r) = &self.reach {
            out.push_str(&r.text());
        }
        if let Some(delta) = self.position_tolerance {
            let what = match self.tolerance_epsilon {
                Some(e) => format!("epsilon at least {e}"),
                None => "closure".to_string(),
            };
            let bound = match self.position_tolerance_upper {
                Some(Some(u)) if self.position_tolerance_tight == Some(true) => {
                    format!("within 1% of the largest: a grasp {u:.6} away fails")
                }
                Some(Some(u)) => format!("the largest is below {u:.6}, where a grasp fails"),
                _ => "the whole edges hold".to_string(),
            };
            let _ = writeln!(
                out,
                "  tolerance      {delta:.6} (each finger anywhere within {delta:.6} of its place along its edge: {what}; certified, {bound})"
            );
        }
        if let (Some(t), Some(k)) = (self.task_scale, self.task_limiting) {
            let _ = writeln!(
                out,
                "  task scale     {t:.6} (every wrench of {t:.6} times the task set can be applied, {} force bounds; limited by task wrench {k})",
                self.epsilon_metric.to_uppercase()
            );
        }
        if let Some(m) = &self.metrics {
            let _ = writeln!(
                out,
                "  metrics        wrench-space volume {:.6}, smallest singular value {:.6}, isotropy {:.6}",
                m.volume, m.min_singular_value, m.isotropy
            );
        }
        if let Some(mu) = self.critical_mu {
            let _ = match mu {
                Some(0.0) => writeln!(out, "  critical mu    0 (closure for every mu > 0)"),
                Some(mu) => writeln!(
                    out,
                    "  critical mu    {mu} (closure for every mu above, none at or below; frictional contacts sharing it)"
                ),
                None => writeln!(out, "  critical mu    none (no mu up to 1e6 gives closure)"),
            };
        }
        if let Some(e) = &self.explain {
            out.push_str(&e.text());
        }
        out
    }
}
