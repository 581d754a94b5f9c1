//! Contact forces that apply a wrench, by the paper's Lemma (eq. 4, proof P0-P2), and the
//! minimum-squeeze forces for comparison.
//!
//! The general solution is `x = x_p + k x_h` (eq. 4): `x_p` solves eq. (3.a) with all but three
//! of the `d_i, a_i` set to zero (the proof's particular solution, on the best-conditioned three
//! columns of `W`), `x_h` is an internal force with `a_hi > 0`, `|d_hi| < mu_i a_hi` (the witness
//! of [`paper_check`]). With `delta_i = mu_i a_hi - |d_hi|`, any
//! `k > max_i (|d_pi| - mu_i a_pi) / delta_i` meets friction (P2; P0's right side is
//! `mu (a_pi + k a_hi)`, misprinted `k d_hi`), and `k > max_i -a_pi / a_hi` keeps every finger
//! pushing, frictionless ones included.

use crate::hull::{Verdict, HULL_TOL};
use crate::paper::appendix::det3;
use crate::paper::paper_check;
use crate::wrench::Wrench;
use crate::{ContactModel, Grasp};
use polygrasp_geometry::na::{DMatrix, DVector};
use polygrasp_geometry::Fixed;
use thiserror::Error;

/// Why no contact forces were found.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ForcesError {
    /// Without closure the Lemma does not apply; the wrench named cannot be applied at all.
    #[error("the grasp has no closure: no contact forces can apply the wrench ({}, {}, {}) or any positive multiple of it", Fixed(*.fx, 6), Fixed(*.fy, 6), Fixed(*.mz, 6))]
    NoClosure {
        /// Force x of an unreachable wrench.
        fx: f64,
        /// Force y.
        fy: f64,
        /// Moment about the center.
        mz: f64,
    },
    /// The grasp is exactly on the boundary of closure (no closure; closure after an
    /// arbitrarily small move).
    #[error("the grasp is at the boundary of closure: contact forces would be unbounded")]
    Boundary,
    /// The grasp has closure (decided exactly on the input), by a margin below the rounding of
    /// floating point: the paper's internal force, and so the forces, cannot be computed.
    #[error("the grasp has closure, but by a margin below floating-point rounding: the contact forces that hold it are too large to compute")]
    BelowRounding,
    /// A wrench component is not finite.
    #[error("the wrench has a component that is not a finite number")]
    NonFinite,
    /// The Lemma here takes its internal force from the paper's test: two or three contacts.
    #[error("contact forces cover grasps of two or three contacts, the grasp has {found}")]
    ContactCount {
        /// How many contacts there are.
        found: usize,
    },
}

/// Normal and tangential components per contact (`d` is 0 at frictionless ones).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactForces {
    /// `a_i`, normal components.
    pub normal: Vec<f64>,
    /// `d_i`, tangential components.
    pub tangential: Vec<f64>,
}

/// The Lemma's solution and the minimum-squeeze one.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcesReport {
    /// `x_p`, the particular solution.
    pub particular: ContactForces,
    /// `x_h`, the internal force (largest `a_h` 1).
    pub homogeneous: ContactForces,
    /// The Lemma's bound (at least 0): any `k` above it works.
    pub k_min: f64,
    /// The `k` chosen: `k_min` plus a tenth of `max(1, |k_min|)`, strictly inside.
    pub k: f64,
    /// `x_p + k x_h`.
    pub forces: ContactForces,
    /// The wrench these forces apply, `(F_x, F_y, M_z)` about the center.
    pub wrench: [f64; 3],
    /// The forces with the smallest largest normal force (friction cones closed).
    pub min_squeeze: ContactForces,
}

/// The columns of eq. (3) and where each contact's `a` and `d` sit.
fn columns(grasp: &Grasp) -> (Vec<Wrench>, Vec<(usize, Option<usize>)>) {
    let rho = grasp.rho();
    let mut cols = Vec::new();
    let mut at = Vec::new();
    for c in grasp.contacts() {
        let a = cols.len();
        cols.push(Wrench::new(
            c.normal.x,
            c.normal.y,
            c.moment(&c.normal) / rho,
        ));
        let d = c.model.is_frictional().then(|| {
            cols.push(Wrench::new(
                c.tangent.x,
                c.tangent.y,
                c.moment(&c.tangent) / rho,
            ));
            a + 1
        });
        at.push((a, d));
    }
    (cols, at)
}

