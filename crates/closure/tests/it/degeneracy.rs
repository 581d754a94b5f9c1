//! Degenerate inputs: scales from 1e-6 to 1e6, nearly collinear vertices, contacts next to a
//! vertex, and polygons of 100,000 vertices. The verdict stays three-valued, the two exact tests
//! agree wherever neither says `boundary`, and scaling changes nothing.

use crate::support::model;

use polygrasp_closure::geometry::{Point, Polygon};
use polygrasp_closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{check, CheckOptions, Contact, Grasp};
use proptest::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

fn agree(g: &Grasp, boundary: &AtomicUsize) -> Result<Verdict, TestCaseError> {
    let (h, p) = (verdict(g, HULL_TOL), paper_verdict(g));
    if h != Verdict::Boundary && p != Verdict::Boundary {
        prop_assert_eq!(h, p);
    } else {
        boundary.fetch_add(1, Ordering::Relaxed);
    }
    Ok(h)
}

/// Grasps either test called `boundary`, per property: checked against a bound at every case,
/// so that a change turning decisions into `boundary` fails (the agreement skips them).
static SCALED_BOUNDARY: AtomicUsize = AtomicUsize::new(0);
static COLLINEAR_BOUNDARY: AtomicUsize = AtomicUsize::new(0);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// A pentagon scaled by 1e-6 to 1e6 and moved far off the origin in proportion.
    #[test]
    fn scale_from_1e_minus_6_to_1e6(
        log_k in -6.0f64..6.0,
        edges in proptest::array::uniform3(0usize..5),
        s in proptest::array::uniform3(0.001f64..0.999),
        mus in proptest::array::uniform3(prop_oneof![Just(None), (0.05f64..1.5).prop_map(Some)]),
        offset in (-3.0f64..3.0, -3.0f64..3.0),
    ) {
        let k = 10f64.powf(log_k);
        let base: Vec<[f64; 2]> = (0..5).map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 5.0 + 0.1;
            [t.cos() * (1.0 + 0.2 * (i % 2) as f64), t.sin()]
        }).collect();
        let scaled: Vec<[f64; 2]> = base.iter().map(|p| [(p[0] + offset.0) * k, (p[1] + offset.1) * k]).collect();
        let c: Vec<Contact> = (0..3).map(|i| Contact { edge: edges[i], s: s[i], model: model(mus[i]) }).collect();
        let g1 = Grasp::new(&Polygon::from_coords(&base).unwrap(), None, &c).unwrap();
        let g2 = Grasp::new(&Polygon::from_coords(&scaled).unwrap(), None, &c).unwrap();
        let (v1, v2) = (agree(&g1, &SCALED_BOUNDARY)?, agree(&g2, &SCALED_BOUNDARY)?);
        // None of 2,000 today: at most 1%.
        prop_assert!(SCALED_BOUNDARY.load(Ordering::Relaxed) <= 20);
        if v1 != Verdict::Boundary && v2 != Verdict::Boundary {
            prop_assert_eq!(v1, v2);
            let e1 = check(&g1, &CheckOptions::default()).unwrap().epsilon;
            let e2 = check(&g2, &CheckOptions::default()).unwrap().epsilon;
            prop_assert!((e1 - e2).abs() <= 1e-9 * (1.0 + e1), "{} vs {}", e1, e2);
        }
    }

    /// A square with a vertex pushed 1e-10 to 1e-4 off the middle of its bottom edge (two nearly
    /// collinear edges), fingers anywhere, including on the two short ones.
    #[test]
    fn nearly_collinear_vertices(
        log_h in -10.0f64..-4.0,
        up in any::<bool>(),
        edges in proptest::array::uniform3(0usize..5),
        s in proptest::array::uniform3(0.001f64..0.999),
        mus in proptest::array::uniform3(prop_oneof![Just(None), (0.05f64..1.5).prop_map(Some)]),
    ) {
        let h = 10f64.powf(log_h) * if up { 1.0 } else { -1.0 };
        let p = Polygon::from_coords(&[[0.0, 0.0], [0.5, h], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let c: Vec<Contact> = (0..3).map(|i| Contact { edge: edges[i], s: s[i], model: model(mus[i]) }).collect();
        agree(&Grasp::new(&p, None, &c).unwrap(), &COLLINEAR_BOUNDARY)?;
        prop_assert!(COLLINEAR_BOUNDARY.load(Ordering::Relaxed) <= 20);
    }
}

#[test]
fn contacts_within_1e_minus_12_of_a_vertex_are_decided_or_boundary() {
    let p = Polygon::from_coords(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]).unwrap();
    let mut decided = 0;
    for s in [1e-12, 1e-9, 0.5, 1.0 - 1e-12] {
        for t in [1e-12, 0.3, 1.0 - 1e-12] {
            let c = [
                Contact::frictional(0, s, 0.5),
                Contact::frictional(2, t, 0.5),
                Contact::frictionless(1, 0.5),
            ];
            let g = Grasp::new(&p, None, &c).unwrap();
            let (h, q) = (verdict(&g, HULL_TOL), paper_verdict(&g));
            if h != Verdict::Boundary && q != Verdict::Boundary {
                assert_eq!(h, q, "s {s} t {t}");
                decided += 1;
            }
        }
    }
    assert!(decided >= 8, "{decided}");
}

