//! The quality metrics: hull volumes of solids whose volume is known (rotated boxes, simplices,
//! with interior points added), the singular values of a grasp matrix derived by hand, and
//! invariance of all three metrics under rigid motion, scaling and relabelling.

use polygrasp_closure::metrics::{hull_volume, metrics};
use polygrasp_closure::{Contact, Grasp, Wrench};
use polygrasp_geometry::Polygon;

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

fn rotation(seed: &mut u64) -> [[f64; 3]; 3] {
    // Gram-Schmidt on three random vectors.
    let mut v: Vec<Wrench> = (0..3)
        .map(|_| Wrench::new(lcg(seed) - 0.5, lcg(seed) - 0.5, lcg(seed) - 0.5))
        .collect();
    v[0] = v[0].normalize();
    v[1] = (v[1] - v[0] * v[0].dot(&v[1])).normalize();
    v[2] = v[0].cross(&v[1]);
    [
        [v[0].x, v[0].y, v[0].z],
        [v[1].x, v[1].y, v[1].z],
        [v[2].x, v[2].y, v[2].z],
    ]
}

fn apply(r: &[[f64; 3]; 3], p: &Wrench) -> Wrench {
    Wrench::new(
        r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z,
        r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z,
        r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z,
    )
}

#[test]
fn hull_volumes_of_known_solids() {
    let mut seed = 5;
    for _ in 0..200 {
        // A box with random sides, rotated and shifted, with interior points added.
        let (a, b, c) = (
            0.1 + lcg(&mut seed),
            0.1 + lcg(&mut seed),
            0.1 + lcg(&mut seed),
        );
        let r = rotation(&mut seed);
        let shift = Wrench::new(lcg(&mut seed), lcg(&mut seed), lcg(&mut seed));
        let mut pts = Vec::new();
        for x in [0.0, a] {
            for y in [0.0, b] {
                for z in [0.0, c] {
                    pts.push(apply(&r, &Wrench::new(x, y, z)) + shift);
                }
            }
        }
        for _ in 0..4 {
            let inner = Wrench::new(a * lcg(&mut seed), b * lcg(&mut seed), c * lcg(&mut seed));
            pts.push(apply(&r, &inner) + shift);
        }
        let v = hull_volume(&pts);
        assert!(
            (v - a * b * c).abs() < 1e-9 * (a * b * c),
            "{v} vs {}",
            a * b * c
        );
        // A simplex: |det| / 6.
        let q: Vec<Wrench> = (0..4)
            .map(|_| Wrench::new(lcg(&mut seed), lcg(&mut seed), lcg(&mut seed)))
            .collect();
        let det = (q[1] - q[0])
            .cross(&(q[2] - q[0]))
            .dot(&(q[3] - q[0]))
            .abs();
        if det > 1e-3 {
            assert!((hull_volume(&q) - det / 6.0).abs() < 1e-9, "{q:?}");
        }
    }
    // Flat: no volume.
    let flat = [
        Wrench::new(0.0, 0.0, 0.0),
        Wrench::new(1.0, 0.0, 0.0),
        Wrench::new(0.0, 1.0, 0.0),
        Wrench::new(1.0, 1.0, 0.0),
    ];
    assert_eq!(hull_volume(&flat), 0.0);
}

#[test]
fn the_metrics_are_invariant_under_rigid_motion_scaling_and_relabelling() {
    let mut seed = 11;
    let base = [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ];
    let mut compared = 0;
    for _ in 0..300 {
        let contacts: Vec<Contact> = (0..3)
            .map(|i| {
                let (e, s) = (
                    (lcg(&mut seed) * 6.0) as usize % 6,
                    0.05 + 0.9 * lcg(&mut seed),
                );
                if i == 2 {
                    Contact::frictionless(e, s)
                } else {
                    Contact::frictional(e, s, 0.2 + lcg(&mut seed))
                }
            })
            .collect();
        let poly = Polygon::from_coords(&base).unwrap();
        let m0 = metrics(&Grasp::new(&poly, None, &contacts).unwrap());
        // Rotated by a random angle, scaled by k, shifted.
        let (t, k) = (lcg(&mut seed) * 6.3, 0.01 + 100.0 * lcg(&mut seed));
        let moved: Vec<[f64; 2]> = base
            .iter()
            .map(|p| {
                [
                    k * (t.cos() * p[0] - t.sin() * p[1]) + 7.0,
                    k * (t.sin() * p[0] + t.cos() * p[1]) - 3.0,
                ]
            })
            .collect();
        let m1 =
            metrics(&Grasp::new(&Polygon::from_coords(&moved).unwrap(), None, &contacts).unwrap());
        // Relabelled: the contacts in another order.
        let mut shuffled = contacts.clone();
        shuffled.rotate_left(1);
        let m2 = metrics(&Grasp::new(&poly, None, &shuffled).unwrap());
        for m in [m1, m2] {
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-9);
            assert!(close(m.volume, m0.volume), "{m:?} {m0:?}");
            assert!(
                close(m.min_singular_value, m0.min_singular_value),
                "{m:?} {m0:?}"
            );
            assert!(close(m.isotropy, m0.isotropy), "{m:?} {m0:?}");
        }
        compared += 1;
    }
    assert_eq!(compared, 300);
}

#[test]
fn singular_values_by_hand() {
    // Four frictionless fingers at the middles of the unit square's sides: columns (0,1,0),
    // (-1,0,0), (0,-1,0), (1,0,0) (every normal through the center): G G^T = diag(2, 2, 0).
    let square = crate::support::square();
    let four: Vec<Contact> = (0..4).map(|e| Contact::frictionless(e, 0.5)).collect();
    let m = metrics(&Grasp::new(&square, None, &four).unwrap());
    assert_eq!((m.min_singular_value, m.isotropy), (0.0, 0.0));
    // Three frictional fingers at the middles of an equilateral triangle, mu 1: each contact adds
    // n n^T + t t^T; the forces sum to 3 I (x and y), the torques of the tangents to
    // 3 (r/rho)^2 with r = the inradius and rho the circumradius: r/rho = 1/2, so 3/4.
    let tri = crate::support::regular(3);
    let g = Grasp::new(
        &tri,
        None,
        &(0..3)
            .map(|e| Contact::frictional(e, 0.5, 1.0))
            .collect::<Vec<_>>(),
    )
    .unwrap();
    let m = metrics(&g);
    assert!(
        (m.min_singular_value - 0.75f64.sqrt()).abs() < 1e-12,
        "{m:?}"
    );
    assert!((m.isotropy - 0.5).abs() < 1e-12, "{m:?}");
}
