//! The closure set of one finger along its edge, from the affine determinants.
//!
//! Every determinant `D(s)` of three primitive wrenches is affine in the moving finger's `s` (see
//! [`crate::slide`](mod@crate::slide)), so it is known everywhere from its values at `s = 0` and `s = 1`. The
//! verdict can change only at the roots of those that involve the moving finger; between two
//! roots it is decided once, at the midpoint, from the table of all determinants evaluated there
//! and scaled to unit wrenches ([`hull::decide_with`]). When any of them is within
//! [`FAST_MARGIN`] of zero there (a structural zero, such as two equal wrenches), the exact,
//! three-valued test on the grasp itself decides instead ([`hull::verdict`]).

use crate::Interval;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::{Grasp, Wrench};
use polygrasp_geometry::{Point, Vector};

/// Below this, a determinant of unit wrenches evaluated from its affine form is left to the
/// exact test.
pub const FAST_MARGIN: f64 = 1e-9;

/// The rounding of a determinant's end values, relative to the product of its wrenches' norms:
/// a value within it is taken as zero.
pub const ROUNDING: f64 = 1e-14;

/// The resolution of a sweep, in edge parameter: breakpoints closer than this are one, and a
/// root this close to an end of the edge is the vertex itself, where no contact can be (rounding
/// turns a root at the vertex into one at `1e-16`, and a sliver of that width means nothing; the
/// fuzzer found one).
pub const RESOLUTION: f64 = 1e-12;

/// The frame a sweep of `finger` decides in: moments about the mean of the other contacts and
/// the ends of the finger's edge, divided by the largest distance from it to one of them. Fixed
/// for the whole sweep (so the determinants stay affine in `s`), near the contacts (so a center
/// far away, as on a polygon with a long spike, costs no precision), and with the same signs as
/// about the center (see [`Grasp::primitive_wrenches_about`]).
pub fn sweep_frame(g: &Grasp, finger: usize) -> (Point, f64) {
    let c = g.contacts();
    let mut pts: Vec<Point> = c
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != finger)
        .map(|(_, k)| k.point)
        .collect();
    pts.push(c[finger].edge_start);
    pts.push(c[finger].edge_end);
    let origin =
        Point::from(pts.iter().fold(Vector::zeros(), |a, p| a + p.coords) / pts.len() as f64);
    let scale = pts.iter().map(|p| (p - origin).norm()).fold(0.0, f64::max);
    if scale > 0.0 && scale.is_finite() {
        (origin, scale)
    } else {
        (g.center(), g.rho())
    }
}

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
        // A fold from +0: `sum()` of no intervals would be -0.
        self.intervals.iter().fold(0.0, |acc, iv| acc + iv.width())
    }
}

/// Reusable buffers for many sweeps (a map's rows, an atlas's cells).
#[derive(Debug, Default)]
pub struct Sweeper {
    alpha: Vec<f64>,
    gamma: Vec<f64>,
    w0: Vec<Wrench>,
    dw: Vec<Wrench>,
    inv_norms: Vec<f64>,
    table: Vec<f64>,
    roots: Vec<f64>,
    flips: Vec<(f64, usize)>,
    sign: Vec<i8>,
    pos: Vec<u8>,
    neg: Vec<u8>,
    /// Leave undecided whether an isolated breakpoint between two closure pieces has closure
    /// (the pieces are then two intervals either way).
    pieces_only: bool,
}

impl Sweeper {
    /// Fresh buffers.
    pub fn new() -> Sweeper {
        Sweeper::default()
    }

    /// Fresh buffers for sweeps that need the closure set only up to single points, as a
    /// measure (the sampler's, the atlas's): where two closure pieces meet at a breakpoint, they
    /// are kept as two intervals, without deciding by the exact test whether the point itself
    /// has closure; and a piece the exact test decides is only asked whether it has closure, not
    /// whether it is on the boundary (none is listed `undecided`; such a piece has no closure,
    /// as it has none for [`Sweeper::new`]). The intervals' union differs from
    /// [`Sweeper::new`]'s by finitely many points.
    pub fn pieces_only() -> Sweeper {
        Sweeper {
            pieces_only: true,
            ..Sweeper::default()
        }
    }

