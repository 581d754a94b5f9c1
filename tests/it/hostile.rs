//! The hostile review's cases (issue "Hardening"), each a regression test: inputs read exactly
//! or refused in one line, every resource bounded, whole lines on a signal.

use crate::util::{assert_bad_input, polygrasp, polygrasp_stdin, ring_vertices, root, scene_file};
use polygrasp::scene::{Scene, SceneOverrides};
use serde_json::Value;
use std::io::{BufRead, Write};
use std::process::{Command, Stdio};
use std::time::Duration;

const BIN: &str = env!("CARGO_BIN_EXE_polygrasp");
const TRI: &str = r#""vertices": [[0,0],[4,0],[0,3]], "mu": 0.5"#;

fn asset(rel: &str) -> String {
    root(&format!("assets/{rel}"))
        .to_string_lossy()
        .into_owned()
}

/// `polygrasp batch` with its standard input and output piped to the test.
fn batch_child() -> std::process::Child {
    Command::new(BIN)
        .arg("batch")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap()
}

fn parse(text: &str) -> Result<Scene, String> {
    Scene::from_json(text, &SceneOverrides::default()).map_err(|f| f.error.to_string())
}

/// Item 1: Every float is read correctly rounded: 100,000 hard ones (random bit patterns in (0, 1),
/// written shortest and with 17 and 25 digits, as other languages write them) come back bit
/// for bit, and `s = 0.9999999999999999` is below 1.
#[test]
fn numbers_are_read_exactly() {
    let mut x = 0x243f6a8885a308d3u64;
    let mut checked = 0;
    for _ in 0..100_000 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let s = f64::from_bits(0x3fe0_0000_0000_0000 | (x >> 12)) - 0.5;
        let s = if s <= 0.0 { 0.25 } else { s };
        for text in [format!("{s:?}"), format!("{s:.17e}"), format!("{s:.25}")] {
            let doc = format!("{{{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": {text}}}]}}");
            let scene = parse(&doc).unwrap();
            assert_eq!(scene.contacts[0].s.to_bits(), s.to_bits(), "{text}");
            checked += 1;
        }
    }
    assert_eq!(checked, 300_000);
    let near_one = parse(&format!(
        "{{{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.9999999999999999}}]}}"
    ))
    .unwrap();
    assert!(near_one.contacts[0].s < 1.0);
}

