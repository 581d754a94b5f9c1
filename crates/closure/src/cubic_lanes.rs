//! The signs of every determinant's cubic in `mu` at one `mu`, four cubics at a time.
//!
//! Critical friction ([`crate::critical`]) asks, at each step of its search and of its exact
//! confirmation, for the sign of each of the up to 56 cubics `c0 + c1 mu + c2 mu^2 + c3 mu^3`
//! of a grasp's triples of wrenches at one `mu` (and, to confirm, whether each is beyond a
//! band). Row by row that is a dependent chain of three products and three sums per cubic and
//! a few instructions to gather its sign bit; here the coefficients are kept by coefficient
//! (a structure of arrays, four cubics a vector) and evaluated in 256-bit lanes where the
//! processor has AVX2 (chosen at run time through `pulp`), the sign bits gathered by one
//! `movemask` a vector. The products and sums are the scalar ones in the same order (no fused
//! multiply-add), so the values, and so every sign and every decision taken on them, are the
//! same bit for bit on every processor.

/// The most cubics kept: the sign tables' eight wrenches have 56 triples.
const MAX: usize = 64;

/// Cubics by coefficient, four a vector: `c[i][q][l]` is coefficient `i` of cubic `4 q + l`
/// (zeros beyond `len`).
#[derive(Clone)]
pub(crate) struct CubicLanes {
    c: [[[f64; 4]; MAX / 4]; 4],
    len: usize,
    /// The processor's AVX2, when it has it.
    #[cfg(target_arch = "x86_64")]
    avx2: Option<pulp::x86::V3>,
}

impl Default for CubicLanes {
    fn default() -> CubicLanes {
        CubicLanes {
            c: [[[0.0; 4]; MAX / 4]; 4],
            len: 0,
            #[cfg(target_arch = "x86_64")]
            avx2: pulp::x86::V3::try_new(),
        }
    }
}

impl CubicLanes {
    /// Kept: the `coefficients` of each of `cubics` (from the constant term up), or none when
    /// there are more than [`MAX`] (the callers then evaluate them one by one).
    pub(crate) fn set<T>(&mut self, cubics: &[T], coefficients: impl Fn(&T) -> [f64; 4]) -> bool {
        if cubics.len() > MAX {
            self.len = 0;
            return false;
        }
        let mut quads = cubics.chunks_exact(4);
        for (q, quad) in quads.by_ref().enumerate() {
            let [a, b, c, d] = [0, 1, 2, 3].map(|l| coefficients(&quad[l]));
            for (i, coefficient) in self.c.iter_mut().enumerate() {
                coefficient[q] = [a[i], b[i], c[i], d[i]];
            }
        }
        let rest = quads.remainder();
        if !rest.is_empty() {
            // (The rest of the last vector zero: sign bit clear, never beyond a band.)
            let mut lanes = [[0.0; 4]; 4];
            for (l, cubic) in rest.iter().enumerate() {
                for (lane, value) in lanes.iter_mut().zip(coefficients(cubic)) {
                    lane[l] = value;
                }
            }
            for (coefficient, lane) in self.c.iter_mut().zip(lanes) {
                coefficient[cubics.len() / 4] = lane;
            }
        }
        self.len = cubics.len();
        true
    }

    /// The processor's AVX2, when it has it (for work that runs the lanes in its own AVX2
    /// function).
    #[cfg(target_arch = "x86_64")]
    pub(crate) fn avx2(&self) -> Option<pulp::x86::V3> {
        self.avx2
    }

    /// The number of cubics kept.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// The cubics' sign bits at `mu` (bit `j` set where cubic `j`'s value has its sign bit set,
    /// `-0.0` included) and, with `band`, the bits of those whose value is not beyond `band` in
    /// magnitude (a NaN included); 0 without.
    #[inline(always)]
    pub(crate) fn signs(&self, mu: f64, band: Option<f64>) -> (u64, u64) {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = self.avx2 {
            // (Three frictional contacts' twenty cubics, the common case, in a loop of a fixed
            // five vectors, unrolled; the band's compares only where one is asked.)
            let lanes = InLanes {
                simd,
                lanes: self,
                mu,
                band: band.unwrap_or(0.0),
            };
            return match (self.len, band.is_some()) {
                (20, false) => simd.vectorize(Quads::<5, false>(lanes)),
                (20, true) => simd.vectorize(Quads::<5, true>(lanes)),
                (_, false) => simd.vectorize(Quads::<0, false>(lanes)),
                (_, true) => simd.vectorize(Quads::<0, true>(lanes)),
            };
        }
        self.signs_one_by_one(mu, band)
    }

