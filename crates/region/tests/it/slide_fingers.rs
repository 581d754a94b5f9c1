//! Slide intervals of grasps of two, four and five fingers (one moving, the others held) against
//! a dense grid of hull tests on the moved grasp, an independent computation: every grid point
//! strictly inside an interval has closure and every point outside has none (points within 1e-7
//! of a breakpoint, and `boundary` verdicts, excepted; the count of boundary points is bounded).
//! Relabelling the fingers gives the same intervals.

use crate::support::{l_shape, regular, star};

use polygrasp_closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::slide;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::cell::Cell;

/// A random grasp of `k` fingers on `p`: edges, parameters, models (a third frictionless).
fn contacts_strategy(k: usize) -> impl Strategy<Value = Vec<(usize, f64, Option<f64>)>> {
    proptest::collection::vec(
        (
            0usize..64,
            0.02f64..0.98,
            prop_oneof![1 => Just(None), 2 => (0.1f64..1.2).prop_map(Some)],
        ),
        k,
    )
}

fn grasp_of(p: &Polygon, spec: &[(usize, f64, Option<f64>)]) -> (Vec<Contact>, Grasp) {
    let contacts: Vec<Contact> = spec
        .iter()
        .map(|&(e, s, mu)| Contact {
            edge: e % p.num_edges(),
            s,
            model: mu.map_or(ContactModel::Frictionless, |mu| ContactModel::Frictional {
                mu,
            }),
        })
        .collect();
    let g = Grasp::new(p, None, &contacts).unwrap();
    (contacts, g)
}

/// Checks one finger's intervals on a grid of 400; returns (grid points inside, boundary points).
fn check_finger(contacts: &[Contact], g: &Grasp, finger: usize) -> (usize, usize) {
    let model = contacts[finger].model;
    let r = slide(g, finger, model).unwrap();
    let mut moved = g.clone();
    let (mut inside_count, mut boundary) = (0, 0);
    for i in 1..400 {
        let t = i as f64 / 400.0;
        if r.breakpoints.iter().any(|b| (b - t).abs() < 1e-7) {
            continue;
        }
        moved.move_contact(finger, t);
        let v = verdict(&moved, HULL_TOL);
        if v == Verdict::Boundary {
            boundary += 1;
            continue;
        }
        let inside = r.intervals.iter().any(|iv| iv.contains(t));
        assert_eq!(
            inside,
            v == Verdict::Closure,
            "k {} finger {finger} s {t}: {:?} ({contacts:?})",
            contacts.len(),
            r.intervals
        );
        inside_count += usize::from(inside);
    }
    (inside_count, boundary)
}

/// A runner with a fixed seed: the same cases on every run.
fn runner(cases: u32) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

#[test]
fn intervals_of_two_four_and_five_fingers_agree_with_a_dense_grid() {
    let polygons = [regular(6), regular(5), l_shape(), crate::support::square()];
    for k in [2usize, 4, 5] {
        let (with_closure, points, boundary) =
            (Cell::new(0usize), Cell::new(0usize), Cell::new(0usize));
        for p in &polygons {
            runner(60)
                .run(&(contacts_strategy(k), 0..k), |(spec, finger)| {
                    let (contacts, g) = grasp_of(p, &spec);
                    let (inside, b) = check_finger(&contacts, &g, finger);
                    with_closure.set(with_closure.get() + usize::from(inside > 0));
                    points.set(points.get() + 399);
                    boundary.set(boundary.get() + b);
                    Ok(())
                })
                .unwrap();
        }
        // Teeth: closure occurs (more often the more fingers hold), and boundary verdicts are
        // rare (a regression turning decisions into boundary fails here).
        let (with_closure, points, boundary) = (with_closure.get(), points.get(), boundary.get());
        let least = 10;
        eprintln!(
            "k {k}: {with_closure} grasps with closure, {boundary} boundary of {points} points"
        );
        assert!(
            with_closure >= least,
            "k {k}: {with_closure} grasps with closure somewhere"
        );
        assert!(
            boundary * 100 < points,
            "k {k}: {boundary} boundary points of {points}"
        );
    }
}

/// The same physical grasp with its fingers listed in another order slides the same.
#[test]
fn relabelling_the_fingers_gives_the_same_intervals() {
    let p = crate::support::star(
        &[0.0, 1.0, 2.1, 3.0, 4.2, 5.1],
        &[1.0, 0.5, 1.0, 0.6, 0.9, 0.55, 1.0, 1.0],
    )
    .unwrap();
    let mut runner = runner(80);
    let compared = Cell::new(0usize);
    runner
        .run(&(contacts_strategy(4), 0usize..4), |(spec, finger)| {
            let (contacts, g) = grasp_of(&p, &spec);
            let mut reversed = contacts.clone();
            reversed.reverse();
            let h = Grasp::new(&p, None, &reversed).unwrap();
            let a = slide(&g, finger, contacts[finger].model).unwrap();
            let b = slide(&h, 3 - finger, contacts[finger].model).unwrap();
            prop_assert_eq!(a.intervals.len(), b.intervals.len());
            for (x, y) in a.intervals.iter().zip(&b.intervals) {
                prop_assert!((x.lo - y.lo).abs() < 1e-12 && (x.hi - y.hi).abs() < 1e-12);
            }
            compared.set(compared.get() + a.intervals.len());
            Ok(())
        })
        .unwrap();
    assert!(compared.get() > 10, "{} intervals compared", compared.get());
    let _ = star;
}
