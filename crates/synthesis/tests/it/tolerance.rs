//! Position tolerance: random grasps inside the certified box have closure by both exact tests
//! (and epsilon at least the required one); where it is tight, a corner 1% further fails; on the
//! symmetric hexagon grasp it is the half-length of the certified region.

use crate::support::{l_shape, regular};
use polygrasp_geometry::Polygon;

use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{Contact, Grasp, Verdict};
use polygrasp_synthesis::tolerance::position_tolerance;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn every_grasp_within_the_tolerance_holds() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let mut u = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let (mut tested, mut tight) = (0, 0);
    for polygon in [regular(6), l_shape()] {
        let n = polygon.num_edges();
        let mut found = 0;
        while found < 25 {
            let contacts: Vec<Contact> = (0..3)
                .map(|i| {
                    let (e, s) = ((u() * n as f64) as usize % n, 0.1 + 0.8 * u());
                    if i == 1 {
                        Contact::frictionless(e, s)
                    } else {
                        Contact::frictional(e, s, 0.6)
                    }
                })
                .collect();
            let g = Grasp::new(&polygon, None, &contacts).unwrap();
            if verdict(&g, HULL_TOL) != Verdict::Closure {
                continue;
            }
            found += 1;
            let eps = epsilon_l1(&g);
            for min_epsilon in [None, Some(0.5 * eps)] {
                let t = position_tolerance(&polygon, &g, min_epsilon, 0.0).unwrap();
                assert!(t.delta > 0.0, "{contacts:?}");
                tight += usize::from(t.tight);
                if t.tight {
                    // Tight: a cube at most 1% larger has a grasp that fails (no closure, or
                    // epsilon below the one required), and the one named is in it and fails.
                    let u = t.upper.expect("a tight tolerance has a refuted cube");
                    assert!(u <= 1.01 * t.delta, "{contacts:?} {t:?}");
                    if let Some(at) = t.counterexample {
                        let moved: Vec<Contact> = (0..3)
                            .map(|i| Contact {
                                s: at[i],
                                ..contacts[i]
                            })
                            .collect();
                        for (m, c) in moved.iter().zip(&contacts) {
                            let l = polygon.edges()[c.edge].length;
                            assert!((m.s - c.s).abs() * l <= u * (1.0 + 1e-12), "{t:?}");
                        }
                        let h = Grasp::new(&polygon, None, &moved).unwrap();
                        assert_ne!(crate::rational::verdict(&h), Verdict::Closure, "{t:?}");
                    }
                }
                for _ in 0..200 {
                    let moved: Vec<Contact> = contacts
                        .iter()
                        .map(|c| {
                            let l = polygon.edges()[c.edge].length;
                            let s = (c.s + (2.0 * u() - 1.0) * t.delta / l).clamp(1e-6, 1.0 - 1e-6);
                            Contact { s, ..*c }
                        })
                        .collect();
                    let h = Grasp::new(&polygon, None, &moved).unwrap();
                    assert_eq!(
                        verdict(&h, HULL_TOL),
                        Verdict::Closure,
                        "{contacts:?} {t:?}"
                    );
                    assert_eq!(paper_verdict(&h), Verdict::Closure, "{contacts:?} {t:?}");
                    if let Some(e) = min_epsilon {
                        assert!(epsilon_l1(&h) >= e, "{contacts:?} {t:?}");
                    }
                    tested += 1;
                }
            }
        }
    }
    assert_eq!(tested, 2 * 2 * 25 * 200);
    // The test has teeth: in most grasps the certificate is what fails, exactly at a corner.
    assert!(tight > 40, "{tight}");
}

#[test]
fn on_the_symmetric_hexagon_grasp_it_ends_where_a_grasp_fails() {
    let hex = regular(6);
    let g = Grasp::new(
        &hex,
        None,
        &[0, 2, 4].map(|e| Contact::frictional(e, 0.5, 0.4)),
    )
    .unwrap();
    let t = position_tolerance(&hex, &g, None, 0.0).unwrap();
    // The corner certificate of the whole cube stopped at 0.124756 (half the segments the
    // README's `regions --edges 0,2,4` grew); the cover goes to where a grasp fails, just
    // beyond.
    assert!(t.delta > 0.3 && t.tight, "{t:?}");
    assert!(t.upper.unwrap() - t.delta < 1e-5, "{t:?}");
    // Without closure, nothing; four contacts are not covered.
    let loose = Grasp::new(
        &hex,
        None,
        &[
            Contact::frictionless(0, 0.5),
            Contact::frictionless(1, 0.5),
            Contact::frictionless(3, 0.5),
        ],
    )
    .unwrap();
    let none = position_tolerance(&hex, &loose, None, 0.0).unwrap();
    assert_eq!((none.delta, none.tight), (0.0, true));
    // Two coincident fingers and an antipodal one on the square: closure, and now a cube about
    // it (the coincident fingers' equal rays have parallel forces, a pair decided by the edges
    // alone); the corner certificate alone covered no box at all. Every corner of the cube
    // holds, by the exact verdict.
    let square = crate::support::square();
    let coincident = [(0, 0.5), (0, 0.5), (2, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.5));
    let g = Grasp::new(&square, None, &coincident).unwrap();
    let t = position_tolerance(&square, &g, None, 0.0).unwrap();
    assert!(t.delta > 0.1 && t.tight, "{t:?}");
    for corner in 0..8usize {
        let moved: Vec<Contact> = (0..3)
            .map(|i| {
                let d = if corner >> i & 1 == 1 {
                    t.delta
                } else {
                    -t.delta
                };
                Contact::frictional(coincident[i].edge, 0.5 + d, 0.5)
            })
            .collect();
        let h = Grasp::new(&square, None, &moved).unwrap();
        assert_eq!(verdict(&h, HULL_TOL), Verdict::Closure, "{moved:?}");
    }
    let four = Grasp::new(
        &hex,
        None,
        &[0, 1, 2, 3].map(|e| Contact::frictional(e, 0.5, 0.4)),
    )
    .unwrap();
    assert!(position_tolerance(&hex, &four, None, 0.0).is_none());
}

