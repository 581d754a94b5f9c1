//! Exact on the input as written (DESIGN §7): every firm verdict of near-degenerate grasps
//! compared with an independent rational reference ([`crate::rational`]), and the
//! consistency the contract promises, as properties over the same families: closure monotone in
//! `mu` and in added contacts; closure iff `mu > critical_mu` at every `mu` tried; closure iff
//! epsilon > 0; forces iff closure; a positive task scale for every task iff closure. L1 and
//! L-inf epsilon against a rational facet enumeration up to `mu = 1e6` (the contract's largest).
//!
//! The families (all built from exact binary numbers where a coincidence is meant, so that the
//! coincidence is in the input): fingers `1e-6` to `1e-12` from vertices; two fingers on one
//! normal line (antipodal on the square and the octagon), with the line's tangent exactly `mu`
//! and one float either side; three normals through one point (the equilateral triangle's
//! midpoints, rounded); `mu` from `1e-6` to `1e6`.

use crate::rational;
use crate::support::{regular, square};
use polygrasp_closure::critical::{critical_mu, CriticalMu};
use polygrasp_closure::epsilon::{epsilon_l1, epsilon_linf};
use polygrasp_closure::forces::{contact_forces, ForcesError};
use polygrasp_closure::hull::{verdict, verdict_without_fast_path, Verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::task::{task_scale, ForceBound};
use polygrasp_closure::{check, CheckOptions, Contact, ContactModel, EpsilonMetric, Grasp};
use polygrasp_geometry::Polygon;

/// The near-vertex parameters, the middles, and exact quarters.
const NEAR: [f64; 10] = [
    1e-12,
    1e-9,
    1e-6,
    0.25,
    0.5,
    0.75,
    1.0 - 1e-6,
    1.0 - 1e-9,
    0.999_999_999_999,
    0.999_999_99,
];

const MUS: [f64; 10] = [1e-6, 1e-3, 0.1, 0.25, 0.4, 0.5, 1.0, 10.0, 1e4, 1e6];

/// A deterministic stream of indices.
fn stream(seed: u64) -> impl FnMut(usize) -> usize {
    let mut x = seed;
    move |n| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x % n as u64) as usize
    }
}

fn with_mu(c: &Contact, mu: f64) -> Contact {
    match c.model {
        ContactModel::Frictional { .. } => Contact::frictional(c.edge, c.s, mu),
        ContactModel::Frictionless => *c,
    }
}

/// The near-degenerate grasps of the module's doc: polygon, contacts (the frictional ones at
/// the `mu` they are tried at is set by the caller).
fn families() -> Vec<(Polygon, Vec<Contact>)> {
    let mut out = Vec::new();
    let octagon = regular(8);
    let triangle = regular(3);
    let mut next = stream(0x5eed);
    // Near-vertex fingers on the octagon, the square and the triangle.
    for polygon in [&octagon, &square(), &triangle] {
        let n = polygon.num_edges();
        for _ in 0..60 {
            let k = 2 + next(2);
            let contacts = (0..k)
                .map(|_| {
                    let (e, s) = (next(n), NEAR[next(NEAR.len())]);
                    if next(3) == 0 {
                        Contact::frictionless(e, s)
                    } else {
                        Contact::frictional(e, s, 1.0)
                    }
                })
                .collect();
            out.push((polygon.clone(), contacts));
        }
    }
    // The octagon: frictionless fingers near the ends of edges 1 and 0, a frictional one
    // next to a vertex of edge 4.
    for s in [0.999_999_99, 1.0 - 1e-12, 1e-9] {
        out.push((
            octagon.clone(),
            vec![
                Contact::frictionless(1, s),
                Contact::frictionless(0, s),
                Contact::frictional(4, 1e-9, 1.0),
            ],
        ));
    }
    // Antipodal pairs on the square (edge 2 runs from (1, 1) to (0, 1): x = 1 - s): the line
    // between (a, 0) and (1 - b, 1) has tangent |1 - b - a|, exactly a quarter or a half, and
    // the next floats beside.
    for (a, b) in [
        (0.25f64, 0.25f64),
        (0.25, 0.5),
        (0.5, 0.5),
        (0.125, 0.375),
        (0.1, 0.5),
    ] {
        for b in [
            b,
            f64::from_bits(b.to_bits() + 1),
            f64::from_bits(b.to_bits() - 1),
        ] {
            out.push((
                square(),
                vec![
                    Contact::frictional(0, a, 1.0),
                    Contact::frictional(2, b, 1.0),
                ],
            ));
            for third in [
                Contact::frictionless(1, 0.5),
                Contact::frictional(3, 0.3, 1.0),
            ] {
                out.push((
                    square(),
                    vec![
                        Contact::frictional(0, a, 1.0),
                        Contact::frictional(2, b, 1.0),
                        third,
                    ],
                ));
            }
            // Frictionless pairs on one normal line, and a frictional third finger.
            out.push((
                square(),
                vec![
                    Contact::frictionless(0, a),
                    Contact::frictionless(2, 1.0 - a),
                    Contact::frictional(1, b, 1.0),
                ],
            ));
        }
    }
    // Normals of the rounded triangle's midpoints meet near one point; the octagon's opposite
    // middles are on one line only up to its rounding.
    out.push((
        triangle.clone(),
        vec![
            Contact::frictionless(0, 0.5),
            Contact::frictionless(1, 0.5),
            Contact::frictional(2, 0.5, 1.0),
        ],
    ));
    for e in 0..4 {
        out.push((
            octagon.clone(),
            vec![
                Contact::frictionless(e, 0.5),
                Contact::frictionless(e + 4, 0.5),
                Contact::frictional((e + 2) % 8, 0.5, 1.0),
            ],
        ));
    }
    out
}

