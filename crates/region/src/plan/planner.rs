//! The planner's state: the exact sets a finger's place decides, memoised, and the moves out
//! of a grasp (slides, lifts and places) built from them.

use super::{Move, MoveKind, Stop, EDGE_CHECK};
use crate::reach::Reach;
use crate::set;
use crate::sweep::Sweeper;
use crate::Interval;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::{ClosureError, Contact, ContactModel, Demand, Grasp};
use polygrasp_geometry::{Point, Polygon};
use std::collections::HashMap;
use std::rc::Rc;

/// A finger's place, quantised, for recognising a grasp met before: places less than `1e-10`
/// apart in `s` are one place (a start that close to its goal is at its goal).
pub(super) type Key = (usize, i64);

pub(super) fn key(p: &Stop) -> Key {
    (p.edge, (p.s * 1e10).round() as i64)
}

pub(super) fn state_key<const K: usize>(st: &[Stop; K]) -> [Key; K] {
    std::array::from_fn(|f| key(&st[f]))
}

/// A key that is no finger's place: the slots of fingers a set does not depend on.
pub(super) const ABSENT: Key = (usize::MAX, 0);

/// The sets a finger's place decides for the others (see [`Planner::context`]).
pub(super) type Context = Rc<Vec<Vec<Interval>>>;

/// Which exact set of finger `i`'s position to compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) enum Mode {
    /// All fingers, own models: the closure set.
    Static,
    /// All fingers, finger `j` frictionless: a slide set (of `i` itself when `j == i`).
    Sliding(usize),
    /// All fingers but `l` (lifted), own models: the hold of the others (with three fingers,
    /// the two-finger hold of `i` and the third).
    Without(usize),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(super) struct SetKey<const K: usize> {
    pub(super) finger: usize,
    pub(super) edge: usize,
    pub(super) mode: Mode,
    /// The places of the fingers the set depends on, [`ABSENT`] for the others.
    pub(super) others: [Key; K],
}

pub(super) struct Planner<'a, const K: usize> {
    pub(super) polygon: &'a Polygon,
    pub(super) reach: Option<&'a Reach>,
    pub(super) center: Point,
    pub(super) models: [ContactModel; K],
    pub(super) demand: Option<Demand>,
    pub(super) goal: [Stop; K],
    pub(super) sweeper: Sweeper,
    pub(super) sets: HashMap<SetKey<K>, Vec<Interval>>,
    pub(super) contexts: HashMap<(usize, usize, [Key; K]), Context>,
    pub(super) holds: HashMap<(usize, [Key; K]), bool>,
    pub(super) lifted: bool,
    /// Exact sweeps made (sets computed, not recalled).
    pub(super) sweeps: usize,
}

/// The fingers other than `i` of `k`, in order.
pub(super) fn others(i: usize, k: usize) -> Vec<usize> {
    (0..k).filter(|&f| f != i).collect()
}

/// The places of `fingers` a finger's cuts are taken with: every way of giving each one of its
/// places (`places[f]`: where it is, and its goal), the first finger's choice the outermost, for
/// up to two fingers (three-finger grasps); for more, where they are, each one alone at its goal,
/// and all at their goals (`fingers.len() + 2` ways instead of `2^fingers.len()`).
pub(super) fn combinations<const K: usize>(
    st: &[Stop; K],
    fingers: &[usize],
    places: &[Vec<Stop>; K],
) -> Vec<[Stop; K]> {
    if fingers.len() > 2 {
        let mut out = vec![*st];
        for &f in fingers {
            if let Some(&goal) = places[f].get(1) {
                let mut one = *st;
                one[f] = goal;
                out.push(one);
            }
        }
        let mut all = *st;
        for &f in fingers {
            all[f] = *places[f].last().expect("a finger has a place");
        }
        if !out.contains(&all) {
            out.push(all);
        }
        return out;
    }
    let mut out = vec![*st];
    for &f in fingers {
        out = out
            .iter()
            .flat_map(|c| {
                places[f].iter().map(move |p| {
                    let mut next = *c;
                    next[f] = *p;
                    next
                })
            })
            .collect();
    }
    out
}

