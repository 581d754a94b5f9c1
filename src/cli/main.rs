//! The polygrasp command line: parses flags into typed options, calls the library
//! (`polygrasp::api`, one module per verb), prints. Each verb is a module beside this file holding
//! its flags (a clap `Args`), its run and what it prints; adding a verb is a new module and one
//! line in `Verb`. The shared modules read the scene file (`scene_file`) and the object file and
//! hand of the synthesis verbs (`object`), print and write figures (`output`), and fail in one
//! line (`fail`).
//!
//! Exit codes, for every verb: 0 the answer is yes (closure holds, something was found), 1 the
//! answer is a valid no (no closure, nothing found), 2 bad input or any error, with one line on
//! stderr naming what was wrong.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod batch;
mod best;
mod check;
mod completions;
mod draw;
mod fail;
mod forces;
mod import;
mod manpages;
mod map;
mod object;
mod output;
mod plan;
mod regions;
mod sample;
mod scene_file;
mod serve;
mod served;
mod slide;

use fail::Fail;
use output::FigureArgs;

#[derive(Parser)]
#[command(
    name = "polygrasp",
    version,
    about = "Exact closure, slide intervals, synthesis and regrasp plans for grasps of planar polygons by 2 to 5 fingers, frictional or frictionless"
)]
struct Cli {
    #[command(subcommand)]
    verb: Verb,
}

#[derive(Subcommand)]
enum Verb {
    /// Does the grasp hold the object against any disturbance? Verdict, epsilon, configuration.
    Check(check::CheckArgs),
    /// Where may one finger slide while the others stay put? Exact intervals, and the paper's
    /// segments where they apply.
    Slide(slide::SlideArgs),
    /// Contact forces that apply a wrench, by the paper's Lemma, and the minimum-squeeze ones.
    Forces(forces::ForcesArgs),
    /// SVG of the grasp: polygon, center, contacts, normals, friction cones, focus, the exact
    /// safe-slide intervals of each finger, and the paper's points A to E'.
    #[command(mut_arg("json", |a| a.hide(true)))]
    Draw(draw::DrawArgs),
    /// Feasibility map over two fingers (the last two by default, or --fingers), the others
    /// fixed, each row exact (grasps of 2 to 5 fingers); with --atlas the closure fractions of
    /// every triple of edges for three fingers.
    Map(map::MapArgs),
    /// Certified independent contact regions: one segment per finger, every choice inside holds.
    Regions(regions::RegionsArgs),
    /// Regrasp plan from the scene's contacts (2 to 5 fingers) to --to, keeping closure (or, with --wrench,
    /// that wrench) at every instant: slides, lifts and places, fewest moves then shortest
    /// swept length. Exit 1 when there is none.
    Plan(plan::PlanArgs),
    /// NDJSON scenes on stdin, one result line per input line on stdout, in order.
    Batch(batch::BatchArgs),
    /// Feasible finger placements drawn exactly uniformly: by arc length, fingers independent,
    /// conditioned on closure and the constraints. Exit 1 when the feasible set is empty or too
    /// thin to sample.
    Sample(sample::SampleArgs),
    /// The grasp of largest epsilon, with a certified upper bound over every placement. The best
    /// grasp often puts a finger at a corner: a contact within 1% of a vertex is flagged
    /// (`at_vertex`), and --edge-margin D keeps every contact D from the vertices.
    Best(best::BestArgs),
    /// An object file from a real part: an image traced at sub-pixel precision, an SVG drawing,
    /// GeoJSON or WKT; the outline simplified within a stated bound.
    Import(import::ImportArgs),
    /// The shell completion script on stdout (bash, zsh, fish, elvish, powershell).
    Completions(completions::CompletionsArgs),
    /// The manual pages (polygrasp.1 and one per verb) written into a directory.
    Manpages(manpages::ManpagesArgs),
    /// An explorer in the browser: drag fingers on a part and see closure, epsilon and the slide
    /// intervals change, over an HTTP API (`POST /api/VERB`) any language can call.
    Serve(serve::ServeArgs),
}

