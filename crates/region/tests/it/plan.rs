//! Regrasp plans: every move re-checked densely and independently with the hull test (not the
//! sweeps the planner uses), plans whose shortest length is known by hand, the reasons for no
//! plan, and invariance under rigid motion, scaling and relabelling the fingers.

use crate::recheck::{holds, recheck};
use crate::support::{regular, square};

use polygrasp_closure::geometry::{Point, Polygon};
use polygrasp_closure::{Contact, ContactModel, Demand, Grasp};
use polygrasp_region::plan::{plan, MoveKind, NoPlan, Plan, Problem, Stop, DEFAULT_MAX_MOVES};

fn hexagon() -> Polygon {
    regular(6)
}

fn stops(places: [(usize, f64); 3]) -> [Stop; 3] {
    places.map(|(edge, s)| Stop { edge, s })
}

fn frictional(places: [(usize, f64); 3], mu: f64) -> [Contact; 3] {
    places.map(|(e, s)| Contact::frictional(e, s, mu))
}

fn solve(polygon: &Polygon, start: [Contact; 3], goal: [Stop; 3]) -> Plan {
    solve_with(polygon, start, goal, None, DEFAULT_MAX_MOVES)
}

fn solve_with(
    polygon: &Polygon,
    start: [Contact; 3],
    goal: [Stop; 3],
    demand: Option<Demand>,
    max_moves: usize,
) -> Plan {
    plan(&Problem {
        polygon,
        center: None,
        start,
        goal,
        demand,
        max_moves,
        budget: Default::default(),
        reach: None,
    })
    .unwrap()
}

/// The shipped hexagon grasp (`assets/grasps/hexagon-three.json`: fingers at the middles of
/// edges 0, 2, 4, mu 0.4) to other places on the same edges. Each finger must move, so at least
/// three moves; with three, each moves once and, staying on its edge, by a slide (a lift and
/// its place are two moves), so the swept length is at least the sum of |ds| L with L = 1:
/// 0.3 + 0.3 + 0.2 = 0.8. The planner meets both bounds.
#[test]
fn the_hexagon_grasp_slides_each_finger_once() {
    let hex = hexagon();
    let start = frictional([(0, 0.5), (2, 0.5), (4, 0.5)], 0.4);
    let goal = stops([(0, 0.2), (2, 0.8), (4, 0.3)]);
    let p = solve(&hex, start, goal);
    assert_eq!(p.moves.len(), 3);
    assert!(p.moves.iter().all(|m| m.kind == MoveKind::Slide));
    let swept = recheck(&hex, &start, &goal, None, &p);
    assert!((swept - 0.8).abs() < 1e-9, "{swept}");
}

/// Fingers on opposite hexagon edges 0 and 3 hold by themselves when their connecting line lies
/// in both cones (here it is the common normal), so the third finger can be lifted and placed.
/// Moving finger 3 from edge 1 to edge 5 takes a lift and a place (two moves, none fewer: a
/// slide never leaves its edge) and sweeps nothing.
#[test]
fn a_lift_and_a_place_move_a_finger_to_another_edge() {
    let hex = hexagon();
    let start = frictional([(0, 0.5), (3, 0.5), (1, 0.5)], 0.4);
    let goal = stops([(0, 0.5), (3, 0.5), (5, 0.5)]);
    let p = solve(&hex, start, goal);
    let kinds: Vec<MoveKind> = p.moves.iter().map(|m| m.kind).collect();
    assert_eq!(kinds, [MoveKind::Lift, MoveKind::Place]);
    assert_eq!(recheck(&hex, &start, &goal, None, &p), 0.0);
}

/// Two fingers must change edges, so at least four moves. Finger 2 (edge 3) can be lifted only
/// while fingers 1 and 3 hold, which on the hexagon with mu 0.4 needs them on opposite edges
/// (normals 60 degrees from anti-parallel leave no line inside both 21.8-degree cones): finger 3
/// must first reach edge 3 (opposite finger 1's edge 0), which its own lift allows since 1 and 2
/// hold. Four moves, and with max_moves 3 there is no plan.
#[test]
fn two_fingers_change_edges_in_four_moves_and_not_in_three() {
    let hex = hexagon();
    let start = frictional([(0, 0.5), (3, 0.5), (1, 0.5)], 0.4);
    let goal = stops([(0, 0.5), (4, 0.5), (3, 0.3)]);
    let p = solve(&hex, start, goal);
    assert_eq!(p.moves.len(), 4, "{:?}", p.moves);
    assert_eq!((p.moves[0].kind, p.moves[0].finger), (MoveKind::Lift, 2));
    recheck(&hex, &start, &goal, None, &p);
    let none = solve_with(&hex, start, goal, None, 3);
    assert_eq!(none.reason, Some(NoPlan::TooManyMoves { max_moves: 3 }));
    assert!(none.moves.is_empty());
}

