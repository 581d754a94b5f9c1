//! The exact closure test (DESIGN §3): do the primitive wrenches positively span `R^3`?
//!
//! In the plane the friction cone is exactly the two rays `n ± mu t`, so a grasp has closure
//! exactly when its primitive wrenches positively span `R^3`: no plane through the origin has
//! them all on one closed side. If such a plane exists and the wrenches have rank 3, one exists
//! through two linearly independent wrenches `w_j, w_k` (a facet of their cone). So closure holds
//! iff the rank is 3 and, for every pair with `c = w_j x w_k != 0`, the values `c . w_l` take
//! both strict signs. Each value is a 3x3 determinant `det(w_j, w_k, w_l)`; no linear programme
//! is needed, and the test serves any number of contacts.
//!
//! # Exact signs, and the three-valued verdict
//!
//! The wrenches are scaled to unit length (torques already divided by `rho`), so each
//! determinant is a dimensionless volume in `[-1, 1]`. Its sign is taken *exactly* on the
//! floating-point wrenches: a float evaluation decides whenever it is beyond a static error
//! bound ([`SIGN_FILTER`]), and Shewchuk's adaptive `orient3d` (the `robust` crate) decides the
//! rest. So an exact coincidence of the input (two frictionless fingers on one normal line, whose
//! wrenches are exact negatives) is decided as the coincidence it is, as the independent
//! reference implementation does with rational arithmetic.
//!
//! What floating point cannot decide honestly is a determinant that is not zero but so small
//! ([`HULL_TOL`]) that the rounding made while computing the wrenches from the grasp could have
//! given it either sign. The verdict is `boundary` exactly when the decision rests on such a
//! determinant: a pair whose one-sidedness, or whose having both signs, depends on one. A pair
//! whose determinants are all of one sign (zeros allowed) with none in that band proves no
//! closure whatever else is undecided.

use crate::signs::{lookup, spans_by_pairs, tabulate, C3, FIRM_MAX};
use crate::wrench::Wrench;
use robust::{orient3d, Coord3D};

/// The band of undecided determinants of unit wrenches (dimensionless, about `1e4` units of
/// rounding of `f64`): a nonzero determinant this small may owe its sign to rounding.
pub const HULL_TOL: f64 = 1e-12;

/// A static bound on the rounding error of `(a x b) . c` for unit vectors: beyond it the float
/// sign is the exact sign; within it the exact predicate decides.
pub const SIGN_FILTER: f64 = 1e-14;

/// A closure verdict: three-valued, because floating point cannot honestly decide a grasp that
/// lies within the tolerance of a verdict change.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// The contact forces can balance any wrench.
    Closure,
    /// Some wrench cannot be balanced.
    NoClosure,
    /// Within the documented tolerance of the boundary between the two.
    Boundary,
}

impl Verdict {
    /// `"closure"`, `"no-closure"` or `"boundary"`, as the CLI and the JSON spell them.
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::Closure => "closure",
            Verdict::NoClosure => "no-closure",
            Verdict::Boundary => "boundary",
        }
    }

    /// Whether the verdict is [`Verdict::Closure`].
    pub fn is_closure(&self) -> bool {
        *self == Verdict::Closure
    }
}

fn coord(w: &Wrench) -> Coord3D<f64> {
    Coord3D {
        x: w.x,
        y: w.y,
        z: w.z,
    }
}

/// `det(a, b, c) = (a x b) . c` given its float value `d`: the float value when its sign is
/// certain, else the exact sign (as -1, 0 or 1 times the float magnitude, so that a nonzero
/// value stays tiny).
#[inline]
fn exact_det(a: &Wrench, b: &Wrench, c: &Wrench, d: f64) -> f64 {
    if d.abs() > SIGN_FILTER {
        return d;
    }
    // Two equal or opposite columns (two fingers at one place, or facing each other on one
    // line): exactly zero, which the adaptive predicate would prove at its greatest cost.
    let equal = |x: &Wrench, y: &Wrench| x == y || *x == -y;
    if equal(a, b) || equal(a, c) || equal(b, c) {
        return 0.0;
    }
    let exact = orient3d(
        coord(a),
        coord(b),
        coord(c),
        Coord3D {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
    );
    if exact == 0.0 {
        0.0
    } else {
        exact.signum() * d.abs().max(f64::MIN_POSITIVE)
    }
}

/// Decides whether unit wrenches positively span `R^3`; nonzero determinants within `tol` of zero
/// are undecided (use [`HULL_TOL`]). Allocation-free; `O(m^3)` for `m` wrenches.
///
/// The wrenches must be scaled to unit length (see
/// [`WrenchSet::normalized`](crate::WrenchSet::normalized)): the sign filter assumes it.
pub fn decide(unit: &[Wrench], tol: f64) -> Verdict {
    decide_firm(unit, tol, 0.0).unwrap_or_else(|| decide_full(unit, tol))
}

/// [`decide`] without its fast path: every pair, each determinant with its exact sign, and the
/// band honoured.
///
/// Each of the `C(m, 3)` determinants is computed at most once, on its sorted triple, when first
/// asked for, and read with the sign of the permutation for every order the pairs ask it in
/// ([`decide_with`] asks each up to three times, and stops at the first facet): its exact sign is
/// the same in every order, and the exact arithmetic it may need (degenerate grasps: fingers on
/// one edge, or on parallel edges) is the test's cost.
fn decide_full(unit: &[Wrench], tol: f64) -> Verdict {
    ExactDets::new(unit).decide(tol)
}

/// The determinants of unit wrenches with their exact signs, so that two decisions with
/// different bands share them. Up to [`FIRM_MAX`] wrenches all `C(m, 3)` of them at once, on
/// the sorted triples (a float product each; the exact predicate only for those within the sign
/// filter), and the decision from bit masks; beyond, [`decide_with`] asks for each as needed.
struct ExactDets<'a> {
    unit: &'a [Wrench],
    /// Bit `C(c, 3) + C(b, 2) + a` (`a < b < c`) set where `det(w_a, w_b, w_c)` is positive,
    /// negative; its magnitude (the float's, exact in sign) in `size`.
    positive: u64,
    negative: u64,
    size: [f64; C3[FIRM_MAX]],
}

