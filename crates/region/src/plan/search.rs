//! The search: A* over (moves, swept length) with the admissible count of moves still needed.

use super::planner::{key, state_key, Key, Planner};
use super::{Move, NoPlan, Plan, Problem, Stop, MAX_NODES};
use crate::sweep::Sweeper;
use crate::RegionError;
use polygrasp_closure::Grasp;
use polygrasp_geometry::check_parameter;
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

/// A node of the search: its priority is (moves + moves still needed, swept length), then the
/// deeper first.
pub(super) struct Open {
    pub(super) f: usize,
    pub(super) moves: usize,
    pub(super) swept: f64,
    pub(super) node: usize,
}

impl PartialEq for Open {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // Reversed: the heap pops the smallest.
        other
            .f
            .cmp(&self.f)
            .then(other.swept.total_cmp(&self.swept))
            .then(self.moves.cmp(&other.moves))
            .then(other.node.cmp(&self.node))
    }
}

pub(super) struct Node<const K: usize> {
    pub(super) state: [Stop; K],
    pub(super) parent: Option<usize>,
    pub(super) via: Vec<Move>,
    pub(super) moves: usize,
    pub(super) swept: f64,
}

/// Plans a regrasp (see the module's doc). Errors are bad input: a start contact or goal place
/// that is invalid, a frictional finger without a valid `mu`, or two fingers of the start or the
/// goal at one place.
pub fn plan<const K: usize>(problem: &Problem<K>) -> Result<Plan<K>, RegionError> {
    search(problem, true)
}

/// [`plan`], A* guided by the count of moves still needed when `informed`, else a uniform-cost
/// search (Dijkstra's, the guide taken as zero): the same optimum when the guide is admissible.
fn search<const K: usize>(problem: &Problem<K>, informed: bool) -> Result<Plan<K>, RegionError> {
    let polygon = problem.polygon;
    let center = problem.center.unwrap_or_else(|| polygon.centroid());
    // Validates the start contacts (edge, s, mu) with the messages every verb uses.
    Grasp::new(polygon, Some(center), &problem.start)?;
    for (f, g) in problem.goal.iter().enumerate() {
        polygon
            .edge(g.edge)
            .and_then(|_| check_parameter(g.s))
            .map_err(|source| RegionError::Goal { finger: f, source })?;
    }
    let start_places: [Stop; K] = std::array::from_fn(|f| Stop {
        edge: problem.start[f].edge,
        s: problem.start[f].s,
    });
    for (which, places) in [("start", &start_places), ("goal", &problem.goal)] {
        for a in 0..K {
            for b in a + 1..K {
                if key(&places[a]) == key(&places[b]) {
                    return Err(RegionError::SharedPlace {
                        which,
                        a: a + 1,
                        b: b + 1,
                        edge: places[a].edge,
                        s: places[a].s,
                    });
                }
            }
        }
    }
    if let Some(reach) = problem.reach {
        for (which, places) in [("start", &start_places), ("goal", &problem.goal)] {
            let p: Vec<(usize, f64)> = places.iter().map(|st| (st.edge, st.s)).collect();
            let r = reach.check(&p);
            if !r.reachable {
                return Err(RegionError::Unreachable {
                    which,
                    why: r.describe(reach),
                });
            }
        }
    }
    let mut planner = Planner {
        polygon,
        reach: problem.reach,
        center,
        models: std::array::from_fn(|f| problem.start[f].model),
        demand: problem.demand,
        goal: problem.goal,
        sweeper: Sweeper::new(),
        sets: HashMap::new(),
        contexts: HashMap::new(),
        holds: HashMap::new(),
        lifted: false,
        sweeps: 0,
    };
    let start: [Stop; K] = std::array::from_fn(|f| Stop {
        edge: problem.start[f].edge,
        s: problem.start[f].s,
    });
    let fail = |reason: NoPlan, expanded: usize| Plan {
        moves: Vec::new(),
        states: vec![start],
        swept: 0.0,
        reason: Some(reason),
        expanded,
    };
    let wrench = problem.demand.is_some();
    if !planner.verdict(&planner.contacts(&start)) {
        return Ok(fail(NoPlan::StartNotHeld { wrench }, 0));
    }
    if !planner.verdict(&planner.contacts(&problem.goal)) {
        return Ok(fail(NoPlan::GoalNotHeld { wrench }, 0));
    }
    let goal_key = state_key(&problem.goal);
    let mut nodes = vec![Node {
        state: start,
        parent: None,
        via: Vec::new(),
        moves: 0,
        swept: 0.0,
    }];
    let mut best: HashMap<[Key; K], (usize, f64)> = HashMap::new();
    best.insert(state_key(&start), (0, 0.0));
    let mut open = BinaryHeap::new();
    open.push(Open {
        f: if informed {
            planner.moves_needed(&start)
        } else {
            0
        },
        moves: 0,
        swept: 0.0,
        node: 0,
    });
    let mut closed: std::collections::HashSet<[Key; K]> = std::collections::HashSet::new();
    let mut expanded = 0;
    while let Some(Open { node, .. }) = open.pop() {
        let st = nodes[node].state;
        let k = state_key(&st);
        if !closed.insert(k) {
            continue;
        }
        if k == goal_key {
            return Ok(finish(&nodes, node, expanded));
        }
        expanded += 1;
        if expanded > problem.budget.expansions || crate::interrupt::stop_requested() {
            return Ok(fail(NoPlan::SearchLimit { expanded }, expanded));
        }
        let (moves, swept) = (nodes[node].moves, nodes[node].swept);
        let last = nodes[node].via.last().map(|m| m.finger);
        for (via, next) in planner.successors(&st, last) {
            let nk = state_key(&next);
            if closed.contains(&nk) {
                continue;
            }
            let m = moves + via.len();
            let f = m + if informed {
                planner.moves_needed(&next)
            } else {
                0
            };
            if f > problem.max_moves {
                continue;
            }
            let w = swept + via.iter().map(|v| v.swept).sum::<f64>();
            if let Some(&(bm, bw)) = best.get(&nk) {
                if (bm, bw) <= (m, w) {
                    continue;
                }
            }
            best.insert(nk, (m, w));
            nodes.push(Node {
                state: next,
                parent: Some(node),
                via,
                moves: m,
                swept: w,
            });
            open.push(Open {
                f,
                moves: m,
                swept: w,
                node: nodes.len() - 1,
            });
        }
        if planner.sweeps > problem.budget.sweeps || nodes.len() > MAX_NODES {
            let reason = NoPlan::WorkLimit {
                sweeps: planner.sweeps,
                nodes: nodes.len(),
                max_sweeps: problem.budget.sweeps,
                max_nodes: MAX_NODES,
                expanded,
            };
            return Ok(fail(reason, expanded));
        }
    }
    let reason = match (0..K).find(|&f| start[f].edge != problem.goal[f].edge) {
        Some(f) if !planner.lifted => NoPlan::NoLift {
            finger: f,
            from: start[f].edge,
            to: problem.goal[f].edge,
            holders: K - 1,
        },
        None if !planner.lifted => NoPlan::Disconnected { holders: K - 1 },
        _ => NoPlan::TooManyMoves {
            max_moves: problem.max_moves,
        },
    };
    Ok(fail(reason, expanded))
}

