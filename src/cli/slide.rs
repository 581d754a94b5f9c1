//! `polygrasp slide`: where one finger may slide while the others stay put.

use super::fail::{fail, in_file, Fail};
use super::output::emit_record;
use super::output::Text;
use super::scene_file::{load_scene, SceneArgs};
use clap::Args;
use polygrasp::api::slide::SlideRecord;
use polygrasp::region::Interval;
use polygrasp::scene::parse_model;
use std::fmt::Write as _;
use std::process::ExitCode;

/// Flags of `slide`.
#[derive(Args)]
pub struct SlideArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The finger that slides, from 1 (grasps of two to five fingers).
    #[arg(long, value_name = "N")]
    pub finger: usize,
    /// Its model while it slides: frictionless (the paper's sliding finger, the default) or
    /// frictional (where may a frictional finger be placed?). Unique prefixes accepted.
    #[arg(long, value_name = "MODEL", default_value = "frictionless")]
    pub model: String,
}

/// Runs `slide`.
pub fn run(a: SlideArgs) -> Result<ExitCode, Fail> {
    // The flags are checked before the scene is read.
    let most = polygrasp::api::MAX_FINGERS;
    if !(1..=most).contains(&a.finger) {
        return Err(fail(format!(
            "--finger: must be from 1 to {most}, got {}",
            a.finger
        )));
    }
    parse_model(&a.model, true).map_err(|e| fail(format!("--model: {e}")))?;
    let scene = load_scene(&a.scene)?;
    let record = polygrasp::api::slide::slide(&scene, a.finger, &a.model)
        .map_err(|e| in_file(&e, &a.scene.scene.display().to_string()))?;
    emit_record(a.scene.json, &record)?;
    // Exit 1 when the finger may be nowhere on its edge.
    Ok(if record.intervals.is_empty() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

impl Text for SlideRecord {
    fn text(&self) -> String {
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
                d.s.lo, d.s.hi, d.from[0], d.from[1], d.to[0], d.to[1], d.length, d.epsilon_min, d.epsilon_max
            );
        }
        for u in &self.undecided {
            let _ = writeln!(out, "  undecided s {:.9} .. {:.9}", u.lo, u.hi);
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
                .map(|(iv, v)| format!("s {:.9} .. {:.9} {v}", iv.lo, iv.hi))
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
                    (Some(Interval { lo, hi }), _) => {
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
