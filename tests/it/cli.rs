//! End-to-end tests of the `polygrasp` command line: verdicts, outputs, exit codes, errors.

use crate::util::{assert_bad_input, polygrasp, polygrasp_stdin, root, scene_file};
use serde_json::Value;

fn asset(rel: &str) -> String {
    root(&format!("assets/{rel}"))
        .to_string_lossy()
        .into_owned()
}

#[test]
fn check_prints_the_verdict_and_exits_zero_on_closure() {
    let r = polygrasp(&["check", &asset("grasps/triangle-midpoints.json")]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r
        .stdout
        .starts_with("equilateral triangle, midpoints, finger 1 frictional: closure\n"));
    assert!(r
        .stdout
        .contains("normal-force-focus, focus (0.500000, 0.288675)"));
}

#[test]
fn check_exits_one_without_closure() {
    let r = polygrasp(&[
        "check",
        &asset("grasps/triangle-midpoints-frictionless.json"),
    ]);
    assert_eq!(r.code, 1);
    assert!(r.stdout.contains(": no-closure\n"));
}

#[test]
fn check_json_carries_the_contract_fields() {
    let r = polygrasp(&["check", &asset("grasps/triangle-midpoints.json"), "--json"]);
    assert_eq!(r.code, 0);
    let v: Value = r.json();
    assert_eq!(v["status"], "closure");
    assert_eq!(v["closure"], true);
    assert_eq!(v["method"], "hull");
    assert_eq!(v["configuration"], "normal-force-focus");
    assert!(v["epsilon"].as_f64().unwrap() > 0.0);
    let c = &v["contacts"][1];
    assert_eq!(c["edge"], 1);
    assert_eq!(c["s"], 0.5);
    assert_eq!(c["model"], "frictionless");
    assert_eq!(c["mu"], Value::Null);
    // Edge 1 runs (1,0) -> (0.5, sqrt3/2): its midpoint and inward normal (-sqrt3/2, -1/2).
    let h = 3f64.sqrt() / 2.0;
    let close = |v: &Value, x: f64| (v.as_f64().unwrap() - x).abs() < 1e-12;
    assert!(close(&c["point"][0], 0.75) && close(&c["point"][1], h / 2.0));
    assert!(close(&c["normal"][0], -h) && close(&c["normal"][1], -0.5));
    assert_eq!(v["contacts"][0]["mu"], 0.2);
}

