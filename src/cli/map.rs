//! `polygrasp map`: a feasibility map over two fingers, or the atlas of every edge triple.

use super::fail::{fail, in_file, Fail};
use super::output::Text;
use super::output::{emit_record, with_progress, write_figure, FigureArgs};
use super::scene_file::{load_scene, scene_title, SceneArgs};
use clap::Args;
use polygrasp::region::map::{Atlas, AtlasPanel, FeasibilityMap};
use polygrasp::scene::Scene;
use std::fmt::Write as _;
use std::process::ExitCode;

/// Flags of `map`.
#[derive(Args)]
pub struct MapArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The two fingers mapped, from 1: rows over the first, the second exact, the others fixed
    /// (default: the last two).
    #[arg(long, value_name = "A,B")]
    pub fingers: Option<String>,
    /// The edges of the two mapped fingers: J for the first (the rows), K for the second (exact
    /// along each row), e.g. 0,2 (default: where the scene puts them).
    #[arg(long, value_name = "J,K")]
    pub edges: Option<String>,
    /// Rows of the map (finger 2 positions), or cells per side of each atlas panel
    /// (default: 200 for a map; 64 for an atlas, or less down to 8 as its work allows).
    #[arg(long, value_name = "N")]
    pub resolution: Option<usize>,
    /// Every triple of distinct features (runs of edges whose normal turns less than
    /// --feature-angle; one edge each on a polygon of sharp corners) instead of one map: fingers 1
    /// and 2 on a grid, finger 3 exact. Models from the scene's three contacts, else all
    /// frictional with the default mu.
    #[arg(long)]
    pub atlas: bool,
    /// With --atlas: features are cut where the outward normal turns this many degrees (more
    /// than 0, less than 180; default 25, raised by a quarter at a time while the atlas would be
    /// too large).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub feature_angle: Option<f64>,
    /// Fingers are discs of this radius: places out of their reach are left out of the map and
    /// drawn as such (not with --atlas).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (not with --atlas).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub min_spacing: Option<f64>,
    /// No contact closer than D to a vertex, along its edge (a finger cannot stand on a
    /// corner): the mapped finger's set is cut to it (not with --atlas).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub edge_margin: Option<f64>,
    /// With --atlas: the figure shows the panels whose closure fraction is at least F (0 to 1;
    /// 0 shows every one); by default those with some closure.
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub min_fraction: Option<f64>,
    /// With --atlas: the figure shows only the K panels of largest fraction, best first.
    #[arg(long, value_name = "K")]
    pub top: Option<usize>,
    #[command(flatten)]
    pub figure: FigureArgs,
}

/// Parses `--edges J,K`, the two mapped fingers' edges, each checked against the polygon.
fn edge_pair(text: &str, scene: &Scene) -> Result<(usize, usize), Fail> {
    let bad = || {
        fail(format!(
            "--edges {text}: expected J,K, two edge numbers, e.g. 1,2"
        ))
    };
    let (j, k) = text.split_once(',').ok_or_else(bad)?;
    let j: usize = j.trim().parse().map_err(|_| bad())?;
    let k: usize = k.trim().parse().map_err(|_| bad())?;
    polygrasp::api::check_edges(scene, text, &[j, k]).map_err(fail)?;
    Ok((j, k))
}

