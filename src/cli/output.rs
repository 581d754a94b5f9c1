//! What the verbs print and write: the JSON document or the text on stdout, figures to `-o`,
//! progress bars on a terminal.

use super::fail::{fail, Fail};
use clap::Args;
use std::io::{self, IsTerminal, Write};
use std::path::PathBuf;

/// Prints to stdout; a closed pipe is not an error worth a message.
pub fn emit(text: &str) -> Result<(), Fail> {
    if super::served::print(text) {
        return Ok(());
    }
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => Err(fail(format!("stdout: {e}"))),
        _ => Ok(()),
    }
}

/// Standard output for a verb that writes as it goes (`sample`): buffered, or, while served,
/// kept as the response.
pub fn stdout_writer() -> Box<dyn Write> {
    /// What a served verb writes.
    struct Served;
    impl Write for Served {
        fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
            super::served::print_bytes(bytes);
            Ok(bytes.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }
    if super::served::serving() {
        Box::new(Served)
    } else {
        Box::new(io::BufWriter::with_capacity(1 << 16, io::stdout().lock()))
    }
}

/// The exit code of an answer, one rule for every verb (README, "Exit codes"): 3 when the verb
/// stopped at a budget or a time limit before its answer was complete (the answer so far is
/// printed, `complete: false`); else 0 for yes and 1 for a valid no.
pub fn outcome(yes: bool, complete: bool) -> std::process::ExitCode {
    std::process::ExitCode::from(match (complete, yes) {
        (false, _) => 3,
        (true, true) => 0,
        (true, false) => 1,
    })
}

/// What the command line prints of a record when `--json` is not given: each verb's module
/// implements it for its records (the library holds the records, the command line their text).
pub trait Text {
    /// The record as readable text, lines ending in a newline.
    fn text(&self) -> String;
}

/// Prints a record as pretty JSON or as its text.
pub fn emit_record<T: serde::Serialize + Text>(json: bool, record: &T) -> Result<(), Fail> {
    if json {
        let mut out = serde_json::to_string_pretty(record).map_err(fail)?;
        out.push('\n');
        emit(&out)
    } else {
        emit(&record.text())
    }
}

/// Where a verb that draws writes its figure, and at what resolution.
#[derive(Args)]
pub struct FigureArgs {
    /// Write the figure to FILE: SVG, PNG or PDF, by its extension. Without it draw writes SVG
    /// on stdout, and the other verbs draw no figure. Text is set in the shipped DejaVu Sans;
    /// the same input gives the same bytes.
    #[arg(short = 'o', long = "output", value_name = "FILE", value_parser = figure_path)]
    pub output: Option<PathBuf>,
    /// The resolution of a PNG, in dots per inch (the SVG's unit is 1/96 inch) [default: 150].
    #[arg(long, value_name = "DPI", allow_negative_numbers = true)]
    pub dpi: Option<f32>,
}

impl FigureArgs {
    /// `--dpi` only with a PNG, and in range: checked before any work.
    pub fn check(&self) -> Result<(), Fail> {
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
pub fn figure_path(text: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(text);
    polygrasp::figure::Format::of_path(&path)?;
    Ok(path)
}

/// Writes a figure to `-o FILE` (SVG, PNG or PDF by the extension) or, without it, the SVG to
/// stdout.
pub fn write_figure(
    doc: &polygrasp::region::svg::Document,
    figure: &FigureArgs,
) -> Result<(), Fail> {
    use polygrasp::figure::{render, Format, DEFAULT_DPI};
    match &figure.output {
        Some(path) if super::served::serving() => Err(fail(format!(
            "-o {}: the server writes no file: POST /api/draw gives the figure",
            path.display()
        ))),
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

/// How often a long run off a terminal says how far it is, unless `POLYGRASP_PROGRESS_EVERY`
/// gives the seconds (from 0.1 to 1e6).
pub const PROGRESS_EVERY: std::time::Duration = std::time::Duration::from_secs(10);

/// [`PROGRESS_EVERY`], or the environment's `POLYGRASP_PROGRESS_EVERY` seconds.
fn progress_every() -> std::time::Duration {
    std::env::var("POLYGRASP_PROGRESS_EVERY")
        .ok()
        .and_then(|s| s.trim().parse::<f64>().ok())
        .filter(|s| (0.1..=1e6).contains(s))
        .map_or(PROGRESS_EVERY, std::time::Duration::from_secs_f64)
}

/// Runs `work` with a progress callback: on a terminal it drives a bar of `len` steps on stderr
/// (a counter when `len` is 0), cleared at the end; off a terminal (a log, a pipe, a batch job)
/// it writes a line `polygrasp: progress: N/LEN WHAT after S s` every [`PROGRESS_EVERY`] (or
/// `POLYGRASP_PROGRESS_EVERY` seconds), so that a run of minutes shows it is alive, and nothing
/// for a run shorter than that.
pub fn with_progress<T>(
    len: u64,
    what: &str,
    work: impl FnOnce(&(dyn Fn(usize) + Sync)) -> T,
) -> T {
    // A served verb answers its request: no bar, no progress lines on the server's stderr.
    if super::served::serving() {
        return work(&|_| {});
    }
    let started = std::time::Instant::now();
    let bar = io::stderr().is_terminal().then(|| {
        // A length of 0: unknown beforehand, a counter.
        let (bar, template) = if len == 0 {
            (
                indicatif::ProgressBar::new_spinner(),
                format!("{{spinner}} {{pos}} {what} {{elapsed}}"),
            )
        } else {
            (
                indicatif::ProgressBar::new(len),
                format!("{{bar:40}} {{pos}}/{{len}} {what} {{elapsed}}"),
            )
        };
        bar.set_style(
            indicatif::ProgressStyle::with_template(&template).expect("a valid template"),
        );
        bar
    });
    // Off a terminal: the time of the next line, in whole periods since the start.
    let next_line = std::sync::atomic::AtomicU64::new(1);
    let period = progress_every().as_secs_f64();
    let out = work(&|n| match &bar {
        Some(b) => b.set_position(n as u64),
        None => {
            let elapsed = started.elapsed();
            let due = next_line.load(std::sync::atomic::Ordering::Relaxed);
            if elapsed.as_secs_f64() >= due as f64 * period
                && next_line
                    .compare_exchange(
                        due,
                        (elapsed.as_secs_f64() / period) as u64 + 1,
                        std::sync::atomic::Ordering::Relaxed,
                        std::sync::atomic::Ordering::Relaxed,
                    )
                    .is_ok()
            {
                let of = if len > 0 {
                    format!("{n}/{len}")
                } else {
                    n.to_string()
                };
                eprintln!(
                    "polygrasp: progress: {of} {what} after {:.0} s",
                    elapsed.as_secs_f64()
                );
            }
        }
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    out
}
