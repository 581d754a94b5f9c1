//! `regions` on arbitrary three-contact scenes: the region grown from the scene's grasp, when it
//! has one, holds at its corners and its center by the hull test, and its segments contain the
//! seed inside the edges.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use polygrasp::closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp::region::certify::{grow, Setup};

fuzz_target!(|data: &[u8]| {
    let Some((text, scene)) = common::three_contact_scene(data) else {
        return;
    };
    let c = &scene.contacts;
    let setup = Setup {
        polygon: &scene.polygon,
        center: scene.center_given.then(|| scene.grasp.center()),
        edges: [c[0].edge, c[1].edge, c[2].edge],
        models: [c[0].model, c[1].model, c[2].model],
    };
    let Some(r) = grow(&setup, [c[0].s, c[1].s, c[2].s]) else {
        return;
    };
    let mut g = scene.grasp.clone();
    for corner in 0..9 {
        for (i, seg) in r.segments.iter().enumerate() {
            assert!(seg.lo > 0.0 && seg.hi < 1.0 && seg.lo <= r.seed[i] && r.seed[i] <= seg.hi);
            let s = if corner == 8 {
                0.5 * (seg.lo + seg.hi)
            } else if (corner >> i) & 1 == 1 {
                seg.hi
            } else {
                seg.lo
            };
            g.move_contact(i, s);
        }
        assert_eq!(
            verdict(&g, HULL_TOL),
            Verdict::Closure,
            "{text}: {:?}",
            r.segments
        );
    }
});
