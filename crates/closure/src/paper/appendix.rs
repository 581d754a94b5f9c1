//! Appendix A of the paper: null spaces of wide matrices in closed form.
//!
//! - (A.2) for `[v1 v2 v3 v4] x = 0`: `x = k [(v3 x v2).v4, (v1 x v3).v4, (v2 x v1).v4,
//!   (v1 x v2).v3]`, Laplace's expansion of `det[v_i v1 v2 v3 v4]`.
//! - (A.4) for `[v1 .. v6]` (the tangent columns `v1..v3`, the normal ones `v4..v6`): three null
//!   vectors, each with two of `x1, x2, x3` zero, from (A.2) on `[v_i, v4, v5, v6]`.
//! - (A.5) the same with two of `x4, x5, x6` zero, from (A.2) on `[v1, v2, v3, v_j]`.
//! - (A.7) for `[u1 u2 u3] x = 0` in the plane: `x = k [u2 x u3, u3 x u1, u1 x u2]`.
//!
//! Misprints of the printed text, confirmed here against numerical null spaces (tests below):
//! the second and third terms of (A.4) as printed are exactly minus the (A.2) derivation (an
//! overall sign, harmless: `k` takes either sign), but the first term has two misprints: its
//! tangential entry reads `(v3 x v2) . v6` for `(v4 x v5) . v6`, and its first normal entry
//! `(v6 x v3) . v1` for `(v6 x v5) . v1`. Eq. (5), which copies the first term, repeats `w3` in the
//! same places where `w5` is meant (DESIGN §4). [`a4_term`] implements the derivation.

use crate::wrench::Wrench;
use polygrasp_geometry::{cross, Vector};

/// `(a x b) . c`, the determinant `det[a b c]`.
#[inline]
pub fn det3(a: &Wrench, b: &Wrench, c: &Wrench) -> f64 {
    a.cross(b).dot(c)
}

/// (A.2): a null vector of `[v1 v2 v3 v4]`; zero when the four columns have rank below 3.
pub fn a2(v: [&Wrench; 4]) -> [f64; 4] {
    let [v1, v2, v3, v4] = v;
    [
        det3(v3, v2, v4),
        det3(v1, v3, v4),
        det3(v2, v1, v4),
        det3(v1, v2, v3),
    ]
}

/// The `i`-th term of (A.4) (`i` in 0..3): the null vector of `[t_i, n1, n2, n3]` by (A.2),
/// returned as `(d_i, [a_1, a_2, a_3])`; the other tangential entries are zero.
pub fn a4_term(t_i: &Wrench, n: [&Wrench; 3]) -> (f64, [f64; 3]) {
    let x = a2([t_i, n[0], n[1], n[2]]);
    (x[0], [x[1], x[2], x[3]])
}

/// The `j`-th term of (A.5): the null vector of `[t1, t2, t3, n_j]` by (A.2), as
/// `([d_1, d_2, d_3], a_j)`; the other normal entries are zero.
pub fn a5_term(t: [&Wrench; 3], n_j: &Wrench) -> ([f64; 3], f64) {
    let x = a2([t[0], t[1], t[2], n_j]);
    ([x[0], x[1], x[2]], x[3])
}

/// (A.7): a null vector of the planar `[u1 u2 u3]`.
pub fn a7(u: [&Vector; 3]) -> [f64; 3] {
    [cross(u[1], u[2]), cross(u[2], u[0]), cross(u[0], u[1])]
}

#[cfg(test)]
mod tests {
    use super::*;
    use polygrasp_geometry::na::{DMatrix, Matrix3x4};

    /// A small deterministic generator, so the tests need no extra crate.
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    fn random(seed: &mut u64) -> Wrench {
        Wrench::new(lcg(seed), lcg(seed), lcg(seed))
    }

    /// The null space of `m` by SVD: the right singular vectors of the zero singular values.
    fn svd_null(m: DMatrix<f64>) -> Vec<Vec<f64>> {
        let cols = m.ncols();
        let svd = (m.transpose() * &m).symmetric_eigen();
        (0..cols)
            .filter(|&i| svd.eigenvalues[i].abs() < 1e-10)
            .map(|i| svd.eigenvectors.column(i).iter().copied().collect())
            .collect()
    }

