//! Task wrenches: how large a set of wrenches the grasp can apply within its force bounds.
//!
//! A task set is a polytope of wrenches given by its vertices (gravity, disturbances about it),
//! each `(fx, fy, mz)` with the moment about the grasp's center, in the sense of `forces
//! --wrench`: the wrench the fingers must apply. The wrenches the contacts can apply with the
//! normal forces bounded as epsilon bounds them form a convex set `Q`:
//!
//! - **L1** (the sum of the normal forces at most 1): `Q = conv({0} ∪ P)`, `P` the primitive
//!   wrenches `(n ± mu t, r x (n ± mu t) / rho)`;
//! - **L-inf** (each normal force at most 1): `Q` the Minkowski sum over the contacts of
//!   `conv({0} ∪ P_i)`.
//!
//! The task scale is the largest `t` with `t T ⊂ Q`; as `Q` is convex it is enough that each
//! vertex `v` of `T` has `t v ∈ Q`, and the largest such `t` is where the ray from the origin
//! (which `Q` contains) along `v` leaves `Q`: `min h_f / (u_f . v)` over the facets `f` of `Q`
//! with `u_f . v > 0` (outward unit normal `u_f`, support value `h_f`): exact in the plane, no LP.
//! With closure the origin is interior and this is positive for every task; without it the task
//! scale is still positive when every task wrench lies in the cone of the primitive wrenches
//! (a grasp holding an object against gravity without closure), and 0 when one does not.

use crate::facets::{visit_facets, ExactPoint};
use crate::wrench::Wrench;
use crate::{ClosureError, Grasp};
use polygrasp_geometry::na;

/// The task scale of a grasp, and the task wrench that limits it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskScale {
    /// The largest `t` such that every wrench of `t` times the task set can be applied.
    pub scale: f64,
    /// The task vertex (from 0) whose ray leaves the wrench set first.
    pub limiting: usize,
}

/// The wrench set's bounds: L1 (sum of normal forces) or L-inf (each normal force).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceBound {
    /// The sum of the normal forces at most 1.
    L1,
    /// Each normal force at most 1.
    LInf,
}

/// The task scale of `grasp` for the task set with vertices `task` (see the module's doc); a
/// zero wrench among others limits nothing. Refuses an empty task set, one of zero wrenches only
/// (any grasp holds it, at any scale), a non-finite wrench, and L-inf with more than
/// [`LINF_MAX_CONTACTS`](crate::epsilon::LINF_MAX_CONTACTS) contacts.
///
/// ```
/// use polygrasp_closure::task::{task_scale, ForceBound};
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
/// // Two frictionless fingers under and over the unit square, pushing along y: they apply any
/// // force along y up to 1 (all the force budget on one finger), nothing along x.
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictionless(0, 0.5), Contact::frictionless(2, 0.5)]).unwrap();
/// let up = task_scale(&g, &[[0.0, 0.5, 0.0]], ForceBound::L1).unwrap();
/// assert!((up.scale - 2.0).abs() < 1e-12);
/// let sideways = task_scale(&g, &[[0.5, 0.0, 0.0]], ForceBound::L1).unwrap();
/// assert_eq!(sideways.scale, 0.0);
/// ```
pub fn task_scale(
    grasp: &Grasp,
    task: &[[f64; 3]],
    bound: ForceBound,
) -> Result<TaskScale, ClosureError> {
    if task.is_empty() {
        return Err(ClosureError::Task {
            message: "the task set has no wrench".into(),
        });
    }
    if let Some(i) = task.iter().position(|w| w.iter().any(|x| !x.is_finite())) {
        return Err(ClosureError::Task {
            message: format!("task wrench {} is not finite", i + 1),
        });
    }
    if task.iter().all(|w| w.iter().all(|&x| x == 0.0)) {
        // A zero wrench is held by any grasp at any scale: no scale to report.
        return Err(ClosureError::Task {
            message: "every task wrench is zero, which any grasp applies at any scale: give a nonzero wrench".into(),
        });
    }
    let rho = grasp.rho();
    let mut points: Vec<ExactPoint> = vec![ExactPoint::origin()];
    match bound {
        ForceBound::L1 => {
            crate::epsilon::with_exact_points(grasp, |p| points.extend(p.iter().map(|(_, w)| *w)))
        }
        ForceBound::LInf => {
            let contacts = grasp.contacts();
            if contacts.len() > crate::epsilon::LINF_MAX_CONTACTS {
                return Err(ClosureError::TooManyContactsForLinf {
                    max: crate::epsilon::LINF_MAX_CONTACTS,
                    found: contacts.len(),
                });
            }
            points = crate::epsilon::minkowski_points(grasp);
        }
    }
    let floats: Vec<Wrench> = points.iter().map(|p| p.f).collect();
    let v: Vec<Wrench> = task
        .iter()
        .map(|w| Wrench::new(w[0], w[1], w[2] / rho))
        .collect();
    let mut reach = vec![f64::INFINITY; v.len()];
    // The facets with exact signs (crate::facets): an offset is 0 exactly when the origin is on
    // the facet, so that a task scale is positive for every task iff the grasp has closure.
    let solid = visit_facets(&points, |plane| {
        for (r, vk) in reach.iter_mut().zip(&v) {
            let along = plane.normal.dot(vk);
            if along > 0.0 {
                *r = r.min(plane.offset.max(0.0) / along);
            }
        }
    });
    if !solid {
        // A flat wrench set (a plane or a line through the origin, as for two fingers): the
        // facets say nothing, so each ray is followed within the set's own span, through every
        // segment and triangle of its points (a vertex of the largest `t` lies on one).
        for (r, vk) in reach.iter_mut().zip(&v) {
            *r = flat_reach(&floats, vk);
        }
    }
    let (limiting, scale) =
        reach.iter().enumerate().fold(
            (0, f64::INFINITY),
            |best, (i, &r)| if r < best.1 { (i, r) } else { best },
        );
    Ok(TaskScale {
        scale: if scale.is_finite() { scale } else { 0.0 },
        limiting,
    })
}