/// 100,000 vertices: validation sorts the edges once (n log n), the centroid and the largest
/// radius are one pass, the check itself does not depend on n. A quadratic step would take
/// minutes here.
#[test]
fn a_polygon_of_100000_vertices() {
    let n = 100_000;
    let v: Vec<Point> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            Point::new(t.cos(), (1.0 + 0.3 * (3.0 * t).cos()) * t.sin())
        })
        .collect();
    let p = Polygon::new(v).unwrap();
    assert_eq!(p.num_edges(), n);
    // Three frictional fingers at 120 degrees on a near-circle: closure.
    let c = [
        Contact::frictional(0, 0.5, 0.3),
        Contact::frictional(n / 3, 0.5, 0.3),
        Contact::frictional(2 * n / 3, 0.5, 0.3),
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure);
    assert_eq!(paper_verdict(&g), Verdict::Closure);
    // A bow tie of 100,000 vertices: the crossing is found.
    let mut bow: Vec<[f64; 2]> = (0..n / 2).map(|i| [i as f64 / n as f64, 0.0]).collect();
    bow.extend((0..n / 2).map(|i| [i as f64 / n as f64, if i % 2 == 0 { 1.0 } else { -1.0 }]));
    assert!(matches!(
        Polygon::from_coords(&bow),
        Err(polygrasp_closure::geometry::GeometryError::SelfIntersecting { .. })
    ));
}

/// Regression (found by the `check` fuzzer): a vertex 4e9 away puts the centroid far from the
/// contacts, every moment about it is dominated by one lever, and the two tests, rounding
/// differently, parted ways (the paper's saw rank 2). Both now decide in the contacts' local
/// frame, which changes no sign and restores the precision.
#[test]
fn a_center_far_from_the_contacts_costs_no_precision() {
    let p = Polygon::from_coords(&[
        [0.0, 0.0],
        [0.5000000000000002, 0.8660254037844387],
        [-0.49990000001, 4037844387.0],
        [-1.0, 1.2e-16],
        [-0.5000000000000004, -0.28660254037844384],
        [0.49999999999999933, -0.8620254037849],
    ])
    .unwrap();
    let c = [
        Contact::frictional(0, 0.5, 5.4),
        Contact::frictional(3, 0.5, 5.4),
        Contact::frictional(4, 0.5, 5.4),
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    assert!(g.rho() > 1e9);
    let h = verdict(&g, HULL_TOL);
    assert_eq!(h, Verdict::Closure);
    assert_eq!(paper_verdict(&g), h);
    // The same contacts about a center next to them: the same verdict.
    let near = Grasp::new(&p, Some(Point::new(0.0, 0.0)), &c).unwrap();
    assert_eq!(verdict(&near, HULL_TOL), h);
}

/// A needle of unit length beside a vertex 4e9 away, two fingers at the needle's middle on its
/// two sides (found by the fuzzer): the hull and the paper's test once disagreed on the verdict
/// the rounding gave, then both said `boundary`. On the input as written it is decided exactly,
/// as the rational reference decides it, by both tests.
#[test]
fn a_needle_beside_a_far_vertex_is_decided_as_written() {
    for tip in [-0.00050003, -0.00012003] {
        let polygon = Polygon::from_coords(&[
            [0.0, 0.0],
            [0.5000000000000001, 4037844387.0],
            [-5.499999999998, 0.866025403787],
            [-0.0, 1.0e-16],
            [tip, -0.866072837405686],
        ])
        .unwrap();
        let contacts =
            [(0, 0.305), (3, 0.5), (4, 0.5)].map(|(e, s)| Contact::frictional(e, s, 5.4));
        let g = Grasp::new(&polygon, None, &contacts).unwrap();
        let want = crate::rational::verdict(&g);
        assert_eq!(verdict(&g, HULL_TOL), want, "tip {tip}");
        assert_eq!(paper_verdict(&g), want, "tip {tip}");
    }
}
