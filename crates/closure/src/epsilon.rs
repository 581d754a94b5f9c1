//! The Ferrari–Canny quality `epsilon`: the radius of the largest ball about the origin inside
//! the grasp wrench space.
//!
//! Each frictional contact contributes the friction-cone edges `n ± mu t` (normal component 1),
//! each frictionless one `n`, with torques divided by the characteristic length `rho` (as
//! GraspIt! divides by the object's largest radius). In the plane the cone is exactly two edges,
//! so both values here are exact, not the 8-edge approximation of 3-D tools.
//!
//! - **L1**: the hull of the primitive wrenches (the sum of the normal forces bounded by 1);
//! - **L-inf**: the hull of the Minkowski sum of each contact's `conv{0, primitives}` (each
//!   normal force bounded by 1).
//!
//! Both are 0 without closure.

use crate::facets::ExactPoint;
use crate::wrench::Wrench;
use crate::{ClosureError, ContactModel, Grasp};
use polygrasp_geometry::cross;

/// Relative tolerance of the facet test: a point within `FACET_TOL * scale` of a plane counts
/// as on it, `scale` the largest norm among the points.
pub const FACET_TOL: f64 = 1e-12;

/// The most contacts [`epsilon_linf`] accepts: it enumerates up to `3^m` Minkowski-sum points.
pub const LINF_MAX_CONTACTS: usize = 4;

/// A supporting plane of a point set's convex hull, through three of its points: every point is
/// on the plane or on the side away from `normal`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportingPlane {
    /// The outward unit normal `u`.
    pub normal: Wrench,
    /// The support value `h(u) = max_p u . p`: the signed distance from the origin to the plane,
    /// positive when the origin is on the inner side.
    pub offset: f64,
}

/// Visits every supporting plane through a triple of `points` (brute force over triples,
/// `O(m^4)`) and returns `false` when the points are flat (all on one plane, so the hull has no
/// interior) or fewer than four, `true` otherwise. A point within `FACET_TOL * scale` of a plane
/// (`scale` the largest norm among the points) counts as on it.
///
/// The facets of the hull are among these planes, so `min h(u)` over them is the inner radius
/// when the origin is interior ([`inner_radius`]); any unit `u` gives an upper bound `h(u)` of
/// it, which is what the synthesis crate's certified bounds use.
pub fn supporting_planes(points: &[Wrench], mut visit: impl FnMut(SupportingPlane)) -> bool {
    let scale = points.iter().map(|p| p.norm()).fold(0.0, f64::max);
    if points.len() < 4 || scale == 0.0 {
        return false;
    }
    let tol = FACET_TOL * scale;
    let m = points.len();
    for a in 0..m {
        for b in a + 1..m {
            let ab = points[b] - points[a];
            for c in b + 1..m {
                let normal = ab.cross(&(points[c] - points[a]));
                let len = normal.norm();
                if len <= tol * scale {
                    continue;
                }
                // Sides first with the normal as it is (the tolerance scaled by its length, no
                // division); the unit normal and the offset only for a supporting plane.
                let (raw_offset, raw_tol) = (normal.dot(&points[a]), tol * len);
                let (mut above, mut below) = (false, false);
                for p in points {
                    let d = normal.dot(p) - raw_offset;
                    above |= d > raw_tol;
                    below |= d < -raw_tol;
                    if above && below {
                        break;
                    }
                }
                if above && below {
                    continue;
                }
                let normal = normal / len;
                let offset = normal.dot(&points[a]);
                // A supporting plane: the outward normal points away from the other points.
                if !above && !below {
                    // Every point on one plane: the hull is flat and has no interior.
                    return false;
                } else if !above {
                    visit(SupportingPlane { normal, offset });
                } else {
                    visit(SupportingPlane {
                        normal: -normal,
                        offset: -offset,
                    });
                }
            }
        }
    }
    true
}

/// The distance from the origin to the nearest facet of the convex hull of `points`, or 0 when
/// the origin is not strictly inside: the smallest offset of the [`supporting_planes`]. Brute
/// force over point triples, `O(m^4)`: exact for the handful of points a grasp has, and free of
/// any hull data structure.
pub fn inner_radius(points: &[Wrench]) -> f64 {
    let mut best = f64::INFINITY;
    if !supporting_planes(points, |plane| best = best.min(plane.offset)) {
        return 0.0;
    }
    // Written so that a negative zero, or no facet at all, gives +0.
    if best.is_finite() && best > 0.0 {
        best
    } else {
        0.0
    }
}

/// Each contact's wrench-space points as [`ExactPoint`]s, `A + sigma mu B` with
/// `A = (n, r x n / rho)` and `B = (t, r x t / rho)` about the center (one per frictionless
/// contact, two per frictional one), passed in order to `f` with the contact each belongs to:
/// the one construction of the wrench set that the L1 and L-inf epsilons and the task scale all
/// read.
fn each_exact_point(grasp: &Grasp, mut f: impl FnMut(usize, ExactPoint)) {
    let (center, rho) = (grasp.center(), grasp.rho());
    for (i, c) in grasp.contacts().iter().enumerate() {
        let r = c.point - center;
        let a = Wrench::new(c.normal.x, c.normal.y, cross(&r, &c.normal) / rho);
        let b = Wrench::new(c.tangent.x, c.tangent.y, cross(&r, &c.tangent) / rho);
        let rays = match c.model {
            ContactModel::Frictional { mu } => [Some(mu), Some(-mu)],
            ContactModel::Frictionless => [Some(0.0), None],
        };
        for sigma_mu in rays.into_iter().flatten() {
            f(i, ExactPoint::ray(&a, &b, sigma_mu));
        }
    }
}

