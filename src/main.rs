//! The polygrasp command line: parses flags into typed options, calls the library, prints.
//! Exit codes: 0 success (for `check`, closure holds); 1 for `check` without closure or at the
//! boundary; 2 for bad input or any error, with one line on stderr naming what was wrong.

use clap::{Args, Parser, Subcommand, ValueEnum};
use polygrasp::batch::{self, BatchOptions};
use polygrasp::closure::{CheckOptions, EpsilonMetric, Verdict};
use polygrasp::report::Method;
use polygrasp::scene::parse_model;
use polygrasp::scene::{ContactSpec, Scene, SceneOverrides};
use polygrasp::verb::check::{check, CheckRequest};
use std::io::{self, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

mod verbs;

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
    Check(CheckArgs),
    /// Where may one finger slide while the others stay put? Exact intervals, and the paper's
    /// segments where they apply.
    Slide(SlideArgs),
    /// Contact forces that apply a wrench, by the paper's Lemma, and the minimum-squeeze ones.
    Forces(ForcesArgs),
    /// SVG of the grasp: polygon, center, contacts, normals, friction cones, focus, the exact
    /// safe-slide intervals of each finger, and the paper's points A to E'.
    Draw(DrawArgs),
    /// Feasibility map over fingers 2 and 3 for a fixed finger 1 (rows exact), or with --atlas
    /// the closure fractions of every triple of edges.
    Map(MapArgs),
    /// Certified independent contact regions: one segment per finger, every choice inside holds.
    Regions(RegionsArgs),
    /// Regrasp plan from the scene's three contacts to --to, keeping closure (or, with --wrench,
    /// that wrench) at every instant: slides, lifts and places, fewest moves then shortest
    /// swept length. Exit 1 when there is none.
    Plan(PlanArgs),
    /// NDJSON scenes on stdin, one result line per input line on stdout, in order.
    Batch(BatchArgs),
    /// Feasible finger placements drawn exactly uniformly: by arc length, fingers independent,
    /// conditioned on closure and the constraints. Exit 1 when the feasible set is empty or too
    /// thin to sample.
    Sample(verbs::sample::SampleArgs),
    /// The grasp of largest epsilon, with a certified upper bound over every placement.
    Best(verbs::best::BestArgs),
}

#[derive(Args)]
struct SceneArgs {
    /// The scene file (JSON: vertices, optional center, mu, contacts).
    scene: PathBuf,
    /// A contact added after the file's own: EDGE:S[:MODEL[:MU]], MODEL frictional or
    /// frictionless (unique prefixes accepted), MU the contact's own coefficient.
    #[arg(long = "contact", value_name = "EDGE:S[:MODEL[:MU]]")]
    contacts: Vec<String>,
    /// The default coefficient of friction, in place of the scene's.
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    mu: Option<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum MethodArg {
    /// The exact positive-spanning test on the primitive wrenches.
    Hull,
    /// The paper's test: rank 3 and an internal force meeting eq. (2), from Appendix A.
    Paper,
}

#[derive(Clone, Copy, ValueEnum)]
enum MetricArg {
    /// Sum of normal forces bounded by 1.
    L1,
    /// Each normal force bounded by 1.
    Linf,
}

impl From<MetricArg> for EpsilonMetric {
    fn from(m: MetricArg) -> Self {
        match m {
            MetricArg::L1 => EpsilonMetric::L1,
            MetricArg::Linf => EpsilonMetric::LInf,
        }
    }
}

#[derive(Args)]
struct CheckArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The closure test.
    #[arg(long, value_enum, default_value = "hull")]
    method: MethodArg,
    /// The Ferrari–Canny epsilon to report.
    #[arg(long, value_enum, default_value = "l1")]
    epsilon: MetricArg,
    /// Explain in the paper's terms: the configuration, the equations that apply, each
    /// inequality of eq. (2) with its numbers, and the witness internal force.
    #[arg(long)]
    explain: bool,
    /// A task set of wrenches, the vertices of a polytope: a JSON file {"wrenches": [[FX, FY, MZ],
    /// ...]}, moments about the center, the wrenches the fingers must apply. Reports the task
    /// scale: the largest multiple of the set the grasp can apply within epsilon's force bounds.
    #[arg(long, value_name = "FILE.json")]
    task: Option<PathBuf>,
    /// A task wrench FX,FY,MZ (repeatable), as --task's entries.
    #[arg(
        long = "task-wrench",
        value_name = "FX,FY,MZ",
        allow_hyphen_values = true
    )]
    task_wrenches: Vec<String>,
    /// Also report the metrics beside epsilon: the grasp wrench space's volume, the grasp
    /// matrix's smallest singular value and its isotropy index.
    #[arg(long)]
    metrics: bool,
    /// Also report the position tolerance: the largest arc length every finger may move along its
    /// edge, either way, with closure kept everywhere (certified; three contacts).
    #[arg(long)]
    tolerance: bool,
    /// The position tolerance keeping L1 epsilon at least E instead of closure.
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    tolerance_epsilon: Option<f64>,
    /// Also report the critical coefficient of friction: the least mu, shared by every
    /// frictional contact, with closure (exact: a root of the determinants' cubics in mu).
    #[arg(long)]
    critical_mu: bool,
    /// Also say whether disc fingers of this radius can touch the contacts from outside, clear of
    /// the object and of each other.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    finger_radius: Option<f64>,
    /// Also say whether the contact points are at least this far apart.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    min_spacing: Option<f64>,
}

