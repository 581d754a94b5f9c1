//! What the command line prints for a checked grasp: one record, as JSON (the contract's `check`
//! fields of DESIGN §5, never renamed) or as text.

use crate::closure::{check, CheckOptions, CheckReport, ClosureError};
use crate::geometry::Short;
use crate::scene::Scene;
use serde::Serialize;
use std::fmt::Write as _;

/// Which closure test decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The exact positive-spanning test on the primitive wrenches (DESIGN §3).
    #[default]
    Hull,
    /// The paper's test: rank 3 and an internal force meeting eq. (2), from Appendix A.
    Paper,
}

impl Method {
    /// `"hull"` or `"paper"`.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Hull => "hull",
            Method::Paper => "paper",
        }
    }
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

impl ExplainRecord {
    /// As text, in the paper's terms.
    pub fn to_text(&self) -> String {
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
    /// Whether the box 1% larger has a corner that fails (the tolerance is then within 1% of
    /// the true one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub position_tolerance_tight: Option<bool>,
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
    pub metrics: Option<MetricsRecord>,
}

/// The metrics of `closure::metrics`, as reported.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct MetricsRecord {
    /// Volume of the grasp wrench space (torques over rho).
    pub volume: f64,
    /// Smallest singular value of the grasp matrix.
    pub min_singular_value: f64,
    /// Smallest singular value over the largest.
    pub isotropy: f64,
}

impl MetricsRecord {
    /// The metrics of a grasp.
    pub fn of(grasp: &crate::closure::Grasp) -> MetricsRecord {
        let m = crate::closure::metrics::metrics(grasp);
        MetricsRecord {
            volume: m.volume,
            min_singular_value: m.min_singular_value,
            isotropy: m.isotropy,
        }
    }
}

/// Whether the contacts are reachable by disc fingers of a radius, spaced at least so far.
#[derive(Debug, Clone, Serialize)]
pub struct ReachRecord {
    /// The finger radius.
    pub finger_radius: f64,
    /// The smallest spacing of the contact points.
    pub min_spacing: f64,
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
            words: reachability.describe(reach),
            reachability,
        }
    }

    /// One line of text.
    pub fn to_text(&self) -> String {
        format!(
            "  reach          {} (finger radius {}, spacing {})\n",
            self.words, self.finger_radius, self.min_spacing
        )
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
    let mut report = check(&scene.grasp, options)?;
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
        tolerance_epsilon: None,
        metrics: None,
        task_scale: None,
        task_limiting: None,
    };
    Ok((record, report))
}

impl CheckRecord {
    /// The record as readable text, several lines, ending in a newline.
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        let title = self.name.as_deref().unwrap_or("grasp");
        let _ = writeln!(out, "{title}: {}", self.status);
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
            out.push_str(&r.to_text());
        }
        if let Some(delta) = self.position_tolerance {
            let what = match self.tolerance_epsilon {
                Some(e) => format!("epsilon at least {e}"),
                None => "closure".to_string(),
            };
            let tight = if self.position_tolerance_tight == Some(true) {
                "within 1% of the largest: a corner 1% further fails"
            } else {
                "sufficient: the certificate may be conservative here"
            };
            let _ = writeln!(
                out,
                "  tolerance      {delta:.6} (each finger anywhere within {delta:.6} of its place along its edge: {what}; certified, {tight})"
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
            out.push_str(&e.to_text());
        }
        out
    }
}

/// One exact slide interval as reported.
#[derive(Debug, Clone, Serialize)]
pub struct IntervalRecord {
    /// `[s_lo, s_hi]`.
    pub s: [f64; 2],
    /// The point at `s_lo`.
    pub from: [f64; 2],
    /// The point at `s_hi`.
    pub to: [f64; 2],
    /// Its arc length.
    pub length: f64,
    /// The smallest L1 epsilon over it (sampled; see `polygrasp_region::slide`).
    pub epsilon_min: f64,
    /// The largest L1 epsilon over it (sampled).
    pub epsilon_max: f64,
}