impl<'a> ExactDets<'a> {
    fn new(unit: &'a [Wrench]) -> Self {
        let mut dets = ExactDets {
            unit,
            positive: 0,
            negative: 0,
            size: [0.0; C3[FIRM_MAX]],
        };
        let m = unit.len();
        if m > FIRM_MAX {
            return dets;
        }
        let mut t = 0;
        for c in 2..m {
            for b in 1..c {
                for a in 0..b {
                    let (x, y, z) = (&unit[a], &unit[b], &unit[c]);
                    let d = exact_det(x, y, z, x.cross(y).dot(z));
                    dets.positive |= u64::from(d > 0.0) << t;
                    dets.negative |= u64::from(d < 0.0) << t;
                    dets.size[t] = d.abs();
                    t += 1;
                }
            }
        }
        dets
    }

    /// The verdict of [`decide_full`] with band `tol`: [`decide_with`]'s rule, pair by pair on
    /// the masks. A pair with both signs is fragile unless both have a value beyond the band; a
    /// pair of one sign is a facet (no closure) unless a nonzero value in the band could flip.
    fn decide(&self, tol: f64) -> Verdict {
        let (unit, m) = (self.unit, self.unit.len());
        if m > FIRM_MAX {
            return match decide_with(
                m,
                |j, k, l| {
                    let (a, b, c) = (&unit[j], &unit[k], &unit[l]);
                    exact_det(a, b, c, a.cross(b).dot(c))
                },
                tol,
            ) {
                Some(v) => v,
                None => planar(unit, tol),
            };
        }
        if m < 4 {
            return Verdict::NoClosure;
        }
        let count = C3[m];
        let (mut firm, mut largest) = (0u64, 0.0f64);
        for (t, &size) in self.size[..count].iter().enumerate() {
            firm |= u64::from(size > tol) << t;
            largest = largest.max(size);
        }
        let nonzero = self.positive | self.negative;
        let tiny = nonzero & !firm;
        let all = (1u64 << count) - 1;
        let mut fragile = false;
        for j in 0..m {
            for k in j + 1..m {
                let (same, flip) = crate::signs::PAIR_MASKS[j * FIRM_MAX + k];
                let held = (same | flip) & all;
                // Signs in the pair's own order: the sorted triple's, swapped where the pair's
                // order is an odd permutation of it.
                let pos = ((self.positive & same) | (self.negative & flip)) & held;
                let neg = ((self.negative & same) | (self.positive & flip)) & held;
                if pos != 0 && neg != 0 {
                    fragile |= pos & firm == 0 || neg & firm == 0;
                } else if pos != 0 || neg != 0 {
                    if tiny & held == 0 {
                        return Verdict::NoClosure;
                    }
                    fragile = true;
                }
            }
        }
        if largest == 0.0 {
            // Every determinant exactly zero: rank at most 2.
            return Verdict::NoClosure;
        }
        if largest <= tol {
            return planar(unit, tol);
        }
        if fragile {
            Verdict::Boundary
        } else {
            Verdict::Closure
        }
    }
}

/// The common case of [`decide`], fast: from 4 to [`FIRM_MAX`] wrenches whose every determinant
/// is beyond `tol q^(3/2)`, `q` the largest squared length among them. That is at least
/// `tol |a| |b| |c|`, so beyond [`SIGN_FILTER`] relative to the determinant's own wrenches: its
/// float sign is exact. The wrenches need not be unit, and the band takes no square root (`q^(1/2)`
/// is bounded by a power of two read off `q`'s exponent) and no division.
///
/// For wrenches computed from a grasp, the float sign must also be the sign on the input as
/// written: `drift` bounds how far the float contact points are from the exact ones, relative
/// to the frame's scale ([`crate::grasp::point_drift`] over the scale), and the band is widened
/// by `4 drift` (three unit columns each moved by at most `drift`, with a margin; the rounding
/// of the normals, tangents and moments, a few units of `eps`, is far inside `tol`). Zero for
/// wrenches taken as they are.
///
/// Each of the `C(m, 3)` determinants is its expansion along the moment row,
/// `tau_a D_bc - tau_b D_ac + tau_c D_ab` with `D_bc = f_b x f_c` the planar cross of the force
/// parts (one per pair, reused by `m - 2` determinants); its sign is kept as a bit. With every
/// sign firm, the verdict of [`decide_with`] is a function of the sign pattern alone (closure
/// when every pair has both signs, else a firm facet), read from a table for four to six
/// wrenches ([`spans_from_signs`]). `None` when some determinant is in the band (the full test
/// decides).
#[inline]
pub(crate) fn decide_firm(w: &[Wrench], tol: f64, drift: f64) -> Option<Verdict> {
    if w.len() < 4 {
        // Fewer than four vectors never positively span R^3.
        return (tol >= SIGN_FILTER).then_some(Verdict::NoClosure);
    }
    let signs = firm_signs(w, tol, drift)?;
    (signs.weak == 0).then(|| signs.verdict())
}

/// The signs of the fast path's determinants: bit `C(c, 3) + C(b, 2) + a` of `negative` set
/// where `det(w_a, w_b, w_c)` is negative, of `weak` where it is within the band (its sign bit
/// then meaningless).
#[derive(Debug, Clone, Copy)]
pub(crate) struct FirmSigns {
    pub m: usize,
    pub negative: u64,
    pub weak: u64,
}

impl FirmSigns {
    /// The verdict when no determinant is weak: a function of the sign pattern alone.
    #[inline]
    pub(crate) fn verdict(&self) -> Verdict {
        if spans_from_signs(self.m, self.negative) {
            Verdict::Closure
        } else {
            Verdict::NoClosure
        }
    }
}

/// The float signs of [`decide_firm`], with the band widened by `4 drift`; `None` when the band
/// is below the sign filter, for fewer than 4 or more than [`FIRM_MAX`] wrenches, or when their
/// lengths are not finite and normal.
#[inline]
pub(crate) fn firm_signs(w: &[Wrench], tol: f64, drift: f64) -> Option<FirmSigns> {
    if tol < SIGN_FILTER {
        return None;
    }
    // One body per count, so that every loop below has constant bounds (unrolled, with its
    // masks constant) and the only branch on the count is this one.
    let tol = tol + 4.0 * drift;
    match w.len() {
        4 => firm_signs_of::<4>(w, tol),
        5 => firm_signs_of::<5>(w, tol),
        6 => firm_signs_of::<6>(w, tol),
        7 => firm_signs_of::<7>(w, tol),
        8 => firm_signs_of::<8>(w, tol),
        _ => None,
    }
}