/// [`each_exact_point`] passed to `f` as a slice (on the stack for up to six contacts).
pub(crate) fn with_exact_points<R>(
    grasp: &Grasp,
    f: impl FnOnce(&[(usize, ExactPoint)]) -> R,
) -> R {
    let mut inline = [(0usize, ExactPoint::origin()); 12];
    let mut heap = Vec::new();
    let small = grasp.contacts().len() <= 6;
    let mut n = 0;
    each_exact_point(grasp, |i, p| {
        if small {
            inline[n] = (i, p);
        } else {
            heap.push((i, p));
        }
        n += 1;
    });
    if small {
        f(&inline[..n])
    } else {
        f(&heap)
    }
}

/// The points whose hull is the L-inf wrench set, the Minkowski sum over the contacts of
/// `conv{0, primitives}`: every sum of one choice per contact (zero, or one of its primitives),
/// `prod (k_i + 1)` of them, the origin first.
pub(crate) fn minkowski_points(grasp: &Grasp) -> Vec<ExactPoint> {
    with_exact_points(grasp, |points| {
        let mut sums = vec![ExactPoint::origin()];
        for i in 0..grasp.contacts().len() {
            let mut next = Vec::with_capacity(sums.len() * 3);
            for s in &sums {
                next.push(*s);
                next.extend(
                    points
                        .iter()
                        .filter(|(c, _)| *c == i)
                        .filter_map(|(_, w)| s.plus(w)),
                );
            }
            sums = next;
        }
        sums
    })
}

/// Ferrari–Canny L1 epsilon of a grasp: the inner radius of the hull of its primitive wrenches
/// (about the center, torques divided by `rho`), with exact facet signs and offsets correct to
/// `1e-10` relative at any `mu` (the facet enumeration of `facets.rs`); 0 when the origin is not strictly inside.
///
/// The wrenches are the contacts' unit normals and tangents, rounded once, so at a grasp whose
/// exact verdict is closure by a margin below that rounding this can be 0:
/// [`check`](crate::check()) reports such an epsilon as the smallest positive float instead.
pub fn epsilon_l1(grasp: &Grasp) -> f64 {
    // The points straight into one small array (no contact tags, no second copy: the copies of
    // these 264-byte points were a sixth of `sample`'s time, under `perf`).
    const INLINE: usize = 8;
    let count: usize = grasp
        .contacts()
        .iter()
        .map(|c| c.model.num_primitives())
        .sum();
    let mut inline = [ExactPoint::origin(); INLINE];
    let mut heap = Vec::new();
    let mut n = 0;
    each_exact_point(grasp, |_, p| {
        if count <= INLINE {
            inline[n] = p;
        } else {
            heap.push(p);
        }
        n += 1;
    });
    if count <= INLINE {
        crate::facets::inner_radius(&inline[..n])
    } else {
        crate::facets::inner_radius(&heap)
    }
}

/// Ferrari–Canny L-inf epsilon of a grasp: [`inner_radius`] of the Minkowski sum of each
/// contact's `conv{0, primitive wrenches}`, whose vertices are among the `prod (k_i + 1)` sums
/// of one choice per contact. Refuses more than [`LINF_MAX_CONTACTS`] contacts.
pub fn epsilon_linf(grasp: &Grasp) -> Result<f64, ClosureError> {
    let contacts = grasp.contacts();
    if contacts.len() > LINF_MAX_CONTACTS {
        return Err(ClosureError::TooManyContactsForLinf {
            max: LINF_MAX_CONTACTS,
            found: contacts.len(),
        });
    }
    let sums = minkowski_points(grasp);
    Ok(crate::facets::inner_radius(&sums))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_octahedron_has_inner_radius_one_over_root_three() {
        let p: Vec<Wrench> = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ]
        .iter()
        .map(|w| Wrench::new(w[0], w[1], w[2]))
        .collect();
        assert!((inner_radius(&p) - 1.0 / 3f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn a_cube_of_side_two_has_inner_radius_one_and_an_offset_one_has_none() {
        let mut p = Vec::new();
        for x in [-1.0, 1.0] {
            for y in [-1.0, 1.0] {
                for z in [-1.0, 1.0] {
                    p.push(Wrench::new(x, y, z));
                }
            }
        }
        assert!((inner_radius(&p) - 1.0).abs() < 1e-15);
        let shifted: Vec<Wrench> = p.iter().map(|w| w + Wrench::new(1.5, 0.0, 0.0)).collect();
        assert_eq!(inner_radius(&shifted), 0.0);
    }
}