/// A named point of the paper's construction.
#[derive(Debug, Clone, Serialize)]
pub struct PointRecord {
    /// `A`, `B`, `C`, `D`, `E` or `E'`.
    pub name: &'static str,
    /// Its edge parameter on the sliding finger's edge line.
    pub s: f64,
    /// Its position.
    pub point: [f64; 2],
}

/// How one segment of the paper's region compares with the exact intervals.
#[derive(Debug, Clone, Serialize)]
pub struct ComparisonRecord {
    /// The segment's name.
    pub segment: &'static str,
    /// `[s_lo, s_hi]`, or `null` when the paper's condition fails.
    pub s: Option<[f64; 2]>,
    /// `exact`, `conservative`, `outside`, or `none` (no segment).
    pub verdict: &'static str,
    /// For `conservative`: the fraction of the exact interval the segment leaves out.
    pub shortfall: Option<f64>,
    /// Why there is no segment.
    pub reason: Option<String>,
}

/// The paper's §4.1 construction as reported.
#[derive(Debug, Clone, Serialize)]
pub struct PaperRecord {
    /// `4.1`.
    pub section: &'static str,
    /// The angle between the two edges, in degrees.
    pub phi_deg: f64,
    /// The fingers the paper numbers 1, 2, 3 (from 1).
    pub roles: [usize; 3],
    /// The model combination (`FNN`, ...), fingers in the paper's order.
    pub combination: String,
    /// A, B, C, D, E, E'.
    pub points: Vec<PointRecord>,
    /// The segments that make the paper's region for this combination, compared.
    pub region: Vec<ComparisonRecord>,
}

/// The result of `slide`.
#[derive(Debug, Clone, Serialize)]
pub struct SlideRecord {
    /// The sliding finger, from 1.
    pub finger: usize,
    /// Its edge.
    pub edge: usize,
    /// Its model while it slides.
    pub model: &'static str,
    /// Its coefficient while it slides.
    pub mu: Option<f64>,
    /// The open intervals of `s` with closure, `[s_lo, s_hi]`.
    pub intervals: Vec<[f64; 2]>,
    /// The same with points, lengths and epsilon ranges.
    pub details: Vec<IntervalRecord>,
    /// Every root of a determinant involving the finger: where the verdict may change.
    pub breakpoints: Vec<f64>,
    /// Pieces that could not be decided (degenerate, near-zero determinants).
    pub undecided: Vec<[f64; 2]>,
    /// The paper's segments `AE`, `E'C'`, `AC`, `BD`, `BC` (each `[s_lo, s_hi]` or `null`), in
    /// the §4.1 configuration; `null` elsewhere.
    pub segments: Option<serde_json::Map<String, serde_json::Value>>,
    /// The paper's construction and how its region compares with the exact intervals.
    pub paper: Option<PaperRecord>,
    /// The paper's one-internal-force regions in any configuration (§3 eqs. 6-7, §4.1, §4.2
    /// eqs. 31-33, the two-finger grasp 37, §5 eq. 39), each compared with the exact intervals.
    pub terms: Vec<TermRecord>,
}

/// One of the paper's one-internal-force regions, compared with the exact intervals.
#[derive(Debug, Clone, Serialize)]
pub struct TermRecord {
    /// Which internal force, by the paper's equations.
    pub name: String,
    /// Where it meets eq. (2), `[s_lo, s_hi]`.
    pub intervals: Vec<[f64; 2]>,
    /// For each: `exact`, `conservative` or `outside`.
    pub verdicts: Vec<&'static str>,
}

