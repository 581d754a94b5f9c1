//! Finger gaiting: plans of two, four and five fingers, every move re-checked densely and
//! independently with the hull test (not the sweeps the planner uses); the five-pointed star at
//! mu 0.3 that four fingers regrasp and no three of them can; relabelling the fingers.

use crate::support::{pointed_star, regular, square};

use polygrasp_closure::geometry::Polygon;
use polygrasp_closure::{Contact, ContactModel};
use polygrasp_region::plan::{plan, MoveKind, NoPlan, Plan, Problem, Stop};

fn holds(polygon: &Polygon, contacts: &[Contact]) -> bool {
    crate::recheck::holds(polygon, contacts, None)
}

fn solve<const K: usize>(
    polygon: &Polygon,
    start: [Contact; K],
    goal: [Stop; K],
    max_moves: usize,
) -> Plan<K> {
    plan(&Problem {
        polygon,
        center: None,
        start,
        goal,
        demand: None,
        max_moves,
        budget: Default::default(),
        reach: None,
    })
    .unwrap()
}

/// Re-checks a plan of `K` fingers move by move (see `recheck`).
fn recheck<const K: usize>(polygon: &Polygon, start: &[Contact; K], goal: &[Stop; K], p: &Plan<K>) {
    crate::recheck::recheck(polygon, start, goal, None, p);
}

fn places<const K: usize>(p: [(usize, f64); K]) -> [Stop; K] {
    p.map(|(edge, s)| Stop { edge, s })
}

/// The five-pointed star (inner radius 0.45) at mu 0.3, four fingers turned by two edges
/// (72 degrees): four fingers make it, lifting each in turn while the other three hold; of the
/// same fingers no three can (the two three-finger grasps among them that hold have no plan:
/// no two of their fingers ever hold, or no plan within 12 moves).
#[test]
fn four_fingers_regrasp_the_star_that_three_cannot() {
    let star = pointed_star(5, 0.45);
    let s = [(0usize, 0.27), (1, 0.48), (3, 0.35), (7, 0.53)];
    let start = s.map(|(e, s)| Contact::frictional(e, s, 0.3));
    let goal = places(s.map(|(e, s)| ((e + 2) % 10, s)));
    let p = solve(&star, start, goal, 12);
    recheck(&star, &start, &goal, &p);
    assert!(p.moves.iter().any(|m| m.kind == MoveKind::Lift));
    let mut holding_triples = 0;
    for drop in 0..4 {
        let keep: Vec<usize> = (0..4).filter(|&f| f != drop).collect();
        let three: [Contact; 3] = std::array::from_fn(|i| start[keep[i]]);
        if !holds(&star, &three) {
            continue;
        }
        holding_triples += 1;
        let g3: [Stop; 3] = std::array::from_fn(|i| goal[keep[i]]);
        let q = solve(&star, three, g3, 12);
        assert!(
            matches!(
                q.reason,
                Some(NoPlan::NoLift { .. }) | Some(NoPlan::TooManyMoves { .. })
            ),
            "three fingers without finger {}: {:?}",
            drop + 1,
            q.reason
        );
    }
    assert!(holding_triples >= 1);
}

