//! What the command line prints for a checked grasp: one record, as JSON (the contract's `check`
//! fields of DESIGN §5, never renamed) or as text.

use crate::closure::{check, CheckOptions, CheckReport, ClosureError};
use crate::scene::Scene;
use serde::Serialize;
use std::fmt::Write as _;

/// Which closure test decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The exact positive-spanning test on the primitive wrenches (DESIGN §3).
    #[default]
    Hull,
}

impl Method {
    /// `"hull"`.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Hull => "hull",
        }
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
    pub id: Option<serde_json::Value>,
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
    /// Whether the vertices were clockwise and were reversed (edges are numbered after it).
    pub reversed: bool,
    /// The contacts, finger 1 first.
    pub contacts: Vec<ContactRecord>,
}

/// Checks a scene's grasp and makes its record.
pub fn check_scene(
    scene: &Scene,
    method: Method,
    options: &CheckOptions,
) -> Result<(CheckRecord, CheckReport), ClosureError> {
    let report = check(&scene.grasp, options)?;
    let g = &scene.grasp;
    let contacts = g
        .contacts()
        .iter()
        .enumerate()
        .map(|(i, c)| ContactRecord {
            finger: i + 1,
            edge: c.edge,
            s: c.s,
            point: [c.point.x, c.point.y],
            normal: [c.normal.x, c.normal.y],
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
        focus: report
            .configuration
            .and_then(|c| c.focus())
            .map(|p| [p.x, p.y]),
        method: method.name(),
        center: [g.center().x, g.center().y],
        rho: g.rho(),
        reversed: scene.polygon.was_reversed(),
        contacts,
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
        if self.reversed {
            let _ = writeln!(
                out,
                "  note           vertices were clockwise and were reversed; edges are numbered counter-clockwise"
            );
        }
        let _ = writeln!(out, "  contacts");
        for c in &self.contacts {
            let model = match c.mu {
                Some(mu) => format!("frictional, mu {mu}"),
                None => "frictionless".to_string(),
            };
            let _ = writeln!(
                out,
                "    {}  edge {}  s {}  point ({:.6}, {:.6})  normal ({:.6}, {:.6})  {model}",
                c.finger, c.edge, c.s, c.point[0], c.point[1], c.normal[0], c.normal[1]
            );
        }
        out
    }
}