/// Makes the record of a slide query.
pub fn slide_record(scene: &Scene, r: &polygrasp_region::SlideIntervals) -> SlideRecord {
    use polygrasp_region::segments::{compare, Comparison};
    let edge = &scene.polygon.edges()[r.edge];
    let given = |p: crate::geometry::Point| {
        let q = scene.polygon.given_point(p);
        [q.x, q.y]
    };
    let pt = |s: f64| given(edge.point_at(s));
    let details = r
        .intervals
        .iter()
        .zip(&r.epsilon_range)
        .map(|(iv, &(lo, hi))| IntervalRecord {
            s: [iv.lo, iv.hi],
            from: pt(iv.lo),
            to: pt(iv.hi),
            length: iv.width() * edge.length,
            epsilon_min: lo,
            epsilon_max: hi,
        })
        .collect();
    let segments = r.paper.as_ref().map(|p| {
        p.segments
            .iter()
            .map(|s| {
                (
                    s.name.to_string(),
                    s.range.map_or(serde_json::Value::Null, |iv| {
                        serde_json::json!([iv.lo, iv.hi])
                    }),
                )
            })
            .collect()
    });
    let paper = r.paper.as_ref().map(|p| PaperRecord {
        section: "4.1",
        phi_deg: p.phi.to_degrees(),
        roles: p.roles.map(|i| i + 1),
        combination: p.combination.clone(),
        points: p
            .points
            .iter()
            .map(|n| PointRecord {
                name: n.name,
                s: n.s,
                point: given(n.point),
            })
            .collect(),
        region: p
            .region
            .iter()
            .map(|name| {
                let seg = p.segments.iter().find(|s| s.name == *name).expect("named");
                let (verdict, shortfall) = match seg.range.map(|iv| compare(&iv, &r.intervals)) {
                    None => ("none", None),
                    Some(Comparison::Exact) => ("exact", None),
                    Some(Comparison::Conservative(f)) => ("conservative", Some(f)),
                    Some(Comparison::Outside) => ("outside", None),
                };
                ComparisonRecord {
                    segment: name,
                    s: seg.range.map(|iv| [iv.lo, iv.hi]),
                    verdict,
                    shortfall,
                    reason: seg.reason.clone(),
                }
            })
            .collect(),
    });
    let terms = r
        .terms
        .iter()
        .map(|t| TermRecord {
            name: t.name.clone(),
            intervals: t.intervals.iter().map(|iv| [iv.lo, iv.hi]).collect(),
            verdicts: t
                .intervals
                .iter()
                .map(|iv| match compare(iv, &r.intervals) {
                    Comparison::Exact => "exact",
                    Comparison::Conservative(_) => "conservative",
                    Comparison::Outside => "outside",
                })
                .collect(),
        })
        .collect();
    SlideRecord {
        finger: r.finger + 1,
        edge: r.edge,
        model: r.model.name(),
        mu: r.model.mu(),
        intervals: r.intervals.iter().map(|iv| [iv.lo, iv.hi]).collect(),
        details,
        breakpoints: r.breakpoints.clone(),
        undecided: r.undecided.iter().map(|iv| [iv.lo, iv.hi]).collect(),
        segments,
        paper,
        terms,
    }
}