/// The largest `t` with `t v` in the convex hull of `points` (which holds the origin), when the
/// hull is flat: the best over every triangle, segment and point of `points` that `t v` can lie
/// on. Brute force over at most `C(m, 3)` small systems.
fn flat_reach(points: &[Wrench], v: &Wrench) -> f64 {
    let scale = points
        .iter()
        .map(|p| p.norm())
        .fold(0.0, f64::max)
        .max(v.norm());
    let tol = 1e-12 * scale;
    let mut best: f64 = 0.0;
    let m = points.len();
    let mut consider = |t: f64, weights: &[f64]| {
        if t.is_finite() && t > best && weights.iter().all(|&w| w >= -1e-12) {
            best = t;
        }
    };
    for a in 0..m {
        // t v = p_a.
        let p = points[a];
        if p.cross(v).norm() <= tol * v.norm() && v.norm() > 0.0 {
            consider(p.dot(v) / v.norm_squared(), &[1.0]);
        }
        for b in a + 1..m {
            // t v = l p_a + (1 - l) p_b: t v - l (p_a - p_b) = p_b, least squares in (t, l).
            let d = points[a] - points[b];
            let m2 = na::Matrix3x2::from_columns(&[*v, -d]);
            if let Some((t, l)) = solve_exact(&m2, &points[b], tol) {
                consider(t, &[l, 1.0 - l]);
            }
            for c in b + 1..m {
                // t v = l_a p_a + l_b p_b + (1 - l_a - l_b) p_c.
                let (da, db) = (points[a] - points[c], points[b] - points[c]);
                let m3 = na::Matrix3::from_columns(&[*v, -da, -db]);
                if let Some(x) = m3.lu().solve(&points[c]) {
                    if (m3 * x - points[c]).norm() <= tol {
                        consider(x[0], &[x[1], x[2], 1.0 - x[1] - x[2]]);
                    }
                }
            }
        }
    }
    best
}

/// The solution of `m x = y` (three equations, two unknowns) when one exists.
fn solve_exact(m: &na::Matrix3x2<f64>, y: &Wrench, tol: f64) -> Option<(f64, f64)> {
    let normal = m.transpose() * m;
    let x = normal.lu().solve(&(m.transpose() * y))?;
    ((m * x - y).norm() <= tol).then_some((x[0], x[1]))
}
