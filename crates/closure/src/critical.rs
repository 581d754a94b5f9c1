//! Critical friction: the least coefficient `mu*`, shared by every frictional contact, for which
//! a grasp has closure.
//!
//! Frictionless contacts stay frictionless and each frictional contact's own `mu` is replaced by
//! the shared one. Closure is monotone in `mu` (the friction cones grow), so the set of `mu` with
//! closure is an interval `(mu*, inf)`. Each primitive wrench `n ± mu t` (moment included) is
//! affine in `mu`, so every 3x3 determinant of primitive wrenches is a polynomial in `mu` of
//! degree at most 3 (multi-affine in three wrenches), and the verdict, a function of their signs,
//! can change only at their roots. So `mu*` is found exactly as a root:
//!
//! 1. the cubic of every triple, from the wrenches' parts at `mu = 0` and per unit `mu`
//!    (`det(a_j + mu b_j, a_k + mu b_k, a_l + mu b_l)`, expanded by multilinearity);
//! 2. its roots in `(MU_MIN, MU_MAX)`, isolated between the roots of its derivative and
//!    polished by safeguarded Newton steps to the last bits;
//! 3. the roots sorted; between two consecutive ones the verdict is constant, decided once
//!    from the cubics' signs at the geometric middle (the exact hull test on the grasp when a
//!    value is below [`FAST_MARGIN`] for unit wrenches); monotonicity makes this a binary search
//!    for the first interval with closure, whose left end is `mu*`.
//!
//! `Zero` when the grasp has closure between `MU_MIN` and the first root, hence at `MU_MIN`
//! already (two antipodal frictional fingers); `Never` when it has none between the last root and
//! `MU_MAX`, hence nowhere below `MU_MAX` (three frictionless fingers; normals that cannot be
//! balanced).

use crate::grasp::Grasp;
use crate::hull::{self, Verdict, HULL_TOL};
use crate::model::{ContactModel, MU_MAX, MU_MIN};
use crate::wrench::Wrench;
use crate::Contact;

/// Below this, a determinant of unit wrenches from its cubic is left to the exact test.
pub const FAST_MARGIN: f64 = 1e-9;
use polygrasp_geometry::{cross, Polygon};

/// The critical coefficient of friction of a grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CriticalMu {
    /// Closure holds for every `mu > 0` (at `MU_MIN` already).
    Zero,
    /// The least `mu` with closure: closure for every `mu` above, none at or below.
    At(f64),
    /// No `mu` up to `MU_MAX` gives closure.
    Never,
}

impl CriticalMu {
    /// The value as a number: `Some(0.0)`, `Some(mu*)`, or `None` (never).
    pub fn value(&self) -> Option<f64> {
        match self {
            CriticalMu::Zero => Some(0.0),
            CriticalMu::At(mu) => Some(*mu),
            CriticalMu::Never => None,
        }
    }
}

/// The grasp `grasp` (its contacts on `polygon`) with every frictional contact's coefficient set
/// to `mu`.
fn with_mu(polygon: &Polygon, grasp: &Grasp, mu: f64) -> Option<Grasp> {
    let contacts: Vec<Contact> = grasp
        .contacts()
        .iter()
        .map(|c| Contact {
            edge: c.edge,
            s: c.s,
            model: match c.model {
                ContactModel::Frictional { .. } => ContactModel::Frictional { mu },
                ContactModel::Frictionless => ContactModel::Frictionless,
            },
        })
        .collect();
    Grasp::new(polygon, Some(grasp.center()), &contacts).ok()
}

/// The cubic `c0 + c1 mu + c2 mu^2 + c3 mu^3`.
#[derive(Debug, Clone, Copy)]
struct Cubic([f64; 4]);

impl Cubic {
    fn at(&self, x: f64) -> f64 {
        let c = &self.0;
        ((c[3] * x + c[2]) * x + c[1]) * x + c[0]
    }

