//! `polygrasp batch`: NDJSON scenes on stdin, one result line per input line on stdout.

use super::check::MetricArg;
use super::fail::{fail, Fail};
use clap::Args;
use polygrasp::batch::{self, BatchOptions};
use polygrasp::closure::CheckOptions;
use polygrasp::scene::SceneOverrides;
use std::io::{self, IsTerminal, Write};
use std::process::ExitCode;

/// Flags of `batch`.
#[derive(Args)]
pub struct BatchArgs {
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// The default coefficient of friction, in place of each scene's.
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    pub mu: Option<f64>,
    /// The Ferrari–Canny epsilon to report.
    #[arg(long, value_enum, default_value = "l1")]
    pub epsilon: MetricArg,
    /// Add the critical coefficient of friction (`critical_mu`) to every line.
    #[arg(long)]
    pub critical_mu: bool,
    /// Add the metrics beside epsilon (`metrics`) to every line.
    #[arg(long)]
    pub metrics: bool,
    /// Only these fields on each answer line, in this order, e.g. id,status,epsilon (of id, name,
    /// status, closure, boundary_reason, epsilon, epsilon_metric, configuration, focus, method,
    /// center, rho, contacts, critical_mu, metrics; the last two computed when named). Error
    /// lines are unchanged.
    #[arg(long, value_name = "LIST")]
    pub fields: Option<String>,
}

/// Standard output for `batch`, written a whole buffer of lines at a time under a lock that a
/// signal's handler takes before it ends the process: SIGINT, SIGTERM or SIGHUP end a run
/// between two writes, never inside a line, with the conventional exit code `128 + signal`
/// (130, 143, 129).
///
/// A test hook makes the property testable deterministically: with
/// `POLYGRASP_TEST_WRITE_PAUSE_MS=N` in the environment, each release of the lock after a write
/// prints `polygrasp: paused after a write` on standard error and sleeps N ms (at most 10 s)
/// before the next write can start, so that a test can send its signal exactly between two
/// writes. Whole lines then hold only if every release is between whole lines.
struct WholeLines<W> {
    inner: W,
    lock: std::sync::Arc<std::sync::Mutex<()>>,
    pause: Option<std::time::Duration>,
}

/// The lock held for one write; released with [`WholeLines`]' test pause after it.
struct Held<'a> {
    guard: Option<std::sync::MutexGuard<'a, ()>>,
    pause: Option<std::time::Duration>,
}

impl Drop for Held<'_> {
    fn drop(&mut self) {
        drop(self.guard.take());
        if let Some(pause) = self.pause {
            eprintln!("polygrasp: paused after a write");
            std::thread::sleep(pause);
        }
    }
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
        let pause = std::env::var("POLYGRASP_TEST_WRITE_PAUSE_MS")
            .ok()
            .and_then(|ms| ms.parse::<u64>().ok())
            .map(|ms| std::time::Duration::from_millis(ms.min(10_000)));
        WholeLines { inner, lock, pause }
    }
}

/// Takes `lock` for one write.
fn hold(lock: &std::sync::Mutex<()>, pause: Option<std::time::Duration>) -> Held<'_> {
    Held {
        guard: Some(lock.lock().unwrap_or_else(|e| e.into_inner())),
        pause,
    }
}

impl<W: Write> Write for WholeLines<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let _whole = hold(&self.lock, self.pause);
        self.inner.write(buf)
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        let _whole = hold(&self.lock, self.pause);
        self.inner.write_all(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        let _whole = hold(&self.lock, self.pause);
        self.inner.flush()
    }
}

/// The most worker threads `batch --threads` starts.
const MAX_THREADS: usize = 256;

/// Runs `batch`.
pub fn run(a: BatchArgs) -> Result<ExitCode, Fail> {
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
    options.fields = a
        .fields
        .as_deref()
        .map(|text| {
            polygrasp::batch::Field::parse_list(text)
                .map_err(|e| fail(format!("--fields {text}: {e}")))
        })
        .transpose()?;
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
