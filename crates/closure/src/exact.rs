//! Exact arithmetic on the input as written: the primitive wrenches of a grasp as exact rational
//! functions of its floating-point numbers, and the exact signs of their determinants.
//!
//! Every finite `f64` is a dyadic rational `m 2^e`. With the edge vector `u = b - a`
//! unnormalised, the inward normal `n = (-u_y, u_x)` has the length of `u`, so a friction ray is
//! `n ± mu u` (the unit ray `n̂ ± mu t̂` times `|u|`, a positive factor) and its moment about the
//! origin is `p x f` with `p = a + s u` (eq. 3): sums and products of the input's numbers, no
//! square root, no division. Closure depends on neither the point moments are taken about (a
//! shear of determinant 1) nor on a positive scale of any wrench or of the moment axis, so the
//! signs of the determinants of these exact wrenches are the signs of the determinants of the
//! float wrenches the fast paths use, wherever those are beyond their rounding.
//!
//! # Infinitesimal moves
//!
//! A grasp exactly on the boundary of closure (antipodal fingers whose line makes an angle of
//! tangent exactly `mu` with the normals) has no closure, but an arbitrarily small move of its
//! contacts along their edges, or an arbitrarily small rise of `mu`, gives closure. Such a move is
//! a direction `d` and an infinitesimal `eps > 0`: `s_i + eps ds_i`, `mu_i + eps dmu_i`. Each
//! wrench is then affine in `eps` (`p` and `f` are, and `u x u = 0` cancels the moment's square
//! term), so each determinant is a cubic in `eps` whose sign just above zero is the sign of its
//! first nonzero coefficient: exactly decidable, as [`Exact::det_sign`] decides it.
//!
//! The arithmetic is big-integer ([`num_bigint`]); it is reached only for determinants that the
//! float evaluation cannot sign (see [`crate::hull`]).

use crate::grasp::{Demand, Grasp, PlacedContact};
use crate::ContactModel;
use num_bigint::BigInt;
use num_traits::Zero;
use std::cmp::Ordering;

/// An exact dyadic rational `m 2^e`.
#[derive(Debug, Clone)]
pub(crate) struct Dyadic {
    m: BigInt,
    e: i64,
}

impl PartialEq for Dyadic {
    /// Equal values, whatever their exponents.
    fn eq(&self, other: &Dyadic) -> bool {
        self.sub(other).is_zero()
    }
}

impl Dyadic {
    fn zero() -> Dyadic {
        Dyadic {
            m: BigInt::zero(),
            e: 0,
        }
    }

    /// The exact value of a finite float (`None` for an infinity or a NaN).
    pub(crate) fn of(x: f64) -> Option<Dyadic> {
        if !x.is_finite() {
            return None;
        }
        let bits = x.to_bits();
        let exponent = ((bits >> 52) & 0x7ff) as i64;
        let fraction = bits & ((1u64 << 52) - 1);
        let (mantissa, e) = if exponent == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1u64 << 52), exponent - 1075)
        };
        let m = BigInt::from(mantissa);
        Some(Dyadic {
            m: if x.is_sign_negative() { -m } else { m },
            e,
        })
    }

    /// -1, 0 or 1.
    pub(crate) fn signum(&self) -> i8 {
        match self.m.sign() {
            num_bigint::Sign::Minus => -1,
            num_bigint::Sign::NoSign => 0,
            num_bigint::Sign::Plus => 1,
        }
    }

    pub(crate) fn is_zero(&self) -> bool {
        self.m.is_zero()
    }

    pub(crate) fn add(&self, other: &Dyadic) -> Dyadic {
        if self.is_zero() {
            return other.clone();
        }
        if other.is_zero() {
            return self.clone();
        }
        // Aligned on the lower exponent: the other mantissa shifted up, exactly.
        match self.e.cmp(&other.e) {
            Ordering::Equal => Dyadic {
                m: &self.m + &other.m,
                e: self.e,
            },
            Ordering::Less => Dyadic {
                m: &self.m + (&other.m << (other.e - self.e) as usize),
                e: self.e,
            },
            Ordering::Greater => Dyadic {
                m: (&self.m << (self.e - other.e) as usize) + &other.m,
                e: other.e,
            },
        }
    }

    pub(crate) fn neg(&self) -> Dyadic {
        Dyadic {
            m: -&self.m,
            e: self.e,
        }
    }

    pub(crate) fn sub(&self, other: &Dyadic) -> Dyadic {
        self.add(&other.neg())
    }

    pub(crate) fn mul(&self, other: &Dyadic) -> Dyadic {
        if self.is_zero() || other.is_zero() {
            return Dyadic::zero();
        }
        Dyadic {
            m: &self.m * &other.m,
            e: self.e + other.e,
        }
    }

    /// A float within a unit in the last place of the value (its top 64 bits, rounded once,
    /// then scaled by powers of two); never used for a sign.
    pub(crate) fn to_f64(&self) -> f64 {
        let bits = self.m.bits() as i64;
        // Keep 64 significant bits, then let the float conversion round.
        let shift = (bits - 64).max(0);
        let top: BigInt = &self.m >> shift as usize;
        let mut x = i128::try_from(top).unwrap_or(0) as f64;
        // Scaled in steps that stay normal, so that subnormal results come out right.
        let mut e = self.e + shift;
        while e > 0 {
            let k = e.min(600);
            x *= 2f64.powi(k as i32);
            e -= k;
        }
        while e < 0 {
            let k = (-e).min(600);
            x *= 2f64.powi(-(k as i32));
            e += k;
        }
        x
    }
}

