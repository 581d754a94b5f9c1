//! Certified independent contact regions: every grasp inside has closure by both exact tests, no
//! face can be pushed out by the growth step without losing the certificate, and on the paper's
//! §4.1 configuration the certified segment of finger 3 covers the paper's exact segments.

use crate::support::fig2b_wedge;

use polygrasp_closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::certify::{best_on_edges, certify, grow, Setup, GROW_STEP, VERTEX_GAP};

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

fn hexagon() -> Polygon {
    let v: Vec<[f64; 2]> = (0..6)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 6.0;
            [t.cos(), t.sin()]
        })
        .collect();
    Polygon::from_coords(&v).unwrap()
}

fn check_region(setup: &Setup, r: &polygrasp_region::certify::Region) {
    let mut seed = 99;
    let contacts: Vec<Contact> = (0..3)
        .map(|i| Contact {
            edge: setup.edges[i],
            s: 0.5,
            model: setup.models[i],
        })
        .collect();
    let mut g = Grasp::new(setup.polygon, setup.center, &contacts).unwrap();
    // Random grasps inside, and the corners themselves.
    for n in 0..1008 {
        for (i, seg) in r.segments.iter().enumerate() {
            let t = if n < 8 {
                ((n >> i) & 1) as f64
            } else {
                lcg(&mut seed)
            };
            g.move_contact(i, seg.lo + t * (seg.hi - seg.lo));
        }
        assert_eq!(
            verdict(&g, HULL_TOL),
            Verdict::Closure,
            "{:?}",
            g.contacts()
        );
        assert_eq!(paper_verdict(&g), Verdict::Closure, "{:?}", g.contacts());
    }
    // No face moves one step further.
    let lo = r.segments.map(|s| s.lo);
    let hi = r.segments.map(|s| s.hi);
    for i in 0..3 {
        if lo[i] - GROW_STEP > VERTEX_GAP {
            let mut l = lo;
            l[i] -= GROW_STEP;
            assert!(
                certify(setup, l, hi).is_none(),
                "finger {i} lower face can grow"
            );
        }
        if hi[i] + GROW_STEP < 1.0 - VERTEX_GAP {
            let mut h = hi;
            h[i] += GROW_STEP;
            assert!(
                certify(setup, lo, h).is_none(),
                "finger {i} upper face can grow"
            );
        }
    }
    assert!(r.epsilon_worst_corner > 0.0);
    assert!(r
        .certificate
        .iter()
        .all(|w| w.positive.1 > 0.0 && w.negative.1 < 0.0));
}

#[test]
fn regions_on_the_hexagon_and_a_triangle_hold_everywhere_and_are_maximal() {
    let hex = hexagon();
    let f = ContactModel::Frictional { mu: 0.4 };
    let setup = Setup {
        polygon: &hex,
        center: None,
        edges: [0, 2, 4],
        models: [f; 3],
    };
    let r = grow(&setup, [0.5; 3]).expect("the alternate-edge grasp is certified");
    check_region(&setup, &r);
    // Symmetric seed, symmetric object: the three segments have about one length (the faces
    // are pushed in turn, the first with the most room, each to within GROW_STEP).
    let l = r.lengths(&hex);
    assert!(
        (l[0] - l[1]).abs() < 5.0 * GROW_STEP && (l[1] - l[2]).abs() < 5.0 * GROW_STEP,
        "{l:?}"
    );
    let best = best_on_edges(&setup, 5, 4).unwrap();
    check_region(&setup, &best);
    let tri = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]]).unwrap();
    let n = ContactModel::Frictionless;
    let setup = Setup {
        polygon: &tri,
        center: None,
        edges: [0, 1, 2],
        models: [ContactModel::Frictional { mu: 0.3 }, n, n],
    };
    let r = grow(&setup, [0.5; 3]).unwrap();
    check_region(&setup, &r);
    // Three frictionless fingers never hold: no region.
    let setup = Setup {
        polygon: &tri,
        center: None,
        edges: [0, 1, 2],
        models: [n; 3],
    };
    assert!(grow(&setup, [0.5; 3]).is_none());
}

#[test]
fn on_the_paper_configuration_the_certified_segment_covers_the_exact_ones() {
    let phi = 20f64.to_radians();
    let p = fig2b_wedge(20.0);
    let (f, n) = (
        ContactModel::Frictional { mu: 0.5 },
        ContactModel::Frictionless,
    );
    let tan = phi.tan();
    // Fingers 1, 2 at s = 0.3, 0.7 of the base; on edge 2, A at 0.7 and C at 0.3.
    for (models, lo, hi) in [
        ([f, n, n], 0.7 - (1.0 - tan / 0.5) * 0.4, 0.7), // AE, eq. (20)
        ([n, f, n], 0.3, 0.3 + (1.0 - tan / 0.5) * 0.4), // E'C', eq. (21)
    ] {
        let setup = Setup {
            polygon: &p,
            center: None,
            edges: [0, 0, 2],
            models,
        };
        assert!(
            certify(&setup, [0.3, 0.7, lo + 1e-6], [0.3, 0.7, hi - 1e-6]).is_some(),
            "{lo} {hi}"
        );
        assert!(certify(&setup, [0.3, 0.7, lo - 1e-4], [0.3, 0.7, hi]).is_none());
    }
    // BD for a frictional finger 3: the verticals through the contacts, x = 0.9 and 2.1.
    let c = phi.cos();
    let (b, d) = (1.0 - 0.9 / (3.0 * c * c), 1.0 - 2.1 / (3.0 * c * c));
    let setup = Setup {
        polygon: &p,
        center: None,
        edges: [0, 0, 2],
        models: [n, n, f],
    };
    assert!(certify(&setup, [0.3, 0.7, d + 1e-6], [0.3, 0.7, b - 1e-6]).is_some());
    // And the grown region from the middle of BD is a true region for all three fingers.
    let r = grow(&setup, [0.3, 0.7, 0.5 * (b + d)]).unwrap();
    check_region(&setup, &r);
}

