//! The user's own numbering: a polygon and its reversed vertex list (clockwise) describe one
//! object, and the same physical grasp on them gives the same physical answer in every verb.
//!
//! Reversing the list maps vertex `i` to `n - 1 - i`, so edge `j` of the one is edge
//! `n - 2 - j (mod n)` of the other, run the other way: the point at `s` is the point at
//! `1 - s`. Every edge and `s` a verb prints for the reversed file must be the image of the
//! original's under that map, and every point, normal, force and wrench the same.

use crate::util::{polygrasp, root, scene_file};
use serde_json::{json, Value};

/// A scene file and its reversed twin, with the contacts moved to the same physical places.
struct Twins {
    n: usize,
    forward: String,
    reversed: String,
}

impl Twins {
    fn of(asset: &str, tag: &str) -> Twins {
        let text = std::fs::read_to_string(root(asset)).unwrap();
        let scene: Value = serde_json::from_str(&text).unwrap();
        let n = scene["vertices"].as_array().unwrap().len();
        let mut twin = scene.clone();
        let mut vertices = scene["vertices"].as_array().unwrap().clone();
        vertices.reverse();
        twin["vertices"] = Value::Array(vertices);
        for c in twin["contacts"].as_array_mut().unwrap() {
            let edge = c["edge"].as_u64().unwrap() as usize;
            c["edge"] = json!(edge_map(n, edge));
            c["s"] = json!(1.0 - c["s"].as_f64().unwrap());
        }
        Twins {
            n,
            forward: root(asset).to_string_lossy().into_owned(),
            reversed: scene_file(&format!("reversed-{tag}.json"), &twin.to_string()),
        }
    }

    /// `polygrasp VERB FILE FLAGS --json` on both files: `forward`'s flags on the original,
    /// `reversed`'s (the same flags in the reversed file's numbering) on its twin.
    fn json(&self, verb: &str, forward: &[&str], reversed: &[&str]) -> (Value, Value) {
        let run = |file: &str, flags: &[&str]| {
            let mut args = vec![verb, file];
            args.extend(flags);
            args.push("--json");
            let r = polygrasp(&args);
            assert!(r.code <= 1, "{verb} {flags:?}: {}", r.stderr);
            serde_json::from_str::<Value>(&r.stdout).unwrap()
        };
        (run(&self.forward, forward), run(&self.reversed, reversed))
    }

    /// An edge list `J,K,...` in the reversed file's numbering.
    fn edges(&self, text: &str) -> String {
        text.split(',')
            .map(|e| edge_map(self.n, e.parse().unwrap()).to_string())
            .collect::<Vec<_>>()
            .join(",")
    }

    /// A place list `E:S,E:S,...` in the reversed file's numbering.
    fn places(&self, text: &str) -> String {
        text.split(',')
            .map(|p| {
                let (e, s) = p.split_once(':').unwrap();
                let s: f64 = s.parse().unwrap();
                format!("{}:{}", edge_map(self.n, e.parse().unwrap()), 1.0 - s)
            })
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// Edge `j` of an `n`-gon is edge `n - 2 - j (mod n)` of its reversed list.
fn edge_map(n: usize, j: usize) -> usize {
    (2 * n - 2 - j) % n
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("a number: {v}"))
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs())),
        "{what}: {a} vs {b}"
    );
}

fn close_all(a: &Value, b: &Value, what: &str) {
    match (a, b) {
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{what}: {a} vs {b}");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                close_all(p, q, &format!("{what}[{i}]"));
            }
        }
        (Value::Null, Value::Null) => {}
        _ => close(num(a), num(b), what),
    }
}

/// Intervals `[[lo, hi], ...]` of `s` in the reversed numbering: `[[1 - hi, 1 - lo], ...]`,
/// last first.
fn flip_intervals(v: &Value) -> Value {
    let mut out: Vec<Value> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|iv| json!([1.0 - num(&iv[1]), 1.0 - num(&iv[0])]))
        .collect();
    out.reverse();
    Value::Array(out)
}

