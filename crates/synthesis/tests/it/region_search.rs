//! The best-first search for the best regions over chains of edges: the same regions as seeking
//! every choice of edges (small polygons, gap 0, mixed models in every order); on a 1,000-edge
//! part the regions hold at random points (both exact tests) with the certified epsilon, while a
//! small share of the choices is sought; the same answer on 1 and 2 threads; the anytime answer's
//! bound sound.

use crate::support::{l_shape, pointed_star, spread};

use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{Contact, ContactModel, Grasp, Verdict};
use polygrasp_geometry::Polygon;
use polygrasp_region::certify::Setup;
use polygrasp_region::map::choose;
use polygrasp_region::reach::Reach;
use polygrasp_synthesis::region_search::{top_regions, SearchOptions, TopRegions};
use polygrasp_synthesis::regions::{best_seed, quality_region, rank, QualityRegion};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Every canonical choice of edges, one region each, ranked: the search without a search.
fn every_choice<const K: usize>(
    polygon: &Polygon,
    models: [ContactModel; K],
    min_epsilon: f64,
) -> Vec<QualityRegion<K>> {
    let n = polygon.num_edges();
    let reach = Reach::points(polygon);
    let mut out = Vec::new();
    let mut edges = [0usize; K];
    'all: loop {
        // Two fingers may share an edge; interchangeable fingers in order.
        let ordered =
            (0..K).all(|j| (0..j).all(|i| models[i] != models[j] || edges[i] <= edges[j]));
        if ordered {
            let setup = Setup {
                polygon,
                center: None,
                edges,
                models,
            };
            if let Some(r) = best_seed(&setup, &reach)
                .and_then(|(seed, _)| quality_region(&setup, seed, min_epsilon, &reach))
            {
                out.push(r);
            }
        }
        for i in (0..K).rev() {
            edges[i] += 1;
            if edges[i] < n {
                continue 'all;
            }
            edges[i] = 0;
        }
        break;
    }
    rank(&mut out, polygon);
    out
}

fn options(top: usize, min_epsilon: f64, gap: f64) -> SearchOptions {
    SearchOptions {
        top,
        min_epsilon,
        gap,
        time_limit: None,
    }
}

/// With a gap of 0 the search lists the same best grasps' epsilons as ranking every choice of
/// edges (two fingers on one edge among them), in order; frictionless fingers between frictional ones are sought in every order (a hand FNF
/// has regions a sorted choice of edges misses).
#[test]
fn the_search_lists_the_best_regions_of_every_choice_of_edges() {
    let f = |mu| ContactModel::Frictional { mu };
    let n = ContactModel::Frictionless;
    for (name, polygon, models, min_epsilon) in [
        (
            "hexagon",
            crate::support::regular(6),
            [f(0.5), f(0.5), f(0.5)],
            0.0,
        ),
        ("L-shape FNF", l_shape(), [f(0.5), n, f(0.5)], 0.0),
        ("star FFN", pointed_star(5, 0.45), [f(0.4), f(0.4), n], 0.0),
        ("spread 12", spread(12), [f(0.3), f(0.3), f(0.3)], 0.05),
    ] {
        let all = every_choice(&polygon, models, min_epsilon);
        assert!(all.len() >= 4, "{name}: {} regions", all.len());
        let found = top_regions(
            &polygon,
            None,
            models,
            &Reach::points(&polygon),
            &options(4, min_epsilon, 0.0),
            &|_| {},
        );
        assert!(found.complete, "{name}");
        let listed: Vec<f64> = found.regions.iter().map(|r| r.seed_epsilon).collect();
        let expected: Vec<f64> = all[..4].iter().map(|r| r.seed_epsilon).collect();
        assert_eq!(listed, expected, "{name}");
        assert!(found.unsearched_bound <= listed[3], "{name}");
    }
}

