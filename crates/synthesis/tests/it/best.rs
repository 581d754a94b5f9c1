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
            // The box's own epsilon is the float facet enumeration's, epsilon_l1 the exact one's:
            // equal to the rounding.
            let exact = epsilon_l1(&g);
            assert!(
                (b.epsilon - exact).abs() <= 1e-12 * exact.max(1e-300),
                "{} {exact}",
                b.epsilon
            );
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

/// The spanner of `assets/parts/` as `import` writes it (36 edges, non-convex, a jaw).
fn spanner() -> Polygon {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/parts/spanner.json"
    ))
    .unwrap();
    let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
    let v: Vec<[f64; 2]> = serde_json::from_value(doc["vertices"].clone()).unwrap();
    poly(&v)
}

/// The chain bound is a bound: on random chain tuples of a 60-edge polygon (three to five
/// fingers, chains of 1 to 12 consecutive edges, frictional and frictionless), no grasp drawn
/// inside the tuple has a larger epsilon (200 tuples, 40 grasps each). Dropping a moment's other
/// end, or a cone's other side, from the bound makes this fail.
#[test]
fn the_chain_bound_is_at_or_above_every_grasp_of_its_chains() {
    use polygrasp_closure::ContactModel;
    use polygrasp_synthesis::chain::{chain_bound, directions, Chain};
    let polygon = crate::support::spread(60);
    let center = polygon.centroid();
    let rho = polygon.max_radius(&center);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let uniform = |rng: &mut ChaCha8Rng| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let all: Vec<usize> = (0..60).chain(0..60).collect();
    let mut checked = 0;
    for t in 0..200 {
        let k = 3 + t % 3;
        let chains: Vec<(usize, usize, ContactModel)> = (0..k)
            .map(|i| {
                let start = (rng.next_u64() % 60) as usize;
                let len = 1 + (rng.next_u64() % 12) as usize;
                let model = if i == 0 || rng.next_u64() % 3 > 0 {
                    ContactModel::Frictional {
                        mu: 0.2 + 0.6 * uniform(&mut rng),
                    }
                } else {
                    ContactModel::Frictionless
                };
                (start, len, model)
            })
            .collect();
        let tuple: Vec<Chain> = chains
            .iter()
            .map(|&(start, len, model)| Chain {
                edges: &all[start..start + len],
                lo: 0.0,
                hi: 1.0,
                model,
            })
            .collect();
        let rep: Vec<Contact> = chains
            .iter()
            .map(|&(start, len, model)| Contact {
                edge: all[start + len / 2],
                s: 0.5,
                model,
            })
            .collect();
        let g = Grasp::new(&polygon, Some(center), &rep).unwrap();
        let w = g.primitive_wrenches();
        let bound = chain_bound(
            &polygon,
            &center,
            rho,
            &tuple,
            &directions(Some(w.as_slice())),
        );
        for _ in 0..40 {
            let contacts: Vec<Contact> = chains
                .iter()
                .map(|&(start, len, model)| Contact {
                    edge: all[start + (rng.next_u64() % len as u64) as usize],
                    s: 0.001 + 0.998 * uniform(&mut rng),
                    model,
                })
                .collect();
            let eps = epsilon_l1(&Grasp::new(&polygon, Some(center), &contacts).unwrap());
            assert!(
                eps <= bound,
                "tuple {t}: epsilon {eps} above the bound {bound}"
            );
            checked += usize::from(eps > 0.0);
        }
    }
    assert!(checked > 500, "only {checked} grasps with closure");
}

/// On parts whose edge assignments exceed `CHAIN_ABOVE` (the search starts from chains): the
/// spanner (36 edges) and star-shaped polygons of 120 and 300 edges, three fingers. The certified
/// bound is at or above the epsilon of every grasp a random search finds (20,000 exactly uniform
/// feasible placements, and those drawn with epsilon at least 0.9 of the best found, near the
/// optimum, in 200,000 tries), and the best found is within the gap of the best of them.
#[test]
fn on_many_edges_the_chain_search_is_certified_against_a_random_search() {
    use polygrasp_synthesis::{sample, SampleOptions};
    for (name, polygon, letters) in [
        ("spanner", spanner(), "FFF"),
        ("spread 120", crate::support::spread(120), "FFN"),
        ("spread 300", crate::support::spread(300), "FFF"),
    ] {
        let hand = Hand::parse(letters, Some(0.4)).unwrap();
        let problem = Problem::new(polygon.clone(), None, hand.clone());
        let found = best(&problem, &BestOptions::default()).unwrap();
        assert!(found.complete, "{name}: {found:?}");
        assert!(
            found.upper_bound - found.epsilon <= 1e-3 + 1e-12,
            "{name}: {found:?}"
        );
        let mut most = 0.0f64;
        sample(&problem, &SampleOptions::new(20_000, 3), |s| {
            most = most.max(s.epsilon)
        });
        let near = problem
            .clone()
            .with_min_epsilon(0.9 * found.epsilon)
            .unwrap();
        let mut options = SampleOptions::new(1_000, 4);
        options.max_tries = 200_000;
        options.regime = Some(polygrasp_synthesis::Regime::Rejection);
        let mut close = 0;
        sample(&near, &options, |s| {
            most = most.max(s.epsilon);
            close += 1;
        });
        assert!(
            close > 20,
            "{name}: only {close} grasps near the optimum drawn"
        );
        assert!(
            most <= found.upper_bound,
            "{name}: a grasp of {most} above the bound {}",
            found.upper_bound
        );
        assert!(
            found.epsilon >= most - 1e-3,
            "{name}: best {} below a sampled {most} by more than the gap",
            found.epsilon
        );
        // Its grasp is what it says.
        let g = Grasp::new(&polygon, None, found.contacts.as_ref().unwrap()).unwrap();
        assert!((epsilon_l1(&g) - found.epsilon).abs() < 1e-12);
    }
}

