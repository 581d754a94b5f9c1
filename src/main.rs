//! The polygrasp command line: parses flags into typed options, calls the library, prints.
//! Exit codes: 0 success (for `check`, closure holds); 1 for `check` without closure or at the
//! boundary; 2 for bad input or any error, with one line on stderr naming what was wrong.

use clap::{Args, Parser, Subcommand, ValueEnum};
use polygrasp::batch::{self, BatchOptions};
use polygrasp::closure::ContactModel;
use polygrasp::closure::{CheckOptions, EpsilonMetric, Verdict};
use polygrasp::report::{check_scene, slide_record, Method};
use polygrasp::scene::parse_model;
use polygrasp::scene::{ContactSpec, Scene, SceneOverrides};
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
    /// The finger that slides: 1, 2 or 3.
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
    /// Where to write the SVG (default: stdout).
    #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
    output: Option<PathBuf>,
}

#[derive(Args)]
struct MapArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The edges of fingers 2 and 3 (default: where the scene puts them).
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
    /// Where to write the SVG.
    #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
    output: Option<PathBuf>,
}

#[derive(Args)]
struct RegionsArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The edges of fingers 1, 2, 3 (default: the best region of every triple of edges).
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
    /// Where to write the SVG of the best region.
    #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
    output: Option<PathBuf>,
}

#[derive(Args)]
struct PlanArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// The goal: each finger's edge and parameter, in finger order.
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
    /// Where to write the SVG storyboard (one panel per move).
    #[arg(short = 'o', long = "output", value_name = "FILE.svg")]
    output: Option<PathBuf>,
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
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            eprintln!("polygrasp: {first} (see polygrasp --help)");
            return ExitCode::from(2);
        }
    };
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
    if scene.contacts.is_empty() {
        return Err(fail(format!(
            "{}: contacts: the scene has no contacts: give them in the file or with --contact",
            a.scene.scene.display()
        )));
    }
    let method = match a.method {
        MethodArg::Hull => Method::Hull,
        MethodArg::Paper => Method::Paper,
    };
    let options = CheckOptions::with_metric(a.epsilon.into());
    let (mut record, report) =
        check_scene(&scene, method, &options, a.explain).map_err(|e| match e {
            polygrasp::report::ReportError::Closure(
                polygrasp::closure::ClosureError::TooManyContactsForLinf { .. },
            ) => fail(format!("{}: --epsilon linf: {e}", a.scene.scene.display())),
            e => fail(e),
        })?;
    if a.finger_radius.is_some() || a.min_spacing.is_some() {
        let (radius, spacing) = (a.finger_radius.unwrap_or(0.0), a.min_spacing.unwrap_or(0.0));
        let reach = polygrasp::synthesis::Reach::new(&scene.polygon, radius, spacing)
            .map_err(|e| verbs::reach_error(radius, spacing, &e))?;
        let places: Vec<(usize, f64)> = scene.contacts.iter().map(|c| (c.edge, c.s)).collect();
        record.reach = Some(polygrasp::report::ReachRecord::new(&reach, &places));
    }
    if a.metrics {
        record.metrics = Some(polygrasp::report::MetricsRecord::of(&scene.grasp));
    }
    let mut task: Vec<[f64; 3]> = Vec::new();
    if let Some(path) = &a.task {
        task.extend(read_task(path)?);
    }
    for w in &a.task_wrenches {
        task.push(
            parse_wrench(w).map_err(|Fail(m)| fail(m.replacen("--wrench", "--task-wrench", 1)))?,
        );
    }
    if a.task.is_some() || !a.task_wrenches.is_empty() {
        let bound = match a.epsilon {
            MetricArg::L1 => polygrasp::closure::task::ForceBound::L1,
            MetricArg::Linf => polygrasp::closure::task::ForceBound::LInf,
        };
        let t = polygrasp::closure::task::task_scale(&scene.grasp, &task, bound).map_err(|e| {
            let flag = a.task.as_ref().map_or("--task-wrench".to_string(), |p| {
                format!("--task {}", p.display())
            });
            fail(format!("{flag}: {e}"))
        })?;
        record.task_scale = Some(t.scale);
        record.task_limiting = Some(t.limiting + 1);
    }
    if a.tolerance || a.tolerance_epsilon.is_some() {
        if let Some(e) = a.tolerance_epsilon {
            if !(e.is_finite() && e >= 0.0) {
                return Err(fail(format!(
                    "--tolerance-epsilon {e}: must be a finite number >= 0"
                )));
            }
        }
        let t = polygrasp::synthesis::tolerance::position_tolerance(
            &scene.polygon,
            &scene.grasp,
            a.tolerance_epsilon,
        )
        .ok_or_else(|| {
            fail(format!(
                "{}: --tolerance: the position tolerance covers grasps of three contacts, the scene has {}",
                a.scene.scene.display(),
                scene.contacts.len()
            ))
        })?;
        record.position_tolerance = Some(t.delta);
        record.position_tolerance_tight = Some(t.tight);
        record.tolerance_epsilon = a.tolerance_epsilon;
    }
    if a.critical_mu {
        record.critical_mu =
            Some(polygrasp::closure::critical::critical_mu(&scene.polygon, &scene.grasp).value());
    }
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(if report.verdict == Verdict::Closure {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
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
        if w.iter()
            .any(|x| !(x.is_finite() && x.abs() <= polygrasp::geometry::COORD_MAX))
        {
            return Err(fail(format!(
                "--task {name}: wrenches[{i}]: components must be finite, at most 1e100 in magnitude"
            )));
        }
    }
    Ok(task.wrenches)
}

