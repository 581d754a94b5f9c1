//! The paper's one-term regions along a sliding finger's edge, in every configuration.
//!
//! Each of the paper's regions for a single frictional finger is the set of positions where one
//! internal force — one term of (A.4), the null vector of `[t_f, n_1, n_2, n_3]` — meets eq. (2):
//! eqs. (6)-(7) in general (§3), AE, E'C', BD in §4.1 ((18)-(23), the same as
//! [`crate::segments`] finds from the geometry), cases 1 to 3 of §4.2 ((31)-(33)). Likewise the
//! two-finger grasp of (37) is the null vector of `[t_1, t_2, n_1, n_2]` with the third finger
//! released, and the squeeze of §5 is (39), the null vector of the three normal columns.
//!
//! As the finger slides only its normal column moves, and affinely (its moment changes by
//! `L t x n = L` per unit `s`; the tangential column's moment is constant, `t x t = 0`), so every
//! entry of such a null vector, a 3x3 determinant with at most one moving column, is affine in
//! `s`. The region is then exactly an intersection of half-lines, one per inequality, for either
//! sign of the internal force: at most two intervals, with no sampling.

use crate::sweep::sweep_frame;
use crate::Interval;
use polygrasp_closure::paper::appendix::{a2, a7};
use polygrasp_closure::{ContactModel, Grasp, Wrench};
use polygrasp_geometry::{cross, Point, Vector};

/// One of the paper's single-internal-force regions on the sliding finger's edge.
#[derive(Debug, Clone, PartialEq)]
pub struct TermRegion {
    /// What it is, by the paper's equations (`one term of (A.4), finger 1: (31)`).
    pub name: String,
    /// The open intervals of `s` where that internal force meets eq. (2).
    pub intervals: Vec<Interval>,
}

/// The columns `(contact, tangential)` of a null vector, with its entries affine in `s`.
struct Affine {
    cols: Vec<(usize, bool)>,
    at0: [f64; 4],
    slope: [f64; 4],
}

/// A column of `W` in the frame `(origin, scale)`.
fn column(g: &Grasp, contact: usize, tangential: bool, (origin, scale): (Point, f64)) -> Wrench {
    let c = &g.contacts()[contact];
    let f = if tangential { c.tangent } else { c.normal };
    Wrench::new(f.x, f.y, cross(&(c.point - origin), &f) / scale)
}

/// The (A.2) null vector of four columns, as affine functions of the sliding finger's `s`.
fn affine(g: &mut Grasp, finger: usize, cols: [(usize, bool); 4]) -> Affine {
    let frame = sweep_frame(g, finger);
    let eval = |g: &Grasp| {
        let w = cols.map(|(c, t)| column(g, c, t, frame));
        a2([&w[0], &w[1], &w[2], &w[3]])
    };
    g.move_contact(finger, 0.0);
    let at0 = eval(g);
    g.move_contact(finger, 1.0);
    let at1 = eval(g);
    let slope = [0, 1, 2, 3].map(|i| at1[i] - at0[i]);
    Affine {
        cols: cols.to_vec(),
        at0,
        slope,
    }
}

/// Where `lo < s < hi` makes every `alpha + beta s > 0`; bounds that meet to within `1e-12`
/// (a single point where two inequalities vanish together, left a rounding-wide sliver) give none.
fn half_lines(rows: &[(f64, f64)]) -> Option<Interval> {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for &(alpha, beta) in rows {
        if beta == 0.0 {
            if alpha <= 0.0 {
                return None;
            }
        } else if beta > 0.0 {
            lo = lo.max(-alpha / beta);
        } else {
            hi = hi.min(-alpha / beta);
        }
    }
    (hi > lo + 1e-12).then_some(Interval { lo, hi })
}