impl SlideRecord {
    /// The record as readable text.
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        let model = match self.mu {
            Some(mu) => format!("frictional (mu {mu})"),
            None => "frictionless".to_string(),
        };
        let n = self.intervals.len();
        let _ = writeln!(
            out,
            "finger {} on edge {}, {model} while it slides: {n} interval{} with closure",
            self.finger,
            self.edge,
            if n == 1 { "" } else { "s" }
        );
        for d in &self.details {
            let _ = writeln!(
                out,
                "  s {:.9} .. {:.9}  ({:.6}, {:.6}) to ({:.6}, {:.6})  length {:.6}  epsilon {:.6} .. {:.6}",
                d.s[0], d.s[1], d.from[0], d.from[1], d.to[0], d.to[1], d.length, d.epsilon_min, d.epsilon_max
            );
        }
        for u in &self.undecided {
            let _ = writeln!(out, "  undecided s {:.9} .. {:.9}", u[0], u[1]);
        }
        let bp: Vec<String> = self.breakpoints.iter().map(|b| format!("{b:.9}")).collect();
        let _ = writeln!(
            out,
            "  breakpoints    {}",
            if bp.is_empty() {
                "none".to_string()
            } else {
                bp.join(", ")
            }
        );
        if !self.terms.is_empty() {
            let _ = writeln!(out, "paper, one internal force at a time:");
        }
        for t in &self.terms {
            let parts: Vec<String> = t
                .intervals
                .iter()
                .zip(&t.verdicts)
                .map(|(iv, v)| format!("s {:.9} .. {:.9} {v}", iv[0], iv[1]))
                .collect();
            let shown = if parts.is_empty() {
                "none".to_string()
            } else {
                parts.join("; ")
            };
            let _ = writeln!(out, "  {}: {shown}", t.name);
        }
        if let Some(p) = &self.paper {
            let _ = writeln!(
                out,
                "paper §4.1: fingers {} and {} on one edge, finger {} at phi = {:.4} deg; combination {}",
                p.roles[0], p.roles[1], p.roles[2], p.phi_deg, p.combination
            );
            for pt in &p.points {
                let _ = writeln!(
                    out,
                    "  {:<2} s {:>12.9}  ({:.6}, {:.6})",
                    pt.name, pt.s, pt.point[0], pt.point[1]
                );
            }
            if p.region.is_empty() {
                let _ = writeln!(
                    out,
                    "  region: none (three frictionless fingers never hold)"
                );
            }
            for c in &p.region {
                match (c.s, &c.reason) {
                    (Some([lo, hi]), _) => {
                        let how = match c.shortfall {
                            Some(f) => format!(
                                "conservative: leaves out {:.1}% of the exact interval",
                                100.0 * f
                            ),
                            None => c.verdict.to_string(),
                        };
                        let _ =
                            writeln!(out, "  region {:<5} s {lo:.9} .. {hi:.9}  {how}", c.segment);
                    }
                    (None, Some(why)) => {
                        let _ = writeln!(out, "  region {:<5} none: {why}", c.segment);
                    }
                    (None, None) => {
                        let _ = writeln!(out, "  region {:<5} none", c.segment);
                    }
                }
            }
        }
        out
    }
}

/// One row of a map as reported.
#[derive(Debug, Clone, Serialize)]
pub struct MapRowRecord {
    /// The first mapped finger's parameter (finger 2's by default).
    pub s2: f64,
    /// The second mapped finger's exact intervals with closure.
    pub intervals: Vec<[f64; 2]>,
    /// Pieces of finger 3's edge out of the fingers' reach (only with `--finger-radius` or
    /// `--min-spacing`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub blocked: Vec<[f64; 2]>,
}

/// The result of `map`.
#[derive(Debug, Clone, Serialize)]
pub struct MapRecord {
    /// Every finger's edge, finger 1 first (the mapped fingers' are the mapped edges).
    pub edges: Vec<usize>,
    /// Finger 1's parameter, when finger 1 is fixed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s1: Option<f64>,
    /// Every finger's model.
    pub models: Vec<&'static str>,
    /// The mapped fingers, from 1 (rows over the first, the second exact): given unless they
    /// are fingers 2 and 3 of three.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fingers: Option<[usize; 2]>,
    /// Every finger's parameter (the fixed fingers' places), given with `fingers`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s: Option<Vec<f64>>,
    /// The fraction of the square of the two mapped fingers' parameters with closure.
    pub fraction: f64,
    /// The largest epsilon sampled.
    pub max_epsilon: f64,
    /// The rows.
    pub rows: Vec<MapRowRecord>,
}

/// Makes the record of a map.
pub fn map_record(map: &polygrasp_region::map::FeasibilityMap) -> MapRecord {
    let (a, b) = map.fingers;
    let default = map.edges.len() == 3 && (a, b) == (1, 2);
    MapRecord {
        edges: map.edges.clone(),
        s1: (a != 0 && b != 0).then(|| map.s[0]),
        models: map.models.iter().map(|m| m.name()).collect(),
        fingers: (!default).then_some([a + 1, b + 1]),
        s: (!default).then(|| map.s.clone()),
        fraction: map.fraction,
        max_epsilon: map.max_epsilon,
        rows: map
            .rows
            .iter()
            .map(|r| MapRowRecord {
                s2: r.s2,
                intervals: r.set.intervals.iter().map(|iv| [iv.lo, iv.hi]).collect(),
                blocked: r.blocked.iter().map(|iv| [iv.lo, iv.hi]).collect(),
            })
            .collect(),
    }
}