    /// The component of `x` outside the span of `basis` (orthonormal).
    fn residual(x: &[f64], basis: &[Vec<f64>]) -> f64 {
        let mut r: Vec<f64> = x.to_vec();
        for b in basis {
            let p: f64 = x.iter().zip(b).map(|(a, c)| a * c).sum();
            for (ri, bi) in r.iter_mut().zip(b) {
                *ri -= p * bi;
            }
        }
        r.iter().map(|v| v * v).sum::<f64>().sqrt()
    }

    #[test]
    fn a2_spans_the_null_space_found_by_svd() {
        let mut seed = 7;
        for _ in 0..500 {
            let v = [
                random(&mut seed),
                random(&mut seed),
                random(&mut seed),
                random(&mut seed),
            ];
            let x = a2([&v[0], &v[1], &v[2], &v[3]]);
            let m = Matrix3x4::from_columns(&v);
            let null = svd_null(DMatrix::from_iterator(3, 4, m.iter().copied()));
            assert_eq!(null.len(), 1);
            let norm = x.iter().map(|a| a * a).sum::<f64>().sqrt();
            assert!(residual(&x, &null) < 1e-10 * norm.max(1.0), "{x:?}");
        }
    }

    #[test]
    fn a4_and_a5_terms_are_null_vectors_of_the_contact_matrix() {
        let mut seed = 11;
        for _ in 0..300 {
            let t: Vec<Wrench> = (0..3).map(|_| random(&mut seed)).collect();
            let n: Vec<Wrench> = (0..3).map(|_| random(&mut seed)).collect();
            let cols: Vec<Wrench> = t.iter().chain(&n).copied().collect();
            let w = DMatrix::from_iterator(3, 6, cols.iter().flat_map(|c| c.iter().copied()));
            let null = svd_null(w.clone());
            assert_eq!(null.len(), 3);
            for i in 0..3 {
                let (d, a) = a4_term(&t[i], [&n[0], &n[1], &n[2]]);
                let mut x = vec![0.0; 6];
                x[i] = d;
                x[3..].copy_from_slice(&a);
                assert!(residual(&x, &null) < 1e-10, "A.4 term {i}");
                let (d, a) = a5_term([&t[0], &t[1], &t[2]], &n[i]);
                let mut x = vec![0.0; 6];
                x[..3].copy_from_slice(&d);
                x[3 + i] = a;
                assert!(residual(&x, &null) < 1e-10, "A.5 term {i}");
            }
        }
    }

    #[test]
    fn the_printed_a4_corrected_is_minus_the_derivation() {
        let mut seed = 13;
        for _ in 0..100 {
            let v: Vec<Wrench> = (0..6).map(|_| random(&mut seed)).collect();
            let n = [&v[3], &v[4], &v[5]];
            // (A.4) as printed, with (v3 x v2).v6 -> (v4 x v5).v6 and (v6 x v3).v1 -> (v6 x v5).v1
            // in the first term; the other two terms as printed.
            for i in 0..3 {
                let printed_d = det3(&v[3], &v[4], &v[5]);
                let printed_a = [
                    det3(&v[5], &v[4], &v[i]),
                    det3(&v[3], &v[5], &v[i]),
                    det3(&v[4], &v[3], &v[i]),
                ];
                let (d, a) = a4_term(&v[i], n);
                assert!((printed_d + d).abs() < 1e-14);
                for k in 0..3 {
                    assert!((printed_a[k] + a[k]).abs() < 1e-14, "term {i}, entry {k}");
                }
            }
            // The misprinted first entries differ.
            assert!((det3(&v[2], &v[1], &v[5]) + a4_term(&v[0], n).0).abs() > 1e-6);
        }
    }

    #[test]
    fn a7_is_the_planar_null_vector() {
        let mut seed = 5;
        for _ in 0..100 {
            let u: Vec<Vector> = (0..3)
                .map(|_| Vector::new(lcg(&mut seed), lcg(&mut seed)))
                .collect();
            let x = a7([&u[0], &u[1], &u[2]]);
            let s = u[0] * x[0] + u[1] * x[1] + u[2] * x[2];
            assert!(s.norm() < 1e-14);
        }
    }
}