    fn slope(&self, x: f64) -> f64 {
        let c = &self.0;
        (3.0 * c[3] * x + 2.0 * c[2]) * x + c[1]
    }

    /// Brackets of its roots in `(lo, hi)` where it changes sign, each narrowed by halving in
    /// log scale to less than a factor of two (Newton from far off crawls), tagged with `id`.
    fn brackets(&self, lo: f64, hi: f64, id: usize, out: &mut Vec<Bracket>) {
        let c = &self.0;
        if c[0] == 0.0 && c[3] == 0.0 && c[2] != 0.0 {
            // The triples holding both cone edges of one contact: det(n + mu t, n - mu t, w) =
            // -2 mu det(n, t, w), exactly zero at mu = 0 and in mu^3 (two equal columns), so
            // mu (c1 + c2 mu): one root, in closed form.
            let r = -c[1] / c[2];
            if r > lo && r < hi {
                out.push(Bracket {
                    lo: r,
                    hi: r,
                    rising: c[2] > 0.0,
                    id,
                });
            }
            return;
        }
        // The derivative's roots split the range into monotone pieces.
        let mut cuts = [lo, hi, hi, hi];
        let mut count = 1;
        let (a, b, cc) = (3.0 * c[3], 2.0 * c[2], c[1]);
        if a != 0.0 {
            let disc = b * b - 4.0 * a * cc;
            if disc > 0.0 {
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                for r in [q / a, if q != 0.0 { cc / q } else { f64::NAN }] {
                    if r > lo && r < hi {
                        cuts[count] = r;
                        count += 1;
                    }
                }
            }
        } else if b != 0.0 {
            let r = -cc / b;
            if r > lo && r < hi {
                cuts[count] = r;
                count += 1;
            }
        }
        cuts[count] = hi;
        let cuts = &mut cuts[..count + 1];
        cuts.sort_by(f64::total_cmp);
        for w in cuts.windows(2) {
            let (mut x0, mut x1) = (w[0], w[1]);
            let (f0, f1) = (self.at(x0), self.at(x1));
            if f0 == 0.0 || f1 == 0.0 || (f0 > 0.0) == (f1 > 0.0) {
                continue;
            }
            let rising = f1 > 0.0;
            while x1 > 2.0 * x0 {
                let mid = (x0 * x1).sqrt();
                let f = self.at(mid);
                if f == 0.0 {
                    (x0, x1) = (mid, mid);
                    break;
                }
                if (f > 0.0) == rising {
                    x1 = mid;
                } else {
                    x0 = mid;
                }
            }
            out.push(Bracket {
                lo: x0,
                hi: x1,
                rising,
                id,
            });
        }
    }

    /// The root in `bracket` to the last bits: safeguarded Newton, bisection in log scale when
    /// a step leaves the bracket.
    fn polish(&self, bracket: &Bracket) -> f64 {
        let (mut x0, mut x1, rising) = (bracket.lo, bracket.hi, bracket.rising);
        let mut x = 0.5 * (x0 + x1);
        if x0 == x1 {
            return x0;
        }
        for _ in 0..200 {
            let f = self.at(x);
            if f == 0.0 {
                break;
            }
            if (f > 0.0) == rising {
                x1 = x;
            } else {
                x0 = x;
            }
            let d = self.slope(x);
            let step = if d != 0.0 { x - f / d } else { f64::NAN };
            let next = if step > x0 && step < x1 {
                step
            } else {
                (x0 * x1).sqrt()
            };
            // Converged: the step is at the last bits, or the bracket is.
            let done = (next - x).abs() <= 2.0 * f64::EPSILON * x || x1 - x0 <= f64::EPSILON * x1;
            x = next;
            if done {
                break;
            }
        }
        x
    }
}

/// A bracket of one cubic's root: the cubic (`id`) changes sign in `[lo, hi]`, from negative to
/// positive when `rising`.
#[derive(Debug, Clone, Copy)]
struct Bracket {
    lo: f64,
    hi: f64,
    rising: bool,
    id: usize,
}