impl MapRecord {
    /// A summary as text.
    pub fn to_text(&self) -> String {
        let with = self.rows.iter().filter(|r| !r.intervals.is_empty()).count();
        let [a, b] = self.fingers.unwrap_or([2, 3]);
        let mut fixed = Vec::new();
        for f in 1..=self.edges.len() {
            if f == a || f == b {
                continue;
            }
            let s = match (&self.s, f) {
                (Some(s), _) => s[f - 1],
                (None, 1) => self.s1.unwrap_or(0.5),
                (None, _) => continue,
            };
            fixed.push(format!("finger {f} on edge {} at s {s}", self.edges[f - 1]));
        }
        let fixed = if fixed.is_empty() {
            String::new()
        } else {
            format!("{}, ", fixed.join(", "))
        };
        format!(
            "map: {fixed}finger {a} over edge {}, finger {b} over edge {} (exact)\n  {} rows, {with} with closure; closure on {:.4}% of the square; largest epsilon {:.6}\n",
            self.edges[a - 1],
            self.edges[b - 1],
            self.rows.len(),
            100.0 * self.fraction,
            self.max_epsilon
        )
    }
}

/// One atlas panel as reported.
#[derive(Debug, Clone, Serialize)]
pub struct AtlasPanelRecord {
    /// The edges of fingers 1, 2, 3.
    pub edges: [usize; 3],
    /// The fraction of the cube with closure.
    pub fraction: f64,
}

/// The result of `map --atlas`.
#[derive(Debug, Clone, Serialize)]
pub struct AtlasRecord {
    /// Cells per side of each panel.
    pub grid: usize,
    /// The models of fingers 1, 2, 3.
    pub models: [&'static str; 3],
    /// One per triple of distinct edges.
    pub panels: Vec<AtlasPanelRecord>,
}

/// Makes the record of an atlas.
pub fn atlas_record(atlas: &polygrasp_region::map::Atlas) -> AtlasRecord {
    AtlasRecord {
        grid: atlas.grid,
        models: atlas.models.map(|m| m.name()),
        panels: atlas
            .panels
            .iter()
            .map(|p| AtlasPanelRecord {
                edges: p.edges,
                fraction: p.fraction,
            })
            .collect(),
    }
}

impl AtlasRecord {
    /// The triples, best first, as text.
    pub fn to_text(&self) -> String {
        let mut panels: Vec<&AtlasPanelRecord> = self.panels.iter().collect();
        panels.sort_by(|a, b| b.fraction.total_cmp(&a.fraction));
        let mut out = format!(
            "atlas: {} edge triples, {} x {} grid over fingers 1 and 2, finger 3 exact\n",
            self.panels.len(),
            self.grid,
            self.grid
        );
        for p in panels {
            let _ = writeln!(
                out,
                "  edges {},{},{}  closure on {:.4}% of the cube",
                p.edges[0],
                p.edges[1],
                p.edges[2],
                100.0 * p.fraction
            );
        }
        out
    }
}

/// The result of `forces`: the forces found, or why there are none.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum ForcesRecord {
    /// Forces that apply the wrench.
    Found(ForcesFound),
    /// No forces apply it (no closure) or they would be unbounded (the boundary).
    None(ForcesNone),
}

