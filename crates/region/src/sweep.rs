//! The closure set of one finger along its edge, from the affine determinants.
//!
//! Every determinant `D(s)` of three primitive wrenches is affine in the moving finger's `s` (see
//! [`crate::slide`]), so it is known everywhere from its values at `s = 0` and `s = 1`. The
//! verdict can change only at the roots of those that involve the moving finger; between two
//! roots it is decided once, at the midpoint, from the table of all determinants evaluated there
//! and scaled to unit wrenches ([`hull::decide_with`]). When any of them is within
//! [`FAST_MARGIN`] of zero there (a structural zero, such as two equal wrenches), the exact,
//! three-valued test on the grasp itself decides instead ([`hull::verdict`]).

use crate::Interval;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::{Grasp, Wrench};

/// Below this, a determinant of unit wrenches evaluated from its affine form is left to the
/// exact test.
pub const FAST_MARGIN: f64 = 1e-9;

/// The closure set of one finger: exact open intervals, the breakpoints, and pieces that could
/// not be decided.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ClosureSet {
    /// Open intervals of `s` with closure, increasing.
    pub intervals: Vec<Interval>,
    /// Every root in `(0, 1)` of a determinant involving the finger, sorted, without repeats.
    pub breakpoints: Vec<f64>,
    /// Pieces whose midpoint was `boundary`.
    pub undecided: Vec<Interval>,
}

impl ClosureSet {
    /// The total length of the intervals, in edge parameter.
    pub fn measure(&self) -> f64 {
        self.intervals.iter().map(Interval::width).sum()
    }
}

/// Reusable buffers for many sweeps (a map's rows, an atlas's cells).
#[derive(Debug, Default)]
pub struct Sweeper {
    alpha: Vec<f64>,
    gamma: Vec<f64>,
    w0: Vec<Wrench>,
    dw: Vec<Wrench>,
    norms: Vec<f64>,
    roots: Vec<f64>,
}

impl Sweeper {
    /// Fresh buffers.
    pub fn new() -> Sweeper {
        Sweeper::default()
    }

    /// The closure set of contact `finger` of `g` along its edge, with its current model. `g`'s
    /// contact `finger` is left at an arbitrary place.
    pub fn closure_set(&mut self, g: &mut Grasp, finger: usize) -> ClosureSet {
        let offset: usize = g.contacts()[..finger]
            .iter()
            .map(|c| c.model.num_primitives())
            .sum();
        let moving = offset..offset + g.contacts()[finger].model.num_primitives();
        g.move_contact(finger, 0.0);
        let at0 = g.primitive_wrenches();
        g.move_contact(finger, 1.0);
        let at1 = g.primitive_wrenches();
        let (a0, a1) = (at0.as_slice(), at1.as_slice());
        let m = a0.len();
        self.w0.clear();
        self.w0.extend_from_slice(a0);
        self.dw.clear();
        self.dw.extend(a0.iter().zip(a1).map(|(x, y)| y - x));
        self.alpha.clear();
        self.alpha.resize(m * m * m, 0.0);
        self.gamma.clear();
        self.gamma.resize(m * m * m, 0.0);
        self.roots.clear();
        let det = |w: &[Wrench], j: usize, k: usize, l: usize| w[j].cross(&w[k]).dot(&w[l]);
        for j in 0..m {
            for k in j + 1..m {
                for l in k + 1..m {
                    let (d0, d1) = (det(a0, j, k, l), det(a1, j, k, l));
                    let at = (j * m + k) * m + l;
                    self.alpha[at] = d0;
                    self.gamma[at] = d1 - d0;
                    let involved =
                        moving.contains(&j) || moving.contains(&k) || moving.contains(&l);
                    if !involved || (d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0) || d0 == d1 {
                        continue;
                    }
                    let s = d0 / (d0 - d1);
                    if s > 0.0 && s < 1.0 {
                        self.roots.push(s);
                    }
                }
            }
        }
        self.roots.sort_by(f64::total_cmp);
        // Roots of different determinants that agree to rounding are one breakpoint.
        self.roots.dedup_by(|a, b| (*a - *b).abs() <= 1e-14);

        let mut set = ClosureSet {
            breakpoints: self.roots.clone(),
            ..ClosureSet::default()
        };
        let mut lo = 0.0;
        for i in 0..=self.roots.len() {
            let hi = self.roots.get(i).copied().unwrap_or(1.0);
            let piece = Interval { lo, hi };
            match self.verdict_at(g, finger, m, 0.5 * (lo + hi)) {
                Verdict::Closure => match set.intervals.last_mut() {
                    // Adjacent closure pieces: one interval unless the root between them is an
                    // isolated point without closure.
                    Some(last)
                        if last.hi == lo && {
                            g.move_contact(finger, lo);
                            hull::verdict(g, HULL_TOL) == Verdict::Closure
                        } =>
                    {
                        last.hi = hi
                    }
                    _ => set.intervals.push(piece),
                },
                Verdict::Boundary => set.undecided.push(piece),
                Verdict::NoClosure => {}
            }
            lo = hi;
        }
        set
    }

    /// The verdict with the moving finger at `s`, from the affine table when every determinant is
    /// clear of zero, else from the exact test.
    fn verdict_at(&mut self, g: &mut Grasp, finger: usize, m: usize, s: f64) -> Verdict {
        self.norms.clear();
        self.norms.extend(
            self.w0
                .iter()
                .zip(&self.dw)
                .map(|(w, d)| (w + d * s).norm()),
        );
        let (alpha, gamma, norms) = (&self.alpha, &self.gamma, &self.norms);
        let sorted = |a: usize, b: usize, c: usize| {
            let at = (a * m + b) * m + c;
            (alpha[at] + gamma[at] * s) / (norms[a] * norms[b] * norms[c])
        };
        // det(j, k, l) for j < k from the sorted table: (l, j, k) is an even permutation of
        // (j, k, l), (j, l, k) an odd one.
        let unit_det = |j: usize, k: usize, l: usize| {
            if l > k {
                sorted(j, k, l)
            } else if l > j {
                -sorted(j, l, k)
            } else {
                sorted(l, j, k)
            }
        };
        let clear = (0..m)
            .all(|j| (j + 1..m).all(|k| (k + 1..m).all(|l| sorted(j, k, l).abs() > FAST_MARGIN)));
        if clear {
            if let Some(v) = hull::decide_with(m, unit_det, HULL_TOL) {
                return v;
            }
        }
        g.move_contact(finger, s);
        hull::verdict(g, HULL_TOL)
    }
}