/// Runs `map` (and `map --atlas`).
pub fn run(a: MapArgs) -> Result<ExitCode, Fail> {
    if a.atlas {
        return run_atlas(a);
    }
    polygrasp::api::map::atlas_view(false, a.min_fraction, a.top).map_err(|e| fail(e.message))?;
    if a.feature_angle.is_some() {
        return Err(fail(
            "--feature-angle cuts an atlas's features: give --atlas",
        ));
    }
    let most = polygrasp::region::svg::MAX_FIGURE_ROWS;
    if a.figure.output.is_some() && a.resolution.is_some_and(|r| r > most) {
        return Err(fail(format!(
            "--resolution {}: a map figure (-o) draws at most {most} rows (each far below a pixel beyond that); ask for fewer, or leave -o out for the map itself",
            a.resolution.unwrap_or(0)
        )));
    }
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    polygrasp::api::require_fingers(&scene, "map").map_err(|e| in_file(&e, &file))?;
    let edges = a
        .edges
        .as_deref()
        .map(|t| edge_pair(t, &scene))
        .transpose()?;
    let fingers = match &a.fingers {
        Some(text) => {
            let bad = || {
                fail(format!(
                    "--fingers {text}: expected A,B, two finger numbers from 1, e.g. 2,3"
                ))
            };
            let (x, y) = text.split_once(',').ok_or_else(bad)?;
            Some((
                x.trim().parse::<usize>().map_err(|_| bad())?,
                y.trim().parse::<usize>().map_err(|_| bad())?,
            ))
        }
        None => None,
    };
    let request = polygrasp::api::map::MapRequest {
        fingers,
        edges,
        resolution: a.resolution,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
        edge_margin: a.edge_margin,
    };
    let rows = a.resolution.unwrap_or(200);
    let map = with_progress(rows as u64, "rows", |progress| {
        polygrasp::api::map::feasibility_map(&scene, &request, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if a.figure.output.is_some() {
        let title = scene_title(&scene, &a.scene);
        write_figure(&polygrasp::region::svg::map_figure(&map, &title), &a.figure)?;
    }
    emit_record(a.scene.json, &map)?;
    // Exit 1 when no row has a place with closure.
    Ok(if map.rows.iter().any(|r| !r.set.intervals.is_empty()) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn run_atlas(a: MapArgs) -> Result<ExitCode, Fail> {
    let view = polygrasp::api::map::atlas_view(true, a.min_fraction, a.top)
        .map_err(|e| fail(e.message))?;
    if a.finger_radius.is_some() || a.min_spacing.is_some() {
        return Err(fail(
            "--atlas: fingers with a size are not drawn in an atlas; map one triple with --edges",
        ));
    }
    if a.edge_margin.is_some() {
        return Err(fail(
            "--atlas: an edge margin is not drawn in an atlas; map one triple with --edges",
        ));
    }
    if a.edges.is_some() {
        return Err(fail(
            "--edges: an atlas covers every triple of edges; leave --edges out",
        ));
    }
    if a.fingers.is_some() {
        return Err(fail(
            "--fingers: an atlas maps fingers 1 and 2 of every triple of edges; leave --fingers out",
        ));
    }
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    polygrasp::api::three_models(&scene, "--atlas").map_err(|e| in_file(&e, &file))?;
    // Counted, not listed: the library refuses an atlas too large before listing anything.
    let angle = a
        .feature_angle
        .unwrap_or(polygrasp::region::features::DEFAULT_FEATURE_ANGLE);
    let features = polygrasp::region::features::features(&scene.polygon, angle).len();
    let triples = polygrasp::region::map::choose(features, 3);
    let atlas = with_progress(triples as u64, "triples", |progress| {
        polygrasp::api::map::atlas(&scene, a.resolution, a.feature_angle, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if a.figure.output.is_some() {
        let title = scene_title(&scene, &a.scene);
        write_figure(
            &polygrasp::region::svg::atlas_figure(&atlas, &title, &view),
            &a.figure,
        )?;
    }
    emit_record(a.scene.json, &atlas)?;
    // Exit 1 when no triple of edges has any grasp with closure.
    Ok(if atlas.panels.iter().any(|p| p.fraction > 0.0) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

impl Text for FeasibilityMap {
    fn text(&self) -> String {
        let with = self
            .rows
            .iter()
            .filter(|r| !r.set.intervals.is_empty())
            .count();
        let (a, b) = self.fingers;
        let fixed: Vec<String> = (0..self.edges.len())
            .filter(|&f| f != a && f != b)
            .map(|f| {
                format!(
                    "finger {} on edge {} at s {}",
                    f + 1,
                    self.edges[f],
                    self.s[f]
                )
            })
            .collect();
        let fixed = if fixed.is_empty() {
            String::new()
        } else {
            format!("{}, ", fixed.join(", "))
        };
        format!(
            "map: {fixed}finger {} over edge {}, finger {} over edge {} (exact)\n  {} rows, {with} with closure; closure on {:.4}% of the square; largest epsilon {:.6}\n",
            a + 1,
            self.edges[a],
            b + 1,
            self.edges[b],
            self.rows.len(),
            100.0 * self.fraction,
            self.max_epsilon
        )
    }
}

impl Text for Atlas {
    fn text(&self) -> String {
        let mut panels: Vec<&AtlasPanel> = self.panels.iter().collect();
        panels.sort_by(|a, b| b.fraction.total_cmp(&a.fraction));
        if !self.per_edge() {
            let mut out = format!(
                "atlas: {} feature triples ({} features: runs of edges whose normal turns less than {} degrees), {} x {} grid over fingers 1 and 2 along theirs, finger 3 exact along its own\n",
                self.panels.len(),
                self.features.len(),
                self.feature_angle,
                self.grid,
                self.grid
            );
            for (i, f) in self.features.iter().enumerate() {
                let _ = writeln!(
                    out,
                    "  feature F{i}: edges {}..{} ({} of them, length {:.6})",
                    f.edges[0],
                    f.edges[f.edges.len() - 1],
                    f.edges.len(),
                    f.length
                );
            }
            panel_lines(&mut out, &panels, "features", "F", |p| p.features);
            return out;
        }
        let mut out = format!(
            "atlas: {} edge triples, {} x {} grid over fingers 1 and 2, finger 3 exact\n",
            self.panels.len(),
            self.grid,
            self.grid
        );
        panel_lines(&mut out, &panels, "edges", "", |p| p.edges);
        out
    }
}

/// One line per atlas panel: `  {word} {prefix}a,{prefix}b,{prefix}c  closure on X% of the cube`,
/// the panel named by `ids` (its edges, or its features).
fn panel_lines(
    out: &mut String,
    panels: &[&AtlasPanel],
    word: &str,
    prefix: &str,
    ids: impl Fn(&AtlasPanel) -> [usize; 3],
) {
    for p in panels {
        let [a, b, c] = ids(p);
        let _ = writeln!(
            out,
            "  {word} {prefix}{a},{prefix}{b},{prefix}{c}  closure on {:.4}% of the cube",
            100.0 * p.fraction
        );
    }
}