/// The square with three frictional fingers (mu 0.5) at the bottom (x = 0.4), right (y = 0.5)
/// and top (x = 0.5); finger 1 should go to x = 0.6, the others stay. Fewer than three moves
/// cannot do it: a move of finger 2 or 3 must be undone by another, so a plan of one or two moves
/// moves finger 1 alone, by one slide (two in a row are one), which fails on the way (finger 1
/// frictionless at x = 0.5 does not hold: checked below), or by a lift and a place, which needs
/// fingers 2 and 3, on adjacent sides, to hold by themselves (they do not: checked below). The
/// planner moves finger 2 out of the way, slides finger 1, and moves finger 2 back: three.
#[test]
fn a_detour_makes_room_for_a_slide() {
    let sq = square();
    let start = frictional([(0, 0.4), (1, 0.5), (2, 0.5)], 0.5);
    let goal = stops([(0, 0.6), (1, 0.5), (2, 0.5)]);
    let p = solve(&sq, start, goal);
    assert_eq!(p.moves.len(), 3, "{:?}", p.moves);
    assert_eq!(p.moves[0].finger, p.moves[2].finger);
    assert_eq!(p.moves[1].finger, 0);
    recheck(&sq, &start, &goal, None, &p);
    let mut c = start.to_vec();
    c[0] = Contact::frictionless(0, 0.5);
    assert!(!holds(&sq, &c, None));
    assert!(!holds(&sq, &start[1..], None));
}

#[test]
fn the_start_is_a_plan_of_no_moves() {
    let hex = hexagon();
    let start = frictional([(0, 0.5), (2, 0.5), (4, 0.5)], 0.4);
    let p = solve(&hex, start, stops([(0, 0.5), (2, 0.5), (4, 0.5)]));
    assert!(p.found());
    assert!(p.moves.is_empty());
    assert_eq!(p.swept, 0.0);
}

/// Why there is no plan: the goal or the start without closure, and a finger that must change
/// edges on an object where, from the start's edges, no two fingers ever hold (hexagon edges 0,
/// 2, 4 are pairwise 120 degrees apart: no line lies in two 21.8-degree cones).
#[test]
fn no_plan_says_why() {
    let hex = hexagon();
    let start = frictional([(0, 0.5), (2, 0.5), (4, 0.5)], 0.4);
    // Three fingers on edges 0, 1, 2 of the hexagon push into a half-plane: no closure.
    let p = solve(&hex, start, stops([(0, 0.5), (1, 0.5), (2, 0.5)]));
    assert_eq!(p.reason, Some(NoPlan::GoalNotHeld { wrench: false }));
    let bad = frictional([(0, 0.5), (1, 0.5), (2, 0.5)], 0.4);
    let p = solve(&hex, bad, stops([(0, 0.5), (2, 0.5), (4, 0.5)]));
    assert_eq!(p.reason, Some(NoPlan::StartNotHeld { wrench: false }));
    let p = solve(&hex, start, stops([(1, 0.5), (3, 0.5), (5, 0.5)]));
    assert_eq!(
        p.reason,
        Some(NoPlan::NoLift {
            finger: 0,
            from: 0,
            to: 1,
            holders: 2
        })
    );
    assert!(p
        .reason
        .unwrap()
        .to_string()
        .contains("no two fingers hold"));
}