/// [`firm_signs`] for exactly `M` wrenches (`4 <= M <= FIRM_MAX`), with no branch on the data:
/// a batch of grasps whose verdicts vary costs no mispredicted early exit.
#[inline]
#[expect(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "`!(|d| > bound)` holds for a NaN, which must count as within the band"
)]
fn firm_signs_of<const M: usize>(w: &[Wrench], tol: f64) -> Option<FirmSigns> {
    let w: &[Wrench; M] = w.try_into().ok()?;
    // One band for all: `|a| |b| |c| <= q^(3/2)` with `q` the largest squared length, so a
    // determinant beyond `tol q^(3/2)` is beyond its own band (a NaN makes the bound NaN: no
    // determinant is then beyond it, and the full test decides).
    let mut q = 0.0f64;
    for w in w {
        let n = w.norm_squared();
        if n > q {
            q = n;
        }
    }
    let bound = tol * q * crate::pow2::above_sqrt(q)?;
    // The force parts' planar crosses `D_bc = f_b x f_c`, once per pair: each determinant is then
    // its expansion along the moment row, `tau_a D_bc - tau_b D_ac + tau_c D_ab` (five
    // operations, and no cross product of wrenches).
    let mut cross = [[0.0f64; M]; M];
    for b in 0..M {
        for c in b + 1..M {
            cross[b][c] = w[b].x * w[c].y - w[b].y * w[c].x;
        }
    }
    // The sign bits (bit `C(c, 3) + C(b, 2) + a`, the loops' order), and those whose magnitude
    // is within the bound or NaN.
    let mut negative = 0u64;
    let mut weak = 0u64;
    let mut t = 0;
    for c in 2..M {
        for b in 1..c {
            for a in 0..b {
                let d = w[a].z * cross[b][c] - w[b].z * cross[a][c] + w[c].z * cross[a][b];
                negative |= (d.to_bits() >> 63) << t;
                weak |= u64::from(!(d.abs() > bound)) << t;
                t += 1;
            }
        }
    }
    Some(FirmSigns {
        m: M,
        negative,
        weak,
    })
}

/// The verdict from exact signs, zeros among them: bit `C(c, 3) + C(b, 2) + a` of `zero` set
/// where `det(w_a, w_b, w_c)` is exactly zero, of `negative` where it is negative. Closure when
/// every pair with a nonzero determinant has both strict signs (a pair whose determinants are
/// all zero is then a pair of parallel wrenches, the rank being 3); no closure when some pair's
/// determinants are all nonzero and of one sign (a facet every small move keeps, so not the
/// boundary), zeros allowed only where `exempt` (among `zero`) says a facet may rest on them
/// and still rule out every small move. `None` otherwise: all zero (rank 2 at most), or a facet
/// resting on another zero, which may be the boundary ([`crate::input`] decides). With
/// `closure_only`, those are `no-closure` too (the signs tell closure exactly, not the
/// boundary).
///
/// Two kinds of zero are exempt (`crate::parallel`'s `structural_zeros`):
///
/// - determinants with two equal columns (two fingers at one point): for a pair with the
///   third wrench a repeat of one of its own, the facet still rules every small move out (see
///   `input`'s `strict_facet`);
/// - determinants of three wrenches at one point `p` (fingers on one edge at one `s`, models
///   mixed), for a pair of them: its plane is the plane of the wrenches through `p`, and if every
///   wrench not at `p` is strictly on one side of it, no small move gives closure. Take moments
///   about `p`, the others' positive. The fingers at `p` share the edge's normal `n` and tangent
///   `t`; a finger moved along the edge by `d` gives each of its forces `n +- mu' t` (any `mu'`,
///   risen or not; `n` if frictionless) the moment `d (u x n)`, the same for all its forces. With
///   `lambda |n|^2` the largest `|d (u x n)|` of the moves, the functional `(lambda n, 1)` (force,
///   moment) is at least 0 on every moved wrench at `p` (`n . t = 0`) and positive on the others
///   for small moves: no positive span. A frictionless finger at a frictional one's point is the
///   case that needs this (its `n` is the mean of the rays, a zero with no two columns equal).
pub(crate) fn decide_exact_signs(
    m: usize,
    negative: u64,
    zero: u64,
    exempt: u64,
    closure_only: bool,
) -> Option<Verdict> {
    if !(4..=FIRM_MAX).contains(&m) {
        return None;
    }
    let all = (1u64 << C3[m]) - 1;
    let nonzero = !zero & all;
    if nonzero == 0 {
        return closure_only.then_some(Verdict::NoClosure);
    }
    let (pos, neg) = (!negative & nonzero, negative & nonzero);
    let mut closure = true;
    for j in 0..m {
        for k in j + 1..m {
            let (same, flip) = crate::signs::PAIR_MASKS[j * FIRM_MAX + k];
            let held = (same | flip) & all;
            let p = ((pos & same) | (neg & flip)) & held;
            let n = ((neg & same) | (pos & flip)) & held;
            if (p != 0) == (n != 0) {
                continue;
            }
            if (p | n) == held & !exempt || closure_only {
                return Some(Verdict::NoClosure);
            }
            closure = false;
        }
    }
    closure.then_some(Verdict::Closure)
}

/// [`spans_by_pairs`], tabulated for four to six wrenches (one bit per sign pattern).
#[inline(always)]
pub(crate) fn spans_from_signs(m: usize, negative: u64) -> bool {
    match m {
        4 => lookup(&SPANS_4, negative),
        5 => lookup(&SPANS_5, negative),
        6 => lookup(&SPANS_6, negative),
        _ => spans_by_pairs(m, negative),
    }
}

/// [`spans_by_pairs`] for four wrenches, for each of the 16 sign patterns.
pub(crate) const SPANS_4: [u64; 1] = tabulate(4);

/// [`spans_by_pairs`] for five wrenches, for each of the 1024 sign patterns.
pub(crate) const SPANS_5: [u64; 16] = tabulate(5);

/// [`spans_by_pairs`] for six wrenches, for each of the `2^20` sign patterns, from the build
/// script (`build.rs`).
pub(crate) static SPANS_6: [u64; 1 << 14] = include!(concat!(env!("OUT_DIR"), "/spans_6.rs"));

