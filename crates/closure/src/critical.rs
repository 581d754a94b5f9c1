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

    /// Its roots in `(lo, hi)` where it changes sign, each to the last bits.
    fn roots(&self, lo: f64, hi: f64, out: &mut Vec<f64>) {
        let c = &self.0;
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
            // Safeguarded Newton inside the bracket, bisection (in log scale: the range spans
            // twelve orders) when a step leaves it.
            let rising = f1 > 0.0;
            // A few halvings in log scale first, until the bracket spans less than a factor of
            // two: Newton from far off crawls.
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
            let mut x = 0.5 * (x0 + x1);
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
                let done =
                    (next - x).abs() <= 2.0 * f64::EPSILON * x || x1 - x0 <= f64::EPSILON * x1;
                x = next;
                if done {
                    break;
                }
            }
            out.push(x);
        }
    }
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
    // The cubic of every sorted triple j < k < l, in that order; `first[j * m + k]` is where
    // the triples of the pair (j, k) start.
    let mut cubics = Vec::with_capacity(m * (m - 1) * (m - 2) / 6);
    let mut first = vec![0usize; m * m];
    for j in 0..m {
        for k in j + 1..m {
            first[j * m + k] = cubics.len().wrapping_sub(k + 1);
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
    // Index of the sorted triple (j, k, l): first[j m + k] + l (wrapping: `first` holds the
    // start less k + 1).
    let index = |j: usize, k: usize, l: usize| first[j * m + k].wrapping_add(l);
    let values = std::cell::RefCell::new(vec![0.0; cubics.len()]);
    let inv = std::cell::RefCell::new(vec![0.0; m]);
    // The verdict at mu from the cubics' signs (unit wrenches), as the sweeps decide from their
    // affine determinants; the exact test on the grasp when a value is near zero.
    let closes = |mu: f64| {
        let mut inv = inv.borrow_mut();
        let mut values = values.borrow_mut();
        for j in 0..m {
            inv[j] = 1.0 / (a[j] + b[j] * mu).norm();
        }
        let mut smallest = f64::INFINITY;
        let mut at = 0;
        for j in 0..m {
            for k in j + 1..m {
                for l in k + 1..m {
                    let d = cubics[at].at(mu) * inv[j] * inv[k] * inv[l];
                    smallest = smallest.min(d.abs());
                    values[at] = d;
                    at += 1;
                }
            }
        }
        let signed = |j: usize, k: usize, l: usize| {
            let (mut x, mut sign) = ([j, k, l], 1.0);
            // Sort the three indices, counting swaps; a repeated index is a zero.
            for (p, q) in [(0, 1), (1, 2), (0, 1)] {
                if x[p] > x[q] {
                    x.swap(p, q);
                    sign = -sign;
                }
            }
            if x[0] == x[1] || x[1] == x[2] {
                0.0
            } else {
                sign * values[index(x[0], x[1], x[2])]
            }
        };
        if smallest > FAST_MARGIN {
            if let Some(v) = hull::decide_with(m, signed, HULL_TOL) {
                if v != Verdict::Boundary {
                    return v == Verdict::Closure;
                }
            }
        }
        drop(values);
        exact(mu)
    };
    let mut roots = Vec::new();
    for c in &cubics {
        c.roots(MU_MIN, MU_MAX, &mut roots);
    }
    roots.sort_by(f64::total_cmp);
    roots.dedup();
    // Intervals (MU_MIN, r_0), (r_0, r_1), ..., (r_last, MU_MAX): the first with closure.
    let bound = |i: usize| {
        if i == 0 {
            MU_MIN
        } else {
            roots[i - 1]
        }
    };
    let upper = |i: usize| roots.get(i).copied().unwrap_or(MU_MAX);
    // The last interval decides whether any mu has closure (its middle, not MU_MAX itself, where
    // the cones are so wide that every determinant is a rounding of huge terms).
    let last = roots.len();
    if !closes((bound(last) * upper(last)).sqrt()) {
        return CriticalMu::Never;
    }
    let (mut lo, mut hi) = (0usize, last);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if closes((bound(mid) * upper(mid)).sqrt()) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    if lo == 0 {
        return CriticalMu::Zero;
    }
    CriticalMu::At(bound(lo))
}
