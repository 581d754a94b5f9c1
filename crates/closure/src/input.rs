//! The closure verdict of a grasp decided exactly on its input as written (DESIGN §7): the
//! full path of [`hull::verdict`](crate::hull::verdict), where its fast path cannot sign every
//! determinant.
//!
//! # The semantics
//!
//! A grasp is its polygon's vertices, each contact's edge, `s` and `mu`, and the demand, all
//! floats. Its primitive wrenches are exact rational functions of them (`exact.rs`), and
//! closure is that they positively span `R^3` (DESIGN §3): for every pair `(j, k)` of wrenches
//! with `w_j x w_k != 0`, the determinants `det(w_j, w_k, w_l)` take both strict signs, and some
//! determinant is nonzero (rank 3).
//!
//! Each determinant is first evaluated in floating point on unit wrenches in the grasp's local
//! frame, with a rigorous bound on what the rounding of the wrenches and of the evaluation can
//! have changed (`sign_band`); beyond it the float sign is the exact sign. Within it the
//! determinant is evaluated exactly. So the verdict is the exact one, `closure` or no closure,
//! whatever the input.
//!
//! # The boundary
//!
//! No closure is `boundary` when the input lies exactly on the boundary of the closure set: an
//! arbitrarily small move gives closure. Closure is open (a positive span survives a small
//! change of its wrenches), so a grasp with closure is never on it, and a grasp whose every
//! determinant is nonzero keeps its signs, hence its verdict, nearby: only a grasp with a zero
//! determinant can be on the boundary, and only if every pair of wrenches that proves no closure
//! (one-signed determinants) rests on a zero. Those are tried under infinitesimal moves
//! ([`BoundaryMove`]): the contacts along their edges, each `-1`, `0` or `+1`, and every
//! frictional `mu` upward (closure is monotone in `mu`, so a fall never helps), each decided
//! exactly by the sign of the first nonzero coefficient of the determinant's polynomial in the
//! infinitesimal. The moves tried are every combination for up to three contacts, single-contact
//! moves and every corner for up to eight, single-contact moves beyond: a `boundary` verdict is
//! always exactly true, with the move that shows it; a boundary point that only a move outside
//! that set reaches is reported `no-closure`, which is also exactly true.

#[cfg(test)]
use crate::exact::Exact;
use crate::expansion::{Expanded, Expansions};
use crate::hull::Verdict;
use crate::Grasp;
use std::fmt;

/// The band within which the float determinant of three unit wrenches of `grasp` in its local
/// frame (`scale` its size) may differ in sign from the exact one.
///
/// Each float contact point is within `E = 4 eps (|p|_1 + |u|_1)` of `a + s u` (`u = b - a`:
/// one rounded difference, product and sum), its unit normal and tangent within `5 eps` of the
/// exact ones, so each float wrench (torque divided by `scale`, then normalised) is within
/// `E / scale + 30 eps` of the exact wrench's direction. Three such perturbations of unit vectors
/// change their determinant by at most `3.1` times that, and its evaluation by `16 eps` more.
/// The band below is that bound with a margin (the demand's wrench, whose moment is moved to the
/// frame's origin, adds its own rounding: [`Grasp::demand_drift`]).
pub(crate) fn sign_band(grasp: &Grasp, origin: &polygrasp_geometry::Point, scale: f64) -> f64 {
    4.0 * (grasp.contact_drift() / scale).max(grasp.demand_drift(origin, scale)) + 1e-13
}

/// `C(n, 2)`, `C(n, 3)`.
fn c2(n: usize) -> usize {
    n * n.saturating_sub(1) / 2
}

fn c3(n: usize) -> usize {
    n * n.saturating_sub(1) * n.saturating_sub(2) / 6
}

/// The exact sign of every determinant of sorted triples `a < b < c` of `m` wrenches, at index
/// `C(c, 3) + C(b, 2) + a`.
#[derive(Debug, Clone)]
struct Signs {
    m: usize,
    sign: Vec<i8>,
}

impl Signs {
    fn index(a: usize, b: usize, c: usize) -> usize {
        c3(c) + c2(b) + a
    }

