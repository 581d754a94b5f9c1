//! The inner radius of the convex hull of points known exactly: the facet enumeration of
//! [`crate::epsilon`] with exact signs, and offsets accurate to a few units of rounding at any
//! friction coefficient.
//!
//! The points of a grasp's wrench space are `P = A + sigma mu B`: `A = (n, r x n / rho)` and
//! `B = (t, r x t / rho)` from the contact's unit normal and tangent, each rounded once, and
//! `sigma = ±1`. At a large `mu` every float `P` is rounded to `eps mu`, which is more than the
//! quantity of interest (the facets through a contact's two nearly opposite rays pass within
//! `O(1)` of the origin), so a facet enumeration on the rounded points, with a relative tolerance,
//! picks wrong facets (the value it returned could be several times the truth). Here each point is
//! also known exactly (dyadic, from `A`, `B` and `mu`), every side test is signed exactly (a float
//! evaluation beyond its rigorous error bound, the exact value otherwise), and an offset whose
//! float value's bound exceeds [`OFFSET_REL`] is computed exactly and rounded once. So the value
//! is the inner radius of the hull of the exactly known points to within `1e-11` relative, and
//! its sign (the origin strictly inside or not) is exact.

use crate::exact::Dyadic;
use crate::wrench::Wrench;

/// Unit roundoff of `f64`.
const EPS: f64 = f64::EPSILON / 2.0;

/// The relative error bound above which a facet's offset is recomputed exactly.
pub(crate) const OFFSET_REL: f64 = 1e-11;

/// The most terms `A + sigma mu B` a point sums ([`crate::epsilon::LINF_MAX_CONTACTS`]).
const TERMS: usize = 4;

/// A point known exactly as a sum of up to [`TERMS`] terms `A + sigma mu B` (floats), with its
/// float value and a bound on their difference (per component). The exact value is formed only
/// when a test needs it, so the common case allocates nothing.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ExactPoint {
    /// The float value.
    pub(crate) f: Wrench,
    /// The terms `(A, B, sigma mu)`, `n` of them.
    terms: [(Wrench, Wrench, f64); TERMS],
    n: usize,
    /// `max_i |f_i - e_i|`.
    pub(crate) err: f64,
}

impl ExactPoint {
    /// `a + sigma mu b`.
    pub(crate) fn ray(a: &Wrench, b: &Wrench, sigma_mu: f64) -> ExactPoint {
        let mut err = 0.0f64;
        for i in 0..3 {
            // Two roundings: the product and the sum.
            err = err.max(2.0 * EPS * (a[i].abs() + (sigma_mu * b[i]).abs()) * 1.01);
        }
        let mut terms = [(Wrench::zeros(), Wrench::zeros(), 0.0); TERMS];
        terms[0] = (*a, *b, sigma_mu);
        ExactPoint {
            f: a + b * sigma_mu,
            terms,
            n: 1,
            err,
        }
    }

    /// The sum of two points (its float value rounded once more); `None` beyond [`TERMS`] terms.
    pub(crate) fn plus(&self, other: &ExactPoint) -> Option<ExactPoint> {
        if self.n + other.n > TERMS {
            return None;
        }
        let f = self.f + other.f;
        let mut terms = self.terms;
        terms[self.n..self.n + other.n].copy_from_slice(&other.terms[..other.n]);
        Some(ExactPoint {
            f,
            terms,
            n: self.n + other.n,
            err: (self.err + other.err + EPS * f.amax()) * 1.01,
        })
    }

    /// The origin.
    pub(crate) fn origin() -> ExactPoint {
        ExactPoint {
            f: Wrench::zeros(),
            terms: [(Wrench::zeros(), Wrench::zeros(), 0.0); TERMS],
            n: 0,
            err: 0.0,
        }
    }

    /// The exact value (every number of the terms is finite: the callers' wrenches are).
    fn exact(&self) -> [Dyadic; 3] {
        let d = |x: f64| Dyadic::of(x).unwrap_or_else(|| Dyadic::of(0.0).expect("finite"));
        let mut e = [d(0.0), d(0.0), d(0.0)];
        for (a, b, sm) in &self.terms[..self.n] {
            let m = d(*sm);
            for (i, e) in e.iter_mut().enumerate() {
                *e = e.add(&d(a[i]).add(&m.mul(&d(b[i]))));
            }
        }
        e
    }
}