/// With a demand the plan keeps that wrench applied instead of closure. Two frictionless fingers
/// under the square and a frictional one on its left side (mu 0.5) never have closure (nothing
/// pushes left), but they apply (0.2, 1, 0): hold the object up against gravity and a push to
/// the left. Sliding finger 1 from x = 0.3 to x = 0.2 keeps it (re-checked densely with the
/// demand), and without the demand there is nothing to keep.
#[test]
fn a_plan_can_keep_a_wrench_instead_of_closure() {
    let sq = square();
    let start = [
        Contact::frictionless(0, 0.3),
        Contact::frictionless(0, 0.7),
        Contact::frictional(3, 0.5, 0.5),
    ];
    let goal = stops([(0, 0.2), (0, 0.7), (3, 0.5)]);
    let demand = Some(Demand {
        fx: 0.2,
        fy: 1.0,
        mz: 0.0,
    });
    let p = solve_with(&sq, start, goal, demand, DEFAULT_MAX_MOVES);
    assert_eq!(p.moves.len(), 1);
    let swept = recheck(&sq, &start, &goal, demand, &p);
    assert!((swept - 0.1).abs() < 1e-12);
    let p = solve(&sq, start, goal);
    assert_eq!(p.reason, Some(NoPlan::StartNotHeld { wrench: false }));
}

/// Rigid motion and uniform scaling change no move and scale the swept length; relabelling the
/// fingers relabels the moves and changes neither count nor length.
#[test]
fn plans_are_invariant_under_similarity_and_relabelling() {
    let sq = square();
    let start = frictional([(0, 0.4), (1, 0.5), (2, 0.5)], 0.5);
    let goal = stops([(0, 0.6), (1, 0.5), (2, 0.5)]);
    let base = solve(&sq, start, goal);
    let (angle, scale, shift) = (0.7f64, 3.5, Point::new(-2.0, 5.0));
    let moved: Vec<[f64; 2]> = sq
        .vertices()
        .iter()
        .map(|p| {
            let (c, s) = (angle.cos(), angle.sin());
            [
                scale * (c * p.x - s * p.y) + shift.x,
                scale * (s * p.x + c * p.y) + shift.y,
            ]
        })
        .collect();
    let moved = Polygon::from_coords(&moved).unwrap();
    let p = solve(&moved, start, goal);
    assert_eq!(p.moves.len(), base.moves.len());
    assert!((p.swept - scale * base.swept).abs() < 1e-9);
    recheck(&moved, &start, &goal, None, &p);
    // Fingers in the order 3, 1, 2.
    let order = [2, 0, 1];
    let start_r = order.map(|f| start[f]);
    let goal_r = order.map(|f| goal[f]);
    let p = solve(&sq, start_r, goal_r);
    assert_eq!(p.moves.len(), base.moves.len());
    assert!((p.swept - base.swept).abs() < 1e-9);
    recheck(&sq, &start_r, &goal_r, None, &p);
}

/// Plans between random closure grasps on the hexagon (40 problems, each finger to another place
/// on its own edge), re-checked move by move: each plan has at least three moves and is the same
/// (moves, swept length scaled) for the problem turned, scaled, moved and relabelled; each
/// problem without a plan says one of the search's reasons.
#[test]
fn random_plans_recheck() {
    let hex = hexagon();
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut found = 0;
    let mut tried = 0;
    let mut attempts = 0;
    while tried < 40 && attempts < 100_000 {
        attempts += 1;
        let edges = [(0, 2, 4), (0, 3, 1), (1, 4, 2), (0, 3, 2)][tried % 4];
        let pick = |e, next: &mut dyn FnMut() -> f64| (e, 0.1 + 0.8 * next());
        let places = [
            pick(edges.0, &mut next),
            pick(edges.1, &mut next),
            pick(edges.2, &mut next),
        ];
        let start = frictional(places, 0.4);
        let goal_places = [
            pick(edges.0, &mut next),
            pick(edges.1, &mut next),
            pick(edges.2, &mut next),
        ];
        let goal = stops(goal_places);
        if !holds(&hex, &start, None) || !holds(&hex, &frictional(goal_places, 0.4), None) {
            continue;
        }
        tried += 1;
        let p = solve(&hex, start, goal);
        match &p.reason {
            None => {
                found += 1;
                recheck(&hex, &start, &goal, None, &p);
                // Every finger starts and ends on one edge at another place: each moves at least
                // once.
                assert!(p.moves.len() >= 3, "{} moves", p.moves.len());
                // The same problem turned, scaled and moved, its fingers relabelled 3, 1, 2: the
                // same number of moves, the swept length scaled.
                let (angle, scale) = (0.3 + 5.0 * next(), 0.5 + 3.0 * next());
                let shift = Point::new(10.0 * next() - 5.0, 10.0 * next() - 5.0);
                let (c, s) = (angle.cos(), angle.sin());
                let moved: Vec<[f64; 2]> = hex
                    .vertices()
                    .iter()
                    .map(|p| {
                        [
                            scale * (c * p.x - s * p.y) + shift.x,
                            scale * (s * p.x + c * p.y) + shift.y,
                        ]
                    })
                    .collect();
                let moved = Polygon::from_coords(&moved).unwrap();
                let order = [2, 0, 1];
                let (start_r, goal_r) = (order.map(|f| start[f]), order.map(|f| goal[f]));
                let q = solve(&moved, start_r, goal_r);
                assert_eq!(q.moves.len(), p.moves.len(), "{start:?} -> {goal:?}");
                assert!(
                    (q.swept - scale * p.swept).abs() < 1e-9 * (1.0 + scale * p.swept),
                    "swept {} against {} x {scale}",
                    q.swept,
                    p.swept
                );
                recheck(&moved, &start_r, &goal_r, None, &q);
            }
            // Start and goal hold and are valid: only the search's own reasons can remain.
            Some(why) => {
                assert!(
                    matches!(
                        why,
                        NoPlan::NoLift { .. }
                            | NoPlan::Disconnected { .. }
                            | NoPlan::TooManyMoves { .. }
                    ),
                    "{start:?} -> {goal:?}: {why:?}"
                );
            }
        }
    }
    assert_eq!(tried, 40);
    assert!(found >= 20, "{found} of 40");
}