/// The decision of [`decide`] from a determinant oracle: `det(j, k, l)` must return
/// `det(w_j, w_k, w_l)` of the unit wrenches with its exact sign, for `j < k` and any `l` other
/// than `j` and `k`. `None` when the wrenches have rank 2 up to the band (all determinants within
/// `tol`), which needs the wrenches themselves to settle ([`decide`] does).
///
/// Sweeps that know their determinants in closed form (affine in a contact's `s`) call this
/// with a table instead of wrenches.
#[inline]
pub fn decide_with(
    m: usize,
    det: impl Fn(usize, usize, usize) -> f64,
    tol: f64,
) -> Option<Verdict> {
    // Fewer than four vectors never positively span R^3.
    if m < 4 {
        return Some(Verdict::NoClosure);
    }
    let mut fragile = false;
    let mut largest = 0.0f64;
    for j in 0..m {
        for k in j + 1..m {
            // Any sign at all, a sign beyond the band, and a nonzero value inside it.
            let (mut pos, mut neg, mut firm_pos, mut firm_neg, mut tiny) =
                (false, false, false, false, false);
            for l in 0..m {
                if l == j || l == k {
                    continue;
                }
                let d = det(j, k, l);
                largest = largest.max(d.abs());
                pos |= d > 0.0;
                neg |= d < 0.0;
                firm_pos |= d > tol;
                firm_neg |= d < -tol;
                tiny |= d != 0.0 && d.abs() <= tol;
            }
            if pos && neg {
                // Both signs: the pair is no facet. Fragile if a side rests on tiny values.
                fragile |= !(firm_pos && firm_neg);
            } else if pos || neg {
                // One closed side: a facet, hence no closure, unless a tiny value might flip.
                if !tiny {
                    return Some(Verdict::NoClosure);
                }
                fragile = true;
            }
            // All exactly zero: w_j, w_k parallel, or every wrench in their plane (rank check).
        }
    }
    if largest == 0.0 {
        // Every determinant exactly zero: rank at most 2.
        return Some(Verdict::NoClosure);
    }
    if largest <= tol {
        return None;
    }
    Some(if fragile {
        Verdict::Boundary
    } else {
        Verdict::Closure
    })
}

/// The most wrenches [`decide_signs`] takes: `C(8, 3) = 56` determinants, a bit each in a `u64`.
pub const SIGNS_MAX: usize = FIRM_MAX;

/// The decision of [`decide_with`] from the signs alone, where it is firm: bit
/// `C(c, 3) + C(b, 2) + a` of `negative` set when `det(w_a, w_b, w_c) < 0` (`a < b < c`), the
/// same bit of `weak` when that determinant is too small for its sign to be trusted (its sign
/// bit is then ignored). A pair of wrenches whose determinants are all firm and of one sign is a
/// facet: `NoClosure`. Every pair having firm determinants of both signs is `Closure`. Anything
/// else, and more than [`SIGNS_MAX`] wrenches, is `None`: a weak determinant decides, so the
/// exact test must.
///
/// Sweeps that know their determinants in closed form read the signs off them with one band of
/// trust (the fast path of [`crate::hull`] does the same for firm wrenches).
///
/// ```
/// use polygrasp_closure::hull::{decide_signs, Verdict};
/// // Four wrenches (determinants 0: abc, 1: abd, 2: acd, 3: bcd). All positive: every pair of
/// // the simplex sees one sign, a facet.
/// assert_eq!(decide_signs(4, 0b0000, 0), Some(Verdict::NoClosure));
/// // The minimal positive basis (1,0,0), (0,1,0), (0,0,1), (-1,-1,-1): + - + -.
/// assert_eq!(decide_signs(4, 0b1010, 0), Some(Verdict::Closure));
/// // The same with one determinant untrusted: no pair is a firm facet, and not every pair has
/// // firm signs of both kinds.
/// assert_eq!(decide_signs(4, 0b1010, 0b0001), None);
/// ```
pub fn decide_signs(m: usize, negative: u64, weak: u64) -> Option<Verdict> {
    if m > SIGNS_MAX {
        return None;
    }
    if m < 4 {
        // Fewer than four vectors never positively span R^3 (a pair's lone determinant, firm or
        // not, cannot show both signs).
        return Some(Verdict::NoClosure);
    }
    let all = (1u64 << C3[m]) - 1;
    let positive = !negative & all;
    let mut closure = true;
    for j in 0..m {
        for k in j + 1..m {
            let (same, flip) = crate::signs::PAIR_MASKS[j * FIRM_MAX + k];
            let held = (same | flip) & all;
            let firm = held & !weak;
            // Positive in the pair's own order: the sorted triple's sign, flipped where the
            // pair's order is an odd permutation of it.
            let pair_positive = (positive ^ flip) & firm;
            let pair_negative = !pair_positive & firm;
            if firm == held && (pair_positive == 0 || pair_negative == 0) {
                return Some(Verdict::NoClosure);
            }
            closure &= pair_positive != 0 && pair_negative != 0;
        }
    }
    closure.then_some(Verdict::Closure)
}

/// Rank 2 up to the band: all wrenches lie within the tolerance of one plane. They can be
/// tilted into closure only if they positively span that plane.
fn planar(unit: &[Wrench], tol: f64) -> Verdict {
    // The plane's normal: the best-conditioned cross product.
    let mut normal = Wrench::zeros();
    for j in 0..unit.len() {
        for k in j + 1..unit.len() {
            let c = unit[j].cross(&unit[k]);
            if c.norm_squared() > normal.norm_squared() {
                normal = c;
            }
        }
    }
    let len = normal.norm();
    if len <= tol {
        // Rank 1 (or all zero): a line of wrenches spans nothing.
        return Verdict::NoClosure;
    }
    let normal = normal / len;
    // In the plane, the vectors positively span it iff for each of them the others lie on both
    // strict sides of its line.
    for (j, wj) in unit.iter().enumerate() {
        let side = normal.cross(wj);
        if side.norm() <= tol {
            continue;
        }
        let (mut pos, mut neg) = (false, false);
        for (l, wl) in unit.iter().enumerate() {
            if l != j {
                let d = side.dot(wl);
                pos |= d > tol;
                neg |= d < -tol;
            }
        }
        if !(pos && neg) {
            return Verdict::NoClosure;
        }
    }
    Verdict::Boundary
}

/// The closure verdict of a grasp by the hull test, exact on its input as written
/// (DESIGN §7): `closure`, `no-closure`, or `boundary` when there is no closure but an
/// arbitrarily small move of the contacts or rise of `mu` gives closure
/// ([`crate::input::boundary_move`] names the move).
///
/// The fast path decides when every determinant of the float wrenches is beyond `tol` (use
/// [`HULL_TOL`]) of the largest product of lengths, plus the bound on the rounding of the contact
/// points (`decide_firm`): each such float sign is the exact sign. Everything else is decided
/// exactly ([`crate::input`]). The verdict does not depend on `tol`, only the speed does.
pub fn verdict(grasp: &crate::Grasp, tol: f64) -> Verdict {
    fast_path(grasp, tol, false).unwrap_or_else(|| verdict_full(grasp))
}

