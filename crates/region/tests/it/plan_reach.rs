//! Plans with fingers that have a size: every instant of every plan re-checked, independently of
//! the planner's sets, for closure (hull test) and for reach (each disc clear of the object and
//! of the fingers on the object, contacts spaced), densely along each slide.

use crate::support::regular;

use polygrasp_closure::geometry::Polygon;
use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::{Contact, Grasp, Verdict};
use polygrasp_region::plan::{plan, MoveKind, Plan, Problem, Stop, DEFAULT_MAX_MOVES};
use polygrasp_region::reach::Reach;
use polygrasp_region::RegionError;

fn solve(
    polygon: &Polygon,
    start: [Contact; 3],
    goal: [Stop; 3],
    reach: Option<&Reach>,
) -> Result<Plan, RegionError> {
    plan(&Problem {
        polygon,
        center: None,
        start,
        goal,
        demand: None,
        max_moves: DEFAULT_MAX_MOVES,
        budget: Default::default(),
        reach,
    })
}

/// Re-checks every instant: at each state and at 2000 points per unit `s` along each slide, the
/// fingers on the object hold (three, or two after a lift) and are reachable.
fn recheck(polygon: &Polygon, start: &[Contact; 3], p: &Plan, reach: &Reach) -> usize {
    let models = start.map(|c| c.model);
    let mut at: [Option<Stop>; 3] = start.map(|c| {
        Some(Stop {
            edge: c.edge,
            s: c.s,
        })
    });
    let mut checked = 0;
    let mut judge = |at: &[Option<Stop>; 3], sliding: Option<usize>| {
        let on: Vec<usize> = (0..3).filter(|&f| at[f].is_some()).collect();
        let contacts: Vec<Contact> = on
            .iter()
            .map(|&f| {
                let st = at[f].unwrap();
                let model = if Some(f) == sliding {
                    polygrasp_closure::ContactModel::Frictionless
                } else {
                    models[f]
                };
                Contact {
                    edge: st.edge,
                    s: st.s,
                    model,
                }
            })
            .collect();
        let g = Grasp::new(polygon, None, &contacts).unwrap();
        assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure, "{contacts:?}");
        let places: Vec<(usize, f64)> = contacts.iter().map(|c| (c.edge, c.s)).collect();
        assert!(
            reach.check(&places).reachable,
            "{places:?}: {}",
            reach.check(&places).describe(reach)
        );
        checked += 1;
    };
    for m in &p.moves {
        match m.kind {
            MoveKind::Slide => {
                let n = ((m.to.s - m.from.s).abs() * 2000.0).ceil() as usize + 1;
                for i in 0..=n {
                    let s = m.from.s + (m.to.s - m.from.s) * i as f64 / n as f64;
                    at[m.finger] = Some(Stop {
                        edge: m.from.edge,
                        s,
                    });
                    judge(&at, Some(m.finger));
                }
            }
            MoveKind::Lift => {
                at[m.finger] = None;
                judge(&at, None);
            }
            MoveKind::Place => {
                at[m.finger] = Some(m.to);
                judge(&at, None);
            }
        }
    }
    checked
}

#[test]
fn discs_make_a_hexagon_regrasp_longer_and_every_instant_stays_reachable() {
    let hex = regular(6);
    let start = [(0, 0.5), (3, 0.5), (1, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.4));
    let goal = [(0, 0.5), (4, 0.5), (3, 0.3)].map(|(edge, s)| Stop { edge, s });
    let points = solve(&hex, start, goal, None).unwrap();
    assert_eq!(points.moves.len(), 4);
    // Discs of radius 0.2: finger 3 cannot be placed at s 0.3 of edge 3 while finger 2 is at
    // 0.5 there (centres 0.2 apart, less than 0.4), so the plan must make room first.
    let reach = Reach::new(&hex, 0.2, 0.0).unwrap();
    let discs = solve(&hex, start, goal, Some(&reach)).unwrap();
    assert!(discs.found(), "{:?}", discs.reason);
    assert!(discs.moves.len() > 4, "{:?}", discs.moves);
    assert!(recheck(&hex, &start, &discs, &reach) > 500);
    // A spacing instead: the same, contacts 0.45 apart.
    let spaced = Reach::new(&hex, 0.0, 0.45).unwrap();
    let p = solve(&hex, start, goal, Some(&spaced)).unwrap();
    assert!(p.found() && p.moves.len() > 4);
    recheck(&hex, &start, &p, &spaced);
}

#[test]
fn an_unreachable_start_or_goal_is_refused_with_the_reason() {
    let l = crate::support::l_shape();
    let start = [(0, 0.5), (2, 0.5), (4, 0.5)].map(|(e, s)| Contact::frictional(e, s, 0.5));
    // Edge 2 runs (2,1) -> (1,1): s 0.95 is 0.05 from the reflex corner, out of a 0.3 disc's reach.
    let goal = [(0, 0.5), (2, 0.95), (4, 0.5)].map(|(edge, s)| Stop { edge, s });
    let reach = Reach::new(&l, 0.3, 0.0).unwrap();
    let e = solve(&l, start, goal, Some(&reach)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "goal: not reachable: the disc of finger 2 overlaps the object"
    );
}
