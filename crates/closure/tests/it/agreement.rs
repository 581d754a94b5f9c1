//! The two exact closure tests, the hull test and the paper's, agree on every grasp that neither
//! calls `boundary`: 100,000 random grasps on convex and non-convex polygons with random models and
//! coefficients (every one compared, the boundary answers counted and bounded), and crafted
//! degenerate ones (concurrent normals, two or three contacts on one edge, opposite normals with
//! aligned or offset fingers and contacts next to vertices).

use crate::support::{fig2b_wedge, model, star};

use polygrasp_closure::geometry::{normal_foot, Point, Polygon};
use polygrasp_closure::hull::{verdict, verdict_without_fast_path, Verdict, HULL_TOL};
use polygrasp_closure::paper::{paper_check, paper_verdict, paper_verdict_in_floats};
use polygrasp_closure::{Contact, Grasp};
use proptest::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Grasps of each crafted family exactly on the boundary (the hull test's `boundary`, which the
/// paper's test as reported shares), bounded at every case so that a change turning decisions
/// into `boundary` fails.
static CONCURRENT_BOUNDARY: AtomicUsize = AtomicUsize::new(0);
static SHARED_BOUNDARY: AtomicUsize = AtomicUsize::new(0);
static OPPOSITE_BOUNDARY: AtomicUsize = AtomicUsize::new(0);

/// Firm verdicts of the paper's test in floating point that the exact test contradicts, in the
/// crafted families (grasps within rounding of a verdict change, where the float evaluation has
/// no error bound): counted and bounded. The random grasps must have none.
static FLOAT_CONTRADICTED: AtomicUsize = AtomicUsize::new(0);

/// Both verdicts: the hull test's (exact on the input), and the paper's evaluated in floating
/// point alone (the second, independent method: `boundary` within its band). A firm float verdict
/// the exact one contradicts is counted; the paper's test as reported (confirmed exactly) must
/// equal the hull test's, and so must the hull test's full path alone (which its fast path hides
/// on almost every grasp).
fn agree(p: &Polygon, contacts: &[Contact]) -> Result<(Verdict, Verdict), TestCaseError> {
    let g = Grasp::new(p, None, contacts).unwrap();
    let h = verdict(&g, HULL_TOL);
    let q = paper_verdict_in_floats(&g);
    if q != Verdict::Boundary && q != h {
        FLOAT_CONTRADICTED.fetch_add(1, Ordering::Relaxed);
    }
    prop_assert_eq!(paper_verdict(&g), h, "contacts {:?}", contacts);
    let full = verdict_without_fast_path(&g, HULL_TOL);
    prop_assert_eq!(h, full, "the full path alone, contacts {:?}", contacts);
    // A handful in about 9,000 crafted grasps when written.
    prop_assert!(FLOAT_CONTRADICTED.load(Ordering::Relaxed) <= 30);
    Ok((h, q))
}

fn models() -> impl Strategy<Value = [Option<f64>; 3]> {
    proptest::array::uniform3(prop_oneof![Just(None), (0.02f64..2.0).prop_map(Some)])
}

/// 100,000 random grasps, every one compared (none skipped): star-shaped polygons of 3 to 8
/// vertices (half of them convex, the others with radii from 0.3 to 1), three contacts anywhere with
/// random models and coefficients. The boundary answers are counted and bounded, so that a change
/// turning decisions into `boundary` fails.
#[test]
fn random_grasps() {
    let mut x = 0x853c49e6748fea9bu64;
    let mut u = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut compared, mut boundary, mut convex_count, mut closures) =
        (0usize, [0usize; 2], 0usize, 0usize);
    let mut own = 0;
    for case in 0..100_000 {
        let n = 3 + (u() * 6.0) as usize;
        // Gaps of 0.55 to 1 scaled to a full turn: each under half a turn (so the polygon is
        // star-shaped about the origin, hence simple) and over tau * 0.55 / 8 = 0.43, beyond the
        // 0.05 at which `star` merges angles.
        let gaps: Vec<f64> = (0..n).map(|_| 0.55 + 0.45 * u()).collect();
        let total: f64 = gaps.iter().sum();
        let mut angle = u() * std::f64::consts::TAU;
        let angles: Vec<f64> = gaps
            .iter()
            .map(|g| {
                let a = angle;
                angle += std::f64::consts::TAU * g / total;
                a
            })
            .collect();
        let convex = case % 2 == 0;
        convex_count += usize::from(convex);
        let radii: Vec<f64> = (0..9)
            .map(|_| if convex { 1.0 } else { 0.3 + 0.7 * u() })
            .collect();
        let p = star(&angles, &radii).expect("a star-shaped polygon");
        let c: Vec<Contact> = (0..3)
            .map(|_| {
                let edge = (u() * p.num_edges() as f64) as usize % p.num_edges();
                let s = 0.001 + 0.998 * u();
                let mu = (u() < 0.5).then(|| 0.02 + 1.98 * u());
                Contact {
                    edge,
                    s,
                    model: model(mu),
                }
            })
            .collect();
        let g = Grasp::new(&p, None, &c).unwrap();
        let (h, q) = agree(&p, &c).unwrap();
        own += usize::from(q != Verdict::Boundary && q != verdict(&g, HULL_TOL));
        closures += usize::from(h == Verdict::Closure);
        boundary[0] += usize::from(h == Verdict::Boundary);
        boundary[1] += usize::from(q == Verdict::Boundary);
        compared += 1;
    }
    eprintln!(
        "{compared} grasps ({convex_count} convex), {closures} with closure; boundary: hull {}, paper {}",
        boundary[0], boundary[1]
    );
    assert_eq!(compared, 100_000);
    assert_eq!(
        own, 0,
        "random grasps whose float paper verdict the exact test contradicts"
    );
    // Both verdicts, many times; random grasps almost never sit within the band of a change.
    assert!((10_000..90_000).contains(&closures), "{closures}");
    assert!(boundary[0] <= 10 && boundary[1] <= 10, "{boundary:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3_000))]

    /// Fingers at the feet of the perpendiculars from one inner point: the normals meet there.
    #[test]
    fn concurrent_normals(
        n in 3usize..9,
        q in (-0.4f64..0.4, -0.4f64..0.4),
        pick in proptest::array::uniform3(0usize..9),
        mus in models(),
    ) {
        let v: Vec<[f64; 2]> = (0..n).map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            [t.cos(), t.sin()]
        }).collect();
        let p = Polygon::from_coords(&v).unwrap();
        let q = Point::new(q.0, q.1);
        let mut c = Vec::new();
        for (i, &e) in pick.iter().enumerate() {
            let e = e % n;
            let s = normal_foot(p.edge(e).unwrap(), &q);
            if !(0.001..0.999).contains(&s) { return Ok(()) }
            c.push(Contact { edge: e, s, model: model(mus[i]) });
        }
        let (h, q) = agree(&p, &c)?;
        if h == Verdict::Boundary {
            let _ = q;
            CONCURRENT_BOUNDARY.fetch_add(1, Ordering::Relaxed);
        }
        // 260 of about 2,900 when written: built on degeneracies, many sit on a verdict change.
        prop_assert!(CONCURRENT_BOUNDARY.load(Ordering::Relaxed) <= 400);
    }

    /// The paper's test with its explanation and without it give one verdict (a consistency
    /// check of the paper's test with itself, on random convex grasps: not a comparison with the
    /// hull test).
    #[test]
    fn the_explained_and_the_fast_verdicts_are_one(
        angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..9),
        edges in proptest::array::uniform3(0usize..64),
        s in proptest::array::uniform3(0.001f64..0.999),
        mus in models(),
    ) {
        let Some(p) = star(&angles, &[1.0; 9]) else { return Ok(()) };
        let c: Vec<Contact> = (0..3)
            .map(|i| Contact { edge: edges[i] % p.num_edges(), s: s[i], model: model(mus[i]) })
            .collect();
        let g = Grasp::new(&p, None, &c).unwrap();
        prop_assert_eq!(paper_check(&g).verdict, paper_verdict(&g));
    }

    #[test]
    fn shared_edges(
        n in 3usize..8,
        e in proptest::array::uniform3(0usize..8),
        same in 2usize..4,
        s in proptest::array::uniform3(0.001f64..0.999),
        mus in models(),
    ) {
        let v: Vec<[f64; 2]> = (0..n).map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64 + 0.3;
            [1.3 * t.cos(), t.sin()]
        }).collect();
        let p = Polygon::from_coords(&v).unwrap();
        let c: Vec<Contact> = (0..3)
            .map(|i| Contact { edge: if i < same { e[0] % n } else { e[i] % n }, s: s[i], model: model(mus[i]) })
            .collect();
        let (h, q) = agree(&p, &c)?;
        if h == Verdict::Boundary {
            let _ = q;
            SHARED_BOUNDARY.fetch_add(1, Ordering::Relaxed);
        }
        // none of 3,000 when written.
        prop_assert!(SHARED_BOUNDARY.load(Ordering::Relaxed) <= 30);
    }

    /// Opposite normals on rectangles, trapezoids and hexagons, with fingers exactly aligned
    /// across or offset, and contacts next to vertices.
    #[test]
    fn opposite_and_near_vertex(
        shape in 0usize..3,
        s in proptest::array::uniform3(0.001f64..0.999),
        align in any::<bool>(),
        near in prop_oneof![Just(0.0), Just(1e-9), Just(1e-12), Just(1.0 - 1e-9)],
        third in 0usize..6,
        mus in models(),
    ) {
        let v: Vec<[f64; 2]> = match shape {
            0 => vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            1 => vec![[0.0, 0.0], [3.0, 0.0], [2.2, 1.2], [0.6, 1.2]],
            _ => (0..6).map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 6.0;
                [t.cos(), t.sin()]
            }).collect(),
        };
        let p = Polygon::from_coords(&v).unwrap();
        let n = p.num_edges();
        // Edge 0 and its opposite edge (parallel in all three shapes).
        let opposite = if n == 4 { 2 } else { 3 };
        let s1 = s[0];
        let p1 = p.edge(0).unwrap().point_at(s1);
        let s2 = if align { normal_foot(p.edge(opposite).unwrap(), &p1) } else { s[1] };
        if !(0.001..0.999).contains(&s2) { return Ok(()) }
        let s3 = if near > 0.0 { near } else { s[2] };
        let c = [
            Contact { edge: 0, s: s1, model: model(mus[0]) },
            Contact { edge: opposite, s: s2, model: model(mus[1]) },
            Contact { edge: third % n, s: s3, model: model(mus[2]) },
        ];
        let (h, q) = agree(&p, &c)?;
        if h == Verdict::Boundary {
            let _ = q;
            OPPOSITE_BOUNDARY.fetch_add(1, Ordering::Relaxed);
        }
        // 575 of about 2,750 when written: built on degeneracies, many sit on a verdict change.
        prop_assert!(OPPOSITE_BOUNDARY.load(Ordering::Relaxed) <= 800);
    }
}

