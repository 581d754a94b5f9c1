//! Helpers for driving the real `polygrasp` binary.

#![allow(dead_code)]

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// A path under the package root.
pub fn root(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// What a run printed and how it ended.
pub struct Run {
    /// The exit code (-1 when killed by a signal).
    pub code: i32,
    /// Everything printed on stdout.
    pub stdout: String,
    /// Everything printed on stderr.
    pub stderr: String,
    /// The arguments it was given (so that a message may be checked after the file it names).
    pub args: Vec<String>,
}

impl Run {
    /// Stdout read as one JSON document; a run that printed anything else fails the test with
    /// its arguments and stderr.
    pub fn json(&self) -> serde_json::Value {
        serde_json::from_str(&self.stdout).unwrap_or_else(|e| {
            panic!(
                "polygrasp {:?}: stdout is not one JSON document ({e}); stderr: {}",
                self.args, self.stderr
            )
        })
    }
}

fn finish(args: &[&str], out: Output) -> Run {
    Run {
        args: args.iter().map(|a| a.to_string()).collect(),
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Runs `polygrasp ARGS`.
pub fn polygrasp(args: &[&str]) -> Run {
    finish(
        args,
        Command::new(env!("CARGO_BIN_EXE_polygrasp"))
            .args(args)
            .output()
            .expect("the binary runs"),
    )
}

/// Runs `polygrasp ARGS` with `input` on stdin.
pub fn polygrasp_stdin(args: &[&str], input: &[u8]) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_polygrasp"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    finish(args, out)
}

/// Writes `text` to a fresh file in a temporary directory of this test run and returns its path.
pub fn scene_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("polygrasp-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// Asserts a run failed as bad input must: exit 2, nothing on stdout, no panic, and on stderr
/// exactly one line, `polygrasp: ` then `message` whole, or `polygrasp: FILE: ` then `message`
/// when FILE is one of the run's arguments (the scene or figure file the message is about).
pub fn assert_bad_input(run: &Run, message: &str) {
    assert_eq!(run.code, 2, "exit code; stderr: {}", run.stderr);
    assert!(run.stdout.is_empty(), "{}", run.stdout);
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    let line = run
        .stderr
        .strip_prefix("polygrasp: ")
        .and_then(|rest| rest.strip_suffix('\n'))
        .unwrap_or_else(|| panic!("not one polygrasp line: {:?}", run.stderr));
    assert!(!line.contains('\n'), "one line: {:?}", run.stderr);
    let after_file = run
        .args
        .iter()
        .find_map(|a| line.strip_prefix(a.as_str())?.strip_prefix(": "));
    assert!(
        line == message || after_file == Some(message),
        "the whole line {line:?} is not {message:?}"
    );
}

/// The vertices of the regular `n`-gon inscribed in the unit circle as a JSON array, for scene
/// files of many edges.
pub fn ring_vertices(n: usize) -> String {
    let v: Vec<String> = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            format!("[{}, {}]", a.cos(), a.sin())
        })
        .collect();
    format!("[{}]", v.join(","))
}
