//! `slide`: where one finger may slide, the others fixed, with closure kept (the paper's §3).

use super::VerbError;
use crate::closure::ContactModel;
use crate::region::Interval;
use crate::scene::{parse_model, Scene};
use serde::Serialize;

/// The slide intervals of finger `finger` (from 1) of the scene's grasp of two to five contacts,
/// the others held, the finger `model` (a unique prefix of `frictional` or `frictionless`) while
/// it slides. Exact for any number of fingers: every determinant is affine in the moving
/// finger's `s`. The paper's segments and one-internal-force regions are given for three.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::slide::slide;
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}, {"edge": 3, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let record = slide(&scene, 1, "frictional").unwrap();
/// assert_eq!(record.finger, 1);
/// ```
pub fn slide(scene: &Scene, finger: usize, model: &str) -> Result<SlideRecord, VerbError> {
    let frictional =
        parse_model(model, true).map_err(|e| VerbError::flag(format!("--model: {e}")))?;
    super::require_fingers(scene, "slide")?;
    let k = scene.contacts.len();
    if !(1..=k).contains(&finger) {
        return Err(VerbError::flag(format!(
            "--finger: must be from 1 to {k} (the scene's fingers), got {finger}"
        )));
    }
    let index = finger - 1;
    let model = if frictional {
        let mu = scene.contacts[index]
            .model
            .mu()
            .or(scene.default_mu)
            .ok_or_else(|| {
                VerbError::flag(format!(
                    "--model frictional: finger {finger} has no mu: give --mu or the scene's mu"
                ))
            })?;
        ContactModel::Frictional { mu }
    } else {
        ContactModel::Frictionless
    };
    let r = crate::region::slide(&scene.grasp, index, model).map_err(VerbError::flag)?;
    Ok(slide_record(scene, &r))
}

/// One exact slide interval as reported.
#[derive(Debug, Clone, Serialize)]
pub struct IntervalRecord {
    /// `[s_lo, s_hi]`.
    pub s: Interval,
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
    pub s: Option<Interval>,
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
    pub intervals: Vec<Interval>,
    /// The same with points, lengths and epsilon ranges.
    pub details: Vec<IntervalRecord>,
    /// Every root of a determinant involving the finger: where the verdict may change.
    pub breakpoints: Vec<f64>,
    /// Pieces that could not be decided (degenerate, near-zero determinants).
    pub undecided: Vec<Interval>,
    /// The paper's segments `AE`, `E'C'`, `AC`, `BD`, `BC` (each `[s_lo, s_hi]` or `null`), in
    /// the §4.1 configuration; `null` elsewhere.
    pub segments: Option<std::collections::BTreeMap<&'static str, Option<Interval>>>,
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
    pub intervals: Vec<Interval>,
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
            s: *iv,
            from: pt(iv.lo),
            to: pt(iv.hi),
            length: iv.width() * edge.length,
            epsilon_min: lo,
            epsilon_max: hi,
        })
        .collect();
    let segments = r
        .paper
        .as_ref()
        .map(|p| p.segments.iter().map(|s| (s.name, s.range)).collect());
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
                    s: seg.range,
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
            intervals: t.intervals.clone(),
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
        intervals: r.intervals.clone(),
        details,
        breakpoints: r.breakpoints.clone(),
        undecided: r.undecided.clone(),
        segments,
        paper,
        terms,
    }
}