#[test]
fn check_reports_the_same_contacts_in_the_files_numbering() {
    for (asset, tag) in [
        ("assets/grasps/l-shape-three.json", "l"),
        ("assets/grasps/wedge-20-fnn.json", "wedge"),
        ("assets/grasps/square-four-frictionless.json", "square"),
    ] {
        let t = Twins::of(asset, tag);
        let (a, b) = t.json("check", &["--critical-mu"], &["--critical-mu"]);
        assert_eq!(a["status"], b["status"], "{asset}");
        assert_eq!(a["configuration"], b["configuration"], "{asset}");
        assert!(b.get("reversed").is_none());
        for key in ["epsilon", "rho"] {
            close(num(&a[key]), num(&b[key]), key);
        }
        close_all(&a["critical_mu"], &b["critical_mu"], "critical_mu");
        close_all(&a["center"], &b["center"], "center");
        close_all(&a["focus"], &b["focus"], "focus");
        for (ca, cb) in a["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .zip(b["contacts"].as_array().unwrap())
        {
            let edge = ca["edge"].as_u64().unwrap() as usize;
            assert_eq!(cb["edge"], json!(edge_map(t.n, edge)), "{asset}");
            close(1.0 - num(&ca["s"]), num(&cb["s"]), "s");
            close_all(&ca["point"], &cb["point"], "point");
            close_all(&ca["normal"], &cb["normal"], "normal");
        }
    }
}

#[test]
fn slide_intervals_are_in_the_files_numbering() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-slide");
    for finger in ["1", "2", "3"] {
        for model in ["frictionless", "frictional"] {
            let flags = ["--finger", finger, "--model", model];
            let (a, b) = t.json("slide", &flags, &flags);
            let edge = a["edge"].as_u64().unwrap() as usize;
            assert_eq!(b["edge"], json!(edge_map(t.n, edge)));
            close_all(
                &flip_intervals(&a["intervals"]),
                &b["intervals"],
                "intervals",
            );
            let (da, db) = (
                a["details"].as_array().unwrap(),
                b["details"].as_array().unwrap(),
            );
            for (x, y) in da.iter().zip(db.iter().rev()) {
                close_all(&x["from"], &y["to"], "from/to");
                close(num(&x["length"]), num(&y["length"]), "length");
            }
        }
    }
}

#[test]
fn forces_are_the_same_forces() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-forces");
    let flags = ["--wrench", "0.3,-1,0.2"];
    let (a, b) = t.json("forces", &flags, &flags);
    close_all(&a["asked"], &b["asked"], "asked");
    close_all(&a["applied"], &b["applied"], "applied");
    close_all(&a["normal_forces"], &b["normal_forces"], "normal forces");
    // Tangential components run along increasing s, which the reversed file runs the other way.
    let minus = |v: &Value| {
        json!(v
            .as_array()
            .unwrap()
            .iter()
            .map(|x| -num(x))
            .collect::<Vec<_>>())
    };
    close_all(
        &minus(&a["tangential_forces"]),
        &b["tangential_forces"],
        "tangential",
    );
    // Without closure, the wrench named as impossible is the same wrench.
    let no = Twins::of(
        "assets/grasps/triangle-midpoints-frictionless.json",
        "tri-forces",
    );
    let run = |file: &str| polygrasp(&["forces", file, "--wrench", "0.3,-1,0.2"]);
    let (ra, rb) = (run(&no.forward), run(&no.reversed));
    assert_eq!(ra.code, 1);
    assert!(ra.stdout.starts_with("no forces: the grasp has no closure"));
    assert_eq!(ra.stdout, rb.stdout);
}

#[test]
fn map_rows_are_in_the_files_numbering() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-map");
    let (a, b) = t.json(
        "map",
        &["--edges", "4,1", "--resolution", "16"],
        &["--edges", &t.edges("4,1"), "--resolution", "16"],
    );
    close(1.0 - num(&a["s1"]), num(&b["s1"]), "s1");
    close(num(&a["fraction"]), num(&b["fraction"]), "fraction");
    close(
        num(&a["max_epsilon"]),
        num(&b["max_epsilon"]),
        "max_epsilon",
    );
    let (ra, rb) = (a["rows"].as_array().unwrap(), b["rows"].as_array().unwrap());
    assert_eq!(ra.len(), 16);
    for (x, y) in ra.iter().zip(rb.iter().rev()) {
        close(1.0 - num(&x["s2"]), num(&y["s2"]), "s2");
        close_all(&flip_intervals(&x["intervals"]), &y["intervals"], "row");
    }
}