/// Loads a scene that must have exactly three contacts, for the verbs that sweep.
fn load_three(args: &SceneArgs) -> Result<Scene, Fail> {
    let scene = load_scene(args)?;
    if scene.contacts.len() != 3 {
        return Err(fail(format!(
            "{}: contacts: this verb needs a grasp of exactly three contacts, the scene has {}",
            args.scene.display(),
            scene.contacts.len()
        )));
    }
    Ok(scene)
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
    if !(1..=3).contains(&a.finger) {
        return Err(fail(format!(
            "--finger: must be 1, 2 or 3, got {}",
            a.finger
        )));
    }
    let frictional = parse_model(&a.model, true).map_err(|e| fail(format!("--model: {e}")))?;
    let scene = load_three(&a.scene)?;
    let finger = a.finger - 1;
    let model = if frictional {
        let mu = scene.contacts[finger]
            .model
            .mu()
            .or(scene.default_mu)
            .ok_or_else(|| {
                fail(format!(
                    "--model frictional: finger {} has no mu: give --mu or the scene's mu",
                    a.finger
                ))
            })?;
        ContactModel::Frictional { mu }
    } else {
        ContactModel::Frictionless
    };
    let r = polygrasp::region::slide(&scene.polygon, &scene.grasp, finger, model).map_err(fail)?;
    emit_record(a.scene.json, &slide_record(&scene, &r), |r| r.to_text())?;
    Ok(ExitCode::SUCCESS)
}

/// The three comma-separated fields of a flag's value, or `bad()`.
fn three_fields(text: &str, bad: impl Fn() -> Fail) -> Result<[&str; 3], Fail> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [a, b, c] => Ok([a, b, c]),
        _ => Err(bad()),
    }
}

/// Parses `--wrench FX,FY,MZ`.
fn parse_wrench(text: &str) -> Result<[f64; 3], Fail> {
    let bad = || {
        fail(format!(
            "--wrench {text}: expected FX,FY,MZ, three numbers, e.g. 0,-1,0.2"
        ))
    };
    let parts = three_fields(text, bad)?;
    let mut w = [0.0; 3];
    for (x, p) in w.iter_mut().zip(parts) {
        *x = p.parse::<f64>().map_err(|_| bad())?;
        if !(x.is_finite() && x.abs() <= polygrasp::geometry::COORD_MAX) {
            return Err(fail(format!(
                "--wrench {text}: components must be finite, at most 1e100 in magnitude"
            )));
        }
    }
    Ok(w)
}

fn run_forces(a: ForcesArgs) -> Result<ExitCode, Fail> {
    let w = parse_wrench(&a.wrench)?;
    let scene = load_scene(&a.scene)?;
    if !(2..=3).contains(&scene.contacts.len()) {
        return Err(fail(format!(
            "{}: contacts: forces covers grasps of two or three contacts, the scene has {}",
            a.scene.scene.display(),
            scene.contacts.len()
        )));
    }
    match polygrasp::closure::forces::contact_forces(&scene.grasp, w) {
        Ok(r) => {
            emit_record(
                a.scene.json,
                &polygrasp::report::forces_record(w, &r),
                |r| r.to_text(),
            )?;
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("polygrasp: {e}");
            Ok(ExitCode::from(1))
        }
    }
}