fn split(x: &[f64], at: &[(usize, Option<usize>)]) -> ContactForces {
    ContactForces {
        normal: at.iter().map(|(a, _)| x[*a]).collect(),
        tangential: at.iter().map(|(_, d)| d.map_or(0.0, |d| x[d])).collect(),
    }
}

/// A wrench that no contact forces of a grasp without closure can apply: one on the far side of
/// a plane through the origin that has every primitive wrench on its closed near side.
fn unreachable_wrench(grasp: &Grasp) -> Option<Wrench> {
    let unit = grasp.primitive_wrenches().normalized();
    let w = unit.as_slice();
    for j in 0..w.len() {
        for k in j + 1..w.len() {
            let c = w[j].cross(&w[k]);
            if c.norm() < 1e-9 {
                continue;
            }
            let c = c / c.norm();
            let dots: Vec<f64> = w.iter().map(|x| c.dot(x)).collect();
            if dots.iter().all(|&d| d <= 1e-12) {
                return Some(c);
            }
            if dots.iter().all(|&d| d >= -1e-12) {
                return Some(-c);
            }
        }
    }
    // Rank below 3 or fewer than four wrenches: anything off their span.
    (w.len() < 3).then(Wrench::z)
}

/// Contact forces that apply `wrench = (F_x, F_y, M_z)` (moment about the grasp's center) by the
/// Lemma, with the minimum-squeeze forces beside them.
pub fn contact_forces(grasp: &Grasp, wrench: [f64; 3]) -> Result<ForcesReport, ForcesError> {
    if wrench.iter().any(|v| !v.is_finite()) {
        return Err(ForcesError::NonFinite);
    }
    let found = grasp.contacts().len();
    if !(2..=3).contains(&found) {
        return Err(ForcesError::ContactCount { found });
    }
    let rho = grasp.rho();
    let paper = paper_check(grasp);
    let hull = crate::hull::verdict(grasp, HULL_TOL);
    if hull == Verdict::NoClosure || paper.verdict == Verdict::NoClosure {
        let u = unreachable_wrench(grasp).unwrap_or_else(Wrench::z);
        return Err(ForcesError::NoClosure {
            fx: u.x,
            fy: u.y,
            mz: u.z * rho,
        });
    }
    let witness = match (&paper.witness, paper.verdict, hull) {
        (Some(w), Verdict::Closure, Verdict::Closure) => w.clone(),
        (None, Verdict::Closure, Verdict::Closure) => return Err(ForcesError::BelowRounding),
        _ => return Err(ForcesError::Boundary),
    };
    let (cols, at) = columns(grasp);
    let q = cols.len();
    let target = Wrench::new(wrench[0], wrench[1], wrench[2] / rho);
    // x_p on the best-conditioned three columns, by Cramer's rule.
    let mut best = (0.0, [0, 1, 2]);
    for a in 0..q {
        for b in a + 1..q {
            for c in b + 1..q {
                let d = det3(&cols[a], &cols[b], &cols[c]).abs()
                    / (cols[a].norm() * cols[b].norm() * cols[c].norm());
                if d > best.0 {
                    best = (d, [a, b, c]);
                }
            }
        }
    }
    let [a, b, c] = best.1;
    let d = det3(&cols[a], &cols[b], &cols[c]);
    let mut xp = vec![0.0; q];
    xp[a] = det3(&target, &cols[b], &cols[c]) / d;
    xp[b] = det3(&cols[a], &target, &cols[c]) / d;
    xp[c] = det3(&cols[a], &cols[b], &target) / d;
    let mut xh = vec![0.0; q];
    for (i, &(an, dn)) in at.iter().enumerate() {
        xh[an] = witness[i].0;
        if let Some(dn) = dn {
            xh[dn] = witness[i].1;
        }
    }
    // The Lemma's bound on k (P2), and squeezing at every contact; the Lemma needs k > 0
    // (P1's triangle inequality |d_pi + k d_hi| <= |d_pi| + k |d_hi| holds only for k >= 0).
    let mut k_min = 0.0f64;
    for (i, c) in grasp.contacts().iter().enumerate() {
        let (an, dn) = at[i];
        k_min = k_min.max(-xp[an] / xh[an]);
        if let (ContactModel::Frictional { mu }, Some(dn)) = (c.model, dn) {
            let delta = mu * xh[an] - xh[dn].abs();
            k_min = k_min.max((xp[dn].abs() - mu * xp[an]) / delta);
        }
    }
    let k = k_min + 0.1 * k_min.abs().max(1.0);
    let x: Vec<f64> = xp.iter().zip(&xh).map(|(p, h)| p + k * h).collect();
    let produced = cols
        .iter()
        .zip(&x)
        .fold(Wrench::zeros(), |acc, (col, xi)| acc + col * *xi);
    let basis = null_basis(&cols);
    let min_squeeze = min_squeeze(grasp, &cols, &at, &xp, &basis).unwrap_or_else(|| x.clone());
    Ok(ForcesReport {
        particular: split(&xp, &at),
        homogeneous: split(&xh, &at),
        k_min,
        k,
        forces: split(&x, &at),
        wrench: [produced.x, produced.y, produced.z * rho],
        min_squeeze: split(&min_squeeze, &at),
    })
}

