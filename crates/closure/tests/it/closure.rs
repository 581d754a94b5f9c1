//! The closure test on the cases the mathematics settles, and its invariances (proptest).

use crate::support::star;

use polygrasp_closure::geometry::{na, Point, Polygon, Vector};
use polygrasp_closure::{
    check, CheckOptions, Configuration, Contact, ContactModel, Grasp, Verdict,
};
use proptest::prelude::*;

fn square() -> Polygon {
    Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap()
}

fn equilateral() -> Polygon {
    Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]]).unwrap()
}

fn verdict(p: &Polygon, contacts: &[Contact]) -> Verdict {
    check(
        &Grasp::new(p, None, contacts).unwrap(),
        &CheckOptions::default(),
    )
    .unwrap()
    .verdict
}

fn report(p: &Polygon, contacts: &[Contact]) -> polygrasp_closure::CheckReport {
    check(
        &Grasp::new(p, None, contacts).unwrap(),
        &CheckOptions::default(),
    )
    .unwrap()
}

#[test]
fn four_frictionless_fingers_on_a_square_can_hold_it() {
    // Bottom and top at a quarter push a clockwise couple, left and right a counter-clockwise
    // one: the four normal wrenches are a positive basis of R^3.
    let c = [
        Contact::frictionless(0, 0.25),
        Contact::frictionless(1, 0.75),
        Contact::frictionless(2, 0.25),
        Contact::frictionless(3, 0.75),
    ];
    let r = report(&square(), &c);
    assert_eq!(r.verdict, Verdict::Closure);
    // Each wrench is (±1, 0 or 0, ±1, ±1/4 / rho), rho = sqrt(2)/2; the L1 epsilon is the
    // distance to the facet through three of them, 1 / (2 sqrt 3) for this symmetric grasp.
    assert!(
        (r.epsilon - 1.0 / (2.0 * 3f64.sqrt())).abs() < 1e-12,
        "{}",
        r.epsilon
    );
    // The pinwheel, all couples one way, cannot resist the other turn.
    let pinwheel: Vec<Contact> = (0..4).map(|e| Contact::frictionless(e, 0.25)).collect();
    assert_eq!(verdict(&square(), &pinwheel), Verdict::NoClosure);
}

proptest! {
    #[test]
    fn three_frictionless_fingers_never_hold(
        e in proptest::array::uniform3(0usize..4),
        s in proptest::array::uniform3(0.001f64..0.999),
    ) {
        let c: Vec<Contact> = (0..3).map(|i| Contact::frictionless(e[i], s[i])).collect();
        prop_assert_eq!(verdict(&square(), &c), Verdict::NoClosure);
        prop_assert_eq!(verdict(&equilateral(), &c.iter().map(|c| Contact { edge: c.edge % 3, ..*c }).collect::<Vec<_>>()), Verdict::NoClosure);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    /// Three frictionless fingers never hold a planar object (three wrenches are never a positive
    /// basis of R^3: four are needed), on random convex and non-convex polygons: no grasp is
    /// closure, whatever the places.
    #[test]
    fn three_frictionless_fingers_never_hold_a_random_polygon(
        angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..10),
        radii in proptest::collection::vec(0.3f64..1.0, 10),
        convex in any::<bool>(),
        e in proptest::array::uniform3(0usize..64),
        s in proptest::array::uniform3(0.001f64..0.999),
    ) {
        let radii = if convex { vec![1.0; 10] } else { radii };
        let Some(p) = star(&angles, &radii) else { return Ok(()) };
        let c: Vec<Contact> = (0..3).map(|i| Contact::frictionless(e[i] % p.num_edges(), s[i])).collect();
        let v = verdict(&p, &c);
        prop_assert_ne!(v, Verdict::Closure, "{:?}", c);
    }
}