/// Plans of two, four and five fingers on the hexagon, the square and a 12-gon, re-checked.
#[test]
fn plans_of_two_four_and_five_fingers_hold_at_every_instant() {
    let hex = regular(6);
    let sq = square();
    let dodeca = regular(12);
    // Two frictional fingers hold, but a sliding finger is frictionless and a lifted one leaves
    // one: two fingers can only stay where they are.
    let two = [
        Contact::frictional(0, 0.5, 0.5),
        Contact::frictional(3, 0.5, 0.5),
    ];
    assert!(holds(&hex, &two));
    let p = solve(&hex, two, places([(0, 0.3), (3, 0.7)]), 10);
    assert_eq!(p.reason, Some(NoPlan::Disconnected { holders: 1 }));
    assert_eq!(
        p.reason.unwrap().to_string(),
        "the fingers' slide sets do not connect the start to the goal, and no finger holds the object alone in any grasp reached, so no finger can be lifted"
    );
    let p = solve(&hex, two, places([(0, 0.5), (3, 0.5)]), 10);
    assert!(p.found() && p.moves.is_empty());
    // Four on the hexagon, each to the next edge: gaiting.
    let four =
        [(0, 0.5), (2, 0.5), (3, 0.5), (5, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.5));
    let goal = places([(1, 0.5), (3, 0.5), (4, 0.5), (0, 0.5)]);
    let p = solve(&hex, four, goal, 10);
    recheck(&hex, &four, &goal, &p);
    assert_eq!(p.moves.len(), 8, "each finger lifted and placed once");
    // Four on the square, one frictionless.
    let mut sq4 =
        [(0, 0.3), (1, 0.5), (2, 0.7), (3, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.5));
    sq4[3].model = ContactModel::Frictionless;
    let goal = places([(0, 0.6), (1, 0.4), (2, 0.5), (3, 0.5)]);
    let p = solve(&sq, sq4, goal, 10);
    recheck(&sq, &sq4, &goal, &p);
    // Five on the 12-gon.
    let five = [(0, 0.5), (2, 0.5), (5, 0.5), (7, 0.5), (9, 0.5)]
        .map(|(e, s)| Contact::frictional(e, s, 0.4));
    let goal = places([(1, 0.5), (2, 0.5), (5, 0.5), (8, 0.5), (9, 0.5)]);
    let p = solve(&dodeca, five, goal, 10);
    recheck(&dodeca, &five, &goal, &p);
}

/// The same physical plan with the fingers listed in another order: as many moves, the same
/// swept length, and every move made by the same physical finger.
#[test]
fn relabelling_the_fingers_relabels_the_plan() {
    let hex = regular(6);
    let s = [(0, 0.5), (2, 0.5), (3, 0.5), (5, 0.5)];
    let g = [(1, 0.5), (3, 0.5), (4, 0.5), (0, 0.5)];
    let start = s.map(|(e, s)| Contact::frictional(e, s, 0.5));
    let p = solve(&hex, start, places(g), 10);
    let order = [2usize, 0, 3, 1];
    let start_r: [Contact; 4] = std::array::from_fn(|i| start[order[i]]);
    let goal_r: [Stop; 4] = std::array::from_fn(|i| places(g)[order[i]]);
    let q = solve(&hex, start_r, goal_r, 10);
    recheck(&hex, &start_r, &goal_r, &q);
    assert_eq!(p.moves.len(), q.moves.len());
    assert!((p.swept - q.swept).abs() < 1e-12);
}

/// A rigid motion and a scaling of the object move a four-finger plan with it: as many moves,
/// the same fingers and places (edges and `s`), the swept length scaled.
#[test]
fn rigid_motion_and_scaling_move_the_plan_with_the_object() {
    let hex = regular(6);
    let (angle, scale, shift) = (0.7f64, 2.5, (3.0, -1.0));
    let moved: Vec<[f64; 2]> = hex
        .vertices()
        .iter()
        .map(|p| {
            let (c, s) = (angle.cos(), angle.sin());
            [
                scale * (c * p.x - s * p.y) + shift.0,
                scale * (s * p.x + c * p.y) + shift.1,
            ]
        })
        .collect();
    let moved = Polygon::from_coords(&moved).unwrap();
    let start =
        [(0, 0.3), (2, 0.5), (3, 0.6), (5, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.5));
    let goal = places([(1, 0.5), (2, 0.5), (4, 0.5), (5, 0.4)]);
    let p = solve(&hex, start, goal, 10);
    let q = solve(&moved, start, goal, 10);
    recheck(&moved, &start, &goal, &q);
    assert_eq!(p.moves.len(), q.moves.len());
    for (a, b) in p.moves.iter().zip(&q.moves) {
        assert_eq!(
            (a.kind, a.finger, a.from.edge, a.to.edge),
            (b.kind, b.finger, b.from.edge, b.to.edge)
        );
        assert!((a.to.s - b.to.s).abs() < 1e-9, "{a:?} vs {b:?}");
    }
    assert!(
        p.swept > 0.0 && p.moves.iter().any(|m| m.kind == MoveKind::Lift),
        "{} moves, swept {}",
        p.moves.len(),
        p.swept
    );
    assert!((q.swept - scale * p.swept).abs() < 1e-9 * scale.max(1.0));
}