#[derive(Args)]
struct SlideArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The finger that slides, from 1 (grasps of two to five fingers).
    #[arg(long, value_name = "N")]
    finger: usize,
    /// Its model while it slides: frictionless (the paper's sliding finger, the default) or
    /// frictional (where may a frictional finger be placed?). Unique prefixes accepted.
    #[arg(long, value_name = "MODEL", default_value = "frictionless")]
    model: String,
}

#[derive(Args)]
struct ForcesArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The wrench the fingers must apply, FX,FY,MZ (moment about the center); to resist a
    /// disturbance D, give -D.
    #[arg(long, value_name = "FX,FY,MZ", allow_hyphen_values = true)]
    wrench: String,
}

#[derive(Args)]
struct DrawArgs {
    #[command(flatten)]
    scene: SceneArgs,
    #[command(flatten)]
    figure: FigureArgs,
}

#[derive(Args)]
struct MapArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The two fingers mapped, from 1: rows over the first, the second exact, the others fixed
    /// (default: the last two).
    #[arg(long, value_name = "A,B")]
    fingers: Option<String>,
    /// The edges of the two mapped fingers (default: where the scene puts them).
    #[arg(long, value_name = "J,K")]
    edges: Option<String>,
    /// Rows of the map (finger 2 positions), or cells per side of each atlas panel
    /// (default: 200 for a map, 64 for an atlas).
    #[arg(long, value_name = "N")]
    resolution: Option<usize>,
    /// Every triple of distinct edges instead of one map: fingers 1 and 2 on a grid, finger 3
    /// exact. Models from the scene's three contacts, else all frictional with the default mu.
    #[arg(long)]
    atlas: bool,
    /// Fingers are discs of this radius: places out of their reach are left out of the map and
    /// drawn as such (not with --atlas).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    finger_radius: Option<f64>,
    /// Contacts at least this far apart (not with --atlas).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    min_spacing: Option<f64>,
    /// With --atlas: the figure leaves out panels whose closure fraction is below F (0 to 1).
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    min_fraction: Option<f64>,
    /// With --atlas: the figure shows only the K panels of largest fraction, best first.
    #[arg(long, value_name = "K")]
    top: Option<usize>,
    #[command(flatten)]
    figure: FigureArgs,
}

#[derive(Args)]
struct RegionsArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The hand: one letter per finger, F frictional, N frictionless (2 to 5 fingers; default
    /// the scene's contacts' models, else three frictional fingers).
    #[arg(long, value_name = "LETTERS")]
    models: Option<String>,
    /// One edge per finger, in finger order (default: the best region of every choice of
    /// distinct edges).
    #[arg(long, value_name = "I,J,K")]
    edges: Option<String>,
    /// Only regions in which every grasp has L1 epsilon at least E (certified).
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    min_epsilon: Option<f64>,
    /// Show the K best regions (default 10 in text, all with --json).
    #[arg(long, value_name = "K")]
    top: Option<usize>,
    /// Fingers are discs of this radius: every place of a region is reachable by them.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    finger_radius: Option<f64>,
    /// Contacts at least this far apart everywhere in a region.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    min_spacing: Option<f64>,
    #[command(flatten)]
    figure: FigureArgs,
}

