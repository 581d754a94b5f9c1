//! Is an open polyhedral cone `{k in R^D : g_i . k > 0 for all i}` non-empty, and how deep?
//!
//! The margin is `max over unit k of min_i (g_i / |g_i|) . k`: positive exactly when the cone is
//! non-empty. On the sphere the optimum has a set of active constraints that are equal there
//! (KKT): one (`k = g_i`), two (in `D = 2` perpendicular to `g_i - g_j`; in `D = 3` the bisector
//! `g_i + g_j`) or three (`D = 3`, `k` along `(g_i - g_j) x (g_i - g_l)`). Evaluating every
//! such candidate finds it exactly, with no linear programme, for the one to three parameters of
//! the paper's families of internal forces.

/// The most rows [`best_margin`] takes: three frictional contacts give nine.
pub const MAX_ROWS: usize = 12;

/// The best margin and a unit `k` attaining it, for rows `g` of dimension `dim` (1 to 3; unused
/// trailing entries ignored). Rows of zero length make the margin at most 0. Allocation-free.
///
/// # Panics
/// If there are more than [`MAX_ROWS`] rows.
pub fn best_margin(g: &[[f64; 3]], dim: usize) -> (f64, [f64; 3]) {
    assert!(g.len() <= MAX_ROWS, "at most {MAX_ROWS} rows");
    let mut unit = [[0.0; 3]; MAX_ROWS];
    for (u, r) in unit.iter_mut().zip(g) {
        let mut r = *r;
        for x in r.iter_mut().skip(dim) {
            *x = 0.0;
        }
        let n = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
        if n > 0.0 {
            *u = [r[0] / n, r[1] / n, r[2] / n];
        }
    }
    let unit = &unit[..g.len()];
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut best = (f64::NEG_INFINITY, [0.0; 3]);
    let mut consider = |k: [f64; 3]| {
        let n = dot(&k, &k).sqrt();
        if n > 1e-300 {
            let k = [k[0] / n, k[1] / n, k[2] / n];
            // The running minimum; a candidate that cannot beat the best is dropped early.
            let mut s = f64::INFINITY;
            for u in unit {
                s = s.min(dot(u, &k));
                if s <= best.0 {
                    return;
                }
            }
            best = (s, k);
        }
    };
    match dim {
        1 => {
            consider([1.0, 0.0, 0.0]);
            consider([-1.0, 0.0, 0.0]);
        }
        2 | 3 => {
            for u in unit {
                consider(*u);
            }
            for (i, a) in unit.iter().enumerate() {
                for b in &unit[i + 1..] {
                    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
                    if dim == 2 {
                        consider([-d[1], d[0], 0.0]);
                        consider([d[1], -d[0], 0.0]);
                    } else {
                        consider([a[0] + b[0], a[1] + b[1], a[2] + b[2]]);
                    }
                }
            }
            if dim == 3 {
                for (i, a) in unit.iter().enumerate() {
                    for (j, b) in unit.iter().enumerate().skip(i + 1) {
                        for c in &unit[j + 1..] {
                            let d1 = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
                            let d2 = [a[0] - c[0], a[1] - c[1], a[2] - c[2]];
                            let x = [
                                d1[1] * d2[2] - d1[2] * d2[1],
                                d1[2] * d2[0] - d1[0] * d2[2],
                                d1[0] * d2[1] - d1[1] * d2[0],
                            ];
                            consider(x);
                            consider([-x[0], -x[1], -x[2]]);
                        }
                    }
                }
            }
        }
        _ => {}
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_positive_quadrant_is_open_and_its_depth_is_known() {
        // k1 > 0 and k2 > 0: the best direction is the diagonal, margin 1/sqrt(2).
        let (m, k) = best_margin(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], 2);
        assert!((m - 0.5f64.sqrt()).abs() < 1e-15);
        assert!((k[0] - k[1]).abs() < 1e-15);
        // Adding k1 < k2 ... and k2 < k1 leaves only the diagonal's closure: margin 0.
        let (m, _) = best_margin(
            &[
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [1.0, -1.0, 0.0],
                [-1.0, 1.0, 0.0],
            ],
            2,
        );
        assert!(m.abs() < 1e-15);
    }

    #[test]
    fn the_positive_octant_has_depth_one_over_root_three() {
        let g = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let (m, _) = best_margin(&g, 3);
        assert!((m - 1.0 / 3f64.sqrt()).abs() < 1e-15);
        // With k1 + k2 + k3 < 0 as well, nothing is left.
        let mut h = g.to_vec();
        h.push([-1.0, -1.0, -1.0]);
        assert!(best_margin(&h, 3).0 < 0.0);
    }

    #[test]
    fn one_parameter_takes_either_sign() {
        assert_eq!(best_margin(&[[-2.0, 0.0, 0.0], [-1.0, 0.0, 0.0]], 1).0, 1.0);
        assert_eq!(best_margin(&[[-2.0, 0.0, 0.0], [1.0, 0.0, 0.0]], 1).0, -1.0);
    }
}
