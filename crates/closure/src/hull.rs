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

use crate::signs::{lookup, spans_by_pairs, tabulate, C2, C3, FIRM_MAX};
use crate::wrench::Wrench;
use robust::{orient3d, Coord3D};
use std::cell::Cell;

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
    decide_firm(unit, tol).unwrap_or_else(|| decide_full(unit, tol))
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
    let m = unit.len();
    let verdict = if m <= FIRM_MAX {
        let table = [const { Cell::new(0.0f64) }; C3[FIRM_MAX]];
        let known = Cell::new(0u64);
        decide_with(
            m,
            |j, k, l| {
                let (a, b, c, odd) = sorted(j, k, l);
                let at = C3[c] + C2[b] + a;
                if known.get() >> at & 1 == 0 {
                    let (x, y, z) = (&unit[a], &unit[b], &unit[c]);
                    table[at].set(exact_det(x, y, z, x.cross(y).dot(z)));
                    known.set(known.get() | 1 << at);
                }
                let d = table[at].get();
                if odd {
                    -d
                } else {
                    d
                }
            },
            tol,
        )
    } else {
        decide_with(
            m,
            |j, k, l| {
                let (a, b, c) = (&unit[j], &unit[k], &unit[l]);
                exact_det(a, b, c, a.cross(b).dot(c))
            },
            tol,
        )
    };
    match verdict {
        Some(v) => v,
        None => planar(unit, tol),
    }
}

/// `(a, b, c, odd)`: distinct indices `j, k, l` sorted, and whether sorting them took an odd
/// permutation (then `det(w_j, w_k, w_l) = -det(w_a, w_b, w_c)`).
#[inline]
fn sorted(j: usize, k: usize, l: usize) -> (usize, usize, usize, bool) {
    let (mut x, mut y, mut z) = (j, k, l);
    let mut odd = false;
    if x > y {
        std::mem::swap(&mut x, &mut y);
        odd = !odd;
    }
    if y > z {
        std::mem::swap(&mut y, &mut z);
        odd = !odd;
    }
    if x > y {
        std::mem::swap(&mut x, &mut y);
        odd = !odd;
    }
    (x, y, z, odd)
}

/// The common case of [`decide`], fast: from 4 to [`FIRM_MAX`] wrenches whose every determinant
/// is beyond `tol q^(3/2)`, `q` the largest squared length among them. That is at least
/// `tol |a| |b| |c|`, so beyond [`SIGN_FILTER`] relative to the determinant's own wrenches: its
/// float sign is exact. The wrenches need not be unit, and the band takes no square root (`q^(1/2)`
/// is bounded by a power of two read off `q`'s exponent) and no division.
///
/// Each of the `C(m, 3)` determinants is its expansion along the moment row,
/// `tau_a D_bc - tau_b D_ac + tau_c D_ab` with `D_bc = f_b x f_c` the planar cross of the force
/// parts (one per pair, reused by `m - 2` determinants); its sign is kept as a bit. With every
/// sign firm, the verdict of [`decide_with`] is a function of the sign pattern alone (closure
/// when every pair has both signs, else a firm facet), read from a table for four to six
/// wrenches ([`spans_from_signs`]). `None` when some determinant is in the band (the full test
/// decides).
#[inline]
pub(crate) fn decide_firm(w: &[Wrench], tol: f64) -> Option<Verdict> {
    if tol < SIGN_FILTER {
        return None;
    }
    // One body per count, so that every loop below has constant bounds (unrolled, with its
    // masks constant) and the only branch on the count is this one.
    match w.len() {
        // Fewer than four vectors never positively span R^3.
        0..=3 => Some(Verdict::NoClosure),
        4 => decide_firm_of::<4>(w, tol),
        5 => decide_firm_of::<5>(w, tol),
        6 => decide_firm_of::<6>(w, tol),
        7 => decide_firm_of::<7>(w, tol),
        8 => decide_firm_of::<8>(w, tol),
        _ => None,
    }
}

/// [`decide_firm`] for exactly `M` wrenches (`4 <= M <= FIRM_MAX`), with no branch on the data
/// but the band's: a batch of grasps whose verdicts vary costs no mispredicted early exit.
#[inline]
#[expect(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "`!(|d| > bound)` holds for a NaN, which must count as within the band"
)]
fn decide_firm_of<const M: usize>(w: &[Wrench], tol: f64) -> Option<Verdict> {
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
    // The sign bits (bit `C(c, 3) + C(b, 2) + a`, the loops' order), and whether any magnitude
    // is within the bound or NaN.
    let mut negative = 0u64;
    let mut weak = false;
    let mut t = 0;
    for c in 2..M {
        for b in 1..c {
            for a in 0..b {
                let d = w[a].z * cross[b][c] - w[b].z * cross[a][c] + w[c].z * cross[a][b];
                negative |= (d.to_bits() >> 63) << t;
                weak |= !(d.abs() > bound);
                t += 1;
            }
        }
    }
    if weak {
        return None;
    }
    Some(if spans_from_signs(M, negative) {
        Verdict::Closure
    } else {
        Verdict::NoClosure
    })
}

