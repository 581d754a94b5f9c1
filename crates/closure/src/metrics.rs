//! The grasp-quality metrics users compare, beside epsilon: the volume of the grasp wrench
//! space, the smallest singular value of the grasp matrix, and the isotropy index.
//!
//! - **Volume** (Li and Sastry 1988; Miller and Allen 1999, as GraspIt! reports it): the volume
//!   of the convex hull of the primitive wrenches `(n ± mu t, r x (n ± mu t) / rho)`, the same
//!   set whose inner radius is the L1 epsilon. Zero when the hull is flat.
//! - **Smallest singular value** of the grasp matrix `G` (Li and Sastry 1988; Roa and Suárez
//!   2015's survey, "Q_MSV"): `G` maps contact forces in each contact's frame to the object
//!   wrench; its columns are `(t, r x t / rho)` and `(n, r x n / rho)` for a frictional contact,
//!   `(n, r x n / rho)` for a frictionless one (eq. 3's contact matrix `W`, torques over `rho`).
//!   How far the grasp is from a singular configuration; 0 when `G` has rank below 3.
//! - **Isotropy index** (Kim et al. 2004; the survey's "Q_IG"): the smallest singular value over
//!   the largest, in `[0, 1]`: 1 when every wrench direction costs the same.
//!
//! Torques are divided by `rho` (the largest distance from the center to a vertex), so all three
//! are scale-free, and they are invariant under rigid motion (a rotation acts orthogonally on the
//! force part) and relabelling the contacts (a permutation of the columns or points).

use crate::epsilon::{supporting_planes, FACET_TOL};
use crate::wrench::Wrench;
use crate::Grasp;
use polygrasp_geometry::{cross, na};

/// The metrics of one grasp (in JSON, feature `serde`: `volume`, `min_singular_value`,
/// `isotropy`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Metrics {
    /// Volume of the grasp wrench space (the hull of the primitive wrenches, torques over rho).
    pub volume: f64,
    /// Smallest singular value of the grasp matrix.
    pub min_singular_value: f64,
    /// Smallest singular value over the largest.
    pub isotropy: f64,
}

/// The metrics of `grasp` (see the module's doc).
///
/// ```
/// use polygrasp_closure::metrics::metrics;
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
/// // Two frictional fingers facing each other across the unit square: G G^T = diag(2, 2, 1).
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.5, 0.5), Contact::frictional(2, 0.5, 0.5)]).unwrap();
/// let m = metrics(&g);
/// assert!((m.min_singular_value - 1.0).abs() < 1e-12);
/// assert!((m.isotropy - 0.5f64.sqrt()).abs() < 1e-12);
/// ```
pub fn metrics(grasp: &Grasp) -> Metrics {
    let rho = grasp.rho();
    let mut gram = na::Matrix3::<f64>::zeros();
    for c in grasp.contacts() {
        let r = c.r;
        let mut column = |f: &polygrasp_geometry::Vector| {
            let w = Wrench::new(f.x, f.y, cross(&r, f) / rho);
            gram += w * w.transpose();
        };
        column(&c.normal);
        if c.model.is_frictional() {
            column(&c.tangent);
        }
    }
    let eig = na::SymmetricEigen::new(gram).eigenvalues;
    let largest = eig.iter().copied().fold(0.0, f64::max).max(0.0).sqrt();
    let smallest = eig
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(0.0)
        .sqrt();
    // Rank below 3 up to rounding.
    let smallest = if smallest <= 1e-12 * largest {
        0.0
    } else {
        smallest
    };
    Metrics {
        volume: hull_volume(grasp.primitive_wrenches().as_slice()),
        min_singular_value: smallest,
        isotropy: if largest > 0.0 {
            smallest / largest
        } else {
            0.0
        },
    }
}

/// The volume of the convex hull of `points`: each facet (a supporting plane of
/// [`supporting_planes`], its points ordered around their middle) contributes the pyramid from
/// an interior point, `area h / 3`. Zero for fewer than four points or a flat hull.
///
/// ```
/// use polygrasp_closure::metrics::hull_volume;
/// use polygrasp_closure::Wrench;
/// let mut cube = Vec::new();
/// for x in [-1.0, 1.0] { for y in [-1.0, 1.0] { for z in [-1.0, 1.0] { cube.push(Wrench::new(x, y, z)); } } }
/// assert!((hull_volume(&cube) - 8.0).abs() < 1e-12);
/// ```
pub fn hull_volume(points: &[Wrench]) -> f64 {
    let mut planes: Vec<(Wrench, f64)> = Vec::new();
    let solid = supporting_planes(points, |p| {
        // Each facet once: planes through different triples of one facet coincide.
        if !planes
            .iter()
            .any(|(n, h)| (n - p.normal).norm() < 1e-9 && (h - p.offset).abs() < 1e-9)
        {
            planes.push((p.normal, p.offset));
        }
    });
    if !solid || planes.is_empty() {
        return 0.0;
    }
    let inside = points.iter().fold(Wrench::zeros(), |a, p| a + p) / points.len() as f64;
    let scale = points.iter().map(|p| p.norm()).fold(0.0, f64::max);
    let mut volume = 0.0;
    for (u, h) in planes {
        let on: Vec<&Wrench> = points
            .iter()
            .filter(|p| (u.dot(p) - h).abs() <= FACET_TOL * scale * 10.0)
            .collect();
        if on.len() < 3 {
            continue;
        }
        // A basis of the plane, and the facet's points in angular order about their middle.
        let e1 = if u.x.abs() < 0.9 {
            Wrench::x().cross(&u)
        } else {
            Wrench::y().cross(&u)
        }
        .normalize();
        let e2 = u.cross(&e1);
        let mid = on.iter().fold(Wrench::zeros(), |a, p| a + *p) / on.len() as f64;
        let mut flat: Vec<(f64, f64)> = on
            .iter()
            .map(|p| {
                let d = *p - mid;
                (d.dot(&e1), d.dot(&e2))
            })
            .collect();
        flat.sort_by(|a, b| a.1.atan2(a.0).total_cmp(&b.1.atan2(b.0)));
        let area = 0.5
            * (0..flat.len())
                .map(|i| {
                    let (a, b) = (flat[i], flat[(i + 1) % flat.len()]);
                    a.0 * b.1 - a.1 * b.0
                })
                .sum::<f64>()
                .abs();
        volume += area * (h - u.dot(&inside)) / 3.0;
    }
    volume
}
