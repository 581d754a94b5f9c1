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
//! is the inner radius of the hull of the exactly known points to within `1e-10` relative, and
//! its sign (the origin strictly inside or not) is exact.

use crate::exact::Dyadic;
use crate::wrench::Wrench;

/// Unit roundoff of `f64`.
const EPS: f64 = f64::EPSILON / 2.0;

/// The relative error bound above which a facet's offset is recomputed exactly.
pub(crate) const OFFSET_REL: f64 = 1e-10;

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

    /// Whether the two points' force parts (`x`, `y`) are exactly equal by construction: the
    /// same terms' `x` and `y` numbers, bit for bit (two contacts on one edge with the same
    /// `sigma mu`), so that their difference is exactly along the moment axis.
    fn same_force(&self, other: &ExactPoint) -> bool {
        self.n == other.n
            && self.terms[..self.n]
                .iter()
                .zip(&other.terms[..other.n])
                .all(|((a, b, m), (c, d, k))| {
                    m.to_bits() == k.to_bits()
                        && [a.x, a.y, b.x, b.y]
                            .iter()
                            .zip([c.x, c.y, d.x, d.y])
                            .all(|(x, y)| x.to_bits() == y.to_bits())
                })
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

/// A difference of two points: its float value, a bound on its error in length, a bound on its
/// length.
#[derive(Clone, Copy)]
struct Diff {
    f: Wrench,
    delta: f64,
    norm: f64,
}

/// An unset [`Diff`].
const EMPTY: Diff = Diff {
    f: Wrench::new(0.0, 0.0, 0.0),
    delta: 0.0,
    norm: 0.0,
};

fn diff(p: &ExactPoint, q: &ExactPoint) -> Diff {
    let f = p.f - q.f;
    // The 1-norm bounds the length, without a square root.
    let norm = f.abs().sum();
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
    let exact = ExactCache {
        points,
        cache: std::cell::RefCell::new(Vec::new()),
    };
    // The differences from point `a`, once per `a` (on the stack for up to 12 points).
    let mut inline = [EMPTY; 12];
    let mut heap = Vec::new();
    for a in 0..m {
        let rel: &mut [Diff] = if m <= inline.len() {
            &mut inline[..m]
        } else {
            heap.resize(m, EMPTY);
            &mut heap
        };
        for (q, r) in rel.iter_mut().enumerate() {
            *r = diff(&points[q], &points[a]);
        }
        let rel = &*rel;
        for b in a + 1..m {
            let d1 = &rel[b];
            for c in b + 1..m {
                let d2 = &rel[c];
                let normal = d1.f.cross(&d2.f);
                let n_bound =
                    d1.delta * d2.norm + d1.norm * d2.delta + 4.0 * EPS * d1.norm * d2.norm;
                let normal_cell = std::cell::OnceCell::new();
                let exact_normal = || {
                    normal_cell
                        .get_or_init(|| {
                            let pa = exact.get(a);
                            cross3(&sub3(&exact.get(b), &pa), &sub3(&exact.get(c), &pa))
                        })
                        .clone()
                };
                let clear = normal.norm() > n_bound; // false for a NaN too
                let vertical = [
                    points[b].same_force(&points[a]),
                    points[c].same_force(&points[a]),
                ];
                // Two differences along the moment axis: the three points are on a line.
                if !clear
                    && (vertical == [true, true] || exact_normal().iter().all(Dyadic::is_zero))
                {
                    // Three points on a line: no plane.
                    continue;
                }
                let (mut above, mut below) = (false, false);
                for (q, d3) in rel.iter().enumerate() {
                    if q == a || q == b || q == c {
                        continue;
                    }
                    let v = normal.dot(&d3.f);
                    let bound = (d1.delta * d2.norm * d3.norm
                        + d1.norm * d2.delta * d3.norm
                        + d1.norm * d2.norm * d3.delta)
                        * 1.01
                        + 8.0 * EPS * d1.norm * d2.norm * d3.norm;
                    let sign = if v.is_finite() && v.abs() > bound {
                        v.signum() as i8
                    } else if coplanar_by_construction([
                        &points[a], &points[b], &points[c], &points[q],
                    ]) {
                        // Coplanar by construction: a zero determinant exactly.
                        0
                    } else {
                        dot3(&exact_normal(), &sub3(&exact.get(q), &exact.get(a))).signum()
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
                let pa_norm = pa.f.abs().sum();
                let dot_bound =
                    n_bound * pa_norm + length * 1.733 * pa.err + 4.0 * EPS * length * pa_norm;
                let offset = if dot.is_finite() && dot.abs() * OFFSET_REL > dot_bound {
                    outward * dot / length
                } else {
                    let n = exact_normal();
                    let d = dot3(&n, &exact.get(a));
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

/// Whether four points are coplanar by construction: on at most two lines along the moment axis
/// (their force parts exactly equal in classes, [`ExactPoint::same_force`]: one class of three,
/// or two of two), or all four on one edge's vertical plane (one term each with the same `A` and
/// `B` force parts, bit for bit, whatever `sigma mu`: their forces `n + lambda t` on one line).
/// Two contacts on one edge, frictional or not, give such sets.
fn coplanar_by_construction(p: [&ExactPoint; 4]) -> bool {
    let same = |i: usize, j: usize| p[i].same_force(p[j]);
    let (ab, ac, ad, bc, bd, cd) = (
        same(0, 1),
        same(0, 2),
        same(0, 3),
        same(1, 2),
        same(1, 3),
        same(2, 3),
    );
    // Two disjoint pairs, or three of one class (every triangle of four points holds ab or cd).
    let lines = (ab && cd)
        || (ac && bd)
        || (ad && bc)
        || (ab && (ac || ad || bc || bd))
        || (cd && (ac || ad || bc || bd));
    let edge = |q: &ExactPoint| {
        (q.n == 1).then(|| {
            let (a, b, _) = q.terms[0];
            [a.x, a.y, b.x, b.y].map(f64::to_bits)
        })
    };
    let first = edge(p[0]);
    lines || (first.is_some() && p[1..].iter().all(|q| edge(q) == first))
}

/// The points' exact values, each formed once, when first asked for.
struct ExactCache<'a> {
    points: &'a [ExactPoint],
    cache: std::cell::RefCell<Vec<Option<[Dyadic; 3]>>>,
}

impl ExactCache<'_> {
    fn get(&self, i: usize) -> [Dyadic; 3] {
        let mut cache = self.cache.borrow_mut();
        if cache.is_empty() {
            cache.resize(self.points.len(), None);
        }
        cache[i]
            .get_or_insert_with(|| self.points[i].exact())
            .clone()
    }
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
