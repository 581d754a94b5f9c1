//! Contact forces by the Lemma: for random grasps with closure and random wrenches, the forces
//! apply exactly the wrench asked for and meet eq. (2) strictly; the minimum-squeeze forces apply
//! it too, within closed cones, never squeezing harder than the Lemma's. Without closure, the
//! wrench named in the error is one no contact forces can apply.

use crate::support::star;

use polygrasp_closure::forces::{contact_forces, ForcesError};
use polygrasp_closure::geometry::Polygon;
use polygrasp_closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp_closure::wrench::Wrench;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use proptest::prelude::*;

/// The wrench `(F, M)` that forces `(a_i, d_i)` apply, computed from the contacts directly.
fn applied(g: &Grasp, a: &[f64], d: &[f64]) -> [f64; 3] {
    let mut w = [0.0; 3];
    for (i, c) in g.contacts().iter().enumerate() {
        let f = c.normal * a[i] + c.tangent * d[i];
        w[0] += f.x;
        w[1] += f.y;
        w[2] += c.moment(&f);
    }
    w
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn the_lemmas_forces_apply_the_wrench_and_meet_eq_2(
        angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..8),
        radii in proptest::collection::vec(0.3f64..1.0, 8),
        edges in proptest::array::uniform3(0usize..64),
        s in proptest::array::uniform3(0.01f64..0.99),
        mus in proptest::array::uniform3(prop_oneof![Just(None), (0.05f64..1.5).prop_map(Some)]),
        wrench in proptest::array::uniform3(-5.0f64..5.0),
    ) {
        let Some(p) = star(&angles, &radii) else { return Ok(()) };
        let c: Vec<Contact> = (0..3).map(|i| Contact {
            edge: edges[i] % p.num_edges(),
            s: s[i],
            model: mus[i].map_or(ContactModel::Frictionless, |mu| ContactModel::Frictional { mu }),
        }).collect();
        let g = Grasp::new(&p, None, &c).unwrap();
        match contact_forces(&g, wrench) {
            Ok(r) => {
                prop_assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure);
                let (a, d) = (&r.forces.normal, &r.forces.tangential);
                let w = applied(&g, a, d);
                let size = 1.0 + wrench.iter().map(|x| x.abs()).fold(0.0, f64::max) + a.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
                for k in 0..3 {
                    prop_assert!((w[k] - wrench[k]).abs() <= 1e-9 * size, "{:?} vs {:?}", w, wrench);
                    prop_assert!((r.wrench[k] - wrench[k]).abs() <= 1e-9 * size);
                }
                for (i, c) in c.iter().enumerate() {
                    prop_assert!(a[i] > 0.0, "a_{} = {}", i, a[i]);
                    match c.model {
                        ContactModel::Frictional { mu } => prop_assert!(d[i].abs() < mu * a[i]),
                        ContactModel::Frictionless => prop_assert_eq!(d[i], 0.0),
                    }
                }
                let (ma, md) = (&r.min_squeeze.normal, &r.min_squeeze.tangential);
                let w = applied(&g, ma, md);
                for k in 0..3 {
                    prop_assert!((w[k] - wrench[k]).abs() <= 1e-7 * size, "min squeeze {:?} vs {:?}", w, wrench);
                }
                for (i, c) in c.iter().enumerate() {
                    prop_assert!(ma[i] >= -1e-9 * size);
                    if let ContactModel::Frictional { mu } = c.model {
                        prop_assert!(md[i].abs() <= mu * ma[i] + 1e-9 * size);
                    }
                }
                let top = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                prop_assert!(top(ma) <= top(a) + 1e-9 * size, "{} > {}", top(ma), top(a));
            }
            Err(ForcesError::NoClosure { fx, fy, mz }) => {
                prop_assert_ne!(verdict(&g, HULL_TOL), Verdict::Closure);
                // Every primitive wrench lies on the closed far side of the named one.
                let u = Wrench::new(fx, fy, mz / g.rho());
                prop_assert!(u.norm() > 0.5);
                for w in g.primitive_wrenches().normalized().as_slice() {
                    prop_assert!(u.dot(w) <= 1e-9, "{} for {:?}", u.dot(w), w);
                }
            }
            Err(ForcesError::Boundary) => {}
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
}

