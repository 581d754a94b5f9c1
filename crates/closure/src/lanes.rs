//! Many grasps at once: the hull test's fast path (`hull::firm_signs`, DESIGN §3) for [`LANES`]
//! rows of one polygon side by side, so that each arithmetic instruction serves a row per SIMD
//! lane (issue #29).
//!
//! The rows are gathered into structure-of-arrays form (`[[f64; LANES]; K]`: a contact's numbers
//! for every lane in a row of memory) and every step is a loop over the lanes with no branch,
//! which the compiler turns into vector instructions: eight rows per instruction with AVX-512,
//! four with AVX2, two with SSE2 or NEON. [`Isa`] chooses the instruction set at run time
//! (the `pulp` crate: the best the processor has unless a test forces one). Each lane does the
//! scalar fast path's arithmetic in the same order, so its float values are the scalar path's
//! to the bit and every row it decides, the row path decides the same way. A determinant in the
//! band is signed as the row path signs it (fingers at one point and parallel rays in closed
//! form, else double-double), on the wrenches kept where a contact is frictionless; a lane it
//! cannot decide (a determinant that only the exact path signs, an invalid contact, a frame out
//! of the normal range) is left to the caller, which checks that row alone.
//!
//! Rows of two to four contacts (four, six or eight wrenches: a frictionless contact is a
//! frictional one with `mu = 0` whose second ray, the same wrench, is dropped, with the
//! determinants that hold it); more contacts take the row path.

use crate::exact::ContactInput;
use crate::hull::{Verdict, HULL_TOL};
use crate::model::{MU_MAX, MU_MIN};
use crate::parallel::resolve_contacts;
use crate::part::{Cells, Columns, Part};
use crate::signs::{lookup, spans_by_pairs, C3, HOLDING};

/// The bits of `bits` (one per triple of `m` wrenches) of the triples with no wrench dropped
/// (`dropped` the union of [`HOLDING`] of the wrenches dropped), renumbered as triples of the
/// wrenches kept: removing wrenches keeps the triples' order, so this is a bit extraction.
fn kept_bits(m: usize, bits: u64, dropped: u64) -> u64 {
    let all = (1u64 << C3[m]) - 1;
    let (mut out, mut at, mut left) = (0u64, 0, all & !dropped);
    while left != 0 {
        let bit = left & left.wrapping_neg();
        out |= u64::from(bits & bit != 0) << at;
        at += 1;
        left ^= bit;
    }
    out
}

/// The verdict of the `count` wrenches kept of `m` (`dropped` is the union of [`HOLDING`] of
/// the wrenches dropped) from the signs of their determinants, all firm: the kept triples' sign
/// bits in the kept wrenches' own numbering ([`kept_bits`]), then the table of that many
/// wrenches.
fn spans_kept(m: usize, count: usize, negative: u64, dropped: u64) -> Verdict {
    if count < 4 {
        return Verdict::NoClosure;
    }
    let pattern = kept_bits(m, negative, dropped);
    let spans = match count {
        4 => lookup(&crate::hull::SPANS_4, pattern),
        5 => lookup(&crate::hull::SPANS_5, pattern),
        6 => lookup(&crate::hull::SPANS_6, pattern),
        _ => spans_by_pairs(count, pattern),
    };
    if spans {
        Verdict::Closure
    } else {
        Verdict::NoClosure
    }
}

/// Rows per batch: one AVX-512 register of doubles.
pub const LANES: usize = 8;

/// The unit roundoff.
const EPS: f64 = f64::EPSILON / 2.0;

/// The instruction set the lanes run on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Isa {
    /// The best the processor has (AVX-512, AVX2 with FMA, NEON, else scalar).
    #[default]
    Best,
    /// Plain scalar code (the compiler's baseline: SSE2 on x86-64), the fallback everywhere.
    Scalar,
    /// AVX2 and FMA (x86-64-v3), when the processor has them (else scalar).
    Avx2,
    /// AVX-512 (x86-64-v4), when the processor has it (else scalar).
    Avx512,
    /// No lanes at all: every row on its own (the path before lanes, for comparisons).
    RowByRow,
}

