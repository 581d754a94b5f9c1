//! Regions of hands of two, four and five fingers: at random points of every region returned
//! (and at every corner of its box), the hull test gives closure and epsilon is at least the
//! certified lower bound; disc fingers reach every place; the edge tuples are every choice.

use crate::support::{l_shape, pointed_star, regular};

use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Grasp, Verdict};
use polygrasp_geometry::Polygon;
use polygrasp_region::certify::Setup;
use polygrasp_region::map::{choose, edge_tuples};
use polygrasp_region::reach::Reach;
use polygrasp_synthesis::regions::{best_seed, quality_region};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Every region found on the `K`-tuples of `polygon` (every `step`-th), checked at its corners
/// and at 200 random points; returns how many regions were checked.
fn check_hand<const K: usize>(
    polygon: &Polygon,
    models: [ContactModel; K],
    radius: f64,
    step: usize,
) -> usize {
    let reach = Reach::new(polygon, radius, 0.0).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(K as u64);
    let mut u = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let mut regions = 0;
    for edges in edge_tuples::<K>(polygon.num_edges())
        .into_iter()
        .step_by(step)
    {
        let setup = Setup {
            polygon,
            center: None,
            edges,
            models,
        };
        let Some((seed, _)) = best_seed(&setup, &reach) else {
            continue;
        };
        let Some(q) = quality_region(&setup, seed, 0.0, &reach) else {
            continue;
        };
        regions += 1;
        let corners = (0..1usize << K).map(|c| {
            std::array::from_fn::<f64, K, _>(|i| {
                let s = &q.region.segments[i];
                if (c >> i) & 1 == 1 {
                    s.hi
                } else {
                    s.lo
                }
            })
        });
        let mut points: Vec<[f64; K]> = corners.collect();
        for _ in 0..200 {
            points.push(std::array::from_fn(|i| {
                let s = &q.region.segments[i];
                s.lo + (s.hi - s.lo) * u()
            }));
        }
        for p in points {
            let contacts: Vec<Contact> = (0..K)
                .map(|i| Contact {
                    edge: edges[i],
                    s: p[i],
                    model: models[i],
                })
                .collect();
            let g = Grasp::new(polygon, None, &contacts).unwrap();
            assert_eq!(
                verdict(&g, HULL_TOL),
                Verdict::Closure,
                "K {K} {edges:?} at {p:?}"
            );
            let e = epsilon_l1(&g);
            assert!(
                e >= q.epsilon_lower_bound,
                "K {K}: {e} below the certified {}",
                q.epsilon_lower_bound
            );
            let places: Vec<(usize, f64)> = (0..K).map(|i| (edges[i], p[i])).collect();
            assert!(reach.check(&places).reachable, "{places:?}");
        }
    }
    regions
}

#[test]
fn regions_of_two_four_and_five_fingers_hold_everywhere() {
    let f = |mu| ContactModel::Frictional { mu };
    let n = ContactModel::Frictionless;
    assert!(check_hand::<2>(&regular(6), [f(0.6), f(0.6)], 0.0, 1) >= 3);
    assert!(check_hand::<4>(&l_shape(), [f(0.4), n, f(0.4), n], 0.05, 1) >= 5);
    assert!(check_hand::<4>(&pointed_star(5, 0.45), [f(0.3); 4], 0.0, 7) >= 3);
    assert!(check_hand::<5>(&regular(7), [n, f(0.3), n, f(0.3), n], 0.0, 3) >= 3);
}

#[test]
fn edge_tuples_are_every_choice_in_order() {
    for n in 0..9 {
        for_k(n);
    }
    assert_eq!(
        edge_tuples::<2>(4),
        vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]
    );
    assert_eq!(choose(2000, 3), 1_331_334_000);
}

fn for_k(n: usize) {
    fn check<const K: usize>(n: usize) {
        let t = edge_tuples::<K>(n);
        assert_eq!(t.len(), choose(n, K), "n {n} K {K}");
        assert!(t.windows(2).all(|w| w[0] < w[1]), "lexicographic, distinct");
        assert!(t
            .iter()
            .all(|x| x.windows(2).all(|p| p[0] < p[1]) && x.iter().all(|&e| e < n)));
    }
    check::<1>(n);
    check::<2>(n);
    check::<3>(n);
    check::<4>(n);
    check::<5>(n);
}