/// The set of `s` where the affine null vector (either sign) has `a > 0` at its normal columns and
/// `|d| < mu a` at its tangential ones.
fn region(g: &Grasp, v: &Affine) -> Vec<Interval> {
    let mut out = Vec::new();
    for sign in [1.0, -1.0] {
        let mut rows = Vec::new();
        for (i, &(c, tangential)) in v.cols.iter().enumerate() {
            let (a0, a1) = (sign * v.at0[i], sign * v.slope[i]);
            if !tangential {
                rows.push((a0, a1));
                if let ContactModel::Frictional { mu } = g.contacts()[c].model {
                    if let Some(j) = v.cols.iter().position(|&(cc, t)| cc == c && t) {
                        let (d0, d1) = (sign * v.at0[j], sign * v.slope[j]);
                        rows.push((mu * a0 - d0, mu * a1 - d1));
                        rows.push((mu * a0 + d0, mu * a1 + d1));
                    }
                }
            }
        }
        out.extend(half_lines(&rows));
    }
    out.sort_by(|a, b| a.lo.total_cmp(&b.lo));
    out
}

/// The paper's one-internal-force regions for finger `finger` sliding on its edge (with the model
/// it has in `g`): one per frictional finger (a term of (A.4)), the two-finger grasp (37) when
/// two other fingers are frictional, and the normal squeeze (39) when all three normals are
/// parallel.
pub fn term_regions(g: &Grasp, finger: usize, all_parallel: bool) -> Vec<TermRegion> {
    let m = g.contacts().len();
    if m != 3 {
        return Vec::new();
    }
    let mut g = g.clone();
    let mut out = Vec::new();
    let frictional: Vec<usize> = (0..3)
        .filter(|&f| g.contacts()[f].model.is_frictional())
        .collect();
    for &f in &frictional {
        let v = affine(
            &mut g,
            finger,
            [(f, true), (0, false), (1, false), (2, false)],
        );
        out.push(TermRegion {
            name: format!("one term of (A.4), finger {} frictional", f + 1),
            intervals: region(&g, &v),
        });
    }
    // The two-finger grasp (37): two frictional fingers hold alone, the third released. When
    // the sliding finger is not one of them the region is the whole edge or nothing.
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        if frictional.contains(&i) && frictional.contains(&j) {
            let v = affine(
                &mut g,
                finger,
                [(i, true), (j, true), (i, false), (j, false)],
            );
            out.push(TermRegion {
                name: format!("two-finger grasp (37), fingers {} and {}", i + 1, j + 1),
                intervals: region(&g, &v),
            });
        }
    }
    if all_parallel && frictional.len() >= 2 {
        // (39) by (A.7): the normal columns, all along one direction nu, are the planar vectors
        // (n_i . nu, m_i); their null vector is the normal internal force with d = 0 (k_2 = 0 in
        // (41)). Closure also needs the tangential columns to reach F_x and M_z: two frictional
        // fingers, as (40) shows.
        let nu = g.contacts()[0].normal;
        let (origin, scale) = sweep_frame(&g, finger);
        let planar = |g: &Grasp| {
            let u: Vec<Vector> = (0..3)
                .map(|i| {
                    let c = &g.contacts()[i];
                    Vector::new(
                        c.normal.dot(&nu),
                        cross(&(c.point - origin), &c.normal) / scale,
                    )
                })
                .collect();
            a7([&u[0], &u[1], &u[2]])
        };
        g.move_contact(finger, 0.0);
        let at0 = planar(&g);
        g.move_contact(finger, 1.0);
        let at1 = planar(&g);
        let mut intervals = Vec::new();
        for sign in [1.0, -1.0] {
            let rows: Vec<(f64, f64)> = (0..3)
                .map(|i| (sign * at0[i], sign * (at1[i] - at0[i])))
                .collect();
            intervals.extend(half_lines(&rows));
        }
        out.push(TermRegion {
            name: "squeeze of §5, (39) with (41) at k_2 = 0".to_string(),
            intervals,
        });
    }
    out
}