fn sub3(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> [Dyadic; 3] {
    [a[0].sub(&b[0]), a[1].sub(&b[1]), a[2].sub(&b[2])]
}

fn cross3(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> [Dyadic; 3] {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

fn dot3(a: &[Dyadic; 3], b: &[Dyadic; 3]) -> Dyadic {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

/// A difference of two points: its float value, a bound on its error in length, its length.
struct Diff {
    f: Wrench,
    delta: f64,
    norm: f64,
}

fn diff(p: &ExactPoint, q: &ExactPoint) -> Diff {
    let f = p.f - q.f;
    let norm = f.norm();
    // Each component within p.err + q.err + eps |f_i|; the length within sqrt(3) times that.
    let delta = (1.733 * (p.err + q.err) + 2.0 * EPS * norm) * 1.01;
    Diff {
        f,
        delta,
        norm: norm + delta,
    }
}

/// A facet of the hull: its outward unit normal (float) and its offset `h = u . P` (the signed
/// distance of its plane from the origin, positive when the origin is on the inner side),
/// accurate to [`OFFSET_REL`] relative, its sign exact (0 exactly when the origin is on it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Facet {
    pub(crate) normal: Wrench,
    pub(crate) offset: f64,
}

/// Visits every supporting plane through a triple of `points` (brute force over triples,
/// `O(m^4)`, as [`crate::epsilon::supporting_planes`] does on float points), each side test
/// signed exactly; `false` when the points are flat (all on one plane, so the hull has no
/// interior) or fewer than four.
pub(crate) fn visit_facets(points: &[ExactPoint], mut visit: impl FnMut(Facet)) -> bool {
    let m = points.len();
    if m < 4 {
        return false;
    }
    for a in 0..m {
        for b in a + 1..m {
            let d1 = diff(&points[b], &points[a]);
            for c in b + 1..m {
                let d2 = diff(&points[c], &points[a]);
                let normal = d1.f.cross(&d2.f);
                let n_bound =
                    d1.delta * d2.norm + d1.norm * d2.delta + 4.0 * EPS * d1.norm * d2.norm;
                let exact_normal = || {
                    let pa = points[a].exact();
                    cross3(
                        &sub3(&points[b].exact(), &pa),
                        &sub3(&points[c].exact(), &pa),
                    )
                };
                let clear = normal.norm() > n_bound; // false for a NaN too
                if !clear && exact_normal().iter().all(Dyadic::is_zero) {
                    // Three points on a line: no plane.
                    continue;
                }
                let (mut above, mut below) = (false, false);
                for (q, point) in points.iter().enumerate() {
                    if q == a || q == b || q == c {
                        continue;
                    }
                    let d3 = diff(point, &points[a]);
                    let v = normal.dot(&d3.f);
                    let bound = (d1.delta * d2.norm * d3.norm
                        + d1.norm * d2.delta * d3.norm
                        + d1.norm * d2.norm * d3.delta)
                        * 1.01
                        + 8.0 * EPS * d1.norm * d2.norm * d3.norm;
                    let sign = if v.is_finite() && v.abs() > bound {
                        v.signum() as i8
                    } else {
                        dot3(&exact_normal(), &sub3(&point.exact(), &points[a].exact())).signum()
                    };
                    above |= sign > 0;
                    below |= sign < 0;
                    if above && below {
                        break;
                    }
                }
                if above && below {
                    continue;
                }
                if !above && !below {
                    // Every point on one plane: the hull is flat and has no interior.
                    return false;
                }
                // The outward normal points away from the other points: `normal` when they are
                // below, its opposite when above.
                let outward = if above { -1.0 } else { 1.0 };
                let pa = &points[a];
                let dot = normal.dot(&pa.f);
                let length = normal.norm();
                let dot_bound = n_bound * pa.f.norm()
                    + length * 1.733 * pa.err
                    + 4.0 * EPS * length * pa.f.norm();
                let offset = if dot.is_finite() && dot.abs() * OFFSET_REL > dot_bound {
                    outward * dot / length
                } else {
                    let n = exact_normal();
                    let d = dot3(&n, &pa.exact());
                    if d.is_zero() {
                        0.0
                    } else {
                        outward * d.to_f64() / dot3(&n, &n).to_f64().sqrt()
                    }
                };
                // The unit normal from the float one where it is far beyond its error bound,
                // else from the exact one, rounded.
                let unit = if length > 1e3 * n_bound {
                    normal / length
                } else {
                    let n = exact_normal().map(|x| x.to_f64());
                    let n = Wrench::new(n[0], n[1], n[2]);
                    n / n.norm()
                };
                visit(Facet {
                    normal: unit * outward,
                    offset,
                });
            }
        }
    }
    true
}

/// The inner radius of the hull of `points` (see the module's doc): the distance from the origin
/// to the nearest facet, or 0 when the origin is not strictly inside (or the hull is flat, or
/// there are fewer than four points).
pub(crate) fn inner_radius(points: &[ExactPoint]) -> f64 {
    let mut best = f64::INFINITY;
    if !visit_facets(points, |f| best = best.min(f.offset)) {
        return 0.0;
    }
    if best.is_finite() && best > 0.0 {
        best
    } else {
        0.0
    }
}
