//! `plan` on arbitrary three-contact scenes, to two goals made from the scene (each finger
//! mirrored on its edge, `s -> 1 - s`; finger 3 moved to the middle of the next edge): never a
//! panic, and every move of a plan found re-checks by the hull test (a slide at its ends and
//! middle with the sliding finger frictionless, a lift on the two that stay, a place on the
//! three), the plan ending at the goal.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use polygrasp::closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp::closure::{Contact, ContactModel, Grasp};
use polygrasp::region::plan::{plan, MoveKind, Problem, Stop};
use polygrasp::region::RegionError;

fuzz_target!(|data: &[u8]| {
    let Some((text, scene)) = common::three_contact_scene(data) else {
        return;
    };
    if scene.polygon.num_edges() > 64 {
        return;
    }
    let c = &scene.contacts;
    let start = [c[0], c[1], c[2]];
    let n = scene.polygon.num_edges();
    let mirrored = start.map(|c| Stop {
        edge: c.edge,
        s: 1.0 - c.s,
    });
    let mut moved = start.map(|c| Stop {
        edge: c.edge,
        s: c.s,
    });
    moved[2] = Stop {
        edge: (c[2].edge + 1) % n,
        s: 0.5,
    };
    let center = Some(scene.grasp.center());
    for goal in [mirrored, moved] {
        if goal.iter().any(|g| !(g.s > 0.0 && g.s < 1.0)) {
            continue;
        }
        let problem = Problem {
            polygon: &scene.polygon,
            center,
            start,
            goal,
            demand: None,
            max_moves: 4,
            reach: None,
        };
        let p = match plan(&problem) {
            Ok(p) => p,
            // Two fingers at one place (the start or this goal): refused, as documented.
            Err(RegionError::SharedPlace { .. }) => continue,
            Err(e) => panic!("{text}: {e}"),
        };
        if !p.found() {
            assert!(p.moves.is_empty());
            continue;
        }
        let holds = |contacts: &[Contact]| {
            let g = Grasp::new(&scene.polygon, center, contacts).unwrap();
            verdict(&g, HULL_TOL) != Verdict::NoClosure
        };
        let mut st = start;
        for (k, m) in p.moves.iter().enumerate() {
            assert_eq!(
                (m.from.edge, m.from.s),
                (st[m.finger].edge, st[m.finger].s),
                "{text}"
            );
            match m.kind {
                MoveKind::Slide => {
                    for t in [0.0, 0.5, 1.0] {
                        let mut cs = st;
                        cs[m.finger].s = m.from.s + t * (m.to.s - m.from.s);
                        cs[m.finger].model = ContactModel::Frictionless;
                        assert!(holds(&cs), "{text}: move {k} {m:?}");
                    }
                }
                MoveKind::Lift => {
                    let pair: Vec<Contact> =
                        (0..3).filter(|&f| f != m.finger).map(|f| st[f]).collect();
                    assert!(holds(&pair), "{text}: move {k} {m:?}");
                }
                MoveKind::Place => {
                    let mut cs = st;
                    cs[m.finger].edge = m.to.edge;
                    cs[m.finger].s = m.to.s;
                    assert!(holds(&cs), "{text}: move {k} {m:?}");
                }
            }
            st[m.finger].edge = m.to.edge;
            st[m.finger].s = m.to.s;
        }
        // Places within 1e-10 in s are one place to the planner (see `plan`'s docs).
        assert!(
            st.iter()
                .zip(&goal)
                .all(|(c, g)| c.edge == g.edge && (c.s - g.s).abs() <= 1e-10),
            "{text}"
        );
    }
});
