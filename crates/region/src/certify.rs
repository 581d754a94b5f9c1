//! Certified independent contact regions: one segment per finger such that every choice of the
//! contacts inside them has closure (three fingers by default; any number `K` through the const
//! parameter of [`Setup`] and [`Region`]).
//!
//! Every 3x3 determinant of primitive wrenches is multi-affine in `(s1, .., sK)`: affine in each
//! finger's `s` (see [`crate::slide`](mod@crate::slide); a finger's two cone edges move by the same vector, so even
//! the determinant that holds both is affine in its `s`). Its extremes over a box of `K`
//! segments are at the box's `2^K` corners. A pair `(j, k)` of primitive wrenches is **proven**
//! on a box when some `l` gives a determinant positive at every corner (hence on the whole box)
//! and some `l'` one negative at every corner; when every pair is, at every point of the box every
//! pair has both signs, which is the hull test's condition for closure (rank 3 follows). The
//! certificate is the list of those witnesses. Two refinements make the witnesses reach where
//! closure does:
//!
//! - **A combination of determinants.** Where the positive `l` changes inside the box, no single
//!   `l` is positive at every corner, but a nonnegative combination of the determinants over `l`
//!   may be; it is multi-affine too, and where it is positive some determinant is
//!   ([`crate::combination`]: a small linear program, its answer checked on the corners' values).
//! - **Parallel forces.** Two wrenches whose forces are parallel (two fingers on one edge, or on
//!   parallel or opposite edges, at the same signed friction), exactly on the input, have
//!   `det(w_j, w_k, w_l) = (m_k - lambda m_j) (f_l x f_j)`: every determinant of the pair vanishes
//!   together on a surface through the box (there the pair is no constraint) and changes sign
//!   across it, so no witness can hold on a box the surface crosses; but the pair has both signs
//!   wherever it matters exactly when the force crosses `f_l x f_j` have both signs, a fact of the
//!   edges alone, which proves it on any box. Without this the region of the C-shaped part's
//!   arms and back stopped at a tenth of the edges (its fingers' rays meet head on).
//!
//! A box some pair is not proven on is not refused: [`crate::decide`] splits it until each piece
//! proves the pairs left, or a corner is found without closure.
//!
//! # Exact, sufficient, maximal
//!
//! The certificate is exact: every grasp in a certified box has closure (signs decided at the
//! corners with a margin of [`CERT_TOL`] on unit wrenches, parallel forces by the exact sign of
//! the edges' cross product). With the cover it is complete up to a budget: a box all of whose
//! grasps have closure strictly inside the closure set is proven by some cover, and one that holds
//! a grasp without closure is refuted once a piece's corner lands on one. It still cannot prove a
//! box where two fingers' forces are parallel to within rounding but not exactly (the
//! determinants there are below the margin): such a region stops short, and says so
//! (`maximal_within` is `None`). This is the relation to the classical independent regions:
//! Nguyen (1988) builds them from a chosen internal force (the force-focus construction), Ponce
//! and Faverjon (1995) from linear sufficient conditions on the contact parameters; both trade
//! completeness for a region every point of which is proven; this one needs no choice of focus,
//! and gives up completeness only within its budget.
//!
//! Maximal, here, in two steps from a seed grasp: first the largest cube, the same arc length
//! `r` either side of each seed contact (the largest shortest segment about the seed, the
//! hypercube formulation of recent planar work), by bisection on `r`; then each face pushed out
//! in turn by bisection (deciding only the slab it adds) until it cannot move [`GROW_STEP`]
//! further. Each face with room is then pushed out by doubling steps until the slab holds a
//! grasp that fails: `maximal_within`, the largest such step, bounds how far the region is from
//! maximal (no face can move that far out). Without a seed, the best seed on the edges is
//! searched (a grid of positions, the best few by epsilon grown).

use crate::combination::positive_combination;
use crate::decide::{decide_with, Corners, Decision};
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{self, HULL_TOL};
use polygrasp_closure::parallel::edge_cross_sign;
use polygrasp_closure::WrenchSet;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::{Point, Polygon, Vector};
use std::cell::RefCell;
use std::collections::HashMap;

/// The margin of the certificate: each witness determinant of unit wrenches is beyond it at
/// every corner.
pub const CERT_TOL: f64 = 1e-9;