#[derive(Args)]
struct PlanArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The goal: each finger's edge and parameter, in finger order (one place per finger: two
    /// to five fingers).
    #[arg(long, value_name = "E:S,E:S,E:S")]
    to: String,
    /// Keep this wrench applied instead of closure: FX,FY,MZ (moment about the center), the
    /// wrench the fingers must be able to apply at every instant, as for `forces` (to hold
    /// against gravity, give the opposite of the weight).
    #[arg(long, value_name = "FX,FY,MZ", allow_hyphen_values = true)]
    wrench: Option<String>,
    /// The largest number of moves to search (a lift and its place are two).
    #[arg(long, value_name = "N", default_value_t = polygrasp::region::plan::DEFAULT_MAX_MOVES)]
    max_moves: usize,
    /// Fingers are discs of this radius: no slide passes, and no finger stops, where its disc
    /// would overlap the object or a finger on the object.
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    finger_radius: Option<f64>,
    /// Contacts at least this far apart at every instant.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    min_spacing: Option<f64>,
    #[command(flatten)]
    figure: FigureArgs,
}

#[derive(Args)]
struct BatchArgs {
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// The default coefficient of friction, in place of each scene's.
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    mu: Option<f64>,
    /// The Ferrari–Canny epsilon to report.
    #[arg(long, value_enum, default_value = "l1")]
    epsilon: MetricArg,
    /// Add the critical coefficient of friction (`critical_mu`) to every line.
    #[arg(long)]
    critical_mu: bool,
    /// Add the metrics beside epsilon (`metrics`) to every line.
    #[arg(long)]
    metrics: bool,
}

/// Standard output for `batch`, written a whole buffer of lines at a time under a lock that a
/// signal's handler takes before it ends the process: SIGINT, SIGTERM or SIGHUP end a run
/// between two writes, never inside a line, with the conventional exit code `128 + signal`
/// (130, 143, 129).
struct WholeLines<W> {
    inner: W,
    lock: std::sync::Arc<std::sync::Mutex<()>>,
}

impl<W: Write> WholeLines<W> {
    fn guard(inner: W) -> WholeLines<W> {
        let lock = std::sync::Arc::new(std::sync::Mutex::new(()));
        #[cfg(unix)]
        {
            use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
            if let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])
            {
                let held = lock.clone();
                std::thread::spawn(move || {
                    if let Some(signal) = signals.forever().next() {
                        // Wait for the write under way, then end before the next one.
                        let _whole = held.lock().unwrap_or_else(|e| e.into_inner());
                        let _ = io::stdout().flush();
                        std::process::exit(128 + signal);
                    }
                });
            }
        }
        WholeLines { inner, lock }
    }
}

impl<W: Write> Write for WholeLines<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let _whole = self.lock.lock().unwrap_or_else(|e| e.into_inner());
        self.inner.write(buf)
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        let _whole = self.lock.lock().unwrap_or_else(|e| e.into_inner());
        self.inner.write_all(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        let _whole = self.lock.lock().unwrap_or_else(|e| e.into_inner());
        self.inner.flush()
    }
}

/// The most worker threads `batch --threads` starts.
const MAX_THREADS: usize = 256;

/// A user-facing failure: one line, exit 2.
struct Fail(String);

fn fail(msg: impl std::fmt::Display) -> Fail {
    Fail(msg.to_string())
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
        Verb::Check(a) => run_check(a),
        Verb::Slide(a) => run_slide(a),
        Verb::Forces(a) => run_forces(a),
        Verb::Draw(a) => run_draw(a),
        Verb::Map(a) => run_map(a),
        Verb::Regions(a) => run_regions(a),
        Verb::Plan(a) => run_plan(a),
        Verb::Batch(a) => run_batch(a),
        Verb::Sample(a) => verbs::sample::run(a),
        Verb::Best(a) => verbs::best::run(a),
    };
    match result {
        Ok(code) => code,
        Err(Fail(msg)) => {
            eprintln!("polygrasp: {msg}");
            ExitCode::from(2)
        }
    }
}

