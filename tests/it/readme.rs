//! The command-line examples of the README and of the book (`docs/src/*.md`) run as written and
//! print what they show.
//!
//! Every `$ polygrasp ...` line of a `text` block is run (from a scratch directory holding the
//! repository's `assets`, `polygrasp` on the PATH, through `sh` so that redirections and pipes
//! work) and its standard output compared with the lines shown under it, line by line, a line
//! `...` standing for any number of lines. The commands of the `sh` blocks, which show no
//! output, must each succeed. The first block of the README, the main job's output, is
//! compared whole.

use crate::util::root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A scratch directory with `assets` linked in, where figures the examples write land.
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polygrasp-readme-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let assets = dir.join("assets");
    if !assets.exists() {
        std::os::unix::fs::symlink(root("assets"), &assets).unwrap();
    }
    dir
}

/// Runs one shell command line as a user would, `polygrasp` on the PATH: (exit code, stdout).
fn shell(dir: &Path, line: &str) -> (i32, String, String) {
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_polygrasp"));
    let path = format!(
        "{}:{}",
        bin.parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("sh")
        .arg("-c")
        .arg(line)
        .current_dir(dir)
        .env("PATH", path)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Whether `actual` is `shown` with each `...` line standing for any number of lines.
fn matches(shown: &[&str], actual: &[&str]) -> bool {
    match shown.split_first() {
        None => actual.is_empty(),
        Some((first, rest)) if first.trim() == "..." => {
            (0..=actual.len()).any(|skip| matches(rest, &actual[skip..]))
        }
        Some((first, rest)) => actual
            .split_first()
            .is_some_and(|(a, more)| a == first && matches(rest, more)),
    }
}

/// The README and the book's chapters: (file, text), the README first, then the chapters by name.
fn documents() -> Vec<(String, String)> {
    let mut chapters: Vec<PathBuf> = std::fs::read_dir(root("docs/src"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    chapters.sort();
    let mut docs = vec![(
        "README.md".to_string(),
        std::fs::read_to_string(root("README.md")).unwrap(),
    )];
    for c in chapters {
        let name = c.strip_prefix(root("")).unwrap().display().to_string();
        docs.push((name, std::fs::read_to_string(&c).unwrap()));
    }
    docs
}

/// The fenced blocks of `lang` in a document, in order.
fn blocks(readme: &str, lang: &str) -> Vec<String> {
    let fence = format!("```{lang}\n");
    readme
        .split(fence.as_str())
        .skip(1)
        .map(|b| b[..b.find("```").unwrap()].to_string())
        .collect()
}

#[test]
fn the_shown_commands_print_what_the_readme_shows() {
    let dir = scratch("text");
    let mut compared = 0;
    for (file, block) in documents()
        .iter()
        .flat_map(|(f, d)| blocks(d, "text").into_iter().map(move |b| (f.clone(), b)))
    {
        let lines: Vec<&str> = block.lines().collect();
        let mut i = 0;
        while i < lines.len() {
            let Some(command) = lines[i].strip_prefix("$ ") else {
                i += 1;
                continue;
            };
            let end = (i + 1..lines.len())
                .find(|&j| lines[j].starts_with("$ "))
                .unwrap_or(lines.len());
            let shown = &lines[i + 1..end];
            let (code, stdout, stderr) = shell(&dir, command);
            assert!(code == 0 || code == 1, "{command}: exit {code}: {stderr}");
            let actual: Vec<&str> = stdout.lines().collect();
            assert!(
                matches(shown, &actual),
                "{command}\n--- {file} shows:\n{}\n--- it prints:\n{stdout}",
                shown.join("\n")
            );
            compared += 1;
            i = end;
        }
    }
    assert!(compared >= 15, "only {compared} commands found");
}

#[test]
fn the_commands_of_the_sh_block_run() {
    let dir = scratch("sh");
    let joined: String = documents()
        .iter()
        .flat_map(|(_, d)| blocks(d, "sh"))
        .collect::<Vec<_>>()
        .join("\n")
        .replace("\\\n", " ");
    // `polygrasp serve` runs until it is stopped: python/tests/test_serve.py runs the server.
    let commands: Vec<&str> = joined
        .lines()
        .filter(|l| l.starts_with("polygrasp ") && !l.starts_with("polygrasp serve"))
        .collect();
    assert!(commands.len() >= 15, "{commands:?}");
    for command in commands {
        let (code, stdout, stderr) = shell(&dir, command);
        assert_eq!(code, 0, "{command}: {stderr}{stdout}");
    }
    // The batch example's output: a line per input line, the bad one an error record.
    let verdicts = std::fs::read_to_string(dir.join("verdicts.ndjson")).unwrap();
    let input = std::fs::read_to_string(root("assets/batch/grasps.ndjson")).unwrap();
    assert_eq!(verdicts.lines().count(), input.lines().count());
    assert_eq!(
        verdicts.lines().filter(|l| l.contains("\"error\"")).count(),
        1
    );
}

#[test]
fn the_main_job_prints_the_first_block() {
    let readme = std::fs::read_to_string(root("README.md")).unwrap();
    let first = &blocks(&readme, "text")[0];
    let (code, stdout, stderr) = shell(
        &scratch("first"),
        "polygrasp check assets/grasps/triangle-midpoints.json",
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(&stdout, first);
}