#[test]
fn regions_plans_and_best_grasps_are_the_same() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-regions");
    let (a, b) = t.json(
        "regions",
        &["--edges", "0,4,1"],
        &["--edges", &t.edges("0,4,1")],
    );
    let (ra, rb) = (
        a["regions"].as_array().unwrap(),
        b["regions"].as_array().unwrap(),
    );
    assert!(!ra.is_empty());
    assert_eq!(ra.len(), rb.len());
    for (x, y) in ra.iter().zip(rb) {
        for (f, g) in x.as_array().unwrap().iter().zip(y.as_array().unwrap()) {
            let edge = f["edge"].as_u64().unwrap() as usize;
            assert_eq!(g["edge"], json!(edge_map(t.n, edge)));
            close_all(&flip_intervals(&json!([f["s"]]))[0], &g["s"], "segment");
        }
    }

    let t = Twins::of("assets/grasps/hexagon-antipodal.json", "hex-plan");
    let goal = "0:0.5,4:0.5,3:0.3";
    let (a, b) = t.json("plan", &["--to", goal], &["--to", &t.places(goal)]);
    assert_eq!(a["found"], json!(true));
    assert_eq!(b["found"], json!(true));
    close(num(&a["swept"]), num(&b["swept"]), "swept");
    let (ma, mb) = (
        a["moves"].as_array().unwrap(),
        b["moves"].as_array().unwrap(),
    );
    assert_eq!(ma.len(), mb.len());
    for (x, y) in ma.iter().zip(mb) {
        assert_eq!(x["finger"], y["finger"]);
        assert_eq!(x["kind"], y["kind"]);
        for end in ["from", "to"] {
            let edge = x[end]["edge"].as_u64().unwrap() as usize;
            assert_eq!(y[end]["edge"], json!(edge_map(t.n, edge)), "{end}");
            close(1.0 - num(&x[end]["s"]), num(&y[end]["s"]), end);
        }
    }

    let t = Twins::of("assets/grasps/l-shape-three.json", "l-best");
    let (a, b) = t.json("best", &["--models", "FFN"], &["--models", "FFN"]);
    // One physical problem: each file's certified bound holds over the other's best grasp, and
    // the two bests are within the search's gap (its default, 1e-3) of each other.
    let (ea, eb) = (num(&a["epsilon"]), num(&b["epsilon"]));
    let (ua, ub) = (num(&a["upper_bound"]), num(&b["upper_bound"]));
    assert!(ea <= ub + 1e-12 && eb <= ua + 1e-12, "{a} {b}");
    assert!((ea - eb).abs() <= 1e-3, "{a} {b}");
}

#[test]
fn sampled_scenes_are_written_as_the_file_gave_them() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-sample");
    let r = polygrasp(&["sample", &t.reversed, "-n", "20", "--seed", "3", "--scenes"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let read = |file: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap()
    };
    let given = read(&t.reversed);
    let original = read(&t.forward)["vertices"].clone();
    for line in r.stdout.lines() {
        let scene: Value = serde_json::from_str(line).unwrap();
        close_all(&scene["vertices"], &given["vertices"], "vertices");
        // Each line is a grasp with closure in the reversed file's numbering, and the same
        // grasp moved to the original file's numbering has closure there too.
        let f = scene_file("reversed-sampled.json", line);
        assert_eq!(polygrasp(&["check", &f]).code, 0, "{line}");
        let mut forward = scene.clone();
        forward["vertices"] = original.clone();
        for c in forward["contacts"].as_array_mut().unwrap() {
            let edge = c["edge"].as_u64().unwrap() as usize;
            c["edge"] = json!(edge_map(t.n, edge));
            c["s"] = json!(1.0 - num(&c["s"]));
        }
        let g = scene_file("forward-sampled.json", &forward.to_string());
        assert_eq!(polygrasp(&["check", &g]).code, 0, "{forward}");
    }
    assert_eq!(r.stdout.lines().count(), 20);
}

