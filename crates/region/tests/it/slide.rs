//! Slide intervals against dense re-checking: on random grasps, every grid point strictly inside
//! an interval has closure by the hull test, and every grid point outside has none (points within
//! 1e-7 of a breakpoint excepted). A missed root or a wrong merge fails this.

use crate::support::star;

use polygrasp_closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::slide;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn intervals_agree_with_a_dense_grid_of_hull_tests(
        angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..8),
        radii in proptest::collection::vec(0.3f64..1.0, 8),
        edges in proptest::array::uniform3(0usize..16),
        s in proptest::array::uniform3(0.02f64..0.98),
        mus in proptest::array::uniform3(prop_oneof![Just(None), (0.1f64..1.2).prop_map(Some)]),
        finger in 0usize..3,
        slide_mu in prop_oneof![Just(None), (0.1f64..1.2).prop_map(Some)],
    ) {
        let Some(p) = star(&angles, &radii) else { return Ok(()) };
        let model = |m: Option<f64>| m.map_or(ContactModel::Frictionless, |mu| ContactModel::Frictional { mu });
        let contacts: Vec<Contact> = (0..3)
            .map(|i| Contact { edge: edges[i] % p.num_edges(), s: s[i], model: model(mus[i]) })
            .collect();
        let g = Grasp::new(&p, None, &contacts).unwrap();
        let sliding = model(slide_mu);
        let r = slide(&g, finger, sliding).unwrap();
        let mut moved = g.with_contact(&p, finger, &Contact { model: sliding, ..contacts[finger] }).unwrap();
        for i in 1..400 {
            let t = i as f64 / 400.0;
            if r.breakpoints.iter().any(|b| (b - t).abs() < 1e-7) {
                continue;
            }
            moved.move_contact(finger, t);
            let v = verdict(&moved, HULL_TOL);
            if v == Verdict::Boundary {
                continue;
            }
            let inside = r.intervals.iter().any(|iv| iv.contains(t));
            prop_assert_eq!(inside, v == Verdict::Closure, "s = {}: {:?}", t, r.intervals);
        }
    }
}

/// Regression: two primitive wrenches turn parallel at s = 0.83125 (a cone edge of finger 1 along
/// one of finger 2), which once split the interval there as if that point had no closure; it has.
#[test]
fn a_root_where_two_wrenches_turn_parallel_does_not_split_the_interval() {
    let p = Polygon::from_coords(&[[0.0, 0.0], [3.0, 0.0], [2.2, 1.2], [0.6, 1.2]]).unwrap();
    let f = ContactModel::Frictional { mu: 0.4 };
    let c = [
        Contact {
            edge: 2,
            s: 0.7,
            model: f,
        },
        Contact {
            edge: 0,
            s: 0.45,
            model: f,
        },
        Contact {
            edge: 1,
            s: 0.5,
            model: ContactModel::Frictionless,
        },
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    let r = slide(&g, 0, f).unwrap();
    assert!(r.breakpoints.iter().any(|b| (b - 0.83125).abs() < 1e-12));
    assert!(
        r.intervals.iter().any(|iv| iv.contains(0.83125)),
        "{:?}",
        r.intervals
    );
    let mut at = g.clone();
    at.move_contact(0, 0.83125);
    assert_eq!(verdict(&at, HULL_TOL), Verdict::Closure);
}

/// Slides every finger of three frictional contacts `(edge, s)` (mu 0.4) on `vertices`, with
/// either model, and asserts that every interval is wider than the sweep's resolution and has
/// closure at its midpoint by the hull test.
fn every_interval_holds(vertices: &[[f64; 2]], at: [(usize, f64); 3]) {
    let p = Polygon::from_coords(vertices).unwrap();
    let f = ContactModel::Frictional { mu: 0.4 };
    let c = at.map(|(edge, s)| Contact { edge, s, model: f });
    let g = Grasp::new(&p, None, &c).unwrap();
    for (finger, contact) in c.iter().enumerate() {
        for model in [ContactModel::Frictionless, f] {
            let r = slide(&g, finger, model).unwrap();
            let mut moved = g
                .with_contact(&p, finger, &Contact { model, ..*contact })
                .unwrap();
            for iv in &r.intervals {
                assert!(
                    iv.width() > polygrasp_region::sweep::RESOLUTION,
                    "{:?}",
                    r.intervals
                );
                moved.move_contact(finger, 0.5 * (iv.lo + iv.hi));
                assert_ne!(
                    verdict(&moved, HULL_TOL),
                    Verdict::NoClosure,
                    "finger {finger}: {:?}",
                    r.intervals
                );
            }
        }
    }
}

/// Regression (found by the `slide` fuzzer): on this near-hexagon a determinant's root at the
/// vertex came out as s = 9e-17 and made the interval (0, 9e-17), whose midpoint has no closure.
/// Breakpoints within the sweep's resolution of the edge's ends are the vertices themselves.
#[test]
fn a_root_rounded_off_the_vertex_makes_no_sliver() {
    every_interval_holds(
        &[
            [0.0, 0.0],
            [0.5000000000000001, 0.8660254037844386],
            [-0.4999999999999998, 0.8660254037844387],
            [-1.0, 1.2e-16],
            [-0.5000000000000004, -0.8660254037844384],
            [1.4999999999949996, -0.866025403784439],
        ],
        [(0, 0.5), (2, 0.5), (4, 0.5)],
    );
}

/// Regression (found by the `slide` fuzzer): a vertex 826,506 away makes rho huge, so on a unit
/// edge a determinant moves by 1e-6 per unit s and its rounded zero at the vertex became a root
/// at 3.8e-11, with the sliver (0, 3.8e-11) reported as closure.
#[test]
fn a_rounded_zero_on_a_thin_edge_of_a_huge_polygon_is_the_vertex() {
    every_interval_holds(
        &[
            [0.0, 0.0],
            [0.5, 0.8660254037844386],
            [-0.4999999999999998, 0.8660254037888774],
            [-1.0, 1.2e-16],
            [-0.5004000000000004, -826506.0403784638],
            [0.49999999999999933, -0.800000395401558],
        ],
        [(0, 0.5), (2, 0.5), (2, 0.5)],
    );
}