impl Isa {
    /// Runs `op` compiled for the instruction set (falling back to scalar where the processor
    /// lacks it).
    #[inline(always)]
    pub(crate) fn run<Op: pulp::WithSimd>(self, op: Op) -> Op::Output {
        use pulp::Simd;
        match self {
            Isa::Best => pulp::Arch::new().dispatch(op),
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx2 => match pulp::x86::V3::try_new() {
                Some(simd) => Simd::vectorize(simd, op),
                None => Simd::vectorize(pulp::Scalar::new(), op),
            },
            #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
            Isa::Avx512 => match pulp::x86::V4::try_new() {
                Some(simd) => Simd::vectorize(simd, op),
                None => Simd::vectorize(pulp::Scalar::new(), op),
            },
            _ => Simd::vectorize(pulp::Scalar::new(), op),
        }
    }

    /// Whether [`Isa::Best`] is AVX-512 on this processor.
    fn best_is_avx512() -> bool {
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        {
            pulp::x86::V4::try_new().is_some()
        }
        #[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
        {
            false
        }
    }
}

/// A broadcast column's cells for the rows `row0 .. row0 + LANES`, per contact and lane, with the
/// broadcast decided once (not per cell).
#[inline(always)]
fn gather<T: Copy, const K: usize>(c: &Cells<T>, row0: usize, fill: T) -> [[T; LANES]; K] {
    let mut out = [[fill; LANES]; K];
    match (c.per_row, c.per_contact) {
        (true, true) => {
            for (j, lanes) in out.iter_mut().enumerate() {
                for (l, x) in lanes.iter_mut().enumerate() {
                    *x = c.data[(row0 + l) * K + j];
                }
            }
        }
        (true, false) => {
            for lanes in out.iter_mut() {
                for (l, x) in lanes.iter_mut().enumerate() {
                    *x = c.data[row0 + l];
                }
            }
        }
        (false, true) => {
            for (j, lanes) in out.iter_mut().enumerate() {
                *lanes = [c.data[j]; LANES];
            }
        }
        (false, false) => out = [[c.data[0]; LANES]; K],
    }
    out
}

/// `2^k` and `2^-k` for the smallest `k` with `4^k > q` ([`crate::pow2::above_sqrt`] and its
/// reciprocal), read off `q`'s bits; `(NaN, NaN)` when `q` is not positive and normal.
#[inline(always)]
fn above_sqrt_pair(q: f64) -> (f64, f64) {
    let biased = ((q.to_bits() >> 52) & 0x7ff) as i64;
    let k = (biased - 1023 + 2).div_euclid(2);
    let normal = q > 0.0 && (1..=2046).contains(&biased);
    let up = f64::from_bits(((k + 1023) as u64) << 52);
    let down = f64::from_bits(((1023 - k) as u64) << 52);
    if normal {
        (up, down)
    } else {
        (f64::NAN, f64::NAN)
    }
}