/// The figure of a clockwise file shows the object as given: its dots (contacts, center,
/// focus) sit where the original file's do.
#[test]
fn figures_show_the_object_as_given() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-draw");
    let dots = |file: &str| {
        let out = scene_file("twin.svg", "");
        let r = polygrasp(&["draw", file, "-o", &out]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let svg = std::fs::read_to_string(&out).unwrap();
        let mut dots: Vec<(i64, i64)> = svg
            .split("<circle")
            .skip(1)
            .map(|c| {
                let attr = |name: &str| {
                    let at = c.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                    let v: f64 = c[at..at + c[at..].find('"').unwrap()].parse().unwrap();
                    (v * 100.0).round() as i64
                };
                (attr("cx"), attr("cy"))
            })
            .collect();
        dots.sort();
        dots
    };
    let (a, b) = (dots(&t.forward), dots(&t.reversed));
    assert!(a.len() >= 4, "{a:?}");
    assert_eq!(a, b);
}

/// A wrench the mirror changes (`x -> -x` maps `(fx, fy, mz)` to `(-fx, fy, -mz)`): `plan --wrench`
/// and `check --task-wrench` on a clockwise file answer for the wrench as the file gives it. With
/// the wrench left mirrored, the reversed file would answer for the other one, which differs
/// here (the teeth: asserted on the original file).
#[test]
fn wrenches_the_mirror_changes_are_the_files_wrenches() {
    let t = Twins::of("assets/grasps/l-shape-three.json", "l-wrench");
    let (w, mirrored) = ("0.5,-1,0.3", "-0.5,-1,-0.3");
    let goal = "1:0.5,4:0.5,5:0.5";
    let (a, b) = t.json(
        "plan",
        &["--to", goal, "--wrench", w],
        &["--to", &t.places(goal), "--wrench", w],
    );
    assert_eq!(
        (a["found"].clone(), b["found"].clone()),
        (json!(true), json!(true))
    );
    let (ma, mb) = (
        a["moves"].as_array().unwrap(),
        b["moves"].as_array().unwrap(),
    );
    assert_eq!(ma.len(), mb.len());
    for (x, y) in ma.iter().zip(mb) {
        assert_eq!((&x["finger"], &x["kind"]), (&y["finger"], &y["kind"]));
        for end in ["from", "to"] {
            let edge = x[end]["edge"].as_u64().unwrap() as usize;
            assert_eq!(y[end]["edge"], json!(edge_map(t.n, edge)), "{end}");
            close(1.0 - num(&x[end]["s"]), num(&y[end]["s"]), end);
        }
    }
    close_all(&a["wrench"], &b["wrench"], "wrench");
    let json_of = |args: &[&str]| -> Value {
        let r = polygrasp(args);
        assert!(r.code <= 1, "{args:?}: {}", r.stderr);
        serde_json::from_str(&r.stdout).unwrap()
    };
    let flag = format!("--wrench={mirrored}");
    let other = json_of(&["plan", &t.forward, "--to", goal, &flag, "--json"]);
    assert_ne!(
        other["moves"].as_array().unwrap().len(),
        ma.len(),
        "the mirrored wrench must plan differently for the test to bite"
    );
    let (a, b) = t.json("check", &["--task-wrench", w], &["--task-wrench", w]);
    close(num(&a["task_scale"]), num(&b["task_scale"]), "task scale");
    assert_eq!(a["task_limiting"], b["task_limiting"]);
    let flag = format!("--task-wrench={mirrored}");
    let other = json_of(&["check", &t.forward, &flag, "--json"]);
    assert!(
        (num(&other["task_scale"]) - num(&a["task_scale"])).abs() > 1e-3,
        "{other} {a}"
    );
}
