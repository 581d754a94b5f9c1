//! Certified bounds of the L1 epsilon over a box of finger positions.
//!
//! Let `x0` be the middle of a box of the fingers' edge parameters, finger `i` moving at most
//! `h_i` (in `s`) either way on an edge of length `L_i`. On an edge the force part of a contact's
//! primitive wrenches is constant and its moment over `rho` moves by `L_i / rho` per unit `s`
//! (both cone edges alike; see `polygrasp-region`'s slide module). So at every `x` of the box
//! each primitive wrench is `w_j(x) = w_j(x0) + (0, 0, tau_j)` with `|tau_j| <= delta_j = L_i h_i
//! / rho` for the finger `i` of wrench `j`.
//!
//! Epsilon (L1) is the inner radius of the hull of the primitive wrenches: with the support
//! function `h_x(u) = max_j u . w_j(x)`, `epsilon(x) = max(0, min_{|u|=1} h_x(u))` (the facets
//! attain the minimum when the origin is inside; otherwise some `h_x(u) <= 0`). Hence:
//!
//! - **Upper bound.** For *any* unit `u`, `epsilon(x) <= max(0, h_x(u))` and
//!   `h_x(u) <= max_j (u . w_j(x0) + |u_z| delta_j)`. [`box_bound`] takes the smallest of these
//!   over the supporting planes of the hull at `x0` (its facets among them), and over the
//!   directions of the force plane (`u_z = 0`, where no finger's motion matters: the inner
//!   radius of the forces alone, [`force_bound`], a bound for the whole edge assignment).
//! - **Lower bound.** `|h_x(u) - h_x0(u)| <= |u_z| max_j delta_j`, so `epsilon` is 1-Lipschitz in
//!   the largest `delta`: `epsilon(x) >= epsilon(x0) - max_j delta_j` ([`lower_bound`]).
//!
//! Both shrink to `epsilon(x0)` as the box does, which is what a branch and bound needs. A slack
//! of [`SLACK`] covers the rounding of the arithmetic.

use polygrasp_closure::epsilon::supporting_planes;
use polygrasp_closure::Wrench;
use polygrasp_geometry::Vector;

/// Added to every upper bound (and taken from every lower bound) for the rounding of the
/// support values: far above it (unit wrenches, `1e-16` relative), far below any gap a user asks.
pub const SLACK: f64 = 1e-12;

/// Epsilon at a box's middle and a certified upper bound of it over the box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxBound {
    /// L1 epsilon at the middle `x0`.
    pub epsilon: f64,
    /// An upper bound of L1 epsilon over the whole box.
    pub upper: f64,
}

/// Epsilon of the primitive wrenches `wrenches` (at `x0`, torques over `rho`), and a certified
/// upper bound over the box in which wrench `j`'s moment moves by at most `moves[j]`, not above
/// `force_limit` (a bound known for the whole assignment, such as [`force_bound`]).
///
/// ```
/// use polygrasp_closure::Wrench;
/// use polygrasp_synthesis::bound::box_bound;
/// // The octahedron: inner radius 1/sqrt(3); nothing moves, so the bound is tight.
/// let w: Vec<Wrench> = [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0],
///     [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]].iter().map(|p| Wrench::new(p[0], p[1], p[2])).collect();
/// let b = box_bound(&w, &[0.0; 6], f64::INFINITY);
/// assert!((b.epsilon - 1.0 / 3f64.sqrt()).abs() < 1e-15);
/// assert!(b.upper >= b.epsilon && b.upper - b.epsilon < 1e-11);
/// // The moments free to move by 0.1: the bound grows by at most that.
/// let loose = box_bound(&w, &[0.1; 6], f64::INFINITY);
/// assert!(loose.upper > b.upper && loose.upper <= b.epsilon + 0.1 + 1e-11);
/// ```
pub fn box_bound(wrenches: &[Wrench], moves: &[f64], force_limit: f64) -> BoxBound {
    let widest = moves.iter().copied().fold(0.0, f64::max);
    let mut nearest = f64::INFINITY;
    let mut upper = f64::INFINITY;
    let solid = supporting_planes(wrenches, |plane| {
        nearest = nearest.min(plane.offset);
        let uz = plane.normal.z.abs();
        let h = wrenches
            .iter()
            .zip(moves)
            .map(|(w, d)| plane.normal.dot(w) + uz * d)
            .fold(f64::NEG_INFINITY, f64::max);
        upper = upper.min(h);
    });
    let epsilon = if solid && nearest.is_finite() && nearest > 0.0 {
        nearest
    } else {
        0.0
    };
    // The Lipschitz bound always holds; the support bound only where planes were seen.
    let lipschitz = epsilon + widest;
    let support = if solid { upper.max(0.0) } else { f64::INFINITY };
    BoxBound {
        epsilon,
        upper: lipschitz.min(support).min(force_limit) + SLACK,
    }
}

/// A certified lower bound of L1 epsilon over a box whose middle has `epsilon` and whose
/// wrenches' moments move by at most `widest` (see the module's doc).
pub fn lower_bound(epsilon: f64, widest: f64) -> f64 {
    (epsilon - widest - SLACK).max(0.0)
}

/// The inner radius of the hull of the force parts `forces` of the primitive wrenches: an upper
/// bound of L1 epsilon wherever the fingers are on their edges (the directions `u_z = 0` of the
/// module's doc). Zero when the forces do not positively span the plane, so no placement on
/// these edges has closure.
///
/// ```
/// use polygrasp_geometry::Vector;
/// use polygrasp_synthesis::bound::force_bound;
/// // Two opposed normals with friction 1: a square of forces, inner radius 1/sqrt(2).
/// let f = [Vector::new(1.0, 1.0), Vector::new(1.0, -1.0), Vector::new(-1.0, 1.0), Vector::new(-1.0, -1.0)];
/// assert!((force_bound(&f) - 1.0).abs() < 1e-15);
/// // All pushing one way: nothing holds.
/// assert_eq!(force_bound(&[Vector::new(0.0, 1.0), Vector::new(0.5, 1.0)]), 0.0);
/// ```
pub fn force_bound(forces: &[Vector]) -> f64 {
    let m = forces.len();
    let scale = forces.iter().map(|f| f.norm()).fold(0.0, f64::max);
    if m < 3 || scale == 0.0 {
        return 0.0;
    }
    let tol = 1e-12 * scale;
    let mut best = f64::INFINITY;
    for a in 0..m {
        for b in a + 1..m {
            let d = forces[b] - forces[a];
            let len = d.norm();
            if len <= tol {
                continue;
            }
            // The unit normal of the line through a and b; the side every force is on.
            let u = Vector::new(d.y, -d.x) / len;
            let offset = u.dot(&forces[a]);
            let (mut above, mut below) = (false, false);
            for f in forces {
                let s = u.dot(f) - offset;
                above |= s > tol;
                below |= s < -tol;
            }
            match (above, below) {
                (true, true) => {}
                // Every force on one line: no interior.
                (false, false) => return 0.0,
                (false, true) => best = best.min(offset),
                (true, false) => best = best.min(-offset),
            }
        }
    }
    if best.is_finite() && best > 0.0 {
        best
    } else {
        0.0
    }
}
