//! `polygrasp best`: the grasp of largest epsilon, with a certified upper bound.

use super::fail::{fail, Fail};
use super::object::{hand_words, load_object, problem, HandArgs, ObjectArgs};
use super::output::{emit, outcome, write_figure, FigureArgs};
use clap::Args;
use polygrasp::synthesis::best::{best, BestOptions, DEFAULT_GAP, DEFAULT_MAX_BOXES};
use std::fmt::Write as _;

use std::process::ExitCode;

/// Flags of `best`.
#[derive(Args)]
pub struct BestArgs {
    #[command(flatten)]
    object: ObjectArgs,
    #[command(flatten)]
    hand: HandArgs,
    /// Stop when the certified upper bound is within T of the best epsilon found (epsilon's own,
    /// scale-free units).
    #[arg(long, value_name = "T", default_value_t = DEFAULT_GAP, allow_negative_numbers = true)]
    gap: f64,
    /// Stop after evaluating this many boxes of finger positions, and report the bound reached.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_BOXES)]
    max_boxes: u64,
    /// Stop after S seconds with the best grasp so far and the bound certified so far
    /// (`complete: false`): an anytime answer.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = polygrasp::synthesis::best::DEFAULT_TIME_LIMIT)]
    time_limit: f64,
    /// Print one JSON document: contacts, epsilon, upper_bound, boxes, complete.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub(crate) figure: FigureArgs,
}

/// Runs `best`: exit 0 when a grasp with closure was found, 1 when none was.
pub fn run(a: BestArgs) -> Result<ExitCode, Fail> {
    if !(a.gap.is_finite() && a.gap > 0.0) {
        return Err(fail(format!(
            "--gap: must be a finite number > 0, got {}",
            polygrasp::geometry::Short(a.gap)
        )));
    }
    let max = polygrasp::synthesis::best::MAX_BOXES;
    if a.max_boxes == 0 || a.max_boxes > max {
        return Err(fail(format!(
            "--max-boxes: must be from 1 to {max}, got {}",
            a.max_boxes
        )));
    }
    let time_limit =
        BestOptions::time_limit_of(a.time_limit).map_err(|e| fail(format!("--time-limit: {e}")))?;
    let scene = load_object(&a.object, "best")?;
    let problem = problem(&scene, &a.hand)?;
    let name = scene
        .name
        .clone()
        .unwrap_or_else(|| a.object.object.display().to_string());
    let first = polygrasp::synthesis::best::first_boxes(&problem);
    if a.max_boxes < first {
        return Err(fail(format!(
            "--max-boxes {}: the search starts from {first} edge assignments, one box each: give at least {first}",
            a.max_boxes
        )));
    }
    let mut options = BestOptions::new(a.gap, a.max_boxes);
    options.time_limit = Some(time_limit);
    let started = std::time::Instant::now();
    let found = best(&problem, &options).map_err(|e| fail(format!("best: {e}")))?;
    if let (Some(_), Some(contacts)) = (&a.figure.output, &found.contacts) {
        let g = polygrasp::closure::Grasp::new(problem.polygon(), Some(problem.center()), contacts)
            .map_err(fail)?;
        let title = format!("{name}: the best grasp of {}", hand_words(&problem));
        let doc = polygrasp::api::draw::grasp_figure_of_discs(
            problem.polygon(),
            &g,
            &title,
            problem.reach().radius(),
        )
        .map_err(fail)?;
        write_figure(&doc, &a.figure)?;
    }
    if a.json {
        let doc = polygrasp::api::best::BestRecord {
            name: Some(&name),
            models: problem.hand().letters(),
            found: &found,
            requested_gap: a.gap,
            at_vertex: found
                .contacts
                .as_deref()
                .map(polygrasp::api::best::at_vertex)
                .unwrap_or_default(),
        };
        let mut out = serde_json::to_string_pretty(&doc).map_err(fail)?;
        out.push('\n');
        emit(&out)?;
    } else {
        emit(&text(&found, &problem, &name, &a))?;
    }
    if !found.complete {
        let what = if found.boxes >= a.max_boxes {
            format!("--max-boxes {}: the budget", a.max_boxes)
        } else if started.elapsed() >= time_limit {
            format!("--time-limit {}: the time", a.time_limit)
        } else {
            format!(
                "the queue's limit ({} boxes, 256 MiB, or the memory for them)",
                polygrasp::synthesis::best::MAX_QUEUE
            )
        };
        eprintln!(
            "polygrasp: note: {what} ended the search before the gap {}; the bound reached is {:.6}",
            polygrasp::geometry::Short(a.gap),
            found.upper_bound
        );
    }
    Ok(outcome(found.contacts.is_some(), found.complete))
}

fn text(
    found: &polygrasp::synthesis::Best,
    problem: &polygrasp::synthesis::Problem,
    name: &str,
    a: &BestArgs,
) -> String {
    let mut out = String::new();
    let words = hand_words(problem);
    let gap = found.upper_bound - found.epsilon;
    let proof = if found.complete {
        format!("gap {gap:.6} <= {}", polygrasp::geometry::Short(a.gap))
    } else {
        format!(
            "gap {gap:.6}: the box budget ended the search before {}",
            polygrasp::geometry::Short(a.gap)
        )
    };
    match &found.contacts {
        Some(contacts) => {
            let _ = writeln!(
                out,
                "best grasp of {words} on {name}: epsilon {:.6} (L1), certified upper bound {:.6} ({proof})",
                found.epsilon, found.upper_bound
            );
            for (i, c) in contacts.iter().enumerate() {
                let polygon = problem.polygon();
                let p = polygon.given_point(polygon.edges()[c.edge].point_at(c.s));
                let _ = writeln!(
                    out,
                    "  {}  edge {}  s {:.9}  point ({:.6}, {:.6})  {}",
                    i + 1,
                    c.edge,
                    c.s,
                    p.x,
                    p.y,
                    c.model.name()
                );
            }
            let near = polygrasp::api::best::at_vertex(contacts);
            if !near.is_empty() {
                let f: Vec<String> = near.iter().map(|f| f.to_string()).collect();
                let _ = writeln!(
                    out,
                    "  warning: {} {} within 1% of its edge's length of a vertex, where no real finger stands; --edge-margin D keeps every contact D from the vertices",
                    if near.len() == 1 { "finger" } else { "fingers" },
                    f.join(", ")
                );
            }
        }
        None => {
            let _ = writeln!(
                out,
                "no grasp of {words} on {name} has closure{}: certified upper bound of epsilon {:.6} ({proof})",
                if problem.reach().constrains_pairs() || problem.reach().radius() > 0.0 {
                    " within the constraints"
                } else {
                    ""
                },
                found.upper_bound
            );
        }
    }
    let _ = writeln!(
        out,
        "  searched {} edge assignments, {} boxes",
        found.assignments, found.boxes
    );
    out
}