/// Whether the grasp has closure, exactly on its input as written: [`verdict`] is `closure`.
/// Cheaper where the verdict is not: a grasp without closure is not asked whether it is on the
/// boundary (the sweeps of closure sets, the corners of certified boxes, need only yes or no).
///
/// ```
/// use polygrasp_closure::hull::{has_closure, HULL_TOL};
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // On the boundary (tangent 0.5 to the normals, mu 0.5): not closure.
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.25, 0.5), Contact::frictional(2, 0.25, 0.5)]).unwrap();
/// assert!(!has_closure(&g, HULL_TOL));
/// ```
pub fn has_closure(grasp: &crate::Grasp, tol: f64) -> bool {
    match fast_path(grasp, tol, true) {
        Some(v) => v.is_closure(),
        None => crate::input::exact_closure(grasp),
    }
}

/// The fast path of [`verdict`]: the verdict where the float signs (and the closed forms of
/// parallel rays) decide it, `None` where the exact path must. With `closure_only` (for
/// [`has_closure`]) a grasp without closure may be `no-closure` where it is on the boundary: a
/// pair of one sign whose determinants include a zero says no closure, though not whether a
/// small move gives it.
fn fast_path(grasp: &crate::Grasp, tol: f64, closure_only: bool) -> Option<Verdict> {
    // The common case straight from the wrenches, unscaled, on the stack, in a frame that costs
    // nothing to find: every determinant the fast path decides on is far beyond the rounding,
    // so its sign is the same in any frame.
    let (origin, scale) = grasp.fast_frame();
    let mut raw = [Wrench::zeros(); FIRM_MAX];
    if let Some(m) = grasp.primitive_wrenches_into(&origin, scale, &mut raw) {
        let drift = (grasp.contact_drift() / scale).max(grasp.demand_drift(&origin, scale));
        if m < 4 {
            if let Some(v) = decide_firm(&raw[..m], tol, drift) {
                return Some(v);
            }
        } else if let Some(signs) = firm_signs(&raw[..m], tol, drift) {
            if signs.weak == 0 {
                return Some(signs.verdict());
            }
            if let Some(v) = resolve_parallel(grasp, &signs, closure_only) {
                return Some(v);
            }
        }
    }
    None
}

/// The weak determinants of a grasp's fast path signed in closed form where its rays are
/// parallel ([`crate::parallel`]), the edges' cross products signed exactly from the contacts'
/// vertices. `None` with a demand (its wrench is no ray) or where the closed forms do not
/// decide (`closure_only` as [`fast_path`]'s).
fn resolve_parallel(
    grasp: &crate::Grasp,
    signs: &FirmSigns,
    closure_only: bool,
) -> Option<Verdict> {
    if grasp.demand().is_some() {
        return None;
    }
    let contacts = grasp.contacts();
    let cross = |e, f| crate::parallel::contacts_cross_sign(contacts, e, f);
    let mut inputs = [crate::exact::ContactInput::default(); FIRM_MAX];
    for (slot, c) in inputs.iter_mut().zip(contacts) {
        *slot = crate::exact::ContactInput::of(c);
    }
    let inputs = inputs.get(..contacts.len())?;
    crate::parallel::resolve_contacts(
        inputs,
        signs.m,
        signs.negative,
        signs.weak,
        cross,
        closure_only,
    )
}

/// [`verdict`] without its fast path: every determinant signed exactly on the input
/// ([`crate::input::exact_verdict`]). The same verdict as [`verdict`] on every grasp; for tests
/// and comparisons that must reach the full path, which the fast path otherwise hides on almost
/// every grasp. `tol` is ignored (kept for the signature's sake).
///
/// ```
/// use polygrasp_closure::hull::{verdict, verdict_without_fast_path, Verdict, HULL_TOL};
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.5, 0.5), Contact::frictional(2, 0.5, 0.5)]).unwrap();
/// assert_eq!(verdict_without_fast_path(&g, HULL_TOL), Verdict::Closure);
/// assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure);
/// ```
pub fn verdict_without_fast_path(grasp: &crate::Grasp, tol: f64) -> Verdict {
    let _ = tol;
    verdict_full(grasp)
}

