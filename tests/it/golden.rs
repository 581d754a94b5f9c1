//! The JSON contract on the shipped assets: every verb's `--json` document (and its exit code)
//! for a fixed set of commands, compared byte for byte with the documents recorded in
//! `tests/data/golden/`. A change to any field, name, order or number shows here; when it is
//! meant (and in the changelog), record the new documents with `POLYGRASP_BLESS=1 cargo test
//! --test golden` and review the diff.

use crate::util::{polygrasp, root};

/// The commands: a name for the recorded file and the arguments (`--json` is added).
const COMMANDS: &[(&str, &[&str])] = &[
    (
        "check-triangle",
        &[
            "check",
            "assets/grasps/triangle-midpoints.json",
            "--explain",
            "--critical-mu",
            "--metrics",
            "--tolerance",
        ],
    ),
    (
        "check-frictionless",
        &[
            "check",
            "assets/grasps/triangle-midpoints-frictionless.json",
        ],
    ),
    (
        "check-square-four",
        &[
            "check",
            "assets/grasps/square-four-frictionless.json",
            "--epsilon",
            "linf",
        ],
    ),
    (
        "check-l-reach",
        &[
            "check",
            "assets/grasps/l-shape-three.json",
            "--finger-radius",
            "0.3",
            "--task-wrench",
            "0,-1,0",
        ],
    ),
    (
        "slide-wedge",
        &["slide", "assets/grasps/wedge-20-fnn.json", "--finger", "3"],
    ),
    (
        "slide-l-frictional",
        &[
            "slide",
            "assets/grasps/l-shape-three.json",
            "--finger",
            "2",
            "--model",
            "frictional",
        ],
    ),
    (
        "forces-triangle",
        &[
            "forces",
            "assets/grasps/triangle-midpoints.json",
            "--wrench",
            "0,-1,0.05",
        ],
    ),
    (
        "forces-none",
        &[
            "forces",
            "assets/grasps/triangle-midpoints-frictionless.json",
            "--wrench",
            "0,0,1",
        ],
    ),
    (
        "map-wedge",
        &[
            "map",
            "assets/grasps/wedge-20-fnn.json",
            "--edges",
            "0,2",
            "--resolution",
            "12",
        ],
    ),
    (
        "map-square-fingers",
        &[
            "map",
            "assets/grasps/square-four-frictionless.json",
            "--fingers",
            "1,3",
            "--resolution",
            "6",
        ],
    ),
    (
        "map-l-reach",
        &[
            "map",
            "assets/grasps/l-shape-three.json",
            "--resolution",
            "6",
            "--finger-radius",
            "0.2",
        ],
    ),
    (
        "atlas-hexagon",
        &[
            "map",
            "assets/objects/hexagon.json",
            "--atlas",
            "--mu",
            "0.4",
            "--resolution",
            "4",
        ],
    ),
    (
        "regions-hexagon",
        &[
            "regions",
            "assets/grasps/hexagon-three.json",
            "--edges",
            "0,2,4",
        ],
    ),
    (
        "plan-hexagon",
        &[
            "plan",
            "assets/grasps/hexagon-antipodal.json",
            "--to",
            "0:0.5,4:0.5,3:0.3",
        ],
    ),
    (
        "plan-none",
        &[
            "plan",
            "assets/grasps/hexagon-antipodal.json",
            "--to",
            "0:0.1,1:0.1,2:0.1",
            "--wrench",
            "0,1,0",
        ],
    ),
    (
        "sample-hexagon",
        &[
            "sample",
            "assets/objects/hexagon.json",
            "-n",
            "3",
            "--mu",
            "0.5",
            "--seed",
            "7",
        ],
    ),
    (
        "best-l",
        &[
            "best",
            "assets/objects/l-shape.json",
            "--mu",
            "0.3",
            "--models",
            "FFN",
        ],
    ),
];

#[test]
fn every_verbs_document_is_the_recorded_one() {
    let bless = std::env::var_os("POLYGRASP_BLESS").is_some();
    let mut differ = Vec::new();
    for (name, args) in COMMANDS {
        let mut all: Vec<&str> = args.to_vec();
        all.push("--json");
        // Paths relative to the package root, as recorded.
        let owned: Vec<String> = all
            .iter()
            .map(|a| {
                if a.starts_with("assets/") {
                    root(a).to_string_lossy().into_owned()
                } else {
                    a.to_string()
                }
            })
            .collect();
        let refs: Vec<&str> = owned.iter().map(String::as_str).collect();
        let r = polygrasp(&refs);
        assert!(r.code <= 1, "{name}: {}", r.stderr);
        let got = format!("exit {}\n{}", r.code, r.stdout);
        let file = root(&format!("tests/data/golden/{name}.json"));
        if bless {
            std::fs::write(&file, &got).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&file)
            .unwrap_or_else(|e| panic!("{}: {e} (record with POLYGRASP_BLESS=1)", file.display()));
        if got != want {
            differ.push(*name);
        }
    }
    assert!(
        differ.is_empty(),
        "documents differ from tests/data/golden: {differ:?}"
    );
    assert_eq!(COMMANDS.len(), 17);
}

