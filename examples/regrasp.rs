//! A regrasp script to copy: load an object, plan from one three-finger grasp to another without
//! letting go, print the moves, draw the storyboard.
//!
//! `cargo run --release --example regrasp [OUT.svg]` (default `target/regrasp.svg`)

// An example prints its results.
#![allow(clippy::print_stdout)]

use polygrasp::closure::Contact;
use polygrasp::region::plan::{plan, MoveKind, Problem, Stop, DEFAULT_MAX_MOVES};
use polygrasp::region::svg::plan_figure;
use polygrasp::scene::{Scene, SceneOverrides};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The object: any scene file; its own contacts, if any, are not used here.
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/objects/hexagon.json");
    let scene = Scene::from_json(&std::fs::read_to_string(&path)?, &SceneOverrides::default())
        .map_err(|f| format!("{}: {}", path.display(), f.error))?;
    let hexagon = &scene.polygon;

    // Fingers 1 and 2 face each other on edges 0 and 3, finger 3 is on edge 1; all frictional.
    let mu = 0.4;
    let start = [
        Contact::frictional(0, 0.5, mu),
        Contact::frictional(3, 0.5, mu),
        Contact::frictional(1, 0.5, mu),
    ];
    // The goal: finger 2 on edge 4 and finger 3 on edge 3. Each finger keeps its model.
    let goal = [
        Stop { edge: 0, s: 0.5 },
        Stop { edge: 4, s: 0.5 },
        Stop { edge: 3, s: 0.3 },
    ];
    let problem = Problem {
        polygon: hexagon,
        center: None,
        start,
        goal,
        demand: None,
        max_moves: DEFAULT_MAX_MOVES,
        budget: Default::default(),
        reach: None,
    };
    let result = plan(&problem)?;

    match &result.reason {
        Some(why) => println!("no plan: {why}"),
        None => {
            println!(
                "{} moves, swept length {:.4} ({} grasps searched)",
                result.moves.len(),
                result.swept,
                result.expanded
            );
            for (n, m) in result.moves.iter().enumerate() {
                let what = match m.kind {
                    MoveKind::Slide => format!(
                        "slide finger {} on edge {} from s {:.4} to {:.4}",
                        m.finger + 1,
                        m.from.edge,
                        m.from.s,
                        m.to.s
                    ),
                    MoveKind::Lift => {
                        format!("lift finger {} off edge {}", m.finger + 1, m.from.edge)
                    }
                    MoveKind::Place => format!(
                        "place finger {} on edge {} at s {:.4}",
                        m.finger + 1,
                        m.to.edge,
                        m.to.s
                    ),
                };
                println!("{:>3}. {what}", n + 1);
            }
        }
    }

    let out = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/regrasp.svg"));
    std::fs::write(
        &out,
        plan_figure(&problem, &result, "hexagon regrasp", None).to_string(),
    )?;
    println!("storyboard: {}", out.display());
    Ok(())
}