/// Regression: with one parameter every unit inequality is +-1, so the paper's test once decided
/// a grasp at the end of a slide interval by the sign of rounding. Its depth now sends it to the
/// exact test on the input, which decides it as the hull test and the rational reference do.
#[test]
fn a_one_parameter_family_at_its_limit_is_boundary() {
    let phi = 20f64.to_radians();
    let p = fig2b_wedge(20.0);
    // Finger 1 frictional (mu 0.5) at 0.3, finger 2 at 0.7: finger 3 holds on AE, A at s = 0.7
    // of edge 2, E at 0.7 - (1 - tan(phi)/mu) 0.4 (eq. 20).
    let s_e = 0.7 - (1.0 - phi.tan() / 0.5) * 0.4;
    let at = |s: f64| {
        let c = [
            Contact::frictional(0, 0.3, 0.5),
            Contact::frictionless(0, 0.7),
            Contact::frictionless(2, s),
        ];
        paper_check(&Grasp::new(&p, None, &c).unwrap())
    };
    let g = Grasp::new(
        &p,
        None,
        &[
            Contact::frictional(0, 0.3, 0.5),
            Contact::frictionless(0, 0.7),
            Contact::frictionless(2, s_e),
        ],
    )
    .unwrap();
    let want = crate::rational::verdict(&g);
    assert_eq!(at(s_e).verdict, want, "{:?}", at(s_e));
    assert_eq!(
        polygrasp_closure::hull::verdict(&g, polygrasp_closure::hull::HULL_TOL),
        want
    );
    assert_eq!(at(s_e + 1e-4).verdict, Verdict::Closure);
    assert_eq!(at(s_e - 1e-4).verdict, Verdict::NoClosure);
    assert_eq!(at(0.7 - 1e-4).verdict, Verdict::Closure);
    assert_eq!(at(0.7 + 1e-4).verdict, Verdict::NoClosure);
}