    /// The closure set of contact `finger` of `g` along its edge, with its current model. `g`'s
    /// contact `finger` is left at an arbitrary place.
    pub fn closure_set(&mut self, g: &mut Grasp, finger: usize) -> ClosureSet {
        let offset: usize = g.contacts()[..finger]
            .iter()
            .map(|c| c.model.num_primitives())
            .sum();
        let moving = offset..offset + g.contacts()[finger].model.num_primitives();
        let (origin, scale) = sweep_frame(g, finger);
        g.move_contact(finger, 0.0);
        let at0 = g.primitive_wrenches_about(&origin, scale);
        g.move_contact(finger, 1.0);
        let at1 = g.primitive_wrenches_about(&origin, scale);
        let (a0, a1) = (at0.as_slice(), at1.as_slice());
        let m = a0.len();
        self.w0.clear();
        self.w0.extend_from_slice(a0);
        self.dw.clear();
        self.dw.extend(a0.iter().zip(a1).map(|(x, y)| y - x));
        // (Only sorted triples are read, and every one is written below: the buffers need only
        // be long enough, not cleared.)
        grow(&mut self.alpha, m * m * m);
        grow(&mut self.gamma, m * m * m);
        self.roots.clear();
        self.flips.clear();
        let mut structural = false;
        let det = |w: &[Wrench], j: usize, k: usize, l: usize| w[j].cross(&w[k]).dot(&w[l]);
        let scale: Vec<f64> = a0
            .iter()
            .zip(a1)
            .map(|(x, y)| x.norm().max(y.norm()))
            .collect();
        for j in 0..m {
            for k in j + 1..m {
                for l in k + 1..m {
                    let (mut d0, mut d1) = (det(a0, j, k, l), det(a1, j, k, l));
                    // An end value within rounding of zero is zero: its root is the vertex
                    // itself. (On a thin edge of a large polygon a determinant moves by only
                    // L / rho per unit s, so a rounded zero would make a root at 1e-11.)
                    let unit = scale[j] * scale[k] * scale[l];
                    if d0.abs() <= ROUNDING * unit {
                        d0 = 0.0;
                    }
                    if d1.abs() <= ROUNDING * unit {
                        d1 = 0.0;
                    }
                    let at = (j * m + k) * m + l;
                    self.alpha[at] = d0;
                    self.gamma[at] = d1 - d0;
                    // Near zero at both ends, hence everywhere: a structural zero, which the
                    // sign bookkeeping cannot honour.
                    structural |= d0.abs().max(d1.abs()) <= FAST_MARGIN * unit;
                    let involved =
                        moving.contains(&j) || moving.contains(&k) || moving.contains(&l);
                    if !involved || (d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0) || d0 == d1 {
                        continue;
                    }
                    let s = d0 / (d0 - d1);
                    if s > RESOLUTION && s < 1.0 - RESOLUTION {
                        self.roots.push(s);
                        self.flips.push((s, at));
                    }
                }
            }
        }
        self.roots.sort_by(f64::total_cmp);
        // Roots closer than the resolution are one breakpoint.
        self.roots.dedup_by(|a, b| (*a - *b).abs() <= RESOLUTION);

        let mut set = ClosureSet {
            breakpoints: self.roots.clone(),
            ..ClosureSet::default()
        };
        if !structural {
            self.sign_sweep(g, finger, m, &mut set);
            return set;
        }
        let mut lo = 0.0;
        for i in 0..=self.roots.len() {
            let hi = self.roots.get(i).copied().unwrap_or(1.0);
            let piece = Interval { lo, hi };
            match self.verdict_at(g, finger, m, 0.5 * (lo + hi)) {
                Verdict::Closure => match set.intervals.last_mut() {
                    // Adjacent closure pieces: one interval unless the root between them is an
                    // isolated point without closure.
                    Some(last)
                        if last.hi == lo
                            && !self.pieces_only
                            && self.closure_at_root(g, finger, m, lo) =>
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

    /// Whether the grasp has closure exactly at the breakpoint `s`, where the determinants whose
    /// root it is vanish: those (every table entry within [`FAST_MARGIN`] of zero there) are taken
    /// as exact zeros, which count as neither sign. Only whether an interval is split at this one
    /// point depends on it.
    fn closure_at_root(&mut self, g: &mut Grasp, finger: usize, m: usize, s: f64) -> bool {
        self.fill_table(m, s, true);
        let table = &self.table;
        match hull::decide_with(m, |j, k, l| table[(j * m + k) * m + l], HULL_TOL) {
            Some(v) => v == Verdict::Closure,
            None => {
                g.move_contact(finger, s);
                hull::verdict(g, HULL_TOL) == Verdict::Closure
            }
        }
    }

    /// The closure set without structural zeros: every determinant is a non-degenerate affine
    /// function, so its sign is constant between breakpoints and flips at its own root. Keeps,
    /// for each pair `(j, k)`, how many `det(j, k, l)` are positive and negative; closure holds
    /// exactly when every pair has both. Each breakpoint updates only the pairs of the
    /// determinants whose root it is, and closure at the breakpoint itself is read with those
    /// determinants at zero (by the exact test when a pair turns parallel there).
    fn sign_sweep(&mut self, g: &mut Grasp, finger: usize, m: usize, set: &mut ClosureSet) {
        self.sign.clear();
        self.sign.resize(m * m * m, 0);
        self.pos.clear();
        self.pos.resize(m * m, 0);
        self.neg.clear();
        self.neg.resize(m * m, 0);
        // Signs on the first piece, at its midpoint.
        let first = 0.5 * self.roots.first().copied().unwrap_or(1.0);
        let mut bad = m * (m - 1) / 2;
        let tri = |a: usize, b: usize, c: usize| (a * m + b) * m + c;
        for a in 0..m {
            for b in a + 1..m {
                for c in b + 1..m {
                    let at = tri(a, b, c);
                    let v = self.alpha[at] + self.gamma[at] * first;
                    self.sign[at] = if v > 0.0 { 1 } else { -1 };
                }
            }
        }
        // A triple (a, b, c) counts for pair (a, b) with its sign, for (a, c) against it (the
        // odd permutation (a, c, b)) and for (b, c) with it (the even (b, c, a)).
        let pairs = |at: usize| {
            let (a, b, c) = (at / (m * m), at / m % m, at % m);
            [(a * m + b, 1i8), (a * m + c, -1), (b * m + c, 1)]
        };
        let ok = |pos: &[u8], neg: &[u8], p: usize| pos[p] > 0 && neg[p] > 0;
        for a in 0..m {
            for b in a + 1..m {
                for c in b + 1..m {
                    let at = tri(a, b, c);
                    for (p, dir) in pairs(at) {
                        if self.sign[at] * dir > 0 {
                            self.pos[p] += 1;
                        } else {
                            self.neg[p] += 1;
                        }
                    }
                }
            }
        }
        for j in 0..m {
            for k in j + 1..m {
                bad -= usize::from(ok(&self.pos, &self.neg, j * m + k));
            }
        }
        self.flips.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut lo = 0.0;
        let mut f = 0;
        let mut closed_before = false;
        for i in 0..=self.roots.len() {
            let hi = self.roots.get(i).copied().unwrap_or(1.0);
            let closure = bad == 0;
            if closure {
                match set.intervals.last_mut() {
                    Some(last) if closed_before && last.hi == lo => last.hi = hi,
                    _ => set.intervals.push(Interval { lo, hi }),
                }
            }
            if i == self.roots.len() {
                break;
            }
            // Cross the breakpoint: take out the determinants that vanish here, read closure at
            // the point itself, then put them back with the other sign.
            let r = hi;
            let start = f;
            while f < self.flips.len() && self.flips[f].0 <= r + RESOLUTION {
                for (p, dir) in pairs(self.flips[f].1) {
                    let was = ok(&self.pos, &self.neg, p);
                    if self.sign[self.flips[f].1] * dir > 0 {
                        self.pos[p] -= 1;
                    } else {
                        self.neg[p] -= 1;
                    }
                    bad += usize::from(was && !ok(&self.pos, &self.neg, p));
                }
                f += 1;
            }
            closed_before = closure && bad == 0;
            if closure && bad > 0 && !self.pieces_only {
                // A pair with no nonzero determinant left is two wrenches that turn parallel
                // here: it spans no plane and constrains nothing, which the counts cannot tell
                // from a failing pair. The exact test decides such a point.
                let silent = (0..m).any(|j| {
                    (j + 1..m).any(|k| self.pos[j * m + k] == 0 && self.neg[j * m + k] == 0)
                });
                if silent {
                    g.move_contact(finger, r);
                    closed_before = hull::verdict(g, HULL_TOL) == Verdict::Closure;
                }
            }
            for &(_, at) in &self.flips[start..f] {
                self.sign[at] = -self.sign[at];
                for (p, dir) in pairs(at) {
                    let was = ok(&self.pos, &self.neg, p);
                    if self.sign[at] * dir > 0 {
                        self.pos[p] += 1;
                    } else {
                        self.neg[p] += 1;
                    }
                    bad -= usize::from(!was && ok(&self.pos, &self.neg, p));
                }
            }
            lo = hi;
        }
    }

    /// Fills `table` with every ordered `det(j, k, l)` of unit wrenches at `s` (zero when two
    /// indices repeat), from the sorted affine coefficients and the sign of the permutation.
    /// With `snap`, values within [`FAST_MARGIN`] of zero become exact zeros. Returns the
    /// smallest magnitude among the sorted triples.
    fn fill_table(&mut self, m: usize, s: f64, snap: bool) -> f64 {
        self.unit_norms(s);
        // (Every ordered triple of distinct indices is written below, and no other is read.)
        grow(&mut self.table, m * m * m);
        let mut smallest = f64::INFINITY;
        let idx = |a: usize, b: usize, c: usize| (a * m + b) * m + c;
        for a in 0..m {
            for b in a + 1..m {
                for c in b + 1..m {
                    let at = idx(a, b, c);
                    let mut d = (self.alpha[at] + self.gamma[at] * s)
                        * (self.inv_norms[a] * self.inv_norms[b] * self.inv_norms[c]);
                    smallest = smallest.min(d.abs());
                    if snap && d.abs() <= FAST_MARGIN {
                        d = 0.0;
                    }
                    for (p, q, r, sign) in [
                        (a, b, c, d),
                        (b, c, a, d),
                        (c, a, b, d),
                        (b, a, c, -d),
                        (a, c, b, -d),
                        (c, b, a, -d),
                    ] {
                        self.table[idx(p, q, r)] = sign;
                    }
                }
            }
        }
        smallest
    }

    /// The wrenches' inverse norms with the moving finger at `s`, into `inv_norms`.
    fn unit_norms(&mut self, s: f64) {
        self.inv_norms.clear();
        self.inv_norms.extend(
            self.w0
                .iter()
                .zip(&self.dw)
                .map(|(w, d)| 1.0 / (w + d * s).norm()),
        );
    }

    /// The exact verdict of `g`; for a measure ([`Sweeper::pieces_only`]) closure or not, without
    /// the search for a boundary move.
    fn exact_verdict(&self, g: &Grasp) -> Verdict {
        if !self.pieces_only {
            hull::verdict(g, HULL_TOL)
        } else if hull::has_closure(g, HULL_TOL) {
            Verdict::Closure
        } else {
            Verdict::NoClosure
        }
    }

    /// The verdict with the moving finger at `s`, from the affine table where it settles it,
    /// else from the exact test.
    ///
    /// A determinant beyond [`FAST_MARGIN`] has its exact sign; one within it (a structural
    /// zero, or one near its root) is taken as undecided, as a value in the exact test's band is.
    /// So a pair whose determinants are all beyond it and of one sign is a facet (no closure), and
    /// every pair having both signs beyond it is closure: the exact test says the same, as its
    /// band is narrower. Anything else (a pair resting on a value within the margin) goes to the
    /// exact test on the grasp. (Structural zeros, as of three lines of action through one
    /// point on a regular polygon, would otherwise send every piece there.)
    fn verdict_at(&mut self, g: &mut Grasp, finger: usize, m: usize, s: f64) -> Verdict {
        if m <= hull::SIGNS_MAX {
            // The signs straight from the sorted triples' affine forms, without the table.
            self.unit_norms(s);
            let inv = &self.inv_norms;
            let (mut negative, mut weak, mut bit) = (0u64, 0u64, 0);
            for c in 2..m {
                for b in 1..c {
                    for a in 0..b {
                        let at = (a * m + b) * m + c;
                        let d = (self.alpha[at] + self.gamma[at] * s) * (inv[a] * inv[b] * inv[c]);
                        negative |= u64::from(d < 0.0) << bit;
                        weak |= u64::from(d.is_nan() || d.abs() <= FAST_MARGIN) << bit;
                        bit += 1;
                    }
                }
            }
            if let Some(v) = hull::decide_signs(m, negative, weak) {
                return v;
            }
            g.move_contact(finger, s);
            return self.exact_verdict(g);
        }
        self.fill_table(m, s, false);
        let table = &self.table;
        // Within the margin: a tiny positive value, which counts as a sign only in the band, so
        // that no pair holding one is a firm facet or a firm pair of both signs.
        let det = |j: usize, k: usize, l: usize| {
            let d = table[(j * m + k) * m + l];
            if d.abs() <= FAST_MARGIN {
                0.5 * FAST_MARGIN
            } else {
                d
            }
        };
        match hull::decide_with(m, det, FAST_MARGIN) {
            Some(v @ (Verdict::Closure | Verdict::NoClosure)) => v,
            _ => {
                g.move_contact(finger, s);
                self.exact_verdict(g)
            }
        }
    }
}

/// Makes `buffer` at least `len` long (new entries zero), keeping what it holds.
fn grow(buffer: &mut Vec<f64>, len: usize) {
    if buffer.len() < len {
        buffer.resize(len, 0.0);
    }
}
