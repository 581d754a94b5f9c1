//! A nonnegative combination of multi-affine functions that is positive on a whole box, from
//! their values at the box's corners: the value of a small matrix game, by the simplex method.
//!
//! A pair of primitive wrenches has closure's sign condition at a point when some determinant
//! `det(w_j, w_k, w_l)` is positive there ([`crate::certify`]). One `l` positive at every corner
//! proves it on the box; but where the positive `l` changes inside the box (two fingers' rays
//! nearly opposite along one line, a determinant crossing zero as another rises), no single `l`
//! does, while a combination `sum_l lambda_l det_l` with `lambda >= 0` may: it is multi-affine
//! too, so positive at every corner means positive on the box, and where it is positive some
//! `det_l` is. Finding `lambda` is the matrix game `max_lambda min_corner (D lambda)`, a linear
//! program of at most 32 corners and 8 columns, solved here by its dual in a dense tableau
//! (Bland's rule, so it cannot cycle). The weights found are checked on the corners as given, so
//! the simplex's rounding can only lose a certificate, never make a false one.

/// Nonnegative weights over the columns of `d` (`rows x cols`, row-major) with `d lambda >
/// margin` in every row, if the game's value allows it; the weights sum to 1.
///
/// ```
/// use polygrasp_region::combination::positive_combination;
/// // Two functions that swap sign between two corners; their sum is 0.2 at both.
/// let lambda = positive_combination(&[-0.9, 1.1, 1.1, -0.9], 2, 2, 1e-9).unwrap();
/// assert!((lambda[0] - 0.5).abs() < 1e-12);
/// ```
pub fn positive_combination(d: &[f64], rows: usize, cols: usize, margin: f64) -> Option<Vec<f64>> {
    debug_assert_eq!(d.len(), rows * cols);
    if rows == 0 || cols == 0 {
        return None;
    }
    // Shift every payoff to at least 1 (the value moves by the shift, the strategies do not):
    // then `min 1.y s.t. D' y >= 1, y >= 0` has value 1/v', and its dual, `max 1.x s.t.
    // D'^T x <= 1, x >= 0`, starts feasible at x = 0 with the slacks as basis.
    let shift = 1.0 - d.iter().copied().fold(f64::INFINITY, f64::min);
    let width = rows + cols + 1;
    // Tableau: one row per column of `d` (a constraint of the dual), then the objective.
    let mut t = vec![0.0; (cols + 1) * width];
    for j in 0..cols {
        for i in 0..rows {
            t[j * width + i] = d[i * cols + j] + shift;
        }
        t[j * width + rows + j] = 1.0;
        t[j * width + width - 1] = 1.0;
    }
    let obj = cols * width;
    for i in 0..rows {
        t[obj + i] = -1.0;
    }
    let mut basis: Vec<usize> = (rows..rows + cols).collect();
    for _ in 0..64 * (rows + cols) {
        // Bland: the first variable of negative reduced cost enters.
        let Some(enter) = (0..rows + cols).find(|&v| t[obj + v] < -1e-12) else {
            break;
        };
        // The ratio test, ties to the smallest basic variable.
        let mut leave: Option<(usize, f64)> = None;
        for r in 0..cols {
            let a = t[r * width + enter];
            if a > 1e-12 {
                let ratio = t[r * width + width - 1] / a;
                let better = match leave {
                    None => true,
                    Some((l, best)) => {
                        ratio < best - 1e-15 || (ratio <= best + 1e-15 && basis[r] < basis[l])
                    }
                };
                if better {
                    leave = Some((r, ratio));
                }
            }
        }
        let (r, _) = leave?; // unbounded: cannot happen with positive payoffs
        let pivot = t[r * width + enter];
        for v in 0..width {
            t[r * width + v] /= pivot;
        }
        for q in 0..=cols {
            if q != r {
                let f = t[q * width + enter];
                if f != 0.0 {
                    for v in 0..width {
                        t[q * width + v] -= f * t[r * width + v];
                    }
                }
            }
        }
        basis[r] = enter;
    }
    // The primal solution: the reduced costs of the slacks.
    let y: Vec<f64> = (0..cols).map(|j| t[obj + rows + j].max(0.0)).collect();
    let total: f64 = y.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return None;
    }
    let lambda: Vec<f64> = y.iter().map(|v| v / total).collect();
    // Checked on the values as given.
    let holds = (0..rows).all(|i| {
        let v: f64 = (0..cols).map(|j| d[i * cols + j] * lambda[j]).sum();
        v > margin
    });
    holds.then_some(lambda)
}

#[cfg(test)]
mod tests {
    use super::positive_combination;

    #[test]
    fn two_determinants_that_swap_sign_across_the_box_combine() {
        // Rows are corners: column 0 is g + 0.1, column 1 is -g + 0.1, g from -1 to 1.
        let d = [-0.9, 1.1, 1.1, -0.9];
        let lambda = positive_combination(&d, 2, 2, 1e-9).expect("their sum is 0.2 everywhere");
        assert!(
            (lambda[0] - 0.5).abs() < 1e-12 && (lambda[1] - 0.5).abs() < 1e-12,
            "{lambda:?}"
        );
        // No combination when some corner is negative in every column.
        assert!(positive_combination(&[-1.0, -0.5, 1.0, 2.0], 2, 2, 1e-9).is_none());
        // The game's value is 0: refused at any positive margin.
        assert!(positive_combination(&[-1.0, 1.0, 1.0, -1.0], 2, 2, 1e-9).is_none());
    }

    #[test]
    fn the_weights_reach_the_games_value_on_random_games() {
        // Against a grid over the simplex of three columns: the weights found are at least as
        // good as the grid's best, less its resolution.
        let mut seed = 7u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..200 {
            let (rows, cols) = (8, 3);
            let d: Vec<f64> = (0..rows * cols).map(|_| next()).collect();
            let value = |l: &[f64]| {
                (0..rows)
                    .map(|i| (0..cols).map(|j| d[i * cols + j] * l[j]).sum::<f64>())
                    .fold(f64::INFINITY, f64::min)
            };
            let mut grid_best = f64::NEG_INFINITY;
            let n = 200;
            for a in 0..=n {
                for b in 0..=n - a {
                    let l = [
                        a as f64 / n as f64,
                        b as f64 / n as f64,
                        (n - a - b) as f64 / n as f64,
                    ];
                    grid_best = grid_best.max(value(&l));
                }
            }
            match positive_combination(&d, rows, cols, 0.0) {
                Some(l) => assert!(value(&l) >= grid_best - 1e-9, "{l:?} {grid_best}"),
                None => assert!(grid_best <= 1e-9, "{grid_best}"),
            }
        }
    }
}