/// Items 2, 3, 5: Only one JSON object is a scene: trailing bytes and arrays are refused; a BOM is
/// not part of the document; a vertex of three numbers is named as such.
#[test]
fn a_scene_is_one_object_and_nothing_after_it() {
    let doc = format!("{{{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.5}}]}}");
    let f = scene_file(
        "hostile-trailing.json",
        &format!("{doc} this is not JSON ]["),
    );
    assert_bad_input(
        &polygrasp(&["check", &f]),
        "trailing characters after the scene: at line 1 column 129",
    );
    let f = scene_file("hostile-array.json", r#"[[[0,0],[4,0],[0,3]], null, 0.5]"#);
    assert_bad_input(
        &polygrasp(&["check", &f]),
        "a scene is a JSON object {\"vertices\": ...}, found an array",
    );
    let f = scene_file("hostile-bom.json", &format!("\u{feff}{doc}"));
    assert_eq!(polygrasp(&["check", &f]).code, 0);
    let f = scene_file(
        "hostile-triple.json",
        r#"{"vertices": [[0,0,0],[4,0],[0,3]]}"#,
    );
    assert_bad_input(
        &polygrasp(&["check", &f]),
        "vertices[0]: expected [x, y], two numbers, at line 1 column 20",
    );
    // In batch, a line holding two scenes is an error record, not the first scene.
    let r = polygrasp_stdin(&["batch"], format!("{doc} {doc}\n{doc}\n").as_bytes());
    let lines: Vec<Value> = r
        .stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    assert!(lines[0]["error"]
        .as_str()
        .unwrap()
        .starts_with("trailing characters after the scene"));
    assert_eq!(lines[1]["status"], "closure");
}

/// Item 4: Every finite scale works or is refused saying the range; no output holds a non-finite
/// number.
#[test]
fn scales_work_from_1e_minus_100_to_1e100_and_beyond_are_refused() {
    let at = |k: f64| {
        format!(
            "{{\"vertices\": [[0,0],[{},0],[0,{}]], \"mu\": 0.5, \"contacts\": [{{\"edge\": 0, \"s\": 0.3}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.6}}]}}",
            4.0 * k,
            3.0 * k
        )
    };
    let unit = polygrasp_stdin(&["batch"], format!("{}\n", at(1.0)).as_bytes());
    let unit: Value = serde_json::from_str(unit.stdout.trim()).unwrap();
    for k in [1e-99, 1e-60, 1e60, 1e99] {
        let r = polygrasp_stdin(&["batch"], format!("{}\n", at(k)).as_bytes());
        let v: Value = serde_json::from_str(r.stdout.trim()).unwrap();
        assert_eq!(v["status"], unit["status"], "{k}");
        let (e, e1) = (
            v["epsilon"].as_f64().unwrap(),
            unit["epsilon"].as_f64().unwrap(),
        );
        assert!((e - e1).abs() < 1e-12, "{k}: {e} vs {e1}");
        let n = v["contacts"][1]["normal"].as_array().unwrap();
        let len = n[0].as_f64().unwrap().hypot(n[1].as_f64().unwrap());
        assert!((len - 1.0).abs() < 1e-15, "{k}: {len}");
    }
    let f = scene_file("hostile-huge.json", &at(1e154));
    assert_bad_input(&polygrasp(&["check", &f]), "vertices[1]: coordinate 4e154 is beyond 1e100 in magnitude: polygrasp works with coordinates up to 1e100 and polygons from 1e-100 to 1e100 across");
    let f = scene_file("hostile-tiny.json", &at(1e-162));
    assert_bad_input(
        &polygrasp(&["check", &f]),
        "vertices: the polygon is 5e-162 across, below 1e-100: polygrasp works with polygons from 1e-100 to 1e100 across (scale the coordinates: every verdict is scale-free)",
    );
    let f = scene_file(
        "hostile-center.json",
        &format!("{{{TRI}, \"center\": [1e308, -1e308]}}"),
    );
    assert_bad_input(
        &polygrasp(&["check", &f, "--contact", "0:0.5"]),
        "center: coordinate 1e308 is beyond 1e100 in magnitude: polygrasp works with coordinates up to 1e100 and polygons from 1e-100 to 1e100 across",
    );
    let grasp = asset("grasps/triangle-midpoints.json");
    assert_bad_input(
        &polygrasp(&["forces", &grasp, "--wrench", "1e308,1e308,1e308"]),
        "--wrench 1e308,1e308,1e308: components must be finite, at most 1e100 in magnitude",
    );
}

/// Item 5: Messages name the flag; a tiny `s` prints in scientific notation.
#[test]
fn messages_name_the_flag_and_tiny_numbers_print_short() {
    let square = asset("grasps/square-four-frictionless.json");
    assert_bad_input(
        &polygrasp(&[
            "check",
            &square,
            "--contact",
            "0:0.1:frictionless",
            "--epsilon",
            "linf",
        ]),
        "--epsilon linf: the L-inf epsilon supports at most 4 contacts, the grasp has 5",
    );
    let f = scene_file("hostile-subnormal.json", &format!("{{{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 5e-324}}, {{\"edge\": 1, \"s\": 0.5}}]}}"));
    let r = polygrasp(&["check", &f]);
    assert!(r.stdout.contains("edge 0  s 5e-324  point"), "{}", r.stdout);
    assert!(r.stdout.lines().all(|l| l.len() < 200));
}

/// Item 6: `batch` echoes each `id` as it was written.
#[test]
fn batch_echoes_ids_verbatim() {
    let scene = format!("{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}]");
    let input = format!(
        "{{\"id\": 12345678901234567890123, {scene}}}\n{{\"id\": 1.50, {scene}}}\n{{\"id\": [1, \"a\"], \"vertices\": 3}}\n"
    );
    let r = polygrasp_stdin(&["batch"], input.as_bytes());
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert!(
        lines[0].starts_with(r#"{"id":12345678901234567890123,"#),
        "{}",
        lines[0]
    );
    assert!(lines[1].starts_with(r#"{"id":1.50,"#), "{}", lines[1]);
    assert!(
        lines[2].starts_with(r#"{"id":[1, "a"],"line":3,"#),
        "{}",
        lines[2]
    );
}

/// Item 7: Validation is a sweep: a comb of 100,000 vertices whose teeth all overlap in x is simple,
/// and one tooth bent across its neighbour is found (the benchmark times both).
#[test]
fn a_comb_of_a_hundred_thousand_vertices_is_validated() {
    let comb = |teeth: usize, bend: Option<usize>| {
        let mut v = vec![[0.0, 0.0], [1.0, 0.0]];
        for i in 0..teeth {
            let y = 4.0 * i as f64;
            let reach = 100.0;
            v.extend([
                [1.0, y + 1.0],
                [reach, y + 1.0],
                [reach, y + 3.0],
                [1.0, y + 3.0],
            ]);
            if Some(i) == bend {
                // The tooth's top edge dips below its bottom edge: they cross.
                let n = v.len();
                v[n - 2] = [reach, y + 0.5];
            }
        }
        v.pop();
        v.extend([[1.0, 4.0 * teeth as f64], [0.0, 4.0 * teeth as f64]]);
        let body: Vec<String> = v.iter().map(|p| format!("[{}, {}]", p[0], p[1])).collect();
        format!("{{\"vertices\": [{}]}}", body.join(","))
    };
    let good = parse(&comb(25_000, None)).unwrap();
    assert_eq!(good.polygon.num_edges(), 100_003);
    let bad = parse(&comb(25_000, Some(12_345))).unwrap_err();
    assert!(
        bad.contains("intersect: the polygon is not simple"),
        "{bad}"
    );
}

/// Item 8: Work too large is refused before it is allocated, naming the flag that bounds it.
#[test]
fn work_too_large_is_refused_with_the_estimate() {
    let tri = asset("objects/equilateral-triangle.json");
    assert_bad_input(
        &polygrasp(&["map", &tri, "--atlas", "--resolution", "100000", "--mu", "0.5"]),
        "--atlas: 3 features at 25 degrees make 7 triples of 100000 x 100000 cells, 70000000000 cells and 70000000000 exact sweeps, more than 20000000 cells or 100000000 sweeps: raise --feature-angle, lower --resolution, or map one triple with --edges",
    );
    let f = scene_file(
        "hostile-2000.json",
        &format!("{{\"vertices\": {}, \"mu\": 0.5}}", ring_vertices(2000)),
    );
    // Features are few on a regular 2000-gon at 25 degrees, but cells of a thousand a side are
    // too many (without --feature-angle the features would be made fewer until they fit).
    assert_bad_input(
        &polygrasp(&["map", &f, "--atlas", "--resolution", "1000", "--feature-angle", "25"]),
        "--atlas: 14 features at 25 degrees make 546 triples of 1000 x 1000 cells, 546000000 cells and 78871000000 exact sweeps, more than 20000000 cells or 100000000 sweeps: raise --feature-angle, lower --resolution, or map one triple with --edges",
    );
    // Size alone is not refused: regions on the 2000-gon answer within their time limit, an
    // anytime answer (every rotation of a regular polygon ties, so the search cannot finish).
    let run = polygrasp(&["regions", &f, "--json", "--time-limit", "1"]);
    // Stopped by its time limit: exit 3, whether or not a region was grown in that second.
    assert_eq!(run.code, 3, "{}", run.stderr);
    let v = run.json();
    assert_eq!(v["complete"], false);
    assert!(v["unsearched_bound"].as_f64().unwrap() >= 0.5 - 1e-9);
}

/// Item 9: A plan on a 1,000-gon ends within its budget of work, saying so.
#[test]
fn a_plan_on_a_thousand_gon_stops_at_its_budget() {
    let f = scene_file(
        "hostile-1000.json",
        &format!("{{\"vertices\": {}, \"mu\": 0.5, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 500, \"s\": 0.5}}, {{\"edge\": 250, \"s\": 0.5}}]}}", ring_vertices(1000)),
    );
    let r = polygrasp(&["plan", &f, "--to", "10:0.5,510:0.5,760:0.5", "--json"]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["found"], false);
    assert_eq!(v["complete"], false);
    assert_eq!(v["stopped_by"], "budget");
    assert!(
        v["reason"]
            .as_str()
            .unwrap()
            .starts_with("the search stopped at its budget ("),
        "{}",
        v["reason"]
    );
}

/// Items 10, 11: Lines and files have one size limit, threads a cap; long lines keep memory bounded
/// under a limit on the address space, and no line is lost.
#[test]
fn sizes_and_threads_are_bounded() {
    assert_bad_input(&polygrasp(&["check", "/dev/zero"]), "/dev/zero: cannot read: the file is larger than 16777216 bytes (16 MiB), the most a scene may be");
    assert_bad_input(
        &polygrasp_stdin(&["batch", "--threads", "100000"], b""),
        "--threads: must be from 1 to 256, got 100000",
    );
    // Forty lines of 15 MB (a scene whose name is long) under a 2 GB address space.
    let name = "x".repeat(15 << 20);
    let line = format!("{{\"name\": \"{name}\", {TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.5}}]}}\n");
    let mut child = Command::new("sh")
        .args([
            "-c",
            &format!("ulimit -v 2000000 && exec {BIN} batch --threads 2"),
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        for _ in 0..40 {
            if stdin.write_all(line.as_bytes()).is_err() {
                break;
            }
        }
    });
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 40);
    assert!(text.lines().all(|l| l.contains("\"status\":\"closure\"")));
}

/// Item 12: A signal during a batch into a pipe ends it between whole lines, with 128 + signal.
#[test]
fn a_signal_ends_a_batch_between_whole_lines() {
    let scene = format!("{{{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.5}}]}}\n");
    for (signal, code) in [("TERM", 143), ("INT", 130)] {
        let mut child = batch_child();
        let mut stdin = child.stdin.take().unwrap();
        let chunk = scene.repeat(2000);
        let feeder = std::thread::spawn(move || {
            for _ in 0..2000 {
                if stdin.write_all(chunk.as_bytes()).is_err() {
                    break;
                }
            }
        });
        let mut stdout = std::io::BufReader::new(child.stdout.take().unwrap());
        let mut first = String::new();
        stdout.read_line(&mut first).unwrap();
        std::thread::sleep(Duration::from_millis(100));
        let killed = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let mut rest = Vec::new();
        std::io::Read::read_to_end(&mut stdout, &mut rest).unwrap();
        let status = child.wait().unwrap();
        let _ = feeder.join();
        assert_eq!(status.code(), Some(code), "{signal}");
        let text = String::from_utf8(rest).unwrap();
        assert!(
            text.is_empty() || text.ends_with('\n'),
            "{signal}: a partial last line"
        );
        for l in text.lines() {
            serde_json::from_str::<Value>(l).unwrap();
        }
    }
}

/// #32 item 3: the same, deterministically. With the test hook `POLYGRASP_TEST_WRITE_PAUSE_MS`
/// the writer announces each release of its lock on standard error and pauses there; the signal
/// is sent in the first such pause, so it lands exactly between the first write and the next.
/// The output is whole lines only if every write is whole lines: a buffer written in two halves
/// with the lock released between them (the bug this guards against) leaves a torn line here on
/// every run, where the random timing of the test above hit that window in none of seven.
#[test]
fn a_signal_between_two_writes_finds_whole_lines() {
    let scene = format!("{{{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.5}}]}}\n");
    // Lines of unequal lengths (ids of 1 to 13 characters), so that no cut by byte count falls
    // between two lines by luck.
    let lines: String = (0..3000)
        .map(|i| {
            let id = format!("{{\"id\": \"{}\", ", "x".repeat(1 + i * 7 % 13));
            scene.replacen('{', &id, 1)
        })
        .collect();
    for (signal, code) in [("TERM", 143), ("INT", 130)] {
        let mut child = Command::new(BIN)
            .args(["batch", "--threads", "1"])
            .env("POLYGRASP_TEST_WRITE_PAUSE_MS", "400")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdin = child.stdin.take().unwrap();
        let input = lines.clone();
        let feeder = std::thread::spawn(move || {
            let _ = stdin.write_all(input.as_bytes());
        });
        let stdout = child.stdout.take().unwrap();
        let reader = std::thread::spawn(move || {
            let mut all = Vec::new();
            std::io::Read::read_to_end(&mut std::io::BufReader::new(stdout), &mut all).unwrap();
            all
        });
        let mut stderr = std::io::BufReader::new(child.stderr.take().unwrap());
        loop {
            let mut line = String::new();
            let read = stderr.read_line(&mut line).unwrap();
            assert!(read > 0, "no pause announced");
            if line.contains("paused after a write") {
                break;
            }
        }
        let killed = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let status = child.wait().unwrap();
        let out = reader.join().unwrap();
        drop(feeder);
        assert_eq!(status.code(), Some(code), "{signal}");
        let text = String::from_utf8(out).unwrap();
        let tail = &text[text.len().saturating_sub(80)..];
        assert!(
            !text.is_empty(),
            "{signal}: nothing written before the signal"
        );
        assert!(
            text.ends_with('\n'),
            "{signal}: a partial last line: {tail:?}"
        );
        for l in text.lines() {
            serde_json::from_str::<Value>(l).unwrap();
        }
    }
}

/// Item 13: A script that writes one scene and waits gets its answer at once, not when input ends.
#[test]
fn batch_answers_a_line_while_its_input_stays_open() {
    let mut child = batch_child();
    let mut stdin = child.stdin.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    let stdout = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            if tx.send(line.unwrap()).is_err() {
                break;
            }
        }
    });
    for id in 0..3 {
        writeln!(
            stdin,
            "{{\"id\": {id}, {TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}]}}"
        )
        .unwrap();
        stdin.flush().unwrap();
        let answer = rx
            .recv_timeout(Duration::from_secs(20))
            .expect("an answer while the input is open");
        assert!(answer.starts_with(&format!("{{\"id\":{id},")), "{answer}");
    }
    drop(stdin);
    assert!(child.wait().unwrap().success());
}

/// Item 14: With `--json` and `-o`, standard output is the JSON document alone.
#[test]
fn json_with_a_figure_is_json_alone() {
    let svg = scene_file("hostile-figure.svg", "");
    for args in [
        vec![
            "map".to_string(),
            asset("grasps/wedge-20-fnn.json"),
            "--json".into(),
            "-o".into(),
            svg.clone(),
        ],
        vec![
            "regions".to_string(),
            asset("grasps/hexagon-three.json"),
            "--edges".into(),
            "0,2,4".into(),
            "--json".into(),
            "-o".into(),
            svg.clone(),
        ],
        vec![
            "plan".to_string(),
            asset("grasps/hexagon-antipodal.json"),
            "--to".into(),
            "0:0.5,4:0.5,3:0.3".into(),
            "--json".into(),
            "-o".into(),
            svg.clone(),
        ],
    ] {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let r = polygrasp(&args);
        assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
        serde_json::from_str::<Value>(&r.stdout)
            .unwrap_or_else(|e| panic!("{args:?}: {e}: {}", r.stdout));
        assert!(r.stderr.contains("polygrasp: wrote "));
    }
}

/// #31: `sample` ends quietly only on a closed pipe; any other write error (a full disk:
/// `/dev/full` answers every write with ENOSPC) is exit 2 with the error on one line, as every
/// other verb does.
#[cfg(target_os = "linux")]
#[test]
fn sample_on_a_full_disk_is_an_error_and_a_closed_pipe_is_not() {
    let hexagon = root("assets/objects/hexagon.json").display().to_string();
    for extra in [&[][..], &["--json"][..]] {
        let out = Command::new(BIN)
            .args(["sample", &hexagon, "--mu", "0.5", "-n", "100"])
            .args(extra)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{extra:?}");
        assert_eq!(
            String::from_utf8(out.stderr).unwrap(),
            "polygrasp: stdout: No space left on device (os error 28)\n"
        );
    }
    // A reader that takes one line and goes: exit 0, nothing on stderr.
    let mut child = Command::new(BIN)
        .args(["sample", &hexagon, "--mu", "0.5", "-n", "1000000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8(out.stderr).unwrap(), "");
}

/// #31: `--max-tries 1` makes one try (not a chunk of them) and says the budget ran out.
#[test]
fn sample_max_tries_is_exact_on_the_command_line() {
    let hexagon = root("assets/objects/hexagon.json").display().to_string();
    let r = polygrasp(&[
        "sample",
        &hexagon,
        "--mu",
        "0.5",
        "-n",
        "5",
        "--max-tries",
        "1",
        "--json",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(
        (v["tried"].as_u64(), v["complete"].as_bool()),
        (Some(1), Some(false))
    );
    assert_eq!(
        r.stderr,
        format!(
            "polygrasp: --max-tries 1: the tries ran out with {} of 5 placements (1 tried)\n",
            v["accepted"]
        )
    );
}

/// #31: `best` with the largest box budget and a gap it can never reach, under a 1 GB
/// address-space limit: the queue is bounded in bytes (256 MiB, grown by halves, never doubled),
/// so the search stops there, incomplete (exit 3, with its best grasp and a note naming the
/// queue's limit), where it grew a 2.5 GB heap and aborted. The gap is echoed as given.
#[cfg(unix)]
#[test]
fn best_with_the_largest_budget_stays_within_a_gigabyte() {
    let gear = root("assets/objects/gear-32.json").display().to_string();
    let out = Command::new("sh")
        .args([
            "-c",
            &format!(
                "ulimit -v 1000000 && exec {BIN} best {gear} --mu 0.5 --max-boxes 50000000 --gap 1e-300 --time-limit 60"
            ),
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.starts_with("polygrasp: note: the queue's limit (1973790 boxes, 256 MiB, or the memory for them) ended the search before the gap 1e-300; the bound reached is "),
        "{stderr}"
    );
    assert!(String::from_utf8(out.stdout)
        .unwrap()
        .starts_with("best grasp"));
}

/// #31: a tiny or huge number given to a flag is echoed in messages as given (`1e-300`), not
/// as hundreds of digits.
#[test]
fn tiny_and_huge_numbers_are_echoed_short() {
    let hexagon = root("assets/objects/hexagon.json").display().to_string();
    for (flag, message) in [
        ("--finger-radius=-1e-300", "--finger-radius -1e-300: must be a finite number >= 0, got -1e-300"),
        ("--finger-radius=1e300", "--finger-radius 1e300: 1e300 is larger than the object (its bounding box's diagonal is 2.645751)"),
        ("--min-spacing=-1e-300", "--min-spacing -1e-300: must be a finite number >= 0, got -1e-300"),
        ("--min-epsilon=-1e-300", "--min-epsilon -1e-300: must be a finite number >= 0, got -1e-300"),
    ] {
        assert_bad_input(&polygrasp(&["sample", &hexagon, "--mu", "0.5", "-n", "1", flag]), message);
    }
    assert_bad_input(
        &polygrasp(&["best", &hexagon, "--mu", "0.5", "--gap=-1e-300"]),
        "--gap: must be a finite number > 0, got -1e-300",
    );
    let r = polygrasp(&[
        "sample",
        &hexagon,
        "--mu",
        "0.5",
        "-n",
        "1",
        "--finger-radius",
        "1e-300",
    ]);
    assert!(
        r.stdout.starts_with("1 placements of FFF (mu 0.5) on hexagon, uniform by arc length given closure, disc fingers of radius 1e-300\n"),
        "{}",
        r.stdout
    );
}

/// #31: a map figure of more rows than it can draw is refused before the map is computed
/// (where `--resolution 100000 -o x.pdf` did all the work, then failed in the renderer naming
/// no flag, and aborted under 1 GB); the map itself at that resolution is still given.
#[test]
fn a_map_figure_too_large_to_draw_is_refused_first() {
    let grasp = root("assets/grasps/hexagon-three.json")
        .display()
        .to_string();
    let out = std::env::temp_dir().join("polygrasp-hostile-map.pdf");
    let out = out.display().to_string();
    for format in ["pdf", "png", "svg"] {
        let path = out.replace(".pdf", &format!(".{format}"));
        let r = polygrasp(&["map", &grasp, "--resolution", "100000", "-o", &path]);
        assert_bad_input(&r, "--resolution 100000: a map figure (-o) draws at most 10000 rows (each far below a pixel beyond that); ask for fewer, or leave -o out for the map itself");
        assert!(!std::path::Path::new(&path).exists());
    }
    let r = polygrasp(&["map", &grasp, "--resolution", "10000", "-o", &out]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(std::fs::metadata(&out).unwrap().len() > 1000);
    let _ = std::fs::remove_file(&out);
}

/// #31: a long search off a terminal says how far it is, a line every `POLYGRASP_PROGRESS_EVERY`
/// seconds (10 by default), and nothing else on stderr but its closing note: five fingers on a
/// 16-gon, C(20, 5) = 15,504 choices of edges (with repetition), stopped by its time limit.
#[test]
fn a_long_search_off_a_terminal_reports_progress() {
    let ring = ring_vertices(16);
    let f = scene_file(
        "ring16.json",
        &format!("{{\"vertices\": {ring}, \"mu\": 0.5}}"),
    );
    let out = Command::new(BIN)
        .args([
            "regions",
            &f,
            "--models",
            "FFFFF",
            "--json",
            "--time-limit",
            "2",
        ])
        .env("POLYGRASP_PROGRESS_EVERY", "0.5")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
    let stderr = String::from_utf8(out.stderr).unwrap();
    let progress: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with("polygrasp: progress: "))
        .collect();
    assert!(progress.len() >= 2, "{stderr}");
    for line in &progress {
        let rest = line.strip_prefix("polygrasp: progress: ").unwrap();
        let (count, tail) = rest.split_once('/').unwrap();
        assert!(count.parse::<usize>().is_ok(), "{line}");
        assert!(tail.starts_with("15504 edge choices after "), "{line}");
        assert!(tail.ends_with(" s"), "{line}");
    }
}

/// #31: a line of exactly 16 MiB is read whether it ends in `\n` or `\r\n` (the line ending does
/// not count), one byte more is too long; and the error record of a line too long keeps the id
/// the line begins with, as every other error record does.
#[test]
fn batch_lines_at_the_limit_and_the_ids_of_those_beyond() {
    const MAX: usize = 16 << 20;
    let scene = format!("{TRI}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.5}}]}}");
    let line = |n: usize, id: &str| {
        let head = format!("{{\"id\": {id}, \"name\": \"");
        let tail = format!("\", {scene}");
        format!("{head}{}{tail}", "x".repeat(n - head.len() - tail.len()))
    };
    let exact = line(MAX, "\"a\"");
    assert_eq!(exact.len(), MAX);
    let input = format!(
        "{exact}\r\n{exact}\n{}\r\n{}\n",
        line(MAX + 1, "42"),
        line(MAX + 5, "{\"k\": [1, 2]}")
    );
    let r = polygrasp_stdin(&["batch", "--fields", "id,status"], input.as_bytes());
    assert_eq!(r.stderr, "");
    assert_eq!(
        r.stdout,
        concat!(
            "{\"id\":\"a\",\"status\":\"closure\"}\n",
            "{\"id\":\"a\",\"status\":\"closure\"}\n",
            "{\"id\":42,\"line\":3,\"error\":\"line is longer than 16777216 bytes\"}\n",
            "{\"id\":{\"k\": [1, 2]},\"line\":4,\"error\":\"line is longer than 16777216 bytes\"}\n",
        )
    );
}

/// #31: `manpages` writes every page or none: a page that cannot be written (here a directory
/// stands where it goes) is named, and no other page is left behind; the pages say what exit 3
/// means.
#[test]
fn manpages_write_every_page_or_none() {
    let dir = std::env::temp_dir().join(format!("polygrasp-man-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("polygrasp-check.1")).unwrap();
    let r = polygrasp(&["manpages", dir.to_str().unwrap()]);
    let blocked = dir.join("polygrasp-check.1");
    assert_bad_input(
        &r,
        &format!(
            "{}: cannot write: Is a directory (os error 21)",
            blocked.display()
        ),
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, [std::ffi::OsString::from("polygrasp-check.1")]);
    std::fs::remove_dir(&blocked).unwrap();
    let r = polygrasp(&["manpages", dir.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let best = std::fs::read_to_string(dir.join("polygrasp-best.1")).unwrap();
    assert!(
        best.contains(".TP\n3\nThe work stopped at a budget or a time limit"),
        "{best}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
