//! Certified independent contact regions: one segment per finger such that every choice of the
//! contacts inside them has closure (three fingers by default; any number `K` through the const
//! parameter of [`Setup`] and [`Region`]).
//!
//! Every 3x3 determinant of primitive wrenches is multi-affine in `(s1, .., sK)`: affine in each
//! finger's `s` (see [`crate::slide`](mod@crate::slide); a finger's two cone edges move by the same vector, so even
//! the determinant that holds both is affine in its `s`). Its extremes over a box of `K`
//! segments are at the box's `2^K` corners. A box is **certified** when, for every pair `(j, k)`
//! of primitive wrenches, some `l` gives a determinant positive at every corner (hence on the
//! whole box) and some `l'` one negative at every corner: then at every point of the box every
//! pair has both signs, which is the hull test's condition for closure (rank 3 follows). The
//! certificate is the list of those witnesses.
//!
//! # Exact, sufficient, maximal
//!
//! The certificate is exact: every grasp in a certified box has closure (signs decided at the
//! corners with a margin of [`CERT_TOL`] on unit wrenches). It is sufficient, not necessary: a
//! box whose witnesses must change inside it is refused even if all its grasps have closure. This
//! is the relation to the classical independent regions: Nguyen (1988) builds them from a chosen
//! internal force (the force-focus construction), Ponce and Faverjon (1995) from linear
//! sufficient conditions on the contact parameters; both, like this certificate, trade
//! completeness for a region every point of which is proven, and this one needs no choice of
//! focus: the witnesses are found, per pair, at the corners.
//!
//! Maximal, here, in two steps from a seed grasp: first the largest cube, the same arc length
//! `r` either side of each seed contact (the largest shortest segment about the seed, the
//! hypercube formulation of recent planar work), by bisection on `r`; then each of the six faces
//! pushed out in turn by bisection until it cannot move [`GROW_STEP`] further without losing the
//! certificate. Without a seed, the best seed on the edges is searched (a grid of positions,
//! the best few by epsilon grown), and without edges every choice of distinct edges is tried.

use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{self, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::{Point, Polygon};

/// The margin of the certificate: each witness determinant of unit wrenches is beyond it at
/// every corner.
pub const CERT_TOL: f64 = 1e-9;

/// The precision of the growth, in edge parameter: no face of a returned region can move this
/// far out without losing its certificate.
pub const GROW_STEP: f64 = 1e-4;

/// How close a region may come to a vertex, in edge parameter.
pub const VERTEX_GAP: f64 = 1e-6;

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
    /// corners.
    pub positive: (usize, f64),
    /// `l'` with the determinant negative on the whole box, and its largest unit value.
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
    /// The witnesses, one per pair of primitive wrenches.
    pub certificate: Vec<Witness>,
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
    fn grasp(&self, s: [f64; K]) -> Option<Grasp> {
        let contacts: Vec<Contact> = (0..K)
            .map(|i| Contact {
                edge: self.edges[i],
                s: s[i],
                model: self.models[i],
            })
            .collect();
        Grasp::new(self.polygon, self.center, &contacts).ok()
    }

    fn length(&self, finger: usize) -> f64 {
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
    // One frame for the corners, that of the box's middle (the signs are the same in any).
    let mut g = setup.grasp(std::array::from_fn(|i| 0.5 * (lo[i] + hi[i])))?;
    let (origin, scale) = g.local_frame();
    let mut corners = Vec::with_capacity(1 << K);
    for corner in 0..1usize << K {
        for i in 0..K {
            g.move_contact(i, if (corner >> i) & 1 == 1 { hi[i] } else { lo[i] });
        }
        corners.push(g.primitive_wrenches_about(&origin, scale).normalized());
    }
    let m = corners[0].as_slice().len();
    let mut witnesses = Vec::new();
    for j in 0..m {
        for k in j + 1..m {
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
            witnesses.push(Witness {
                pair: (j, k),
                positive: pos?,
                negative: neg?,
            });
        }
    }
    Some(witnesses)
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
    grow_where(setup, seed, &|_: &[f64; K], _: &[f64; K]| true)
}

/// A condition a region must meet besides its certificate: `accept(lo, hi)` for the box
/// `lo..hi`, holding for every box inside one it holds for (a required epsilon everywhere,
/// fingers that can reach every place of their segments).
pub type Accept<'a, const K: usize = 3> = dyn Fn(&[f64; K], &[f64; K]) -> bool + Sync + 'a;

/// [`grow`], keeping `accept` as well as the certificate at every step: the region is maximal
/// (in the module's sense) among the certified boxes `accept` takes.
pub fn grow_where<const K: usize>(
    setup: &Setup<K>,
    seed: [f64; K],
    accept: &Accept<K>,
) -> Option<Region<K>> {
    let (lo_lim, hi_lim) = (VERTEX_GAP, 1.0 - VERTEX_GAP);
    if seed.iter().any(|&s| s <= lo_lim || s >= hi_lim) {
        return None;
    }
    certify(setup, seed, seed)?;
    if !accept(&seed, &seed) {
        return None;
    }
    let ok = |lo: [f64; K], hi: [f64; K]| accept(&lo, &hi) && certify(setup, lo, hi).is_some();
    let len: [f64; K] = std::array::from_fn(|i| setup.length(i));
    // The largest cube in arc length, clipped to the edges.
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
    // Each face outward while certified; twice round, as a face may free another.
    for _ in 0..2 {
        for i in 0..K {
            let room = lo[i] - lo_lim;
            let t = bisect(room, GROW_STEP, |t| {
                let mut l = lo;
                l[i] -= t;
                ok(l, hi)
            });
            lo[i] -= t;
            let room = hi_lim - hi[i];
            let t = bisect(room, GROW_STEP, |t| {
                let mut h = hi;
                h[i] += t;
                ok(lo, h)
            });
            hi[i] += t;
        }
    }
    let certificate = certify(setup, lo, hi)?;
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
                if hull::verdict(&g, HULL_TOL).is_closure() {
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
