//! `polygrasp sample`: feasible placements, exactly uniform.

use super::fail::{fail, Fail};
use super::object::{hand_words, load_object, problem, HandArgs, ObjectArgs};
use super::output::{write_figure, FigureArgs};
use clap::Args;
use polygrasp::synthesis::sample::{sample_while, Sample, SampleOptions, Shortfall};
use polygrasp::synthesis::sample::{FLOOR_ACCEPTANCE, FLOOR_TRIES};
use std::io::{self, IsTerminal, Write};

use std::process::ExitCode;

use polygrasp::api::sample::{FIGURE_SAMPLES, MAX_SAMPLES};

/// Flags of `sample`.
#[derive(Args)]
pub struct SampleArgs {
    #[command(flatten)]
    object: ObjectArgs,
    #[command(flatten)]
    hand: HandArgs,
    /// How many placements.
    #[arg(short = 'n', value_name = "N")]
    count: usize,
    /// The seed: the same seed gives the same placements on every machine and thread count.
    #[arg(long, value_name = "S", default_value_t = 0)]
    seed: u64,
    /// Only placements whose L1 epsilon is at least E.
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    min_epsilon: Option<f64>,
    /// Stop after this many tries.
    #[arg(long, value_name = "N", default_value_t = polygrasp::synthesis::sample::DEFAULT_MAX_TRIES)]
    max_tries: u64,
    /// Print one JSON document: samples, tried, accepted, acceptance.
    #[arg(long, conflicts_with = "scenes")]
    json: bool,
    /// Print one complete scene per line (NDJSON), valid input for check, batch and plan.
    #[arg(long)]
    scenes: bool,
    #[command(flatten)]
    pub(crate) figure: FigureArgs,
}