/// The fast path for rows `row0 .. row0 + LANES` of `K` contacts, all frictional (`M = 2 K`
/// wrenches): the status code of each lane it decides (1 closure, 0 none) in `status`, and a
/// mask of those lanes.
#[inline(always)]
#[expect(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "`!(|d| > bound)` holds for a NaN, which must count as within the band"
)]
#[allow(
    clippy::needless_range_loop,
    reason = "loops over the lanes, each index into several arrays: the shape that vectorizes"
)]
fn firm_lanes<const K: usize, const M: usize, const D: usize>(
    part: &Part,
    columns: &Columns,
    row0: usize,
    status: &mut [i8; LANES],
) -> u32 {
    debug_assert_eq!(M, 2 * K);
    debug_assert_eq!(D, C3[M]);
    let table = part.edge_rows();
    let n = table.len() as u64;
    if n == 0 {
        return 0;
    }
    // Gathered: each contact's edge start, edge vector, normal and tangent (one row of the
    // part's table, one cache line) straight into the lanes' arrays, then its s and mu; then
    // the checks, branch-free.
    let mut ok = [true; LANES];
    let mut index = [[0usize; LANES]; K];
    let (mut ax, mut ay, mut ux, mut uy) = (
        [[0.0; LANES]; K],
        [[0.0; LANES]; K],
        [[0.0; LANES]; K],
        [[0.0; LANES]; K],
    );
    let (mut nx, mut ny, mut tx, mut ty) = (
        [[0.0; LANES]; K],
        [[0.0; LANES]; K],
        [[0.0; LANES]; K],
        [[0.0; LANES]; K],
    );
    for j in 0..K {
        for l in 0..LANES {
            let e = columns.edges[(row0 + l) * K + j];
            let valid = (e as u64) < n;
            ok[l] &= valid;
            let i = if valid { e as usize } else { 0 };
            index[j][l] = i;
            let r = &table[i];
            ax[j][l] = r[0];
            ay[j][l] = r[1];
            ux[j][l] = r[2];
            uy[j][l] = r[3];
            nx[j][l] = r[4];
            ny[j][l] = r[5];
            tx[j][l] = r[6];
            ty[j][l] = r[7];
        }
    }
    let mut s = [[0.5; LANES]; K];
    for j in 0..K {
        for l in 0..LANES {
            s[j][l] = columns.s[(row0 + l) * K + j];
        }
    }
    let mu = gather::<f64, K>(&columns.mu, row0, 0.5);
    let frictional = gather::<bool, K>(&columns.frictional, row0, false);
    for j in 0..K {
        for l in 0..LANES {
            let (sv, mv) = (s[j][l], mu[j][l]);
            ok[l] &= sv > 0.0 && sv < 1.0 && (!frictional[j][l] || (MU_MIN..=MU_MAX).contains(&mv));
        }
    }
    // A frictionless contact is a frictional one with mu 0 whose second ray, the same wrench,
    // is dropped: the determinants holding it are left out of the decision.
    let (mut dropped, mut frictionless) = ([0u64; LANES], [0usize; LANES]);
    let mut mu = mu;
    for j in 0..K {
        for l in 0..LANES {
            let f = frictional[j][l];
            mu[j][l] = if f { mu[j][l] } else { 0.0 };
            dropped[l] |= u64::from(!f).wrapping_neg() & HOLDING[2 * j + 1];
            frictionless[l] += usize::from(!f);
        }
    }
    // The contact points (`Edge::point_at`), their drift (`grasp::point_drift`) and the fast
    // frame (`grasp::fast_frame_of`): origin at the middle of their box, scale the power of two
    // above their farthest distance from it.
    let (mut px, mut py) = ([[0.0; LANES]; K], [[0.0; LANES]; K]);
    let mut drift = [0.0f64; LANES];
    for j in 0..K {
        for l in 0..LANES {
            px[j][l] = ax[j][l] + ux[j][l] * s[j][l];
            py[j][l] = ay[j][l] + uy[j][l] * s[j][l];
            let d = 4.0 * EPS * (px[j][l].abs() + py[j][l].abs() + ux[j][l].abs() + uy[j][l].abs());
            drift[l] = drift[l].max(d);
        }
    }
    let (mut ox, mut oy) = ([0.0; LANES], [0.0; LANES]);
    for l in 0..LANES {
        let (mut lox, mut loy, mut hix, mut hiy) = (px[0][l], py[0][l], px[0][l], py[0][l]);
        for j in 1..K {
            lox = lox.min(px[j][l]);
            loy = loy.min(py[j][l]);
            hix = hix.max(px[j][l]);
            hiy = hiy.max(py[j][l]);
        }
        ox[l] = (lox + hix) * 0.5;
        oy[l] = (loy + hiy) * 0.5;
    }
    let mut inv = [0.0; LANES];
    for l in 0..LANES {
        let mut far = 0.0f64;
        for j in 0..K {
            let (dx, dy) = (px[j][l] - ox[l], py[j][l] - oy[l]);
            let d = dx * dx + dy * dy;
            far = if d > far { d } else { far };
        }
        inv[l] = above_sqrt_pair(far).1;
    }
    // The wrenches: rays `n + mu t` then `n - mu t` of each contact, moments about the origin
    // times `inv` (`grasp::cone_wrenches`).
    let (mut wx, mut wy, mut wz) = ([[0.0; LANES]; M], [[0.0; LANES]; M], [[0.0; LANES]; M]);
    for j in 0..K {
        for l in 0..LANES {
            let (rx, ry) = (px[j][l] - ox[l], py[j][l] - oy[l]);
            let (tmx, tmy) = (tx[j][l] * mu[j][l], ty[j][l] * mu[j][l]);
            let (fx, fy) = (nx[j][l] + tmx, ny[j][l] + tmy);
            let (gx, gy) = (nx[j][l] - tmx, ny[j][l] - tmy);
            wx[2 * j][l] = fx;
            wy[2 * j][l] = fy;
            wz[2 * j][l] = (rx * fy - ry * fx) * inv[l];
            wx[2 * j + 1][l] = gx;
            wy[2 * j + 1][l] = gy;
            wz[2 * j + 1][l] = (rx * gy - ry * gx) * inv[l];
        }
    }
    // The band (`hull::firm_signs_of`): `tol q^(3/2)` bounded by a power of two, `q` the largest
    // squared length, `tol` the hull band plus four times the drift in the frame's units.
    let mut bound = [0.0; LANES];
    for l in 0..LANES {
        let mut q = 0.0f64;
        for w in 0..M {
            let n = wx[w][l] * wx[w][l] + wy[w][l] * wy[w][l] + wz[w][l] * wz[w][l];
            q = if n > q { n } else { q };
        }
        let tol = HULL_TOL + 4.0 * (drift[l] * inv[l]);
        bound[l] = tol * q * above_sqrt_pair(q).0;
    }
    // The planar crosses of the force parts, then every determinant along the moment row, its
    // sign and whether it is within the band (or NaN) as bits.
    let mut cross = [[[0.0; LANES]; M]; M];
    for b in 0..M {
        for c in b + 1..M {
            for l in 0..LANES {
                cross[b][c][l] = wx[b][l] * wy[c][l] - wy[b][l] * wx[c][l];
            }
        }
    }
    let mut dets = [[0.0f64; LANES]; D];
    let mut t = 0;
    for c in 2..M {
        for b in 1..c {
            for a in 0..b {
                for l in 0..LANES {
                    dets[t][l] = wz[a][l] * cross[b][c][l] - wz[b][l] * cross[a][c][l]
                        + wz[c][l] * cross[a][b][l];
                }
                t += 1;
            }
        }
    }
    let (mut negative, mut weak) = ([0u64; LANES], [0u64; LANES]);
    for (t, d) in dets.iter().enumerate() {
        for l in 0..LANES {
            negative[l] |= (d[l].to_bits() >> 63) << t;
            weak[l] |= u64::from(!(d[l].abs() > bound[l])) << t;
        }
    }
    debug_assert_eq!(t, C3[M]);
    let mut decided = 0u32;
    for l in 0..LANES {
        if !ok[l] {
            continue;
        }
        let verdict = if dropped[l] == 0 && weak[l] == 0 {
            let spans = match M {
                4 => lookup(&crate::hull::SPANS_4, negative[l]),
                6 => lookup(&crate::hull::SPANS_6, negative[l]),
                _ => spans_by_pairs(M, negative[l]),
            };
            Some(if spans {
                Verdict::Closure
            } else {
                Verdict::NoClosure
            })
        } else if weak[l] & !dropped[l] == 0 {
            // Frictionless contacts: the signs of the determinants of the wrenches kept.
            Some(spans_kept(M, M - frictionless[l], negative[l], dropped[l]))
        } else {
            // Parallel rays, fingers at one point: the weak determinants in closed form, as the
            // row path signs them, on the wrenches kept.
            let edges = part.polygon().edges();
            let inputs: [ContactInput; K] = std::array::from_fn(|j| ContactInput {
                edge: index[j][l],
                start: edges[index[j][l]].a,
                end: edges[index[j][l]].b,
                s: s[j][l],
                mu: frictional[j][l].then_some(mu[j][l]),
            });
            let (negative, weak) = if dropped[l] != 0 {
                (
                    kept_bits(M, negative[l], dropped[l]),
                    kept_bits(M, weak[l], dropped[l]),
                )
            } else {
                (negative[l], weak[l])
            };
            resolve_contacts(
                &inputs,
                M - frictionless[l],
                negative,
                weak,
                |e, f| part.parallel_sign(e, f),
                false,
            )
        };
        if let Some(v) = verdict {
            status[l] = crate::part::status_code(v);
            decided |= 1 << l;
        }
    }
    decided
}