fn grasp(polygon: &Polygon, contacts: &[Contact], mu: f64) -> Grasp {
    let contacts: Vec<Contact> = contacts.iter().map(|c| with_mu(c, mu)).collect();
    Grasp::new(polygon, None, &contacts).unwrap()
}

/// Every verdict of both closure tests (and both paths of the hull test) is the reference's,
/// `boundary` included; and every answer kind occurs, so that the comparison is not idle.
#[test]
fn every_verdict_is_the_rational_one() {
    let mut counts = [0usize; 3];
    for (polygon, contacts) in families() {
        for mu in MUS {
            let g = grasp(&polygon, &contacts, mu);
            let want = rational::verdict(&g);
            let label = format!("{contacts:?} at mu {mu}");
            assert_eq!(verdict(&g, HULL_TOL), want, "hull: {label}");
            assert_eq!(
                verdict_without_fast_path(&g, HULL_TOL),
                want,
                "full: {label}"
            );
            assert_eq!(paper_verdict(&g), want, "paper: {label}");
            counts[match want {
                Verdict::Closure => 0,
                Verdict::NoClosure => 1,
                Verdict::Boundary => 2,
            }] += 1;
        }
    }
    eprintln!("closure, no closure, boundary: {counts:?}");
    // 624, 1844 and 12 when written.
    assert!(
        counts[0] > 500 && counts[1] > 500 && counts[2] >= 10,
        "{counts:?}"
    );
}

/// The cases, by hand: the antipodal pair at tangent exactly mu is the boundary (a rise
/// of mu closes it), one float less is closure, one float more no closure; adding a finger to a
/// boundary pair never makes a firm wrong answer.
#[test]
fn the_antipodal_pair_at_tangent_mu_is_exactly_the_boundary() {
    let at = |b: f64| {
        grasp(
            &square(),
            &[
                Contact::frictional(0, 0.25, 0.5),
                Contact::frictional(2, b, 0.5),
            ],
            0.5,
        )
    };
    let g = at(0.25);
    assert_eq!(verdict(&g, HULL_TOL), Verdict::Boundary);
    let mv = polygrasp_closure::input::boundary_move(&g).unwrap();
    assert!(mv.mu_rises && mv.ds.iter().all(|&d| d == 0), "{mv:?}");
    // b a float above a quarter: the top finger at x = 1 - b, a little nearer: closure.
    assert_eq!(
        verdict(&at(f64::from_bits(0.25f64.to_bits() + 1)), HULL_TOL),
        Verdict::Closure
    );
    assert_eq!(
        verdict(&at(f64::from_bits(0.25f64.to_bits() - 1)), HULL_TOL),
        Verdict::NoClosure
    );
    // The critical mu of the boundary pair is 0.5 exactly: closure iff mu > 0.5.
    assert_eq!(critical_mu(&square(), &g), CriticalMu::At(0.5));
}