pub(super) fn finish<const K: usize>(nodes: &[Node<K>], last: usize, expanded: usize) -> Plan<K> {
    let mut chain = vec![last];
    let mut n = last;
    while let Some(p) = nodes[n].parent {
        chain.push(p);
        n = p;
    }
    chain.reverse();
    let mut moves = Vec::new();
    let mut states = vec![nodes[chain[0]].state];
    for &n in &chain[1..] {
        let mut st = states[states.len() - 1];
        for m in &nodes[n].via {
            st[m.finger] = m.to;
            moves.push(*m);
            states.push(st);
        }
    }
    Plan {
        swept: moves.iter().map(|m| m.swept).sum(),
        moves,
        states,
        reason: None,
        expanded,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::DEFAULT_MAX_MOVES;
    use polygrasp_closure::Contact;
    use polygrasp_geometry::Polygon;

    fn regular(n: usize) -> Polygon {
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                [t.cos(), t.sin()]
            })
            .collect();
        Polygon::from_coords(&pts).unwrap()
    }

    /// The guide is admissible where it matters: on plans of slides only, of a lift and a place,
    /// of two fingers changing edges (four moves) and of a detour (three), and with `max_moves`
    /// at the optimum (where an overestimate would prune the only plans), the A* plan has the
    /// uniform-cost search's optimum (moves, then swept length), and at every state of the search
    /// along it the guide is at most the moves that remain.
    #[test]
    fn the_guide_never_overestimates_and_the_plans_are_optimal() {
        let hex = regular(6);
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let stops = |p: [(usize, f64); 3]| p.map(|(edge, s)| Stop { edge, s });
        type Places = [(usize, f64); 3];
        // (The object, the start, the goal, mu, the optimal number of moves.)
        let cases: [(&Polygon, Places, Places, f64, usize); 4] = [
            (
                &hex,
                [(0, 0.5), (2, 0.5), (4, 0.5)],
                [(0, 0.2), (2, 0.8), (4, 0.3)],
                0.4,
                3,
            ),
            (
                &hex,
                [(0, 0.5), (3, 0.5), (1, 0.5)],
                [(0, 0.5), (3, 0.5), (5, 0.5)],
                0.4,
                2,
            ),
            (
                &hex,
                [(0, 0.5), (3, 0.5), (1, 0.5)],
                [(0, 0.5), (4, 0.5), (3, 0.3)],
                0.4,
                4,
            ),
            (
                &square,
                [(0, 0.4), (1, 0.5), (2, 0.5)],
                [(0, 0.6), (1, 0.5), (2, 0.5)],
                0.5,
                3,
            ),
        ];
        for (polygon, start, goal, mu, moves) in cases {
            for max_moves in [DEFAULT_MAX_MOVES, moves] {
                let problem = Problem {
                    polygon,
                    center: None,
                    start: start.map(|(e, s)| Contact::frictional(e, s, mu)),
                    goal: stops(goal),
                    demand: None,
                    max_moves,
                    budget: Default::default(),
                    reach: None,
                };
                let guided = search(&problem, true).unwrap();
                let uniform = search(&problem, false).unwrap();
                assert_eq!(guided.moves.len(), moves, "{start:?} -> {goal:?}");
                assert_eq!(uniform.moves.len(), moves, "{start:?} -> {goal:?}");
                assert!(
                    (guided.swept - uniform.swept).abs() <= 1e-12,
                    "{} vs {}",
                    guided.swept,
                    uniform.swept
                );
                // (A lift and its place are one step of the search: the state between them, the
                // lifted finger shown where it left, is no node of it.)
                let lifted =
                    |i: usize| i > 0 && guided.moves[i - 1].kind == crate::plan::MoveKind::Lift;
                for (i, st) in guided
                    .states
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| !lifted(i))
                {
                    let needed = super::super::planner::moves_needed(st, &problem.goal);
                    assert!(needed <= moves - i, "state {i}: {needed} > {}", moves - i);
                }
            }
        }
    }
}