/// Contact forces that apply the wrench asked for.
#[derive(Debug, Clone, Serialize)]
pub struct ForcesFound {
    /// `true`.
    pub found: bool,
    /// The wrench asked for, `(F_x, F_y, M_z)` about the center.
    pub asked: [f64; 3],
    /// `a_i`, the normal forces, finger 1 first.
    pub normal_forces: Vec<f64>,
    /// `d_i`, the tangential forces, along the edge toward increasing `s` (0 at frictionless
    /// fingers).
    pub tangential_forces: Vec<f64>,
    /// The `k` chosen (eq. 4).
    pub k: f64,
    /// The Lemma's bound on `k`: any larger `k` works.
    pub k_min: f64,
    /// The wrench the forces apply.
    pub applied: [f64; 3],
    /// The particular solution `(a_pi, d_pi)`.
    pub particular: ForcesPair,
    /// The internal force `(a_hi, d_hi)` (the homogeneous solution of eq. 4).
    pub internal: ForcesPair,
    /// The forces with the smallest largest normal force (cones closed), for comparison.
    pub min_squeeze: ForcesPair,
}

/// Why no contact forces apply the wrench.
#[derive(Debug, Clone, Serialize)]
pub struct ForcesNone {
    /// `false`.
    pub found: bool,
    /// The wrench asked for.
    pub asked: [f64; 3],
    /// `no-closure` or `boundary`, as `check` says.
    pub status: &'static str,
    /// The reason, in words.
    pub reason: String,
    /// Without closure: a wrench that no contact forces can apply, nor any positive multiple
    /// of it (`null` at the boundary).
    pub unreachable: Option<[f64; 3]>,
}

/// Normal and tangential forces.
#[derive(Debug, Clone, Serialize)]
pub struct ForcesPair {
    /// Normal forces.
    pub normal_forces: Vec<f64>,
    /// Tangential forces.
    pub tangential_forces: Vec<f64>,
}

fn pair(f: &polygrasp_closure::forces::ContactForces) -> ForcesPair {
    ForcesPair {
        normal_forces: f.normal.clone(),
        tangential_forces: f.tangential.clone(),
    }
}

/// Makes the record of a forces query: the forces, or why there are none.
pub fn forces_record(
    asked: [f64; 3],
    r: &Result<polygrasp_closure::forces::ForcesReport, polygrasp_closure::forces::ForcesError>,
) -> ForcesRecord {
    use polygrasp_closure::forces::ForcesError;
    match r {
        Ok(r) => ForcesRecord::Found(ForcesFound {
            found: true,
            asked,
            normal_forces: r.forces.normal.clone(),
            tangential_forces: r.forces.tangential.clone(),
            k: r.k,
            k_min: r.k_min,
            applied: r.wrench,
            particular: pair(&r.particular),
            internal: pair(&r.homogeneous),
            min_squeeze: pair(&r.min_squeeze),
        }),
        Err(e) => ForcesRecord::None(ForcesNone {
            found: false,
            asked,
            status: match e {
                ForcesError::Boundary => "boundary",
                _ => "no-closure",
            },
            reason: e.to_string(),
            unreachable: match e {
                ForcesError::NoClosure { fx, fy, mz } => Some([*fx, *fy, *mz]),
                _ => None,
            },
        }),
    }
}

impl ForcesRecord {
    /// Whether forces were found.
    pub fn found(&self) -> bool {
        matches!(self, ForcesRecord::Found(_))
    }

    /// As text.
    pub fn to_text(&self) -> String {
        match self {
            ForcesRecord::Found(f) => f.to_text(),
            ForcesRecord::None(n) => format!("no forces: {}\n", n.reason),
        }
    }
}

impl ForcesFound {
    /// As text.
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        let [fx, fy, mz] = self.asked;
        let _ = writeln!(
            out,
            "contact forces applying F = ({fx}, {fy}), M = {mz} (Lemma, eq. 4)"
        );
        let _ = writeln!(out, "  k = {:.6} (any k > {:.6} works)", self.k, self.k_min);
        let row = |label: &str, p: &ForcesPair| {
            let cells: Vec<String> = p
                .normal_forces
                .iter()
                .zip(&p.tangential_forces)
                .enumerate()
                .map(|(i, (a, d))| format!("{}: a {a:.6} d {d:.6}", i + 1))
                .collect();
            format!("  {label:<13} {}\n", cells.join("   "))
        };
        out.push_str(&row(
            "forces",
            &ForcesPair {
                normal_forces: self.normal_forces.clone(),
                tangential_forces: self.tangential_forces.clone(),
            },
        ));
        out.push_str(&row("particular", &self.particular));
        out.push_str(&row("internal", &self.internal));
        out.push_str(&row("min squeeze", &self.min_squeeze));
        let [wx, wy, wm] = self.applied;
        let _ = writeln!(out, "  applied wrench ({wx:.9}, {wy:.9}, {wm:.9})");
        out
    }
}

