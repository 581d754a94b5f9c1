//! Regenerates configurations of the paper's Figures 1 to 5 into `assets/figures/`: each grasp
//! drawn with its cones, focus, the exact safe-slide intervals and, in §4.1, the paper's points.
//!
//! `cargo run --release --example paper_figures`

// An example prints what it writes.
#![allow(clippy::print_stdout)]

use polygrasp::closure::{check, CheckOptions, Contact, ContactModel, Grasp};
use polygrasp::geometry::Polygon;
use polygrasp::region::{slide, svg};
use std::path::PathBuf;

const F: fn(f64) -> ContactModel = |mu| ContactModel::Frictional { mu };
const N: ContactModel = ContactModel::Frictionless;

struct Figure {
    file: &'static str,
    title: &'static str,
    vertices: Vec<[f64; 2]>,
    contacts: Vec<Contact>,
}

fn wedge(phi_deg: f64) -> Vec<[f64; 2]> {
    let phi = phi_deg.to_radians();
    vec![
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0 * phi.cos() * phi.cos(), 3.0 * phi.cos() * phi.sin()],
    ]
}

fn c(edge: usize, s: f64, model: ContactModel) -> Contact {
    Contact { edge, s, model }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let trapezoid = vec![[0.0, 0.0], [3.0, 0.0], [2.2, 1.2], [0.6, 1.2]];
    let triangle = vec![[0.0, 0.0], [2.0, 0.0], [1.0, 3f64.sqrt()]];
    let figures = vec![
        Figure {
            file: "fig1-normal-force-focus.svg",
            title: "Fig. 1: normal force focus, one frictional finger (eq. 14)",
            vertices: triangle.clone(),
            contacts: vec![c(0, 0.5, F(0.3)), c(1, 0.5, N), c(2, 0.5, N)],
        },
        Figure {
            file: "fig2b-fnn.svg",
            title: "Fig. 2.b: finger 1 frictional, finger 3 slides on AE (eq. 20)",
            vertices: wedge(20.0),
            contacts: vec![c(0, 0.3, F(0.5)), c(0, 0.7, N), c(2, 0.6, N)],
        },
        Figure {
            file: "fig2b-nfn.svg",
            title: "Fig. 2.b: finger 2 frictional, finger 3 slides on E'C' (eq. 21)",
            vertices: wedge(20.0),
            contacts: vec![c(0, 0.3, N), c(0, 0.7, F(0.5)), c(2, 0.4, N)],
        },
        Figure {
            file: "fig2c-nnf.svg",
            title: "Fig. 2.c: finger 3 frictional, placed in the strip BD (eqs. 22-23)",
            vertices: wedge(20.0),
            contacts: vec![c(0, 0.3, N), c(0, 0.7, N), c(2, 0.45, F(0.5))],
        },
        Figure {
            file: "fig3a-ffn.svg",
            title: "Fig. 3.a: fingers 1 and 2 frictional, finger 3 slides on AC (eq. 24)",
            vertices: wedge(20.0),
            contacts: vec![c(0, 0.3, F(0.5)), c(0, 0.7, F(0.5)), c(2, 0.5, N)],
        },
        Figure {
            file: "fig3b-fff.svg",
            title: "Fig. 3.b: three frictional fingers, BC (eqs. 25-28)",
            vertices: wedge(20.0),
            contacts: vec![c(0, 0.3, F(0.5)), c(0, 0.7, F(0.5)), c(2, 0.5, F(0.5))],
        },
        Figure {
            file: "fig4a-opposite.svg",
            title: "Fig. 4.a: opposite normals, finger 3 frictional (eq. 33)",
            vertices: trapezoid.clone(),
            contacts: vec![c(2, 0.7, N), c(0, 0.5, N), c(1, 0.5, F(2.5))],
        },
        Figure {
            file: "fig4b-opposite.svg",
            title: "Fig. 4.b: opposite normals, finger 2 frictional (eq. 32)",
            vertices: trapezoid.clone(),
            contacts: vec![c(2, 0.7, N), c(0, 0.45, F(0.6)), c(1, 0.2, N)],
        },
        Figure {
            file: "fig5-all-parallel.svg",
            title: "Fig. 5: all normals parallel (eqs. 38-41)",
            vertices: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            contacts: vec![c(0, 0.5, F(0.5)), c(2, 0.2, F(0.5)), c(2, 0.8, F(0.5))],
        },
    ];
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/figures");
    std::fs::create_dir_all(&dir)?;
    for fig in figures {
        let polygon = Polygon::from_coords(&fig.vertices)?;
        let grasp = Grasp::new(&polygon, None, &fig.contacts)?;
        let report = check(&grasp, &CheckOptions::default())?;
        // Fingers 1 and 2 slide frictionless (the paper's sliding finger); finger 3 keeps its
        // model, so a frictional finger 3 shows where it may be placed.
        let slides = (0..3)
            .map(|f| {
                let model = if f == 2 { fig.contacts[2].model } else { N };
                slide(&grasp, f, model)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let doc = svg::grasp_figure(&polygon, &grasp, &report, &slides, fig.title);
        let path = dir.join(fig.file);
        ::svg::save(&path, &doc)?;
        println!(
            "{:<28} {:<11} {}",
            fig.file,
            report.verdict.as_str(),
            report.configuration.map_or("-", |c| c.name())
        );
    }
    Ok(())
}