/// The fewest moves by breadth-first search over a grid of `grid` places per edge (`(k + 0.37) /
/// grid`: off the symmetric places where, on the square, one finger would sit exactly on the
/// boundary of another's set and rounding alone would decide), every move validated exactly: a slide by the exact slide set (the sweep),
/// a lift by the hull test on the other two, a place by the hull test on the three; no finger
/// passes or lands on another. `None` when none within `max_moves`.
fn grid_moves(
    polygon: &Polygon,
    models: [ContactModel; 3],
    start: [(usize, usize); 3],
    goal: [(usize, usize); 3],
    grid: usize,
    max_moves: usize,
) -> Option<usize> {
    use polygrasp_region::sweep::Sweeper;
    use std::collections::HashMap;
    type State = [(usize, usize); 3];
    let at = |k: usize| (k as f64 + 0.37) / grid as f64;
    let contacts = |st: &State| -> Vec<Contact> {
        (0..3)
            .map(|f| Contact {
                edge: st[f].0,
                s: at(st[f].1),
                model: models[f],
            })
            .collect()
    };
    let mut best: HashMap<State, usize> = HashMap::from([(start, 0)]);
    // Buckets by move count: a lift and its place are two moves.
    let mut buckets: Vec<Vec<State>> = vec![Vec::new(); max_moves + 3];
    buckets[0].push(start);
    let mut sweeper = Sweeper::new();
    for d in 0..=max_moves {
        for st in std::mem::take(&mut buckets[d]) {
            if best[&st] != d {
                continue;
            }
            if st == goal {
                return Some(d);
            }
            if d == max_moves {
                continue;
            }
            let mut reach = |next: State, cost: usize, buckets: &mut Vec<Vec<State>>| {
                if d + cost <= max_moves && best.get(&next).is_none_or(|&b| b > d + cost) {
                    best.insert(next, d + cost);
                    buckets[d + cost].push(next);
                }
            };
            for i in 0..3 {
                let mut c = contacts(&st);
                c[i].model = ContactModel::Frictionless;
                let mut g = Grasp::new(polygon, None, &c).unwrap();
                let set = sweeper.closure_set(&mut g, i).intervals;
                let from = at(st[i].1);
                if let Some(iv) = set.iter().find(|iv| iv.contains(from)) {
                    for k in 0..grid {
                        let (lo, hi) = (from.min(at(k)), from.max(at(k)));
                        let blocked = (0..3).any(|j| {
                            j != i && st[j].0 == st[i].0 && (lo..=hi).contains(&at(st[j].1))
                        });
                        if k != st[i].1 && iv.contains(at(k)) && !blocked {
                            let mut next = st;
                            next[i].1 = k;
                            reach(next, 1, &mut buckets);
                        }
                    }
                }
                let all = contacts(&st);
                let pair: Vec<Contact> = (0..3).filter(|&f| f != i).map(|f| all[f]).collect();
                if d + 2 > max_moves || !holds(polygon, &pair, None) {
                    continue;
                }
                for e in 0..polygon.num_edges() {
                    for k in 0..grid {
                        let mut next = st;
                        next[i] = (e, k);
                        let taken = (0..3).any(|j| j != i && st[j] == (e, k));
                        if next != st && !taken && holds(polygon, &contacts(&next), None) {
                            reach(next, 2, &mut buckets);
                        }
                    }
                }
            }
        }
    }
    None
}

