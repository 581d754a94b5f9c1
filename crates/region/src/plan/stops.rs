//! Where a finger may stop: one stop per signature of the sets its place decides (the module's
//! doc, **Optimality**).

use super::planner::{key, Planner};
use super::{Stop, CLEARANCE};
use crate::Interval;

impl<const K: usize> Planner<'_, K> {
    /// The stops of finger `i` inside the open interval `within` of `edge`: its goal when there,
    /// and one stop for each distinct *signature* among the pieces between consecutive cuts
    /// (which of the [`context`](Planner::context) sets hold the piece): pieces with one
    /// signature offer the other fingers the same next moves. The stop of a signature is the
    /// point, a clearance inside its pieces, nearest to the span from `near.0` to `near.1` (the
    /// finger's place and its goal; the piece's middle when neither is on this edge). A slide
    /// (`from` given) skips the signature of the piece it starts in: going there changes nothing.
    pub(super) fn stops(
        &mut self,
        i: usize,
        edge: usize,
        within: Interval,
        st: &[Stop; K],
        from: Option<f64>,
    ) -> Vec<f64> {
        let sets = self.context(i, edge, st);
        let mut bounds = vec![within.lo];
        for set in sets.iter() {
            for iv in set {
                for c in [iv.lo, iv.hi] {
                    if within.contains(c) {
                        bounds.push(c);
                    }
                }
            }
        }
        bounds.push(within.hi);
        bounds.sort_by(f64::total_cmp);
        bounds.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);
        let signature = |s: f64| -> u64 {
            sets.iter()
                .enumerate()
                .filter(|(_, set)| set.iter().any(|iv| iv.contains(s)))
                .fold(0, |acc, (n, _)| acc | (1 << n))
        };
        let mut span: Vec<f64> = Vec::new();
        if st[i].edge == edge {
            span.push(st[i].s);
        }
        if self.goal[i].edge == edge {
            span.push(self.goal[i].s);
        }
        let (lo, hi) = match span.as_slice() {
            [] => (f64::NAN, f64::NAN),
            _ => (
                span.iter().copied().fold(f64::INFINITY, f64::min),
                span.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
        };
        let skip = from.map(signature);
        // Per signature: the stop and its distance to the span.
        let mut best: Vec<(u64, f64, f64)> = Vec::new();
        for w in bounds.windows(2) {
            let d = CLEARANCE.min(0.25 * (w[1] - w[0]));
            if d <= 0.0 {
                continue;
            }
            let (a, b) = (w[0] + d, w[1] - d);
            let sig = signature(0.5 * (w[0] + w[1]));
            if Some(sig) == skip {
                continue;
            }
            let (t, dist) = if lo.is_nan() {
                (0.5 * (a + b), 0.0)
            } else {
                let t = lo.max(a).min(hi.min(b).max(a));
                let t = t.clamp(a, b);
                (
                    t,
                    if t < lo {
                        lo - t
                    } else if t > hi {
                        t - hi
                    } else {
                        0.0
                    },
                )
            };
            match best.iter_mut().find(|e| e.0 == sig) {
                Some(e) if dist < e.2 => *e = (sig, t, dist),
                Some(_) => {}
                None => best.push((sig, t, dist)),
            }
        }
        let mut out = Vec::new();
        if self.goal[i].edge == edge && within.contains(self.goal[i].s) {
            out.push(self.goal[i].s);
        }
        out.extend(best.into_iter().map(|e| e.1));
        // Distinct by key, and never the goal's key but at the goal itself: a grasp is known by
        // its key, so a stop a rounding away from the goal would pass for it (the fuzzer found
        // a plan ending 1e-12 off its goal).
        let goal = (self.goal[i].edge == edge).then(|| key(&self.goal[i]).1);
        let mut seen: Vec<i64> = Vec::new();
        out.retain(|&s| {
            let q = key(&Stop { edge, s }).1;
            let new = s > 0.0
                && s < 1.0
                && !seen.contains(&q)
                && from.map(|f| key(&Stop { edge, s: f }).1) != Some(q)
                && (goal != Some(q) || s == self.goal[i].s);
            seen.push(q);
            new
        });
        out
    }
}
