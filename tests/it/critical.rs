//! Critical friction: the 300 reference cases of an independent implementation
//! (`tests/data/critical_mu.json`: log-space bisection on an exact decision), a bisection on the
//! hull test on random grasps to 1e-12 relative, the verdict on both sides of every `mu*`, and
//! values derived by hand.

use polygrasp::closure::critical::{critical_mu, CriticalMu};
use polygrasp::closure::hull::{verdict, HULL_TOL};
use polygrasp::closure::{Contact, ContactModel, Grasp, Verdict};
use polygrasp::geometry::{Point, Polygon};
use serde_json::Value;

fn load(name: &str) -> Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/").to_string() + name;
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn polygon_of(name: &str) -> (Polygon, Point) {
    let v = load(&format!("{name}.json"));
    let coords: Vec<[f64; 2]> = v["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect();
    let c = &v["center"];
    (
        Polygon::from_coords(&coords).unwrap(),
        Point::new(c[0].as_f64().unwrap(), c[1].as_f64().unwrap()),
    )
}

fn with_mu(polygon: &Polygon, g: &Grasp, mu: f64) -> Grasp {
    let contacts: Vec<Contact> = g
        .contacts()
        .iter()
        .map(|c| Contact {
            edge: c.edge,
            s: c.s,
            model: if c.model.is_frictional() {
                ContactModel::Frictional { mu }
            } else {
                ContactModel::Frictionless
            },
        })
        .collect();
    Grasp::new(polygon, Some(g.center()), &contacts).unwrap()
}

#[test]
fn the_reference_cases_agree() {
    let data = load("critical_mu.json");
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 300);
    let (mut positive, mut zero, mut none) = (0, 0, 0);
    for case in cases {
        let (polygon, center) = polygon_of(case["polygon"].as_str().unwrap());
        let contacts: Vec<Contact> = case["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                let (edge, s) = (
                    c["edge"].as_u64().unwrap() as usize,
                    c["s"].as_f64().unwrap(),
                );
                match c["model"].as_str().unwrap() {
                    "frictional" => Contact::frictional(edge, s, c["mu"].as_f64().unwrap()),
                    _ => Contact::frictionless(edge, s),
                }
            })
            .collect();
        let g = Grasp::new(&polygon, Some(center), &contacts).unwrap();
        let got = critical_mu(&polygon, &g);
        match case["critical_mu"].as_f64() {
            None => {
                none += 1;
                assert_eq!(got, CriticalMu::Never, "{case}");
            }
            Some(0.0) => {
                zero += 1;
                assert_eq!(got, CriticalMu::Zero, "{case}");
            }
            Some(expected) => {
                positive += 1;
                let CriticalMu::At(mu) = got else {
                    panic!("{case}: {got:?}")
                };
                assert!(
                    ((mu - expected) / expected).abs() < 1e-11,
                    "{case}: {mu} vs {expected}"
                );
            }
        }
    }
    assert_eq!((positive, zero, none), (172, 26, 102));
}