/// [`spans_by_pairs`], tabulated for four to six wrenches (one bit per sign pattern).
#[inline]
fn spans_from_signs(m: usize, negative: u64) -> bool {
    match m {
        4 => lookup(&SPANS_4, negative),
        5 => lookup(&SPANS_5, negative),
        6 => lookup(&SPANS_6, negative),
        _ => spans_by_pairs(m, negative),
    }
}

/// [`spans_by_pairs`] for four wrenches, for each of the 16 sign patterns.
const SPANS_4: [u64; 1] = tabulate(4);

/// [`spans_by_pairs`] for five wrenches, for each of the 1024 sign patterns.
const SPANS_5: [u64; 16] = tabulate(5);

/// [`spans_by_pairs`] for six wrenches, for each of the `2^20` sign patterns, from the build
/// script (`build.rs`).
static SPANS_6: [u64; 1 << 14] = include!(concat!(env!("OUT_DIR"), "/spans_6.rs"));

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

/// How far, in edge parameter, [`verdict`] moves each contact to resolve a fragile decision.
pub const BOUNDARY_STEP: f64 = 1e-9;

/// The closure verdict of a grasp by the hull test, three-valued.
///
/// A decision that rests on a determinant in the band ([`decide`]) is resolved on the grasp
/// itself: the exact decision is taken at the grasp and at every corner of the box that moves
/// each contact by [`BOUNDARY_STEP`] along its edge (one-sided next to a vertex). If all agree,
/// that is the verdict: the tiny determinants were coupled and cannot change it (two
/// frictionless fingers on one normal line, say, whose determinants flip together); otherwise
/// the grasp is within `BOUNDARY_STEP` of a verdict change and is `boundary`. It is `boundary`
/// too when the step moves some contact less than the band beside the grasp (`BOUNDARY_STEP`
/// times its edge's length below `tol` times the contacts' spread): such a step shows only what
/// the rounding of the wrenches does.
pub fn verdict(grasp: &crate::Grasp, tol: f64) -> Verdict {
    // The common case straight from the wrenches, unscaled, on the stack, in a frame that costs
    // nothing to find: every determinant the fast path decides on is far beyond the rounding,
    // so its sign is the same in any frame.
    let (origin, scale) = grasp.fast_frame();
    let mut raw = [Wrench::zeros(); FIRM_MAX];
    if let Some(m) = grasp.primitive_wrenches_into(&origin, scale, &mut raw) {
        if let Some(v) = decide_firm(&raw[..m], tol) {
            return v;
        }
    }
    verdict_full(grasp, tol)
}

/// [`verdict`] without its fast path: the full test (every determinant with its exact sign, the
/// band honoured) in the grasp's local frame, and the band resolved on the grasp as [`verdict`]
/// does. The same verdict as [`verdict`] wherever the fast path decides (its decisions are exact);
/// for tests and comparisons that must reach the full path, which the fast path otherwise hides
/// on almost every grasp.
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
    verdict_full(grasp, tol)
}

/// [`verdict_without_fast_path`], the full path of [`verdict`].
fn verdict_full(grasp: &crate::Grasp, tol: f64) -> Verdict {
    let (origin, scale) = grasp.local_frame();
    let unit = |g: &crate::Grasp| g.unit_wrenches_about(&origin, scale);
    let first = decide_full(unit(grasp).as_slice(), tol);
    if first != Verdict::Boundary {
        return first;
    }
    // A step that moves a contact less than the band beside the grasp's size (an edge tiny
    // beside the contacts' spread) shows only what the rounding does: it cannot resolve.
    let reach = |c: &crate::PlacedContact| BOUNDARY_STEP * (c.edge_end - c.edge_start).norm();
    if grasp.contacts().iter().any(|c| reach(c) < tol * scale) {
        return Verdict::Boundary;
    }
    let exact = |g: &crate::Grasp| decide_full(unit(g).as_slice(), 0.0);
    let at = exact(grasp);
    let m = grasp.contacts().len();
    let mut moved = grasp.clone();
    let steps = |s: f64| {
        [
            (s - BOUNDARY_STEP > 0.0).then_some(-BOUNDARY_STEP),
            (s + BOUNDARY_STEP < 1.0).then_some(BOUNDARY_STEP),
        ]
    };
    if m <= 6 {
        for corner in 0..(1usize << m) {
            let mut valid = true;
            for i in 0..m {
                let c = &grasp.contacts()[i];
                match steps(c.s)[(corner >> i) & 1] {
                    Some(ds) => moved.move_contact(i, c.s + ds),
                    None => valid = false,
                }
            }
            if valid && exact(&moved) != at {
                return Verdict::Boundary;
            }
        }
    } else {
        for i in 0..m {
            let c = grasp.contacts()[i];
            for ds in steps(c.s).into_iter().flatten() {
                moved.move_contact(i, c.s + ds);
                if exact(&moved) != at {
                    return Verdict::Boundary;
                }
            }
            moved.move_contact(i, c.s);
        }
    }
    at
}

#[cfg(test)]
mod tests {
    use super::*;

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
                if let Some(fast) = decide_firm(&raw, HULL_TOL) {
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
                assert_eq!(v, verdict_full(&g, HULL_TOL), "{:?}", g.contacts());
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
