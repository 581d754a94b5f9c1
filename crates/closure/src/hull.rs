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
fn decide_full(unit: &[Wrench], tol: f64) -> Verdict {
    let verdict = decide_with(
        unit.len(),
        |j, k, l| {
            let (a, b, c) = (&unit[j], &unit[k], &unit[l]);
            exact_det(a, b, c, a.cross(b).dot(c))
        },
        tol,
    );
    match verdict {
        Some(v) => v,
        None => planar(unit, tol),
    }
}

/// The most wrenches [`decide_firm`] handles (four frictional contacts): `C(8, 3) = 56`
/// determinants fit one `u64` of signs.
const FIRM_MAX: usize = 8;

/// `C(n, 2)` and `C(n, 3)` for `n < FIRM_MAX`: the combinatorial number of a sorted triple
/// `a < b < c` is `C(c, 3) + C(b, 2) + a`, a dense index from 0.
const C2: [usize; FIRM_MAX] = [0, 0, 1, 3, 6, 10, 15, 21];
const C3: [usize; FIRM_MAX] = [0, 0, 0, 1, 4, 10, 20, 35];

/// For each pair `(j, k)`, `j < k < FIRM_MAX`, the sorted triples holding it: `same` those where
/// `det(j, k, l)` equals the sorted triple's determinant (`l > k`, or `l < j`: an even
/// permutation), `flip` those where it is its negative (`j < l < k`). Indexed `j * FIRM_MAX + k`.
/// A triple with an index `>= C(m, 3)` never occurs for `m` wrenches, so one table serves every
/// `m`.
const PAIR_MASKS: [(u64, u64); FIRM_MAX * FIRM_MAX] = pair_masks();

const fn pair_masks() -> [(u64, u64); FIRM_MAX * FIRM_MAX] {
    let mut out = [(0u64, 0u64); FIRM_MAX * FIRM_MAX];
    let mut j = 0;
    while j < FIRM_MAX {
        let mut k = j + 1;
        while k < FIRM_MAX {
            let mut l = 0;
            while l < FIRM_MAX {
                if l != j && l != k {
                    let (a, b, c, flip) = if l > k {
                        (j, k, l, false)
                    } else if l > j {
                        (j, l, k, true)
                    } else {
                        (l, j, k, false)
                    };
                    let bit = 1u64 << (C3[c] + C2[b] + a);
                    if flip {
                        out[j * FIRM_MAX + k].1 |= bit;
                    } else {
                        out[j * FIRM_MAX + k].0 |= bit;
                    }
                }
                l += 1;
            }
            k += 1;
        }
        j += 1;
    }
    out
}

/// The common case of [`decide`], fast: from 4 to [`FIRM_MAX`] wrenches whose every determinant
/// is beyond `tol` relative to its wrenches' lengths (`|det(a, b, c)| > tol |a| |b| |c|`, so
/// beyond [`SIGN_FILTER`] for unit wrenches: its float sign is exact). The wrenches need not be
/// unit: the test is on squares, `det^2 > tol^2 |a|^2 |b|^2 |c|^2`, so the hot path takes no
/// square root and no division. Each of the `C(m, 3)` determinants is computed once, as
/// `w_a . (w_b x w_c)` with one cross product per `(b, c)`, its sign kept as a bit; a pair
/// `(j, k)` then has both signs when `(pos & same) | (neg & flip)` and `(neg & same) | (pos &
/// flip)` are both nonzero. With no determinant in the band the verdict of [`decide_with`] is
/// exactly this: closure when every pair has both signs, else a firm facet. `None` when some
/// determinant is in the band (the full test decides).
#[inline]
fn decide_firm(w: &[Wrench], tol: f64) -> Option<Verdict> {
    let m = w.len();
    if !(4..=FIRM_MAX).contains(&m) || tol < SIGN_FILTER {
        return None;
    }
    let mut q = [0.0f64; FIRM_MAX];
    for (q, w) in q.iter_mut().zip(w) {
        *q = w.norm_squared();
    }
    let tol2 = tol * tol;
    let (mut pos, mut neg) = (0u64, 0u64);
    let mut t = 0;
    let mut weak = false;
    for c in 2..m {
        for b in 1..c {
            let bc = w[b].cross(&w[c]);
            let band = tol2 * q[b] * q[c];
            for a in 0..b {
                let d = w[a].dot(&bc);
                weak |= d * d <= band * q[a];
                pos |= u64::from(d > 0.0) << t;
                neg |= u64::from(d < 0.0) << t;
                t += 1;
            }
        }
    }
    if weak {
        return None;
    }
    for j in 0..m {
        for k in j + 1..m {
            let (same, flip) = PAIR_MASKS[j * FIRM_MAX + k];
            let has_pos = (pos & same) | (neg & flip) != 0;
            let has_neg = (neg & same) | (pos & flip) != 0;
            if !(has_pos && has_neg) {
                return Some(Verdict::NoClosure);
            }
        }
    }
    Some(Verdict::Closure)
}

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
/// the grasp is within `BOUNDARY_STEP` of a verdict change and is `boundary`.
pub fn verdict(grasp: &crate::Grasp, tol: f64) -> Verdict {
    // Decided in the grasp's local frame (same signs as about the center, better rounding).
    let (origin, scale) = grasp.local_frame();
    // The common case straight from the wrenches, unscaled, on the stack.
    let mut raw = [Wrench::zeros(); FIRM_MAX];
    if let Some(m) = grasp.primitive_wrenches_into(&origin, scale, &mut raw) {
        if let Some(v) = decide_firm(&raw[..m], tol) {
            return v;
        }
    }
    let unit = |g: &crate::Grasp| g.unit_wrenches_about(&origin, scale);
    // The firm path has had its say: the full test decides what is left. (The fallback's set is
    // filled in place: building it any other way here measurably slowed the fast path above.)
    let mut set = crate::WrenchSet::new();
    grasp.unit_wrenches_into(&origin, scale, &mut set);
    let first = decide_full(set.as_slice(), tol);
    if first != Verdict::Boundary {
        return first;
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
}