    /// The sign of `det(w_j, w_k, w_l)` for distinct indices in any order.
    fn get(&self, j: usize, k: usize, l: usize) -> i8 {
        let mut v = [j, k, l];
        let mut flip = false;
        // Three elements: at most three swaps sort them; each swap flips the sign.
        for (x, y) in [(0, 1), (1, 2), (0, 1)] {
            if v[x] > v[y] {
                v.swap(x, y);
                flip = !flip;
            }
        }
        let s = self.sign[Signs::index(v[0], v[1], v[2])];
        if flip {
            -s
        } else {
            s
        }
    }

    /// Whether the wrenches positively span `R^3`: rank 3, and every pair sees both strict signs
    /// or only zeros.
    fn spans(&self) -> bool {
        if self.m < 4 || self.sign.iter().all(|&s| s == 0) {
            return false;
        }
        if self.m <= crate::signs::FIRM_MAX {
            return self.spans_by_masks();
        }
        (0..self.m).all(|j| {
            (j + 1..self.m).all(|k| {
                let (pos, neg) = self.pair(j, k);
                pos == neg
            })
        })
    }

    /// [`Signs::spans`] for up to [`crate::signs::FIRM_MAX`] wrenches, on bit masks (the sorted
    /// triples' index is the one [`crate::signs::PAIR_MASKS`] uses), rank 3 given.
    fn spans_by_masks(&self) -> bool {
        let (mut pos, mut neg) = (0u64, 0u64);
        for (t, &s) in self.sign.iter().enumerate() {
            pos |= u64::from(s > 0) << t;
            neg |= u64::from(s < 0) << t;
        }
        let all = (1u64 << self.sign.len()) - 1;
        (0..self.m).all(|j| {
            (j + 1..self.m).all(|k| {
                let (same, flip) = crate::signs::PAIR_MASKS[j * crate::signs::FIRM_MAX + k];
                let held = (same | flip) & all;
                let p = ((pos & same) | (neg & flip)) & held;
                let n = ((neg & same) | (pos & flip)) & held;
                (p != 0) == (n != 0)
            })
        })
    }

    /// Whether the pair `(j, k)` has a positive and a negative determinant.
    fn pair(&self, j: usize, k: usize) -> (bool, bool) {
        let (mut pos, mut neg) = (false, false);
        for l in (0..self.m).filter(|&l| l != j && l != k) {
            match self.get(j, k, l) {
                1 => pos = true,
                -1 => neg = true,
                _ => {}
            }
        }
        (pos, neg)
    }

    /// Whether some pair of distinct wrenches has its determinants with every other wrench
    /// nonzero and of one sign, but for repeats of the pair's own (`first`, from
    /// [`Grasp::repeated_wrenches`]: equal columns, exactly zero): a facet that every small move
    /// keeps, so no small move gives closure.
    ///
    /// Let `c = w_j x w_k`. The others are `c . w >= d > 0`; the repeats of `w_j` and `w_k` are
    /// on the plane and, moved by `O(e)`, within `O(e)` of `w_j` or `w_k`. Closure after the
    /// move would give `-c` as a positive combination: its dot with `c` bounds the weight on the
    /// others by `O(e)` times the weight `L` on the near ones; a functional `g` on the plane with
    /// `g(w_j) = g(w_k) = 1` (the two are independent) then reads `(1 - O(e)) L` on the near ones
    /// and `O(e) L` on the others in the combination's projection on the plane, which is 0: so
    /// `L = 0`, and `-|c|^2 = c . (sum)` is at least 0, a contradiction.
    fn strict_facet(&self, first: &[usize]) -> bool {
        (0..self.m).any(|j| {
            (j + 1..self.m).any(|k| {
                if first[j] == first[k] {
                    return false;
                }
                let own = |l: usize| first[l] == first[j] || first[l] == first[k];
                let mut signs = (0..self.m)
                    .filter(|&l| l != j && l != k && !own(l))
                    .map(|l| self.get(j, k, l));
                let Some(sign) = signs.next() else {
                    return false;
                };
                sign != 0 && signs.all(|s| s == sign)
            })
        })
    }
}

/// A move that shows a grasp to be on the boundary of closure: an arbitrarily small move of the
/// contacts along their edges, or an arbitrarily small rise of the friction coefficients, or
/// both, gives closure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BoundaryMove {
    /// Per contact (finger order): -1 towards `s = 0`, 0 staying, 1 towards `s = 1`.
    pub ds: Vec<i8>,
    /// Whether every frictional contact's `mu` rises.
    pub mu_rises: bool,
}

