//! Every reference case of `tests/data/` (computed by an independent exact implementation) gets
//! the verdict and the epsilon recorded there; cases flagged `boundary` are skipped.

use polygrasp::closure::{check, CheckOptions, Contact, ContactModel, Grasp, Verdict};
use polygrasp::geometry::{Point, Polygon};
use serde_json::Value;

fn data(name: &str) -> Value {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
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

fn run(file: &str) {
    let d = data(file);
    let polygon = Polygon::from_coords(&coords(&d["polygon"])).unwrap();
    let center = Point::new(
        d["center"][0].as_f64().unwrap(),
        d["center"][1].as_f64().unwrap(),
    );
    assert!(
        (polygon.centroid() - center).norm() < 1e-12,
        "{file}: centroid"
    );
    let mut checked = 0;
    let mut failures = Vec::new();
    for (i, g) in d["grasps"].as_array().unwrap().iter().enumerate() {
        if g["boundary"].as_bool().unwrap() {
            continue;
        }
        let contacts: Vec<Contact> = g["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(contact)
            .collect();
        let grasp = Grasp::new(&polygon, Some(center), &contacts).unwrap();
        assert!((grasp.rho() - d["rho"].as_f64().unwrap()).abs() < 1e-12);
        let report = check(&grasp, &CheckOptions::default()).unwrap();
        let want = if g["closure"].as_bool().unwrap() {
            Verdict::Closure
        } else {
            Verdict::NoClosure
        };
        let eps = g["epsilon"].as_f64().unwrap();
        if report.verdict != want || (report.epsilon - eps).abs() > 1e-9 {
            failures.push(format!(
                "{file} grasp {i} ({}): got {:?} eps {}, want {:?} eps {eps}",
                g["category"], report.verdict, report.epsilon, want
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

/// The cases the reference flags as within 1e-5 of a verdict change: polygrasp may call them
/// `boundary`, but when it decides one it must decide it as the reference does.
#[test]
fn near_boundary_cases_are_never_decided_wrongly() {
    for file in [
        "wedge_20deg.json",
        "pentagon.json",
        "trapezoid.json",
        "u_shape.json",
        "convex_7gon.json",
    ] {
        let d = data(file);
        let polygon = Polygon::from_coords(&coords(&d["polygon"])).unwrap();
        for g in d["grasps"].as_array().unwrap() {
            if !g["boundary"].as_bool().unwrap() {
                continue;
            }
            let contacts: Vec<Contact> = g["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .map(contact)
                .collect();
            let grasp = Grasp::new(&polygon, None, &contacts).unwrap();
            let v = check(&grasp, &CheckOptions::default()).unwrap().verdict;
            if v != Verdict::Boundary {
                assert_eq!(
                    v.is_closure(),
                    g["closure"].as_bool().unwrap(),
                    "{file}: {g}"
                );
            }
        }
    }
}

/// The paper's test, which shares no decision code with the hull test, decides the same
/// reference cases the same way.
#[test]
fn the_papers_test_agrees_with_the_reference() {
    use polygrasp::closure::paper::paper_check;
    let mut undecided = Vec::new();
    for file in [
        "wedge_20deg.json",
        "pentagon.json",
        "trapezoid.json",
        "u_shape.json",
        "convex_7gon.json",
    ] {
        let d = data(file);
        let polygon = Polygon::from_coords(&coords(&d["polygon"])).unwrap();
        for (i, g) in d["grasps"].as_array().unwrap().iter().enumerate() {
            if g["boundary"].as_bool().unwrap() {
                continue;
            }
            let contacts: Vec<Contact> = g["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .map(contact)
                .collect();
            let grasp = Grasp::new(&polygon, None, &contacts).unwrap();
            let p = paper_check(&grasp);
            match p.verdict {
                Verdict::Boundary => undecided.push(format!("{file} {i} {}", g["category"])),
                v => assert_eq!(
                    v.is_closure(),
                    g["closure"].as_bool().unwrap(),
                    "{file} grasp {i} ({}): {p:?}",
                    g["category"]
                ),
            }
        }
    }
    assert!(undecided.is_empty(), "{undecided:?}");
}