impl<const K: usize> Planner<'_, K> {
    pub(super) fn grasp(&self, contacts: &[Contact]) -> Result<Grasp, ClosureError> {
        Ok(Grasp::new(self.polygon, Some(self.center), contacts)?.with_demand(self.demand))
    }

    pub(super) fn verdict(&self, contacts: &[Contact]) -> bool {
        self.grasp(contacts)
            .map(|g| hull::verdict(&g, HULL_TOL) == Verdict::Closure)
            .unwrap_or(false)
    }

    pub(super) fn contacts(&self, st: &[Stop; K]) -> [Contact; K] {
        std::array::from_fn(|f| Contact {
            edge: st[f].edge,
            s: st[f].s,
            model: self.models[f],
        })
    }

    /// The exact set of finger `i` on `edge` in `mode`, the others at `st`: open intervals
    /// (undecided pieces count as outside).
    pub(super) fn set(
        &mut self,
        i: usize,
        edge: usize,
        mode: Mode,
        st: &[Stop; K],
    ) -> Vec<Interval> {
        // The fingers present beside `i`, in order: all others, or all but a lifted one.
        let present: Vec<usize> = others(i, K)
            .into_iter()
            .filter(|&f| mode != Mode::Without(f))
            .collect();
        let mut others_key = [ABSENT; K];
        for (slot, &f) in others_key.iter_mut().zip(&present) {
            *slot = key(&st[f]);
        }
        let at = SetKey {
            finger: i,
            edge,
            mode,
            others: others_key,
        };
        if let Some(v) = self.sets.get(&at) {
            return v.clone();
        }
        let mut contacts: Vec<Contact> = Vec::with_capacity(K);
        let moving;
        match mode {
            Mode::Without(_) => {
                contacts.push(Contact {
                    edge,
                    s: 0.5,
                    model: self.models[i],
                });
                let all = self.contacts(st);
                contacts.extend(present.iter().map(|&f| all[f]));
                moving = 0;
            }
            Mode::Static | Mode::Sliding(_) => {
                contacts.extend(self.contacts(st));
                contacts[i].edge = edge;
                contacts[i].s = 0.5;
                if let Mode::Sliding(j) = mode {
                    contacts[j].model = ContactModel::Frictionless;
                }
                moving = i;
            }
        }
        self.sweeps += 1;
        let mut intervals = match self.grasp(&contacts) {
            Ok(mut g) => self.sweeper.closure_set(&mut g, moving).intervals,
            Err(_) => Vec::new(),
        };
        if let Some(reach) = self.reach {
            // Only where the finger can be: its disc clear of the object and of the fingers on
            // the object (all but a lifted one), its contact spaced from theirs. Exact intervals.
            intervals = set::intersect(&intervals, reach.allowed(edge));
            for &o in &present {
                intervals =
                    set::subtract(&intervals, &reach.excluded_by(edge, st[o].edge, st[o].s));
            }
        }
        self.sets.insert(at, intervals.clone());
        intervals
    }

    /// The sets finger `i`'s place on `edge` decides for the others, with them at `st` or at
    /// their goals (see the module's doc): the closure set (where the others may be placed), the
    /// slide sets of the others, and the holds of the fingers left when one other is lifted.
    pub(super) fn context(&mut self, i: usize, edge: usize, st: &[Stop; K]) -> Context {
        let mut at_key = state_key(st);
        at_key[i] = ABSENT;
        let at = (i, edge, at_key);
        if let Some(v) = self.contexts.get(&at) {
            return Rc::clone(v);
        }
        let others = others(i, K);
        let places: [Vec<Stop>; K] = std::array::from_fn(|f| {
            let mut p = vec![st[f]];
            if key(&self.goal[f]) != key(&st[f]) {
                p.push(self.goal[f]);
            }
            p
        });
        let mut out = Vec::new();
        for combo in combinations(st, &others, &places) {
            out.push(self.set(i, edge, Mode::Static, &combo));
            for &j in &others {
                out.push(self.set(i, edge, Mode::Sliding(j), &combo));
            }
        }
        for &lifted in &others {
            let present: Vec<usize> = others.iter().copied().filter(|&f| f != lifted).collect();
            for combo in combinations(st, &present, &places) {
                out.push(self.set(i, edge, Mode::Without(lifted), &combo));
            }
        }
        let out = Rc::new(out);
        self.contexts.insert(at, Rc::clone(&out));
        out
    }

    /// Whether the fingers other than `i` hold the object by themselves.
    pub(super) fn others_hold(&mut self, i: usize, st: &[Stop; K]) -> bool {
        let mut k = state_key(st);
        k[i] = ABSENT;
        let at = (i, k);
        if let Some(&v) = self.holds.get(&at) {
            return v;
        }
        let c = self.contacts(st);
        let rest: Vec<Contact> = others(i, K).into_iter().map(|f| c[f]).collect();
        let v = self.verdict(&rest);
        self.holds.insert(at, v);
        v
    }

    pub(super) fn edge_length(&self, edge: usize) -> f64 {
        let e = &self.polygon.edges()[edge];
        (e.b - e.a).norm()
    }

    /// Whether finger `i` at `s` on `edge` is firmly inside the exact interval `within`: beyond
    /// [`EDGE_CHECK`] of its ends, or else confirmed by the hull test at that very point
    /// (frictionless when `sliding`). An interval's ends are roots found in floating point, so a
    /// start or a goal exactly on the boundary of a set may round to either side of it (the
    /// fuzzer found a start at `s = 0.25` with the interval starting at `0.24999999999999997`).
    pub(super) fn firm(
        &self,
        i: usize,
        edge: usize,
        s: f64,
        within: Interval,
        st: &[Stop; K],
        sliding: bool,
    ) -> bool {
        if s - within.lo > EDGE_CHECK && within.hi - s > EDGE_CHECK {
            return true;
        }
        let mut c = self.contacts(st);
        c[i].edge = edge;
        c[i].s = s;
        if sliding {
            c[i].model = ContactModel::Frictionless;
        }
        self.verdict(&c)
    }

    /// The pieces of `within` free of the other fingers on `edge`: fingers never pass through or
    /// land on each other.
    pub(super) fn free(
        &self,
        i: usize,
        edge: usize,
        within: Interval,
        st: &[Stop; K],
    ) -> Vec<Interval> {
        let mut ends = vec![within.lo];
        let mut inside: Vec<f64> = others(i, K)
            .into_iter()
            .filter(|&j| st[j].edge == edge && within.contains(st[j].s))
            .map(|j| st[j].s)
            .collect();
        inside.sort_by(f64::total_cmp);
        ends.extend(inside);
        ends.push(within.hi);
        ends.windows(2)
            .filter(|w| w[1] > w[0])
            .map(|w| Interval { lo: w[0], hi: w[1] })
            .collect()
    }

    /// Every move (or lift and place) out of `st`, but of finger `last`: moving the finger that
    /// moved last again is never needed (two slides in a row are one slide, since the others
    /// and so the slide set are the same; a slide after a place could have been the place; a
    /// lift after a slide could have lifted from where the slide began).
    pub(super) fn successors(
        &mut self,
        st: &[Stop; K],
        last: Option<usize>,
    ) -> Vec<(Vec<Move>, [Stop; K])> {
        let mut out = Vec::new();
        for i in 0..K {
            if last == Some(i) {
                continue;
            }
            let here = st[i];
            let slide = self.set(i, here.edge, Mode::Sliding(i), st);
            // The interval holding the finger, firmly, cut short at the fingers beside it.
            let within = slide
                .iter()
                .find(|iv| iv.contains(here.s))
                .filter(|&&iv| self.firm(i, here.edge, here.s, iv, st, true))
                .and_then(|&iv| {
                    let pieces = self.free(i, here.edge, iv, st);
                    pieces.into_iter().find(|p| p.contains(here.s))
                });
            if let Some(within) = within {
                let length = self.edge_length(here.edge);
                for t in self.stops(i, here.edge, within, st, Some(here.s)) {
                    if key(&Stop {
                        edge: here.edge,
                        s: t,
                    }) == key(&here)
                        || !self.firm(i, here.edge, t, within, st, true)
                    {
                        continue;
                    }
                    let to = Stop {
                        edge: here.edge,
                        s: t,
                    };
                    let mut next = *st;
                    next[i] = to;
                    let m = Move {
                        kind: MoveKind::Slide,
                        finger: i,
                        from: here,
                        to,
                        swept: (t - here.s).abs() * length,
                        interval: Some(within),
                    };
                    out.push((vec![m], next));
                }
            }
            if !self.others_hold(i, st) {
                continue;
            }
            self.lifted = true;
            for edge in 0..self.polygon.num_edges() {
                let sets = self.set(i, edge, Mode::Static, st);
                let free: Vec<Interval> = sets
                    .iter()
                    .flat_map(|&iv| self.free(i, edge, iv, st))
                    .collect();
                for within in free {
                    for t in self.stops(i, edge, within, st, None) {
                        let to = Stop { edge, s: t };
                        if key(&to) == key(&here) || !self.firm(i, edge, t, within, st, false) {
                            continue;
                        }
                        let mut next = *st;
                        next[i] = to;
                        let lift = Move {
                            kind: MoveKind::Lift,
                            finger: i,
                            from: here,
                            to: here,
                            swept: 0.0,
                            interval: None,
                        };
                        let place = Move {
                            kind: MoveKind::Place,
                            finger: i,
                            from: here,
                            to,
                            swept: 0.0,
                            interval: Some(within),
                        };
                        out.push((vec![lift, place], next));
                    }
                }
            }
        }
        out
    }

    /// The admissible count of moves still needed: [`moves_needed`] to the goal.
    pub(super) fn moves_needed(&self, st: &[Stop; K]) -> usize {
        moves_needed(st, &self.goal)
    }
}

/// The admissible count of moves from `st` to `goal`: none for a finger at its goal, one (a
/// slide) for a finger on its goal's edge, two (a lift and a place) for a finger that must change
/// edges; each move moves one finger, so no plan has fewer.
pub(super) fn moves_needed<const K: usize>(st: &[Stop; K], goal: &[Stop; K]) -> usize {
    (0..K)
        .map(|f| {
            if key(&st[f]) == key(&goal[f]) {
                0
            } else if st[f].edge == goal[f].edge {
                1
            } else {
                2
            }
        })
        .sum()
}