impl fmt::Display for BoundaryMove {
    /// "a larger mu gives closure", "moving finger 2 towards s = 1 gives closure", ...
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let moves: Vec<String> = self
            .ds
            .iter()
            .enumerate()
            .filter(|(_, &d)| d != 0)
            .map(|(i, &d)| format!("finger {} towards s = {}", i + 1, u8::from(d > 0)))
            .collect();
        match (moves.is_empty(), self.mu_rises) {
            (true, _) => write!(f, "an arbitrarily small rise of mu gives closure"),
            (false, false) => write!(
                f,
                "an arbitrarily small move of {} gives closure",
                moves.join(" and ")
            ),
            (false, true) => write!(
                f,
                "an arbitrarily small move of {} with a rise of mu gives closure",
                moves.join(" and ")
            ),
        }
    }
}

/// The moves [`boundary_move`] tries, most telling first: `mu` alone, one contact, then
/// combinations (see the module's doc).
fn moves(k: usize, frictional: bool) -> Vec<BoundaryMove> {
    let mus: &[bool] = if frictional { &[false, true] } else { &[false] };
    let mut out = Vec::new();
    if frictional {
        out.push(BoundaryMove {
            ds: vec![0; k],
            mu_rises: true,
        });
    }
    let push = |ds: Vec<i8>, out: &mut Vec<BoundaryMove>| {
        for &mu_rises in mus {
            out.push(BoundaryMove {
                ds: ds.clone(),
                mu_rises,
            });
        }
    };
    for i in 0..k {
        for d in [-1, 1] {
            let mut ds = vec![0; k];
            ds[i] = d;
            push(ds, &mut out);
        }
    }
    if k <= 3 {
        // Every combination of -1, 0, 1 that moves two contacts or more (one is a single move,
        // already in; none is `mu` alone, already in).
        for code in 0..3usize.pow(k as u32) {
            let ds: Vec<i8> = (0..k)
                .map(|i| (code / 3usize.pow(i as u32) % 3) as i8 - 1)
                .collect();
            if ds.iter().filter(|&&d| d != 0).count() >= 2 {
                push(ds, &mut out);
            }
        }
    } else if k <= 8 {
        for corner in 0..1usize << k {
            let ds = (0..k)
                .map(|i| if corner >> i & 1 == 1 { 1 } else { -1 })
                .collect();
            push(ds, &mut out);
        }
    }
    out
}

/// The exact analysis of a grasp: every determinant's exact sign (floats beyond the band,
/// double-double within it, big integers where that cannot tell; zero without a look where two
/// of its wrenches are one, as of two fingers at one point).
struct Analysis<'a> {
    signs: Signs,
    /// Per wrench, the first that is the same exact wrench ([`Grasp::repeated_wrenches`]).
    first: Vec<usize>,
    /// The exact wrenches in the moves' variables, once a determinant or a move needs them.
    expansions: std::cell::OnceCell<Expansions<'a>>,
}

