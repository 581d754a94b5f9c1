//! The three-valued verdicts where the answer is known by construction: at a verdict change, on
//! it exactly and `1e-13` to `1e-3` either side, by the hull test (both its paths) and the
//! paper's, with the boundary answers counted so that a change turning decisions into
//! `boundary` (or the reverse) fails.
//!
//! Two frictional fingers at `(a, 0)` and `(b, 1)` on the unit square hold exactly when the line
//! between them is inside both friction cones: `|b - a| < mu` (the tangent of its angle to the
//! normals). With `mu = 0.5`, `a = 0.25` and `b = 0.75 + delta`, the change is at `delta = 0`
//! exactly (every number exact in binary): the boundary at `delta = 0` (no closure, and a larger
//! `mu` gives closure), no closure for `delta > 0`, closure for `delta < 0`, each decided on the
//! input as written however small `delta` is.

use crate::support::square;

use polygrasp_closure::hull::{verdict, verdict_without_fast_path, Verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{Contact, Grasp};

/// The two-finger grasp of the module's doc at `delta`.
fn at_delta(delta: f64) -> Grasp {
    // Edge 2 of the square runs from (1, 1) to (0, 1): x = 1 - s.
    let top = 1.0 - (0.75 + delta);
    Grasp::new(
        &square(),
        None,
        &[
            Contact::frictional(0, 0.25, 0.5),
            Contact::frictional(2, top, 0.5),
        ],
    )
    .unwrap()
}

#[test]
fn at_a_verdict_change_every_test_decides_the_input_exactly() {
    let mut boundary = [0usize; 2];
    for magnitude in [
        0.0, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-3,
    ] {
        for delta in [magnitude, -magnitude] {
            let g = at_delta(delta);
            // The input as written: the top finger's float s, so the truth is the sign of the
            // float delta the rounding left (every offset here survives it), and at 0 exactly the
            // boundary (a larger mu gives closure).
            let truth = if delta < 0.0 {
                Verdict::Closure
            } else if delta > 0.0 {
                Verdict::NoClosure
            } else {
                Verdict::Boundary
            };
            assert_eq!(
                crate::rational::verdict(&g),
                truth,
                "the reference at {delta:e}"
            );
            let answers = [
                verdict(&g, HULL_TOL),
                verdict_without_fast_path(&g, HULL_TOL),
                paper_verdict(&g),
            ];
            for (name, v) in ["hull", "hull (full path)", "paper"].iter().zip(answers) {
                assert_eq!(v, truth, "{name} at delta {delta:e}");
            }
            boundary[0] += usize::from(answers[0] == Verdict::Boundary);
            boundary[1] += usize::from(answers[2] == Verdict::Boundary);
        }
    }
    // Boundary answers, counted: only at the coincidence itself (delta = 0 and -0).
    assert_eq!(boundary, [2, 2], "boundary answers (hull, paper)");
}

/// Two frictionless fingers at the middles of opposite edges 0 and 3 of the hexagon, with a third
/// finger (and sometimes a fourth) elsewhere: on a hexagon made of `cos` and `sin` the two
/// normals are on one line only up to rounding, on a copy whose edges 0 and 3 are exactly
/// vertical they are exactly one line. Each is its own input: every verdict is the rational
/// reference's, on both copies, by both tests; and the rounded copy's answers differ from the
/// exact copy's in 4 of the 32 (the input as written decides, not the shape it approximates).
#[test]
fn the_rounded_and_the_exact_hexagon_are_each_decided_as_written() {
    let rounded = crate::support::regular(6);
    let w = 3f64.sqrt() / 2.0;
    let exact = polygrasp_geometry::Polygon::from_coords(&[
        [w, -0.5],
        [w, 0.5],
        [0.0, 1.0],
        [-w, 0.5],
        [-w, -0.5],
        [0.0, -1.0],
    ])
    .unwrap();
    let (mut compared, mut differ) = (0, 0);
    // Per copy, how many of each verdict: closure, no closure, boundary.
    let mut counts = [[0usize; 3]; 2];
    for edge in [1, 2, 4, 5] {
        for s in [0.1, 0.3, 0.7, 0.9] {
            for third in [
                Contact::frictional(edge, s, 0.4),
                Contact::frictionless(edge, s),
            ] {
                let contacts = vec![
                    Contact::frictionless(0, 0.5),
                    Contact::frictionless(3, 0.5),
                    third,
                ];
                let mut answers = Vec::new();
                for polygon in [&rounded, &exact] {
                    let g = Grasp::new(polygon, None, &contacts).unwrap();
                    let want = crate::rational::verdict(&g);
                    assert_eq!(verdict(&g, HULL_TOL), want, "{contacts:?}");
                    assert_eq!(
                        verdict_without_fast_path(&g, HULL_TOL),
                        want,
                        "{contacts:?}"
                    );
                    assert_eq!(paper_verdict(&g), want, "paper: {contacts:?}");
                    counts[answers.len()][match want {
                        Verdict::Closure => 0,
                        Verdict::NoClosure => 1,
                        Verdict::Boundary => 2,
                    }] += 1;
                    answers.push(want);
                }
                differ += usize::from(answers[0] != answers[1]);
                compared += 1;
            }
        }
    }
    eprintln!("{compared} grasps, {differ} decided differently on the two copies: {counts:?}");
    assert_eq!(compared, 32);
    // On the exact copy no grasp holds (the two normals' wrenches are exact negatives, so the
    // third finger's one or two wrenches would have to span the remaining plane positively:
    // impossible with two); the rounded copy's tilt lets 4 of the 16 with a frictional third
    // finger hold, as the rational reference finds.
    assert_eq!(
        counts,
        [[4, 28, 0], [0, 32, 0]],
        "(closure, no closure, boundary) per copy"
    );
    assert_eq!(differ, 4, "decided differently on the two copies");
}