    /// [`signs`](CubicLanes::signs) cubic by cubic, in the same arithmetic.
    pub(crate) fn signs_one_by_one(&self, mu: f64, band: Option<f64>) -> (u64, u64) {
        let (mut negative, mut weak) = (0u64, 0u64);
        for at in 0..self.len {
            let (q, l) = (at / 4, at % 4);
            let v = ((self.c[3][q][l] * mu + self.c[2][q][l]) * mu + self.c[1][q][l]) * mu
                + self.c[0][q][l];
            negative |= (v.to_bits() >> 63) << at;
            if let Some(band) = band {
                let firm = v.abs() > band;
                weak |= u64::from(!firm) << at;
            }
        }
        (negative, weak)
    }
}

/// [`CubicLanes::signs`]' operands for its AVX2 function ([`Quads`]).
#[cfg(target_arch = "x86_64")]
struct InLanes<'a> {
    simd: pulp::x86::V3,
    lanes: &'a CubicLanes,
    mu: f64,
    band: f64,
}

/// [`CubicLanes::signs`] as the work of one AVX2 function: `QUADS` vectors (0: as many as the
/// cubics fill), the band's bits where `BAND`.
#[cfg(target_arch = "x86_64")]
struct Quads<'a, const QUADS: usize, const BAND: bool>(InLanes<'a>);

#[cfg(target_arch = "x86_64")]
impl<const QUADS: usize, const BAND: bool> pulp::NullaryFnOnce for Quads<'_, QUADS, BAND> {
    type Output = (u64, u64);

    #[inline(always)]
    fn call(self) -> (u64, u64) {
        use core::arch::x86_64::{__m256d, _CMP_GT_OQ};
        let InLanes {
            simd,
            lanes,
            mu,
            band,
        } = self.0;
        let avx = simd.avx;
        let [c0, c1, c2, c3] = &lanes.c;
        let x = avx._mm256_set1_pd(mu);
        let band = avx._mm256_set1_pd(band);
        let magnitude: __m256d = pulp::cast([f64::from_bits(!(1u64 << 63)); 4]);
        let (mut negative, mut beyond) = (0u64, 0u64);
        let quads = if QUADS > 0 {
            QUADS
        } else {
            lanes.len.div_ceil(4)
        };
        for q in 0..quads.min(MAX / 4) {
            let cast = |c: [f64; 4]| -> __m256d { pulp::cast(c) };
            let (c0, c1, c2, c3) = (cast(c0[q]), cast(c1[q]), cast(c2[q]), cast(c3[q]));
            let v = avx._mm256_add_pd(avx._mm256_mul_pd(c3, x), c2);
            let v = avx._mm256_add_pd(avx._mm256_mul_pd(v, x), c1);
            let v = avx._mm256_add_pd(avx._mm256_mul_pd(v, x), c0);
            negative |= (avx._mm256_movemask_pd(v) as u64) << (4 * q);
            if BAND {
                let firm = avx._mm256_cmp_pd::<_CMP_GT_OQ>(avx._mm256_and_pd(v, magnitude), band);
                beyond |= (avx._mm256_movemask_pd(firm) as u64) << (4 * q);
            }
        }
        let all = if lanes.len == 64 {
            u64::MAX
        } else {
            (1u64 << lanes.len) - 1
        };
        let weak = if BAND { !beyond & all } else { 0 };
        (negative & all, weak)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::uniform;

    /// The lanes give the scalar loop's bits, on random cubics with zeros, signed zeros, NaNs and
    /// values at the band, for every count from 0 to 64, each set over the last (the lanes beyond
    /// a count left by a longer set before it).
    #[test]
    fn the_lanes_sign_what_the_scalar_loop_signs() {
        let mut next = uniform(17);
        let mut lanes = CubicLanes::default();
        for len in (0..=MAX).rev().chain(0..=MAX) {
            for round in 0..20 {
                let cubics: Vec<[f64; 4]> = (0..len)
                    .map(|_| {
                        [0; 4].map(|_| match (next() * 10.0) as u32 {
                            0 => 0.0,
                            1 => -0.0,
                            2 if round == 3 => f64::NAN,
                            _ => next() - 0.5,
                        })
                    })
                    .collect();
                assert!(lanes.set(&cubics, |c| *c));
                assert_eq!(lanes.len(), len);
                let mu = [0.0, 1e-6, 0.3, 1.0, 7.5, 1e6][round % 6];
                for band in [None, Some(0.0), Some(0.01), Some(0.2)] {
                    let got = lanes.signs(mu, band);
                    let want = lanes.signs_one_by_one(mu, band);
                    assert_eq!(got, want, "{len} cubics at {mu}, band {band:?}");
                    // And the scalar loop is each cubic's own Horner sign.
                    for (at, c) in cubics.iter().enumerate() {
                        let v = ((c[3] * mu + c[2]) * mu + c[1]) * mu + c[0];
                        assert_eq!(want.0 >> at & 1, v.to_bits() >> 63);
                    }
                }
            }
        }
        let mut lanes = CubicLanes::default();
        assert!(!lanes.set(&[[1.0; 4]; MAX + 1], |c| *c));
    }
}
