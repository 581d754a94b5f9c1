//! `slide` on arbitrary three-contact scenes: every finger, both models; intervals ordered,
//! inside (0, 1), and every interval's midpoint has closure by the hull test.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use polygrasp::closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp::closure::ContactModel;
use polygrasp::region::slide;

fuzz_target!(|data: &[u8]| {
    let Some((text, scene)) = common::three_contact_scene(data) else {
        return;
    };
    for finger in 0..3 {
        for model in [
            ContactModel::Frictionless,
            ContactModel::Frictional { mu: 0.5 },
        ] {
            let r =
                slide(&scene.polygon, &scene.grasp, finger, model).expect("a valid grasp slides");
            let mut last = 0.0;
            for iv in &r.intervals {
                assert!(
                    iv.lo >= last && iv.hi > iv.lo && iv.hi <= 1.0,
                    "{:?}",
                    r.intervals
                );
                last = iv.hi;
                let mut g = scene
                    .grasp
                    .with_contact(
                        &scene.polygon,
                        finger,
                        &polygrasp::closure::Contact {
                            edge: r.edge,
                            s: 0.5,
                            model,
                        },
                    )
                    .unwrap();
                g.move_contact(finger, 0.5 * (iv.lo + iv.hi));
                assert_ne!(
                    verdict(&g, HULL_TOL),
                    Verdict::NoClosure,
                    "{text}: {:?}",
                    r.intervals
                );
            }
        }
    }
});