/// The precision of the growth, in edge parameter: no face of a returned region moved this far
/// out was found to hold.
pub const GROW_STEP: f64 = 1e-3;

/// How close a region may come to a vertex, in edge parameter.
pub const VERTEX_GAP: f64 = 1e-6;

/// The boxes one decision of the growth evaluates at most ([`crate::decide`]).
pub const GROW_BOXES: usize = 128;

/// One finger's segment; in JSON (feature `serde`) `{"edge": E, "s": [lo, hi]}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// The edge.
    pub edge: usize,
    /// The lower end of `s`.
    pub lo: f64,
    /// The upper end of `s`.
    pub hi: f64,
}

#[cfg(feature = "serde")]
impl serde::Serialize for Segment {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut s = serializer.serialize_struct("Segment", 2)?;
        s.serialize_field("edge", &self.edge)?;
        s.serialize_field("s", &[self.lo, self.hi])?;
        s.end()
    }
}

/// The witnesses of one pair of primitive wrenches; in JSON (feature `serde`) `{"pair": [j, k],
/// "positive": [l, det], "negative": [l', det]}`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Witness {
    /// The pair `(j, k)`, indices into the primitive wrenches (finger order, `n + mu t` before
    /// `n - mu t`).
    pub pair: (usize, usize),
    /// `l` with `det(w_j, w_k, w_l) > 0` on the whole box, and its smallest unit value at the
    /// corners. Where no single `l` is positive on the whole box, a nonnegative combination of
    /// the determinants over `l` may be ([`crate::certify`]'s module documentation): then its
    /// heaviest `l` and the combination's smallest value. For `w_j`, `w_k` of parallel forces,
    /// whose determinants all vanish together where they change sign, `l` with `f_l x f_j > 0`
    /// and that unit force cross.
    pub positive: (usize, f64),
    /// `l'` for the negative sign, likewise (the largest value, negative).
    pub negative: (usize, f64),
}

/// A certified region of `K` fingers (three by default).
#[derive(Debug, Clone, PartialEq)]
pub struct Region<const K: usize = 3> {
    /// One segment per finger.
    pub segments: [Segment; K],
    /// The seed grasp it was grown from.
    pub seed: [f64; K],
    /// The smallest L1 epsilon at the box's corners.
    pub epsilon_worst_corner: f64,
    /// The witnesses of the pairs of primitive wrenches proven on the whole box at once (every
    /// pair, when `cover_boxes` is 1).
    pub certificate: Vec<Witness>,
    /// The boxes of the cover that proves every grasp of the region has closure
    /// ([`crate::decide`] on the cube the growth began with and on each slab a face added).
    pub cover_boxes: usize,
    /// How far from maximal, in arc length: every face with room to move, moved out this far,
    /// takes in a grasp that fails (no closure, or refused by the growth's condition). `None`
    /// when some face could not be refuted within the decision's budget.
    pub maximal_within: Option<f64>,
}

impl<const K: usize> Region<K> {
    /// The segments' arc lengths on `polygon`.
    pub fn lengths(&self, polygon: &Polygon) -> [f64; K] {
        self.segments
            .map(|s| (s.hi - s.lo) * polygon.edges()[s.edge].length)
    }
}

/// The fingers' edges and models (`K` fingers, three by default), and the moment center, that a
/// search works with.
#[derive(Debug, Clone)]
pub struct Setup<'a, const K: usize = 3> {
    /// The polygon.
    pub polygon: &'a Polygon,
    /// Moments about this point (the centroid when `None`).
    pub center: Option<Point>,
    /// The edges of fingers 1 to `K`.
    pub edges: [usize; K],
    /// Their models.
    pub models: [ContactModel; K],
}

impl<const K: usize> Setup<'_, K> {
    pub(crate) fn grasp(&self, s: [f64; K]) -> Option<Grasp> {
        let contacts: Vec<Contact> = (0..K)
            .map(|i| Contact {
                edge: self.edges[i],
                s: s[i],
                model: self.models[i],
            })
            .collect();
        Grasp::new(self.polygon, self.center, &contacts).ok()
    }

    pub(crate) fn length(&self, finger: usize) -> f64 {
        self.polygon.edges()[self.edges[finger]].length
    }
}

