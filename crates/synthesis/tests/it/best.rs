//! `best` against brute-force grids (never worse than the grid by more than the gap, its bound
//! never below the grid's maximum), the certified bounds against epsilon at random points of
//! random boxes, and invariance under rigid motion, scaling and relabelling.

use crate::support::{l_shape, regular, square};

use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::{Polygon, Vector};
use polygrasp_synthesis::bound::{box_bound, force_bound, lower_bound};
use polygrasp_synthesis::{best, BestOptions, Hand, Problem};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn poly(c: &[[f64; 2]]) -> Polygon {
    Polygon::from_coords(c).unwrap()
}

fn shapes() -> Vec<(&'static str, Polygon)> {
    vec![
        ("square", square()),
        ("triangle", regular(3)),
        ("L", l_shape()),
    ]
}

/// The largest epsilon over a grid of `g` places per finger on every assignment of edges, and
/// only where `keep` allows.
fn grid_max(problem: &Problem, g: usize, keep: impl Fn(&[(usize, f64)]) -> bool) -> f64 {
    let k = problem.hand().fingers();
    let n = problem.polygon().num_edges();
    let at = |i: usize| (i as f64 + 0.5) / g as f64;
    let cells = (n * g).pow(k as u32);
    let mut best: f64 = 0.0;
    for code in 0..cells {
        let mut c = code;
        let places: Vec<(usize, f64)> = (0..k)
            .map(|_| {
                let x = c % (n * g);
                c /= n * g;
                (x / g, at(x % g))
            })
            .collect();
        if !keep(&places) {
            continue;
        }
        let g = problem.grasp(&places).unwrap();
        best = best.max(epsilon_l1(&g));
    }
    best
}

#[test]
fn best_is_never_beaten_by_a_grid_and_its_bound_covers_the_grid() {
    for (name, polygon) in shapes() {
        for (letters, g) in [("FF", 40), ("FFN", 12), ("FFF", 10)] {
            let problem = Problem::new(
                polygon.clone(),
                None,
                Hand::parse(letters, Some(0.5)).unwrap(),
            );
            let found = best(&problem, &BestOptions::default()).unwrap();
            assert!(found.complete, "{name} {letters}");
            let grid = grid_max(&problem, g, |_| true);
            assert!(
                found.upper_bound >= grid,
                "{name} {letters}: bound {} below the grid's {grid}",
                found.upper_bound
            );
            assert!(
                found.epsilon >= grid - 1e-3,
                "{name} {letters}: {} vs grid {grid}",
                found.epsilon
            );
            assert!(found.upper_bound - found.epsilon <= 1e-3 + 1e-12);
            // The epsilon reported is the check's, at the contacts reported; or none holds (two
            // frictional fingers on a triangle at mu 0.5: no line lies within 26.6 degrees of two
            // normals 120 degrees apart), and the grid agrees.
            match &found.contacts {
                Some(contacts) => {
                    let g = Grasp::new(&polygon, None, contacts).unwrap();
                    assert_eq!(epsilon_l1(&g), found.epsilon);
                }
                None => {
                    assert_eq!((name, letters, grid), ("triangle", "FF", 0.0));
                    assert!(found.upper_bound <= 1e-3);
                }
            }
        }
    }
}

#[test]
fn with_disc_fingers_best_stays_reachable_and_beats_the_reachable_grid() {
    let (_, l) = shapes().remove(2);
    let problem = Problem::new(l, None, Hand::parse("FFF", Some(0.4)).unwrap())
        .with_reach(0.25, 0.3)
        .unwrap();
    let found = best(&problem, &BestOptions::default()).unwrap();
    let contacts = found.contacts.clone().unwrap();
    let places: Vec<(usize, f64)> = contacts.iter().map(|c| (c.edge, c.s)).collect();
    assert!(problem.reach().check(&places).reachable);
    let reach = problem.reach().clone();
    let grid = grid_max(&problem, 10, |p| reach.check(p).reachable);
    assert!(
        found.upper_bound >= grid && found.epsilon >= grid - 1e-3,
        "{found:?} {grid}"
    );
}