/// Whether every grasp of an `n^3` grid over the cube of `delta` about `s` (clipped to the edges
/// as the tolerance clips it) has closure, by the exact hull verdict.
fn grid_holds(polygon: &Polygon, contacts: &[Contact], delta: f64, n: usize) -> bool {
    let at = |i: usize, k: usize| {
        let c = contacts[i];
        let l = polygon.edges()[c.edge].length;
        let lo = (c.s - delta / l).max(1e-6);
        let hi = (c.s + delta / l).min(1.0 - 1e-6);
        lo + (hi - lo) * k as f64 / (n - 1) as f64
    };
    let mut g = Grasp::new(polygon, None, contacts).unwrap();
    (0..n * n * n).all(|k| {
        for i in 0..3 {
            g.move_contact(i, at(i, [k % n, k / n % n, k / (n * n)][i]));
        }
        verdict(&g, HULL_TOL) == Verdict::Closure
    })
}

/// The tolerance of `contacts` against the largest delta whose 11^3 grid holds (by bisection:
/// an upper bound of the truth, a grid only missing failures): at least 1/1.2 of it, sound on a
/// 21^3 grid, and below the smallest cube found to fail. Returns the tolerance and the grid's.
fn against_the_grid(polygon: &Polygon, contacts: &[Contact]) -> (f64, f64) {
    let g = Grasp::new(polygon, None, contacts).unwrap();
    let t = position_tolerance(polygon, &g, None, 0.0).unwrap();
    let longest = contacts
        .iter()
        .map(|c| polygon.edges()[c.edge].length)
        .fold(0.0, f64::max);
    let (mut good, mut bad) = (0.0, longest);
    if grid_holds(polygon, contacts, bad, 11) {
        good = bad;
    }
    while bad - good > 1e-4 * longest {
        let mid = 0.5 * (good + bad);
        if grid_holds(polygon, contacts, mid, 11) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    assert!(
        t.delta >= good / 1.2,
        "{contacts:?}: {t:?}, the grid's {good}"
    );
    assert!(
        grid_holds(polygon, contacts, t.delta, 21),
        "{contacts:?}: {t:?}"
    );
    match t.upper {
        Some(u) => {
            // The refutation is real: a grasp of the cube of `u` without closure.
            assert!(u >= t.delta, "{contacts:?}: {t:?}");
            let at = t.counterexample.expect("a closure failure");
            let moved: Vec<Contact> = (0..3)
                .map(|i| Contact {
                    s: at[i],
                    ..contacts[i]
                })
                .collect();
            for (m, c) in moved.iter().zip(contacts) {
                let l = polygon.edges()[c.edge].length;
                assert!(
                    (m.s - c.s).abs() * l <= u * (1.0 + 1e-12),
                    "{moved:?} {t:?}"
                );
            }
            let h = Grasp::new(polygon, None, &moved).unwrap();
            assert_ne!(verdict(&h, HULL_TOL), Verdict::Closure, "{moved:?}");
            assert_ne!(crate::rational::verdict(&h), Verdict::Closure, "{moved:?}");
        }
        // Nothing fails up to the longest edge: the whole (clipped) edges hold.
        None => assert_eq!(t.delta, longest, "{contacts:?}: {t:?}"),
    }
    let _ = bad;
    (t.delta, good)
}

#[test]
fn tolerances_are_within_1_2_of_a_dense_grid() {
    // The C-part: the end faces of its arms and its back, mu 0.4. The corner
    // certificate of the whole cube stopped at 0.05 (two fingers' opposite rays on one line
    // make a pair's determinants vanish on a surface through the cube); every grasp on the
    // three whole edges holds.
    let c = crate::support::c_part();
    let arms = [1, 5, 7].map(|e| Contact::frictional(e, 0.5, 0.4));
    let (delta, grid) = against_the_grid(&c, &arms);
    assert_eq!((delta, grid), (3.0, 3.0));
    // Lower friction and the back finger off centre: the limit is inside the edges.
    let (mut inside, mut rng) = (0, ChaCha8Rng::seed_from_u64(30));
    let mut u = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    for polygon in [c, regular(6), l_shape()] {
        let n = polygon.num_edges();
        let mut found = 0;
        while found < 8 {
            let contacts: Vec<Contact> = (0..3)
                .map(|_| {
                    Contact::frictional(
                        (u() * n as f64) as usize % n,
                        0.1 + 0.8 * u(),
                        0.1 + 0.5 * u(),
                    )
                })
                .collect();
            let g = Grasp::new(&polygon, None, &contacts).unwrap();
            if verdict(&g, HULL_TOL) != Verdict::Closure {
                continue;
            }
            found += 1;
            let (delta, _) = against_the_grid(&polygon, &contacts);
            let longest = contacts
                .iter()
                .map(|c| polygon.edges()[c.edge].length)
                .fold(0.0, f64::max);
            inside += usize::from(delta < longest);
        }
    }
    // The test has teeth: most limits are inside the edges, where the grid decides.
    assert!(inside >= 16, "{inside}");
}
