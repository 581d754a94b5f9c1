//! The closure check's hot path allocates nothing: an instrumented global allocator
//! (`stats_alloc`) around the hull verdict, the decision and the whole `check` (verdict, epsilon,
//! class) of placed grasps: up to four contacts live inside the grasp, epsilon's points on the
//! stack. (A determinant the floats cannot sign is evaluated exactly, in big integers, which
//! allocate: the degenerate grasp below is decided, not counted.) Critical friction keeps its
//! buffers per thread: after its first call it allocates nothing either.

#[path = "it/support/mod.rs"]
mod support;
use support::regular;

use polygrasp_closure::hull::{decide, verdict, HULL_TOL};
use polygrasp_closure::{check, CheckOptions, Contact, Grasp};
use stats_alloc::{Region, StatsAlloc, INSTRUMENTED_SYSTEM};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// The allocator's counts are the process's, and the harness allocates on its own thread when a
/// test ends: one test, measuring one thing after another.
#[test]
fn the_hot_paths_allocate_nothing() {
    the_check_of_a_placed_grasp_allocates_nothing();
    critical_friction_allocates_only_its_first_buffers();
}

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
    assert_eq!(
        verdict(&degenerate, HULL_TOL),
        check(&degenerate, &options).unwrap().verdict
    );
}

fn critical_friction_allocates_only_its_first_buffers() {
    use polygrasp_closure::critical::{critical_mu, CriticalMu};
    let hexagon = regular(6);
    // A mu* from the sign sweep (three frictional fingers, alternate edges), zero (two fingers
    // facing each other on one line), never (two fingers on one edge), and a mixed grasp.
    let grasps: Vec<Grasp> = [
        vec![
            Contact::frictional(0, 0.3, 1.0),
            Contact::frictional(2, 0.6, 1.0),
            Contact::frictional(4, 0.4, 1.0),
        ],
        vec![
            Contact::frictional(0, 0.5, 1.0),
            Contact::frictional(3, 0.5, 1.0),
        ],
        vec![
            Contact::frictional(0, 0.3, 1.0),
            Contact::frictional(0, 0.7, 1.0),
        ],
        vec![
            Contact::frictional(0, 0.2, 1.0),
            Contact::frictionless(2, 0.5),
            Contact::frictional(4, 0.7, 1.0),
        ],
    ]
    .iter()
    .map(|c| Grasp::new(&hexagon, None, c).unwrap())
    .collect();
    let first: Vec<CriticalMu> = grasps.iter().map(|g| critical_mu(&hexagon, g)).collect();
    assert!(matches!(first[0], CriticalMu::At(_)), "{:?}", first[0]);
    assert_eq!(first[1..3], [CriticalMu::Zero, CriticalMu::Never]);
    // The buffers are kept per thread: the same calls again allocate nothing, but for the exact
    // confirmation of a positive mu* (the verdict at the root rests on a determinant that is
    // zero there, evaluated in big integers): zero and never are confirmed on the fast path.
    for (i, (g, want)) in grasps.iter().zip(&first).enumerate() {
        let region = Region::new(GLOBAL);
        for _ in 0..50 {
            assert_eq!(critical_mu(&hexagon, g), *want);
        }
        let change = region.change();
        if !matches!(want, CriticalMu::At(_)) {
            assert_eq!(
                (change.allocations, change.reallocations),
                (0, 0),
                "grasp {i}"
            );
        }
    }
}
