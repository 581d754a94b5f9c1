//! The three-valued verdicts where the answer is known by construction: at a verdict change, on
//! it exactly and `1e-13` to `1e-3` either side, by the hull test (both its paths) and the
//! paper's, with the boundary answers counted so that a change turning decisions into
//! `boundary` (or the reverse) fails.
//!
//! Two frictional fingers at `(a, 0)` and `(b, 1)` on the unit square hold exactly when the line
//! between them is inside both friction cones: `|b - a| < mu` (the tangent of its angle to the
//! normals). With `mu = 0.5`, `a = 0.25` and `b = 0.75 + delta`, the change is at `delta = 0`
//! exactly (every number exact in binary): no closure for `delta >= 0`, closure for `delta < 0`.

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
fn at_a_verdict_change_no_test_contradicts_the_truth_and_each_decides_beyond_its_band() {
    let mut boundary = [0usize; 2];
    for magnitude in [
        0.0, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-3,
    ] {
        for delta in [magnitude, -magnitude] {
            let g = at_delta(delta);
            let truth = if delta < 0.0 {
                Verdict::Closure
            } else {
                Verdict::NoClosure
            };
            let answers = [
                verdict(&g, HULL_TOL),
                verdict_without_fast_path(&g, HULL_TOL),
                paper_verdict(&g),
            ];
            for (name, v) in ["hull", "hull (full path)", "paper"].iter().zip(answers) {
                // A definite answer is the true one, always.
                assert!(
                    v == truth || v == Verdict::Boundary,
                    "{name} at delta {delta:e}: {v:?}, truly {truth:?}"
                );
                // Far enough from the change, everything is decided.
                if magnitude >= 1e-8 {
                    assert_eq!(v, truth, "{name} at delta {delta:e}");
                }
            }
            let [hull, full, paper] = answers;
            assert_eq!(
                hull, full,
                "the two paths of the hull test at delta {delta:e}"
            );
            boundary[0] += usize::from(hull == Verdict::Boundary);
            boundary[1] += usize::from(paper == Verdict::Boundary);
            // The hull test: the exact coincidence (the cone's edge on the line, determinants
            // exactly zero) is decided exactly; within its band of the change it is boundary;
            // beyond, decided.
            if magnitude == 0.0 {
                assert_eq!(hull, Verdict::NoClosure, "the exact coincidence");
            } else if magnitude <= 1e-12 {
                assert_eq!(hull, Verdict::Boundary, "delta {delta:e}, inside the band");
            } else {
                assert_eq!(hull, truth, "delta {delta:e}, beyond the band");
            }
        }
    }
    // Boundary answers, counted: the hull test's at the four smallest nonzero offsets, the
    // paper's (whose band is wider) at the coincidence, those four, and three more on the
    // closure side.
    assert_eq!(boundary, [4, 9], "boundary answers (hull, paper)");
}

/// Two frictionless fingers at the middles of opposite edges 0 and 3 of the hexagon, with a third
/// finger (and sometimes a fourth) elsewhere: on a hexagon made of `cos` and `sin` the two
/// normals are on one line only up to rounding, so the first look rests on determinants in the
/// band and the resolution must decide; on a copy whose edges 0 and 3 are exactly vertical the
/// two normals are exactly one line, the determinants exactly zero, and the decision needs no
/// resolution. The same physical grasp on both: the resolved verdict must be the exact one.
#[test]
fn the_resolution_decides_as_the_exact_coincidence_does() {
    let rounded = crate::support::regular(6);
    let w = 3f64.sqrt() / 2.0;
    // The same hexagon turned by -30 degrees, edge k where it was: edge 0 from (w, -0.5) to
    // (w, 0.5), edge 3 from (-w, 0.5) to (-w, -0.5).
    let exact = polygrasp_geometry::Polygon::from_coords(&[
        [w, -0.5],
        [w, 0.5],
        [0.0, 1.0],
        [-w, 0.5],
        [-w, -0.5],
        [0.0, -1.0],
    ])
    .unwrap();
    let (mut resolved, mut compared, mut paper_resolved) = ([0usize; 2], 0, 0);
    for edge in [1, 2, 4, 5] {
        for s in [0.1, 0.3, 0.7, 0.9] {
            for third in [
                Contact::frictional(edge, s, 0.4),
                Contact::frictionless(edge, s),
            ] {
                let fourth = [
                    None,
                    Some(Contact::frictional(7 - edge, 0.4, 0.3)),
                    Some(Contact::frictionless((edge + 1) % 6, 0.5)),
                ];
                for fourth in fourth
                    .into_iter()
                    .filter(|f| f.is_none_or(|f| f.edge % 3 != 0))
                {
                    let mut contacts = vec![
                        Contact::frictionless(0, 0.5),
                        Contact::frictionless(3, 0.5),
                        third,
                    ];
                    contacts.extend(fourth);
                    let on_rounded = Grasp::new(&rounded, None, &contacts).unwrap();
                    let on_exact = Grasp::new(&exact, None, &contacts).unwrap();
                    let want = verdict_without_fast_path(&on_exact, HULL_TOL);
                    assert_ne!(want, Verdict::Boundary, "{contacts:?} on the exact copy");
                    let (origin, scale) = on_rounded.local_frame();
                    let unit = on_rounded.unit_wrenches_about(&origin, scale);
                    let first = polygrasp_closure::hull::decide(unit.as_slice(), HULL_TOL);
                    // The coincidence may itself sit on a verdict change (moving a finger off the
                    // line changes the verdict): then `boundary` is the honest answer on the
                    // rounded copy. Any decided answer is the exact one.
                    let got = verdict(&on_rounded, HULL_TOL);
                    assert!(
                        got == want || got == Verdict::Boundary,
                        "{contacts:?}: {got:?}"
                    );
                    if first == Verdict::Boundary && got == want {
                        resolved[usize::from(want == Verdict::Closure)] += 1;
                    }
                    if contacts.len() == 3 {
                        let paper = paper_verdict(&on_rounded);
                        assert!(
                            paper == want || paper == Verdict::Boundary,
                            "paper: {contacts:?}"
                        );
                        paper_resolved += usize::from(first == Verdict::Boundary && paper == want);
                    }
                    compared += 1;
                }
            }
        }
    }
    // Many first looks rest on the band, and the resolution settles them both ways.
    eprintln!(
        "{compared} grasps; the hull test's resolution decided {resolved:?} (no closure, closure), the paper's {paper_resolved}"
    );
    assert!(
        resolved[0] > 12 && resolved[1] > 8 && paper_resolved > 10,
        "{resolved:?} and {paper_resolved} of {compared} resolved"
    );
}
