//! An independent reference for closure on the input as written: big-rational arithmetic
//! (`num-rational`) on the grasp's own floats, the wrenches of DESIGN §7 (`u = b - a`
//! unnormalised, `n = (-u_y, u_x)`, rays `n ± mu u`, moments `p x f` about the origin with
//! `p = a + s u`), determinants by cofactors along the first row (the library expands along the
//! moment row, in dyadic arithmetic), and the positive-span rule of DESIGN §3.
//!
//! `boundary`: no closure, and closure just after one of the library's moves (every combination
//! of -1, 0, 1 for up to three contacts, with and without a rise of every `mu`), each component a
//! polynomial in the move's infinitesimal with rational coefficients, a determinant's sign the
//! first nonzero coefficient's.

use num_bigint::BigInt;
use num_rational::BigRational as Q;
use num_traits::{Signed, Zero};
use polygrasp_closure::{ContactModel, Grasp, Verdict};

/// The exact value of a float.
pub fn q(x: f64) -> Q {
    Q::from_float(x).expect("a finite float")
}

/// A polynomial in the infinitesimal `eps` of a move, coefficients from the constant up.
#[derive(Debug, Clone)]
pub struct P(Vec<Q>);

impl P {
    fn c(x: Q) -> P {
        P(vec![x])
    }
    fn moving(x: Q, d: i8) -> P {
        P(vec![x, Q::from_integer(d.into())])
    }
    fn get(&self, k: usize) -> Q {
        self.0.get(k).cloned().unwrap_or_else(Q::zero)
    }
    fn add(&self, o: &P) -> P {
        P((0..self.0.len().max(o.0.len()))
            .map(|k| self.get(k) + o.get(k))
            .collect())
    }
    fn neg(&self) -> P {
        P(self.0.iter().map(|x| -x.clone()).collect())
    }
    fn sub(&self, o: &P) -> P {
        self.add(&o.neg())
    }
    fn mul(&self, o: &P) -> P {
        let mut out = vec![Q::zero(); self.0.len() + o.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                out[i + j] += a * b;
            }
        }
        P(out)
    }
    /// The sign just above `eps = 0`.
    fn sign(&self) -> i8 {
        self.0
            .iter()
            .find(|x| !x.is_zero())
            .map_or(0, |x| if x.is_positive() { 1 } else { -1 })
    }
}

/// The exact wrenches of `grasp` with contact `i` moved by `ds[i] eps` and every `mu` raised by
/// `dmu eps`, each component a polynomial in `eps`.
pub fn moved_wrenches(grasp: &Grasp, ds: &[i8], dmu: i8) -> Vec<[P; 3]> {
    let mut out = Vec::new();
    for (i, c) in grasp.contacts().iter().enumerate() {
        let (ax, ay) = (P::c(q(c.edge_start.x)), P::c(q(c.edge_start.y)));
        let ux = P::c(q(c.edge_end.x) - q(c.edge_start.x));
        let uy = P::c(q(c.edge_end.y) - q(c.edge_start.y));
        let s = P::moving(q(c.s), ds.get(i).copied().unwrap_or(0));
        let (px, py) = (ax.add(&s.mul(&ux)), ay.add(&s.mul(&uy)));
        let (nx, ny) = (uy.neg(), ux.clone());
        let mut push = |fx: P, fy: P| {
            let tau = px.mul(&fy).sub(&py.mul(&fx));
            out.push([fx, fy, tau]);
        };
        match c.model {
            ContactModel::Frictional { mu } => {
                let mu = P::moving(q(mu), dmu);
                push(nx.add(&mu.mul(&ux)), ny.add(&mu.mul(&uy)));
                push(nx.sub(&mu.mul(&ux)), ny.sub(&mu.mul(&uy)));
            }
            ContactModel::Frictionless => push(nx, ny),
        }
    }
    if let Some(d) = grasp.demand() {
        let (fx, fy) = (q(d.fx), q(d.fy));
        let m = q(d.mz) + q(grasp.center().x) * &fy - q(grasp.center().y) * &fx;
        out.push([P::c(-fx), P::c(-fy), P::c(-m)]);
    }
    out
}

/// The sign of `det(a, b, c)` just above `eps = 0`, by cofactors along the first row.
pub fn det_sign(a: &[P; 3], b: &[P; 3], c: &[P; 3]) -> i8 {
    let minor = |x: &[P; 3], y: &[P; 3], i: usize, j: usize| x[i].mul(&y[j]).sub(&x[j].mul(&y[i]));
    a[0].mul(&minor(b, c, 1, 2))
        .sub(&a[1].mul(&minor(b, c, 0, 2)))
        .add(&a[2].mul(&minor(b, c, 0, 1)))
        .sign()
}

/// Whether the wrenches positively span `R^3` just above `eps = 0`.
pub fn spans(w: &[[P; 3]]) -> bool {
    let m = w.len();
    if m < 4 {
        return false;
    }
    let mut rank3 = false;
    for j in 0..m {
        for k in j + 1..m {
            let (mut pos, mut neg) = (false, false);
            for l in (0..m).filter(|&l| l != j && l != k) {
                let d = det_sign(&w[j], &w[k], &w[l]);
                pos |= d > 0;
                neg |= d < 0;
            }
            rank3 |= pos || neg;
            if pos != neg {
                return false;
            }
        }
    }
    rank3
}

