//! Sign patterns of the determinants of up to [`FIRM_MAX`] wrenches: which determinants hold
//! each pair of wrenches, and whether a pattern of signs positively spans `R^3`.
//!
//! Shared, as it is, with the crate's build script, which [`tabulate`]s six wrenches (`2^20`
//! patterns: a minute of constant evaluation, milliseconds compiled).

/// The most wrenches the hull test's fast path handles (four frictional contacts): `C(8, 3) = 56`
/// determinants fit one `u64` of signs.
pub(crate) const FIRM_MAX: usize = 8;

/// `C(n, 2)` and `C(n, 3)` for `n < FIRM_MAX`: the combinatorial number of a sorted triple
/// `a < b < c` is `C(c, 3) + C(b, 2) + a`, a dense index from 0.
pub(crate) const C2: [usize; FIRM_MAX] = [0, 0, 1, 3, 6, 10, 15, 21];
pub(crate) const C3: [usize; FIRM_MAX + 1] = [0, 0, 0, 1, 4, 10, 20, 35, 56];

/// The sorted triples `(a, b, c)` in the order of the sign bits: triple `t` is bit `t`.
pub(crate) const TRIPLES: [(u8, u8, u8); C3[FIRM_MAX]] = {
    let mut out = [(0u8, 0u8, 0u8); C3[FIRM_MAX]];
    let (mut t, mut c) = (0, 2);
    while c < FIRM_MAX {
        let mut b = 1;
        while b < c {
            let mut a = 0;
            while a < b {
                out[t] = (a as u8, b as u8, c as u8);
                t += 1;
                a += 1;
            }
            b += 1;
        }
        c += 1;
    }
    out
};

/// For each wrench `w < FIRM_MAX`, the bits of the sorted triples holding it.
pub(crate) const HOLDING: [u64; FIRM_MAX] = {
    let mut out = [0u64; FIRM_MAX];
    let mut t = 0;
    while t < C3[FIRM_MAX] {
        let (a, b, c) = TRIPLES[t];
        out[a as usize] |= 1 << t;
        out[b as usize] |= 1 << t;
        out[c as usize] |= 1 << t;
        t += 1;
    }
    out
};

/// For each pair `(j, k)`, `j < k < FIRM_MAX`, the sorted triples holding it: `same` those where
/// `det(j, k, l)` equals the sorted triple's determinant (`l > k`, or `l < j`: an even
/// permutation), `flip` those where it is its negative (`j < l < k`). Indexed `j * FIRM_MAX + k`.
/// A triple with an index `>= C(m, 3)` never occurs for `m` wrenches, so one table serves every
/// `m`.
pub(crate) const PAIR_MASKS: [(u64, u64); FIRM_MAX * FIRM_MAX] = pair_masks();

const fn pair_masks() -> [(u64, u64); FIRM_MAX * FIRM_MAX] {
    let mut out = [(0u64, 0u64); FIRM_MAX * FIRM_MAX];
    let mut j = 0;
    while j < FIRM_MAX {
        let mut k = j + 1;
        while k < FIRM_MAX {
            let mut l = 0;
            while l < FIRM_MAX {
                if l != j && l != k {
                    let (a, b, c, flip) = if l > k {
                        (j, k, l, false)
                    } else if l > j {
                        (j, l, k, true)
                    } else {
                        (l, j, k, false)
                    };
                    let bit = 1u64 << (C3[c] + C2[b] + a);
                    if flip {
                        out[j * FIRM_MAX + k].1 |= bit;
                    } else {
                        out[j * FIRM_MAX + k].0 |= bit;
                    }
                }
                l += 1;
            }
            k += 1;
        }
        j += 1;
    }
    out
}

/// Whether `m` wrenches positively span `R^3`, from the signs of their `C(m, 3)` determinants,
/// all nonzero: bit `C(c, 3) + C(b, 2) + a` of `negative` set when `det(w_a, w_b, w_c) < 0`
/// (`a < b < c`). Every pair must have both signs among its determinants, each flipped where
/// the pair's order is an odd permutation of the sorted triple.
#[inline]
pub(crate) const fn spans_by_pairs(m: usize, negative: u64) -> bool {
    let all = (1u64 << C3[m]) - 1;
    let pos = !negative & all;
    let mut spans = true;
    let mut j = 0;
    while j < m {
        let mut k = j + 1;
        while k < m {
            let (same, flip) = PAIR_MASKS[j * FIRM_MAX + k];
            let held = (same | flip) & all;
            let positive = (pos ^ flip) & held;
            spans &= (positive != 0) & (positive != held);
            k += 1;
        }
        j += 1;
    }
    spans
}

/// [`spans_by_pairs`] for `m` wrenches as a table, one bit per sign pattern: bit `negative % 64`
/// of word `negative / 64`, for all `2^C(m, 3)` patterns (`W` words, at least one).
pub(crate) const fn tabulate<const W: usize>(m: usize) -> [u64; W] {
    let mut out = [0u64; W];
    let mut negative = 0u64;
    while negative < 1 << C3[m] {
        if spans_by_pairs(m, negative) {
            out[(negative >> 6) as usize] |= 1 << (negative & 63);
        }
        negative += 1;
    }
    out
}

/// Bit `negative` of a table of [`tabulate`].
#[inline]
pub(crate) const fn lookup(table: &[u64], negative: u64) -> bool {
    table[(negative >> 6) as usize] >> (negative & 63) & 1 == 1
}