#[test]
fn mu_star_matches_a_bisection_and_the_verdict_flips_there() {
    let mut x = 0x2545f4914f6cdd1du64;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let hexagon: Vec<[f64; 2]> = (0..6)
        .map(|i| {
            let a = i as f64 * std::f64::consts::PI / 3.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let l = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ];
    let (mut compared, mut zeros, mut nevers) = (0, 0, 0);
    let mut worst: f64 = 0.0;
    for polygon in [
        Polygon::from_coords(&hexagon).unwrap(),
        Polygon::from_coords(&l).unwrap(),
    ] {
        let n = polygon.num_edges();
        for _ in 0..400 {
            let k = 2 + (u() * 3.0) as usize;
            let contacts: Vec<Contact> = (0..k)
                .map(|_| {
                    let (edge, s) = ((u() * n as f64) as usize % n, 0.02 + 0.96 * u());
                    if u() < 0.7 {
                        Contact::frictional(edge, s, 1.0)
                    } else {
                        Contact::frictionless(edge, s)
                    }
                })
                .collect();
            let g = Grasp::new(&polygon, None, &contacts).unwrap();
            let at = |x: f64| verdict(&with_mu(&polygon, &g, x), HULL_TOL);
            let mu = match critical_mu(&polygon, &g) {
                CriticalMu::At(mu) => mu,
                // Zero: closure at the least mu already; never: none at the largest.
                CriticalMu::Zero => {
                    assert_eq!(at(1e-6), Verdict::Closure, "{contacts:?}");
                    zeros += 1;
                    continue;
                }
                CriticalMu::Never => {
                    assert_ne!(at(1e6), Verdict::Closure, "{contacts:?}");
                    nevers += 1;
                    continue;
                }
            };
            // Independent: bisection in log space on the hull test, twice: for where it first
            // says closure, and where it first says closure or boundary (the exact test's band
            // of `1e-12` about a verdict change, where rounding could give either sign).
            let bisect = |accept: &dyn Fn(Verdict) -> bool| {
                let (mut lo, mut hi) = (1e-6f64, 1e6f64);
                for _ in 0..200 {
                    let mid = (lo * hi).sqrt();
                    if accept(verdict(&with_mu(&polygon, &g, mid), HULL_TOL)) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                    if hi - lo <= 1e-15 * hi {
                        break;
                    }
                }
                hi
            };
            let firm = bisect(&|v| v == Verdict::Closure);
            let band = bisect(&|v| v != Verdict::NoClosure);
            assert!(
                band <= firm && firm - band <= 1e-8 + 1e-7 * firm,
                "{contacts:?}: band {band}..{firm}"
            );
            assert!(
                mu >= band * (1.0 - 1e-12) && mu <= firm * (1.0 + 1e-12),
                "{contacts:?}: {mu} outside the exact test's band {band}..{firm}"
            );
            worst = worst.max((mu - firm).abs());
            // Both sides, by the exact test: below the band no closure, above it closure.
            let width = (firm - band).max(1e-12 * firm);
            assert_eq!(at(band - width), Verdict::NoClosure, "{contacts:?}");
            assert_eq!(at(firm + width), Verdict::Closure, "{contacts:?}");
            compared += 1;
        }
    }
    assert!(
        compared > 150 && zeros > 20 && nevers > 50,
        "{compared} {zeros} {nevers}"
    );
    eprintln!("{compared} grasps with a mu*, {zeros} zero, {nevers} never; largest distance from the firm bisection {worst:e} (absolute)");
}

#[test]
fn hand_derived_values() {
    let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    // Two fingers on opposite sides at offset d: the line between them makes tan = d with the
    // normals, so mu* = d; aligned (d = 0) they hold for every mu > 0.
    for d in [0.1, 0.25, 0.5, 0.8] {
        let g = Grasp::new(
            &square,
            None,
            &[
                Contact::frictional(0, 0.1, 1.0),
                Contact::frictional(2, 0.9 - d, 1.0),
            ],
        )
        .unwrap();
        let CriticalMu::At(mu) = critical_mu(&square, &g) else {
            panic!()
        };
        assert!((mu - d).abs() < 1e-12 * d.max(1.0), "{d}: {mu}");
    }
    let aligned = Grasp::new(
        &square,
        None,
        &[
            Contact::frictional(0, 0.5, 1.0),
            Contact::frictional(2, 0.5, 1.0),
        ],
    )
    .unwrap();
    assert_eq!(critical_mu(&square, &aligned), CriticalMu::Zero);
    // Three frictionless fingers never hold; four on the square hold without friction at all.
    let three = Grasp::new(
        &square,
        None,
        &[
            Contact::frictionless(0, 0.5),
            Contact::frictionless(1, 0.5),
            Contact::frictionless(2, 0.3),
        ],
    )
    .unwrap();
    assert_eq!(critical_mu(&square, &three), CriticalMu::Never);
    let four: Vec<Contact> = [(0, 0.25), (1, 0.75), (2, 0.25), (3, 0.75)]
        .iter()
        .map(|&(e, s)| Contact::frictionless(e, s))
        .collect();
    assert_eq!(
        critical_mu(&square, &Grasp::new(&square, None, &four).unwrap()),
        CriticalMu::Zero
    );
    // Two fingers on one edge push the same way: no mu helps.
    let same = Grasp::new(
        &square,
        None,
        &[
            Contact::frictional(0, 0.2, 1.0),
            Contact::frictional(0, 0.8, 1.0),
        ],
    )
    .unwrap();
    assert_eq!(critical_mu(&square, &same), CriticalMu::Never);
}