/// A polynomial in the infinitesimal `eps`, coefficients from the constant term up.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Poly(Vec<Dyadic>);

impl Poly {
    fn constant(x: Dyadic) -> Poly {
        Poly(vec![x])
    }

    /// `x + eps dx`, with `dx` a small integer (the direction of a move).
    fn moving(x: Dyadic, dx: i8) -> Poly {
        if dx == 0 {
            Poly::constant(x)
        } else {
            Poly(vec![
                x,
                Dyadic {
                    m: BigInt::from(dx),
                    e: 0,
                },
            ])
        }
    }

    fn coefficient(&self, k: usize) -> Option<&Dyadic> {
        self.0.get(k)
    }

    fn add(&self, other: &Poly) -> Poly {
        let n = self.0.len().max(other.0.len());
        let zero = Dyadic::zero();
        Poly(
            (0..n)
                .map(|k| {
                    let a = self.coefficient(k).unwrap_or(&zero);
                    let b = other.coefficient(k).unwrap_or(&zero);
                    a.add(b)
                })
                .collect(),
        )
    }

    fn neg(&self) -> Poly {
        Poly(self.0.iter().map(Dyadic::neg).collect())
    }

    fn sub(&self, other: &Poly) -> Poly {
        self.add(&other.neg())
    }

    fn mul(&self, other: &Poly) -> Poly {
        let n = self.0.len() + other.0.len() - 1;
        let mut out = vec![Dyadic::zero(); n];
        for (i, a) in self.0.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in other.0.iter().enumerate() {
                out[i + j] = out[i + j].add(&a.mul(b));
            }
        }
        Poly(out)
    }

    /// The sign just above `eps = 0`: the first nonzero coefficient's (0 for the zero
    /// polynomial).
    fn sign_above_zero(&self) -> i8 {
        self.0
            .iter()
            .map(Dyadic::signum)
            .find(|&s| s != 0)
            .unwrap_or(0)
    }
}

/// The exact primitive wrenches of a grasp, in the order of
/// [`Grasp::primitive_wrenches_about`] (two rays `n + mu t`, `n - mu t` per frictional contact,
/// `n` per frictionless one, then the demand's `-w`), moments about the origin, each component a
/// polynomial in the infinitesimal of a move.
#[derive(Debug, Clone)]
pub(crate) struct Exact {
    wrenches: Vec<[Poly; 3]>,
}

/// The exact numbers of a contact's edge (start, end) and position `s`, or `None` for a non-finite one.
fn contact_numbers(c: &PlacedContact) -> Option<[Dyadic; 5]> {
    Some([
        Dyadic::of(c.edge_start.x)?,
        Dyadic::of(c.edge_start.y)?,
        Dyadic::of(c.edge_end.x)?,
        Dyadic::of(c.edge_end.y)?,
        Dyadic::of(c.s)?,
    ])
}

impl Exact {
    /// The exact wrenches of `grasp` moved infinitesimally: contact `i` by `ds[i]` (-1, 0 or 1;
    /// 0 beyond the list) along its edge, every frictional `mu` by `dmu` (0 or 1). `None` when
    /// a number of the grasp is not finite.
    pub(crate) fn of(grasp: &Grasp, ds: &[i8], dmu: i8) -> Option<Exact> {
        let mut wrenches = Vec::with_capacity(2 * grasp.contacts().len() + 1);
        for (i, c) in grasp.contacts().iter().enumerate() {
            let [ax, ay, bx, by, s] = contact_numbers(c)?;
            let ds = ds.get(i).copied().unwrap_or(0);
            let (ux, uy) = (bx.sub(&ax), by.sub(&ay));
            let s = Poly::moving(s, ds);
            let (ux, uy) = (Poly::constant(ux), Poly::constant(uy));
            // p = a + s u.
            let px = Poly::constant(ax).add(&s.mul(&ux));
            let py = Poly::constant(ay).add(&s.mul(&uy));
            // n = (-u_y, u_x).
            let (nx, ny) = (uy.neg(), ux.clone());
            let force = |fx: Poly, fy: Poly| {
                let tau = px.mul(&fy).sub(&py.mul(&fx));
                [fx, fy, tau]
            };
            match c.model {
                ContactModel::Frictional { mu } => {
                    let mu = Poly::moving(Dyadic::of(mu)?, dmu);
                    let (tx, ty) = (mu.mul(&ux), mu.mul(&uy));
                    wrenches.push(force(nx.add(&tx), ny.add(&ty)));
                    wrenches.push(force(nx.sub(&tx), ny.sub(&ty)));
                }
                ContactModel::Frictionless => wrenches.push(force(nx, ny)),
            }
        }
        if let Some(d) = grasp.demand() {
            wrenches.push(demand_wrench(&d, grasp)?);
        }
        Some(Exact { wrenches })
    }