/// Rows per block of [`firm_block`]: 32 batches of [`LANES`].
pub(crate) const BLOCK: usize = 32 * LANES;

/// [`firm_lanes`] over the batches of a block, as one operation compiled for the chosen
/// instruction set (inlined into `pulp`'s target-feature function, so that every loop of the
/// lanes is vectorized for it).
struct Block<'a, 'b, const K: usize, const M: usize, const D: usize> {
    part: &'a Part<'a>,
    columns: &'a Columns<'a>,
    row0: usize,
    status: &'b mut [i8],
    decided: &'b mut [u32],
}

impl<const K: usize, const M: usize, const D: usize> pulp::WithSimd for Block<'_, '_, K, M, D> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        for (c, decided) in self.decided.iter_mut().enumerate() {
            let row = self.row0 + c * LANES;
            *decided = 0;
            let mut codes = [0i8; LANES];
            *decided = firm_lanes::<K, M, D>(self.part, self.columns, row, &mut codes);
            for (l, &code) in codes.iter().enumerate() {
                if *decided >> l & 1 == 1 {
                    self.status[c * LANES + l] = code;
                }
            }
        }
    }
}

/// The fast path in lanes for the `decided.len()` batches of [`LANES`] rows from `row0` (each
/// row of `k` contacts, 2 to 4): the status of every row it decides in `status` (from `row0`'s
/// slot), and per batch the mask of its decided rows in `decided` (0 where no lane was tried).
pub(crate) fn firm_block(
    isa: Isa,
    k: usize,
    part: &Part,
    columns: &Columns,
    row0: usize,
    status: &mut [i8],
    decided: &mut [u32],
) {
    // Four contacts (eight wrenches, 56 determinants): the compiler's AVX-512 code for them
    // measured slower than its AVX2 code (one thread, random hexagon rows: 176 against 132 ns a
    // row), so the best there is AVX2.
    let isa = if k == 4 && isa == Isa::Best && Isa::best_is_avx512() {
        Isa::Avx2
    } else {
        isa
    };
    match k {
        2 => isa.run(Block::<2, 4, 4> {
            part,
            columns,
            row0,
            status,
            decided,
        }),
        3 => isa.run(Block::<3, 6, 20> {
            part,
            columns,
            row0,
            status,
            decided,
        }),
        4 => isa.run(Block::<4, 8, 56> {
            part,
            columns,
            row0,
            status,
            decided,
        }),
        _ => decided.fill(0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::part::fast_verdict;
    use polygrasp_geometry::Polygon;

    /// The lanes decide nearly every row of a regular hexagon, all frictional or mixed, on every
    /// instruction set (the rest are left to the row path), each as the row path's fast path
    /// decides it, closures and others many times; also rows on a grid of `s` (fingers at one
    /// point one row in six or so, models mixed), whose weak determinants are signed on the
    /// wrenches kept.
    #[test]
    fn the_lanes_decide_what_the_row_fast_path_decides() {
        let hexagon: Vec<[f64; 2]> = (0..6)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 6.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let polygon = Polygon::from_coords(&hexagon).unwrap();
        let part = Part::new(&polygon, None).unwrap();
        let mut u = crate::testing::uniform(0x853c49e6748fea9b);
        let families = [
            (2, false, false),
            (3, false, false),
            (4, false, false),
            (3, true, false),
            (4, true, false),
            (3, true, true),
            (4, true, true),
        ];
        for (k, mixed, grid) in families {
            let rows = BLOCK;
            let edges: Vec<i64> = (0..rows * k).map(|_| (u() * 6.0) as i64).collect();
            let s: Vec<f64> = (0..rows * k)
                .map(|_| {
                    if grid {
                        (1.0 + (u() * 3.0).floor()) / 4.0
                    } else {
                        0.01 + 0.98 * u()
                    }
                })
                .collect();
            let mu: Vec<f64> = (0..rows).map(|_| 0.1 + 0.9 * u()).collect();
            // Mixed: each contact frictional with probability 0.7.
            let frictional: Vec<bool> = (0..rows * k).map(|_| !mixed || u() < 0.7).collect();
            let columns = Columns {
                contacts: k,
                edges: &edges,
                s: &s,
                frictional: Cells::each(&frictional),
                mu: Cells {
                    data: &mu,
                    per_row: true,
                    per_contact: false,
                },
            };
            for isa in [Isa::Scalar, Isa::Avx2, Isa::Avx512, Isa::Best] {
                let mut status = [9i8; BLOCK];
                let mut decided = [0u32; BLOCK / LANES];
                firm_block(isa, k, &part, &columns, 0, &mut status, &mut decided);
                let count: u32 = decided.iter().map(|m| m.count_ones()).sum();
                let least = if mixed && !grid { 85 } else { 95 };
                assert!(
                    count as usize > rows * least / 100,
                    "{isa:?} k {k}: {count}"
                );
                let (mut closures, mut none) = (0, 0);
                for row in 0..rows {
                    if decided[row / LANES] >> (row % LANES) & 1 == 1 {
                        let want = fast_verdict(
                            &part,
                            &edges[row * k..row * k + k],
                            &s[row * k..row * k + k],
                            &frictional[row * k..row * k + k],
                            &vec![mu[row]; k],
                        )
                        .map(crate::part::status_code);
                        assert_eq!(Some(status[row]), want, "{isa:?} k {k} row {row}");
                        closures += usize::from(status[row] == 1);
                        none += usize::from(status[row] == 0);
                    }
                }
                assert!(
                    closures > rows / 10 && none > rows / 10,
                    "{closures} {none}"
                );
            }
        }
    }
}
#[cfg(test)]
mod kept {
    use super::*;

    /// The table of the kept wrenches (their sign bits extracted) decides as the pairwise rule
    /// on the kept wrenches does, for random sign patterns of six wrenches and every set of
    /// dropped second rays.
    #[test]
    fn the_kept_wrenches_decide_as_their_pairs_do() {
        let mut x = 12345u64;
        for _ in 0..100000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let negative = x & ((1 << 20) - 1);
            let drops = [
                0u64,
                HOLDING[1],
                HOLDING[3],
                HOLDING[5],
                HOLDING[1] | HOLDING[3],
                HOLDING[1] | HOLDING[5],
                HOLDING[3] | HOLDING[5],
            ];
            let d = drops[(x >> 40) as usize % drops.len()];
            let all = (1u64 << 20) - 1;
            // reference: pairs
            let keep = |w: usize| HOLDING[w] & all & !d != 0;
            let positive = !negative & all & !d;
            let mut want = Verdict::Closure;
            let count = (0..6).filter(|&w| keep(w)).count();
            if count < 4 {
                want = Verdict::NoClosure;
            } else {
                'o: for j in 0..6 {
                    for k in j + 1..6 {
                        if !(keep(j) && keep(k)) {
                            continue;
                        }
                        let (same, flip) = crate::signs::PAIR_MASKS[j * crate::signs::FIRM_MAX + k];
                        let held = (same | flip) & all & !d;
                        let p = (positive ^ flip) & held;
                        if p == 0 || p == held {
                            want = Verdict::NoClosure;
                            break 'o;
                        }
                    }
                }
            }
            assert_eq!(
                spans_kept(6, count, negative, d),
                want,
                "neg {negative:b} d {d:b}"
            );
        }
    }
}
