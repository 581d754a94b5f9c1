//! Regions ranked by quality: at random points of every region returned, both exact tests give
//! closure and check's epsilon is at least the region's certified lower bound (and the required
//! epsilon); disc fingers reach every place; the growth is maximal under the required epsilon.

use crate::support::{l_shape, pointed_star};

use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{Contact, ContactModel, Grasp, Verdict};
use polygrasp_region::certify::Setup;
use polygrasp_region::map::edge_triples;
use polygrasp_region::reach::Reach;
use polygrasp_synthesis::regions::{best_seed, epsilon_range, quality_region, QualityRegion};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn check_points(setup: &Setup, q: &QualityRegion, reach: &Reach, rng: &mut ChaCha8Rng) {
    let mut u = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    for _ in 0..300 {
        let places: Vec<(usize, f64)> = q
            .region
            .segments
            .iter()
            .map(|seg| (seg.edge, seg.lo + (seg.hi - seg.lo) * u()))
            .collect();
        let contacts: Vec<Contact> = places
            .iter()
            .zip(setup.models)
            .map(|(&(edge, s), model)| Contact { edge, s, model })
            .collect();
        let g = Grasp::new(setup.polygon, setup.center, &contacts).unwrap();
        assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure);
        assert_eq!(paper_verdict(&g), Verdict::Closure);
        let e = epsilon_l1(&g);
        assert!(
            e >= q.epsilon_lower_bound,
            "{e} below the certified {}",
            q.epsilon_lower_bound
        );
        assert!(reach.check(&places).reachable, "{places:?}");
    }
}

#[test]
fn every_grasp_of_a_quality_region_holds_with_the_certified_epsilon() {
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let mut regions = 0;
    for (polygon, mu, radius) in [(pointed_star(5, 0.45), 0.3, 0.0), (l_shape(), 0.5, 0.15)] {
        let models = [
            ContactModel::Frictional { mu },
            ContactModel::Frictionless,
            ContactModel::Frictional { mu },
        ];
        let reach = Reach::new(&polygon, radius, 0.0).unwrap();
        for edges in edge_triples(polygon.num_edges()).into_iter().step_by(3) {
            let setup = Setup {
                polygon: &polygon,
                center: None,
                edges,
                models,
            };
            let Some((seed, seed_eps)) = best_seed(&setup, &reach) else {
                continue;
            };
            for min_epsilon in [0.0, 0.5 * seed_eps] {
                let Some(q) = quality_region(&setup, seed, min_epsilon, &reach) else {
                    continue;
                };
                assert!(q.epsilon_lower_bound >= min_epsilon, "{q:?}");
                assert!((q.seed_epsilon - seed_eps).abs() < 1e-12);
                check_points(&setup, &q, &reach, &mut rng);
                regions += 1;
                if min_epsilon > 0.0 {
                    // Nearly maximal: a face moved 0.01 further out loses the certificate or the
                    // reach, or takes in grasps (on a grid of the larger box) whose epsilon is
                    // within 0.01 of the required one. (The growth stops where the bound can no
                    // longer be certified in its budget, a little inside the exact frontier.)
                    let lo = q.region.segments.map(|s| s.lo);
                    let hi = q.region.segments.map(|s| s.hi);
                    for i in 0..3 {
                        let mut h = hi;
                        h[i] = (h[i] + 0.01).min(1.0 - 1e-6);
                        if h[i] - hi[i] < 0.005 {
                            continue;
                        }
                        let certified = polygrasp_region::certify::certify(&setup, lo, h).is_some()
                            && reach.box_ok(&edges, &lo, &h);
                        if !certified {
                            continue;
                        }
                        let g = 6;
                        let mut least = f64::INFINITY;
                        for code in 0..(g + 1) * (g + 1) * (g + 1) {
                            let t = [
                                code % (g + 1),
                                code / (g + 1) % (g + 1),
                                code / (g + 1) / (g + 1),
                            ];
                            let contacts: Vec<Contact> = (0..3)
                                .map(|k| Contact {
                                    edge: edges[k],
                                    s: lo[k] + (h[k] - lo[k]) * t[k] as f64 / g as f64,
                                    model: models[k],
                                })
                                .collect();
                            least = least
                                .min(epsilon_l1(&Grasp::new(&polygon, None, &contacts).unwrap()));
                        }
                        assert!(
                            least < min_epsilon + 0.01,
                            "face {i} could grow: {least} vs {min_epsilon}, {q:?}"
                        );
                    }
                }
            }
        }
    }
    assert!(regions >= 40, "{regions}");
}

#[test]
fn the_epsilon_range_brackets_a_dense_grid() {
    let polygon = l_shape();
    let models = [ContactModel::Frictional { mu: 0.5 }; 3];
    let setup = Setup {
        polygon: &polygon,
        center: None,
        edges: [0, 2, 4],
        models,
    };
    let (lo, hi) = ([0.2, 0.1, 0.3], [0.5, 0.4, 0.8]);
    let (lower, upper) = epsilon_range(&setup, &lo, &hi, None);
    let mut grid_min = f64::INFINITY;
    let g = 24;
    for a in 0..=g {
        for b in 0..=g {
            for c in 0..=g {
                let t = [a, b, c].map(|k| k as f64 / g as f64);
                let contacts: Vec<Contact> = (0..3)
                    .map(|i| Contact {
                        edge: setup.edges[i],
                        s: lo[i] + (hi[i] - lo[i]) * t[i],
                        model: models[i],
                    })
                    .collect();
                grid_min =
                    grid_min.min(epsilon_l1(&Grasp::new(&polygon, None, &contacts).unwrap()));
            }
        }
    }
    assert!(
        lower <= grid_min && grid_min <= upper + 1e-3,
        "{lower} {grid_min} {upper}"
    );
    assert!(
        upper - lower <= 1e-3 + 1e-12 || lower == 0.0,
        "{lower} {upper}"
    );
}