/// The moves of the library's boundary search for `k` contacts (up to three).
fn moves(k: usize, frictional: bool) -> Vec<(Vec<i8>, i8)> {
    let mut out = Vec::new();
    for code in 0..3usize.pow(k as u32) {
        let ds: Vec<i8> = (0..k)
            .map(|i| (code / 3usize.pow(i as u32) % 3) as i8 - 1)
            .collect();
        for dmu in [0, 1] {
            if dmu == 1 && !frictional || dmu == 0 && ds.iter().all(|&d| d == 0) {
                continue;
            }
            out.push((ds.clone(), dmu));
        }
    }
    out
}

/// The verdict of `grasp` on its input, by this reference (grasps of up to three contacts).
pub fn verdict(grasp: &Grasp) -> Verdict {
    assert!(
        grasp.contacts().len() <= 3,
        "the reference's moves cover three contacts"
    );
    let at = moved_wrenches(grasp, &[], 0);
    if spans(&at) {
        return Verdict::Closure;
    }
    // Every determinant nonzero: each keeps its sign nearby, so does the verdict.
    let m = at.len();
    let zero = (0..m)
        .any(|a| (a + 1..m).any(|b| (b + 1..m).any(|c| det_sign(&at[a], &at[b], &at[c]) == 0)));
    if !zero {
        return Verdict::NoClosure;
    }
    let frictional = grasp.contacts().iter().any(|c| c.model.is_frictional());
    for (ds, dmu) in moves(grasp.contacts().len(), frictional) {
        if spans(&moved_wrenches(grasp, &ds, dmu)) {
            return Verdict::Boundary;
        }
    }
    Verdict::NoClosure
}

/// The L1 inner radius of the hull of points known as rationals, by brute force over triples
/// (a facet: every other point on one closed side, not all on its plane), each offset
/// `det(a, b, c) / |(b - a) x (c - a)|` squared exactly and rounded once; 0 when the origin is
/// not strictly inside.
pub fn inner_radius(points: &[[Q; 3]]) -> f64 {
    let m = points.len();
    let sub = |a: &[Q; 3], b: &[Q; 3]| [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]];
    let cross = |a: &[Q; 3], b: &[Q; 3]| {
        [
            &a[1] * &b[2] - &a[2] * &b[1],
            &a[2] * &b[0] - &a[0] * &b[2],
            &a[0] * &b[1] - &a[1] * &b[0],
        ]
    };
    let dot = |a: &[Q; 3], b: &[Q; 3]| &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2];
    let mut best: Option<f64> = None;
    for a in 0..m {
        for b in a + 1..m {
            for c in b + 1..m {
                let n = cross(&sub(&points[b], &points[a]), &sub(&points[c], &points[a]));
                if n.iter().all(Zero::is_zero) {
                    continue;
                }
                let sides: Vec<Q> = (0..m)
                    .map(|p| dot(&n, &sub(&points[p], &points[a])))
                    .collect();
                let above = sides.iter().any(Signed::is_positive);
                let below = sides.iter().any(Signed::is_negative);
                if above && below {
                    continue;
                }
                if !above && !below {
                    return 0.0;
                }
                // Offset of the plane, signed positive when the origin is on the inner side.
                let h = dot(&n, &points[a]);
                let h = if above { -h } else { h };
                if !h.is_positive() {
                    return 0.0;
                }
                let h2 = &h * &h / dot(&n, &n);
                let v = to_f64(&h2).sqrt();
                best = Some(best.map_or(v, |b: f64| b.min(v)));
            }
        }
    }
    best.unwrap_or(0.0)
}

/// A positive rational as the nearest float (relative error below `1e-15`).
fn to_f64(x: &Q) -> f64 {
    let (n, d) = (x.numer(), x.denom());
    let shift = n.bits() as i64 - d.bits() as i64 - 60;
    let scaled: BigInt = if shift >= 0 {
        n / (d << shift as usize)
    } else {
        (n << (-shift) as usize) / d
    };
    let v: f64 = scaled.to_string().parse().expect("an integer");
    v * 2f64.powi(shift as i32)
}

/// The exact wrench-space points of L1 epsilon: per contact `A + sigma mu B` with
/// `A = (n, r x n / rho)`, `B = (t, r x t / rho)` from the library's rounded unit normal and
/// tangent and `r = p - center` (all floats, as the library computes them), then exact.
pub fn epsilon_points(grasp: &Grasp) -> Vec<[Q; 3]> {
    let (center, rho) = (grasp.center(), grasp.rho());
    let mut out = Vec::new();
    for c in grasp.contacts() {
        let r = c.point - center;
        let cross = |v: &polygrasp_geometry::Vector| r.x * v.y - r.y * v.x;
        let a = [q(c.normal.x), q(c.normal.y), q(cross(&c.normal) / rho)];
        let b = [q(c.tangent.x), q(c.tangent.y), q(cross(&c.tangent) / rho)];
        let mut ray = |sigma_mu: Q| {
            out.push([
                &a[0] + &sigma_mu * &b[0],
                &a[1] + &sigma_mu * &b[1],
                &a[2] + &sigma_mu * &b[2],
            ]);
        };
        match c.model {
            ContactModel::Frictional { mu } => {
                ray(q(mu));
                ray(-q(mu));
            }
            ContactModel::Frictionless => ray(Q::zero()),
        }
    }
    out
}
