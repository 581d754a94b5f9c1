//! Task scale against an independent linear programme solved by vertex enumeration (in the
//! test, no runtime dependency): for each task wrench `v`, maximise `t` with `t v = sum l_j p_j`,
//! `l >= 0`, `sum l_j <= 1`, over the points `p_j` of the wrench set; an optimal basic solution
//! uses at most three points, so every triple (with the origin among the points) is solved.

use polygrasp_closure::task::{task_scale, ForceBound};
use polygrasp_closure::{Contact, Grasp, Wrench};
use polygrasp_geometry::na;

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// max t with t v in conv(points), points holding the origin, by vertex enumeration.
fn lp(points: &[Wrench], v: &Wrench) -> f64 {
    let m = points.len();
    let mut best: f64 = 0.0;
    for a in 0..m {
        for b in a..m {
            for c in b..m {
                // [p_a p_b p_c -v; 1 1 1 0] (l_a, l_b, l_c, t) = (0, 0, 0, 1).
                let (pa, pb, pc) = (points[a], points[b], points[c]);
                let mat = na::Matrix4::new(
                    pa.x, pb.x, pc.x, -v.x, pa.y, pb.y, pc.y, -v.y, pa.z, pb.z, pc.z, -v.z, 1.0,
                    1.0, 1.0, 0.0,
                );
                let Some(x) = mat.lu().solve(&na::Vector4::new(0.0, 0.0, 0.0, 1.0)) else {
                    continue;
                };
                if x.iter().all(|y| y.is_finite())
                    && x[0] >= -1e-9
                    && x[1] >= -1e-9
                    && x[2] >= -1e-9
                {
                    best = best.max(x[3]);
                }
            }
        }
    }
    best
}

#[test]
fn the_task_scale_is_the_linear_programme_s() {
    let mut seed = 3;
    let (mut compared, mut positive_without_closure, mut zero) = (0, 0, 0);
    for polygon in [
        crate::support::regular(6),
        crate::support::l_shape(),
        crate::support::regular(3),
    ] {
        let n = polygon.num_edges();
        for _ in 0..150 {
            let k = 2 + (lcg(&mut seed) * 3.0) as usize;
            let contacts: Vec<Contact> = (0..k)
                .map(|_| {
                    let (e, s) = (
                        (lcg(&mut seed) * n as f64) as usize % n,
                        0.05 + 0.9 * lcg(&mut seed),
                    );
                    if lcg(&mut seed) < 0.7 {
                        Contact::frictional(e, s, 0.1 + lcg(&mut seed))
                    } else {
                        Contact::frictionless(e, s)
                    }
                })
                .collect();
            let g = Grasp::new(&polygon, None, &contacts).unwrap();
            let task: Vec<[f64; 3]> = (0..1 + (lcg(&mut seed) * 3.0) as usize)
                .map(|_| {
                    [
                        lcg(&mut seed) - 0.5,
                        lcg(&mut seed) - 0.9,
                        0.3 * (lcg(&mut seed) - 0.5),
                    ]
                })
                .collect();
            let got = task_scale(&g, &task, ForceBound::L1).unwrap();
            let mut points = vec![Wrench::zeros()];
            points.extend_from_slice(g.primitive_wrenches().as_slice());
            let per: Vec<f64> = task
                .iter()
                .map(|w| lp(&points, &Wrench::new(w[0], w[1], w[2] / g.rho())))
                .collect();
            let expected = per.iter().copied().fold(f64::INFINITY, f64::min);
            assert!(
                (got.scale - expected).abs() <= 1e-9 * expected.max(1.0),
                "{contacts:?} {task:?}: {} vs {expected}",
                got.scale
            );
            if expected > 0.0 {
                assert!(
                    (per[got.limiting] - expected).abs() <= 1e-9 * expected,
                    "limiting {}",
                    got.limiting
                );
            }
            let closure = polygrasp_closure::hull::verdict(&g, polygrasp_closure::hull::HULL_TOL)
                .is_closure();
            positive_without_closure += usize::from(!closure && got.scale > 0.0);
            zero += usize::from(got.scale == 0.0);
            compared += 1;
        }
    }
    assert_eq!(compared, 450);
    // The cases the module's doc speaks of occur: holding a load without closure, and not.
    assert!(
        positive_without_closure > 10 && zero > 10,
        "{positive_without_closure} {zero}"
    );
}

#[test]
fn l_infinity_against_the_minkowski_points() {
    let mut seed = 9;
    let polygon = crate::support::regular(5);
    for _ in 0..150 {
        let contacts: Vec<Contact> = (0..3)
            .map(|_| {
                Contact::frictional(
                    (lcg(&mut seed) * 5.0) as usize % 5,
                    0.1 + 0.8 * lcg(&mut seed),
                    0.2 + lcg(&mut seed),
                )
            })
            .collect();
        let g = Grasp::new(&polygon, None, &contacts).unwrap();
        let task = [[lcg(&mut seed) - 0.5, -1.0, 0.1 * (lcg(&mut seed) - 0.5)]];
        let got = task_scale(&g, &task, ForceBound::LInf).unwrap();
        let all = g.primitive_wrenches();
        let w = all.as_slice();
        let mut points = vec![Wrench::zeros()];
        for c in 0..3 {
            let group = &w[2 * c..2 * c + 2];
            let mut next = Vec::new();
            for p in &points {
                next.push(*p);
                next.extend(group.iter().map(|q| p + q));
            }
            points = next;
        }
        let expected = lp(
            &points,
            &Wrench::new(task[0][0], task[0][1], task[0][2] / g.rho()),
        );
        assert!(
            (got.scale - expected).abs() <= 1e-9 * expected.max(1.0),
            "{contacts:?}: {} vs {expected}",
            got.scale
        );
    }
}

#[test]
fn bad_task_sets_are_refused() {
    let tri = crate::support::regular(3);
    let g = Grasp::new(
        &tri,
        None,
        &(0..3)
            .map(|e| Contact::frictional(e, 0.5, 0.5))
            .collect::<Vec<_>>(),
    )
    .unwrap();
    assert_eq!(
        task_scale(&g, &[], ForceBound::L1).unwrap_err().to_string(),
        "the task set has no wrench"
    );
    assert_eq!(
        task_scale(&g, &[[0.0, f64::NAN, 0.0]], ForceBound::L1)
            .unwrap_err()
            .to_string(),
        "task wrench 1 is not finite"
    );
}
