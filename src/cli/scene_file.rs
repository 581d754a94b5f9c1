//! The scene file every verb but `batch` reads, and the flags that go with it.

use super::fail::{fail, Fail};
use clap::Args;
use polygrasp::batch;
use polygrasp::scene::{ContactSpec, Scene, SceneOverrides};
use std::path::{Path, PathBuf};

/// The scene file and what may replace or add to it.
#[derive(Args)]
pub struct SceneArgs {
    /// The scene file (JSON: vertices, optional center, mu, contacts).
    pub scene: PathBuf,
    /// A contact added after the file's own (or in their place, with --contacts-only):
    /// EDGE:S[:MODEL[:MU]], MODEL frictional or frictionless (unique prefixes accepted), MU the
    /// contact's own coefficient.
    #[arg(long = "contact", value_name = "EDGE:S[:MODEL[:MU]]")]
    pub contacts: Vec<String>,
    /// Use only the --contact flags' contacts, in place of the file's (one object file, many
    /// candidate grasps).
    #[arg(long)]
    pub contacts_only: bool,
    /// The default coefficient of friction, in place of the scene's.
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    pub mu: Option<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

/// A scene file's text, or a one-line error naming it: at most [`batch::MAX_LINE`] bytes (the
/// limit of a batch line too), read no further than that.
pub fn read_scene_file(path: &Path) -> Result<String, Fail> {
    use std::io::Read;
    if let Some(served) = super::served::read(path) {
        return served.map_err(fail);
    }
    let name = path.display();
    let file = std::fs::File::open(path).map_err(|e| fail(format!("{name}: cannot read: {e}")))?;
    let mut bytes = Vec::new();
    file.take(batch::MAX_LINE as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(format!("{name}: cannot read: {e}")))?;
    if bytes.len() > batch::MAX_LINE {
        return Err(fail(format!(
            "{name}: cannot read: the file is larger than {} bytes (16 MiB), the most a scene may be",
            batch::MAX_LINE
        )));
    }
    String::from_utf8(bytes).map_err(|e| fail(format!("{name}: cannot read: not UTF-8 ({e})")))
}

/// The scene `text` read from `path`, with `overrides`; an error names the file, unless it is
/// about a flag.
pub fn parse_scene(path: &Path, text: &str, overrides: &SceneOverrides) -> Result<Scene, Fail> {
    Scene::from_json(text, overrides).map_err(|f| {
        if f.error.field.starts_with("--") {
            fail(f.error)
        } else {
            fail(format!("{}: {}", path.display(), f.error))
        }
    })
}

/// The scene of the flags: the file, its contacts and `--contact`, `--mu`.
pub fn load_scene(args: &SceneArgs) -> Result<Scene, Fail> {
    let text = read_scene_file(&args.scene)?;
    let contacts = args
        .contacts
        .iter()
        .map(|c| ContactSpec::parse_flag(c))
        .collect::<Result<Vec<_>, _>>()
        .map_err(fail)?;
    let overrides = if args.contacts_only {
        SceneOverrides::replacing(contacts, args.mu)
    } else {
        SceneOverrides::new(contacts, args.mu)
    };
    parse_scene(&args.scene, &text, &overrides)
}

/// The scene's name, or its file's.
pub fn scene_title(scene: &Scene, args: &SceneArgs) -> String {
    scene
        .name
        .clone()
        .unwrap_or_else(|| args.scene.display().to_string())
}

/// Parses `--wrench FX,FY,MZ`.
pub fn parse_wrench(text: &str) -> Result<[f64; 3], Fail> {
    polygrasp::api::parse_wrench("--wrench", text).map_err(fail)
}