impl<'a> Analysis<'a> {
    fn of(grasp: &'a Grasp) -> Option<Analysis<'a>> {
        let (origin, scale) = grasp.local_frame();
        let unit = grasp.unit_wrenches_about(&origin, scale);
        let unit = unit.as_slice();
        let m = unit.len();
        let band = sign_band(grasp, &origin, scale);
        let first = grasp.repeated_wrenches();
        // The exact wrenches only if a determinant needs them (most full-path verdicts sign every
        // one in floats or double-double).
        let expansions = std::cell::OnceCell::new();
        let mut sign = vec![0i8; c3(m)];
        for c in 2..m {
            for b in 1..c {
                for a in 0..b {
                    if first[a] == first[b] || first[b] == first[c] || first[a] == first[c] {
                        // Two equal columns (left at 0).
                        continue;
                    }
                    let d = unit[a].cross(&unit[b]).dot(&unit[c]);
                    sign[Signs::index(a, b, c)] = if d.is_finite() && d.abs() > band {
                        if d > 0.0 {
                            1
                        } else {
                            -1
                        }
                    } else if let Some(sign) = crate::exact::det_sign_dd(grasp, a, b, c) {
                        sign
                    } else {
                        expansions
                            .get_or_init(|| Expansions::of(grasp))
                            .sign(a, b, c)?
                    };
                }
            }
        }
        Some(Analysis {
            signs: Signs { m, sign },
            first,
            expansions,
        })
    }

    /// A move that gives closure, if the grasp (without closure) is on the boundary.
    fn boundary_move(&self, grasp: &'a Grasp) -> Option<BoundaryMove> {
        let zeros: Vec<usize> = (0..self.signs.sign.len())
            .filter(|&t| self.signs.sign[t] == 0)
            .collect();
        if zeros.is_empty() || self.signs.strict_facet(&self.first) {
            return None;
        }
        let triples = triples_of(self.signs.m);
        let frictional = grasp.contacts().iter().any(|c| c.model.is_frictional());
        // Each wrench's contact (the demand's moves with none).
        let mut owner: Vec<Option<usize>> = grasp.wrench_owners().map(|(i, _)| Some(i)).collect();
        owner.resize(self.signs.m, None);
        // Each zero determinant expanded once in the moves' variables, when a move first asks.
        let expansions = self.expansions.get_or_init(|| Expansions::of(grasp));
        let mut expanded: Vec<Option<Expanded>> = vec![None; zeros.len()];
        for mv in moves(grasp.contacts().len(), frictional) {
            let ds = |w: usize| owner[w].map_or(0, |i| mv.ds[i]);
            // Two equal wrenches stay equal when their fingers move alike (every `mu` rises
            // alike): the determinant stays exactly zero.
            let still = |a: usize, b: usize| self.first[a] == self.first[b] && ds(a) == ds(b);
            let mut signs = self.signs.clone();
            for (z, &t) in zeros.iter().enumerate() {
                let (a, b, c) = triples[t];
                signs.sign[t] = if still(a, b) || still(b, c) || still(a, c) {
                    0
                } else {
                    let det = match &mut expanded[z] {
                        Some(det) => det,
                        slot => slot.insert(expansions.det(a, b, c)?),
                    };
                    det.sign_under(&mv.ds, mv.mu_rises)
                };
            }
            if signs.spans() {
                return Some(mv);
            }
        }
        None
    }
}

/// The sorted triples of `0..m`, by their index.
fn triples_of(m: usize) -> Vec<(usize, usize, usize)> {
    let mut out = vec![(0, 0, 0); c3(m)];
    for c in 2..m {
        for b in 1..c {
            for a in 0..b {
                out[Signs::index(a, b, c)] = (a, b, c);
            }
        }
    }
    out
}

/// The exact verdict of `grasp` on its input (see the module's doc): `Closure`, `Boundary` with
/// the move that shows it, or `NoClosure`. A grasp with a non-finite number (a demand of
/// infinite size) has no closure.
pub fn exact_verdict(grasp: &Grasp) -> (Verdict, Option<BoundaryMove>) {
    if grasp.demand().is_none() && grasp.on_one_edge() {
        // Every contact force has the component 1 along the edge's inward normal `n`, whatever
        // the move along the edge or the rise of `mu`: none balances a force along `-n`.
        return (Verdict::NoClosure, None);
    }
    let Some(analysis) = Analysis::of(grasp) else {
        return (Verdict::NoClosure, None);
    };
    if analysis.signs.spans() {
        return (Verdict::Closure, None);
    }
    match analysis.boundary_move(grasp) {
        Some(mv) => (Verdict::Boundary, Some(mv)),
        None => (Verdict::NoClosure, None),
    }
}

/// Whether `grasp` has closure, exactly: [`exact_verdict`] without the search for a boundary
/// move.
pub fn exact_closure(grasp: &Grasp) -> bool {
    Analysis::of(grasp).is_some_and(|a| a.signs.spans())
}

/// The move that shows `grasp` to be on the boundary of closure, when its verdict is
/// `boundary`; `None` otherwise.
///
/// ```
/// use polygrasp_closure::input::boundary_move;
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
///
/// // Two fingers on opposite sides of the unit square, their line at tangent exactly 0.5 to the
/// // normals, with mu = 0.5: on the boundary, and a larger mu gives closure.
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.25, 0.5), Contact::frictional(2, 0.25, 0.5)]).unwrap();
/// let mv = boundary_move(&g).unwrap();
/// assert!(mv.mu_rises);
/// assert_eq!(mv.to_string(), "an arbitrarily small rise of mu gives closure");
/// ```
pub fn boundary_move(grasp: &Grasp) -> Option<BoundaryMove> {
    exact_verdict(grasp).1
}