/// A basis of the null space of the columns (each from (A.2) on the best pivots).
fn null_basis(cols: &[Wrench]) -> Vec<Vec<f64>> {
    let q = cols.len();
    let mut best = (0.0, [0, 1, 2]);
    for a in 0..q {
        for b in a + 1..q {
            for c in b + 1..q {
                let d = det3(&cols[a], &cols[b], &cols[c]).abs();
                if d > best.0 {
                    best = (d, [a, b, c]);
                }
            }
        }
    }
    let [a, b, c] = best.1;
    (0..q)
        .filter(|j| ![a, b, c].contains(j))
        .map(|j| {
            let x = crate::paper::appendix::a2([&cols[a], &cols[b], &cols[c], &cols[j]]);
            let mut v = vec![0.0; q];
            v[a] = x[0];
            v[b] = x[1];
            v[c] = x[2];
            v[j] = x[3];
            v
        })
        .collect()
}

/// Minimises the largest normal force `t` over `x = x_p + sum k_j b_j` with `a_i >= 0` and
/// `|d_i| <= mu_i a_i`: a linear programme in at most four unknowns `(k, t)`, solved exactly by
/// enumerating its vertices (every choice of as many active constraints as unknowns).
fn min_squeeze(
    grasp: &Grasp,
    cols: &[Wrench],
    at: &[(usize, Option<usize>)],
    xp: &[f64],
    basis: &[Vec<f64>],
) -> Option<Vec<f64>> {
    let dim = basis.len();
    let n = dim + 1;
    // Constraints g . (k, t) + h >= 0.
    let mut g: Vec<(Vec<f64>, f64)> = Vec::new();
    let lin = |col: usize| -> (Vec<f64>, f64) {
        let mut v: Vec<f64> = basis.iter().map(|b| b[col]).collect();
        v.push(0.0);
        (v, xp[col])
    };
    for (i, c) in grasp.contacts().iter().enumerate() {
        let (an, dn) = at[i];
        let (va, ha) = lin(an);
        g.push((va.clone(), ha));
        let mut top: Vec<f64> = va.iter().map(|x| -x).collect();
        top[dim] = 1.0;
        g.push((top, -ha));
        if let (ContactModel::Frictional { mu }, Some(dn)) = (c.model, dn) {
            let (vd, hd) = lin(dn);
            let plus: Vec<f64> = va.iter().zip(&vd).map(|(x, y)| mu * x - y).collect();
            let minus: Vec<f64> = va.iter().zip(&vd).map(|(x, y)| mu * x + y).collect();
            g.push((plus, mu * ha - hd));
            g.push((minus, mu * ha + hd));
        }
    }
    let m = g.len();
    if m < n {
        return None;
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut pick: Vec<usize> = (0..n).collect();
    loop {
        let a = DMatrix::from_fn(n, n, |r, c| g[pick[r]].0[c]);
        let rhs = DVector::from_fn(n, |r, _| -g[pick[r]].1);
        if let Some(sol) = a.lu().solve(&rhs) {
            let scale = 1.0 + sol.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let ok = g.iter().all(|(v, h)| {
                v.iter().zip(sol.iter()).map(|(x, y)| x * y).sum::<f64>() + h >= -1e-9 * scale
            });
            if ok && best.as_ref().is_none_or(|(t, _)| sol[dim] < *t) {
                best = Some((sol[dim], sol.iter().copied().collect()));
            }
        }
        // Next combination of n out of m.
        let mut i = n;
        loop {
            if i == 0 {
                let (_, kt) = best?;
                let x: Vec<f64> = (0..cols.len())
                    .map(|col| {
                        xp[col] + basis.iter().zip(&kt).map(|(b, k)| b[col] * k).sum::<f64>()
                    })
                    .collect();
                return Some(x);
            }
            i -= 1;
            if pick[i] < m - n + i {
                pick[i] += 1;
                for j in i + 1..n {
                    pick[j] = pick[j - 1] + 1;
                }
                break;
            }
        }
    }
}