/// The certificate of the box `lo..hi` (edge parameters of fingers 1 to `K`), if it has one: its
/// `2^K` corners decide it (every determinant is multi-affine in the `K` parameters).
pub fn certify<const K: usize>(
    setup: &Setup<K>,
    lo: [f64; K],
    hi: [f64; K],
) -> Option<Vec<Witness>> {
    let (witnesses, unproven) = certify_pairs(setup, lo, hi, u64::MAX)?;
    (unproven == 0).then_some(witnesses)
}

/// The witnesses on the box `lo..hi` of the pairs of primitive wrenches in `pairs` (bit `p` for
/// the `p`-th pair `(j, k)`, `j < k`, in the order `(0, 1), (0, 2), .., (1, 2), ..`), and the
/// mask of the pairs among them that have none there; `None` when a corner is not a grasp.
pub fn certify_pairs<const K: usize>(
    setup: &Setup<K>,
    lo: [f64; K],
    hi: [f64; K],
    pairs: u64,
) -> Option<(Vec<Witness>, u64)> {
    // One frame for the corners, that of the box's middle (the signs are the same in any).
    let mut g = setup.grasp(std::array::from_fn(|i| 0.5 * (lo[i] + hi[i])))?;
    let (origin, scale) = g.local_frame();
    // The wrenches at each corner as they are (each determinant of them is multi-affine in the
    // fingers' parameters) and normalised (the same signs, values comparable with the margin).
    let mut raw = Vec::with_capacity(1 << K);
    let mut corners = Vec::with_capacity(1 << K);
    for corner in 0..1usize << K {
        for i in 0..K {
            g.move_contact(i, if (corner >> i) & 1 == 1 { hi[i] } else { lo[i] });
        }
        let w = g.primitive_wrenches_about(&origin, scale);
        corners.push(w.clone().normalized());
        raw.push(w);
    }
    let m = corners[0].as_slice().len();
    let forces = PrimitiveForces::of(setup, &g);
    let mut witnesses = Vec::new();
    let mut unproven = 0u64;
    let mut p = 0;
    for j in 0..m {
        for k in j + 1..m {
            debug_assert!(p < 64, "at most ten primitive wrenches (five fingers)");
            let bit = 1u64 << p;
            p += 1;
            if pairs & bit == 0 {
                continue;
            }
            if forces.parallel(setup.polygon, j, k) {
                match forces.both_signs(j, k) {
                    Some((positive, negative)) => witnesses.push(Witness {
                        pair: (j, k),
                        positive,
                        negative,
                    }),
                    None => unproven |= bit,
                }
                continue;
            }
            let mut pos: Option<(usize, f64)> = None;
            let mut neg: Option<(usize, f64)> = None;
            for l in (0..m).filter(|&l| l != j && l != k) {
                let (mut lo_v, mut hi_v) = (f64::INFINITY, f64::NEG_INFINITY);
                for c in &corners {
                    let w = c.as_slice();
                    let d = w[j].cross(&w[k]).dot(&w[l]);
                    lo_v = lo_v.min(d);
                    hi_v = hi_v.max(d);
                }
                if lo_v > CERT_TOL && pos.is_none_or(|(_, v)| lo_v > v) {
                    pos = Some((l, lo_v));
                }
                if hi_v < -CERT_TOL && neg.is_none_or(|(_, v)| hi_v < v) {
                    neg = Some((l, hi_v));
                }
            }
            // Where no single `l` holds a sign on the whole box, a combination of them may
            // (the positive `l` changing inside the box).
            let pos = pos.or_else(|| combined(&raw, j, k, 1.0));
            let neg = neg.or_else(|| combined(&raw, j, k, -1.0).map(|(l, v)| (l, -v)));
            match (pos, neg) {
                (Some(positive), Some(negative)) => witnesses.push(Witness {
                    pair: (j, k),
                    positive,
                    negative,
                }),
                _ => unproven |= bit,
            }
        }
    }
    Some((witnesses, unproven))
}