#[test]
fn the_bounds_hold_at_random_points_of_random_boxes() {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut u = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let mut checked = 0;
    let mut tight = 0;
    for (_, polygon) in shapes() {
        let n = polygon.num_edges();
        for _ in 0..300 {
            let models = [0.2, 0.0, 0.7].map(|mu: f64| {
                if mu == 0.0 {
                    polygrasp_closure::ContactModel::Frictionless
                } else {
                    polygrasp_closure::ContactModel::Frictional { mu }
                }
            });
            let edges: Vec<usize> = (0..3).map(|_| (u() * n as f64) as usize % n).collect();
            let lo: Vec<f64> = (0..3).map(|_| 0.8 * u()).collect();
            let hi: Vec<f64> = lo.iter().map(|l| l + (0.999 - l) * u().powi(2)).collect();
            let at = |s: &[f64]| -> Grasp {
                let c: Vec<Contact> = (0..3)
                    .map(|i| Contact {
                        edge: edges[i],
                        s: s[i],
                        model: models[i],
                    })
                    .collect();
                Grasp::new(&polygon, None, &c).unwrap()
            };
            let mid: Vec<f64> = (0..3).map(|i| 0.5 * (lo[i] + hi[i])).collect();
            let g = at(&mid);
            let w = g.primitive_wrenches();
            let mut moves = Vec::new();
            for (i, c) in g.contacts().iter().enumerate() {
                let d = polygon.edges()[edges[i]].length * 0.5 * (hi[i] - lo[i]) / g.rho();
                moves.extend(std::iter::repeat_n(d, c.model.num_primitives()));
            }
            let forces: Vec<Vector> = w.as_slice().iter().map(|x| Vector::new(x.x, x.y)).collect();
            let b = box_bound(w.as_slice(), &moves, force_bound(&forces));
            assert_eq!(b.epsilon, epsilon_l1(&g));
            let widest = moves.iter().copied().fold(0.0, f64::max);
            let low = lower_bound(b.epsilon, widest);
            for _ in 0..40 {
                let s: Vec<f64> = (0..3).map(|i| lo[i] + (hi[i] - lo[i]) * u()).collect();
                let e = epsilon_l1(&at(&s));
                assert!(
                    e <= b.upper,
                    "{e} above the bound {} on {edges:?} {lo:?}..{hi:?}",
                    b.upper
                );
                assert!(e >= low, "{e} below the lower bound {low}");
                checked += 1;
                tight += usize::from(b.upper - e < 0.05 && e > 0.0);
            }
        }
    }
    assert!(checked == 36_000 && tight > 1000, "{checked} {tight}");
}

#[test]
fn best_is_invariant_under_rigid_motion_scaling_and_reversal() {
    let coords = crate::support::L_COORDS;
    let hand = Hand::parse("FNF", Some(0.5)).unwrap();
    let base = best(
        &Problem::new(poly(&coords), None, hand.clone()),
        &BestOptions::default(),
    )
    .unwrap();
    let (c, s) = (0.6f64.cos(), 0.6f64.sin());
    let moved: Vec<[f64; 2]> = coords
        .iter()
        .map(|p| {
            [
                3.5 * (c * p[0] - s * p[1]) + 10.0,
                3.5 * (s * p[0] + c * p[1]) - 4.0,
            ]
        })
        .collect();
    let mut reversed = coords.to_vec();
    reversed.reverse();
    for other in [moved, reversed] {
        let found = best(
            &Problem::new(poly(&other), None, hand.clone()),
            &BestOptions::default(),
        )
        .unwrap();
        // Both are within the gap of the same supremum.
        assert!(
            (found.epsilon - base.epsilon).abs() <= 1e-3,
            "{} {}",
            found.epsilon,
            base.epsilon
        );
        assert!(
            found.upper_bound >= base.epsilon - 1e-9 && base.upper_bound >= found.epsilon - 1e-9
        );
    }
}

#[test]
fn four_fingers_on_the_square_beat_a_grid() {
    let (_, square) = shapes().remove(0);
    let problem = Problem::new(square, None, Hand::parse("FNNN", Some(0.3)).unwrap());
    let found = best(&problem, &BestOptions::default()).unwrap();
    let grid = grid_max(&problem, 6, |_| true);
    assert!(found.complete);
    assert!(
        found.upper_bound >= grid && found.epsilon >= grid - 1e-3,
        "{found:?} {grid}"
    );
}
