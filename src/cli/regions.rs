//! `polygrasp regions`: certified independent contact regions.

use super::fail::{in_file, Fail};
use super::output::Text;
use super::output::{emit_record, outcome, with_progress, write_figure, FigureArgs};
use super::scene_file::{load_scene, scene_title, SceneArgs};
use clap::Args;
use polygrasp::api::regions::RegionsRecord;
use std::fmt::Write as _;
use std::process::ExitCode;

/// Flags of `regions`.
#[derive(Args)]
pub struct RegionsArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The hand: one letter per finger, F frictional, N frictionless (2 to 5 fingers; default
    /// the scene's contacts' models, else three frictional fingers).
    #[arg(long, value_name = "LETTERS")]
    pub models: Option<String>,
    /// One edge per finger, in finger order: I for finger 1, J for finger 2, K for finger 3, and
    /// so on, e.g. 0,2,4 (default: the best region of every choice of edges, two fingers on one edge
    /// among them).
    #[arg(long, value_name = "I,J,K")]
    pub edges: Option<String>,
    /// Only regions in which every grasp has L1 epsilon at least E (certified).
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    pub min_epsilon: Option<f64>,
    /// Show the K best regions (default 10 in text; all with --json, or 10 when the part's
    /// choices of edges, weighted by a choice's work (1 for three fingers, 4 for four, 9 for
    /// five), are more than 200000).
    #[arg(long, value_name = "K")]
    pub top: Option<usize>,
    /// The regions listed are certified the best to within T: no region not listed has a
    /// certified epsilon lower bound above the last one's by more than T.
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub gap: Option<f64>,
    /// Stop searching after S seconds with the regions found so far (`complete: false`): an
    /// anytime answer.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = polygrasp::synthesis::best::DEFAULT_TIME_LIMIT)]
    pub time_limit: f64,
    /// Fingers are discs of this radius: every place of a region is reachable by them.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart everywhere in a region.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub min_spacing: Option<f64>,
    /// No contact closer than D to a vertex, along its edge (a finger cannot stand on a
    /// corner): no segment reaches within it.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub edge_margin: Option<f64>,
    #[command(flatten)]
    pub figure: FigureArgs,
}

/// Runs `regions`.
pub fn run(a: RegionsArgs) -> Result<ExitCode, Fail> {
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let edges = a
        .edges
        .as_deref()
        .map(super::object::edges_per_finger)
        .transpose()?;
    let title = scene_title(&scene, &a.scene);
    let time_limit = Some(
        polygrasp::synthesis::BestOptions::time_limit_of(a.time_limit)
            .map_err(|e| super::fail::fail(format!("--time-limit: {e}")))?,
    );
    let request = polygrasp::api::regions::RegionsRequest {
        models: a.models.clone(),
        edges,
        min_epsilon: a.min_epsilon,
        top: a.top.or((!a.scene.json).then_some(10)),
        time_limit,
        gap: a.gap,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
        edge_margin: a.edge_margin,
        figure: a.figure.output.is_some().then_some(title),
    };
    // The progress bar's length: the edge choices of the hand (a bad hand is reported below).
    let fingers = polygrasp::api::regions::hand_models(&scene, &request).map_or(3, |m| m.len());
    // Unknown (0: a counter) when the search is best-first over chains.
    let choices = if request.edges.is_some() {
        1
    } else {
        // Choices with repetition (two fingers may share an edge): C(n + K - 1, K).
        let all = polygrasp::region::map::choose(scene.polygon.num_edges() + fingers - 1, fingers);
        if request.top.is_none() && polygrasp::synthesis::regions::lists_every_region(all, fingers)
        {
            all
        } else {
            0
        }
    };
    let (record, figure) = with_progress(choices as u64, "edge choices", |progress| {
        polygrasp::api::regions::regions(&scene, &request, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if let (Some(_), Some(doc)) = (&a.figure.output, &figure) {
        write_figure(doc, &a.figure)?;
    }
    emit_record(a.scene.json, &record)?;
    // Exit 1 when no region was found.
    Ok(outcome(record.found > 0, record.complete))
}

impl Text for RegionsRecord {
    fn text(&self) -> String {
        let mut out = String::new();
        let quality = if self.min_epsilon > 0.0 {
            format!(" and epsilon at least {}", self.min_epsilon)
        } else {
            String::new()
        };
        if self.regions.is_empty() {
            let _ = writeln!(
                out,
                "no certified region: no grasp on these edges has closure{quality} with a margin"
            );
        } else {
            let _ = writeln!(
                out,
                "{} of {} certified regions (every grasp inside has closure{quality}), ranked by the epsilon of the best grasp in the region, then by the shortest segment",
                self.regions.len(),
                self.found
            );
        }
        for (k, (r, d)) in self.regions.iter().zip(&self.details).enumerate() {
            let segs: Vec<String> = r
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    format!(
                        "finger {}: edge {} s {:.6} .. {:.6}",
                        i + 1,
                        s.edge,
                        s.lo,
                        s.hi
                    )
                })
                .collect();
            let _ = writeln!(out, "region {:>2}  {}", k + 1, segs.join("   "));
            let lengths: Vec<String> = d.lengths.iter().map(|l| format!("{l:.6}")).collect();
            let cover = match d.cover_boxes {
                1 => "certified on one box".to_string(),
                n => format!("certified on a cover of {n} boxes"),
            };
            let maximal = match d.maximal_within {
                Some(0.0) => "maximal: every segment spans its edge".to_string(),
                Some(m) => format!("maximal within {m:.6}"),
                None => "maximality not proven".to_string(),
            };
            let _ = writeln!(
                out,
                "        lengths {} (shortest {:.6}), epsilon >= {:.6} everywhere (certified; {:.6} at the worst corner), seed from {} (epsilon {:.6}), {cover}, {maximal}",
                lengths.join(" "), d.shortest, d.epsilon_lower_bound, d.epsilon_worst_corner, d.seeded_from, d.seed_epsilon
            );
        }
        if self.complete && self.gap > 0.0 {
            let _ = writeln!(
                out,
                "{} choices of edges searched, best-first over chains of edges: no region not listed is better than the last by more than {}",
                self.searched, self.gap
            );
        } else if !self.complete {
            let _ = writeln!(
                out,
                "incomplete: the search stopped after {} choices of edges (--time-limit, or its queue full); every grasp on a choice not searched has epsilon at most {:.6}",
                self.searched, self.unsearched_bound
            );
        }
        out
    }
}
