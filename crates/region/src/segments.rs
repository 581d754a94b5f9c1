//! The paper's segments of §4.1 (Figures 2 and 3): where the third finger may go when fingers 1
//! and 2 lie on one edge and finger 3 on an edge at angle `phi` to it.
//!
//! On finger 3's edge (all as edge parameters of that edge's line):
//! - **A**, **C**: the points whose normal lines pass through contacts 1 and 2 (the feet of the
//!   perpendiculars from the contacts). Between them, the modified normal force focus lies
//!   between contacts 1 and 2: the squeezing condition (17). Segment **AC**.
//! - **B**, **D**: where the perpendiculars to edge 1 through contacts 1 and 2 cross edge 3: the
//!   strip of (22). Segment **BD**.
//! - **E**, with `|AE| = (1 - tan(phi)/mu_1) |AC|` (20), from A toward C: finger 1 frictional,
//!   2 and 3 frictionless (the first term of eq. 16, inequality 18).
//! - **E'**, with `|E'C'| = (1 - tan(phi)/mu_2) |AC|` (21), from C toward A: finger 2 frictional
//!   (inequality 19). The paper's C' is C.
//! - **BC** = AC ∩ BD: three frictional fingers (eqs. 25-26, Figure 3.b).
//!
//! The region the paper gives for each model combination (finger 1, 2, 3; F frictional, N not):
//! FNN → AE if `tan(phi) < mu_1`; NFN → E'C' if `tan(phi) < mu_2`; NNF → BD if `tan(phi) < mu_3`
//! (23); FFN → AC if `tan(phi) < mu_1, mu_2` (eq. 24 and the text after it); FFF → BC if
//! `tan(phi) < mu_3` ((23), which the paper shows conservative against (28)); NNN → nothing.
//! FNF and NFF are not stated in the paper; each term of eq. (16) is on its own a valid internal
//! force, so the union of their regions holds: FNF → AE ∪ BD, NFF → E'C' ∪ BD (derived here).

use crate::Interval;
use polygrasp_closure::{ContactModel, PlacedContact};
use polygrasp_geometry::{cross, line_crosses_line, normal_foot, Edge, Point};

/// A named point on finger 3's edge line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NamedPoint {
    /// `A`, `B`, `C`, `D`, `E` or `E'`.
    pub name: &'static str,
    /// Its edge parameter on finger 3's edge line (any real; on the edge when in `[0, 1]`).
    pub s: f64,
    /// Its position.
    pub point: Point,
}

/// One of the paper's segments, clipped to the edge.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// `AE`, `E'C'`, `AC`, `BD` or `BC`.
    pub name: &'static str,
    /// The segment's edge parameters clipped to `[0, 1]`; `None` when it is empty there, or its
    /// condition on `tan(phi)` fails.
    pub range: Option<Interval>,
    /// Why `range` is `None`, when it is.
    pub reason: Option<String>,
}

/// The paper's §4.1 construction for one grasp.
#[derive(Debug, Clone, PartialEq)]
pub struct Paper41 {
    /// The angle between edge 1 and edge 3, in radians.
    pub phi: f64,
    /// The fingers the paper calls 1, 2 (the parallel pair) and 3, from 0.
    pub roles: [usize; 3],
    /// The model combination, as the paper's letters for fingers 1, 2, 3 (`FNN`, ...).
    pub combination: String,
    /// A, B, C, D, and E, E' where their finger is frictional.
    pub points: Vec<NamedPoint>,
    /// AE, E'C', AC, BD, BC.
    pub segments: Vec<Segment>,
    /// The paper's region for this combination (one or two segments' names).
    pub region: Vec<&'static str>,
}

fn letter(m: &ContactModel) -> char {
    if m.is_frictional() {
        'F'
    } else {
        'N'
    }
}

fn clip(a: f64, b: f64) -> Option<Interval> {
    let (lo, hi) = (a.min(b).max(0.0), a.max(b).min(1.0));
    (hi > lo).then_some(Interval { lo, hi })
}

