//! The exact slide intervals against the reference queries of `tests/data/slide_cases.json`
//! (an independent implementation): every interval end and every breakpoint to 1e-9.

use polygrasp::closure::{Contact, ContactModel, Grasp};
use polygrasp::geometry::{Point, Polygon};
use polygrasp::region::slide;
use serde_json::Value;

fn model(v: &Value) -> ContactModel {
    match v["model"].as_str().unwrap() {
        "frictional" => ContactModel::Frictional {
            mu: v["mu"].as_f64().unwrap(),
        },
        _ => ContactModel::Frictionless,
    }
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn slide_intervals_match_the_reference() {
    let path = format!("{}/tests/data/slide_cases.json", env!("CARGO_MANIFEST_DIR"));
    let d: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut checked = 0;
    let mut with_intervals = 0;
    for q in d["queries"].as_array().unwrap() {
        if q["boundary"].as_bool().unwrap() {
            continue;
        }
        let name = q["name"].as_str().unwrap();
        let v: Vec<[f64; 2]> = q["polygon"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
            .collect();
        let polygon = Polygon::from_coords(&v).unwrap();
        let center = Point::new(
            q["center"][0].as_f64().unwrap(),
            q["center"][1].as_f64().unwrap(),
        );
        let mut contacts: Vec<Contact> = q["fixed"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| Contact {
                edge: c["edge"].as_u64().unwrap() as usize,
                s: c["s"].as_f64().unwrap(),
                model: model(c),
            })
            .collect();
        let sl = &q["slide"];
        contacts.push(Contact {
            edge: sl["edge"].as_u64().unwrap() as usize,
            s: 0.5,
            model: model(sl),
        });
        let grasp = Grasp::new(&polygon, Some(center), &contacts).unwrap();
        let got = slide(&grasp, 2, model(sl)).unwrap();
        let want: Vec<Vec<f64>> = q["intervals"]
            .as_array()
            .unwrap()
            .iter()
            .map(floats)
            .collect();
        assert_eq!(
            got.intervals.len(),
            want.len(),
            "{name}: {:?} vs {want:?}",
            got.intervals
        );
        for (g, w) in got.intervals.iter().zip(&want) {
            assert!(
                (g.lo - w[0]).abs() < 1e-9 && (g.hi - w[1]).abs() < 1e-9,
                "{name}: {g:?} vs {w:?}"
            );
        }
        let bp = floats(&q["breakpoints"]);
        assert_eq!(
            got.breakpoints.len(),
            bp.len(),
            "{name}: {:?} vs {bp:?}",
            got.breakpoints
        );
        for (g, w) in got.breakpoints.iter().zip(&bp) {
            assert!((g - w).abs() < 1e-9, "{name}: breakpoint {g} vs {w}");
        }
        assert!(got.undecided.is_empty(), "{name}");
        checked += 1;
        with_intervals += usize::from(!want.is_empty());
    }
    assert!(
        checked >= 35 && with_intervals >= 15,
        "{checked} {with_intervals}"
    );
}
