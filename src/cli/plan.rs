//! `polygrasp plan`: a regrasp plan that keeps closure (or a wrench) at every instant.

use super::fail::{fail, in_file, Fail};
use super::output::Text;
use super::output::{emit_record, outcome, write_figure, FigureArgs};
use super::scene_file::{load_scene, parse_wrench, scene_title, SceneArgs};
use clap::Args;
use polygrasp::api::plan::PlanRecord;
use polygrasp::region::plan::{MoveKind, Stop};
use std::fmt::Write as _;
use std::process::ExitCode;

/// Flags of `plan`.
#[derive(Args)]
pub struct PlanArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The goal: each finger's edge and parameter, in finger order (one place per finger: two
    /// to five fingers).
    #[arg(long, value_name = "E:S,E:S,E:S")]
    pub to: String,
    /// Keep this wrench applied instead of closure: FX,FY,MZ (moment about the center), the
    /// wrench the fingers must be able to apply at every instant, as for `forces` (to hold
    /// against gravity, give the opposite of the weight).
    #[arg(long, value_name = "FX,FY,MZ", allow_hyphen_values = true)]
    pub wrench: Option<String>,
    /// The largest number of moves to search (a lift and its place are two).
    #[arg(long, value_name = "N", default_value_t = polygrasp::region::plan::DEFAULT_MAX_MOVES)]
    pub max_moves: usize,
    /// Fingers are discs of this radius: no slide passes, and no finger stops, where its disc
    /// would overlap the object or a finger on the object.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart at every instant.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub min_spacing: Option<f64>,
    /// No contact closer than D to a vertex, along its edge (a finger cannot stand on a
    /// corner): no slide passes, and no finger stops, within it.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub edge_margin: Option<f64>,
    /// Stop after expanding N grasps without reaching the goal (`complete: false`, exit 3).
    #[arg(long, value_name = "N", default_value_t = polygrasp::region::plan::MAX_EXPANSIONS)]
    pub max_nodes: usize,
    /// Stop after N exact sweeps (closure and slide sets computed) without reaching the goal
    /// (`complete: false`, exit 3); the sets recalled take about 500 bytes a sweep.
    #[arg(long, value_name = "N", default_value_t = polygrasp::region::plan::MAX_SWEEPS)]
    pub max_sweeps: usize,
    #[command(flatten)]
    pub figure: FigureArgs,
}

/// Runs `plan`: exit 1 when there is no plan.
pub fn run(a: PlanArgs) -> Result<ExitCode, Fail> {
    let goal = polygrasp::api::plan::parse_goal(&a.to).map_err(fail)?;
    let wrench = a.wrench.as_deref().map(parse_wrench).transpose()?;
    if a.max_moves == 0 || a.max_moves > 64 {
        return Err(fail(format!(
            "--max-moves: must be from 1 to 64, got {}",
            a.max_moves
        )));
    }
    use polygrasp::region::plan::{EXPANSIONS_CEILING, SWEEPS_CEILING};
    if a.max_nodes == 0 || a.max_nodes > EXPANSIONS_CEILING {
        return Err(fail(format!(
            "--max-nodes: must be from 1 to {EXPANSIONS_CEILING}, got {}",
            a.max_nodes
        )));
    }
    if a.max_sweeps == 0 || a.max_sweeps > SWEEPS_CEILING {
        return Err(fail(format!(
            "--max-sweeps: must be from 1 to {SWEEPS_CEILING}, got {}",
            a.max_sweeps
        )));
    }
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let request = polygrasp::api::plan::PlanRequest {
        goal: (goal, a.to.clone()),
        wrench,
        max_moves: a.max_moves,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
        edge_margin: a.edge_margin,
        budget: polygrasp::region::plan::Budget {
            expansions: a.max_nodes,
            sweeps: a.max_sweeps,
        },
        figure: Some(scene_title(&scene, &a.scene)),
    };
    let (record, figure) =
        polygrasp::api::plan::plan(&scene, &request).map_err(|e| in_file(&e, &file))?;
    if a.figure.output.is_some() {
        write_figure(&figure, &a.figure)?;
    }
    emit_record(a.scene.json, &record)?;
    Ok(outcome(record.found, record.complete))
}

impl Text for PlanRecord {
    fn text(&self) -> String {
        let places = |p: &[Stop]| {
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
                MoveKind::Slide => format!(
                    "slide finger {} along edge {} from s {:.6} to {:.6} (length {:.6}; exact slide interval {:.6} .. {:.6})",
                    m.finger + 1,
                    m.from.edge,
                    m.from.s,
                    m.to.s,
                    m.swept,
                    m.interval.map_or(f64::NAN, |i| i.lo),
                    m.interval.map_or(f64::NAN, |i| i.hi),
                ),
                MoveKind::Lift => format!(
                    "lift  finger {} off edge {} at s {:.6} (the other {} hold)",
                    m.finger + 1,
                    m.from.edge,
                    m.from.s,
                    polygrasp_region::plan::count_word(self.start.len() - 1)
                ),
                MoveKind::Place => format!(
                    "place finger {} on edge {} at s {:.6} (closure interval {:.6} .. {:.6})",
                    m.finger + 1,
                    m.to.edge,
                    m.to.s,
                    m.interval.map_or(f64::NAN, |i| i.lo),
                    m.interval.map_or(f64::NAN, |i| i.hi),
                ),
            };
            let _ = writeln!(out, "  {:>2}. {what}", n + 1);
        }
        out
    }
}