/// Writes an SVG document to `-o FILE` or stdout.
fn write_svg(doc: &polygrasp::region::svg::Document, output: Option<&Path>) -> Result<(), Fail> {
    match output {
        Some(path) => {
            svg::save(path, doc)
                .map_err(|e| fail(format!("-o {}: cannot write: {e}", path.display())))?;
            // A note, on stderr: standard output carries only the document (JSON or text).
            eprintln!("polygrasp: wrote {}", path.display());
            Ok(())
        }
        None => emit(&format!("{doc}\n")),
    }
}

fn run_draw(a: DrawArgs) -> Result<ExitCode, Fail> {
    let scene = load_scene(&a.scene)?;
    if scene.contacts.is_empty() {
        return Err(fail(format!(
            "{}: contacts: the scene has no contacts: give them in the file or with --contact",
            a.scene.scene.display()
        )));
    }
    let title = scene_title(&scene, &a.scene);
    let doc = grasp_document(&scene.polygon, &scene.grasp, &title)?;
    write_svg(&doc, a.output.as_deref())?;
    Ok(ExitCode::SUCCESS)
}

/// The figure of a grasp: its check, and for three fingers each one's safe-slide intervals
/// (frictionless while sliding, as in the paper).
fn grasp_document(
    polygon: &polygrasp::geometry::Polygon,
    grasp: &polygrasp::closure::Grasp,
    title: &str,
) -> Result<polygrasp::region::svg::Document, Fail> {
    let report = polygrasp::closure::check(grasp, &CheckOptions::default()).map_err(fail)?;
    let slides = if grasp.contacts().len() == 3 {
        (0..3)
            .map(|f| polygrasp::region::slide(polygon, grasp, f, ContactModel::Frictionless))
            .collect::<Result<Vec<_>, _>>()
            .map_err(fail)?
    } else {
        Vec::new()
    };
    Ok(polygrasp::region::svg::grasp_figure(
        polygon, grasp, &report, &slides, title,
    ))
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

fn parse_edges(text: &str, count: usize) -> Result<(usize, usize), Fail> {
    let bad = || {
        fail(format!(
            "--edges {text}: expected J,K, two edge numbers, e.g. 1,2"
        ))
    };
    let (j, k) = text.split_once(',').ok_or_else(bad)?;
    let j: usize = j.trim().parse().map_err(|_| bad())?;
    let k: usize = k.trim().parse().map_err(|_| bad())?;
    for e in [j, k] {
        if e >= count {
            return Err(fail(format!(
                "--edges {text}: edge {e} is out of range: the polygon has {count} edges (0 to {})",
                count - 1
            )));
        }
    }
    Ok((j, k))
}

fn run_map(a: MapArgs) -> Result<ExitCode, Fail> {
    if a.atlas {
        return run_atlas(a);
    }
    let scene = load_three(&a.scene)?;
    let edges = match &a.edges {
        Some(t) => parse_edges(t, scene.polygon.num_edges())?,
        None => (scene.contacts[1].edge, scene.contacts[2].edge),
    };
    let rows = a.resolution.unwrap_or(200);
    let reach = (a.finger_radius.is_some() || a.min_spacing.is_some())
        .then(|| {
            let (radius, spacing) = (a.finger_radius.unwrap_or(0.0), a.min_spacing.unwrap_or(0.0));
            polygrasp::region::reach::Reach::new(&scene.polygon, radius, spacing)
                .map_err(|e| verbs::reach_error(radius, spacing, &e))
        })
        .transpose()?;
    let map = with_progress(rows as u64, "rows", |progress| {
        polygrasp::region::map::feasibility_map_within(
            &scene.polygon,
            &scene.grasp,
            edges,
            rows,
            8,
            reach.as_ref(),
            progress,
        )
    })
    .map_err(fail)?;
    if let Some(path) = &a.output {
        let title = scene_title(&scene, &a.scene);
        write_svg(
            &polygrasp::region::svg::map_figure(&map, &title),
            Some(path),
        )?;
    }
    emit_record(a.scene.json, &polygrasp::report::map_record(&map), |r| {
        r.to_text()
    })?;
    Ok(ExitCode::SUCCESS)
}

fn run_atlas(a: MapArgs) -> Result<ExitCode, Fail> {
    if a.finger_radius.is_some() || a.min_spacing.is_some() {
        return Err(fail(
            "--atlas: fingers with a size are not drawn in an atlas; map one triple with --edges",
        ));
    }
    let scene = load_scene(&a.scene)?;
    let models = three_models(&scene, &a.scene, "--atlas")?;
    if a.edges.is_some() {
        return Err(fail(
            "--edges: an atlas covers every triple of edges; leave --edges out",
        ));
    }
    let grid = a.resolution.unwrap_or(64);
    // Counted, not listed: the library refuses an atlas too large before listing anything.
    let n = scene.polygon.num_edges();
    let triples = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let center = scene.center_given.then(|| scene.grasp.center());
    let atlas = with_progress(triples as u64, "edge triples", |progress| {
        polygrasp::region::map::atlas(&scene.polygon, center, models, grid, progress)
    })
    .map_err(fail)?;
    if let Some(path) = &a.output {
        let title = scene_title(&scene, &a.scene);
        write_svg(
            &polygrasp::region::svg::atlas_figure(&atlas, &title),
            Some(path),
        )?;
    }
    emit_record(
        a.scene.json,
        &polygrasp::report::atlas_record(&atlas),
        |r| r.to_text(),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The models of three fingers: the scene's three contacts', else all frictional with the
/// default mu.
fn three_models(scene: &Scene, args: &SceneArgs, flag: &str) -> Result<[ContactModel; 3], Fail> {
    if scene.contacts.len() == 3 {
        return Ok([
            scene.contacts[0].model,
            scene.contacts[1].model,
            scene.contacts[2].model,
        ]);
    }
    let mu = scene.default_mu.ok_or_else(|| {
        fail(format!(
            "{}: {flag}: the scene has no three contacts to take models from and no mu: give --mu",
            args.scene.display()
        ))
    })?;
    Ok([ContactModel::Frictional { mu }; 3])
}

fn run_regions(a: RegionsArgs) -> Result<ExitCode, Fail> {
    use polygrasp::region::certify::Setup;
    use polygrasp::synthesis::regions::{best_seed, quality_region, rank, QualityRegion};
    let scene = load_scene(&a.scene)?;
    let models = three_models(&scene, &a.scene, "regions")?;
    let n = scene.polygon.num_edges();
    let center = scene.center_given.then(|| scene.grasp.center());
    let setup = |edges: [usize; 3]| Setup {
        polygon: &scene.polygon,
        center,
        edges,
        models,
    };
    let min_epsilon = a.min_epsilon.unwrap_or(0.0);
    if !(min_epsilon.is_finite() && min_epsilon >= 0.0) {
        return Err(fail(format!(
            "--min-epsilon {min_epsilon}: must be a finite number >= 0"
        )));
    }
    if a.top == Some(0) {
        return Err(fail("--top: must be at least 1"));
    }
    let (radius, spacing) = (a.finger_radius.unwrap_or(0.0), a.min_spacing.unwrap_or(0.0));
    let reach = polygrasp::synthesis::Reach::new(&scene.polygon, radius, spacing)
        .map_err(|e| verbs::reach_error(radius, spacing, &e))?;
    let mut found: Vec<(QualityRegion, &'static str)> = Vec::new();
    match &a.edges {
        Some(text) => {
            let bad = || {
                fail(format!(
                    "--edges {text}: expected I,J,K, three edge numbers, e.g. 0,2,4"
                ))
            };
            let parts = three_fields(text, bad)?;
            let mut edges = [0; 3];
            for (e, p) in edges.iter_mut().zip(parts) {
                *e = p.parse().map_err(|_| bad())?;
                if *e >= n {
                    return Err(fail(format!(
                        "--edges {text}: edge {e} is out of range: the polygon has {n} edges (0 to {})",
                        n - 1
                    )));
                }
            }
            let st = setup(edges);
            let from_grasp = (scene.contacts.len() == 3
                && (0..3).all(|i| scene.contacts[i].edge == edges[i]))
            .then(|| {
                quality_region(
                    &st,
                    [0, 1, 2].map(|i| scene.contacts[i].s),
                    min_epsilon,
                    &reach,
                )
            })
            .flatten();
            match from_grasp {
                Some(r) => found.push((r, "grasp")),
                None => found.extend(
                    best_seed(&st, &reach)
                        .and_then(|(seed, _)| quality_region(&st, seed, min_epsilon, &reach))
                        .map(|r| (r, "best grasp")),
                ),
            }
        }
        None => {
            let count = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
            let max = polygrasp::synthesis::regions::MAX_TRIPLES;
            if count > max {
                return Err(fail(format!(
                    "regions: the polygon's {n} edges make {count} edge triples, more than {max}: give one with --edges"
                )));
            }
            let triples = polygrasp::region::map::edge_triples(n);
            let done = std::sync::atomic::AtomicUsize::new(0);
            let regions: Vec<_> = with_progress(triples.len() as u64, "edge triples", |progress| {
                use rayon::prelude::*;
                triples
                    .par_iter()
                    .filter_map(|&t| {
                        let st = setup(t);
                        let r = best_seed(&st, &reach)
                            .and_then(|(seed, _)| quality_region(&st, seed, min_epsilon, &reach));
                        progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
                        r
                    })
                    .collect()
            });
            found.extend(regions.into_iter().map(|r| (r, "best grasp")));
        }
    }
    let total = found.len();
    {
        let mut ranked: Vec<QualityRegion> = found.iter().map(|(r, _)| r.clone()).collect();
        rank(&mut ranked, &scene.polygon);
        let from = |r: &QualityRegion| {
            found
                .iter()
                .find(|(q, _)| q == r)
                .map_or("best grasp", |(_, f)| *f)
        };
        found = ranked
            .into_iter()
            .map(|r| {
                let f = from(&r);
                (r, f)
            })
            .collect();
    }
    let shown = a.top.unwrap_or(if a.scene.json { usize::MAX } else { 10 });
    found.truncate(shown);
    if let (Some(path), Some((best, _))) = (&a.output, found.first()) {
        let title = scene_title(&scene, &a.scene);
        write_svg(
            &polygrasp::region::svg::regions_figure(&scene.polygon, &best.region, &title),
            Some(path),
        )?;
    }
    let mut record = polygrasp::report::regions_record(&scene.polygon, &found);
    record.found = total;
    record.min_epsilon = min_epsilon;
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(ExitCode::SUCCESS)
}

/// Parses `--to E:S,E:S,E:S` (the values are checked by the planner, which names the finger).
fn parse_goal(text: &str) -> Result<[polygrasp::region::plan::Stop; 3], Fail> {
    let bad = || {
        fail(format!(
            "--to {text}: expected E:S,E:S,E:S, an edge and a parameter per finger, e.g. 0:0.5,2:0.5,4:0.5"
        ))
    };
    let parts = three_fields(text, bad)?;
    let mut goal = [polygrasp::region::plan::Stop { edge: 0, s: 0.5 }; 3];
    for (g, p) in goal.iter_mut().zip(parts) {
        let (e, s) = p.split_once(':').ok_or_else(bad)?;
        g.edge = e.trim().parse().map_err(|_| bad())?;
        g.s = s.trim().parse().map_err(|_| bad())?;
    }
    Ok(goal)
}

fn run_plan(a: PlanArgs) -> Result<ExitCode, Fail> {
    use polygrasp::region::plan::{plan, Problem};
    use polygrasp::region::RegionError;
    let goal = parse_goal(&a.to)?;
    let wrench = a.wrench.as_deref().map(parse_wrench).transpose()?;
    if a.max_moves == 0 || a.max_moves > 64 {
        return Err(fail(format!(
            "--max-moves: must be from 1 to 64, got {}",
            a.max_moves
        )));
    }
    let scene = load_three(&a.scene)?;
    let reach = (a.finger_radius.is_some() || a.min_spacing.is_some())
        .then(|| {
            let (radius, spacing) = (a.finger_radius.unwrap_or(0.0), a.min_spacing.unwrap_or(0.0));
            polygrasp::region::reach::Reach::new(&scene.polygon, radius, spacing)
                .map_err(|e| verbs::reach_error(radius, spacing, &e))
        })
        .transpose()?;
    let c = &scene.contacts;
    let problem = Problem {
        polygon: &scene.polygon,
        center: Some(scene.grasp.center()),
        start: [c[0], c[1], c[2]],
        goal,
        demand: wrench.map(|w| polygrasp::closure::Demand {
            fx: w[0],
            fy: w[1],
            mz: w[2],
        }),
        max_moves: a.max_moves,
        reach: reach.as_ref(),
    };
    let found = plan(&problem).map_err(|e| match e {
        RegionError::Goal { .. }
        | RegionError::SharedPlace { which: "goal", .. }
        | RegionError::Unreachable { which: "goal", .. } => fail(format!("--to {}: {e}", a.to)),
        e => fail(format!("{}: {e}", a.scene.scene.display())),
    })?;
    if let Some(path) = &a.output {
        let title = scene_title(&scene, &a.scene);
        write_svg(
            &polygrasp::region::svg::plan_figure(&scene.polygon, &found, &goal, &title),
            Some(path),
        )?;
    }
    let record = polygrasp::report::plan_record(&found, &goal, wrench);
    emit_record(a.scene.json, &record, |r| r.to_text())?;
    Ok(if found.found() {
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