/// Checks random points of every region: both exact tests give closure, epsilon at least the
/// certified lower bound.
fn check_regions<const K: usize>(
    polygon: &Polygon,
    models: [ContactModel; K],
    found: &TopRegions<K>,
    rng: &mut ChaCha8Rng,
) {
    let mut u = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    for q in &found.regions {
        for _ in 0..100 {
            let contacts: Vec<Contact> = (0..K)
                .map(|i| {
                    let seg = q.region.segments[i];
                    Contact {
                        edge: seg.edge,
                        s: seg.lo + (seg.hi - seg.lo) * u(),
                        model: models[i],
                    }
                })
                .collect();
            let g = Grasp::new(polygon, None, &contacts).unwrap();
            assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure);
            if K == 3 {
                assert_eq!(paper_verdict(&g), Verdict::Closure);
            }
            assert!(epsilon_l1(&g) >= q.epsilon_lower_bound);
        }
    }
}

/// On 1,000 edges (lengths 1:20), three and four fingers: the five best regions, complete, each
/// sound at random points; a share below 1e-4 of the choices of edges sought; nothing unsought
/// better than the fifth by more than the gap.
#[test]
fn on_a_thousand_edges_few_choices_are_sought_and_every_region_holds() {
    let polygon = spread(1000);
    let f = ContactModel::Frictional { mu: 0.5 };
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let gap = 1e-3;
    let three = top_regions(
        &polygon,
        None,
        [f; 3],
        &Reach::points(&polygon),
        &options(5, 0.0, gap),
        &|_| {},
    );
    assert!(three.complete && three.regions.len() == 5);
    assert!(
        (three.seeded as f64) < 1e-4 * choose(1000, 3) as f64,
        "{}",
        three.seeded
    );
    assert!(three.unsearched_bound <= three.regions[4].seed_epsilon + gap);
    check_regions(&polygon, [f; 3], &three, &mut rng);
    let four = top_regions(
        &polygon,
        None,
        [f; 4],
        &Reach::points(&polygon),
        &options(3, 0.0, gap),
        &|_| {},
    );
    assert!(four.complete && four.regions.len() == 3);
    check_regions(&polygon, [f; 4], &four, &mut rng);
}

/// The answer does not depend on the number of threads (batches are fixed by the queue alone).
#[test]
fn the_search_gives_the_same_regions_on_one_and_two_threads() {
    let polygon = spread(300);
    let f = ContactModel::Frictional { mu: 0.4 };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                top_regions(
                    &polygon,
                    None,
                    [f, ContactModel::Frictionless, f],
                    &Reach::points(&polygon),
                    &options(4, 0.0, 1e-3),
                    &|_| {},
                )
            })
    };
    assert_eq!(run(1), run(2));
}

/// Cut short at once, the search is incomplete and its bound of the unsought is at or above
/// every grasp of a random search; with `min_epsilon` above every grasp, nothing is sought.
#[test]
fn the_anytime_answer_bounds_what_it_did_not_search() {
    let polygon = spread(200);
    let f = ContactModel::Frictional { mu: 0.5 };
    let mut cut = options(3, 0.0, 1e-3);
    cut.time_limit = Some(std::time::Duration::ZERO);
    let found = top_regions(
        &polygon,
        None,
        [f; 3],
        &Reach::points(&polygon),
        &cut,
        &|_| {},
    );
    assert!(!found.complete && found.seeded == 0);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut u = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    for _ in 0..5000 {
        let contacts: Vec<Contact> = (0..3)
            .map(|_| Contact {
                edge: ((u() * 200.0) as usize).min(199),
                s: 0.001 + 0.998 * u(),
                model: f,
            })
            .collect();
        if let Ok(g) = Grasp::new(&polygon, None, &contacts) {
            assert!(epsilon_l1(&g) <= found.unsearched_bound);
        }
    }
    let none = top_regions(
        &polygon,
        None,
        [f; 3],
        &Reach::points(&polygon),
        &options(3, 2.0, 1e-3),
        &|_| {},
    );
    assert!(none.complete && none.regions.is_empty() && none.seeded == 0);
}