/// A corpus of near-degenerate grasps: the unit square, a 2 x 1 rectangle and the L-shape (sides
/// exactly parallel), the shipped hexagon (opposite sides antiparallel within rounding), the
/// equilateral triangle; two to four fingers at exact quarters and eighths and `1e-9` from the
/// vertices, three in four frictional with one `mu` per grasp from `1e-6` to 2: fingers on one
/// side, on opposite sides, coincident, on normal lines and exactly on the boundary. From a fixed
/// seed, so the same lines every run.
fn degenerate_corpus(lines: usize) -> String {
    let hexagon = "[[1.0,0.0],[0.5000000000000001,0.8660254037844386],[-0.4999999999999998,0.8660254037844387],[-1.0,1.2e-16],[-0.5000000000000004,-0.8660254037844384],[0.49999999999999933,-0.866025403784439]]";
    let shapes: [(&str, usize); 5] = [
        ("[[0,0],[1,0],[1,1],[0,1]]", 4),
        ("[[0,0],[2,0],[2,1],[0,1]]", 4),
        ("[[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]", 6),
        (hexagon, 6),
        ("[[0,0],[1,0],[0.5,0.8660254037844386]]", 3),
    ];
    let s = [0.25, 0.5, 0.75, 1e-9, 1.0 - 1e-9, 0.125, 0.375];
    let mus = [0.5, 1.0, 0.25, 2.0, 1e-6];
    let mut x = 0x2545f4914f6cdd1du64;
    let mut next = |n: usize| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x % n as u64) as usize
    };
    let mut out = String::new();
    for id in 0..lines {
        let (vertices, edges) = shapes[next(shapes.len())];
        let k = [2, 3, 3, 3, 4][next(5)];
        let mu = mus[next(mus.len())];
        let contacts: Vec<String> = (0..k)
            .map(|_| {
                let (edge, at) = (next(edges), s[next(s.len())]);
                if next(4) < 3 {
                    format!(r#"{{"edge":{edge},"s":{at:?},"mu":{mu:?}}}"#)
                } else {
                    format!(r#"{{"edge":{edge},"s":{at:?},"model":"frictionless"}}"#)
                }
            })
            .collect();
        out.push_str(&format!(
            r#"{{"id":{id},"vertices":{vertices},"contacts":[{}]}}"#,
            contacts.join(",")
        ));
        out.push('\n');
    }
    out
}

/// The verdict, epsilon and critical friction of every line of the degenerate corpus, as
/// recorded (`tests/data/golden/batch-degenerate.ndjson`, recorded with the kernel before the
/// fast path took parallel rays and double-double signs, issue #29): a change of kernel that
/// changes one answer fails here. Bless as the module's doc says.
#[test]
fn batch_answers_on_the_degenerate_corpus_are_the_recorded_ones() {
    let corpus = degenerate_corpus(3000);
    let run = crate::util::polygrasp_stdin(
        &[
            "batch",
            "--critical-mu",
            "--fields",
            "id,status,epsilon,critical_mu",
        ],
        corpus.as_bytes(),
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let file = root("tests/data/golden/batch-degenerate.ndjson");
    if std::env::var_os("POLYGRASP_BLESS").is_some() {
        std::fs::write(&file, &run.stdout).unwrap();
        std::fs::write(root("target/degenerate-corpus.ndjson"), &corpus).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&file)
        .unwrap_or_else(|e| panic!("{}: {e} (record with POLYGRASP_BLESS=1)", file.display()));
    let differ: Vec<(&str, &str)> = run
        .stdout
        .lines()
        .zip(want.lines())
        .filter(|(a, b)| a != b)
        .take(5)
        .collect();
    assert!(
        differ.is_empty(),
        "first lines that differ (got, recorded): {differ:?}"
    );
    assert_eq!(run.stdout.lines().count(), want.lines().count());
    // The corpus is what it says: every verdict, many times.
    for status in ["\"closure\"", "\"no-closure\"", "\"boundary\""] {
        let n = want.matches(status).count();
        assert!(n > 30, "{status}: {n}");
    }
}
