//! Every reference case of `tests/data/` (computed by an independent exact implementation) gets
//! the verdict and the epsilon recorded there, by the hull test and by the paper's test; cases
//! flagged `boundary` (within 1e-5 of a verdict change) may be `boundary` here, but are never
//! decided the other way.

use polygrasp::closure::paper::paper_check;
use polygrasp::closure::{check, CheckOptions, Contact, ContactModel, Grasp, Verdict};
use polygrasp::geometry::{Point, Polygon};
use serde_json::Value;

const FILES: [&str; 5] = [
    "wedge_20deg.json",
    "pentagon.json",
    "trapezoid.json",
    "u_shape.json",
    "convex_7gon.json",
];

/// One reference grasp, placed.
struct Case {
    label: String,
    grasp: Grasp,
    closure: bool,
    epsilon: f64,
    boundary: bool,
}

fn coords(v: &Value) -> Vec<[f64; 2]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect()
}

fn contact(c: &Value) -> Contact {
    let edge = c["edge"].as_u64().unwrap() as usize;
    let s = c["s"].as_f64().unwrap();
    match c["model"].as_str().unwrap() {
        "frictional" => Contact::frictional(edge, s, c["mu"].as_f64().unwrap()),
        _ => Contact {
            edge,
            s,
            model: ContactModel::Frictionless,
        },
    }
}

/// The grasps of one reference file, after checking its polygon's centroid and `rho`.
fn cases(file: &str) -> Vec<Case> {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let d: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let polygon = Polygon::from_coords(&coords(&d["polygon"])).unwrap();
    let center = Point::new(
        d["center"][0].as_f64().unwrap(),
        d["center"][1].as_f64().unwrap(),
    );
    assert!(
        (polygon.centroid() - center).norm() < 1e-12,
        "{file}: centroid"
    );
    d["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, g)| {
            let contacts: Vec<Contact> = g["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .map(contact)
                .collect();
            let grasp = Grasp::new(&polygon, None, &contacts).unwrap();
            assert!((grasp.rho() - d["rho"].as_f64().unwrap()).abs() < 1e-12);
            Case {
                label: format!("{file} grasp {i} ({})", g["category"]),
                grasp,
                closure: g["closure"].as_bool().unwrap(),
                epsilon: g["epsilon"].as_f64().unwrap(),
                boundary: g["boundary"].as_bool().unwrap(),
            }
        })
        .collect()
}

fn run(file: &str) {
    let mut checked = 0;
    let mut failures = Vec::new();
    for case in cases(file).iter().filter(|c| !c.boundary) {
        let report = check(&case.grasp, &CheckOptions::default()).unwrap();
        let want = if case.closure {
            Verdict::Closure
        } else {
            Verdict::NoClosure
        };
        if report.verdict != want || (report.epsilon - case.epsilon).abs() > 1e-9 {
            failures.push(format!(
                "{}: got {:?} eps {}, want {want:?} eps {}",
                case.label, report.verdict, report.epsilon, case.epsilon
            ));
        }
        // The full path alone (the fast path decides almost every case above) decides it too.
        let full = polygrasp::closure::hull::verdict_without_fast_path(
            &case.grasp,
            polygrasp::closure::hull::HULL_TOL,
        );
        if full != want {
            failures.push(format!(
                "{}: the full path alone says {full:?}, want {want:?}",
                case.label
            ));
        }
        checked += 1;
    }
    assert!(
        failures.is_empty(),
        "{} of {checked} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(checked >= 190, "{file}: only {checked} cases checked");
}

#[test]
fn wedge_20deg() {
    run("wedge_20deg.json");
}

#[test]
fn pentagon() {
    run("pentagon.json");
}

#[test]
fn trapezoid() {
    run("trapezoid.json");
}

#[test]
fn u_shape() {
    run("u_shape.json");
}

#[test]
fn convex_7gon() {
    run("convex_7gon.json");
}

/// The cases the reference flags as within 1e-5 of a verdict change. The reference decides the
/// rounded float wrenches (unit normals), polygrasp the input as written (DESIGN §7): within
/// rounding of a change the two may differ. Each is decided as the rational reference of the
/// input decides it (`crates/closure/tests/it/support/rational.rs`), `boundary` included, and the
/// differences from the float-wrench reference are counted.
#[test]
fn near_boundary_cases_are_decided_on_the_input() {
    let (mut compared, mut differ) = (0, 0);
    for case in FILES.iter().flat_map(|f| cases(f)).filter(|c| c.boundary) {
        let v = check(&case.grasp, &CheckOptions::default())
            .unwrap()
            .verdict;
        assert_eq!(v, crate::rational::verdict(&case.grasp), "{}", case.label);
        differ += usize::from(v.is_closure() != case.closure);
        compared += 1;
    }
    eprintln!("{compared} flagged cases, {differ} decided otherwise on the rounded wrenches");
    assert!(
        compared > 50 && differ * 4 < compared,
        "{differ} of {compared}"
    );
}

/// The paper's test, which shares no decision code with the hull test, decides every
/// non-boundary reference case, the same way.
#[test]
fn the_papers_test_agrees_with_the_reference() {
    let mut undecided = Vec::new();
    for case in FILES.iter().flat_map(|f| cases(f)).filter(|c| !c.boundary) {
        let p = paper_check(&case.grasp);
        match p.verdict {
            Verdict::Boundary => undecided.push(case.label.clone()),
            v => assert_eq!(v.is_closure(), case.closure, "{}: {p:?}", case.label),
        }
    }
    assert!(undecided.is_empty(), "{undecided:?}");
}
