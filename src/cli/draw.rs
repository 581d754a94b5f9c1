//! `polygrasp draw`: the grasp's figure.

use super::fail::{fail, Fail};
use super::output::{write_figure, FigureArgs};
use super::scene_file::{load_scene, scene_title, SceneArgs};
use clap::Args;
use std::process::ExitCode;

/// Flags of `draw`.
#[derive(Args)]
pub struct DrawArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    #[command(flatten)]
    pub figure: FigureArgs,
}

/// Runs `draw`.
pub fn run(a: DrawArgs) -> Result<ExitCode, Fail> {
    if a.scene.json {
        // Accepted and ignored before: say so instead.
        return Err(fail(
            "--json: draw writes a figure, not a JSON document (check --json gives the grasp's numbers)",
        ));
    }
    let scene = load_scene(&a.scene)?;
    if scene.contacts.is_empty() {
        return Err(fail(format!(
            "{}: contacts: the scene has no contacts: give them in the file or with --contact",
            a.scene.scene.display()
        )));
    }
    let title = scene_title(&scene, &a.scene);
    let doc =
        polygrasp::api::draw::grasp_figure(&scene.polygon, &scene.grasp, &title).map_err(fail)?;
    write_figure(&doc, &a.figure)?;
    Ok(ExitCode::SUCCESS)
}