#[test]
fn contacts_from_flags_follow_the_files_and_take_prefixes() {
    // The bare square plus four frictionless fingers given on the command line.
    let r = polygrasp(&[
        "check",
        &asset("objects/unit-square.json"),
        "--contact",
        "0:0.25:frictionl",
        "--contact",
        "1:0.75:frictionless",
        "--contact",
        "2:0.25:frictionle",
        "--contact",
        "3:0.75:frictionless",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["configuration"], Value::Null);
    assert!((v["epsilon"].as_f64().unwrap() - 1.0 / (2.0 * 3f64.sqrt())).abs() < 1e-12);
    // --mu supplies the default coefficient for frictional flags.
    let r = polygrasp(&[
        "check",
        &asset("objects/rectangle-2x1.json"),
        "--contact",
        "1:0.5",
        "--contact",
        "3:0.5",
        "--mu",
        "0.3",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn linf_epsilon_is_at_least_l1() {
    let get = |metric: &str| {
        let r = polygrasp(&[
            "check",
            &asset("grasps/hexagon-three.json"),
            "--json",
            "--epsilon",
            metric,
        ]);
        let v: Value = r.json();
        assert_eq!(v["epsilon_metric"], metric);
        v["epsilon"].as_f64().unwrap()
    };
    let (l1, linf) = (get("l1"), get("linf"));
    // The L-inf grasp wrench space contains the L1 one.
    assert!(linf >= l1 - 1e-12 && l1 > 0.0, "{l1} {linf}");
}

#[test]
fn a_clockwise_polygon_keeps_the_files_edges() {
    // Edge 0 runs up from (0, 0) to (0, 1), edge 2 down from (1, 1) to (1, 0), as listed.
    let f = scene_file(
        "cw.json",
        r#"{"vertices": [[0,0],[0,1],[1,1],[1,0]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.25}, {"edge": 2, "s": 0.75}]}"#,
    );
    let r = polygrasp(&["check", &f]);
    assert_eq!(r.code, 0);
    assert!(
        r.stdout
            .contains("1  edge 0  s 0.25  point (0.000000, 0.250000)  normal (1.000000, 0.000000)"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout.contains(
            "2  edge 2  s 0.75  point (1.000000, 0.250000)  normal (-1.000000, 0.000000)"
        ),
        "{}",
        r.stdout
    );
    assert!(!r.stdout.contains("note"));
}

#[test]
fn every_bad_input_is_one_line_and_exit_two() {
    let tri = r#""vertices": [[0,0],[4,0],[0,3]]"#;
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "malformed",
            "{\"vertices\": [[0,0],".into(),
            "vertices: malformed JSON: EOF while parsing a value at line 1 column 20",
        ),
        (
            "unknown",
            format!("{{{tri}, \"colour\": 3}}"),
            "colour: unknown field `colour`, expected one of `name`, `id`, `vertices`, `center`, `mu`, `contacts`, `simplified` at line 1 column 42",
        ),
        ("missing", "{\"mu\": 1}".into(), "missing field `vertices` at line 1 column 9"),
        (
            "nan",
            "{\"vertices\": [[0,0],[NaN,0],[0,1]]}".into(),
            "vertices[1][0]: malformed JSON: expected value at line 1 column 22",
        ),
        (
            "inf",
            "{\"vertices\": [[0,0],[1e400,0],[0,1]]}".into(),
            "vertices[1][0]: number is not finite (out of the range of f64) at line 1 column 26",
        ),
        (
            "two",
            "{\"vertices\": [[0,0],[1,0]]}".into(),
            "vertices: at least 3 vertices are needed, found 2",
        ),
        (
            "bowtie",
            "{\"vertices\": [[0,0],[1,1],[1,0],[0,1]]}".into(),
            "vertices: edges 0 and 2 intersect: the polygon is not simple",
        ),
        (
            "zero-edge",
            "{\"vertices\": [[0,0],[1,0],[1,0],[0,1]]}".into(),
            "vertices: edge 1 has zero length (vertices 1 and 2 coincide)",
        ),
        (
            "flat",
            "{\"vertices\": [[0,0],[1,0],[2,0],[1,0.0000000000000000001]]}".into(),
            "vertices: the polygon has zero area",
        ),
        (
            "edge",
            format!("{{{tri}, \"mu\": 1, \"contacts\": [{{\"edge\": 3, \"s\": 0.5}}]}}"),
            "contacts[0].edge: edge 3 is out of range: the polygon has 3 edges (0 to 2)",
        ),
        (
            "s-out",
            format!("{{{tri}, \"mu\": 1, \"contacts\": [{{\"edge\": 0, \"s\": -0.5}}]}}"),
            "contacts[0].s: s = -0.5 is outside (0, 1)",
        ),
        (
            "s-vertex",
            format!("{{{tri}, \"mu\": 1, \"contacts\": [{{\"edge\": 0, \"s\": 0}}]}}"),
            "contacts[0].s: s = 0 is at a vertex, where there is no normal; give s strictly inside (0, 1)",
        ),
        (
            "mu-zero",
            format!("{{{tri}, \"mu\": 0}}"),
            "mu: must be a finite number from 1e-6 to 1e6, got 0",
        ),
        (
            "mu-neg",
            format!("{{{tri}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5, \"mu\": -2}}]}}"),
            "contacts[0].mu: must be a finite number from 1e-6 to 1e6, got -2",
        ),
        (
            "no-mu",
            format!("{{{tri}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}]}}"),
            "contacts[0]: frictional contact has no mu: give the contact's mu, the scene's mu, or --mu",
        ),
        (
            "model",
            format!(
                "{{{tri}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5, \"model\": \"rubber\"}}]}}"
            ),
            "contacts[0].model: unknown model 'rubber' (frictional or frictionless)",
        ),
        (
            "no-contacts",
            format!("{{{tri}}}"),
            "contacts: the scene has no contacts: give them in the file or with --contact",
        ),
    ];
    for (name, text, needle) in cases {
        let f = scene_file(&format!("{name}.json"), &text);
        let r = polygrasp(&["check", &f]);
        assert_bad_input(&r, needle);
        // The whole line: the program, the file, then the message.
        assert_eq!(r.stderr, format!("polygrasp: {f}: {needle}\n"), "{name}");
    }
    let tri_file = scene_file("good.json", &format!("{{{tri}, \"mu\": 0.5}}"));
    for (flags, needle) in [
        (
            vec!["--contact", "0"],
            "--contact 0: expected EDGE:S[:MODEL[:MU]], e.g. 0:0.5:frictionless",
        ),
        (
            vec!["--contact", "0:x"],
            "--contact 0:x: S must be a number, got 'x'",
        ),
        (
            vec!["--contact", "0:0.5:fr"],
            "--contact 0:0.5:fr: model 'fr' is ambiguous: frictional or frictionless",
        ),
        (
            vec!["--contact", "7:0.5"],
            "--contact 7:0.5: edge 7 is out of range: the polygon has 3 edges (0 to 2)",
        ),
        (
            vec!["--contact", "0:1"],
            "--contact 0:1: s = 1 is at a vertex, where there is no normal; give s strictly inside (0, 1)",
        ),
        (
            vec!["--mu", "-1", "--contact", "0:0.5"],
            "--mu: must be a finite number from 1e-6 to 1e6, got -1",
        ),
        (vec!["--mu", "abc"], "invalid value 'abc' for '--mu <MU>': invalid float literal (see polygrasp --help)"),
        (
            vec!["--method", "lp"],
            "invalid value 'lp' for '--method <METHOD>' (see polygrasp --help)",
        ),
        (vec!["--frobnicate"], "unexpected argument '--frobnicate' found (see polygrasp --help)"),
    ] {
        let mut args = vec!["check", tri_file.as_str()];
        args.extend(flags);
        let r = polygrasp(&args);
        assert_bad_input(&r, needle);
        // The whole line.
        assert_eq!(r.stderr, format!("polygrasp: {needle}\n"));
    }
    assert_bad_input(
        &polygrasp(&["check", "/nonexistent/scene.json"]),
        "/nonexistent/scene.json: cannot read: No such file or directory (os error 2)",
    );
    assert_bad_input(
        &polygrasp(&["batch", "--threads", "0"]),
        "--threads: must be from 1 to 256, got 0",
    );
}

const SQUARE_LINE: &str = r#"{"id": ID, "vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.5}, {"edge": 2, "s": 0.5}]}"#;

#[test]
fn batch_answers_every_line_in_order_and_loses_none() {
    let mut input = String::new();
    let mut expect_error = Vec::new();
    for i in 0..20_000 {
        let line = match i % 7 {
            3 => "{\"id\": 1, \"vertices\": [[0,0],".to_string(),
            5 => String::new(),
            6 => format!("{{\"id\": {i}, \"vertices\": [[0,0],[1,0],[1,1],[0,1]], \"contacts\": [{{\"edge\": 9, \"s\": 0.5, \"mu\": 1}}]}}"),
            _ => SQUARE_LINE.replace("ID", &i.to_string()),
        };
        expect_error.push(matches!(i % 7, 3 | 5 | 6));
        input.push_str(&line);
        input.push('\n');
    }
    let r = polygrasp_stdin(&["batch", "--threads", "2"], input.as_bytes());
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stderr.is_empty(), "{}", r.stderr);
    let out: Vec<&str> = r.stdout.lines().collect();
    assert_eq!(out.len(), 20_000);
    for (i, line) in out.iter().enumerate() {
        let v: Value = serde_json::from_str(line).unwrap();
        if expect_error[i] {
            assert_eq!(v["line"], i as u64 + 1, "{line}");
            assert!(v["error"].is_string());
            if i % 7 == 6 {
                assert_eq!(v["id"], i as u64);
                assert_eq!(
                    v["error"],
                    "contacts[0].edge: edge 9 is out of range: the polygon has 4 edges (0 to 3)"
                );
            }
        } else {
            assert_eq!(v["id"], i as u64, "{line}");
            assert_eq!(v["status"], "closure");
        }
    }
}

/// `--fields`: each answer line is the full line's chosen fields, in the order named (absent
/// optional ones left out), the error lines unchanged; `critical_mu` is computed when named.
#[test]
fn batch_fields_are_the_full_lines_chosen_fields() {
    let mut input = String::new();
    for i in 0..300 {
        let line = match i % 5 {
            4 => "{\"id\": 1, \"vertices\": [[0,0],".to_string(),
            _ => SQUARE_LINE.replace("ID", &i.to_string()),
        };
        input.push_str(&line);
        input.push('\n');
    }
    let full = polygrasp_stdin(&["batch", "--critical-mu"], input.as_bytes());
    let fields = ["epsilon", "id", "critical_mu", "boundary_reason", "status"];
    let short = polygrasp_stdin(&["batch", "--fields", &fields.join(",")], input.as_bytes());
    assert_eq!(short.code, 0, "{}", short.stderr);
    let (full, short): (Vec<&str>, Vec<&str>) = (
        full.stdout.lines().collect(),
        short.stdout.lines().collect(),
    );
    assert_eq!(full.len(), 300);
    assert_eq!(short.len(), 300);
    for (f, s) in full.iter().zip(&short) {
        let f: serde_json::Map<String, Value> = serde_json::from_str(f).unwrap();
        if f.contains_key("error") {
            assert_eq!(serde_json::from_str::<Value>(s).unwrap(), Value::Object(f));
            continue;
        }
        let mut want = serde_json::Map::new();
        for k in fields {
            if let Some(v) = f.get(k) {
                want.insert(k.to_string(), v.clone());
            }
        }
        let got: serde_json::Map<String, Value> = serde_json::from_str(s).unwrap();
        assert_eq!(got, want);
        // In the order named (the map above sorts its keys: read the line itself).
        let at: Vec<usize> = fields
            .iter()
            .filter(|k| want.contains_key(**k))
            .map(|k| s.find(&format!("\"{k}\":")).unwrap())
            .collect();
        assert!(at.windows(2).all(|w| w[0] < w[1]), "{s}");
    }
    assert_bad_input(
        &polygrasp_stdin(&["batch", "--fields", "id,colour"], b""),
        "--fields id,colour: 'colour' is not a field of an answer line: use id, name, status, closure, boundary_reason, epsilon, epsilon_metric, configuration, focus, method, center, rho, contacts, critical_mu, metrics",
    );
    assert_bad_input(
        &polygrasp_stdin(&["batch", "--fields", "id,id"], b""),
        "--fields id,id: 'id' is named twice",
    );
}

#[test]
fn batch_ends_quietly_when_stdout_closes() {
    use std::io::{BufRead, BufReader, Write};
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_polygrasp"))
        .args(["batch"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let line = SQUARE_LINE.replace("ID", "0");
        for _ in 0..200_000 {
            if writeln!(stdin, "{line}").is_err() {
                break;
            }
        }
    });
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut first = String::new();
    stdout.read_line(&mut first).unwrap();
    assert!(first.contains("\"closure\""));
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn slide_reports_the_exact_interval_and_the_papers_segment() {
    let r = polygrasp(&[
        "slide",
        &asset("grasps/wedge-20-fnn.json"),
        "--finger",
        "3",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["finger"], 3);
    assert_eq!(v["edge"], 2);
    assert_eq!(v["model"], "frictionless");
    // Finger 1 frictional (mu 0.5) at s = 0.3 of the base, finger 2 at 0.7, phi = 20 degrees:
    // the interval runs from E to A, with |AE| = (1 - tan 20° / 0.5) |AC| (eq. 20), and A, C at
    // s = 0.7 and 0.3 of edge 2 (edge 2 has length 3 cos 20°, the base 3).
    let iv = &v["intervals"][0];
    let tan = 20f64.to_radians().tan();
    let s_e = 0.7 - (1.0 - tan / 0.5) * 0.4;
    assert!((iv[0].as_f64().unwrap() - s_e).abs() < 1e-12, "{iv}");
    assert!((iv[1].as_f64().unwrap() - 0.7).abs() < 1e-12, "{iv}");
    // The paper's AE, from eq. (20), and the exact interval, from determinant roots, agree.
    for k in 0..2 {
        let d = v["segments"]["AE"][k].as_f64().unwrap() - iv[k].as_f64().unwrap();
        assert!(d.abs() < 1e-12, "{}", v["segments"]);
    }
    assert_eq!(v["segments"]["BD"], Value::Null);
    assert_eq!(v["paper"]["combination"], "FNN");
    assert_eq!(v["paper"]["region"][0]["verdict"], "exact");
    // Frictional finger 3 instead: the strip BD between the perpendiculars through the contacts.
    let r = polygrasp(&[
        "slide",
        &asset("grasps/wedge-20-fnn.json"),
        "--finger",
        "3",
        "--model",
        "frictiona",
        "--json",
    ]);
    let v: Value = r.json();
    assert_eq!(v["mu"], 0.5);
    assert_eq!(v["paper"]["combination"], "FNF");
    // Text output names the paper's points.
    let r = polygrasp(&["slide", &asset("grasps/wedge-20-fnn.json"), "--finger", "3"]);
    assert!(
        r.stdout
            .contains("region AE    s 0.591176187 .. 0.700000000  exact"),
        "{}",
        r.stdout
    );
}

#[test]
fn slide_sets_the_papers_one_force_regions_beside_the_exact_set() {
    // L-shape: fingers 1 and 2 frictional and aligned across (opposite normals), finger 3
    // frictionless on the right edge. No single term of (A.4) holds, but the two-finger grasp of
    // eq. (37) does, wherever finger 3 is: the exact set is the whole edge.
    let r = polygrasp(&[
        "slide",
        &asset("grasps/l-shape-three.json"),
        "--finger",
        "3",
        "--json",
    ]);
    let v: Value = r.json();
    assert_eq!(v["intervals"], serde_json::json!([[0.0, 1.0]]));
    let terms = v["terms"].as_array().unwrap();
    let two = terms
        .iter()
        .find(|t| t["name"] == "two-finger grasp (37), fingers 1 and 2")
        .unwrap();
    assert_eq!(two["verdicts"], serde_json::json!(["exact"]));
    assert!(terms
        .iter()
        .filter(|t| t["name"].as_str().unwrap().starts_with("one term"))
        .all(|t| t["intervals"] == serde_json::json!([])));
}

#[test]
fn slide_refuses_bad_fingers_models_and_grasps() {
    let g = asset("grasps/wedge-20-fnn.json");
    assert_bad_input(
        &polygrasp(&["slide", &g, "--finger", "4"]),
        "--finger: must be from 1 to 3 (the scene's fingers), got 4",
    );
    assert_bad_input(
        &polygrasp(&["slide", &g, "--finger", "0"]),
        "--finger: must be from 1 to 5, got 0",
    );
    assert_bad_input(
        &polygrasp(&["slide", &g, "--finger", "x"]),
        "invalid value 'x' for '--finger <N>': invalid digit found in string (see polygrasp --help)",
    );
    assert_bad_input(
        &polygrasp(&["slide", &g, "--finger", "1", "--model", "glue"]),
        "--model: unknown model 'glue' (frictional or frictionless)",
    );
    // Four fingers slide; six are more than a hand.
    let four = polygrasp(&[
        "slide",
        &asset("grasps/square-four-frictionless.json"),
        "--finger",
        "4",
        "--json",
    ]);
    assert_eq!(four.code, 0, "{}", four.stderr);
    assert_bad_input(
        &polygrasp(&[
            "slide",
            &asset("grasps/hexagon-three.json"),
            "--finger",
            "1",
            "--contact",
            "0:0.2",
            "--contact",
            "1:0.2",
            "--contact",
            "2:0.2",
        ]),
        "contacts: slide takes grasps of 2 to 5 contacts, the scene has 6",
    );
    assert_bad_input(
        &polygrasp(&[
            "slide",
            &asset("grasps/triangle-midpoints-frictionless.json"),
            "--finger",
            "2",
            "--model",
            "frictional",
        ]),
        "--model frictional: finger 2 has no mu: give --mu or the scene's mu",
    );
}

/// Four fingers, fingers 1 and 3 mapped, 2 and 4 fixed: each row is `slide`'s set of finger 3
/// with finger 1 moved to the row's place; the JSON names the fingers and the fixed places.
#[test]
fn a_four_finger_map_row_is_the_slide_set_of_its_second_finger() {
    let scene = r#"{"vertices": [[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]], "mu": 0.4,
        "contacts": [{"edge": 0, "s": 0.3}, {"edge": 1, "s": 0.5}, {"edge": 4, "s": 0.6}, {"edge": 5, "s": 0.5, "model": "frictionless"}]}"#;
    let f = scene_file("four.json", scene);
    let args = [
        "map",
        &f,
        "--fingers",
        "1,3",
        "--edges",
        "0,3",
        "--resolution",
        "8",
    ];
    let r = polygrasp(&[&args[..], &["--json"]].concat());
    assert_eq!(r.code, 0, "{}", r.stderr);
    let map: Value = r.json();
    assert_eq!(map["fingers"], serde_json::json!([1, 3]));
    assert_eq!(map["edges"], serde_json::json!([0, 1, 3, 5]));
    assert_eq!(map["s"][1], 0.5);
    assert!(map.get("s1").is_none());
    let mut with_closure = 0;
    for row in map["rows"].as_array().unwrap() {
        let s = row["s2"].as_f64().unwrap();
        let moved = scene
            .replace(
                r#"{"edge": 0, "s": 0.3}"#,
                &format!(r#"{{"edge": 0, "s": {s}}}"#),
            )
            .replace(r#"{"edge": 4, "s": 0.6}"#, r#"{"edge": 3, "s": 0.5}"#);
        let g = scene_file("four-moved.json", &moved);
        let sl: Value = polygrasp(&["slide", &g, "--finger", "3", "--json"]).json();
        assert_eq!(row["intervals"], sl["intervals"], "row at s {s}");
        with_closure += usize::from(!sl["intervals"].as_array().unwrap().is_empty());
    }
    assert!(with_closure > 0);
    let text = polygrasp(&args);
    assert!(text.stdout.starts_with("map: finger 2 on edge 1 at s 0.5, finger 4 on edge 5 at s 0.5, finger 1 over edge 0, finger 3 over edge 3 (exact)"), "{}", text.stdout);
}

#[test]
fn each_map_row_is_the_exact_slide_set_at_that_position() {
    let g = asset("grasps/wedge-20-fnn.json");
    let r = polygrasp(&["map", &g, "--edges", "0,2", "--resolution", "50", "--json"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let map: Value = r.json();
    assert_eq!(map["rows"].as_array().unwrap().len(), 50);
    assert_eq!(map["edges"], serde_json::json!([0, 0, 2]));
    let mut measure = 0.0;
    for i in [0usize, 17, 31, 49] {
        let row = &map["rows"][i];
        let s2 = row["s2"].as_f64().unwrap();
        assert!((s2 - (i as f64 + 0.5) / 50.0).abs() < 1e-15);
        // The same grasp with finger 2 moved there, finger 3 slid by `slide`.
        let f = scene_file(
            &format!("row{i}.json"),
            &format!(
                r#"{{"vertices": [[0,0],[3,0],[2.6490666646784, 0.96418141452981]], "mu": 0.5, "contacts": [{{"edge":0,"s":0.3,"model":"frictional"}},{{"edge":0,"s":{s2},"model":"frictionless"}},{{"edge":2,"s":0.6,"model":"frictionless"}}]}}"#
            ),
        );
        let sl: Value = polygrasp(&["slide", &f, "--finger", "3", "--json"]).json();
        let (a, b) = (
            row["intervals"].as_array().unwrap(),
            sl["intervals"].as_array().unwrap(),
        );
        assert_eq!(a.len(), b.len(), "row {i}: {a:?} vs {b:?}");
        for (x, y) in a.iter().zip(b) {
            for k in 0..2 {
                assert!(
                    (x[k].as_f64().unwrap() - y[k].as_f64().unwrap()).abs() < 1e-9,
                    "row {i}"
                );
            }
        }
        measure += a
            .iter()
            .map(|iv| iv[1].as_f64().unwrap() - iv[0].as_f64().unwrap())
            .sum::<f64>();
    }
    assert!(measure > 0.0);
    let out = scene_file("map.svg", "");
    let r = polygrasp(&[
        "map",
        &g,
        "--edges",
        "0,2",
        "--resolution",
        "20",
        "-o",
        &out,
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("s3: finger 3 on edge 2 (exact)"));
}

#[test]
fn the_atlas_covers_every_edge_triple() {
    // All frictionless: three frictionless fingers never hold, on any triple.
    let f = scene_file(
        "square-nnn.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "contacts": [{"edge":0,"s":0.5,"model":"frictionless"},{"edge":1,"s":0.5,"model":"frictionless"},{"edge":2,"s":0.5,"model":"frictionless"}]}"#,
    );
    let r = polygrasp(&["map", &f, "--atlas", "--resolution", "8", "--json"]);
    // Nowhere any closure: a valid answer that is no.
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: Value = r.json();
    let panels = v["panels"].as_array().unwrap();
    // C(4 + 2, 3) - 4 = 16 triples, two fingers on one edge among them.
    assert_eq!(panels.len(), 16);
    assert!(panels.iter().all(|p| p["fraction"] == 0.0));
    // The hexagon, frictional: 20 triples of distinct edges and 30 with two fingers on one, alternate edges (normals at 120 degrees) hold
    // everywhere with mu 0.4 (three concurrent... at the midpoints, and the cones overlap).
    let r = polygrasp(&[
        "map",
        &asset("objects/hexagon.json"),
        "--atlas",
        "--resolution",
        "8",
        "--mu",
        "0.4",
        "--json",
    ]);
    let v: Value = r.json();
    let panels = v["panels"].as_array().unwrap();
    assert_eq!(panels.len(), 50);
    // Two fingers on one side and one on the opposite side hold (an antipodal pair doubled).
    let doubled = panels
        .iter()
        .find(|p| p["edges"] == serde_json::json!([0, 0, 3]))
        .unwrap();
    assert!(doubled["fraction"].as_f64().unwrap() > 0.1, "{doubled}");
    let consecutive = panels
        .iter()
        .find(|p| p["edges"] == serde_json::json!([0, 1, 2]))
        .unwrap();
    // Normals at 0, 60 and 120 degrees, cones of +-21.8 degrees: all forces lie within 163.6
    // degrees, so nothing holds.
    assert_eq!(consecutive["fraction"], 0.0);
}

/// On a traced part the atlas is over features: the JSON names each feature's edges (consecutive,
/// covering the boundary once) and each panel its three features; the flag is checked.
#[test]
fn the_atlas_of_a_traced_part_is_over_its_features() {
    let part = asset("parts/spanner.json");
    let r = polygrasp(&[
        "map",
        &part,
        "--atlas",
        "--mu",
        "0.5",
        "--json",
        "--resolution",
        "4",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["feature_angle"], 25.0);
    let features = v["features"].as_array().unwrap();
    let mut edges: Vec<u64> = features
        .iter()
        .flat_map(|f| {
            f["edges"]
                .as_array()
                .unwrap()
                .iter()
                .map(|e| e.as_u64().unwrap())
        })
        .collect();
    edges.sort_unstable();
    assert_eq!(edges, (0..36).collect::<Vec<u64>>());
    assert!(
        features.len() >= 10 && features.len() < 36,
        "{}",
        features.len()
    );
    let m = features.len();
    let panels = v["panels"].as_array().unwrap();
    // Triples a <= b <= c but not all one feature: C(m + 2, 3) - m.
    assert_eq!(panels.len(), (m + 2) * (m + 1) * m / 6 - m);
    assert!(
        panels[0]["features"] == serde_json::json!([0, 0, 1]) && panels[0].get("edges").is_none()
    );
    assert_bad_input(
        &polygrasp(&[
            "map",
            &part,
            "--atlas",
            "--mu",
            "0.5",
            "--feature-angle",
            "0",
        ]),
        "--feature-angle 0: must be more than 0 and less than 180 degrees",
    );
    assert_bad_input(
        &polygrasp(&[
            "map",
            &asset("grasps/hexagon-three.json"),
            "--feature-angle",
            "10",
        ]),
        "--feature-angle cuts an atlas's features: give --atlas",
    );
}

#[test]
fn draw_writes_svg_and_maps_refuse_bad_flags() {
    let g = asset("grasps/wedge-20-fnn.json");
    let r = polygrasp(&["draw", &g]);
    assert_eq!(r.code, 0);
    assert!(r.stdout.starts_with("<svg") && r.stdout.contains("\nmodified focus\n</text>"));
    assert!(r.stdout.contains("\nE\n</text>") && r.stdout.contains("\nA\n</text>"));
    assert_bad_input(
        &polygrasp(&["draw", &g, "-o", "/nonexistent/dir/x.svg"]),
        "-o /nonexistent/dir/x.svg: cannot write: No such file or directory (os error 2)",
    );
    assert_bad_input(
        &polygrasp(&["map", &g, "--resolution", "0"]),
        "--resolution: must be from 1 to 100000, got 0",
    );
    assert_bad_input(
        &polygrasp(&["map", &g, "--resolution", "1000000"]),
        "--resolution: must be from 1 to 100000, got 1000000",
    );
    assert_bad_input(
        &polygrasp(&["map", &g, "--edges", "0,9"]),
        "--edges 0,9: edge 9 is out of range: the polygon has 3 edges (0 to 2)",
    );
    assert_bad_input(
        &polygrasp(&["map", &g, "--edges", "zero"]),
        "--edges zero: expected J,K, two edge numbers, e.g. 1,2",
    );
    assert_bad_input(
        &polygrasp(&["map", &g, "--atlas", "--edges", "0,1"]),
        "--edges: an atlas covers every triple of edges; leave --edges out",
    );
    // Two fingers map (both of them); one finger, or a finger that is not there, does not.
    let two = polygrasp(&[
        "map",
        &asset("grasps/rectangle-antipodal.json"),
        "--json",
        "--resolution",
        "10",
    ]);
    assert_eq!(two.code, 0, "{}", two.stderr);
    let two: Value = two.json();
    assert_eq!(two["fingers"], serde_json::json!([1, 2]));
    assert!(two.get("s1").is_none());
    let square = asset("grasps/square-four-frictionless.json");
    assert_bad_input(
        &polygrasp(&["map", &square, "--fingers", "2,5"]),
        "--fingers 2,5: finger 5 does not exist: the scene has fingers 1 to 4",
    );
    assert_bad_input(
        &polygrasp(&["map", &square, "--fingers", "3,3"]),
        "--fingers 3,3: the two mapped fingers must be different",
    );
    assert_bad_input(
        &polygrasp(&["map", &square, "--fingers", "three"]),
        "--fingers three: expected A,B, two finger numbers from 1, e.g. 2,3",
    );
    assert_bad_input(
        &polygrasp(&["map", &square, "--atlas", "--fingers", "1,2"]),
        "--fingers: an atlas maps fingers 1 and 2 of every triple of edges; leave --fingers out",
    );
    assert_bad_input(
        &polygrasp(&[
            "map",
            &asset("grasps/hexagon-three.json"),
            "--contact",
            "0:0.2",
            "--contact",
            "1:0.2",
            "--contact",
            "2:0.2",
        ]),
        "contacts: map takes grasps of 2 to 5 contacts, the scene has 6",
    );
    assert_bad_input(
        &polygrasp(&["map", &asset("objects/unit-square.json"), "--atlas"]),
        "--atlas: the scene has no three contacts to take models from and no mu: give --mu",
    );
}

#[test]
fn the_paper_method_and_explain_speak_in_the_papers_terms() {
    for g in [
        "triangle-midpoints",
        "triangle-midpoints-frictionless",
        "wedge-20-fnn",
        "l-shape-three",
        "hexagon-three",
        "rectangle-antipodal",
    ] {
        let hull = polygrasp(&["check", &asset(&format!("grasps/{g}.json")), "--json"]);
        let paper = polygrasp(&[
            "check",
            &asset(&format!("grasps/{g}.json")),
            "--json",
            "--method",
            "paper",
        ]);
        let (h, p): (Value, Value) = (hull.json(), paper.json());
        assert_eq!(h["status"], p["status"], "{g}");
        assert_eq!(hull.code, paper.code);
        assert_eq!(p["method"], "paper");
    }
    let r = polygrasp(&[
        "check",
        &asset("grasps/wedge-20-fnn.json"),
        "--explain",
        "--json",
    ]);
    let v: Value = r.json();
    let e = &v["explain"];
    assert_eq!(e["combination"], "FNN");
    assert_eq!(e["parameters"], 1);
    assert!(e["equations"]
        .as_array()
        .unwrap()
        .iter()
        .any(|q| q.as_str().unwrap().starts_with("§4.1")));
    // The witness internal force meets eq. (2): a_h > 0 everywhere, |d_h1| < mu a_h1.
    let w = e["witness"].as_array().unwrap();
    assert!(w.iter().all(|f| f["a_h"].as_f64().unwrap() > 0.0));
    assert!(w[0]["d_h"].as_f64().unwrap().abs() < 0.5 * w[0]["a_h"].as_f64().unwrap());
    assert_eq!(w[1]["d_h"], 0.0);
    assert!(e["inequalities"]
        .as_array()
        .unwrap()
        .iter()
        .all(|q| q["holds"] == true));
    // Three frictionless fingers: no internal force, said so.
    let r = polygrasp(&[
        "check",
        &asset("grasps/triangle-midpoints-frictionless.json"),
        "--explain",
    ]);
    assert!(
        r.stdout.contains("three frictionless contacts"),
        "{}",
        r.stdout
    );
    assert!(r.stdout.contains("W has 3 columns"), "{}", r.stdout);
    // Four contacts are beyond the paper.
    assert_bad_input(
        &polygrasp(&["check", &asset("grasps/square-four-frictionless.json"), "--method", "paper"]),
        "the paper's test (--method paper, --explain) covers two or three contacts, the grasp has 4: use --method hull",
    );
}

#[test]
fn forces_apply_the_wrench_or_say_which_wrench_is_impossible() {
    let r = polygrasp(&[
        "forces",
        &asset("grasps/triangle-midpoints.json"),
        "--wrench",
        "0,-1,0.05",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    for (k, want) in [0.0, -1.0, 0.05].iter().enumerate() {
        assert!(
            (v["applied"][k].as_f64().unwrap() - want).abs() < 1e-12,
            "{}",
            v["applied"]
        );
    }
    // Finger 1 alone has friction: its tangential force makes the moment, 0.05 / (sqrt3 / 6).
    assert_eq!(v["found"], Value::Bool(true));
    assert!((v["tangential_forces"][0].as_f64().unwrap() - 0.3 / 3f64.sqrt()).abs() < 1e-12);
    assert!(v["k"].as_f64().unwrap() > v["k_min"].as_f64().unwrap());
    let top = |x: &Value| {
        x.as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_f64().unwrap())
            .fold(0.0, f64::max)
    };
    assert!(top(&v["min_squeeze"]["normal_forces"]) <= top(&v["normal_forces"]));
    // No closure: a valid answer that is no (exit 1), the reason on stdout, and in JSON the
    // same reason with the wrench named.
    let frictionless = asset("grasps/triangle-midpoints-frictionless.json");
    let r = polygrasp(&["forces", &frictionless, "--wrench", "0,0,1"]);
    assert_eq!((r.code, r.stderr.as_str()), (1, ""));
    let reason = "the grasp has no closure: no contact forces can apply the wrench (0.000000, 0.000000, 0.577350) or any positive multiple of it";
    assert_eq!(r.stdout, format!("no forces: {reason}\n"));
    let r = polygrasp(&["forces", &frictionless, "--wrench", "0,0,1", "--json"]);
    assert_eq!(r.code, 1);
    let v: Value = r.json();
    assert_eq!(v["found"], Value::Bool(false));
    assert_eq!(v["status"], "no-closure");
    assert_eq!(v["reason"], reason);
    assert!((v["unreachable"][2].as_f64().unwrap() - 1.0 / 3f64.sqrt()).abs() < 1e-12);
    assert_bad_input(
        &polygrasp(&[
            "forces",
            &asset("grasps/triangle-midpoints.json"),
            "--wrench",
            "1,2",
        ]),
        "--wrench 1,2: expected FX,FY,MZ, three numbers, e.g. 0,-1,0.2",
    );
    assert_bad_input(
        &polygrasp(&[
            "forces",
            &asset("grasps/square-four-frictionless.json"),
            "--wrench",
            "1,2,3",
        ]),
        "contacts: forces covers grasps of two or three contacts, the scene has 4",
    );
}

/// The rest of the README's error catalogue, through the binary: each one line, exit 2.
#[test]
fn the_rest_of_the_error_catalogue() {
    let tri = r#""vertices": [[0,0],[4,0],[0,3]]"#;
    for (name, text, needle) in [
        ("type", format!("{{{tri}, \"contacts\": [{{\"edge\": \"a\", \"s\": 0.5}}]}}"), "contacts[0].edge: invalid type: string \"a\", expected usize at line 1 column 59"),
        ("nomu", format!("{{{tri}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5, \"model\": \"frictionless\", \"mu\": 0.3}}]}}"), "contacts[0].mu: a frictionless contact takes no mu"),
        ("cmu", format!("{{{tri}, \"center\": [0, 1e999]}}"), "center[1]: number is not finite (out of the range of f64) at line 1 column 53"),
        // Found by the check fuzzer: at mu = 4e97 rounding loses the normal part of n +- mu t.
        ("bigmu", format!("{{{tri}, \"mu\": 44444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444444440.4}}"), "mu: must be a finite number from 1e-6 to 1e6, got 4.444444444444444e97"),
        ("many", format!("{{{tri}, \"mu\": 1, \"contacts\": [{}]}}", vec!["{\"edge\": 0, \"s\": 0.5}"; 40].join(",")), "contacts: at most 32 contacts are supported, found 40"),
        ("tinymu", format!("{{{tri}, \"contacts\": [{{\"edge\": 0, \"s\": 0.5, \"mu\": 1e-9}}]}}"), "contacts[0].mu: must be a finite number from 1e-6 to 1e6, got 1e-9"),
    ] {
        let f = scene_file(&format!("cat-{name}.json"), &text);
        assert_bad_input(&polygrasp(&["check", &f]), needle);
    }
    let f = scene_file("cat-good.json", &format!("{{{tri}, \"mu\": 0.5}}"));
    for (args, needle) in [
        (
            vec!["check", &f, "--contact", "0:0.5:frictional:x"],
            "--contact 0:0.5:frictional:x: MU must be a number, got 'x'",
        ),
        (
            vec!["check", &f, "--contact", "0:0.5:frictionless:0.3"],
            "--contact 0:0.5:frictionless:0.3: a frictionless contact takes no MU",
        ),
        (
            vec!["check", &f, "--contact", "0:0.5", "--epsilon", "l2"],
            "invalid value 'l2' for '--epsilon <EPSILON>' (see polygrasp --help)",
        ),
        (
            vec![
                "forces",
                &f,
                "--contact",
                "0:0.5",
                "--contact",
                "1:0.5",
                "--wrench",
                "1e999,0,0",
            ],
            "--wrench 1e999,0,0: components must be finite, at most 1e100 in magnitude",
        ),
        (
            vec!["draw", &f],
            "contacts: the scene has no contacts: give them in the file or with --contact",
        ),
    ] {
        assert_bad_input(&polygrasp(&args), needle);
    }
}

#[test]
fn regions_are_certified_and_drawn() {
    let r = polygrasp(&[
        "regions",
        &asset("grasps/hexagon-three.json"),
        "--edges",
        "0,2,4",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    let region = &v["regions"][0];
    assert_eq!(region.as_array().unwrap().len(), 3);
    assert_eq!(v["details"][0]["seeded_from"], "grasp");
    // The symmetric grasp grows a symmetric region about s = 0.5 on each edge.
    for seg in region.as_array().unwrap() {
        let (lo, hi) = (seg["s"][0].as_f64().unwrap(), seg["s"][1].as_f64().unwrap());
        assert!(
            lo < 0.5 && hi > 0.5 && ((lo + hi) / 2.0 - 0.5).abs() < 1e-3,
            "{seg}"
        );
    }
    // Every pair of the six primitive wrenches has its two witnesses.
    assert_eq!(v["details"][0]["certificate"].as_array().unwrap().len(), 15);
    // Without --edges: every triple of the hexagon's edges that has a region, best first.
    let r = polygrasp(&[
        "regions",
        &asset("objects/hexagon.json"),
        "--mu",
        "0.4",
        "--json",
    ]);
    let v: Value = r.json();
    let d = v["details"].as_array().unwrap();
    assert!(d.len() >= 2);
    assert_eq!(v["found"].as_u64().unwrap() as usize, d.len());
    // Ranked by the epsilon of the best grasp in the region, then by the shortest segment.
    let key = |x: &Value| {
        (
            x["seed_epsilon"].as_f64().unwrap(),
            x["shortest"].as_f64().unwrap(),
        )
    };
    assert!(d.windows(2).all(|w| key(&w[0]) >= key(&w[1])));
    assert!(d.iter().all(|x| x["seeded_from"] == "best grasp"));
    let out = scene_file("regions.svg", "");
    let r = polygrasp(&[
        "regions",
        &asset("grasps/hexagon-three.json"),
        "--edges",
        "0,2,4",
        "-o",
        &out,
    ]);
    assert_eq!(r.code, 0);
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("certified independent regions"));
    assert_bad_input(
        &polygrasp(&[
            "regions",
            &asset("grasps/hexagon-three.json"),
            "--edges",
            "0,2",
        ]),
        "--edges 0,2: expected one edge per finger, 3 edge numbers",
    );
    assert_bad_input(
        &polygrasp(&[
            "regions",
            &asset("grasps/hexagon-three.json"),
            "--edges",
            "0,2,6",
        ]),
        "--edges 0,2,6: edge 6 is out of range: the polygon has 6 edges (0 to 5)",
    );
    assert_bad_input(
        &polygrasp(&["regions", &asset("objects/unit-square.json")]),
        "regions: the scene has no three contacts to take models from and no mu: give --mu",
    );
}

#[test]
fn plan_prints_the_moves_and_draws_the_storyboard() {
    let svg = std::env::temp_dir().join(format!("polygrasp-plan-{}.svg", std::process::id()));
    let r = polygrasp(&[
        "plan",
        &asset("grasps/hexagon-antipodal.json"),
        "--to",
        "0:0.5,4:0.5,3:0.3",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r
        .stdout
        .contains("plan: 4 moves, swept length 0.000000, closure at every instant"));
    assert!(r
        .stdout
        .contains("1. lift  finger 3 off edge 1 at s 0.500000 (the other two hold)"));
    let doc = std::fs::read_to_string(&svg).unwrap();
    let _ = std::fs::remove_file(&svg);
    assert!(doc.starts_with("<svg") && doc.contains("4. place finger 2"));
    // JSON: the contract's moves, found, and each move's licence.
    let r = polygrasp(&[
        "plan",
        &asset("grasps/hexagon-three.json"),
        "--to",
        "0:0.2,2:0.8,4:0.3",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["found"], true);
    assert!(v.get("reason").is_none());
    let moves = v["moves"].as_array().unwrap();
    assert_eq!(moves.len(), 3);
    for m in moves {
        assert_eq!(m["kind"], "slide");
        assert_eq!(m["from"]["edge"], m["to"]["edge"]);
        let (lo, hi) = (
            m["interval"][0].as_f64().unwrap(),
            m["interval"][1].as_f64().unwrap(),
        );
        for end in ["from", "to"] {
            let s = m[end]["s"].as_f64().unwrap();
            assert!(lo < s && s < hi);
        }
    }
    // Hexagon side 1: the swept length is 0.3 + 0.3 + 0.2.
    assert!((v["swept"].as_f64().unwrap() - 0.8).abs() < 1e-12);
}

#[test]
fn plan_exits_one_with_the_reason_and_two_on_bad_flags() {
    let hex = asset("grasps/hexagon-three.json");
    let r = polygrasp(&["plan", &hex, "--to", "1:0.5,3:0.5,5:0.5", "--json"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["found"], false);
    assert_eq!(v["moves"].as_array().unwrap().len(), 0);
    assert!(v["reason"]
        .as_str()
        .unwrap()
        .starts_with("finger 1 must go from edge 0 to edge 1: sliding never leaves an edge"));
    let r = polygrasp(&["plan", &hex, "--to", "0:0.5,1:0.5,2:0.5"]);
    assert_eq!(r.code, 1);
    assert!(r.stdout.contains("no plan: the goal grasp has no closure"));
    for (args, needle) in [
        (
            vec!["--to", "0:0.5,2:0.5"],
            "--to 0:0.5,2:0.5: the goal has 2 places, the scene has 3 fingers: give one place per finger",
        ),
        (
            vec!["--to", "0:0.5,2:x,4:0.5"],
            "--to 0:0.5,2:x,4:0.5: expected E:S,E:S,E:S, an edge and a parameter per finger, e.g. 0:0.5,2:0.5,4:0.5",
        ),
        (
            vec!["--to", "0:0.5,9:0.5,4:0.5"],
            "--to 0:0.5,9:0.5,4:0.5: goal of finger 2: edge 9 is out of range: the polygon has 6 edges (0 to 5)",
        ),
        (
            vec!["--to", "0:0.5,2:1,4:0.5"],
            "--to 0:0.5,2:1,4:0.5: goal of finger 2: s = 1 is at a vertex, where there is no normal; give s strictly inside (0, 1)",
        ),
        (
            vec!["--to", "0:0.5,2:0.5,4:0.5", "--wrench", "0,1"],
            "--wrench 0,1: expected FX,FY,MZ, three numbers, e.g. 0,-1,0.2",
        ),
        (
            vec!["--to", "0:0.5,2:0.5,0:0.5"],
            "--to 0:0.5,2:0.5,0:0.5: goal: fingers 1 and 3 are at the same place (edge 0, s 0.5)",
        ),
        (
            vec!["--to", "0:0.5,2:0.5,4:0.5", "--max-moves", "0"],
            "--max-moves: must be from 1 to 64, got 0",
        ),
    ] {
        let mut all = vec!["plan", hex.as_str()];
        all.extend(args);
        assert_bad_input(&polygrasp(&all), needle);
    }
    let two = asset("grasps/rectangle-antipodal.json");
    assert_bad_input(
        &polygrasp(&["plan", &two, "--to", "0:0.5,2:0.5,4:0.5"]),
        "--to 0:0.5,2:0.5,4:0.5: the goal has 3 places, the scene has 2 fingers: give one place per finger",
    );
    assert_bad_input(
        &polygrasp(&["plan", &hex, "--to", "0:0.5,2:0.5;4:0.5"]),
        "--to 0:0.5,2:0.5;4:0.5: expected E:S,E:S,E:S, an edge and a parameter per finger, e.g. 0:0.5,2:0.5,4:0.5",
    );
}

/// Four fingers regrasp the star (each move re-checked by the library's tests); three of them
/// cannot, and say why; the JSON lists four places.
#[test]
fn four_fingers_gait_where_three_cannot() {
    let star = asset("grasps/star-four-fingers.json");
    let r = polygrasp(&[
        "plan",
        &star,
        "--to",
        "2:0.27,3:0.48,5:0.35,9:0.53",
        "--max-moves",
        "12",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let plan: Value = r.json();
    assert_eq!(plan["start"].as_array().unwrap().len(), 4);
    assert_eq!(plan["moves"].as_array().unwrap().len(), 10);
    let text = polygrasp(&[
        "plan",
        &star,
        "--to",
        "2:0.27,3:0.48,5:0.35,9:0.53",
        "--max-moves",
        "12",
    ]);
    assert!(
        text.stdout.contains("(the other three hold)"),
        "{}",
        text.stdout
    );
    let scene: Value = serde_json::from_str(&std::fs::read_to_string(&star).unwrap()).unwrap();
    let mut three = scene.clone();
    three["contacts"].as_array_mut().unwrap().remove(1);
    let f = scene_file("star-three.json", &three.to_string());
    let r = polygrasp(&[
        "plan",
        &f,
        "--to",
        "2:0.27,5:0.35,9:0.53",
        "--max-moves",
        "12",
    ]);
    assert_eq!(r.code, 1);
    assert!(
        r.stdout.contains("no plan: finger 1 must go from edge 0 to edge 2: sliding never leaves an edge, and no two fingers hold the object in any grasp reached, so no finger can be lifted"),
        "{}",
        r.stdout
    );
}

/// `--wrench`: two frictionless fingers under the unit square (x = 0.3, 0.7) and a frictional one
/// on its left side (mu 0.5, y = 0.5) never have closure, but apply (0.2, 1, 0). By hand, with
/// the left finger's cone edges b+, b- (b+ + b- = 0.2, d = b+ - b- in (-0.2, 0.2)), forces a1, a2
/// of the bottom fingers and moments about the center (0.5, 0.5): a1 + a2 = 1 - d/2 and
/// a1 (x1 - 0.5) + 0.2 a2 - d/4 = 0, so a1 = (0.2 - 0.35 d) / (0.7 - x1), and a2 > 0 needs
/// 0.7 - x1 > (0.2 - 0.35 d) / (1 - d/2), decreasing in d: its infimum at d = 0.2 is 13/90. So
/// finger 1 may slide over x1 in (0, 5/9), and the plan's slide interval ends at 5/9.
#[test]
fn plan_keeps_a_wrench_instead_of_closure() {
    let f = scene_file(
        "plan-wrench.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "contacts": [{"edge": 0, "s": 0.3, "model": "frictionless"}, {"edge": 0, "s": 0.7, "model": "frictionless"}, {"edge": 3, "s": 0.5, "mu": 0.5}]}"#,
    );
    let r = polygrasp(&[
        "plan",
        &f,
        "--to",
        "0:0.2,0:0.7,3:0.5",
        "--wrench",
        "0.2,1,0",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(v["wrench"][1], 1.0);
    let m = &v["moves"][0];
    assert_eq!(
        (m["kind"].as_str(), m["finger"].as_u64()),
        (Some("slide"), Some(1))
    );
    let hi = m["interval"][1].as_f64().unwrap();
    assert!((hi - 5.0 / 9.0).abs() < 1e-9, "{hi}");
    let r = polygrasp(&["plan", &f, "--to", "0:0.2,0:0.7,3:0.5"]);
    assert_eq!(r.code, 1);
    assert!(r.stdout.contains("no plan: the start grasp has no closure"));
    let r = polygrasp(&[
        "plan",
        &f,
        "--to",
        "0:0.2,0:0.7,3:0.5",
        "--wrench",
        "0.2,1,0",
    ]);
    assert!(r.stdout.contains(
        "plan: 1 move, swept length 0.100000, the wrench (0.2, 1, 0) applied at every instant"
    ));
}

#[test]
fn contacts_only_replaces_the_files_contacts() {
    // The shipped grasp has closure; its polygon with two frictionless fingers alone has not.
    let grasp = asset("grasps/triangle-midpoints.json");
    let with = polygrasp(&["check", &grasp, "--contact", "0:0.2:frictionless", "--json"]);
    let v: Value = with.json();
    assert_eq!(v["contacts"].as_array().unwrap().len(), 4);
    let only = polygrasp(&[
        "check",
        &grasp,
        "--contacts-only",
        "--contact",
        "0:0.2:frictionless",
        "--contact",
        "1:0.5:frictionless",
        "--json",
    ]);
    assert_eq!(only.code, 1, "{}", only.stderr);
    let v: Value = only.json();
    let contacts = v["contacts"].as_array().unwrap();
    assert_eq!(contacts.len(), 2);
    assert_eq!(
        (contacts[0]["edge"].as_u64(), contacts[0]["s"].as_f64()),
        (Some(0), Some(0.2))
    );
    // Without any --contact there is nothing left to check.
    assert_bad_input(
        &polygrasp(&["check", &grasp, "--contacts-only"]),
        "contacts: the scene has no contacts: give them in the file or with --contact",
    );
}

#[test]
fn completions_and_manual_pages_are_generated() {
    for shell in ["bash", "zsh", "fish"] {
        let r = polygrasp(&["completions", shell]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        // Every verb and a flag of each appear in the script.
        for word in [
            "check",
            "slide",
            "regions",
            "plan",
            "sample",
            "contacts-only",
            "finger-radius",
        ] {
            assert!(r.stdout.contains(word), "{shell} lacks {word}");
        }
    }
    let dir = std::env::temp_dir().join(format!("polygrasp-man-{}", std::process::id()));
    let r = polygrasp(&["manpages", dir.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for verb in [
        "check", "slide", "forces", "draw", "map", "regions", "plan", "batch", "sample", "best",
    ] {
        let page = std::fs::read_to_string(dir.join(format!("polygrasp-{verb}.1"))).unwrap();
        assert!(
            page.contains(&format!(".TH polygrasp-{verb} 1")),
            "{verb}: {}",
            &page[..200]
        );
        assert!(page.contains("\n.SH OPTIONS\n"), "{verb}");
        // The one exit rule, after the options; the codes as `main` returns them.
        let status = page.find(".SH \"EXIT STATUS\"").expect(verb);
        assert!(status > page.find(".SH OPTIONS").unwrap(), "{verb}");
        assert!(
            page[status..].contains(".TP\n1\nThe answer is a valid no"),
            "{verb}"
        );
    }
    let top = std::fs::read_to_string(dir.join("polygrasp.1")).unwrap();
    assert!(top.contains(".SH \"EXIT STATUS\""), "{}", &top[..200]);
    assert_bad_input(
        &polygrasp(&["completions", "tcsh"]),
        "invalid value 'tcsh' for '<SHELL>' (see polygrasp --help)",
    );
}

/// #33: a mistyped verb or flag gets clap's suggestion on the one line; `draw --help` does not
/// list `--json`, which draw refuses; `forces` prints no negative zero.
#[test]
fn suggestions_help_and_signs_read_as_meant() {
    assert_bad_input(
        &polygrasp(&["chek"]),
        "unrecognized subcommand 'chek': did you mean 'check'? (see polygrasp --help)",
    );
    let grasp = root("assets/grasps/hexagon-three.json")
        .display()
        .to_string();
    assert_bad_input(
        &polygrasp(&["check", &grasp, "--josn"]),
        "unexpected argument '--josn' found: did you mean '--json'? (see polygrasp --help)",
    );
    let help = polygrasp(&["draw", "--help"]);
    assert_eq!(help.code, 0);
    assert!(!help.stdout.contains("--json"), "{}", help.stdout);
    let r = polygrasp(&["forces", &grasp, "--wrench", "0,1,0"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(!r.stdout.contains("-0.000"), "{}", r.stdout);
    assert!(
        r.stdout.contains("3: a 1.587713 d 0.000000"),
        "{}",
        r.stdout
    );
}
