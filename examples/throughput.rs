//! Times polygrasp's compute alone on an NDJSON file of scenes: every line parsed first, then the
//! hull verdict of each (and, separately, the whole `check`: verdict, epsilon, class). Prints one
//! JSON line; `benches/peers/compare.py` reads it.
//!
//! `cargo run --release --example throughput -- INPUT.ndjson`

// An example prints its result.
#![allow(clippy::print_stdout)]

use polygrasp::closure::hull::{verdict, HULL_TOL};
use polygrasp::closure::{check, CheckOptions};
use polygrasp::scene::{Scene, SceneOverrides};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: throughput INPUT.ndjson")?;
    let text = std::fs::read_to_string(&path)?;
    let t0 = Instant::now();
    let scenes: Vec<Scene> = text
        .lines()
        .filter_map(|l| Scene::from_json(l, &SceneOverrides::default()).ok())
        .collect();
    let parse = t0.elapsed().as_secs_f64();
    // Repeat the compute until it has run for a while, so the figure is not one cold pass.
    let mut rounds = 0;
    let mut closures = 0usize;
    let t1 = Instant::now();
    while rounds == 0 || t1.elapsed().as_secs_f64() < 1.0 {
        closures = scenes
            .iter()
            .filter(|s| verdict(&s.grasp, HULL_TOL).is_closure())
            .count();
        rounds += 1;
    }
    let verdict_s = t1.elapsed().as_secs_f64() / rounds as f64;
    let options = CheckOptions::default();
    let mut rounds = 0;
    let t2 = Instant::now();
    while rounds == 0 || t2.elapsed().as_secs_f64() < 1.0 {
        for s in &scenes {
            std::hint::black_box(check(&s.grasp, &options)?);
        }
        rounds += 1;
    }
    let check_s = t2.elapsed().as_secs_f64() / rounds as f64;
    println!(
        "{{\"grasps\": {}, \"closures\": {closures}, \"parse_s\": {parse}, \"verdict_s\": {verdict_s}, \"check_s\": {check_s}}}",
        scenes.len()
    );
    Ok(())
}