#[test]
fn triangle_midpoints_hold_a_push_and_a_twist() {
    let p = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]]).unwrap();
    let c = [
        Contact::frictional(0, 0.5, 0.3),
        Contact::frictionless(1, 0.5),
        Contact::frictionless(2, 0.5),
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    // A pure moment: only finger 1's friction can make it (the normals meet at the center).
    let r = contact_forces(&g, [0.0, 0.0, 0.05]).unwrap();
    let w = applied(&g, &r.forces.normal, &r.forces.tangential);
    assert!((w[2] - 0.05).abs() < 1e-12 && w[0].abs() < 1e-12 && w[1].abs() < 1e-12);
    // Finger 1's tangential force times its lever (sqrt3/6 to the center) is the moment.
    assert!(
        (r.forces.tangential[0] * 3f64.sqrt() / 6.0 - 0.05).abs() < 1e-12,
        "{:?}",
        r.forces
    );
    // The internal force of eq. (14) is along the normals, equal at 120 degrees.
    assert_eq!(r.homogeneous.tangential, vec![0.0, 0.0, 0.0]);
    for a in &r.homogeneous.normal {
        assert!((a - 1.0).abs() < 1e-12);
    }
    // Without friction the same moment is impossible.
    let n: Vec<Contact> = (0..3).map(|e| Contact::frictionless(e, 0.5)).collect();
    let g = Grasp::new(&p, None, &n).unwrap();
    assert!(matches!(
        contact_forces(&g, [0.0, 0.0, 0.05]),
        Err(ForcesError::NoClosure { .. })
    ));
}

/// Regression: the Lemma's k must be positive. Here the other bounds allow k = -1.17, where the
/// friction inequality of finger 1 fails.
#[test]
fn the_lemmas_k_is_positive() {
    let mut a = vec![
        5.840033402033709,
        5.696567282752189,
        0.5661040624508388,
        2.8237590491101683,
        2.5216702287964967,
        0.2905820224151673,
        1.549655664923224,
    ];
    let radii = [
        0.5921466338067323,
        0.7062423427054396,
        0.3,
        0.7870699147062712,
        0.3,
        0.8972309453349993,
        0.9500290281397799,
    ];
    a.sort_by(f64::total_cmp);
    a.dedup_by(|x, y| (*x - *y).abs() < 0.05);
    let v: Vec<[f64; 2]> = a
        .iter()
        .zip(&radii)
        .map(|(t, r)| [r * t.cos(), r * t.sin()])
        .collect();
    let p = Polygon::from_coords(&v).unwrap();
    let n = p.num_edges();
    let c = [
        Contact::frictional(46 % n, 0.5076374980952807, 1.2167747754102471),
        Contact::frictional(6 % n, 0.01, 0.05),
        Contact::frictionless(21 % n, 0.01),
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    let r = contact_forces(&g, [-0.6813329957374529, 2.7646447239393552, 0.0]).unwrap();
    assert!(r.k_min >= 0.0 && r.k > r.k_min);
    assert!(r.forces.tangential[0].abs() < 1.2167747754102471 * r.forces.normal[0]);
}

#[test]
fn other_contact_counts_are_an_error_not_a_panic() {
    let p = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    let four: Vec<Contact> = (0..4).map(|e| Contact::frictional(e, 0.5, 0.5)).collect();
    let g = Grasp::new(&p, None, &four).unwrap();
    assert_eq!(
        contact_forces(&g, [0.0, 1.0, 0.0]),
        Err(ForcesError::ContactCount { found: 4 })
    );
    let one = Grasp::new(&p, None, &four[..1]).unwrap();
    assert_eq!(
        contact_forces(&one, [0.0, 1.0, 0.0]),
        Err(ForcesError::ContactCount { found: 1 })
    );
}