/// Closure monotone in mu and in added contacts, closure iff mu > critical_mu, iff epsilon > 0
/// (both metrics), iff forces are found, iff every axis task has a positive scale.
#[test]
fn the_answers_are_consistent_with_each_other() {
    let mut next = stream(7);
    let (mut closures, mut others, mut below_rounding) = (0, 0, 0);
    for (polygon, contacts) in families() {
        let base = grasp(&polygon, &contacts, 1.0);
        let critical = critical_mu(&polygon, &base);
        let mut seen_closure = false;
        for mu in MUS {
            let g = grasp(&polygon, &contacts, mu);
            let v = verdict(&g, HULL_TOL);
            let closure = v == Verdict::Closure;
            let label = format!("{contacts:?} at mu {mu}");
            // Monotone in mu.
            assert!(closure || !seen_closure, "monotone: {label}");
            seen_closure |= closure;
            // Closure iff mu > critical_mu.
            let above = match critical {
                CriticalMu::Zero => true,
                CriticalMu::At(c) => mu > c,
                CriticalMu::Never => false,
            };
            let frictional = contacts.iter().any(|c| c.model.is_frictional());
            if frictional {
                assert_eq!(closure, above, "critical mu {critical:?}: {label}");
            }
            // Epsilon > 0 iff closure, both metrics.
            for metric in [EpsilonMetric::L1, EpsilonMetric::LInf] {
                let r = check(&g, &CheckOptions::with_metric(metric)).unwrap();
                assert_eq!(r.verdict, v);
                assert_eq!(
                    r.epsilon > 0.0,
                    closure,
                    "epsilon {metric:?} {}: {label}",
                    r.epsilon
                );
            }
            // Forces iff closure, but where closure holds by a margin below rounding (counted:
            // a few of these near-vertex families).
            let forces = contact_forces(&g, [0.1, -0.2, 0.05]);
            match forces {
                Err(ForcesError::BelowRounding) => {
                    assert!(closure, "{label}");
                    below_rounding += 1;
                }
                _ => assert_eq!(forces.is_ok(), closure, "forces {forces:?}: {label}"),
            }
            // Every axis task has a positive scale iff closure.
            let axes = [
                [1.0, 0.0, 0.0],
                [-1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 0.0, 1.0],
                [0.0, 0.0, -1.0],
            ];
            // (Closure by a margin below the rounding of the unit normals, where epsilon itself
            // is 0 on the rounded wrenches, may have a zero task scale: check reports both as
            // the smallest positive float.)
            let positive = axes
                .iter()
                .all(|t| task_scale(&g, &[*t], ForceBound::L1).unwrap().scale > 0.0);
            let rounded_zero = closure && epsilon_l1(&g) == 0.0;
            assert!(
                positive == closure || rounded_zero && !positive,
                "task scales: {label}"
            );
            // Adding a contact never loses closure.
            if closure {
                let mut more = contacts.clone();
                let n = polygon.num_edges();
                more.push(Contact::frictional(next(n), NEAR[next(NEAR.len())], 1.0));
                let bigger = grasp(&polygon, &more, mu);
                assert_eq!(
                    verdict(&bigger, HULL_TOL),
                    Verdict::Closure,
                    "added: {label}"
                );
                closures += 1;
            } else {
                others += 1;
            }
        }
    }
    eprintln!(
        "{closures} with closure ({below_rounding} by a margin below rounding), {others} without"
    );
    assert!(closures > 300 && others > 300, "{closures} {others}");
    assert!(
        below_rounding * 20 < closures,
        "{below_rounding} of {closures}"
    );
}

/// L1 and L-inf epsilon to 1e-9 relative of a rational facet enumeration of the same points,
/// at every mu up to 1e6, on four-contact grasps of a triangle and the square (the issue's
/// family: an overestimate of up to 12 times at mu above 3e4 before), L-inf on the first three
/// contacts of two of them at two mu (the rational enumeration over 27 points is slow).
#[test]
fn epsilon_is_the_rational_facet_enumeration_at_any_mu() {
    let triangle = Polygon::from_coords(&[[0.0, 0.0], [3.0, 0.0], [1.0, 2.0]]).unwrap();
    let mut next = stream(99);
    let mut compared = 0;
    for polygon in [&triangle, &square()] {
        let n = polygon.num_edges();
        for round in 0..8 {
            let contacts: Vec<Contact> = (0..4)
                .map(|_| Contact::frictional(next(n), 0.05 + 0.9 * next(1000) as f64 / 1000.0, 1.0))
                .collect();
            for mu in [0.3, 10.0, 1e3, 3e4, 2e5, 4.6e5, 1e6] {
                let g = grasp(polygon, &contacts, mu);
                let points = rational::epsilon_points(&g);
                let want = rational::inner_radius(&points);
                let got = epsilon_l1(&g);
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-300);
                assert!(
                    close(got, want) || got == want,
                    "L1 {got} vs {want}: {contacts:?} mu {mu}"
                );
                compared += usize::from(want > 0.0);
                // L-inf: the Minkowski sum of conv{0, rays} per contact, on the first three
                // contacts (27 points: the rational enumeration is O(m^4)).
                if round >= 2 || ![1e3, 1e6].contains(&mu) {
                    continue;
                }
                let g = grasp(polygon, &contacts[..3], mu);
                let points = rational::epsilon_points(&g);
                let mut sums = vec![[rational::q(0.0), rational::q(0.0), rational::q(0.0)]];
                for pair in points.chunks(2) {
                    let mut grown = Vec::new();
                    for s in &sums {
                        grown.push(s.clone());
                        for p in pair {
                            grown.push([&s[0] + &p[0], &s[1] + &p[1], &s[2] + &p[2]]);
                        }
                    }
                    sums = grown;
                }
                let want = rational::inner_radius(&sums);
                let got = epsilon_linf(&g).unwrap();
                assert!(
                    close(got, want) || got == want,
                    "L-inf {got} vs {want}: {contacts:?} mu {mu}"
                );
            }
        }
    }
    assert!(compared > 40, "{compared} grasps with closure compared");
}
