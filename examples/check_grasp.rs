//! Check a grasp from Rust: build a polygon, place three fingers, ask for the verdict.
//!
//! `cargo run --example check_grasp`

// An example prints its results.
#![allow(clippy::print_stdout)]

use polygrasp::closure::{check, CheckOptions, Contact, Grasp};
use polygrasp::geometry::Polygon;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // An equilateral triangle, counter-clockwise; edge i runs from vertex i to vertex i+1.
    let triangle = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]])?;
    // One frictional finger and two frictionless ones at the edge midpoints: their normals meet
    // at the centroid (the paper's normal force focus), so friction at one finger is enough.
    for mu in [None, Some(0.2)] {
        let first = match mu {
            Some(mu) => Contact::frictional(0, 0.5, mu),
            None => Contact::frictionless(0, 0.5),
        };
        let contacts = [
            first,
            Contact::frictionless(1, 0.5),
            Contact::frictionless(2, 0.5),
        ];
        let grasp = Grasp::new(&triangle, None, &contacts)?;
        let report = check(&grasp, &CheckOptions::default())?;
        println!(
            "finger 1 {:>12}: {:<10} epsilon {:.6}  ({})",
            first.model.name(),
            report.verdict.as_str(),
            report.epsilon,
            report.configuration.map_or("-", |c| c.name()),
        );
    }
    Ok(())
}