/// The verdict by the definition alone (the module's doc), for a test to check against:
/// every determinant in big integers (no float, no double-double, no zero without a look),
/// no closure `boundary` where some move of [`moves`] spans, every determinant signed
/// again under it (no facet that rules the moves out, no shortcut for one edge).
#[cfg(test)]
pub(crate) fn by_definition(grasp: &Grasp) -> Verdict {
    definition(grasp).0
}

/// [`by_definition`] with the first move of [`moves`] that spans, where one does: the move
/// [`exact_verdict`] must report.
#[cfg(test)]
pub(crate) fn definition(grasp: &Grasp) -> (Verdict, Option<BoundaryMove>) {
    let m = grasp
        .contacts()
        .iter()
        .map(|c| c.model.num_primitives())
        .sum::<usize>()
        + usize::from(grasp.demand().is_some());
    let triples = triples_of(m);
    let signs = |exact: &Exact| Signs {
        m,
        sign: triples
            .iter()
            .map(|&(a, b, c)| exact.det_sign(a, b, c).unwrap())
            .collect(),
    };
    if signs(&Exact::of(grasp, &[], 0)).spans() {
        return (Verdict::Closure, None);
    }
    let frictional = grasp.contacts().iter().any(|c| c.model.is_frictional());
    for mv in moves(grasp.contacts().len(), frictional) {
        if signs(&Exact::of(grasp, &mv.ds, i8::from(mv.mu_rises))).spans() {
            return (Verdict::Boundary, Some(mv));
        }
    }
    (Verdict::NoClosure, None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Contact;

    #[test]
    fn signs_read_every_order_with_the_permutation_sign() {
        let m = 5;
        let mut sign = vec![0i8; c3(m)];
        for (t, s) in sign.iter_mut().enumerate() {
            *s = if t % 2 == 0 { 1 } else { -1 };
        }
        let signs = Signs { m, sign };
        for (a, b, c) in triples_of(m) {
            let s = signs.get(a, b, c);
            assert_eq!(signs.get(b, a, c), -s);
            assert_eq!(signs.get(a, c, b), -s);
            assert_eq!(signs.get(c, a, b), s);
            assert_eq!(signs.get(b, c, a), s);
            assert_eq!(signs.get(c, b, a), -s);
        }
    }

    #[test]
    fn the_masks_decide_as_the_pairs_do() {
        let mut x = 0x9e3779b97f4a7c15u64;
        for case in 0..20_000 {
            let m = 4 + case % 5;
            let sign: Vec<i8> = (0..c3(m))
                .map(|_| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    (x % 3) as i8 - 1
                })
                .collect();
            let signs = Signs { m, sign };
            let pairs = (0..m).all(|j| {
                (j + 1..m).all(|k| {
                    let (pos, neg) = signs.pair(j, k);
                    pos == neg
                })
            });
            assert_eq!(signs.spans_by_masks(), pairs, "{signs:?}");
        }
    }

    /// The moves tried, in their order, are the single moves and then every combination (every
    /// corner beyond three contacts), each with and without the rise of `mu`, without a repeat:
    /// the list as built with a look for repeats.
    #[test]
    fn the_moves_are_each_tried_once_in_their_order() {
        for k in 1..=9 {
            for frictional in [false, true] {
                let mus: &[bool] = if frictional { &[false, true] } else { &[false] };
                let mut want: Vec<BoundaryMove> = Vec::new();
                if frictional {
                    want.push(BoundaryMove {
                        ds: vec![0; k],
                        mu_rises: true,
                    });
                }
                let push = |ds: Vec<i8>, want: &mut Vec<BoundaryMove>| {
                    for &mu_rises in mus {
                        let m = BoundaryMove {
                            ds: ds.clone(),
                            mu_rises,
                        };
                        if m.ds.iter().any(|&d| d != 0) && !want.contains(&m) {
                            want.push(m);
                        }
                    }
                };
                for i in 0..k {
                    for d in [-1, 1] {
                        let mut ds = vec![0; k];
                        ds[i] = d;
                        push(ds, &mut want);
                    }
                }
                if k <= 3 {
                    for code in 0..3usize.pow(k as u32) {
                        let ds = (0..k).map(|i| (code / 3usize.pow(i as u32) % 3) as i8 - 1);
                        push(ds.collect(), &mut want);
                    }
                } else if k <= 8 {
                    for corner in 0..1usize << k {
                        let ds = (0..k).map(|i| if corner >> i & 1 == 1 { 1 } else { -1 });
                        push(ds.collect(), &mut want);
                    }
                }
                assert_eq!(moves(k, frictional), want, "{k} {frictional}");
            }
        }
        assert_eq!(moves(3, true).len(), 53);
    }

    /// Fingers at one point (the same edge and `s`, often the same model), and every finger on
    /// one edge: [`exact_verdict`], which signs the determinants of equal columns zero without
    /// a look, rules out every move where a facet has only repeats of its own wrenches on its
    /// plane, and says `no-closure` at once for one edge, gives the verdict of the definition
    /// on every grasp, on the unit square (dyadic points on exact sides: many grasps on the
    /// boundary), the shipped hexagon and a triangle, two to four contacts at `s` of a grid.
    /// Closure, boundary (some by moving one finger of a repeated pair off the other) and
    /// no-closure all occur, and the facet of repeats rules out the moves on many grasps.
    #[test]
    fn fingers_at_one_point_get_the_verdict_of_the_definition() {
        let polygons = crate::testing::square_hexagon_triangle();
        let mut next = crate::testing::uniform(0x1d_e2ca);
        let mut seen = std::collections::HashMap::new();
        let (mut ruled_out, mut apart) = (0, 0);
        for trial in 0..900 {
            let poly = &polygons[trial % 3];
            let n = poly.num_edges();
            let count = 2 + trial % 3;
            let mut contacts: Vec<Contact> = Vec::new();
            for i in 0..count {
                let model = |x: f64| {
                    if x < 0.25 {
                        crate::ContactModel::Frictionless
                    } else {
                        crate::ContactModel::Frictional {
                            mu: if x < 0.6 { 0.5 } else { 1.0 },
                        }
                    }
                };
                let fresh = Contact {
                    edge: (next() * n as f64) as usize,
                    s: (1.0 + (next() * 3.0).floor()) / 4.0,
                    model: model(next()),
                };
                let c = match i {
                    // A repeat of the first finger, sometimes with another model.
                    1 => Contact {
                        model: if next() < 0.2 {
                            model(next())
                        } else {
                            contacts[0].model
                        },
                        ..contacts[0]
                    },
                    // Every finger on the first one's edge, now and then.
                    _ if i > 0 && trial % 11 == 0 => Contact {
                        edge: contacts[0].edge,
                        ..fresh
                    },
                    _ => fresh,
                };
                contacts.push(c);
            }
            let g = Grasp::new(poly, None, &contacts).unwrap();
            let (verdict, mv) = exact_verdict(&g);
            // The same verdict, and the same move shown (the first of `moves` that spans: each
            // determinant here expanded once in the moves' variables, there formed again for
            // every move).
            assert_eq!((verdict, mv.clone()), definition(&g), "{contacts:?}");
            *seen.entry(verdict).or_insert(0) += 1;
            let analysis = Analysis::of(&g).unwrap();
            let alone: Vec<usize> = (0..analysis.first.len()).collect();
            ruled_out += usize::from(
                verdict == Verdict::NoClosure
                    && analysis.signs.strict_facet(&analysis.first)
                    && !analysis.signs.strict_facet(&alone),
            );
            // The move parts the first two fingers.
            apart += usize::from(mv.is_some_and(|mv| mv.ds[0] != mv.ds[1]));
        }
        let count = |v| seen.get(&v).copied().unwrap_or(0);
        assert!(
            count(Verdict::Closure) >= 100
                && count(Verdict::Boundary) >= 30
                && count(Verdict::NoClosure) >= 100
                && ruled_out >= 50
                && apart >= 2,
            "{seen:?} {ruled_out} {apart}"
        );
    }

    #[test]
    fn the_moves_tried_cover_every_combination_for_three_contacts() {
        // mu alone, then 26 nonzero combinations with and without a rise: 53.
        assert_eq!(moves(3, true).len(), 53);
        assert_eq!(moves(3, false).len(), 26);
        // Four contacts: 8 single moves and 16 corners, each with and without mu, and mu alone.
        assert_eq!(moves(4, true).len(), 1 + 2 * (8 + 16));
        assert_eq!(moves(12, false).len(), 24);
    }
}