/// The anytime answer: with a budget far too small, the search stops with `complete: false`, a
/// grasp whose epsilon is what it says, and a bound still at or above the optimum (the complete
/// search's epsilon).
#[test]
fn an_interrupted_search_keeps_a_sound_bound() {
    let problem = Problem::new(
        crate::support::spread(500),
        None,
        Hand::parse("FFF", Some(0.5)).unwrap(),
    );
    let full = best(&problem, &BestOptions::default()).unwrap();
    for budget in [1, 10, 200] {
        let cut = best(&problem, &BestOptions::new(1e-3, budget)).unwrap();
        assert!(!cut.complete, "{budget}");
        assert!(
            cut.upper_bound >= full.epsilon,
            "{budget}: {} below {}",
            cut.upper_bound,
            full.epsilon
        );
        assert!(cut.epsilon <= full.upper_bound);
    }
    let mut timed = BestOptions::default();
    timed.time_limit = Some(std::time::Duration::ZERO);
    let cut = best(&problem, &timed).unwrap();
    assert!(!cut.complete && cut.upper_bound >= full.epsilon);
}

/// The chain index's trees hold, for every range of consecutive edges, the same maxima as the
/// direct loop over the range (to the bit: a maximum of maxima of the same products), for random
/// ranges of a 2,000-edge part and two models; its bound over chain tuples longer than the direct
/// loop takes is at or above every grasp drawn inside them. Keeping one child of a tree node, or
/// one end of a leaf's edge, breaks the first.
#[test]
fn the_chain_index_holds_the_maxima_of_every_range_and_bounds_its_chains() {
    use polygrasp_closure::ContactModel;
    use polygrasp_synthesis::chain::{directions, Chain};
    use polygrasp_synthesis::chain_index::{ChainIndex, DIRECT_EDGES};
    let n = 2000;
    let polygon = crate::support::spread(n);
    let center = polygon.centroid();
    let rho = polygon.max_radius(&center);
    let f = ContactModel::Frictional { mu: 0.4 };
    let models = [f, ContactModel::Frictionless];
    let index = ChainIndex::new(&polygon, &center, rho, &models).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let uniform = |rng: &mut ChaCha8Rng| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let all: Vec<usize> = (0..n).collect();
    for t in 0..300 {
        let model = models[t % 2];
        let first = (rng.next_u64() % n as u64) as usize;
        let end = first + 1 + (rng.next_u64() % (n - first) as u64) as usize;
        let tree = index.support(model, first, end).unwrap();
        for (j, u) in index.directions().iter().enumerate() {
            let direct = (first..end)
                .flat_map(|e| {
                    let edge = &polygon.edges()[e];
                    let forces = match model {
                        ContactModel::Frictional { mu } => {
                            vec![
                                edge.normal + edge.tangent * mu,
                                edge.normal - edge.tangent * mu,
                            ]
                        }
                        ContactModel::Frictionless => vec![edge.normal],
                    };
                    [0.0, 1.0].into_iter().flat_map(move |s| {
                        let r = edge.point_at(s) - center;
                        forces.clone().into_iter().map(move |f| (r, f))
                    })
                })
                .map(|(r, f)| {
                    let moment = (r.x * f.y - r.y * f.x) / rho;
                    u.x * f.x + u.y * f.y + u.z * moment
                })
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(tree[j], direct, "range {first}..{end}, direction {j}");
        }
    }
    let mut checked = 0;
    for t in 0..60 {
        let chains: Vec<(usize, usize)> = (0..3 + t % 3)
            .map(|_| {
                let len = DIRECT_EDGES / 2 + (rng.next_u64() % 400) as usize;
                ((rng.next_u64() % (n - len) as u64) as usize, len)
            })
            .collect();
        let tuple: Vec<Chain> = chains
            .iter()
            .map(|&(start, len)| Chain {
                edges: &all[start..start + len],
                lo: 0.0,
                hi: 1.0,
                model: f,
            })
            .collect();
        let bound = index.bound(&polygon, &center, rho, &tuple, &directions(None));
        for _ in 0..40 {
            let contacts: Vec<Contact> = chains
                .iter()
                .map(|&(start, len)| Contact {
                    edge: start + (rng.next_u64() % len as u64) as usize,
                    s: 0.001 + 0.998 * uniform(&mut rng),
                    model: f,
                })
                .collect();
            let eps = epsilon_l1(&Grasp::new(&polygon, Some(center), &contacts).unwrap());
            assert!(
                eps <= bound,
                "tuple {t}: epsilon {eps} above the bound {bound}"
            );
            checked += usize::from(eps > 0.0);
        }
    }
    assert!(checked > 200, "only {checked} grasps with closure");
}
