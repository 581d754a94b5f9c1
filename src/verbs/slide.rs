//! `polygrasp slide`: where one finger may slide while the others stay put.

use super::fail::{fail, in_file, Fail};
use super::output::emit_record;
use super::scene_file::{load_scene, SceneArgs};
use clap::Args;
use polygrasp::scene::parse_model;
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
    let most = polygrasp::verb::MAX_FINGERS;
    if !(1..=most).contains(&a.finger) {
        return Err(fail(format!(
            "--finger: must be from 1 to {most}, got {}",
            a.finger
        )));
    }
    parse_model(&a.model, true).map_err(|e| fail(format!("--model: {e}")))?;
    let scene = load_scene(&a.scene)?;
    let record = polygrasp::verb::slide::slide(&scene, a.finger, &a.model)
        .map_err(|e| in_file(&e, &a.scene.scene.display().to_string()))?;
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    // Exit 1 when the finger may be nowhere on its edge.
    Ok(if record.intervals.is_empty() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}