/// A scene file's text, or a one-line error naming it: at most [`batch::MAX_LINE`] bytes (the
/// limit of a batch line too), read no further than that.
fn read_scene_file(path: &Path) -> Result<String, Fail> {
    use std::io::Read;
    let name = path.display();
    let file = std::fs::File::open(path).map_err(|e| fail(format!("{name}: cannot read: {e}")))?;
    let mut bytes = Vec::new();
    file.take(batch::MAX_LINE as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(format!("{name}: cannot read: {e}")))?;
    if bytes.len() > batch::MAX_LINE {
        return Err(fail(format!(
            "{name}: cannot read: the file is larger than {} bytes (16 MiB), the most a scene may be",
            batch::MAX_LINE
        )));
    }
    String::from_utf8(bytes).map_err(|e| fail(format!("{name}: cannot read: not UTF-8 ({e})")))
}

fn load_scene(args: &SceneArgs) -> Result<Scene, Fail> {
    let path = args.scene.display();
    let text = read_scene_file(&args.scene)?;
    let contacts = args
        .contacts
        .iter()
        .map(|c| ContactSpec::parse_flag(c))
        .collect::<Result<Vec<_>, _>>()
        .map_err(fail)?;
    let overrides = SceneOverrides::new(contacts, args.mu);
    Scene::from_json(&text, &overrides).map_err(|f| {
        if f.error.field.starts_with("--") {
            fail(f.error)
        } else {
            fail(format!("{path}: {}", f.error))
        }
    })
}

/// Prints to stdout; a closed pipe is not an error worth a message.
fn emit(text: &str) -> Result<(), Fail> {
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => Err(fail(format!("stdout: {e}"))),
        _ => Ok(()),
    }
}

