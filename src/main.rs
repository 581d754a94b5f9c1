//! The polygrasp command line: parses flags into typed options, calls the library, prints.
//! Each verb is a module of `verbs` holding its flags, its run and what it prints; the shared
//! ones read the scene file (`verbs::scene_file`), print and write figures (`verbs::output`),
//! and fail in one line (`verbs::fail`).
//!
//! Exit codes, for every verb: 0 the answer is yes (closure holds, something was found), 1 the
//! answer is a valid no (no closure, nothing found), 2 bad input or any error, with one line on
//! stderr naming what was wrong.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod verbs;

use verbs::fail::Fail;
use verbs::output::FigureArgs;

#[derive(Parser)]
#[command(
    name = "polygrasp",
    version,
    about = "Exact closure tests for three-fingered grasps of planar polygons, frictional or frictionless"
)]
struct Cli {
    #[command(subcommand)]
    verb: Verb,
}

#[derive(Subcommand)]
enum Verb {
    /// Does the grasp hold the object against any disturbance? Verdict, epsilon, configuration.
    Check(verbs::check::CheckArgs),
    /// Where may one finger slide while the others stay put? Exact intervals, and the paper's
    /// segments where they apply.
    Slide(verbs::slide::SlideArgs),
    /// Contact forces that apply a wrench, by the paper's Lemma, and the minimum-squeeze ones.
    Forces(verbs::forces::ForcesArgs),
    /// SVG of the grasp: polygon, center, contacts, normals, friction cones, focus, the exact
    /// safe-slide intervals of each finger, and the paper's points A to E'.
    Draw(verbs::draw::DrawArgs),
    /// Feasibility map over fingers 2 and 3 for a fixed finger 1 (rows exact), or with --atlas
    /// the closure fractions of every triple of edges.
    Map(verbs::map::MapArgs),
    /// Certified independent contact regions: one segment per finger, every choice inside holds.
    Regions(verbs::regions::RegionsArgs),
    /// Regrasp plan from the scene's three contacts to --to, keeping closure (or, with --wrench,
    /// that wrench) at every instant: slides, lifts and places, fewest moves then shortest
    /// swept length. Exit 1 when there is none.
    Plan(verbs::plan::PlanArgs),
    /// NDJSON scenes on stdin, one result line per input line on stdout, in order.
    Batch(verbs::batch::BatchArgs),
    /// Feasible finger placements drawn exactly uniformly: by arc length, fingers independent,
    /// conditioned on closure and the constraints. Exit 1 when the feasible set is empty or too
    /// thin to sample.
    Sample(verbs::sample::SampleArgs),
    /// The grasp of largest epsilon, with a certified upper bound over every placement.
    Best(verbs::best::BestArgs),
    /// The shell completion script on stdout (bash, zsh, fish, elvish, powershell).
    Completions(verbs::completions::CompletionsArgs),
    /// The manual pages (polygrasp.1 and one per verb) written into a directory.
    Manpages(verbs::manpages::ManpagesArgs),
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
    first.strip_prefix("error: ").unwrap_or(first).to_string()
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
    let result = match cli.verb {
        Verb::Check(a) => verbs::check::run(a),
        Verb::Slide(a) => verbs::slide::run(a),
        Verb::Forces(a) => verbs::forces::run(a),
        Verb::Draw(a) => verbs::draw::run(a),
        Verb::Map(a) => verbs::map::run(a),
        Verb::Regions(a) => verbs::regions::run(a),
        Verb::Plan(a) => verbs::plan::run(a),
        Verb::Batch(a) => verbs::batch::run(a),
        Verb::Sample(a) => verbs::sample::run(a),
        Verb::Best(a) => verbs::best::run(a),
        Verb::Completions(a) => verbs::completions::run(a),
        Verb::Manpages(a) => verbs::manpages::run(a),
    };
    match result {
        Ok(code) => code,
        Err(Fail(msg)) => {
            eprintln!("polygrasp: {msg}");
            ExitCode::from(2)
        }
    }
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
        | Verb::Completions(_)
        | Verb::Manpages(_) => None,
    }
}
