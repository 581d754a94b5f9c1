//! Powers of two read off and written into the bits of an `f64`: scales that cost no square
//! root and whose products and quotients are exact.

/// The exponent `e` of a positive normal `q = f 2^e` (`1 <= f < 2`), read off its bits.
#[inline]
fn exponent(q: f64) -> Option<i64> {
    (q.is_normal() && q > 0.0).then(|| ((q.to_bits() >> 52) & 0x7ff) as i64 - 1023)
}

/// `2^k`, written into the bits, while it is normal.
#[inline]
fn power(k: i64) -> Option<f64> {
    (-1022..=1023)
        .contains(&k)
        .then(|| f64::from_bits(((k + 1023) as u64) << 52))
}

/// `1 / x`, read off the bits when `x` is a normal power of two whose reciprocal is normal (as
/// the scale of the hull test's fast frame is, so that its hot path waits on no division), else
/// divided.
#[inline]
pub(crate) fn reciprocal(x: f64) -> f64 {
    let exact = (x.to_bits() & ((1 << 52) - 1) == 0)
        .then(|| exponent(x).and_then(|e| power(-e)))
        .flatten();
    exact.unwrap_or_else(|| 1.0 / x)
}

/// The smallest `2^k` with `4^k > q`, for `q` positive and normal; else `None`. So
/// `sqrt(q) < 2^k <= 2 sqrt(q)`, and no square root is taken: with `q = f 2^e` (`1 <= f < 2`),
/// `k = floor((e + 2) / 2)` (from -510 to 512: `2^k` and `2^-k` are normal).
#[inline]
pub(crate) fn above_sqrt(q: f64) -> Option<f64> {
    power((exponent(q)? + 2).div_euclid(2))
}

/// The power of two `2^-j` that brings a positive normal `q` into `[1, 4)` (`q 4^-j`), so that a
/// vector of squared length `q` scaled by it has a length in `[1, 2)`; `1` when `q` is not
/// positive and normal.
#[inline]
pub(crate) fn unit_factor(q: f64) -> f64 {
    exponent(q)
        .and_then(|e| power(-e.div_euclid(2)))
        .unwrap_or(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn above_sqrt_is_the_next_power_of_two_past_the_root() {
        for &(q, want) in &[
            (1.0, 2.0),
            (0.999, 1.0),
            (0.25, 1.0),
            (0.2499, 0.5),
            (3.99, 2.0),
            (4.0, 4.0),
            (1e6, 1024.0),
        ] {
            assert_eq!(above_sqrt(q), Some(want), "q = {q}");
        }
        for q in [0.0, -1.0, f64::INFINITY, f64::NAN, 1e-310] {
            assert_eq!(above_sqrt(q), None, "q = {q}");
        }
        // Every normal q in a wide range: sqrt(q) < 2^k <= 2 sqrt(q).
        let mut q = 1e-300;
        while q < 1e300 {
            let k = above_sqrt(q).unwrap();
            assert!(k * k > q && k * k <= 4.0 * q, "q = {q}, 2^k = {k}");
            q *= 1.37;
        }
    }

    #[test]
    fn unit_factor_brings_a_square_into_one_to_four() {
        let mut q = 1e-300;
        while q < 1e300 {
            let f = unit_factor(q);
            let scaled = q * f * f;
            assert!((1.0..4.0).contains(&scaled), "q = {q}: {scaled}");
            assert_eq!(f.to_bits() & ((1 << 52) - 1), 0, "a power of two");
            q *= 1.37;
        }
        for q in [0.0, -1.0, f64::INFINITY, f64::NAN] {
            assert_eq!(unit_factor(q), 1.0, "q = {q}");
        }
    }

    #[test]
    fn reciprocal_is_exact_on_powers_of_two_and_divides_otherwise() {
        for e in -1021..=1021 {
            let x = 2f64.powi(e);
            assert_eq!(reciprocal(x), 1.0 / x, "2^{e}");
            assert_eq!(reciprocal(x) * x, 1.0);
        }
        for x in [3.0, 0.7, -2.0, 1e-310, f64::MAX] {
            assert_eq!(reciprocal(x).to_bits(), (1.0 / x).to_bits(), "x = {x}");
        }
    }
}