/// One certified region as reported.
#[derive(Debug, Clone, Serialize)]
pub struct RegionSegment {
    /// The edge.
    pub edge: usize,
    /// `[s_lo, s_hi]`.
    pub s: [f64; 2],
}

/// The details of one certified region.
#[derive(Debug, Clone, Serialize)]
pub struct RegionDetail {
    /// Arc lengths of the segments, finger 1 first.
    pub lengths: Vec<f64>,
    /// The shortest of them (what is maximised).
    pub shortest: f64,
    /// L1 epsilon at the box's worst corner.
    pub epsilon_worst_corner: f64,
    /// The seed grasp's edge parameters.
    pub seed: Vec<f64>,
    /// `grasp` (the scene's contacts) or `best grasp` (the best grasp of the edges).
    pub seeded_from: &'static str,
    /// A certified lower bound of L1 epsilon over every grasp of the region: the ranking's key.
    pub epsilon_lower_bound: f64,
    /// The seed grasp's L1 epsilon.
    pub seed_epsilon: f64,
    /// For each pair of primitive wrenches `[j, k]`, the witnesses `[l, smallest unit
    /// determinant]` positive and `[l', largest]` negative on the whole box.
    pub certificate: Vec<CertificateRecord>,
}

/// The witnesses of one pair.
#[derive(Debug, Clone, Serialize)]
pub struct CertificateRecord {
    /// The pair of primitive wrenches.
    pub pair: [usize; 2],
    /// `[l, min over corners of det]`, positive.
    pub positive: (usize, f64),
    /// `[l', max over corners of det]`, negative.
    pub negative: (usize, f64),
}

/// The result of `regions`.
#[derive(Debug, Clone, Serialize)]
pub struct RegionsRecord {
    /// Each region: one `{"edge", "s": [lo, hi]}` per finger, best first: by the certified lower
    /// bound of epsilon over the region, then by the shortest segment.
    pub regions: Vec<Vec<RegionSegment>>,
    /// The same regions' lengths, epsilon bounds and certificates.
    pub details: Vec<RegionDetail>,
    /// How many regions were found (more than listed with `--top`).
    pub found: usize,
    /// The epsilon every grasp of every region has at least (`--min-epsilon`, 0 for closure).
    pub min_epsilon: f64,
}

