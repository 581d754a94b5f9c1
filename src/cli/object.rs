//! What the synthesis verbs, `sample` and `best`, share: the object file, the hand (`--models`),
//! where the fingers may go (`--edges`) and their size (`--finger-radius`, `--min-spacing`).

use super::fail::{fail, Fail};
use super::scene_file::{parse_scene, read_scene_file};
use clap::Args;
use polygrasp::scene::{Scene, SceneOverrides};
use polygrasp::synthesis::Problem;
use std::path::PathBuf;

/// The object and how to print.
#[derive(Args)]
pub struct ObjectArgs {
    /// The object file (JSON: vertices, optional center and mu). Contacts in it are ignored.
    pub object: PathBuf,
    /// The coefficient of friction of the frictional fingers, in place of the file's mu.
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    pub mu: Option<f64>,
}

/// The hand, where it may go, and how big its fingers are.
#[derive(Args)]
pub struct HandArgs {
    /// The fingers' models, one letter per finger in the paper's notation: F frictional, N
    /// frictionless (2 to 5 fingers).
    #[arg(long, value_name = "LETTERS", default_value = "FFF")]
    pub models: String,
    /// One edge per finger, in finger order, e.g. 0,2,4 (default: every finger anywhere on the
    /// boundary).
    #[arg(long, value_name = "I,J,K")]
    pub edges: Option<String>,
    /// Fingers are discs of this radius touching from outside, clear of the object and of each
    /// other (default 0: points).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub finger_radius: Option<f64>,
    /// Contact points at least this far apart (default 0).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub min_spacing: Option<f64>,
    /// No contact closer than D to a vertex, along its edge (a finger cannot stand on a
    /// corner): no placement is made within it (default 0).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub edge_margin: Option<f64>,
}

/// Reads an object file (its contacts, if any, are not used), with a note on stderr when it
/// holds contacts.
pub fn load_object(args: &ObjectArgs, verb: &str) -> Result<Scene, Fail> {
    let path = args.object.display();
    let text = read_scene_file(&args.object)?;
    let scene = parse_scene(
        &args.object,
        &text,
        &SceneOverrides::new(Vec::new(), args.mu),
    )?;
    if !scene.contacts.is_empty() {
        eprintln!(
            "polygrasp: note: {verb} ignores the {} contacts of {path}: it places the fingers itself",
            scene.contacts.len()
        );
    }
    Ok(scene)
}

/// The synthesis problem the flags describe.
pub fn problem(scene: &Scene, hand: &HandArgs) -> Result<Problem, Fail> {
    let edges = hand.edges.as_deref().map(edges_per_finger).transpose()?;
    let request = polygrasp::api::hand::HandRequest {
        models: hand.models.clone(),
        edges,
        finger_radius: hand.finger_radius,
        min_spacing: hand.min_spacing,
        edge_margin: hand.edge_margin,
    };
    polygrasp::api::hand::problem(scene, &request).map_err(|e| fail(e.message))
}

/// Parses `--edges I,J,K,...`, one edge number per finger (the verb checks them against the
/// polygon and the hand).
pub fn edges_per_finger(text: &str) -> Result<Vec<usize>, Fail> {
    text.split(',')
        .map(|p| p.trim().parse::<usize>())
        .collect::<Result<Vec<_>, _>>()
        .map_err(|_| {
            fail(format!(
                "--edges {text}: expected one edge number per finger, e.g. 0,2,4"
            ))
        })
}

pub use polygrasp::api::hand::hand_words;