/// The full path of [`verdict`].
fn verdict_full(grasp: &crate::Grasp) -> Verdict {
    crate::input::exact_verdict(grasp).0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fingers at one point (the same edge and `s`, models mixed): where the grasp's fast path
    /// or the row's (the arrays path) decides, with the determinants of two equal columns
    /// zero in place of an exact look and a facet with only repeats of its own on its plane
    /// taken as `no-closure`, it is the definition's verdict
    /// ([`crate::input::by_definition`], every determinant in big integers, every move tried);
    /// and they decide most such grasps, both ways; asked for closure alone ([`has_closure`]),
    /// its answer, there and on fingers on two opposite sides of the square (frictionless ones
    /// of rank 2, whose every determinant is zero in closed form: no closure, which only the
    /// question of closure alone is told on the fast path). Fails where a frictionless finger is taken for a frictional one at its point,
    /// or a pair of one sign resting on a zero is taken for closure.
    #[test]
    fn the_fast_paths_decide_repeats_and_parallel_sides_as_the_definition() {
        use crate::{Contact, ContactModel, Grasp};
        let polygons = crate::testing::square_hexagon_triangle();
        let parts: Vec<_> = polygons
            .iter()
            .map(|p| crate::part::Part::new(p, None).unwrap())
            .collect();
        let mut next = crate::testing::uniform(0xfa57_2ca7);
        let (mut decided, mut asked, mut closure, mut none) = (0, 0, 0, 0);
        let mut closure_only = 0;
        for trial in 0..900 {
            let (poly, part) = (&polygons[trial % 3], &parts[trial % 3]);
            let n = poly.num_edges();
            let count = 2 + trial % 3;
            let mut contacts: Vec<Contact> = Vec::new();
            for i in 0..count {
                let model = if i == 1 && next() < 0.8 {
                    // (Mostly the same model, a repeat; else, often, a frictionless finger
                    // at a frictional one's point, three forces through it, whose own test
                    // is `fingers_of_mixed_models_at_one_point_are_decided_as_the_definition`.)
                    contacts[0].model
                } else if next() < 0.3 {
                    ContactModel::Frictionless
                } else {
                    ContactModel::Frictional { mu: 0.5 }
                };
                let (edge, s) = if i == 1 {
                    (contacts[0].edge, contacts[0].s)
                } else {
                    (
                        (next() * n as f64) as usize,
                        (1.0 + (next() * 3.0).floor()) / 4.0,
                    )
                };
                contacts.push(Contact { edge, s, model });
            }
            let g = Grasp::new(poly, None, &contacts).unwrap();
            let want = crate::input::by_definition(&g);
            let edges: Vec<i64> = contacts.iter().map(|c| c.edge as i64).collect();
            let s: Vec<f64> = contacts.iter().map(|c| c.s).collect();
            let frictional: Vec<bool> = contacts.iter().map(|c| c.model.is_frictional()).collect();
            let row = crate::part::fast_verdict(part, &edges, &s, &frictional, &[0.5; 4][..count]);
            // Closure alone (what `has_closure` asks): a facet resting on a zero is no closure.
            assert_eq!(has_closure(&g, HULL_TOL), want.is_closure(), "{contacts:?}");
            if let Some(got) = fast_path(&g, HULL_TOL, true) {
                assert_eq!(got.is_closure(), want.is_closure(), "{contacts:?}");
                closure_only += 1;
            }
            for got in [fast_path(&g, HULL_TOL, false), row] {
                asked += 1;
                if let Some(got) = got {
                    assert_eq!(got, want, "{contacts:?}");
                    decided += 1;
                    closure += usize::from(got == Verdict::Closure);
                    none += usize::from(got == Verdict::NoClosure);
                }
            }
        }
        // Three or four fingers on two opposite sides of the square: rays parallel at every
        // `mu`, zeros in closed form, many facets resting on them (no closure, perhaps the
        // boundary), which closure alone need not tell apart.
        let mut only_closure_told = 0;
        for trial in 0..300 {
            let contacts: Vec<Contact> = (0..3 + trial % 2)
                .map(|i| {
                    let (edge, s) = (2 * (i % 2), 0.05 + 0.9 * next());
                    if trial % 3 == 0 {
                        // Frictionless: every force along one line, rank 2 at most.
                        Contact::frictionless(edge, s)
                    } else {
                        Contact::frictional(edge, s, 0.02 + 0.2 * next())
                    }
                })
                .collect();
            let g = Grasp::new(&polygons[0], None, &contacts).unwrap();
            let want = crate::input::by_definition(&g).is_closure();
            assert_eq!(has_closure(&g, HULL_TOL), want, "{contacts:?}");
            if let Some(got) = fast_path(&g, HULL_TOL, true) {
                assert_eq!(got.is_closure(), want, "{contacts:?}");
                only_closure_told += usize::from(fast_path(&g, HULL_TOL, false).is_none());
            }
        }
        assert!(
            decided * 10 >= asked * 8
                && closure >= 60
                && none >= 1000
                && closure_only >= 700
                && only_closure_told >= 30,
            "{decided} of {asked}: {closure} {none}, closure alone {closure_only} \
             {only_closure_told}"
        );
    }

    /// A frictionless finger at a frictional one's point (the same edge and `s`), now and then
    /// a third finger there (frictionless, or frictional with another `mu`): three forces through
    /// one point, zero with no two columns equal. Both fast paths (the grasp's and the row's)
    /// decide every such grasp whose other fingers are placed at random, the zeros exempt from
    /// resting a facet on (`decide_exact_signs`), with the verdict of the definition
    /// ([`crate::input::by_definition`], every move tried), both ways. Other fingers on a grid
    /// with `mu` 1/2 or 1 meet other zeros (lines of action through grid points), and the
    /// definition finds the boundary on some: the fast paths leave those to the exact path.
    /// Fails when rays on one edge at different `s` are taken for rays at one point, or when
    /// the zeros of rays at one point are not exempt (or only where the models agree): too few
    /// decided. (Taking those zeros for a sign instead gives the same verdicts: the identity
    /// `w_0 = (w_+ + w_-) / 2` leaves a facet on the point's plane either way.)
    #[test]
    fn fingers_of_mixed_models_at_one_point_are_decided_as_the_definition() {
        use crate::{Contact, Grasp};
        let polygons = crate::testing::square_hexagon_triangle();
        let parts: Vec<_> = polygons
            .iter()
            .map(|p| crate::part::Part::new(p, None).unwrap())
            .collect();
        let mut next = crate::testing::uniform(0xc01_0ca7e);
        let (mut asked, mut decided, mut closure, mut none, mut boundary) = (0, 0, 0, 0, 0);
        for trial in 0..1500 {
            let (poly, part) = (&polygons[trial % 3], &parts[trial % 3]);
            let n = poly.num_edges();
            // Every other trial, the other fingers on a grid with a simple `mu`.
            let on_grid = trial % 2 == 1;
            let mu = if on_grid {
                [0.5, 1.0][(next() * 2.0) as usize]
            } else {
                0.1 + 0.9 * next()
            };
            let (edge, s) = (
                (next() * n as f64) as usize,
                (1.0 + (next() * 3.0).floor()) / 4.0,
            );
            let mut contacts = vec![
                Contact::frictional(edge, s, mu),
                Contact::frictionless(edge, s),
            ];
            match trial % 6 {
                0 => contacts.push(Contact::frictionless(edge, s)),
                3 => contacts.push(Contact::frictional(edge, s, mu / 2.0)),
                _ => {}
            }
            for _ in 0..1 + trial % 2 {
                let e = (next() * n as f64) as usize;
                let t = if on_grid {
                    (1.0 + (next() * 3.0).floor()) / 4.0
                } else {
                    0.05 + 0.9 * next()
                };
                contacts.push(if next() < 0.5 {
                    Contact::frictionless(e, t)
                } else {
                    Contact::frictional(e, t, mu)
                });
            }
            let g = Grasp::new(poly, None, &contacts).unwrap();
            let want = crate::input::by_definition(&g);
            boundary += usize::from(want == Verdict::Boundary);
            let edges: Vec<i64> = contacts.iter().map(|c| c.edge as i64).collect();
            let s: Vec<f64> = contacts.iter().map(|c| c.s).collect();
            let frictional: Vec<bool> = contacts.iter().map(|c| c.model.is_frictional()).collect();
            let mus: Vec<f64> = contacts
                .iter()
                .map(|c| c.model.mu().unwrap_or(mu))
                .collect();
            let row = crate::part::fast_verdict(part, &edges, &s, &frictional, &mus);
            for got in [fast_path(&g, HULL_TOL, false), row] {
                if let Some(got) = got {
                    assert_eq!(got, want, "{contacts:?}");
                }
                if !on_grid {
                    asked += 1;
                    if let Some(got) = got {
                        decided += 1;
                        closure += usize::from(got == Verdict::Closure);
                        none += usize::from(got == Verdict::NoClosure);
                    }
                }
            }
        }
        assert!(
            decided * 100 >= asked * 99 && closure >= 100 && none >= 500 && boundary >= 20,
            "{decided} of {asked}: {closure} closure, {none} none; {boundary} on the boundary"
        );
    }

    /// Where the signs alone decide ([`decide_signs`], values within `1e-9` untrusted), the
    /// exact test agrees; and they decide most random sets, both ways.
    #[test]
    fn the_signs_decide_only_what_the_exact_test_says() {
        let mut uniform = crate::testing::uniform(0x2545f4914f6cdd1d);
        let mut u = move || uniform() * 2.0 - 1.0;
        let mut decided = [0usize; 2];
        for case in 0..20_000 {
            let m = 4 + case % 5;
            let mut w: Vec<Wrench> = (0..m).map(|_| Wrench::new(u(), u(), u())).collect();
            if case % 4 == 1 {
                // Near a plane: many determinants within the margin.
                for v in w.iter_mut() {
                    v.z *= 1e-10;
                }
            }
            let unit: Vec<Wrench> = w.iter().map(|v| v.normalize()).collect();
            let (mut negative, mut weak, mut bit) = (0u64, 0u64, 0);
            for c in 2..m {
                for b in 1..c {
                    for a in 0..b {
                        let d = unit[a].cross(&unit[b]).dot(&unit[c]);
                        negative |= u64::from(d < 0.0) << bit;
                        weak |= u64::from(d.abs() <= 1e-9) << bit;
                        bit += 1;
                    }
                }
            }
            if let Some(v) = decide_signs(m, negative, weak) {
                assert_eq!(v, decide(&unit, HULL_TOL), "{unit:?}");
                decided[usize::from(v == Verdict::Closure)] += 1;
            }
        }
        assert!(decided.iter().all(|&n| n > 2000), "{decided:?}");
    }

    /// The masks' decision against [`decide_with`] asking each exactly signed determinant, on
    /// random and degenerate sets of four to eight unit wrenches (equal and opposite wrenches,
    /// coplanar sets, tilts of `1e-13` to `1e-7` off a plane), in three bands.
    #[test]
    fn the_masks_decide_as_the_pairs_do() {
        let mut uniform = crate::testing::uniform(0x9e3779b97f4a7c15);
        let mut u = move || uniform() * 2.0 - 1.0;
        let (mut verdicts, mut checked) = ([0usize; 3], 0);
        for case in 0..30_000 {
            let m = 4 + case % 5;
            let mut w: Vec<Wrench> = (0..m).map(|_| Wrench::new(u(), u(), u())).collect();
            match case % 6 {
                // Coplanar, tilted off the plane by a tiny amount (or not at all).
                1 | 2 => {
                    let tilt = [0.0, 1e-13, 1e-10, 1e-7][case / 6 % 4];
                    for v in w.iter_mut() {
                        v.z = tilt * u();
                    }
                }
                // An equal and an opposite pair.
                3 => {
                    w[1] = w[0];
                    w[3] = -w[2];
                }
                // Three on one line of wrenches' plane: w2 = w0 + w1.
                4 => w[2] = w[0] + w[1],
                _ => {}
            }
            let unit: Vec<Wrench> = w.iter().map(|v| v.normalize()).collect();
            if unit.iter().any(|v| !v.iter().all(|c| c.is_finite())) {
                continue;
            }
            let dets = ExactDets::new(&unit);
            for tol in [0.0, HULL_TOL, 1e-6] {
                let want = decide_with(
                    m,
                    |j, k, l| {
                        let (a, b, c) = (&unit[j], &unit[k], &unit[l]);
                        exact_det(a, b, c, a.cross(b).dot(c))
                    },
                    tol,
                )
                .unwrap_or_else(|| planar(&unit, tol));
                let got = dets.decide(tol);
                assert_eq!(got, want, "{unit:?} tol {tol}");
                verdicts[match got {
                    Verdict::Closure => 0,
                    Verdict::NoClosure => 1,
                    Verdict::Boundary => 2,
                }] += 1;
                checked += 1;
            }
        }
        // Every verdict occurs, many times.
        assert!(
            verdicts.iter().all(|&n| n > 500),
            "{verdicts:?} of {checked}"
        );
    }

    fn unit(v: &[[f64; 3]]) -> Vec<Wrench> {
        v.iter()
            .map(|w| Wrench::new(w[0], w[1], w[2]).normalize())
            .collect()
    }

    #[test]
    fn the_signed_axes_positively_span() {
        let w = unit(&[
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ]);
        assert_eq!(decide(&w, HULL_TOL), Verdict::Closure);
        // The simplex (1,0,0), (0,1,0), (0,0,1), (-1,-1,-1) is the minimal positive basis.
        let s = unit(&[
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [-1.0, -1.0, -1.0],
        ]);
        assert_eq!(decide(&s, HULL_TOL), Verdict::Closure);
    }

    #[test]
    fn an_open_half_space_does_not_span() {
        let w = unit(&[
            [1.0, 0.0, 0.1],
            [0.0, 1.0, 0.1],
            [-1.0, 0.0, 0.1],
            [0.0, -1.0, 0.1],
        ]);
        assert_eq!(decide(&w, HULL_TOL), Verdict::NoClosure);
    }

    #[test]
    fn a_closed_half_space_is_decided_exactly_and_a_tiny_tilt_is_the_boundary() {
        // Four vectors positively span the plane z = 0, a fifth lies above it: exactly, all lie
        // in the closed half-space z >= 0, so no closure.
        let w = unit(&[
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
        ]);
        assert_eq!(decide(&w, HULL_TOL), Verdict::NoClosure);
        let tilted = |z: f64| {
            let mut t = w.clone();
            t[0] = Wrench::new(1.0, 0.0, z).normalize();
            t[2] = Wrench::new(-1.0, 0.0, z).normalize();
            decide(&t, HULL_TOL)
        };
        // A tilt below by 1e-6 gives closure; by 1e-14, below the band, floating point cannot
        // tell it from rounding; a tilt above is no closure however small.
        assert_eq!(tilted(-1e-6), Verdict::Closure);
        assert_eq!(tilted(-1e-14), Verdict::Boundary);
        assert_eq!(tilted(1e-14), Verdict::Boundary);
        assert_eq!(tilted(1e-6), Verdict::NoClosure);
    }

    #[test]
    fn the_exact_predicate_has_the_sign_of_the_determinant() {
        let (x, y, z) = (Wrench::x(), Wrench::y(), Wrench::z());
        assert_eq!(
            exact_det(&x, &y, &z, 0.0),
            1.0f64.signum() * f64::MIN_POSITIVE
        );
        assert!(exact_det(&y, &x, &z, 0.0) < 0.0);
        assert_eq!(exact_det(&x, &y, &(x + y), 0.0), 0.0);
    }

    #[test]
    fn planar_sets_are_boundary_only_when_they_span_their_plane() {
        let spans = unit(&[
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
        ]);
        // Exactly planar: no closure.
        assert_eq!(decide(&spans, HULL_TOL), Verdict::NoClosure);
        // Planar within the band, spanning the plane: a tilt could give closure.
        let mut near = spans.clone();
        near[0] = Wrench::new(1.0, 0.0, 1e-14).normalize();
        assert_eq!(decide(&near, HULL_TOL), Verdict::Boundary);
        let half = unit(&[
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.5, 0.5, 1e-14],
        ]);
        assert_eq!(decide(&half, HULL_TOL), Verdict::NoClosure);
    }

    #[test]
    fn the_tables_hold_the_pairwise_rule_for_every_sign_pattern() {
        for m in 4..=6 {
            for negative in 0..1u64 << crate::signs::C3[m] {
                assert_eq!(
                    spans_from_signs(m, negative),
                    spans_by_pairs(m, negative),
                    "m = {m}, pattern {negative:#b}"
                );
            }
        }
        // Four vectors span only as a simplex around the origin: w_3 = -(l_0 w_0 + l_1 w_1 +
        // l_2 w_2) with every l > 0 fixes each sign given det(w_0, w_1, w_2)'s, so two patterns:
        // det(012) = D, det(013) = -l_2 D, det(023) = l_1 D, det(123) = -l_0 D.
        assert_eq!(SPANS_4[0].count_ones(), 2);
        assert!(spans_from_signs(4, 0b1010) && spans_from_signs(4, 0b0101));
    }

    /// A deterministic stream in `[-1, 1)`.
    fn stream(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed;
        move || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    #[test]
    fn the_fast_path_agrees_with_the_full_test_on_random_wrenches() {
        let mut next = stream(11);
        // Lengths within a factor 4, as a grasp's are (`1 <= |f|^2 <= 1 + mu^2`, `|tau| <= |f|`),
        // then within a factor 4096, where the one band sends more to the full test.
        for (spread, least) in [(1.0, 99), (6.0, 30)] {
            let (mut decided, mut closures, mut total) = (0, 0, 0);
            for _ in 0..20_000 {
                let m = 4 + ((next() + 1.0) * 2.5) as usize;
                let raw: Vec<Wrench> = (0..m)
                    .map(|_| {
                        let length = 2f64.powf(spread * next());
                        Wrench::new(next(), next(), next()) * length
                    })
                    .collect();
                let unit: Vec<Wrench> = raw.iter().map(|w| w.normalize()).collect();
                let full = decide_full(&unit, HULL_TOL);
                total += 1;
                if let Some(fast) = decide_firm(&raw, HULL_TOL, 0.0) {
                    assert_eq!(fast, full, "{raw:?}");
                    decided += 1;
                    closures += usize::from(fast == Verdict::Closure);
                }
            }
            assert!(decided > total * least / 100, "{decided} of {total}");
            assert!(
                closures > total / 10 && closures < total * 9 / 10,
                "{closures}"
            );
        }
    }

    #[test]
    fn the_fast_path_never_changes_a_grasp_verdict() {
        use crate::{Contact, Demand, Grasp};
        use polygrasp_geometry::{Point, Polygon};
        let mut next = stream(5);
        let regular = |n: usize, radius: f64, at: (f64, f64), turn: f64| {
            let v: Vec<Point> = (0..n)
                .map(|k| {
                    let a = turn + std::f64::consts::TAU * k as f64 / n as f64;
                    Point::new(at.0 + radius * a.cos(), at.1 + radius * a.sin())
                })
                .collect();
            Polygon::new(v).unwrap()
        };
        let mut polygons = vec![
            // Exact coincidences: a square with a vertex mid-edge, antipodal sides.
            Polygon::from_coords(&[[0., 0.], [2., 0.], [2., 2.], [1., 2.], [0., 2.]]).unwrap(),
            // A needle beside a vertex 4e9 away (found by the fuzzer, where a frame's rounding
            // alone decides).
            Polygon::from_coords(&[
                [0.0, 0.0],
                [0.5000000000000001, 4037844387.0],
                [-5.499999999998, 0.866025403787],
                [-0.0, 1.0e-16],
                [-0.00050003, -0.866072837405686],
            ])
            .unwrap(),
        ];
        for n in 3..=8 {
            let r = 10f64.powf(2.0 * next());
            let at = (1e6 * next(), 1e6 * next());
            polygons.push(regular(n, r, at, next()));
        }
        let (mut closures, mut others, mut total) = (0, 0, 0);
        for polygon in &polygons {
            let edges = polygon.edges().len();
            for round in 0..400 {
                let contacts: Vec<Contact> = (0..3)
                    .map(|_| {
                        let edge = ((next() + 1.0) * 0.5 * edges as f64) as usize % edges;
                        // Every fourth grasp on exact halves and quarters.
                        let s = if round % 4 == 0 {
                            [0.25, 0.5, 0.75][((next() + 1.0) * 1.5) as usize % 3]
                        } else {
                            0.5 + 0.49 * next()
                        };
                        if next() < 0.2 {
                            Contact::frictionless(edge, s)
                        } else {
                            Contact::frictional(edge, s, 0.1 + 0.5 * (next() + 1.0))
                        }
                    })
                    .collect();
                let Ok(g) = Grasp::new(polygon, None, &contacts) else {
                    continue;
                };
                let demand = (round % 5 == 1).then(|| Demand {
                    fx: 3.0 * next(),
                    fy: 3.0 * next(),
                    mz: 3.0 * next(),
                });
                let g = g.with_demand(demand);
                let v = verdict(&g, HULL_TOL);
                assert_eq!(v, verdict_full(&g), "{:?}", g.contacts());
                total += 1;
                match v {
                    Verdict::Closure => closures += 1,
                    _ => others += 1,
                }
            }
        }
        assert!(total > 3000 && closures > total / 10 && others > total / 10);
    }
}
