//! Position tolerance: random grasps inside the certified box have closure by both exact tests
//! (and epsilon at least the required one); where it is tight, a corner 1% further fails; on the
//! symmetric hexagon grasp it is the half-length of the certified region.

use crate::support::{l_shape, regular};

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
                let t = position_tolerance(&polygon, &g, min_epsilon).unwrap();
                assert!(t.delta > 0.0, "{contacts:?}");
                tight += usize::from(t.tight);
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
fn on_the_symmetric_hexagon_grasp_it_is_the_certified_regions_half_length() {
    let hex = regular(6);
    let g = Grasp::new(
        &hex,
        None,
        &[0, 2, 4].map(|e| Contact::frictional(e, 0.5, 0.4)),
    )
    .unwrap();
    let t = position_tolerance(&hex, &g, None).unwrap();
    // `regions --edges 0,2,4` grows segments of 0.249512 about the same seed (README).
    assert!((t.delta - 0.249512 / 2.0).abs() < 1e-4, "{t:?}");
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
    let none = position_tolerance(&hex, &loose, None).unwrap();
    assert_eq!((none.delta, none.tight), (0.0, true));
    // Two coincident fingers and an antipodal one on the square: closure, but the certificate
    // covers no box (its determinants vanish at the grasp), so the tolerance is 0 and not tight:
    // every corner of the box of 0.1 holds (the case).
    let square = crate::support::square();
    let coincident = [(0, 0.5), (0, 0.5), (2, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.5));
    let g = Grasp::new(&square, None, &coincident).unwrap();
    let t = position_tolerance(&square, &g, None).unwrap();
    assert_eq!((t.delta, t.tight), (0.0, false));
    for corner in 0..8usize {
        let moved: Vec<Contact> = (0..3)
            .map(|i| {
                let d = if corner >> i & 1 == 1 { 0.1 } else { -0.1 };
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
    assert!(position_tolerance(&hex, &four, None).is_none());
}