/// A nonnegative combination of the determinants `det(w_j, w_k, w_l)` (over `l`), times `sign`,
/// positive at every corner beyond the margin ([`crate::combination`]), from the wrenches as they
/// are at the corners (not normalised: a combination of multi-affine functions is multi-affine
/// only with one scale for all corners): its heaviest `l` and its smallest value at the corners,
/// in units of the largest wrench's length cubed.
fn combined(raw: &[WrenchSet], j: usize, k: usize, sign: f64) -> Option<(usize, f64)> {
    let m = raw[0].as_slice().len();
    let others: Vec<usize> = (0..m).filter(|&l| l != j && l != k).collect();
    let unit = raw
        .iter()
        .flat_map(|c| c.as_slice().iter().map(|w| w.norm()))
        .fold(0.0, f64::max)
        .powi(3);
    if !(unit > 0.0 && unit.is_finite()) {
        return None;
    }
    let mut d = Vec::with_capacity(raw.len() * others.len());
    for c in raw {
        let w = c.as_slice();
        let jk = w[j].cross(&w[k]);
        d.extend(others.iter().map(|&l| sign * jk.dot(&w[l]) / unit));
    }
    let lambda = positive_combination(&d, raw.len(), others.len(), CERT_TOL)?;
    let heaviest = (0..others.len()).max_by(|&a, &b| lambda[a].total_cmp(&lambda[b]))?;
    let smallest = d
        .chunks(others.len())
        .map(|row| row.iter().zip(&lambda).map(|(x, l)| x * l).sum::<f64>())
        .fold(f64::INFINITY, f64::min);
    Some((others[heaviest], smallest))
}

/// The primitive forces of a grasp's wrenches (they do not depend on where on its edge a finger
/// is), with each one's edge and signed friction `sigma mu`.
struct PrimitiveForces {
    /// Per primitive wrench: its force, its finger's edge, `+mu`, `-mu` or 0 (frictionless).
    rays: Vec<(Vector, usize, f64)>,
}

impl PrimitiveForces {
    fn of<const K: usize>(setup: &Setup<K>, g: &Grasp) -> PrimitiveForces {
        let mut rays = Vec::with_capacity(2 * K);
        for (i, c) in g.contacts().iter().enumerate() {
            let (f, n) = c.primitive_forces();
            let mu = c.model.mu().unwrap_or(0.0);
            for (r, sigma) in f.iter().zip([1.0, -1.0]).take(n) {
                rays.push((*r, setup.edges[i], sigma * mu));
            }
        }
        PrimitiveForces { rays }
    }

    /// Whether wrenches `j` and `k` have parallel forces, exactly on the input: their edges are
    /// parallel or opposite (the exact sign of the edge vectors' cross product is 0) and their
    /// rays leave the edge at the same signed friction, `(sigma mu, 1)` in the edge's frame.
    fn parallel(&self, polygon: &Polygon, j: usize, k: usize) -> bool {
        let (a, b) = (self.rays[j], self.rays[k]);
        a.2 == b.2 && edge_cross_sign(polygon, a.1, b.1) == Some(0)
    }

    /// For wrenches `j` and `k` of parallel forces, `f_k = lambda f_j`: their cross product is
    /// `(m_k - lambda m_j) (f_jy, -f_jx, 0)`, so `det(w_j, w_k, w_l) = (m_k - lambda m_j)
    /// (f_l x f_j)` and, wherever it is not 0 for every `l` (then the pair is no constraint), the
    /// pair has both signs exactly when the force crosses `f_l x f_j` have: a fact of the edges
    /// alone, true on any box or on none. The `l` of each sign, beyond the margin, with its unit
    /// force cross.
    fn both_signs(&self, j: usize, k: usize) -> Option<((usize, f64), (usize, f64))> {
        let fj = self.rays[j].0;
        let cross = |l: usize| {
            let fl = self.rays[l].0;
            (fl.x * fj.y - fl.y * fj.x) / (fl.norm() * fj.norm())
        };
        let others = || (0..self.rays.len()).filter(|&l| l != j && l != k);
        let positive = others().find(|&l| cross(l) > CERT_TOL)?;
        let negative = others().find(|&l| cross(l) < -CERT_TOL)?;
        Some(((positive, cross(positive)), (negative, cross(negative))))
    }
}

