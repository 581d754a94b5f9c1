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

use crate::wrench::Wrench;
use crate::{ClosureError, Grasp};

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

/// Ferrari–Canny L1 epsilon of a grasp: [`inner_radius`] of its primitive wrenches.
pub fn epsilon_l1(grasp: &Grasp) -> f64 {
    inner_radius(grasp.primitive_wrenches().as_slice())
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
    let wrenches = grasp.primitive_wrenches();
    let all = wrenches.as_slice();
    // Each contact's choices: zero, or one of its primitives.
    let mut groups: Vec<&[Wrench]> = Vec::with_capacity(contacts.len());
    let mut at = 0;
    for c in contacts {
        let k = c.model.num_primitives();
        groups.push(&all[at..at + k]);
        at += k;
    }
    let mut sums = vec![Wrench::zeros()];
    for g in groups {
        let mut next = Vec::with_capacity(sums.len() * (g.len() + 1));
        for s in &sums {
            next.push(*s);
            next.extend(g.iter().map(|w| s + w));
        }
        sums = next;
    }
    Ok(inner_radius(&sums))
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