/// Whether every grasp of a grid over the box `lo..hi` has closure by the exact hull verdict,
/// `n` points a side (and the first that fails, if one does).
fn grid_failure<const K: usize>(
    setup: &Setup<K>,
    lo: [f64; K],
    hi: [f64; K],
    n: usize,
) -> Option<[f64; K]> {
    let contacts: Vec<Contact> = (0..K)
        .map(|i| Contact {
            edge: setup.edges[i],
            s: lo[i],
            model: setup.models[i],
        })
        .collect();
    let mut g = Grasp::new(setup.polygon, setup.center, &contacts).unwrap();
    (0..n.pow(K as u32)).find_map(|mut k| {
        let s: [f64; K] = std::array::from_fn(|i| {
            let t = (k % n) as f64 / (n - 1) as f64;
            k /= n;
            lo[i] + t * (hi[i] - lo[i])
        });
        for (i, si) in s.iter().enumerate() {
            g.move_contact(i, *si);
        }
        (verdict(&g, HULL_TOL) != Verdict::Closure).then_some(s)
    })
}

/// The test of a region: sound on a dense grid, and maximal: each end of a segment
/// moved out by 2% of its edge (where the edge has room) takes in a grasp without closure,
/// found by a grid over the slab it adds.
fn sound_and_maximal<const K: usize>(setup: &Setup<K>, r: &polygrasp_region::certify::Region<K>) {
    let lo = r.segments.map(|s| s.lo);
    let hi = r.segments.map(|s| s.hi);
    let n = if K == 3 { 17 } else { 7 };
    assert_eq!(grid_failure(setup, lo, hi, n), None, "{r:?}");
    for i in 0..K {
        for upper in [false, true] {
            let room = if upper {
                1.0 - VERTEX_GAP - hi[i]
            } else {
                lo[i] - VERTEX_GAP
            };
            if room < 0.02 {
                continue;
            }
            let (mut l, mut h) = (lo, hi);
            if upper {
                l[i] = hi[i];
                h[i] = hi[i] + 0.02;
            } else {
                h[i] = lo[i];
                l[i] = lo[i] - 0.02;
            }
            assert!(
                grid_failure(setup, l, h, if K == 3 { 41 } else { 11 }).is_some(),
                "finger {} {} end of {r:?} can move 2% out",
                i + 1,
                if upper { "upper" } else { "lower" }
            );
        }
    }
    // The region's own report agrees: each end refuted within 2% of the longest edge.
    let longest = (0..K)
        .map(|i| setup.polygon.edges()[setup.edges[i]].length)
        .fold(0.0, f64::max);
    assert!(
        r.maximal_within.is_some_and(|m| m <= 0.02 * longest),
        "{r:?}"
    );
}

#[test]
fn regions_are_sound_and_maximal_on_a_dense_grid() {
    let c_part = crate::support::c_part();
    let l_shape = crate::support::l_shape();
    let hex = hexagon();
    let f = |mu: f64| ContactModel::Frictional { mu };
    let mut tested = 0;
    // The C-part: the whole three edges (no end has room).
    let arms = Setup {
        polygon: &c_part,
        center: None,
        edges: [1, 5, 7],
        models: [f(0.4); 3],
    };
    let r = grow(&arms, [0.5; 3]).unwrap();
    assert!(
        r.segments
            .iter()
            .all(|s| s.lo <= 1e-5 && s.hi >= 1.0 - 1e-5),
        "{r:?}"
    );
    assert_eq!(r.maximal_within, Some(0.0));
    sound_and_maximal(&arms, &r);
    for (polygon, edges, mu, seed) in [
        (&c_part, [1, 5, 7], 0.2, [0.5, 0.5, 0.3]),
        (&c_part, [0, 6, 7], 0.5, [0.5, 0.5, 0.5]),
        (&hex, [0, 2, 4], 0.4, [0.5; 3]),
        (&hex, [0, 2, 4], 0.2, [0.4, 0.6, 0.5]),
        (&l_shape, [0, 2, 4], 0.4, [0.6, 0.6, 0.7]),
        (&l_shape, [1, 4, 5], 0.5, [0.5, 0.5, 0.5]),
        (&l_shape, [0, 0, 4], 0.5, [0.2, 0.8, 0.5]),
    ] {
        let setup = Setup {
            polygon,
            center: None,
            edges,
            models: [f(mu); 3],
        };
        let Some(r) = grow(&setup, seed) else {
            continue;
        };
        sound_and_maximal(&setup, &r);
        tested += 1;
    }
    assert!(tested >= 6, "{tested}");
}