#[test]
fn triangle_midpoints_hold_as_soon_as_one_finger_has_friction() {
    let p = equilateral();
    let nnn: Vec<Contact> = (0..3).map(|e| Contact::frictionless(e, 0.5)).collect();
    let r = report(&p, &nnn);
    assert_eq!(r.verdict, Verdict::NoClosure);
    // The three normals meet at the centroid: the normal force focus of eq. (14).
    let Some(Configuration::NormalForceFocus { focus }) = r.configuration else {
        panic!("{:?}", r.configuration)
    };
    assert!((focus - Point::new(0.5, 3f64.sqrt() / 6.0)).norm() < 1e-12);
    for frictional in 0..3 {
        for mu in [0.01, 0.2, 1.0] {
            let mut c = nnn.clone();
            c[frictional].model = ContactModel::Frictional { mu };
            let r = report(&p, &c);
            assert_eq!(r.verdict, Verdict::Closure, "finger {frictional}, mu {mu}");
            // Eq. (14): the internal force is the normals' alone, angles of 120 degrees < 180.
            assert!(r.epsilon > 0.0);
        }
    }
}

/// The two-finger condition: two frictional contacts hold exactly when the line through them lies
/// strictly inside both friction cones with one orientation: squeezing (each force toward the other
/// finger, the paper's eq. 37 and Nguyen's condition) or, on a non-convex polygon, pushing apart
/// (each force away from the other). Four primitive wrenches positively span only through a
/// positive null combination, whose two contact forces must cancel with no moment: along that line.
fn nguyen(p1: Point, n1: Vector, mu1: f64, p2: Point, n2: Vector, mu2: f64) -> Option<bool> {
    let d = (p2 - p1).normalize();
    let a1 = d.dot(&n1).clamp(-1.0, 1.0).acos();
    let a2 = (-d).dot(&n2).clamp(-1.0, 1.0).acos();
    let pi = std::f64::consts::PI;
    let squeeze = (mu1.atan() - a1, mu2.atan() - a2);
    let apart = (mu1.atan() - (pi - a1), mu2.atan() - (pi - a2));
    // Too close to a cone edge to call.
    if [squeeze.0, squeeze.1, apart.0, apart.1]
        .iter()
        .any(|m| m.abs() < 1e-6)
    {
        return None;
    }
    Some((squeeze.0 > 0.0 && squeeze.1 > 0.0) || (apart.0 > 0.0 && apart.1 > 0.0))
}

fn polygon_strategy() -> impl Strategy<Value = Polygon> {
    (
        proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..9),
        proptest::collection::vec(0.3f64..1.0, 9),
        any::<bool>(),
    )
        .prop_filter_map("a simple polygon", |(a, r, convex)| {
            let radii: Vec<f64> = if convex { vec![1.0; 9] } else { r };
            star(&a, &radii)
        })
}

fn contact_strategy() -> impl Strategy<Value = (usize, f64, Option<f64>)> {
    (
        0usize..64,
        0.01f64..0.99,
        prop_oneof![Just(None), (0.05f64..1.5).prop_map(Some)],
    )
}

fn contacts_on(p: &Polygon, raw: &[(usize, f64, Option<f64>)]) -> Vec<Contact> {
    raw.iter()
        .map(|&(e, s, mu)| Contact {
            edge: e % p.num_edges(),
            s,
            model: mu.map_or(ContactModel::Frictionless, |mu| ContactModel::Frictional {
                mu,
            }),
        })
        .collect()
}

fn rigid(p: &Polygon, theta: f64, t: Vector, k: f64) -> Polygon {
    let rot = na::Rotation2::new(theta);
    Polygon::new(
        p.vertices()
            .iter()
            .map(|v| Point::from(rot * (v.coords * k)) + t)
            .collect(),
    )
    .unwrap()
}

