//! The paper's special forms, in the frames it sets at the (modified) normal force focus: the
//! contact matrices of eqs. (15), (29), (38), (40) and their null vectors (16), (30), (39), (41).
//!
//! [`paper_check`](super::paper_check) does not need these (it takes the best-conditioned pivots,
//! which spans the same null space in any frame: a change of moment reference multiplies `W` on
//! the left by an invertible matrix). They are here to check the paper's formulas, and the tests
//! confirm one misprint: eq. (15)'s moment entry for `n_2` reads `r_2y` where the moment of the
//! normal `(1, 0)` at `(0, r_2y)` is `-r_2y`; eq. (16) is consistent only with `-r_2y`.
//!
//! Columns are `[t1, t2, t3, n1, n2, n3]`, rows `(F_x, F_y, M_z)`.

/// The contact matrix of eq. (15) (§4.1), corrected: contacts 1 and 2 at `(0, r_1y)`,
/// `(0, r_2y)` with normals `(1, 0)`, contact 3 at `|r_3| (cos phi, sin phi)`.
pub fn eq15(r1y: f64, r2y: f64, r3: f64, phi: f64) -> [[f64; 6]; 3] {
    let (s, c) = phi.sin_cos();
    [
        [0.0, 0.0, -s, 1.0, 1.0, -c],
        [-1.0, -1.0, c, 0.0, 0.0, -s],
        [0.0, 0.0, r3, -r1y, -r2y, 0.0],
    ]
}

/// The three terms of eq. (16), each `[d_h1, d_h2, d_h3, a_h1, a_h2, a_h3]`.
pub fn eq16(r1y: f64, r2y: f64, r3: f64, phi: f64) -> [[f64; 6]; 3] {
    let (s, c) = phi.sin_cos();
    [
        [(r2y - r1y) * s, 0.0, 0.0, -r2y * c, r1y * c, r1y - r2y],
        [0.0, (r2y - r1y) * s, 0.0, -r2y * c, r1y * c, r1y - r2y],
        [
            0.0,
            0.0,
            (r1y - r2y) * s,
            r3 * s - r2y,
            r1y - r3 * s,
            (r1y - r2y) * c,
        ],
    ]
}

/// The contact matrix of eq. (29) (§4.2): normals 1 and 2 along `-x` and `x`, the focus where the
/// normal lines of contacts 2 and 3 meet (`r_2y = 0`), contact 3 at distance `|r_3|`.
pub fn eq29(r1x: f64, r1y: f64, r2x: f64, r3: f64, phi: f64) -> [[f64; 6]; 3] {
    let (s, c) = phi.sin_cos();
    [
        [0.0, 0.0, c, -1.0, 1.0, -s],
        [1.0, -1.0, s, 0.0, 0.0, c],
        [r1x, -r2x, r3, r1y, 0.0, 0.0],
    ]
}

/// The three terms of eq. (30).
pub fn eq30(r1x: f64, r1y: f64, r2x: f64, r3: f64, phi: f64) -> [[f64; 6]; 3] {
    let (s, c) = phi.sin_cos();
    [
        [-r1y * c, 0.0, 0.0, r1x * c, r1x * c + r1y * s, r1y],
        [0.0, -r1y * c, 0.0, -r2x * c, -r2x * c - r1y * s, -r1y],
        [0.0, 0.0, -r1y * c, r3 * c, r3 * c + r1y, r1y * s],
    ]
}

/// The normal part of eq. (38) (§5): all normals along `y`, the second and third opposite the
/// first, at `x = 0, r_2x, r_3x`.
pub fn eq38(r2x: f64, r3x: f64) -> [[f64; 3]; 3] {
    [[0.0, 0.0, 0.0], [1.0, -1.0, -1.0], [0.0, r2x, r3x]]
}

/// Eq. (39): the normal internal force `k_1 [1, -r_3x / (r_2x - r_3x), r_2x / (r_2x - r_3x)]`.
pub fn eq39(r2x: f64, r3x: f64) -> [f64; 3] {
    [1.0, -r3x / (r2x - r3x), r2x / (r2x - r3x)]
}

/// The tangential part of eq. (40): `[1, -1, -1; -r_1y, r_2y, r_3y]`.
pub fn eq40(r1y: f64, r2y: f64, r3y: f64) -> [[f64; 3]; 2] {
    [[1.0, -1.0, -1.0], [-r1y, r2y, r3y]]
}

/// Eq. (41), by (A.7): `k_2 [r_2y - r_3y, r_1y - r_3y, r_2y - r_1y]`.
pub fn eq41(r1y: f64, r2y: f64, r3y: f64) -> [f64; 3] {
    [r2y - r3y, r1y - r3y, r2y - r1y]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::appendix::a7;
    use polygrasp_geometry::Vector;

    fn apply<const N: usize, const R: usize>(w: &[[f64; N]; R], x: &[f64; N]) -> [f64; R] {
        let mut out = [0.0; R];
        for (o, row) in out.iter_mut().zip(w) {
            *o = row.iter().zip(x).map(|(a, b)| a * b).sum();
        }
        out
    }

    fn grid() -> Vec<(f64, f64, f64, f64)> {
        let mut v = Vec::new();
        for r1 in [0.3, 1.1, -0.7] {
            for r2 in [-0.4, 0.9, -1.3] {
                for r3 in [0.5, 2.0] {
                    for phi in [0.2, 0.7, 1.3] {
                        v.push((r1, r2, r3, phi));
                    }
                }
            }
        }
        v
    }

    #[test]
    fn eq16_spans_null_vectors_of_the_corrected_eq15_and_not_of_the_printed_one() {
        for (r1y, r2y, r3, phi) in grid() {
            let w = eq15(r1y, r2y, r3, phi);
            for term in eq16(r1y, r2y, r3, phi) {
                for v in apply(&w, &term) {
                    assert!(v.abs() < 1e-14, "{v}");
                }
            }
            // As printed, n_2's moment is +r_2y: the first term is then no null vector.
            let mut printed = w;
            printed[2][4] = r2y;
            let m = apply(&printed, &eq16(r1y, r2y, r3, phi)[0])[2];
            assert!((m - 2.0 * r1y * r2y * phi.cos()).abs() < 1e-14 && m.abs() > 1e-3);
        }
    }

    #[test]
    fn eq30_spans_null_vectors_of_eq29() {
        for (r1x, r1y, r3, phi) in grid() {
            for r2x in [-0.8, 0.6] {
                let w = eq29(r1x, r1y, r2x, r3, phi);
                for term in eq30(r1x, r1y, r2x, r3, phi) {
                    for v in apply(&w, &term) {
                        assert!(v.abs() < 1e-14, "{v}");
                    }
                }
            }
        }
    }

    #[test]
    fn eqs_39_and_41_balance_the_all_parallel_grasp() {
        for (a, b, c, _) in grid() {
            if (a - b).abs() > 1e-3 {
                for v in apply(&eq38(a, b), &eq39(a, b)) {
                    assert!(v.abs() < 1e-14);
                }
            }
            let d = eq41(a, b, c);
            for v in apply(&eq40(a, b, c), &d) {
                assert!(v.abs() < 1e-14);
            }
            // (41) is (A.7) on the columns of (40).
            let u = eq40(a, b, c);
            let cols = [0, 1, 2].map(|j| Vector::new(u[0][j], u[1][j]));
            assert_eq!(a7([&cols[0], &cols[1], &cols[2]]), d);
        }
    }
}