    /// The exact polynomial `det(w_a, w_b, w_c)`, expanded along the moment row.
    fn det(&self, a: usize, b: usize, c: usize) -> Poly {
        let (wa, wb, wc) = (&self.wrenches[a], &self.wrenches[b], &self.wrenches[c]);
        let cross = |p: &[Poly; 3], q: &[Poly; 3]| p[0].mul(&q[1]).sub(&p[1].mul(&q[0]));
        wa[2]
            .mul(&cross(wb, wc))
            .sub(&wb[2].mul(&cross(wa, wc)))
            .add(&wc[2].mul(&cross(wa, wb)))
    }

    /// The exact sign of `det(w_a, w_b, w_c)` just after the move (at it, without one).
    pub(crate) fn det_sign(&self, a: usize, b: usize, c: usize) -> i8 {
        self.det(a, b, c).sign_above_zero()
    }
}

/// The demand's wrench, negated (the grasp must supply `-w`), its moment `m + c x f` about the
/// origin from the moment `m` about the center `c`.
fn demand_wrench(d: &Demand, grasp: &Grasp) -> Option<[Poly; 3]> {
    let (fx, fy, mz) = (Dyadic::of(d.fx)?, Dyadic::of(d.fy)?, Dyadic::of(d.mz)?);
    let (cx, cy) = (Dyadic::of(grasp.center().x)?, Dyadic::of(grasp.center().y)?);
    let moment = mz.add(&cx.mul(&fy)).sub(&cy.mul(&fx));
    Some([
        Poly::constant(fx.neg()),
        Poly::constant(fy.neg()),
        Poly::constant(moment.neg()),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_are_read_exactly() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.5,
            0.1,
            1e-300,
            5e-324,
            -f64::MAX,
            f64::MIN_POSITIVE,
        ] {
            let d = Dyadic::of(x).unwrap();
            assert_eq!(d.to_f64(), x, "{x}");
            assert_eq!(d.signum(), if x == 0.0 { 0 } else { x.signum() as i8 });
        }
        assert!(Dyadic::of(f64::NAN).is_none());
    }

    #[test]
    fn sums_and_products_are_exact() {
        // 0.1 + 0.2 - 0.3 is not zero in floats' exact values: 2^-55 exactly.
        let (a, b, c) = (
            Dyadic::of(0.1).unwrap(),
            Dyadic::of(0.2).unwrap(),
            Dyadic::of(0.3).unwrap(),
        );
        let r = a.add(&b).sub(&c);
        assert_eq!(r.signum(), 1);
        assert_eq!(r.to_f64(), 2f64.powi(-55));
        // (1 + 2^-60)(1 - 2^-60) - 1 = -2^-120 exactly, though every float says 0.
        let one = Dyadic::of(1.0).unwrap();
        let tiny = Dyadic::of(2f64.powi(-60)).unwrap();
        let p = one.add(&tiny).mul(&one.sub(&tiny)).sub(&one);
        assert_eq!(p.to_f64(), -(2f64.powi(-120)));
        // Huge and tiny exponents together.
        let big = Dyadic::of(1e300).unwrap();
        let small = Dyadic::of(1e-300).unwrap();
        assert_eq!(big.add(&small).sub(&big), small);
    }

    #[test]
    fn the_sign_above_zero_is_the_first_nonzero_coefficient() {
        let d = |x: f64| Dyadic::of(x).unwrap();
        assert_eq!(Poly(vec![d(0.0), d(0.0), d(-2.0)]).sign_above_zero(), -1);
        assert_eq!(Poly(vec![d(0.0), d(3.0), d(-2.0)]).sign_above_zero(), 1);
        assert_eq!(Poly(vec![d(-1e-300), d(3.0)]).sign_above_zero(), -1);
        assert_eq!(Poly(vec![d(0.0)]).sign_above_zero(), 0);
        // (eps - 1)(eps + 1) = eps^2 - 1.
        let p = Poly::moving(d(-1.0), 1).mul(&Poly::moving(d(1.0), 1));
        assert_eq!(p, Poly(vec![d(-1.0), d(0.0), d(1.0)]));
    }
}
