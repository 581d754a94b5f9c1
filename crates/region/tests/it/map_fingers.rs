//! Maps of grasps of two, four and five fingers (two mapped, the others fixed) against a dense
//! grid of hull tests on the grasp itself, an independent computation; fingers with a size
//! against direct distances.

use crate::support::{l_shape, regular};

use polygrasp_closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::map::{feasibility_map, MapOptions};

/// A map of fingers `fingers` on `edges`, `rows` rows, one epsilon sample an interval.
fn feasibility_map_of(
    p: &Polygon,
    g: &Grasp,
    fingers: (usize, usize),
    edges: (usize, usize),
    rows: usize,
    reach: Option<&Reach>,
) -> Result<polygrasp_region::map::FeasibilityMap, polygrasp_region::RegionError> {
    let options = MapOptions {
        fingers,
        edges: Some(edges),
        rows,
        shade: 1,
        reach,
        progress: None,
    };
    feasibility_map(p, g, &options)
}
use polygrasp_region::reach::Reach;
use polygrasp_region::RegionError;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

fn random_grasp(p: &Polygon, k: usize, rng: &mut ChaCha8Rng) -> Grasp {
    let contacts: Vec<Contact> = (0..k)
        .map(|_| Contact {
            edge: (rng.next_u64() % p.num_edges() as u64) as usize,
            s: 0.05 + 0.9 * unit(rng),
            model: if rng.next_u64().is_multiple_of(3) {
                ContactModel::Frictionless
            } else {
                ContactModel::Frictional {
                    mu: 0.2 + unit(rng),
                }
            },
        })
        .collect();
    Grasp::new(p, None, &contacts).unwrap()
}

#[test]
fn rows_agree_with_hull_tests_for_two_four_and_five_fingers() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let polygons = [regular(6), l_shape(), regular(5)];
    for k in [2usize, 4, 5] {
        let (mut closure_points, mut compared) = (0usize, 0usize);
        for p in &polygons {
            for _ in 0..12 {
                let g = random_grasp(p, k, &mut rng);
                let a = (rng.next_u64() % k as u64) as usize;
                let b = (a + 1 + (rng.next_u64() % (k as u64 - 1)) as usize) % k;
                let n = p.num_edges() as u64;
                let (j, e) = ((rng.next_u64() % n) as usize, (rng.next_u64() % n) as usize);
                let map = feasibility_map_of(p, &g, (a, b), (j, e), 16, None).unwrap();
                assert_eq!(map.fingers, (a, b));
                assert_eq!((map.edges[a], map.edges[b]), (j, e));
                let mut moved = g
                    .with_contact(
                        p,
                        a,
                        &Contact {
                            edge: j,
                            s: 0.5,
                            ..to_contact(&g, a)
                        },
                    )
                    .unwrap()
                    .with_contact(
                        p,
                        b,
                        &Contact {
                            edge: e,
                            s: 0.5,
                            ..to_contact(&g, b)
                        },
                    )
                    .unwrap();
                for row in &map.rows {
                    moved.move_contact(a, row.s2);
                    for i in 1..100 {
                        let t = i as f64 / 100.0;
                        if row.set.breakpoints.iter().any(|x| (x - t).abs() < 1e-7) {
                            continue;
                        }
                        moved.move_contact(b, t);
                        let v = verdict(&moved, HULL_TOL);
                        if v == Verdict::Boundary {
                            continue;
                        }
                        let inside = row.set.intervals.iter().any(|iv| iv.contains(t));
                        assert_eq!(
                            inside,
                            v == Verdict::Closure,
                            "k {k} fingers {a},{b} s {} t {t}",
                            row.s2
                        );
                        closure_points += usize::from(inside);
                        compared += 1;
                    }
                }
            }
        }
        assert!(
            closure_points > 200 && compared > 50_000,
            "k {k}: {closure_points} of {compared}"
        );
    }
}

fn to_contact(g: &Grasp, i: usize) -> Contact {
    let c = &g.contacts()[i];
    Contact {
        edge: c.edge,
        s: c.s,
        model: c.model,
    }
}

/// With discs, every place a row keeps is reachable: the moving finger's disc clear of the
/// object and of every other finger (fixed ones included), checked by the reach's own test at
/// the grasp; every place it cuts that has closure is not.
#[test]
fn rows_with_discs_keep_only_reachable_places_of_four_fingers() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let p = regular(6);
    let reach = Reach::new(&p, 0.08, 0.05).unwrap();
    let (mut kept, mut cut) = (0, 0);
    for _ in 0..20 {
        let g = random_grasp(&p, 4, &mut rng);
        let map = feasibility_map_of(&p, &g, (1, 3), (2, 4), 12, Some(&reach)).unwrap();
        let plain = feasibility_map_of(&p, &g, (1, 3), (2, 4), 12, None).unwrap();
        for (row, full) in map.rows.iter().zip(&plain.rows) {
            for i in 1..200 {
                let t = i as f64 / 200.0;
                let mut places: Vec<(usize, f64)> =
                    g.contacts().iter().map(|c| (c.edge, c.s)).collect();
                places[1] = (2, row.s2);
                places[3] = (4, t);
                let ok = reach.check(&places).reachable;
                if row.set.intervals.iter().any(|iv| iv.contains(t)) {
                    assert!(ok, "kept an unreachable place {places:?}");
                    kept += 1;
                } else if full.set.intervals.iter().any(|iv| iv.contains(t))
                    && row
                        .blocked
                        .iter()
                        .all(|iv| (iv.lo - t).abs() > 1e-6 && (iv.hi - t).abs() > 1e-6)
                {
                    assert!(!ok, "cut a reachable place with closure {places:?}");
                    cut += 1;
                }
            }
        }
    }
    assert!(kept > 100 && cut > 100, "kept {kept}, cut {cut}");
}

#[test]
fn bad_fingers_are_refused() {
    let p = regular(6);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let g = random_grasp(&p, 4, &mut rng);
    let map = |a, b| feasibility_map_of(&p, &g, (a, b), (0, 1), 4, None).map(|_| ());
    assert_eq!(map(1, 1), Err(RegionError::SameFinger { finger: 1 }));
    assert_eq!(
        map(0, 4),
        Err(RegionError::FingerOutOfRange {
            finger: 4,
            count: 4
        })
    );
}