/// The critical friction of `grasp` (see the module's doc). The grasp's own coefficients are
/// ignored; its center only scales the moments, which does not change any verdict.
///
/// ```
/// use polygrasp_closure::critical::{critical_mu, CriticalMu};
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
/// // Two fingers on opposite sides of the unit square, the line between them at an angle
/// // whose tangent is 0.4 to the normals: they hold exactly when mu > 0.4.
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.3, 1.0), Contact::frictional(2, 0.3, 1.0)]).unwrap();
/// match critical_mu(&square, &g) {
///     CriticalMu::At(mu) => assert!((mu - 0.4).abs() < 1e-12, "{mu}"),
///     other => panic!("{other:?}"),
/// }
/// ```
pub fn critical_mu(polygon: &Polygon, grasp: &Grasp) -> CriticalMu {
    let exact = |mu: f64| {
        with_mu(polygon, grasp, mu).is_some_and(|g| hull::verdict(&g, HULL_TOL) == Verdict::Closure)
    };
    if !grasp.contacts().iter().any(|c| c.model.is_frictional()) {
        // No friction to find: the verdict does not depend on mu.
        return if exact(1.0) {
            CriticalMu::Zero
        } else {
            CriticalMu::Never
        };
    }
    // The wrenches' parts: w(mu) = a + mu b, in the grasp's local frame.
    let (origin, scale) = grasp.local_frame();
    let mut a: Vec<Wrench> = Vec::with_capacity(8);
    let mut b: Vec<Wrench> = Vec::with_capacity(8);
    for c in grasp.contacts() {
        let r = c.point - origin;
        let n = Wrench::new(c.normal.x, c.normal.y, cross(&r, &c.normal) / scale);
        let t = Wrench::new(c.tangent.x, c.tangent.y, cross(&r, &c.tangent) / scale);
        if c.model.is_frictional() {
            a.extend([n, n]);
            b.extend([t, -t]);
        } else {
            a.push(n);
            b.push(Wrench::zeros());
        }
    }
    let m = a.len();
    let det = |x: &Wrench, y: &Wrench, z: &Wrench| x.cross(y).dot(z);
    // The cubic of every sorted triple j < k < l, in that order.
    let mut cubics = Vec::with_capacity(m * (m - 1) * (m - 2) / 6);
    for j in 0..m {
        for k in j + 1..m {
            for l in k + 1..m {
                let (aj, ak, al, bj, bk, bl) = (&a[j], &a[k], &a[l], &b[j], &b[k], &b[l]);
                cubics.push(Cubic([
                    det(aj, ak, al),
                    det(bj, ak, al) + det(aj, bk, al) + det(aj, ak, bl),
                    det(bj, bk, al) + det(bj, ak, bl) + det(aj, bk, bl),
                    det(bj, bk, bl),
                ]));
            }
        }
    }
    // Every ordered determinant at mu, `table[(j m + k) m + l]` (zero for a repeated index).
    let table = std::cell::RefCell::new(vec![0.0; m * m * m]);
    let inv = std::cell::RefCell::new(vec![0.0; m]);
    // The verdict at mu from the cubics' signs (unit wrenches), as the sweeps decide from their
    // affine determinants; the exact test on the grasp when a value is near zero.
    let closes = |mu: f64| {
        let mut inv = inv.borrow_mut();
        let mut table = table.borrow_mut();
        for j in 0..m {
            inv[j] = 1.0 / (a[j] + b[j] * mu).norm();
        }
        let mut smallest = f64::INFINITY;
        let mut at = 0;
        let idx = |p: usize, q: usize, r: usize| (p * m + q) * m + r;
        for j in 0..m {
            for k in j + 1..m {
                for l in k + 1..m {
                    let d = cubics[at].at(mu) * inv[j] * inv[k] * inv[l];
                    smallest = smallest.min(d.abs());
                    at += 1;
                    for (p, q, r, v) in [
                        (j, k, l, d),
                        (k, l, j, d),
                        (l, j, k, d),
                        (k, j, l, -d),
                        (j, l, k, -d),
                        (l, k, j, -d),
                    ] {
                        table[idx(p, q, r)] = v;
                    }
                }
            }
        }
        if smallest > FAST_MARGIN {
            let t = &*table;
            if let Some(v) = hull::decide_with(m, |j, k, l| t[idx(j, k, l)], HULL_TOL) {
                if v != Verdict::Boundary {
                    return v == Verdict::Closure;
                }
            }
        }
        drop(table);
        exact(mu)
    };
    // Every root's bracket, then clusters of overlapping brackets: between two clusters (in a
    // gap) no cubic changes sign, so the verdict is constant there and known from one test.
    let mut brackets = Vec::new();
    for (id, c) in cubics.iter().enumerate() {
        c.brackets(MU_MIN, MU_MAX, id, &mut brackets);
    }
    brackets.sort_by(|x, y| x.lo.total_cmp(&y.lo));
    let mut clusters: Vec<(f64, f64, usize, usize)> = Vec::new();
    for (i, b) in brackets.iter().enumerate() {
        match clusters.last_mut() {
            Some(last) if b.lo <= last.1 => {
                last.1 = last.1.max(b.hi);
                last.3 = i + 1;
            }
            _ => clusters.push((b.lo, b.hi, i, i + 1)),
        }
    }
    // Gap g runs from the end of cluster g - 1 (MU_MIN for g = 0) to the start of cluster g
    // (MU_MAX for the last); an empty gap cannot be tested.
    let gap = |g: usize| {
        let lo = if g == 0 { MU_MIN } else { clusters[g - 1].1 };
        let hi = clusters.get(g).map_or(MU_MAX, |c| c.0);
        (hi > lo).then(|| (lo * hi).sqrt())
    };
    // The common case in one pass: the signs of every cubic at the start, then each root in
    // order flips its cubic's sign; closure holds exactly when every pair of wrenches has a
    // determinant of each sign (the hull test's condition), so the first root after which every
    // pair does is mu*. Confirmed by two verdicts either side of it; anything the signs alone
    // cannot tell (an identically zero cubic, a sign exactly zero) goes to the search below.
    if let Some((prev, mu, next)) = sweep(&cubics, &brackets, &clusters, m) {
        if !closes((prev * mu).sqrt()) && closes((mu * next).sqrt()) {
            return CriticalMu::At(mu);
        }
    }
    let Some(last_gap) = gap(clusters.len()) else {
        return CriticalMu::Never;
    };
    if !closes(last_gap) {
        return CriticalMu::Never;
    }
    // The first gap with closure; the verdict changes inside the cluster before it.
    let (mut lo, mut hi) = (0usize, clusters.len());
    while lo < hi {
        let mid = (lo + hi) / 2;
        match gap(mid) {
            Some(x) if closes(x) => hi = mid,
            Some(_) => lo = mid + 1,
            // An empty gap: judge it by the cluster's right end instead, as the next gap.
            None => lo = mid + 1,
        }
    }
    if lo == 0 {
        return CriticalMu::Zero;
    }
    // Within the cluster: its roots to the last bits, sorted; the first interval between them
    // (the one after the gap before is without closure) that has closure starts at mu*.
    let (_, _, from, to) = clusters[lo - 1];
    let mut roots: Vec<f64> = brackets[from..to]
        .iter()
        .map(|b| cubics[b.id].polish(b))
        .collect();
    roots.sort_by(f64::total_cmp);
    roots.dedup();
    // (The last root needs no test: after it comes the gap with closure.)
    let (mut a, mut z) = (0usize, roots.len() - 1);
    while a < z {
        let mid = (a + z) / 2;
        if closes((roots[mid] * roots[mid + 1]).sqrt()) {
            z = mid;
        } else {
            a = mid + 1;
        }
    }
    CriticalMu::At(roots[a])
}

