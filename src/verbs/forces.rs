//! `polygrasp forces`: contact forces that apply a wrench.

use super::fail::{in_file, Fail};
use super::output::emit_record;
use super::scene_file::{load_scene, parse_wrench, SceneArgs};
use clap::Args;
use std::process::ExitCode;

/// Flags of `forces`.
#[derive(Args)]
pub struct ForcesArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The wrench the fingers must apply, FX,FY,MZ (moment about the center); to resist a
    /// disturbance D, give -D.
    #[arg(long, value_name = "FX,FY,MZ", allow_hyphen_values = true)]
    pub wrench: String,
}

/// Runs `forces`.
pub fn run(a: ForcesArgs) -> Result<ExitCode, Fail> {
    let w = parse_wrench(&a.wrench)?;
    let scene = load_scene(&a.scene)?;
    let record = polygrasp::verb::forces::forces(&scene, w)
        .map_err(|e| in_file(&e, &a.scene.scene.display().to_string()))?;
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(if record.found() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
