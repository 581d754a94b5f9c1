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