/// The sign sweep of [`critical_mu`]'s fast path: `(before, mu*, after)` when the signs decide
/// it, `before` and `after` the roots (or the bounds of their clusters, or of the range) on
/// either side, else `None`.
fn sweep(
    cubics: &[Cubic],
    brackets: &[Bracket],
    clusters: &[(f64, f64, usize, usize)],
    m: usize,
) -> Option<(f64, f64, f64)> {
    if cubics.iter().any(|c| c.0.iter().all(|&x| x == 0.0)) {
        return None;
    }
    // The signs just above MU_MIN: at the middle of the first gap, or MU_MIN itself.
    let start = match clusters.first() {
        Some(c) if c.0 > MU_MIN => (MU_MIN * c.0).sqrt(),
        Some(_) => MU_MIN,
        None => return None,
    };
    let mut sign: Vec<i8> = Vec::with_capacity(cubics.len());
    for c in cubics {
        let v = c.at(start);
        if v == 0.0 {
            return None;
        }
        sign.push(if v > 0.0 { 1 } else { -1 });
    }
    // Pair counts: a sorted triple (a, b, c) counts for (a, b) with its sign, for (a, c)
    // against it, for (b, c) with it.
    let mut triples = Vec::with_capacity(cubics.len());
    for a in 0..m {
        for b in a + 1..m {
            for c in b + 1..m {
                triples.push([(a * m + b, 1i8), (a * m + c, -1), (b * m + c, 1)]);
            }
        }
    }
    let (mut pos, mut neg) = (vec![0u16; m * m], vec![0u16; m * m]);
    for (t, pairs) in triples.iter().enumerate() {
        for &(p, d) in pairs {
            if sign[t] * d > 0 {
                pos[p] += 1;
            } else {
                neg[p] += 1;
            }
        }
    }
    let ok = |pos: &[u16], neg: &[u16], p: usize| pos[p] > 0 && neg[p] > 0;
    let mut bad = 0;
    for a in 0..m {
        for b in a + 1..m {
            bad += usize::from(!ok(&pos, &neg, a * m + b));
        }
    }
    if bad == 0 {
        // Closure from the start: the search says zero.
        return None;
    }
    let mut order: Vec<(f64, usize)> = Vec::with_capacity(8);
    for (ci, &(_, _, from, to)) in clusters.iter().enumerate() {
        // The cluster's roots in order (one root needs no polishing to be ordered).
        // (One buffer for every cluster: a lone root needs no polishing to be ordered.)
        order.clear();
        if to - from == 1 {
            order.push((brackets[from].lo, from));
        } else {
            order.extend(
                brackets[from..to]
                    .iter()
                    .enumerate()
                    .map(|(i, b)| (cubics[b.id].polish(b), from + i)),
            );
            order.sort_by(|x, y| x.0.total_cmp(&y.0));
        }
        for (oi, &(_, bi)) in order.iter().enumerate() {
            let t = brackets[bi].id;
            for &(p, d) in &triples[t] {
                let was = ok(&pos, &neg, p);
                if sign[t] * d > 0 {
                    pos[p] -= 1;
                    neg[p] += 1;
                } else {
                    neg[p] -= 1;
                    pos[p] += 1;
                }
                let now = ok(&pos, &neg, p);
                if was && !now {
                    bad += 1;
                } else if !was && now {
                    bad -= 1;
                }
            }
            sign[t] = -sign[t];
            if bad == 0 {
                let mu = if to - from == 1 {
                    cubics[t].polish(&brackets[bi])
                } else {
                    order[oi].0
                };
                let before = if oi > 0 {
                    order[oi - 1].0
                } else if ci > 0 {
                    clusters[ci - 1].1
                } else {
                    MU_MIN
                };
                let after = match order.get(oi + 1) {
                    Some(o) => o.0,
                    None => clusters.get(ci + 1).map_or(MU_MAX, |c| c.0),
                };
                return (before < mu && mu < after).then_some((before, mu, after));
            }
        }
    }
    None
}