/// The planner never needs more moves than a breadth-first search over a grid of places (whose
/// plans are valid continuous plans too), on random problems on the square and the L-shape with
/// mixed models; and whatever it returns re-checks.
#[test]
fn never_more_moves_than_a_grid_search() {
    const GRID: usize = 8;
    const MAX_MOVES: usize = 5;
    const PROBLEMS: usize = 40;
    let objects = [square(), crate::support::l_shape()];
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let (mut solved, mut compared) = (0, 0);
    while compared < PROBLEMS {
        let polygon = &objects[compared % objects.len()];
        let n = polygon.num_edges() as u64;
        let mu = [0.3, 0.5, 1.0][(next() % 3) as usize];
        let models: [ContactModel; 3] = std::array::from_fn(|_| {
            if next() % 4 == 0 {
                ContactModel::Frictionless
            } else {
                ContactModel::Frictional { mu }
            }
        });
        let start: [(usize, usize); 3] =
            std::array::from_fn(|_| ((next() % n) as usize, (next() % GRID as u64) as usize));
        let mut goal: [(usize, usize); 3] =
            std::array::from_fn(|_| ((next() % n) as usize, (next() % GRID as u64) as usize));
        for f in 0..3 {
            // Mostly the same edges: plans within reach of the move bound.
            if next() % 10 < 7 {
                goal[f].0 = start[f].0;
            }
        }
        let at = |k: usize| (k as f64 + 0.37) / GRID as f64;
        let place = |st: &[(usize, usize); 3]| -> [Contact; 3] {
            std::array::from_fn(|f| Contact {
                edge: st[f].0,
                s: at(st[f].1),
                model: models[f],
            })
        };
        let distinct =
            |st: &[(usize, usize); 3]| st[0] != st[1] && st[1] != st[2] && st[0] != st[2];
        if !(distinct(&start)
            && distinct(&goal)
            && holds(polygon, &place(&start), None)
            && holds(polygon, &place(&goal), None))
        {
            continue;
        }
        compared += 1;
        let start_c = place(&start);
        let goal_s: [Stop; 3] = std::array::from_fn(|f| Stop {
            edge: goal[f].0,
            s: at(goal[f].1),
        });
        let p = solve_with(polygon, start_c, goal_s, None, MAX_MOVES);
        let grid = grid_moves(polygon, models, start, goal, GRID, MAX_MOVES);
        if let Some(g) = grid {
            assert!(p.found(), "the grid finds {g} moves, the planner none: {start:?} -> {goal:?} on {} edges, {models:?}: {:?}", polygon.num_edges(), p.reason);
            assert!(p.moves.len() <= g, "grid {g} < planner {}", p.moves.len());
        }
        if p.found() {
            solved += 1;
            recheck(polygon, &start_c, &goal_s, None, &p);
        }
    }
    assert!(
        solved >= PROBLEMS / 4,
        "only {solved} of {PROBLEMS} problems had plans"
    );
}

