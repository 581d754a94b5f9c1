//! `polygrasp regions`: certified independent contact regions.

use super::fail::{in_file, Fail};
use super::output::{emit_record, with_progress, write_figure, FigureArgs};
use super::scene_file::{load_scene, scene_title, SceneArgs};
use clap::Args;
use std::process::ExitCode;

/// Flags of `regions`.
#[derive(Args)]
pub struct RegionsArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The hand: one letter per finger, F frictional, N frictionless (2 to 5 fingers; default
    /// the scene's contacts' models, else three frictional fingers).
    #[arg(long, value_name = "LETTERS")]
    pub models: Option<String>,
    /// One edge per finger, in finger order: I for finger 1, J for finger 2, K for finger 3, and
    /// so on, e.g. 0,2,4 (default: the best region of every choice of distinct edges).
    #[arg(long, value_name = "I,J,K")]
    pub edges: Option<String>,
    /// Only regions in which every grasp has L1 epsilon at least E (certified).
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    pub min_epsilon: Option<f64>,
    /// Show the K best regions (default 10 in text, all with --json).
    #[arg(long, value_name = "K")]
    pub top: Option<usize>,
    /// Fingers are discs of this radius: every place of a region is reachable by them.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart everywhere in a region.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub min_spacing: Option<f64>,
    #[command(flatten)]
    pub figure: FigureArgs,
}

/// Runs `regions`.
pub fn run(a: RegionsArgs) -> Result<ExitCode, Fail> {
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let edges = a
        .edges
        .as_deref()
        .map(super::object::edges_per_finger)
        .transpose()?;
    let title = scene_title(&scene, &a.scene);
    let request = polygrasp::verb::regions::RegionsRequest {
        models: a.models.clone(),
        edges,
        min_epsilon: a.min_epsilon,
        top: Some(a.top.unwrap_or(if a.scene.json { usize::MAX } else { 10 })),
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
        figure: a.figure.output.is_some().then_some(title),
    };
    // The progress bar's length: the edge choices of the hand (a bad hand is reported below).
    let fingers = polygrasp::verb::regions::hand_models(&scene, &request).map_or(3, |m| m.len());
    let choices = if request.edges.is_some() {
        1
    } else {
        polygrasp::region::map::choose(scene.polygon.num_edges(), fingers)
    };
    let (record, figure) = with_progress(choices as u64, "edge choices", |progress| {
        polygrasp::verb::regions::regions(&scene, &request, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if let (Some(_), Some(doc)) = (&a.figure.output, &figure) {
        write_figure(doc, &a.figure)?;
    }
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    // Exit 1 when no region was found.
    Ok(if record.found > 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