/// The §4.1 construction when contacts `pair` lie on one edge line with equal normals and
/// finger `third` on another edge (`edge3`), else `None`. `third_model` is the model finger 3
/// has while it slides.
pub fn paper_41(
    contacts: &[PlacedContact],
    pair: (usize, usize),
    third: usize,
    edge3: &Edge,
    third_model: ContactModel,
) -> Option<Paper41> {
    let (c1, c2) = (&contacts[pair.0], &contacts[pair.1]);
    // The tangential directions along one line: c2 on c1's edge line.
    let along = c2.point - c1.point;
    if cross(&c1.tangent, &along).abs() > 1e-9 * along.norm().max(1e-300) || along.norm() == 0.0 {
        return None;
    }
    let n3 = edge3.normal;
    let phi = std::f64::consts::PI - c1.normal.dot(&n3).clamp(-1.0, 1.0).acos();
    let tan_phi = phi.tan();
    let models = [c1.model, c2.model, third_model];
    let combination: String = models.iter().map(letter).collect();
    let s_a = normal_foot(edge3, &c1.point);
    let s_c = normal_foot(edge3, &c2.point);
    let s_b = line_crosses_line(edge3, &c1.point, &c1.normal)?;
    let s_d = line_crosses_line(edge3, &c2.point, &c2.normal)?;
    let at = |name, s| NamedPoint {
        name,
        s,
        point: edge3.point_at(s),
    };
    let mut points = vec![at("A", s_a), at("B", s_b), at("C", s_c), at("D", s_d)];
    let acute = phi > 0.0 && phi < std::f64::consts::FRAC_PI_2;
    // tan(phi) < mu for the given model, as a reason when it fails.
    let friction_ok = |m: &ContactModel, who: &str| -> Result<f64, String> {
        match m.mu() {
            None => Err(format!("finger {who} is frictionless")),
            Some(mu) if tan_phi < mu => Ok(mu),
            Some(mu) => Err(format!("tan(phi) = {tan_phi:.6} >= mu_{who} = {mu} (23)")),
        }
    };
    let segment = |name, ends: Result<(f64, f64), String>| {
        let (range, reason) = match ends {
            _ if !acute => (
                None,
                Some(format!(
                    "phi = {:.4} deg is not in (0, 90) (17)",
                    phi.to_degrees()
                )),
            ),
            Ok((a, b)) => match clip(a, b) {
                Some(r) => (Some(r), None),
                None => (None, Some("outside the edge".to_string())),
            },
            Err(why) => (None, Some(why)),
        };
        Segment {
            name,
            range,
            reason,
        }
    };
    let ae = friction_ok(&models[0], "1").map(|mu| {
        let s_e = s_a + (1.0 - tan_phi / mu) * (s_c - s_a);
        points.push(at("E", s_e));
        (s_a, s_e)
    });
    let ec = friction_ok(&models[1], "2").map(|mu| {
        let s_e2 = s_c + (1.0 - tan_phi / mu) * (s_a - s_c);
        points.push(at("E'", s_e2));
        (s_e2, s_c)
    });
    let ac = friction_ok(&models[0], "1")
        .and(friction_ok(&models[1], "2"))
        .map(|_| (s_a, s_c));
    let bd = friction_ok(&models[2], "3").map(|_| (s_b, s_d));
    let bc = bd.clone().and_then(|_| {
        if combination != "FFF" {
            return Err("fingers 1 and 2 are not both frictional".to_string());
        }
        let (lo, hi) = (
            s_a.min(s_c).max(s_b.min(s_d)),
            s_a.max(s_c).min(s_b.max(s_d)),
        );
        if hi > lo {
            Ok((lo, hi))
        } else {
            Err("AC and BD do not overlap".to_string())
        }
    });
    let segments = vec![
        segment("AE", ae),
        segment("E'C'", ec),
        segment("AC", ac),
        segment("BD", bd),
        segment("BC", bc),
    ];
    let region = match combination.as_str() {
        "FNN" => vec!["AE"],
        "NFN" => vec!["E'C'"],
        "NNF" => vec!["BD"],
        "FFN" => vec!["AC"],
        "FFF" => vec!["BC"],
        "FNF" => vec!["AE", "BD"],
        "NFF" => vec!["E'C'", "BD"],
        _ => vec![],
    };
    Some(Paper41 {
        phi,
        roles: [pair.0, pair.1, third],
        combination,
        points,
        segments,
        region,
    })
}

/// How a paper segment compares with the exact slide intervals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Comparison {
    /// It is one of the exact intervals (ends within `1e-9`).
    Exact,
    /// It lies inside an exact interval, shorter by this fraction of that interval.
    Conservative(f64),
    /// Part of it has no closure: the paper's sufficient condition does not hold here.
    Outside,
}

/// Compares a segment with the exact intervals.
pub fn compare(segment: &Interval, exact: &[Interval]) -> Comparison {
    const END_TOL: f64 = 1e-9;
    match exact
        .iter()
        .find(|iv| segment.lo >= iv.lo - END_TOL && segment.hi <= iv.hi + END_TOL)
    {
        Some(iv)
            if (segment.lo - iv.lo).abs() <= END_TOL && (segment.hi - iv.hi).abs() <= END_TOL =>
        {
            Comparison::Exact
        }
        Some(iv) => Comparison::Conservative(1.0 - segment.width() / iv.width()),
        None => Comparison::Outside,
    }
}