fn run_check(a: CheckArgs) -> Result<ExitCode, Fail> {
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let mut task: Vec<[f64; 3]> = Vec::new();
    if let Some(path) = &a.task {
        task.extend(read_task(path)?);
    }
    for w in &a.task_wrenches {
        task.push(
            parse_wrench(w).map_err(|Fail(m)| fail(m.replacen("--wrench", "--task-wrench", 1)))?,
        );
    }
    let task_name = a.task.as_ref().map_or("--task-wrench".to_string(), |p| {
        format!("--task {}", p.display())
    });
    let request = CheckRequest {
        method: match a.method {
            MethodArg::Hull => Method::Hull,
            MethodArg::Paper => Method::Paper,
        },
        epsilon: a.epsilon.into(),
        explain: a.explain,
        task: (a.task.is_some() || !a.task_wrenches.is_empty()).then_some((task, task_name)),
        metrics: a.metrics,
        tolerance: a.tolerance,
        tolerance_epsilon: a.tolerance_epsilon,
        critical_mu: a.critical_mu,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
    };
    let (record, verdict) = check(&scene, &request).map_err(|e| in_file(&e, &file))?;
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(if verdict == Verdict::Closure {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// A verb's error as the command line prints it for the scene `file`.
fn in_file(e: &polygrasp::verb::VerbError, file: &str) -> Fail {
    fail(e.in_file(file))
}

/// Reads a task file: `{"wrenches": [[FX, FY, MZ], ...]}`, at least one, finite, within 1e100.
fn read_task(path: &Path) -> Result<Vec<[f64; 3]>, Fail> {
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Task {
        wrenches: Vec<[f64; 3]>,
    }
    let name = path.display();
    let text = read_scene_file(path)?;
    let task: Task = serde_json::from_str(text.trim_start_matches('\u{feff}'))
        .map_err(|e| fail(format!("--task {name}: {e}")))?;
    if task.wrenches.is_empty() {
        return Err(fail(format!(
            "--task {name}: wrenches: the task set has no wrench"
        )));
    }
    for (i, w) in task.wrenches.iter().enumerate() {
        polygrasp::verb::check_wrench(&format!("--task {name}: wrenches[{i}]"), *w)
            .map_err(fail)?;
    }
    Ok(task.wrenches)
}

/// Prints a record as pretty JSON or as its text.
fn emit_record<T: serde::Serialize>(
    json: bool,
    record: &T,
    text: impl FnOnce(&T) -> String,
) -> Result<(), Fail> {
    if json {
        let mut out = serde_json::to_string_pretty(record).map_err(fail)?;
        out.push('\n');
        emit(&out)
    } else {
        emit(&text(record))
    }
}

fn run_slide(a: SlideArgs) -> Result<ExitCode, Fail> {
    // The flags are checked before the scene is read.
    let most = polygrasp::verb::MAX_FINGERS;
    if !(1..=most).contains(&a.finger) {
        return Err(fail(format!(
            "--finger: must be from 1 to {most}, got {}",
            a.finger
        )));
    }
    parse_model(&a.model, true).map_err(|e| fail(format!("--model: {e}")))?;
    let scene = load_scene(&a.scene)?;
    let record = polygrasp::verb::slide::slide(&scene, a.finger, &a.model)
        .map_err(|e| in_file(&e, &a.scene.scene.display().to_string()))?;
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(ExitCode::SUCCESS)
}

/// Parses `--wrench FX,FY,MZ`.
fn parse_wrench(text: &str) -> Result<[f64; 3], Fail> {
    polygrasp::verb::parse_wrench("--wrench", text).map_err(fail)
}

fn run_forces(a: ForcesArgs) -> Result<ExitCode, Fail> {
    let w = parse_wrench(&a.wrench)?;
    let scene = load_scene(&a.scene)?;
    match polygrasp::verb::forces::forces(&scene, w)
        .map_err(|e| in_file(&e, &a.scene.scene.display().to_string()))?
    {
        Ok(record) => {
            emit_record(a.scene.json, &record, |r| r.to_text())?;
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("polygrasp: {e}");
            Ok(ExitCode::from(1))
        }
    }
}

/// Where a verb that draws writes its figure, and at what resolution.
#[derive(Args)]
struct FigureArgs {
    /// Write the figure to FILE: SVG, PNG or PDF, by its extension (draw without it: SVG on
    /// stdout). Text is set in the shipped DejaVu Sans; the same input gives the same bytes.
    #[arg(short = 'o', long = "output", value_name = "FILE", value_parser = figure_path)]
    output: Option<PathBuf>,
    /// The resolution of a PNG, in dots per inch (the SVG's unit is 1/96 inch) [default: 150].
    #[arg(long, value_name = "DPI", allow_negative_numbers = true)]
    dpi: Option<f32>,
}

impl FigureArgs {
    /// `--dpi` only with a PNG, and in range: checked before any work.
    fn check(&self) -> Result<(), Fail> {
        use polygrasp::figure::{check_dpi, Format};
        let Some(dpi) = self.dpi else {
            return Ok(());
        };
        check_dpi(dpi).map_err(|e| fail(format!("--dpi: {e}")))?;
        match self.output.as_deref().map(Format::of_path) {
            Some(Ok(Format::Png)) => Ok(()),
            _ => Err(fail("--dpi: applies to a PNG figure (-o FILE.png)")),
        }
    }
}

/// `-o`'s value: a path whose extension names a figure format.
fn figure_path(text: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(text);
    polygrasp::figure::Format::of_path(&path)?;
    Ok(path)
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
        Verb::Check(_) | Verb::Slide(_) | Verb::Forces(_) | Verb::Batch(_) => None,
    }
}

/// Writes a figure to `-o FILE` (SVG, PNG or PDF by the extension) or, without it, the SVG to
/// stdout.
fn write_figure(doc: &polygrasp::region::svg::Document, figure: &FigureArgs) -> Result<(), Fail> {
    use polygrasp::figure::{render, Format, DEFAULT_DPI};
    match &figure.output {
        Some(path) => {
            let format =
                Format::of_path(path).map_err(|e| fail(format!("-o {}: {e}", path.display())))?;
            let bytes = render(&doc.to_string(), format, figure.dpi.unwrap_or(DEFAULT_DPI))
                .map_err(|e| fail(format!("-o {}: {e}", path.display())))?;
            std::fs::write(path, bytes)
                .map_err(|e| fail(format!("-o {}: cannot write: {e}", path.display())))?;
            // A note, on stderr: standard output carries only the document (JSON or text).
            eprintln!("polygrasp: wrote {}", path.display());
            Ok(())
        }
        None => emit(&format!("{doc}\n")),
    }
}

fn run_draw(a: DrawArgs) -> Result<ExitCode, Fail> {
    if a.scene.json {
        // Accepted and ignored before: say so instead.
        return Err(fail(
            "--json: draw writes a figure, not a JSON document (check --json gives the grasp's numbers)",
        ));
    }
    let scene = load_scene(&a.scene)?;
    if scene.contacts.is_empty() {
        return Err(fail(format!(
            "{}: contacts: the scene has no contacts: give them in the file or with --contact",
            a.scene.scene.display()
        )));
    }
    let title = scene_title(&scene, &a.scene);
    let doc =
        polygrasp::verb::draw::grasp_figure(&scene.polygon, &scene.grasp, &title).map_err(fail)?;
    write_figure(&doc, &a.figure)?;
    Ok(ExitCode::SUCCESS)
}

/// Runs `work` with a progress callback that drives a bar of `len` steps on stderr when stderr is
/// a terminal (and does nothing otherwise), then clears the bar.
fn with_progress<T>(len: u64, what: &str, work: impl FnOnce(&(dyn Fn(usize) + Sync)) -> T) -> T {
    let bar = io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new(len);
        bar.set_style(
            indicatif::ProgressStyle::with_template(&format!(
                "{{bar:40}} {{pos}}/{{len}} {what} {{elapsed}}"
            ))
            .expect("a valid template"),
        );
        bar
    });
    let out = work(&|n| {
        if let Some(b) = &bar {
            b.set_position(n as u64)
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    out
}

/// The scene's name, or its file's.
fn scene_title(scene: &Scene, args: &SceneArgs) -> String {
    scene
        .name
        .clone()
        .unwrap_or_else(|| args.scene.display().to_string())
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
    polygrasp::verb::map::check_edges(scene, text, &[j, k]).map_err(fail)?;
    Ok((j, k))
}

fn run_map(a: MapArgs) -> Result<ExitCode, Fail> {
    if a.atlas {
        return run_atlas(a);
    }
    polygrasp::verb::map::atlas_view(false, a.min_fraction, a.top).map_err(|e| fail(e.message))?;
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    polygrasp::verb::require_fingers(&scene, "map").map_err(|e| in_file(&e, &file))?;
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
    let request = polygrasp::verb::map::MapRequest {
        fingers,
        edges,
        resolution: a.resolution,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
    };
    let rows = a.resolution.unwrap_or(200);
    let map = with_progress(rows as u64, "rows", |progress| {
        polygrasp::verb::map::feasibility_map(&scene, &request, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if a.figure.output.is_some() {
        let title = scene_title(&scene, &a.scene);
        write_figure(&polygrasp::region::svg::map_figure(&map, &title), &a.figure)?;
    }
    emit_record(a.scene.json, &polygrasp::report::map_record(&map), |r| {
        r.to_text()
    })?;
    Ok(ExitCode::SUCCESS)
}

fn run_atlas(a: MapArgs) -> Result<ExitCode, Fail> {
    let view = polygrasp::verb::map::atlas_view(true, a.min_fraction, a.top)
        .map_err(|e| fail(e.message))?;
    if a.finger_radius.is_some() || a.min_spacing.is_some() {
        return Err(fail(
            "--atlas: fingers with a size are not drawn in an atlas; map one triple with --edges",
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
    polygrasp::verb::three_models(&scene, "--atlas").map_err(|e| in_file(&e, &file))?;
    // Counted, not listed: the library refuses an atlas too large before listing anything.
    let n = scene.polygon.num_edges();
    let triples = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let atlas = with_progress(triples as u64, "edge triples", |progress| {
        polygrasp::verb::map::atlas(&scene, a.resolution, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if a.figure.output.is_some() {
        let title = scene_title(&scene, &a.scene);
        write_figure(
            &polygrasp::region::svg::atlas_figure(&atlas, &title, &view),
            &a.figure,
        )?;
    }
    emit_record(
        a.scene.json,
        &polygrasp::report::atlas_record(&atlas),
        |r| r.to_text(),
    )?;
    Ok(ExitCode::SUCCESS)
}

fn run_regions(a: RegionsArgs) -> Result<ExitCode, Fail> {
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let edges = a
        .edges
        .as_deref()
        .map(verbs::edges_per_finger)
        .transpose()?;
    let title = scene_title(&scene, &a.scene);
    let request = polygrasp::verb::regions::RegionsRequest {
        models: a.models.clone(),
        edges,
        min_epsilon: a.min_epsilon,
        top: Some(a.top.unwrap_or(if a.scene.json { usize::MAX } else { 10 })),
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
        figure: a.figure.output.is_some().then_some(title),
    };
    // The progress bar's length: the edge choices of the hand (a bad hand is reported below).
    let fingers = polygrasp::verb::regions::hand_models(&scene, &request).map_or(3, |m| m.len());
    let choices = if request.edges.is_some() {
        1
    } else {
        polygrasp::region::map::choose(scene.polygon.num_edges(), fingers)
    };
    let (record, figure) = with_progress(choices as u64, "edge choices", |progress| {
        polygrasp::verb::regions::regions(&scene, &request, progress)
    })
    .map_err(|e| in_file(&e, &file))?;
    if let (Some(_), Some(doc)) = (&a.figure.output, &figure) {
        write_figure(doc, &a.figure)?;
    }
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(ExitCode::SUCCESS)
}

fn run_plan(a: PlanArgs) -> Result<ExitCode, Fail> {
    let goal = polygrasp::verb::plan::parse_goal(&a.to).map_err(fail)?;
    let wrench = a.wrench.as_deref().map(parse_wrench).transpose()?;
    if a.max_moves == 0 || a.max_moves > 64 {
        return Err(fail(format!(
            "--max-moves: must be from 1 to 64, got {}",
            a.max_moves
        )));
    }
    let scene = load_scene(&a.scene)?;
    let file = a.scene.scene.display().to_string();
    let request = polygrasp::verb::plan::PlanRequest {
        goal: (goal, a.to.clone()),
        wrench,
        max_moves: a.max_moves,
        finger_radius: a.finger_radius,
        min_spacing: a.min_spacing,
        figure: Some(scene_title(&scene, &a.scene)),
    };
    let (record, figure) =
        polygrasp::verb::plan::plan(&scene, &request).map_err(|e| in_file(&e, &file))?;
    if a.figure.output.is_some() {
        write_figure(&figure, &a.figure)?;
    }
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(if record.found {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn run_batch(a: BatchArgs) -> Result<ExitCode, Fail> {
    if let Some(n) = a.threads {
        if n == 0 || n > MAX_THREADS {
            return Err(fail(format!(
                "--threads: must be from 1 to {MAX_THREADS}, got {n}"
            )));
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| fail(format!("--threads: {e}")))?;
    }
    let mut options = BatchOptions::new(
        SceneOverrides::new(Vec::new(), a.mu),
        CheckOptions::with_metric(a.epsilon.into()),
    );
    options.critical_mu = a.critical_mu;
    options.metrics = a.metrics;
    if let Some(mu) = a.mu {
        polygrasp::closure::model::check_mu(mu).map_err(|e| fail(format!("--mu: {e}")))?;
    }
    let bar = io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {pos} lines ({per_sec}) {elapsed}")
                .expect("a valid template"),
        );
        bar
    });
    // Unlocked handles: the reading and writing stages run on their own threads.
    let input = io::BufReader::with_capacity(1 << 20, io::stdin());
    // No buffer of our own: each write is a whole task's lines (ending in a newline), which the
    // standard output's line buffering passes straight through. The writes are guarded, so that
    // a signal ends the run between two of them: the output is always whole lines.
    let output = WholeLines::guard(io::stdout());
    let result = batch::run(input, output, &options, |n| {
        if let Some(b) = &bar {
            b.set_position(n);
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    match result {
        Ok(_) => Ok(ExitCode::SUCCESS),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(ExitCode::SUCCESS),
        Err(e) => Err(fail(format!("batch: {e}"))),
    }
}
