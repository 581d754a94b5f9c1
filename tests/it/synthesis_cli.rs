//! End-to-end tests of `sample` and `best` through the real binary: outputs, the scene lines
//! that `batch` takes back, exit codes, and every bad flag as one line with exit 2.

use crate::util::{assert_bad_input, polygrasp, polygrasp_stdin, ring_vertices, root, scene_file};
use serde_json::Value;

fn asset(rel: &str) -> String {
    root(&format!("assets/{rel}"))
        .to_string_lossy()
        .into_owned()
}

#[test]
fn sampled_scenes_are_valid_batch_input_and_every_one_has_closure() {
    let hexagon = asset("objects/hexagon.json");
    let r = polygrasp(&[
        "sample", &hexagon, "-n", "300", "--mu", "0.5", "--scenes", "--seed", "3",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 300);
    let checked = polygrasp_stdin(&["batch"], r.stdout.as_bytes());
    assert_eq!(checked.code, 0, "{}", checked.stderr);
    for (i, (line, scene)) in checked.stdout.lines().zip(r.stdout.lines()).enumerate() {
        let v: Value = serde_json::from_str(line).unwrap();
        assert_eq!(v["id"], i + 1);
        assert_eq!(v["status"], "closure", "{scene}");
        // Every scene is also valid input for check.
        if i < 3 {
            let f = scene_file(&format!("sampled-{i}.json"), scene);
            assert_eq!(polygrasp(&["check", &f]).code, 0);
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_bytes_and_json_counts_what_was_tried() {
    let l = asset("objects/l-shape.json");
    let args = [
        "sample", &l, "-n", "700", "--mu", "0.3", "--models", "FNF", "--json", "--seed", "11",
    ];
    let a = polygrasp(&args);
    let b = polygrasp(&args);
    assert_eq!(a.code, 0, "{}", a.stderr);
    assert_eq!(a.stdout, b.stdout);
    let v: Value = a.json();
    assert_eq!(v["samples"].as_array().unwrap().len(), 700);
    assert_eq!(v["accepted"], 700);
    let tried = v["tried"].as_u64().unwrap();
    assert!(tried >= 700);
    assert!((v["acceptance"].as_f64().unwrap() - 700.0 / tried as f64).abs() < 1e-15);
    let c = &v["samples"][0]["contacts"];
    assert_eq!(c[1]["model"], "frictionless");
    assert!(c[1].get("mu").is_none());
    assert_eq!(c[0]["mu"], 0.3);
}

#[test]
fn an_empty_feasible_set_exits_one_and_says_so() {
    let square = asset("objects/unit-square.json");
    // Three frictionless fingers never hold: refused at once.
    let r = polygrasp(&["sample", &square, "-n", "5", "--models", "NNN", "--json"]);
    assert_eq!(r.code, 1);
    assert!(
        r.stderr.contains("no feasible placement in 0 tries"),
        "{}",
        r.stderr
    );
    let v: Value = r.json();
    assert_eq!(v["complete"], false);
    assert_eq!(v["shortfall"], "empty");
    // A budget of tries.
    let r = polygrasp(&[
        "sample",
        &square,
        "-n",
        "100000",
        "--mu",
        "0.2",
        "--max-tries",
        "50",
    ]);
    assert_eq!(r.code, 3);
    assert!(
        r.stderr.contains("--max-tries 50: the tries ran out"),
        "{}",
        r.stderr
    );
}

#[test]
fn sample_draws_a_figure_with_json_alone_on_stdout() {
    let svg = std::env::temp_dir().join(format!("polygrasp-sample-{}.svg", std::process::id()));
    let r = polygrasp(&[
        "sample",
        &asset("objects/l-shape.json"),
        "-n",
        "50",
        "--mu",
        "0.3",
        "--finger-radius",
        "0.3",
        "--json",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    serde_json::from_str::<Value>(&r.stdout).expect("stdout is the JSON document alone");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("out of a finger's reach") && text.contains("<circle"));
    // Without a finger radius nothing is out of reach, and the legend does not say it is.
    let r = polygrasp(&[
        "sample",
        &asset("objects/l-shape.json"),
        "-n",
        "20",
        "--mu",
        "0.3",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(!text.contains("out of a finger's reach") && text.contains("<circle"));
}

#[test]
fn best_reports_a_certified_bound_within_the_gap() {
    let r = polygrasp(&[
        "best",
        &asset("objects/hexagon.json"),
        "--mu",
        "0.5",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    let eps = v["epsilon"].as_f64().unwrap();
    let ub = v["upper_bound"].as_f64().unwrap();
    assert_eq!(v["complete"], true);
    assert!(ub >= eps && ub - eps <= 1e-3, "{eps} {ub}");
    // The epsilon is check's: run check on the contacts returned.
    let contacts: Vec<String> = v["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| format!("{}:{}", c["edge"], c["s"]))
        .collect();
    let mut args = vec!["check", "--json", "--mu", "0.5"];
    let hexagon = asset("objects/hexagon.json");
    args.push(&hexagon);
    for c in &contacts {
        args.push("--contact");
        args.push(c);
    }
    let checked: Value = polygrasp(&args).json();
    assert_eq!(checked["epsilon"].as_f64().unwrap(), eps);
    // Three frictionless fingers: no grasp, exit 1, a bound of 0.
    let r = polygrasp(&["best", &asset("objects/hexagon.json"), "--models", "NNN"]);
    assert_eq!(r.code, 1);
    assert!(
        r.stdout
            .contains("has closure: certified upper bound of epsilon 0.000000"),
        "{}",
        r.stdout
    );
}

#[test]
fn check_says_whether_disc_fingers_reach_the_contacts() {
    let l = asset("objects/l-shape.json");
    // Edge 2 runs (2,1) -> (1,1), edge 3 (1,1) -> (1,2): the reflex corner at (1,1).
    let near = [
        "check",
        &l,
        "--mu",
        "0.5",
        "--contact",
        "0:0.5",
        "--contact",
        "2:0.9",
        "--contact",
        "3:0.5",
    ];
    let mut args = near.to_vec();
    args.extend(["--finger-radius", "0.3", "--json"]);
    let v: Value = polygrasp(&args).json();
    assert_eq!(v["reach"]["reachable"], false);
    assert_eq!(v["reach"]["blocked"], serde_json::json!([2]));
    let mut args = near.to_vec();
    args.extend(["--finger-radius", "0.05"]);
    let r = polygrasp(&args);
    assert!(
        r.stdout
            .contains("  reach          reachable (finger radius 0.05, spacing 0)"),
        "{}",
        r.stdout
    );
}

#[test]
fn every_bad_synthesis_flag_is_one_line_and_exit_two() {
    let hexagon = asset("objects/hexagon.json");
    let h = hexagon.as_str();
    for (args, needle) in [
        (
            vec!["sample", h, "-n", "0", "--mu", "0.5"],
            "-n: must be from 1 to 10000000, got 0",
        ),
        (
            vec![
                "sample",
                h,
                "-n",
                "5",
                "--mu",
                "0.5",
                "--finger-radius",
                "-1",
            ],
            "--finger-radius -1: must be a finite number >= 0, got -1",
        ),
        (
            vec![
                "sample",
                h,
                "-n",
                "5",
                "--mu",
                "0.5",
                "--finger-radius",
                "9",
            ],
            "--finger-radius 9: 9 is larger than the object (its bounding box's diagonal is 2.645751)",
        ),
        (
            vec![
                "sample",
                h,
                "-n",
                "5",
                "--mu",
                "0.5",
                "--min-spacing",
                "-0.1",
            ],
            "--min-spacing -0.1: must be a finite number >= 0, got -0.1",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--models", "FXF"],
            "--models FXF: unknown letter 'X' for finger 2: use F (frictional) or N (frictionless), one letter per finger, e.g. FFN",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--models", "FFFFFF"],
            "--models FFFFFF: a hand has 2 to 5 fingers, got 6",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--models", "F"],
            "--models F: a hand has 2 to 5 fingers, got 1",
        ),
        (
            vec!["sample", h, "-n", "5"],
            "--models FFF: frictional fingers need a mu: give --mu or the file's mu",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--edges", "0,2"],
            "--edges 0,2: one edge per finger: the hand has 3 fingers, 2 edges were given",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--edges", "0,2,9"],
            "--edges 0,2,9: edge 9 is out of range: the polygon has 6 edges (0 to 5)",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--edges", "0,x,1"],
            "--edges 0,x,1: expected one edge number per finger, e.g. 0,2,4",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--min-epsilon", "-1"],
            "--min-epsilon -1: must be a finite number >= 0, got -1",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--max-tries", "0"],
            "--max-tries: must be at least 1",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "0.5", "--json", "--scenes"],
            "the argument '--json' cannot be used with '--scenes' (see polygrasp --help)",
        ),
        (
            vec!["sample", h, "-n", "5", "--mu", "-2"],
            "--mu: must be a finite number from 1e-6 to 1e6, got -2",
        ),
        (
            vec!["best", h, "--mu", "0.5", "--gap", "0"],
            "--gap: must be a finite number > 0, got 0",
        ),
        (
            vec!["best", h, "--mu", "0.5", "--max-boxes", "0"],
            "--max-boxes: must be from 1 to 50000000, got 0",
        ),
        (
            vec!["best", h, "--mu", "0.5", "--models", "FF", "--edges", "1"],
            "--edges 1: one edge per finger: the hand has 2 fingers, 1 edges were given",
        ),
        (
            vec!["best", "/nonexistent.json", "--mu", "0.5"],
            "/nonexistent.json: cannot read: No such file or directory (os error 2)",
        ),
        (
            vec![
                "check",
                h,
                "--mu",
                "0.5",
                "--contact",
                "0:0.5",
                "--finger-radius",
                "-3",
            ],
            "--finger-radius -3: must be a finite number >= 0, got -3",
        ),
    ] {
        assert_bad_input(&polygrasp(&args), needle);
    }
    // A part of many edges is searched best-first, not refused; bad search flags are.
    let big = scene_file(
        "ring-200.json",
        &format!("{{\"vertices\": {}, \"mu\": 0.5}}", ring_vertices(200)),
    );
    assert_bad_input(
        &polygrasp(&["regions", &big, "--gap", "-1"]),
        "--gap -1: must be a finite number >= 0",
    );
    assert_bad_input(
        &polygrasp(&["regions", &big, "--time-limit", "0"]),
        "--time-limit: must be a number of seconds from 0 to 1e9, got 0",
    );
    // Stopped by its time limit (a regular 200-gon's grasps are all alike: little is pruned):
    // the regions so far, exit 3.
    let run = polygrasp(&["regions", &big, "--top", "2", "--time-limit", "1"]);
    assert_eq!(run.code, 3, "{}", run.stderr);
    assert!(run.stdout.starts_with("2 of "), "{}", run.stdout);
}

#[test]
fn map_and_plan_honour_disc_fingers() {
    let l = asset("grasps/l-shape-three.json");
    let r = polygrasp(&[
        "map",
        &l,
        "--edges",
        "2,3",
        "--finger-radius",
        "0.25",
        "--resolution",
        "40",
        "--json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: Value = r.json();
    for row in v["rows"].as_array().unwrap() {
        let s2 = row["s2"].as_f64().unwrap();
        // Edge 2 ends at the reflex corner (1, 1): within 0.25 of it finger 2 has no place.
        if s2 > 0.75 {
            assert!(row["intervals"].as_array().unwrap().is_empty());
            assert_eq!(row["blocked"], serde_json::json!([[0.0, 1.0]]));
        }
        // Edge 3 starts there: finger 3 is never below s 0.25.
        for iv in row["intervals"].as_array().unwrap() {
            assert!(iv[0].as_f64().unwrap() >= 0.25 - 1e-9, "{row}");
        }
    }
    assert_bad_input(
        &polygrasp(&[
            "map",
            &asset("objects/hexagon.json"),
            "--atlas",
            "--mu",
            "0.5",
            "--finger-radius",
            "0.1",
        ]),
        "--atlas: fingers with a size are not drawn in an atlas; map one triple with --edges",
    );
    let hex = asset("grasps/hexagon-antipodal.json");
    let points = polygrasp(&["plan", &hex, "--to", "0:0.5,4:0.5,3:0.3", "--json"]);
    let discs = polygrasp(&[
        "plan",
        &hex,
        "--to",
        "0:0.5,4:0.5,3:0.3",
        "--json",
        "--finger-radius",
        "0.2",
    ]);
    let n = |r: &crate::util::Run| {
        serde_json::from_str::<Value>(&r.stdout).unwrap()["moves"]
            .as_array()
            .unwrap()
            .len()
    };
    assert_eq!((points.code, discs.code), (0, 0));
    assert!(n(&discs) > n(&points), "{} {}", n(&discs), n(&points));
    assert_bad_input(
        &polygrasp(&[
            "plan",
            &l,
            "--to",
            "0:0.5,2:0.95,4:0.5",
            "--finger-radius",
            "0.3",
        ]),
        "--to 0:0.5,2:0.95,4:0.5: goal: not reachable: the disc of finger 2 overlaps the object",
    );
    // Regions reachable by discs everywhere.
    let r = polygrasp(&[
        "regions",
        &l,
        "--edges",
        "0,2,3",
        "--finger-radius",
        "0.2",
        "--json",
    ]);
    let v: Value = r.json();
    let regions = v["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 1);
    for region in regions {
        // Discs of radius 0.2 stay 0.2 from the reflex corner on edges 2 and 3.
        assert!(
            region[1]["s"][1].as_f64().unwrap() <= 0.8 + 1e-9
                && region[2]["s"][0].as_f64().unwrap() >= 0.2 - 1e-9,
            "{region}"
        );
    }
}

#[test]
fn check_and_batch_report_the_critical_friction() {
    let square = asset("objects/unit-square.json");
    // Fingers at (0.1, 0) and (0.5, 1): the line between them is at tan 0.4 to the normals.
    let r = polygrasp(&[
        "check",
        &square,
        "--contact",
        "0:0.1",
        "--contact",
        "2:0.5",
        "--mu",
        "1",
        "--critical-mu",
        "--json",
    ]);
    let v: Value = r.json();
    assert!(
        (v["critical_mu"].as_f64().unwrap() - 0.4).abs() < 1e-12,
        "{}",
        v["critical_mu"]
    );
    let r = polygrasp(&[
        "check",
        &asset("grasps/triangle-midpoints-frictionless.json"),
        "--critical-mu",
    ]);
    assert!(
        r.stdout
            .contains("  critical mu    none (no mu up to 1e6 gives closure)"),
        "{}",
        r.stdout
    );
    let r = polygrasp(&[
        "check",
        &asset("grasps/triangle-midpoints.json"),
        "--critical-mu",
    ]);
    assert!(
        r.stdout
            .contains("  critical mu    0 (closure for every mu > 0)"),
        "{}",
        r.stdout
    );
    // Without the flag, no field.
    let plain: Value = serde_json::from_str(
        &polygrasp(&["check", &asset("grasps/triangle-midpoints.json"), "--json"]).stdout,
    )
    .unwrap();
    assert!(plain.get("critical_mu").is_none());
    let lines = std::fs::read_to_string(asset("grasps/triangle-midpoints.json"))
        .unwrap()
        .replace('\n', " ");
    let input = format!(
        "{lines}\n{}\n",
        std::fs::read_to_string(asset("grasps/triangle-midpoints-frictionless.json"))
            .unwrap()
            .replace('\n', " ")
    );
    let out = polygrasp_stdin(&["batch", "--critical-mu"], input.as_bytes());
    let got: Vec<Value> = out
        .stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(got[0]["critical_mu"], 0.0);
    assert_eq!(got[1]["critical_mu"], Value::Null);
}

#[test]
fn check_reports_a_certified_position_tolerance() {
    let hex = asset("grasps/hexagon-three.json");
    let v: Value = polygrasp(&["check", &hex, "--tolerance", "--json"]).json();
    let delta = v["position_tolerance"].as_f64().unwrap();
    // The hexagon's symmetric grasp: a grasp just beyond fails, the one named.
    let upper = v["position_tolerance_upper"].as_f64().unwrap();
    assert!(
        delta > 0.3 && upper >= delta && upper < delta * 1.0001,
        "{delta} {upper}"
    );
    assert_eq!(v["position_tolerance_tight"], true);
    let at: Vec<f64> = v["position_tolerance_counterexample"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let flags: Vec<String> = [0, 2, 4]
        .iter()
        .zip(&at)
        .flat_map(|(e, s)| ["--contact".to_string(), format!("{e}:{s:?}")])
        .collect();
    let mut args = vec!["check", &hex, "--contacts-only", "--json"];
    args.extend(flags.iter().map(String::as_str));
    let fails: Value = polygrasp(&args).json();
    assert_ne!(fails["status"], "closure", "{at:?}");
    // The issue's C-part (edges 1, 5, 7 are the arms' end faces and the back): every grasp on
    // the three whole edges holds.
    let c = asset("objects/c-part.json");
    let r = polygrasp(&[
        "check",
        &c,
        "--contact",
        "1:0.5",
        "--contact",
        "5:0.5",
        "--contact",
        "7:0.5",
        "--tolerance",
        "--json",
    ]);
    let v: Value = r.json();
    assert_eq!(v["position_tolerance"], 3.0);
    assert_eq!(v["position_tolerance_upper"], Value::Null);
    let r = polygrasp(&["check", &asset("grasps/wedge-20-fnn.json"), "--tolerance"]);
    assert!(r.stdout.contains("  tolerance      0.01"), "{}", r.stdout);
    assert!(
        r.stdout.contains("within 1% of the largest"),
        "{}",
        r.stdout
    );
    assert_bad_input(
        &polygrasp(&["check", &hex, "--tolerance-epsilon", "-1"]),
        "--tolerance-epsilon -1: must be a finite number >= 0",
    );
    assert_bad_input(
        &polygrasp(&[
            "check",
            &asset("grasps/square-four-frictionless.json"),
            "--tolerance",
        ]),
        "--tolerance: the position tolerance covers grasps of three contacts, the scene has 4",
    );
}

#[test]
fn check_and_batch_report_the_metrics() {
    // Three frictional fingers at an equilateral triangle's midpoints, mu 1 (the closure test's
    // hand-derived case): smallest singular value sqrt(3/4), isotropy 1/2.
    let tri = scene_file(
        "metrics-tri.json",
        &format!(
            "{{\"vertices\": [[1, 0], [{c}, {s}], [{c}, -{s}]], \"mu\": 1, \"contacts\": [{{\"edge\": 0, \"s\": 0.5}}, {{\"edge\": 1, \"s\": 0.5}}, {{\"edge\": 2, \"s\": 0.5}}]}}",
            c = -0.5,
            s = 3f64.sqrt() / 2.0
        ),
    );
    let v: Value = polygrasp(&["check", &tri, "--metrics", "--json"]).json();
    let m = &v["metrics"];
    assert!(
        (m["min_singular_value"].as_f64().unwrap() - 0.75f64.sqrt()).abs() < 1e-12,
        "{m}"
    );
    assert!((m["isotropy"].as_f64().unwrap() - 0.5).abs() < 1e-12, "{m}");
    assert!(m["volume"].as_f64().unwrap() > 0.0);
    let line = std::fs::read_to_string(&tri).unwrap();
    let out = polygrasp_stdin(&["batch", "--metrics"], format!("{line}\n").as_bytes());
    let b: Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert_eq!(b["metrics"], v["metrics"]);
}

#[test]
fn check_reports_the_task_scale() {
    let square = asset("objects/unit-square.json");
    // Two frictionless fingers under and over the square: any force along y up to 1.
    let base = [
        "check",
        &square,
        "--contact",
        "0:0.5:frictionless",
        "--contact",
        "2:0.5:frictionless",
        "--json",
    ];
    let mut args = base.to_vec();
    args.extend(["--task-wrench", "0,0.5,0"]);
    let v: Value = polygrasp(&args).json();
    assert!((v["task_scale"].as_f64().unwrap() - 2.0).abs() < 1e-12);
    assert_eq!(v["closure"], false);
    let mut args = base.to_vec();
    args.extend(["--task-wrench", "0,0.5,0", "--task-wrench", "0.5,0,0"]);
    let v: Value = polygrasp(&args).json();
    assert_eq!(
        (
            v["task_scale"].as_f64().unwrap(),
            v["task_limiting"].as_u64().unwrap()
        ),
        (0.0, 2)
    );
    let empty = scene_file("task-empty.json", r#"{"wrenches": []}"#);
    let grasp = asset("grasps/triangle-midpoints.json");
    assert_bad_input(
        &polygrasp(&["check", &grasp, "--task", &empty]),
        &format!("--task {empty}: wrenches: the task set has no wrench"),
    );
    let bad = scene_file("task-bad.json", r#"{"wrenches": [[0, 1e300, 0]]}"#);
    assert_bad_input(
        &polygrasp(&["check", &grasp, "--task", &bad]),
        &format!(
            "--task {bad}: wrenches[0]: components must be finite, at most 1e100 in magnitude"
        ),
    );
    let typo = scene_file("task-typo.json", r#"{"wrench": [[0, 1, 0]]}"#);
    assert_bad_input(
        &polygrasp(&["check", &grasp, "--task", &typo]),
        &format!("--task {typo}: unknown field `wrench`, expected `wrenches` at line 1 column 9"),
    );
    assert_bad_input(
        &polygrasp(&["check", &grasp, "--task-wrench", "1,2"]),
        "--task-wrench 1,2: expected FX,FY,MZ, three numbers, e.g. 0,-1,0.2",
    );
}

#[test]
fn a_closed_output_stops_sampling() {
    // Ten million placements (about a minute of work) into `head -2`: the run ends as soon as
    // the pipe closes, well inside a liveness bound of a minute (with pipefail, a run killed by
    // the bound fails the pipeline).
    let script = format!(
        "set -o pipefail; timeout 60 {} sample {} --mu 0.5 -n 10000000 --scenes | head -2",
        env!("CARGO_BIN_EXE_polygrasp"),
        asset("objects/hexagon.json")
    );
    let out = std::process::Command::new("bash")
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(out.status.success(), "{:?}", out.status);
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 2);
}

/// The distance along its edge from `s` to the nearer vertex, for edge `e` of a polygon given by
/// its vertices.
fn to_vertex(vertices: &[[f64; 2]], e: usize, s: f64) -> f64 {
    let (a, b) = (vertices[e], vertices[(e + 1) % vertices.len()]);
    let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    s.min(1.0 - s) * len
}

fn vertices_of(file: &str) -> Vec<[f64; 2]> {
    let v: Value = serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
    v["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect()
}

/// `--edge-margin D` in every verb that places fingers: no sample, best contact, region end,
/// mapped place or plan stop closer than D to a vertex; `best` flags contacts at a vertex.
#[test]
fn no_contact_is_placed_within_the_edge_margin() {
    let l = asset("objects/l-shape.json");
    let lv = vertices_of(&l);
    let d = 0.15;
    let margin = d.to_string();
    let v: Value = polygrasp(&[
        "sample",
        &l,
        "-n",
        "400",
        "--mu",
        "0.5",
        "--seed",
        "2",
        "--edge-margin",
        &margin,
        "--json",
    ])
    .json();
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 400);
    for c in samples
        .iter()
        .flat_map(|s| s["contacts"].as_array().unwrap())
    {
        let (e, s) = (
            c["edge"].as_u64().unwrap() as usize,
            c["s"].as_f64().unwrap(),
        );
        assert!(to_vertex(&lv, e, s) >= d, "{c}");
    }
    // Without the margin some sample is within it (the test has teeth).
    let free: Value = polygrasp(&[
        "sample", &l, "-n", "400", "--mu", "0.5", "--seed", "2", "--json",
    ])
    .json();
    assert!(free["samples"]
        .as_array()
        .unwrap()
        .iter()
        .any(
            |s| s["contacts"].as_array().unwrap().iter().any(|c| to_vertex(
                &lv,
                c["edge"].as_u64().unwrap() as usize,
                c["s"].as_f64().unwrap()
            ) < d)
        ));
    // best: four fingers on the square sit at its corners; with a margin, none does.
    let square = asset("objects/unit-square.json");
    let sv = vertices_of(&square);
    let at: Value =
        polygrasp(&["best", &square, "--mu", "0.5", "--models", "FFFF", "--json"]).json();
    assert_eq!(at["at_vertex"], serde_json::json!([1, 2, 3, 4]));
    let text = polygrasp(&["best", &square, "--mu", "0.5", "--models", "FFFF"]).stdout;
    assert!(
        text.contains("warning: fingers 1, 2, 3, 4 within 1% of its edge's length of a vertex"),
        "{text}"
    );
    let kept: Value = polygrasp(&[
        "best",
        &square,
        "--mu",
        "0.5",
        "--models",
        "FFFF",
        "--edge-margin",
        "0.05",
        "--json",
    ])
    .json();
    assert_eq!(kept["at_vertex"], serde_json::json!([]));
    for c in kept["contacts"].as_array().unwrap() {
        let (e, s) = (
            c["edge"].as_u64().unwrap() as usize,
            c["s"].as_f64().unwrap(),
        );
        assert!(to_vertex(&sv, e, s) >= 0.05, "{c}");
    }
    // regions: every segment's ends.
    let r: Value = polygrasp(&[
        "regions",
        &l,
        "--mu",
        "0.5",
        "--top",
        "4",
        "--edge-margin",
        &margin,
        "--json",
    ])
    .json();
    let regions = r["regions"].as_array().unwrap();
    assert!(regions.len() >= 2);
    for seg in regions.iter().flat_map(|r| r.as_array().unwrap()) {
        let e = seg["edge"].as_u64().unwrap() as usize;
        for s in seg["s"].as_array().unwrap() {
            assert!(
                to_vertex(&lv, e, s.as_f64().unwrap()) >= d * (1.0 - 1e-9),
                "{seg}"
            );
        }
    }
    // map: the mapped finger's intervals, and no row inside the margin has any.
    let hex = asset("grasps/hexagon-three.json");
    let m: Value = polygrasp(&[
        "map",
        &hex,
        "--edge-margin",
        "0.1",
        "--resolution",
        "20",
        "--json",
    ])
    .json();
    for row in m["rows"].as_array().unwrap() {
        let s2 = row["s2"].as_f64().unwrap();
        let intervals = row["intervals"].as_array().unwrap();
        if s2.min(1.0 - s2) < 0.1 {
            assert!(intervals.is_empty(), "{row}");
        }
        for iv in intervals {
            let (lo, hi) = (iv[0].as_f64().unwrap(), iv[1].as_f64().unwrap());
            assert!(lo >= 0.1 - 1e-12 && hi <= 0.9 + 1e-12, "{row}");
        }
    }
    // plan: every stop and every slide's ends.
    let antipodal = asset("grasps/hexagon-antipodal.json");
    let p: Value = polygrasp(&[
        "plan",
        &antipodal,
        "--to",
        "0:0.5,4:0.5,3:0.3",
        "--edge-margin",
        "0.05",
        "--json",
    ])
    .json();
    assert_eq!(p["found"], true);
    let hv = vertices_of(&antipodal);
    for mv in p["moves"].as_array().unwrap() {
        for end in ["from", "to"] {
            let (e, s) = (
                mv[end]["edge"].as_u64().unwrap() as usize,
                mv[end]["s"].as_f64().unwrap(),
            );
            assert!(to_vertex(&hv, e, s) >= 0.05 * (1.0 - 1e-9), "{mv}");
        }
    }
    // check: a contact inside the margin is named; the tolerance's cube stays out of it.
    let c: Value = polygrasp(&[
        "check",
        &hex,
        "--contacts-only",
        "--contact",
        "0:0.05",
        "--contact",
        "2:0.5",
        "--contact",
        "4:0.5",
        "--edge-margin",
        "0.1",
        "--json",
    ])
    .json();
    assert_eq!(c["reach"]["reachable"], false);
    assert_eq!(c["reach"]["in_margin"], serde_json::json!([1]));
    // Its grasp fails 0.3464 away (a finger at s 0.154); kept 0.3 from the vertices, every grasp
    // of the allowed parts holds.
    let t: Value = polygrasp(&["check", &hex, "--tolerance", "--json"]).json();
    assert!(
        t["position_tolerance_upper"].as_f64().unwrap() < 0.35,
        "{t}"
    );
    let t: Value = polygrasp(&[
        "check",
        &hex,
        "--tolerance",
        "--edge-margin",
        "0.3",
        "--json",
    ])
    .json();
    assert_eq!(t["position_tolerance_upper"], Value::Null, "{t}");
    assert_eq!(t["reach"]["edge_margin"], 0.3);
    // Bad margins: one line, exit 2.
    assert_bad_input(
        &polygrasp(&[
            "sample",
            &l,
            "-n",
            "5",
            "--mu",
            "0.5",
            "--edge-margin",
            "-1",
        ]),
        "--edge-margin -1: must be a finite number >= 0, got -1",
    );
    assert_bad_input(
        &polygrasp(&["regions", &l, "--mu", "0.5", "--edge-margin", "5"]),
        "--edge-margin 5: leaves no place on any edge: the longest is 2.000000, less than twice the margin",
    );
    assert_bad_input(
        &polygrasp(&["map", &hex, "--atlas", "--edge-margin", "0.1"]),
        "--atlas: an edge margin is not drawn in an atlas; map one triple with --edges",
    );
}

/// A stop at a budget is its own outcome, exit 3 with `complete: false`, in every verb that can
/// stop early; a proof of no answer stays exit 1.
#[test]
fn a_stop_at_a_budget_exits_3() {
    let antipodal = asset("grasps/hexagon-antipodal.json");
    let goal = "0:0.5,4:0.5,3:0.3";
    let r = polygrasp(&[
        "plan",
        &antipodal,
        "--to",
        goal,
        "--max-nodes",
        "1",
        "--json",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    let v: Value = r.json();
    assert_eq!(
        (v["found"].clone(), v["complete"].clone()),
        (Value::Bool(false), Value::Bool(false))
    );
    assert_eq!(v["stopped_by"], "budget");
    let r = polygrasp(&[
        "plan",
        &antipodal,
        "--to",
        goal,
        "--max-sweeps",
        "2",
        "--json",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    // The default budget finds it; too few moves is a proof of no plan: exit 1, complete.
    assert_eq!(polygrasp(&["plan", &antipodal, "--to", goal]).code, 0);
    let r = polygrasp(&[
        "plan",
        &antipodal,
        "--to",
        goal,
        "--max-moves",
        "1",
        "--json",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert_eq!(r.json()["complete"], true);
    // best at its box budget, sample at its tries, regions at its time limit.
    let gear = asset("objects/gear-32.json");
    let r = polygrasp(&["best", &gear, "--mu", "0.3", "--max-boxes", "3", "--json"]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert_eq!(r.json()["complete"], false);
    let l = asset("objects/l-shape.json");
    let r = polygrasp(&[
        "sample",
        &l,
        "-n",
        "1000",
        "--mu",
        "0.5",
        "--max-tries",
        "10",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    let big = scene_file(
        "spread-600.json",
        &format!(r#"{{"vertices": {}, "mu": 0.5}}"#, ring_vertices(600)),
    );
    let r = polygrasp(&[
        "regions",
        &big,
        "--top",
        "3",
        "--time-limit",
        "0.001",
        "--json",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert_eq!(r.json()["complete"], false);
    for (flag, value, message) in [
        (
            "--max-nodes",
            "0",
            "--max-nodes: must be from 1 to 10000000, got 0",
        ),
        (
            "--max-sweeps",
            "0",
            "--max-sweeps: must be from 1 to 4000000, got 0",
        ),
    ] {
        assert_bad_input(
            &polygrasp(&["plan", &antipodal, "--to", goal, flag, value]),
            message,
        );
    }
}

#[test]
fn a_best_figure_draws_the_fingers_discs_when_they_have_a_radius() {
    let svg = std::env::temp_dir().join(format!("polygrasp-best-{}.svg", std::process::id()));
    let figure = |radius: &[&str]| {
        let l_shape = asset("objects/l-shape.json");
        let args = [
            &["best", &l_shape, "--mu", "0.3"][..],
            radius,
            &["-o", svg.to_str().unwrap()],
        ];
        let r = polygrasp(&args.concat());
        assert_eq!(r.code, 0, "{}", r.stderr);
        std::fs::read_to_string(&svg).unwrap()
    };
    let dashed = |text: &str| {
        text.split("<circle")
            .skip(1)
            .filter(|c| c.split('>').next().unwrap().contains("stroke-dasharray"))
            .count()
    };
    let points = figure(&[]);
    let discs = figure(&["--finger-radius", "0.2"]);
    // One dashed disc per finger, named in the legend; none for point fingers.
    assert_eq!((dashed(&points), dashed(&discs)), (0, 3));
    assert!(discs.contains("each finger a disc of radius 0.2, touching its contact from outside"));
    assert!(!points.contains("each finger a disc"));
}