/// Found by the fuzzer: on a hexagon with vertices perturbed in the 12th digit, the goal put
/// finger 3 where finger 1 is, and the plan ended with finger 3 placed 1e-12 beside it, which
/// the planner took for the goal. Two fingers at one place are now refused, and no stop but the
/// goal itself passes for the goal.
#[test]
fn a_plan_ends_exactly_at_its_goal() {
    let hex = Polygon::from_coords(&[
        [1.0, 0.0],
        [0.5000000000000001, 0.8660234507844386],
        [-0.4999999999999998, 0.8660254037822193],
        [-1.0, 1.2e-16],
        [-0.5000000000000004, -0.8660254037844384],
        [0.499_999_999_999_199_3, -0.866025403784439],
    ])
    .unwrap();
    let start = frictional([(5, 0.5), (2, 0.5), (4, 0.6)], 0.4);
    // Finger 3 to the middle of edge 5, a rounding away from where finger 1 is: the same place.
    let goal = stops([(5, 0.5), (2, 0.5), (5, 0.5000000000001)]);
    let problem = Problem {
        polygon: &hex,
        center: None,
        start,
        goal,
        demand: None,
        max_moves: 4,
        budget: Default::default(),
        reach: None,
    };
    let e = plan(&problem).unwrap_err();
    assert_eq!(
        e.to_string(),
        "goal: fingers 1 and 3 are at the same place (edge 5, s 0.5)"
    );
    let goal = stops([(5, 0.5), (2, 0.5), (4, 0.4)]);
    let p = solve_with(&hex, start, goal, None, 4);
    assert!(p.found());
    recheck(&hex, &start, &goal, None, &p);
}

/// Found by the fuzzer: finger 1 starts exactly on the boundary of its frictionless slide set
/// (the interval's end rounded to 0.24999999999999997, the start is 0.25), and the plan slid it
/// from a place where, frictionless, it does not hold. Ends that close to a set's boundary are
/// now confirmed by the hull test at the point itself.
#[test]
fn a_slide_never_starts_on_the_boundary_of_its_set() {
    let p = Polygon::from_coords(&[
        [0.0, 0.0],
        [2.0, 0.0],
        [6.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ])
    .unwrap();
    let start = [
        Contact::frictional(0, 0.25, 0.5),
        Contact::frictional(4, 0.5, 0.5),
        Contact::frictionless(2, 0.5),
    ];
    let mut c = start;
    c[0].model = ContactModel::Frictionless;
    assert!(
        !holds(&p, &c, None),
        "finger 1 frictionless does not hold at its start"
    );
    let goal = stops([(0, 0.75), (4, 0.5), (2, 0.5)]);
    let plan = solve_with(&p, start, goal, None, 4);
    if plan.found() {
        recheck(&p, &start, &goal, None, &plan);
        assert!(plan.moves[0].finger != 0 || plan.moves[0].kind != MoveKind::Slide);
    }
}

/// Plans that keep a wrench instead of closure, between random grasps on the hexagon that apply
/// it (half of them without closure), re-checked move by move with the same demand.
#[test]
fn random_plans_with_a_demand_recheck() {
    let hex = hexagon();
    let demand = Some(Demand {
        fx: 0.0,
        fy: 1.0,
        mz: 0.05,
    });
    let mut seed = 0x1234_5678_9abc_def1u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut tried, mut found, mut without_closure, mut attempts) = (0, 0, 0, 0);
    while tried < 30 && attempts < 100_000 {
        attempts += 1;
        let models: [ContactModel; 3] = std::array::from_fn(|_| {
            if next() < 0.4 {
                ContactModel::Frictionless
            } else {
                ContactModel::Frictional { mu: 0.3 }
            }
        });
        let edges = [(4, 5, 3), (4, 0, 2), (3, 5, 1), (4, 4, 1)][attempts % 4];
        let edges = [edges.0, edges.1, edges.2];
        let place = |e: usize, next: &mut dyn FnMut() -> f64| (e, 0.1 + 0.8 * next());
        let a: [(usize, f64); 3] = std::array::from_fn(|f| place(edges[f], &mut next));
        let b: [(usize, f64); 3] = std::array::from_fn(|f| place(edges[f], &mut next));
        let contacts = |p: &[(usize, f64); 3]| -> [Contact; 3] {
            std::array::from_fn(|f| Contact {
                edge: p[f].0,
                s: p[f].1,
                model: models[f],
            })
        };
        let (start, goal_c) = (contacts(&a), contacts(&b));
        if (a[0] == a[1] || b[0] == b[1])
            || !holds(&hex, &start, demand)
            || !holds(&hex, &goal_c, demand)
        {
            continue;
        }
        tried += 1;
        without_closure += usize::from(!holds(&hex, &start, None));
        let goal = stops(b);
        let p = solve_with(&hex, start, goal, demand, 6);
        if p.found() {
            found += 1;
            recheck(&hex, &start, &goal, demand, &p);
        }
    }
    assert!(
        found >= 10 && without_closure >= 5,
        "{found} found, {without_closure} without closure"
    );
}