/// Runs `sample`: exit 0 with every placement asked for, 1 when the feasible set is empty, too
/// thin, or the tries ran out (the placements found are still printed).
pub fn run(a: SampleArgs) -> Result<ExitCode, Fail> {
    if !(1..=MAX_SAMPLES).contains(&a.count) {
        return Err(fail(format!(
            "-n: must be from 1 to {MAX_SAMPLES}, got {}",
            a.count
        )));
    }
    if a.max_tries == 0 {
        return Err(fail("--max-tries: must be at least 1"));
    }
    let scene = load_object(&a.object, "sample")?;
    let mut problem = problem(&scene, &a.hand)?;
    if let Some(e) = a.min_epsilon {
        problem = problem.with_min_epsilon(e).map_err(|err| {
            fail(format!(
                "--min-epsilon {}: {err}",
                polygrasp::geometry::Short(e)
            ))
        })?;
    }
    let name = scene
        .name
        .clone()
        .unwrap_or_else(|| a.object.object.display().to_string());
    let mut options = SampleOptions::new(a.count, a.seed);
    options.max_tries = a.max_tries;

    let mut out = super::output::stdout_writer();
    // A closed output (`| head`) stops the run quietly: no more tries are made. Any other
    // write error (a full disk) stops it too, and is the run's error.
    let broken = std::cell::Cell::new(false);
    let failed: std::cell::RefCell<Option<io::Error>> = std::cell::RefCell::new(None);
    let note = |e: io::Error| {
        broken.set(true);
        if e.kind() != io::ErrorKind::BrokenPipe {
            failed.borrow_mut().get_or_insert(e);
        }
    };
    let write = |out: &mut Box<dyn Write>, text: &str| {
        if !broken.get() {
            if let Err(e) = out.write_all(text.as_bytes()) {
                note(e);
            }
        }
    };
    let words = hand_words(&problem);
    if a.json {
        write(
            &mut out,
            &format!(
                "{{\n  \"name\": {},\n  \"models\": \"{}\",\n  \"seed\": {},\n  \"samples\": [",
                serde_json::to_string(&name).map_err(fail)?,
                problem.hand().letters(),
                a.seed
            ),
        );
    } else if !a.scenes {
        write(
            &mut out,
            &format!(
                "{} placements of {words} on {name}, uniform by arc length given closure{}\n",
                a.count,
                polygrasp::api::hand::constraints(&problem)
            ),
        );
        let mut head = String::from("       #");
        for f in 1..=problem.hand().fingers() {
            head.push_str(&format!("  finger {f}         "));
        }
        head.push_str("  epsilon\n");
        write(&mut out, &head);
    }
    let bar = io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(a.count as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} placements {elapsed}")
                .expect("a valid template"),
        );
        bar
    });
    let mut figure: Vec<(Vec<polygrasp::geometry::Point>, f64)> = Vec::new();
    let mut index = 0usize;
    // The file's vertices, in its order and frame (a clockwise file is computed on mirrored).
    let polygon = problem.polygon();
    let vertices: Vec<[f64; 2]> = polygon
        .vertices()
        .iter()
        .map(|&p| polygon.given_point(p))
        .map(|p| [p.x, p.y])
        .collect();
    let summary = sample_while(&problem, &options, |s: &Sample| {
        index += 1;
        let line = if a.json {
            let mut l = if index == 1 { "\n    " } else { ",\n    " }.to_string();
            l.push_str(&serde_json::to_string(s).unwrap_or_default());
            l
        } else if a.scenes {
            scene_line(
                index,
                &name,
                &vertices,
                problem
                    .center_given()
                    .then(|| polygon.given_point(problem.center())),
                s,
            )
        } else {
            let mut l = format!("{index:>8}");
            for c in &s.contacts {
                l.push_str(&format!("  e{:<3} s {:.9}", c.edge, c.s));
            }
            l.push_str(&format!("  {:.6}\n", s.epsilon));
            l
        };
        write(&mut out, &line);
        if a.figure.output.is_some() && figure.len() < FIGURE_SAMPLES {
            let points = s
                .contacts
                .iter()
                .map(|c| problem.polygon().edges()[c.edge].point_at(c.s))
                .collect();
            figure.push((points, s.epsilon));
        }
        if let Some(b) = &bar {
            if index.is_multiple_of(1024) {
                b.set_position(index as u64);
            }
        }
        !broken.get()
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let complete = summary.shortfall.is_none();
    if a.json {
        let shortfall = serde_json::to_string(&summary.shortfall).map_err(fail)?;
        write(
            &mut out,
            &format!(
                "\n  ],\n  \"tried\": {},\n  \"accepted\": {},\n  \"acceptance\": {},\n  \"complete\": {complete},\n  \"shortfall\": {shortfall},\n  \"regime\": {}\n}}\n",
                summary.tried,
                summary.accepted,
                serde_json::to_string(&summary.acceptance).map_err(fail)?,
                serde_json::to_string(&summary.regime).map_err(fail)?
            ),
        );
    } else if !a.scenes {
        write(
            &mut out,
            &format!(
                "accepted {} of {} tried (acceptance {:.6}: the fraction of placements, uniform by arc length, that are feasible); drawn by {}\n",
                summary.accepted,
                summary.tried,
                summary.acceptance,
                match summary.regime {
                    polygrasp::synthesis::Regime::Rejection => "rejection",
                    polygrasp::synthesis::Regime::Sweep => "sweeps",
                }
            ),
        );
    }
    if !broken.get() {
        if let Err(e) = out.flush() {
            note(e);
        }
    }
    drop(out);
    if let Some(e) = failed.take() {
        return Err(fail(format!("stdout: {e}")));
    }
    if a.figure.output.is_some() {
        let doc = polygrasp::api::sample::samples_figure(&problem, &figure, &name, a.seed);
        write_figure(&doc, &a.figure)?;
    }
    if let Some(why) = summary.shortfall {
        let tried = summary.tried;
        let got = summary.accepted;
        eprintln!(
            "polygrasp: {}",
            match why {
                Shortfall::Empty => format!(
                    "no feasible placement in {tried} tries: the feasible set is empty or thinner than {FLOOR_ACCEPTANCE:e} of the placements"
                ),
                Shortfall::Thin => format!(
                    "the feasible set is too thin to sample: {got} accepted of {tried} tried, below the floor of {FLOOR_ACCEPTANCE:e} after {FLOOR_TRIES} tries"
                ),
                Shortfall::Stopped => return Ok(ExitCode::SUCCESS),
                Shortfall::Budget => format!(
                    "--max-tries {}: the tries ran out with {got} of {} placements ({tried} tried)",
                    a.max_tries, a.count
                ),
            }
        );
        // Tries that ran out prove nothing: the answer so far, stopped at a budget.
        return Ok(super::output::outcome(false, why != Shortfall::Budget));
    }
    Ok(ExitCode::SUCCESS)
}

/// One placement as a complete scene line: the object as the file gave it (so the edge numbers
/// are the ones printed), the center when the file gave one, the contacts, and the sample's
/// number as `id`.
fn scene_line(
    index: usize,
    name: &str,
    vertices: &[[f64; 2]],
    center: Option<polygrasp::geometry::Point>,
    s: &Sample,
) -> String {
    #[derive(serde::Serialize)]
    struct Line<'a> {
        id: usize,
        name: &'a str,
        vertices: &'a [[f64; 2]],
        #[serde(skip_serializing_if = "Option::is_none")]
        center: Option<[f64; 2]>,
        contacts: polygrasp::synthesis::ContactsJson<'a>,
    }
    let doc = Line {
        id: index,
        name,
        vertices,
        center: center.map(|c| [c.x, c.y]),
        contacts: polygrasp::synthesis::ContactsJson(&s.contacts),
    };
    let mut line = serde_json::to_string(&doc).unwrap_or_default();
    line.push('\n');
    line
}