/// clap's message on one line: its first line, and for missing arguments the arguments (clap
/// lists them on the lines after).
fn clap_message(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() == ErrorKind::MissingRequiredArgument {
        if let Some(ContextValue::Strings(missing)) = e.get(ContextKind::InvalidArg) {
            return format!(
                "the following required arguments were not provided: {}",
                missing.join(", ")
            );
        }
    }
    let text = e.render().to_string();
    let first = text.lines().next().unwrap_or("invalid arguments");
    let first = first.strip_prefix("error: ").unwrap_or(first).to_string();
    // clap's suggestion, on the same line: `chek` -> did you mean 'check'?
    for kind in [ContextKind::SuggestedSubcommand, ContextKind::SuggestedArg] {
        let suggested = match e.get(kind) {
            Some(ContextValue::String(s)) => Some(s.clone()),
            Some(ContextValue::Strings(s)) => s.first().cloned(),
            _ => None,
        };
        if let Some(s) = suggested {
            return format!("{first}: did you mean '{s}'?");
        }
    }
    first
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                let _ = e.print();
                return ExitCode::from(2);
            }
            eprintln!("polygrasp: {} (see polygrasp --help)", clap_message(&e));
            return ExitCode::from(2);
        }
    };
    if let Some(Err(Fail(msg))) = figure_args(&cli.verb).map(FigureArgs::check) {
        eprintln!("polygrasp: {msg}");
        return ExitCode::from(2);
    }
    match run(cli.verb) {
        Ok(code) => code,
        Err(Fail(msg)) => {
            eprintln!("polygrasp: {msg}");
            ExitCode::from(2)
        }
    }
}

/// Runs a verb.
fn run(verb: Verb) -> Result<ExitCode, Fail> {
    match verb {
        Verb::Check(a) => check::run(a),
        Verb::Slide(a) => slide::run(a),
        Verb::Forces(a) => forces::run(a),
        Verb::Draw(a) => draw::run(a),
        Verb::Map(a) => map::run(a),
        Verb::Regions(a) => regions::run(a),
        Verb::Plan(a) => plan::run(a),
        Verb::Batch(a) => batch::run(a),
        Verb::Sample(a) => sample::run(a),
        Verb::Best(a) => best::run(a),
        Verb::Import(a) => import::run(a),
        Verb::Completions(a) => completions::run(a),
        Verb::Manpages(a) => manpages::run(a),
        Verb::Serve(a) => serve::run(a),
    }
}

/// The verbs the server runs (the others read or write files, or stream).
pub(crate) const SERVED_VERBS: [&str; 10] = [
    "check", "slide", "forces", "map", "regions", "plan", "sample", "best", "draw", "import",
];

/// Runs the command line `args` (after `polygrasp`) for the server, as [`served::run`] does:
/// the exit code, or the one-line message of an error.
pub(crate) fn invoke(args: &[String]) -> Result<ExitCode, String> {
    let cli =
        Cli::try_parse_from(std::iter::once("polygrasp").chain(args.iter().map(String::as_str)))
            .map_err(|e| clap_message(&e))?;
    if let Some(Err(Fail(msg))) = figure_args(&cli.verb).map(FigureArgs::check) {
        return Err(msg);
    }
    run(cli.verb).map_err(|Fail(msg)| msg)
}

/// The figure flags of the verbs that draw.
fn figure_args(verb: &Verb) -> Option<&FigureArgs> {
    match verb {
        Verb::Draw(a) => Some(&a.figure),
        Verb::Map(a) => Some(&a.figure),
        Verb::Regions(a) => Some(&a.figure),
        Verb::Plan(a) => Some(&a.figure),
        Verb::Sample(a) => Some(&a.figure),
        Verb::Best(a) => Some(&a.figure),
        Verb::Check(_)
        | Verb::Slide(_)
        | Verb::Forces(_)
        | Verb::Batch(_)
        | Verb::Import(_)
        | Verb::Completions(_)
        | Verb::Manpages(_)
        | Verb::Serve(_) => None,
    }
}