/// Makes the record of certified regions, each with where its seed came from.
pub fn regions_record<const K: usize>(
    polygon: &polygrasp_geometry::Polygon,
    regions: &[(polygrasp_synthesis::regions::QualityRegion<K>, &'static str)],
) -> RegionsRecord {
    RegionsRecord {
        found: regions.len(),
        min_epsilon: 0.0,
        regions: regions
            .iter()
            .map(|(q, _)| {
                let r = &q.region;
                r.segments
                    .iter()
                    .map(|s| RegionSegment {
                        edge: s.edge,
                        s: [s.lo, s.hi],
                    })
                    .collect()
            })
            .collect(),
        details: regions
            .iter()
            .map(|(q, from)| (&q.region, q, from))
            .map(|(r, q, from)| RegionDetail {
                epsilon_lower_bound: q.epsilon_lower_bound,
                seed_epsilon: q.seed_epsilon,
                lengths: r.lengths(polygon).to_vec(),
                shortest: polygrasp_region::certify::shortest(r, polygon),
                epsilon_worst_corner: r.epsilon_worst_corner,
                seed: r.seed.to_vec(),
                seeded_from: from,
                certificate: r
                    .certificate
                    .iter()
                    .map(|w| CertificateRecord {
                        pair: [w.pair.0, w.pair.1],
                        positive: w.positive,
                        negative: w.negative,
                    })
                    .collect(),
            })
            .collect(),
    }
}

impl RegionsRecord {
    /// As text.
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        let quality = if self.min_epsilon > 0.0 {
            format!(" and epsilon at least {}", self.min_epsilon)
        } else {
            String::new()
        };
        if self.regions.is_empty() {
            let _ = writeln!(
                out,
                "no certified region: no grasp on these edges has closure{quality} with a margin"
            );
        } else {
            let _ = writeln!(
                out,
                "{} of {} certified regions (every grasp inside has closure{quality}), ranked by the certified lower bound of epsilon over the region, then by the shortest segment",
                self.regions.len(),
                self.found
            );
        }
        for (k, (r, d)) in self.regions.iter().zip(&self.details).enumerate() {
            let segs: Vec<String> = r
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    format!(
                        "finger {}: edge {} s {:.6} .. {:.6}",
                        i + 1,
                        s.edge,
                        s.s[0],
                        s.s[1]
                    )
                })
                .collect();
            let _ = writeln!(out, "region {:>2}  {}", k + 1, segs.join("   "));
            let lengths: Vec<String> = d.lengths.iter().map(|l| format!("{l:.6}")).collect();
            let _ = writeln!(
                out,
                "        lengths {} (shortest {:.6}), epsilon >= {:.6} everywhere (certified; {:.6} at the worst corner), seed from {} (epsilon {:.6}), certificate of {} pairs",
                lengths.join(" "), d.shortest, d.epsilon_lower_bound, d.epsilon_worst_corner, d.seeded_from, d.seed_epsilon, d.certificate.len()
            );
        }
        out
    }
}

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

impl PlanRecord {
    /// As text.
    pub fn to_text(&self) -> String {
        let places = |p: &[StopRecord]| {
            p.iter()
                .enumerate()
                .map(|(i, s)| format!("{}: edge {} s {:.6}", i + 1, s.edge, s.s))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let mut out = String::new();
        let _ = writeln!(out, "from  {}", places(&self.start));
        let _ = writeln!(out, "to    {}", places(&self.goal));
        let keep = match self.wrench {
            Some(w) => format!("the wrench ({}, {}, {}) applied", w[0], w[1], w[2]),
            None => "closure".to_string(),
        };
        if !self.found {
            let _ = writeln!(
                out,
                "no plan: {}",
                self.reason.as_deref().unwrap_or("unknown")
            );
            return out;
        }
        let _ = writeln!(
            out,
            "plan: {} move{}, swept length {:.6}, {keep} at every instant",
            self.moves.len(),
            if self.moves.len() == 1 { "" } else { "s" },
            self.swept
        );
        for (n, m) in self.moves.iter().enumerate() {
            let what = match m.kind {
                "slide" => format!(
                    "slide finger {} along edge {} from s {:.6} to {:.6} (length {:.6}; exact slide interval {:.6} .. {:.6})",
                    m.finger,
                    m.from.edge,
                    m.from.s,
                    m.to.s,
                    m.swept,
                    m.interval.map_or(f64::NAN, |i| i[0]),
                    m.interval.map_or(f64::NAN, |i| i[1]),
                ),
                "lift" => format!(
                    "lift  finger {} off edge {} at s {:.6} (the other {} hold)",
                    m.finger,
                    m.from.edge,
                    m.from.s,
                    polygrasp_region::plan::count_word(self.start.len() - 1)
                ),
                _ => format!(
                    "place finger {} on edge {} at s {:.6} (closure interval {:.6} .. {:.6})",
                    m.finger,
                    m.to.edge,
                    m.to.s,
                    m.interval.map_or(f64::NAN, |i| i[0]),
                    m.interval.map_or(f64::NAN, |i| i[1]),
                ),
            };
            let _ = writeln!(out, "  {:>2}. {what}", n + 1);
        }
        out
    }
}