/// Grasps of the invariance properties that either side called `boundary` (skipped by the
/// comparison), bounded at every case so that a change turning decisions into `boundary` fails.
static INVARIANCE_BOUNDARY: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Same verdict unless either is `boundary` (counted: at most 20 over the invariance properties'
/// 512 cases each, none when written); same epsilon.
fn same(
    a: polygrasp_closure::CheckReport,
    b: polygrasp_closure::CheckReport,
) -> Result<(), TestCaseError> {
    use std::sync::atomic::Ordering;
    if a.verdict == Verdict::Boundary || b.verdict == Verdict::Boundary {
        let n = INVARIANCE_BOUNDARY.fetch_add(1, Ordering::Relaxed) + 1;
        prop_assert!(n <= 20, "{} boundary answers", n);
    }
    if a.verdict != Verdict::Boundary && b.verdict != Verdict::Boundary {
        prop_assert_eq!(a.verdict, b.verdict);
        prop_assert!(
            (a.epsilon - b.epsilon).abs() <= 1e-9 * (1.0 + a.epsilon),
            "{} vs {}",
            a.epsilon,
            b.epsilon
        );
    }
    Ok(())
}

/// Regression: the fingers on two facing inner walls of a non-convex polygon hold by pushing
/// apart, which the squeeze-only form of the condition missed (the library was right).
#[test]
fn two_fingers_can_hold_by_pushing_apart() {
    let v = [
        [0.3, 0.0],
        [-0.29866374804218887, 0.028283663224411677],
        [-0.2108685674435829, -0.21338802043294539],
        [-0.47077890255485355, -0.5460153093553208],
        [-0.16143979015896429, -0.252858051391348],
        [-0.06758557288503411, -0.2922878552690853],
        [-0.05520311775980719, -0.7520013697269606],
    ];
    let p = Polygon::from_coords(&v).unwrap();
    let c = [
        Contact::frictional(5, 0.945062779876516, 1.2534950911854936),
        Contact::frictional(3, 0.01, 1.0876920891408433),
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    let (a, b) = (g.contacts()[0], g.contacts()[1]);
    let d = (b.point - a.point).normalize();
    // Each finger's force points away from the other, inside its cone.
    assert!((-d).dot(&a.normal).acos() < 1.2534950911854936f64.atan());
    assert!(d.dot(&b.normal).acos() < 1.0876920891408433f64.atan());
    assert_eq!(
        nguyen(
            a.point,
            a.normal,
            1.2534950911854936,
            b.point,
            b.normal,
            1.0876920891408433
        ),
        Some(true)
    );
    assert_eq!(verdict(&p, &c), Verdict::Closure);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn two_frictional_fingers_hold_iff_nguyen_says_so(
        p in polygon_strategy(),
        e in proptest::array::uniform2(0usize..64),
        s in proptest::array::uniform2(0.01f64..0.99),
        mu in proptest::array::uniform2(0.05f64..1.5),
    ) {
        let c = [
            Contact::frictional(e[0] % p.num_edges(), s[0], mu[0]),
            Contact::frictional(e[1] % p.num_edges(), s[1], mu[1]),
        ];
        let g = Grasp::new(&p, None, &c).unwrap();
        let (a, b) = (g.contacts()[0], g.contacts()[1]);
        prop_assume!((a.point - b.point).norm() > 1e-6);
        if let Some(want) = nguyen(a.point, a.normal, mu[0], b.point, b.normal, mu[1]) {
            let v = check(&g, &CheckOptions::default()).unwrap().verdict;
            prop_assert_eq!(v, if want { Verdict::Closure } else { Verdict::NoClosure });
        }
    }

    #[test]
    fn rigid_motion_and_uniform_scaling_change_nothing(
        p in polygon_strategy(),
        raw in proptest::collection::vec(contact_strategy(), 3..5),
        theta in -3.2f64..3.2,
        tx in -50.0f64..50.0,
        ty in -50.0f64..50.0,
        log_k in -3.0f64..3.0,
    ) {
        let c = contacts_on(&p, &raw);
        let q = rigid(&p, theta, Vector::new(tx, ty), 10f64.powf(log_k));
        same(report(&p, &c), report(&q, &c))?;
    }

    #[test]
    fn relabelling_the_fingers_changes_nothing(
        p in polygon_strategy(),
        raw in proptest::collection::vec(contact_strategy(), 3..5),
        rotate in 0usize..4,
    ) {
        let c = contacts_on(&p, &raw);
        let mut d = c.clone();
        d.reverse();
        let len = d.len();
        d.rotate_left(rotate % len);
        same(report(&p, &c), report(&p, &d))?;
    }

    #[test]
    fn reversing_the_vertex_order_and_mirroring_change_nothing(
        p in polygon_strategy(),
        raw in proptest::collection::vec(contact_strategy(), 3..5),
        shift in 0usize..9,
    ) {
        let c = contacts_on(&p, &raw);
        let n = p.num_edges();
        // The vertex list given backwards is normalised back to the same polygon.
        let mut back: Vec<Point> = p.vertices().to_vec();
        back.reverse();
        let q = Polygon::new(back).unwrap();
        prop_assert!(q.was_reversed());
        prop_assert_eq!(q.vertices(), p.vertices());
        // Starting the list at another vertex renumbers the edges.
        let k = shift % n;
        let mut shifted = p.vertices().to_vec();
        shifted.rotate_left(k);
        let q = Polygon::new(shifted).unwrap();
        let cq: Vec<Contact> = c.iter().map(|c| Contact { edge: (c.edge + n - k) % n, ..*c }).collect();
        same(report(&p, &c), report(&q, &cq))?;
        // The mirror image is clockwise; once reversed, edge i of the original is edge n - 2 - i
        // (mod n), run the other way: s becomes 1 - s.
        let mirrored: Vec<Point> = p.vertices().iter().map(|v| Point::new(-v.x, v.y)).collect();
        let m = Polygon::new(mirrored).unwrap();
        prop_assert!(m.was_reversed());
        let cm: Vec<Contact> = c.iter().map(|c| Contact { edge: (2 * n - 2 - c.edge) % n, s: 1.0 - c.s, ..*c }).collect();
        same(report(&p, &c), report(&m, &cm))?;
    }
}

/// A demand is decided as "the wrench lies inside the cone of the primitive wrenches" (see
/// `Demand`). Two frictionless fingers under the unit square at x = 0.3 and 0.7 and a frictional
/// one (mu 0.5) on the left side at y = 0.5: about the center (0.5, 0.5) the primitive wrenches
/// are (0, 1, -0.2), (0, 1, 0.2) and (1, +-0.5, -+0.25) (moments unscaled). (0.2, 1, 0) is
/// 0.5 + 0.5 of the first two plus 0.1 + 0.1 of the cone edges: strictly positive weights on
/// generators spanning R^3, so interior. (-0.2, 1, 0) needs a negative x push: outside. (0, 1, 0)
/// gives the left finger nothing: on a face of the cone, not inside.
#[test]
fn a_demand_is_held_exactly_when_it_lies_inside_the_cone() {
    use polygrasp_closure::hull::{verdict, HULL_TOL};
    use polygrasp_closure::Demand;
    let contacts = [
        Contact::frictionless(0, 0.3),
        Contact::frictionless(0, 0.7),
        Contact::frictional(3, 0.5, 0.5),
    ];
    let g = Grasp::new(&square(), None, &contacts).unwrap();
    assert_eq!(verdict(&g, HULL_TOL), Verdict::NoClosure);
    let with = |fx: f64, fy: f64, mz: f64| {
        verdict(
            &g.clone().with_demand(Some(Demand { fx, fy, mz })),
            HULL_TOL,
        )
    };
    assert_eq!(with(0.2, 1.0, 0.0), Verdict::Closure);
    // Only the direction matters.
    assert_eq!(with(2.0, 10.0, 0.0), Verdict::Closure);
    assert_eq!(with(-0.2, 1.0, 0.0), Verdict::NoClosure);
    assert_ne!(with(0.0, 1.0, 0.0), Verdict::Closure);
    // A moment the two bottom fingers cannot balance within the cone: 0.5 a1 = 0.5 a2 + ... fails
    // once |m| exceeds what 0.2 (a1 - a2) and 0.25 (b- - b+) reach with x = 0.2 and y = 1.
    assert_eq!(with(0.2, 1.0, 0.5), Verdict::NoClosure);
    // A zero demand is closure again; epsilon and the primitive wrenches ignore a demand.
    assert_eq!(with(0.0, 0.0, 0.0), Verdict::NoClosure);
    let d = g.clone().with_demand(Some(Demand {
        fx: 0.2,
        fy: 1.0,
        mz: 0.0,
    }));
    assert_eq!(
        d.primitive_wrenches().as_slice(),
        g.primitive_wrenches().as_slice()
    );
}
