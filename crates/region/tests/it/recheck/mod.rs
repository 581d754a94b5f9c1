//! Plans re-checked move by move, independently of the planner, with the hull test: shared by
//! the plan tests of three fingers and of more (gaiting).

use polygrasp_closure::geometry::Polygon;
use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Demand, Grasp, Verdict};
use polygrasp_region::plan::{MoveKind, Plan, Stop};

/// Points per unit of edge parameter at which a slide is re-checked.
pub const DENSITY: f64 = 4000.0;

pub fn holds(polygon: &Polygon, contacts: &[Contact], demand: Option<Demand>) -> bool {
    let g = Grasp::new(polygon, None, contacts)
        .unwrap()
        .with_demand(demand);
    verdict(&g, HULL_TOL) == Verdict::Closure
}

/// Re-checks a plan move by move, independently of the planner: the places chain from the start
/// to the goal; a slide stays on its edge, never passes another finger, and holds (the sliding
/// finger frictionless) at both ends and at `DENSITY` points per unit of `s` between them; a
/// lift leaves `K - 1` fingers that hold by themselves and is followed by the place of the same
/// finger; a place restores a `K`-finger hold off the other fingers. Returns the swept length
/// recomputed.
pub fn recheck<const K: usize>(
    polygon: &Polygon,
    start: &[Contact; K],
    goal: &[Stop; K],
    demand: Option<Demand>,
    p: &Plan<K>,
) -> f64 {
    assert!(p.found(), "no plan: {:?}", p.reason);
    let models: [ContactModel; K] = start.map(|c| c.model);
    let contacts = |st: &[Stop; K]| -> Vec<Contact> {
        (0..K)
            .map(|f| Contact {
                edge: st[f].edge,
                s: st[f].s,
                model: models[f],
            })
            .collect()
    };
    let mut st: [Stop; K] = start.map(|c| Stop {
        edge: c.edge,
        s: c.s,
    });
    assert!(holds(polygon, &contacts(&st), demand));
    assert_eq!(p.states.len(), p.moves.len() + 1);
    let mut swept = 0.0;
    for (n, m) in p.moves.iter().enumerate() {
        assert_eq!(m.from, st[m.finger], "move {n} starts where the finger is");
        match m.kind {
            MoveKind::Slide => {
                assert_eq!(m.from.edge, m.to.edge);
                let e = &polygon.edges()[m.from.edge];
                let (lo, hi) = (m.from.s.min(m.to.s), m.from.s.max(m.to.s));
                for (f, other) in st.iter().enumerate() {
                    if f != m.finger && other.edge == m.from.edge {
                        assert!(
                            !(lo..=hi).contains(&other.s),
                            "move {n} passes finger {}",
                            f + 1
                        );
                    }
                }
                let samples = ((hi - lo) * DENSITY).ceil() as usize + 1;
                for k in 0..=samples {
                    let s = lo + (hi - lo) * k as f64 / samples as f64;
                    let mut c = contacts(&st);
                    c[m.finger].s = s;
                    c[m.finger].model = ContactModel::Frictionless;
                    assert!(holds(polygon, &c, demand), "move {n}: no hold at s = {s}");
                }
                let length = (e.b - e.a).norm() * (hi - lo);
                assert!((m.swept - length).abs() < 1e-12);
                swept += length;
            }
            MoveKind::Lift => {
                assert_eq!(m.to, m.from);
                let next = p.moves.get(n + 1).expect("a lift is followed by a place");
                assert_eq!((next.kind, next.finger), (MoveKind::Place, m.finger));
                let c = contacts(&st);
                let rest: Vec<Contact> = (0..K).filter(|&f| f != m.finger).map(|f| c[f]).collect();
                assert!(
                    holds(polygon, &rest, demand),
                    "move {n}: the other {} do not hold",
                    K - 1
                );
                assert_eq!(m.swept, 0.0);
            }
            MoveKind::Place => {
                assert_eq!(p.moves[n - 1].kind, MoveKind::Lift);
                let mut next = st;
                next[m.finger] = m.to;
                assert!(
                    holds(polygon, &contacts(&next), demand),
                    "move {n}: the place does not hold"
                );
                for (f, other) in st.iter().enumerate() {
                    assert!(
                        f == m.finger || other != &m.to,
                        "move {n} lands on finger {}",
                        f + 1
                    );
                }
            }
        }
        st[m.finger] = m.to;
        assert_eq!(p.states[n + 1], st);
    }
    assert_eq!(&st, goal);
    assert!((p.swept - swept).abs() < 1e-12);
    swept
}
