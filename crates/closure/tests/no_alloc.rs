//! The closure check's hot path allocates nothing: an instrumented global allocator
//! (`stats_alloc`) around the hull verdict, the decision and the whole `check` (verdict, epsilon,
//! class) of placed grasps, including a decision resting on determinants in the band, which the
//! verdict resolves by moving the fingers on a copy of the grasp (see `hull::verdict`): up to
//! four contacts live inside the grasp.

mod support;
use support::regular;

use polygrasp_closure::hull::{decide, verdict, HULL_TOL};
use polygrasp_closure::{check, CheckOptions, Contact, Grasp};
use stats_alloc::{Region, StatsAlloc, INSTRUMENTED_SYSTEM};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

#[test]
fn the_check_of_a_placed_grasp_allocates_nothing() {
    let hexagon = regular(6);
    // Closure and no closure, all frictional, mixed, two contacts; then four frictionless
    // fingers at the middles of two pairs of opposite edges, whose wrenches come in exactly
    // opposite pairs: zero determinants, which the corner resolution settles.
    let mut grasps: Vec<Grasp> = [
        vec![
            Contact::frictional(0, 0.5, 0.4),
            Contact::frictional(2, 0.5, 0.4),
            Contact::frictional(4, 0.5, 0.4),
        ],
        vec![
            Contact::frictional(0, 0.5, 0.4),
            Contact::frictional(1, 0.5, 0.4),
            Contact::frictional(2, 0.5, 0.4),
        ],
        vec![
            Contact::frictional(0, 0.3, 0.4),
            Contact::frictionless(2, 0.5),
            Contact::frictionless(4, 0.7),
        ],
        vec![
            Contact::frictional(0, 0.5, 0.4),
            Contact::frictional(3, 0.5, 0.4),
        ],
        vec![
            Contact::frictionless(0, 0.5),
            Contact::frictionless(1, 0.5),
            Contact::frictionless(3, 0.5),
            Contact::frictionless(4, 0.5),
        ],
    ]
    .iter()
    .map(|c| Grasp::new(&hexagon, None, c).unwrap())
    .collect();
    let degenerate = grasps.pop().unwrap();
    let units: Vec<_> = grasps
        .iter()
        .map(|g| g.primitive_wrenches().normalized())
        .collect();
    let options = CheckOptions::default();
    let region = Region::new(GLOBAL);
    let mut closures = 0;
    for _ in 0..100 {
        for (g, u) in grasps.iter().zip(&units) {
            closures += usize::from(verdict(g, HULL_TOL).is_closure());
            closures += usize::from(decide(u.as_slice(), HULL_TOL).is_closure());
            closures += usize::from(check(g, &options).unwrap().verdict.is_closure());
        }
    }
    let change = region.change();
    assert_eq!(
        (change.allocations, change.reallocations),
        (0, 0),
        "allocations in the hot path"
    );
    // All but the three fingers on adjacent edges 0, 1, 2 (a half-plane of normals) hold, by all
    // three calls, every time.
    assert_eq!(closures, 900);
    let region = Region::new(GLOBAL);
    let _ = verdict(&degenerate, HULL_TOL);
    let _ = check(&degenerate, &options).unwrap();
    assert_eq!(region.change().allocations, 0);
}