/// The largest `t` in `[0, t_max]` with `ok(t)`, given `ok(0)`, to within `step`, by bisection
/// (the certified boxes are nested, so `ok` is monotone).
fn bisect(t_max: f64, step: f64, ok: impl Fn(f64) -> bool) -> f64 {
    if ok(t_max) {
        return t_max;
    }
    let (mut good, mut bad) = (0.0, t_max);
    while bad - good > step {
        let mid = 0.5 * (good + bad);
        if ok(mid) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    good
}

/// Grows the maximal certified region about `seed` (see the module's documentation), or `None`
/// when the seed itself has no certified closure.
pub fn grow<const K: usize>(setup: &Setup<K>, seed: [f64; K]) -> Option<Region<K>> {
    grow_where(setup, seed, &|_: &[f64; K], _: &[f64; K]| Some(true))
}

/// A condition a region must meet besides closure: `accept(lo, hi)` for the box `lo..hi` is
/// `Some(true)` when every grasp of the box meets it, `Some(false)` when one is known not to,
/// `None` when neither is known; holding for every box inside one it holds for (a required
/// epsilon everywhere, fingers that can reach every place of their segments).
pub type Accept<'a, const K: usize = 3> = dyn Fn(&[f64; K], &[f64; K]) -> Option<bool> + Sync + 'a;

/// A box by its ends' bits.
type BoxKey<const K: usize> = ([u64; K], [u64; K]);

/// [`grow`], keeping `accept` as well as closure at every step: the region is maximal (in the
/// module's sense) among the boxes `accept` takes.
pub fn grow_where<const K: usize>(
    setup: &Setup<K>,
    seed: [f64; K],
    accept: &Accept<K>,
) -> Option<Region<K>> {
    let (lo_lim, hi_lim) = (VERTEX_GAP, 1.0 - VERTEX_GAP);
    if seed.iter().any(|&s| s <= lo_lim || s >= hi_lim) {
        return None;
    }
    // The corners' verdicts, shared by every decision of the growth.
    let corners = RefCell::new(Corners::default());
    // The boxes of each cover found, by the box's bits: the region's pieces are among them.
    let covers: RefCell<HashMap<BoxKey<K>, usize>> = RefCell::new(HashMap::new());
    let key = |lo: &[f64; K], hi: &[f64; K]| -> BoxKey<K> {
        (lo.map(f64::to_bits), hi.map(f64::to_bits))
    };
    // Some(true): every grasp of the box holds and is accepted; Some(false): one is known not
    // to; None: undecided within the decision's budget.
    let judge = |lo: [f64; K], hi: [f64; K]| -> Option<bool> {
        let accepted = accept(&lo, &hi);
        if accepted == Some(false) {
            return Some(false);
        }
        match decide_with(setup, lo, hi, GROW_BOXES, &mut corners.borrow_mut()) {
            Decision::Holds { boxes } => {
                covers.borrow_mut().insert(key(&lo, &hi), boxes);
                accepted
            }
            Decision::Fails { .. } => Some(false),
            Decision::Unknown => None,
        }
    };
    if judge(seed, seed) != Some(true) {
        return None;
    }
    let ok = |lo: [f64; K], hi: [f64; K]| judge(lo, hi) == Some(true);
    let len: [f64; K] = std::array::from_fn(|i| setup.length(i));
    // The largest cube in arc length, clipped to the limits.
    let cube = |r: f64| {
        let lo: [f64; K] = std::array::from_fn(|i| (seed[i] - r / len[i]).max(lo_lim));
        let hi: [f64; K] = std::array::from_fn(|i| (seed[i] + r / len[i]).min(hi_lim));
        (lo, hi)
    };
    let r_max = len.iter().copied().fold(0.0, f64::max);
    let step = GROW_STEP * len.iter().copied().fold(f64::INFINITY, f64::min);
    let r = bisect(r_max, step, |r| {
        let (lo, hi) = cube(r);
        ok(lo, hi)
    });
    let (mut lo, mut hi) = cube(r);
    // The proven pieces whose union is the region: the cube, then each slab a face added.
    let mut pieces = vec![(lo, hi)];
    // Each face outward while it holds; twice round, as a face may free another. Only the slab
    // a face adds is decided (the box is proven already, and the union of two proven boxes is):
    // a thin slab's corners lie on its outer face, where a grasp that fails is found at once.
    let slab = |lo: &[f64; K], hi: &[f64; K], i: usize, upper: bool, t: f64| {
        let (mut l, mut h) = (*lo, *hi);
        if upper {
            l[i] = hi[i];
            h[i] = hi[i] + t;
        } else {
            h[i] = lo[i];
            l[i] = lo[i] - t;
        }
        (l, h)
    };
    // How far face `i` (its upper or lower side) can move before its limit.
    let room = |lo: &[f64; K], hi: &[f64; K], i: usize, upper: bool| {
        if upper {
            hi_lim - hi[i]
        } else {
            lo[i] - lo_lim
        }
    };
    for _ in 0..2 {
        for i in 0..K {
            for upper in [false, true] {
                let t = bisect(room(&lo, &hi, i, upper), GROW_STEP, |t| {
                    let (l, h) = slab(&lo, &hi, i, upper, t);
                    ok(l, h)
                });
                if t > 0.0 {
                    pieces.push(slab(&lo, &hi, i, upper, t));
                }
                if upper {
                    hi[i] += t;
                } else {
                    lo[i] -= t;
                }
            }
        }
    }
    // How far from maximal: each face with room is pushed out by doubling steps until the slab
    // it adds holds a grasp that fails (the rest of the box is proven).
    let mut maximal_within = Some(0.0f64);
    for (i, &length) in len.iter().enumerate() {
        for upper in [false, true] {
            let room = room(&lo, &hi, i, upper);
            if room <= GROW_STEP {
                continue;
            }
            let mut t = GROW_STEP;
            let refuted = loop {
                let t_now = t.min(room);
                let (l, h) = slab(&lo, &hi, i, upper, t_now);
                if judge(l, h) == Some(false) {
                    break Some(t_now);
                }
                if t_now >= room {
                    break None;
                }
                t *= 2.0;
            };
            maximal_within = match (maximal_within, refuted) {
                (Some(m), Some(t)) => Some(m.max(t * length)),
                _ => None,
            };
        }
    }
    // The cover, for the record: each piece was proven when the growth took it (the cube at
    // `r = 0` is the seed's box, judged first), its cover's boxes kept then.
    let covers = covers.into_inner();
    let boxes = pieces
        .iter()
        .map(|(l, h)| covers.get(&key(l, h)).copied())
        .sum::<Option<usize>>()?;
    let (certificate, _) = certify_pairs(setup, lo, hi, u64::MAX)?;
    let mut worst = f64::INFINITY;
    let mut g = setup.grasp(seed)?;
    for corner in 0..1usize << K {
        for i in 0..K {
            g.move_contact(i, if (corner >> i) & 1 == 1 { hi[i] } else { lo[i] });
        }
        worst = worst.min(epsilon_l1(&g));
    }
    Some(Region {
        segments: std::array::from_fn(|i| Segment {
            edge: setup.edges[i],
            lo: lo[i],
            hi: hi[i],
        }),
        seed,
        epsilon_worst_corner: worst,
        certificate,
        cover_boxes: boxes,
        maximal_within,
    })
}

/// The shortest segment of a region in arc length: what the search maximises.
pub fn shortest<const K: usize>(region: &Region<K>, polygon: &Polygon) -> f64 {
    region
        .lengths(polygon)
        .into_iter()
        .fold(f64::INFINITY, f64::min)
}

/// The best region on the setup's edges: seeds on a `grid^3` grid of positions, the `tries` with
/// the largest epsilon grown, the one with the longest shortest segment kept.
pub fn best_on_edges(setup: &Setup, grid: usize, tries: usize) -> Option<Region> {
    let mut seeds: Vec<([f64; 3], f64)> = Vec::new();
    let at = |i: usize| (i as f64 + 0.5) / grid as f64;
    let mut g = setup.grasp([0.5; 3])?;
    for a in 0..grid {
        for b in 0..grid {
            for c in 0..grid {
                let s = [at(a), at(b), at(c)];
                for (i, si) in s.iter().enumerate() {
                    g.move_contact(i, *si);
                }
                if hull::has_closure(&g, HULL_TOL) {
                    seeds.push((s, epsilon_l1(&g)));
                }
            }
        }
    }
    seeds.sort_by(|x, y| y.1.total_cmp(&x.1));
    seeds
        .iter()
        .take(tries)
        .filter_map(|(s, _)| grow(setup, *s))
        .max_by(|x, y| shortest(x, setup.polygon).total_cmp(&shortest(y, setup.polygon)))
}
