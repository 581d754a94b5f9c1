//! Finite unions of open intervals of an edge parameter: the feasible sets of one finger.
//!
//! Every set here is a sorted list of disjoint open intervals ([`Interval`]); end points carry
//! no measure, so whether an end belongs to the set never matters to the sampler or the bounds.

use crate::Interval;

/// The whole open edge `(0, 1)`.
pub const WHOLE: Interval = Interval { lo: 0.0, hi: 1.0 };

/// The union of `intervals` as a sorted list of disjoint intervals (touching ones merged, empty
/// ones dropped).
pub fn union(mut intervals: Vec<Interval>) -> Vec<Interval> {
    intervals.retain(|iv| iv.hi > iv.lo);
    intervals.sort_by(|a, b| a.lo.total_cmp(&b.lo));
    let mut out: Vec<Interval> = Vec::with_capacity(intervals.len());
    for iv in intervals {
        match out.last_mut() {
            Some(last) if iv.lo <= last.hi => last.hi = last.hi.max(iv.hi),
            _ => out.push(iv),
        }
    }
    out
}

/// `set` minus `cut`, both sorted and disjoint.
pub fn subtract(set: &[Interval], cut: &[Interval]) -> Vec<Interval> {
    let mut out = Vec::with_capacity(set.len() + cut.len());
    for iv in set {
        let mut lo = iv.lo;
        for c in cut {
            if c.hi <= lo || c.lo >= iv.hi {
                continue;
            }
            if c.lo > lo {
                out.push(Interval { lo, hi: c.lo });
            }
            lo = lo.max(c.hi);
            if lo >= iv.hi {
                break;
            }
        }
        if lo < iv.hi {
            out.push(Interval { lo, hi: iv.hi });
        }
    }
    out
}

/// `a` intersected with `b`, both sorted and disjoint.
pub fn intersect(a: &[Interval], b: &[Interval]) -> Vec<Interval> {
    let mut out = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let lo = a[i].lo.max(b[j].lo);
        let hi = a[i].hi.min(b[j].hi);
        if hi > lo {
            out.push(Interval { lo, hi });
        }
        if a[i].hi < b[j].hi {
            i += 1;
        } else {
            j += 1;
        }
    }
    out
}

/// The total length of `set`, in edge parameter.
pub fn measure(set: &[Interval]) -> f64 {
    set.iter().fold(0.0, |acc, iv| acc + iv.width())
}

/// Whether `s` lies strictly inside one of the intervals of `set`.
pub fn contains(set: &[Interval], s: f64) -> bool {
    set.iter().any(|iv| iv.contains(s))
}

/// Whether `set` meets the open interval `(lo, hi)`.
pub fn meets(set: &[Interval], lo: f64, hi: f64) -> bool {
    set.iter().any(|iv| iv.lo < hi && iv.hi > lo)
}

/// The point at distance `t` (in edge parameter, `0 <= t < measure(set)`) from the start of
/// `set`, walking its intervals in order: a uniform `t` gives a uniform point of the set.
pub fn point_at(set: &[Interval], mut t: f64) -> f64 {
    for iv in set {
        let w = iv.width();
        if t < w {
            return iv.lo + t;
        }
        t -= w;
    }
    // Rounding left `t` past the end: the last interval's middle is as good as its end, and
    // strictly inside.
    set.last().map_or(0.5, |iv| 0.5 * (iv.lo + iv.hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn iv(lo: f64, hi: f64) -> Interval {
        Interval { lo, hi }
    }

    #[test]
    fn union_merges_overlapping_and_touching_intervals() {
        let u = union(vec![
            iv(0.5, 0.7),
            iv(0.1, 0.2),
            iv(0.2, 0.3),
            iv(0.6, 0.9),
            iv(0.4, 0.4),
        ]);
        assert_eq!(u, vec![iv(0.1, 0.3), iv(0.5, 0.9)]);
    }

    #[test]
    fn subtract_and_intersect_agree_with_a_fine_grid() {
        let a = vec![iv(0.0, 0.3), iv(0.4, 0.8), iv(0.85, 1.0)];
        let b = vec![iv(0.1, 0.2), iv(0.25, 0.5), iv(0.7, 0.9)];
        let d = subtract(&a, &b);
        let i = intersect(&a, &b);
        for k in 0..10_000 {
            let s = (k as f64 + 0.5) / 10_000.0;
            assert_eq!(contains(&d, s), contains(&a, s) && !contains(&b, s), "{s}");
            assert_eq!(contains(&i, s), contains(&a, s) && contains(&b, s), "{s}");
        }
        assert!((measure(&d) + measure(&i) - measure(&a)).abs() < 1e-15);
    }

    #[test]
    fn point_at_walks_the_intervals_in_order() {
        let set = vec![iv(0.1, 0.2), iv(0.5, 0.8)];
        assert!((point_at(&set, 0.05) - 0.15).abs() < 1e-15);
        assert!((point_at(&set, 0.15) - 0.55).abs() < 1e-15);
        assert!((point_at(&set, 0.3999) - 0.7999).abs() < 1e-12);
    }
}
