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
//! first nonzero coefficient: exactly decidable. `crate::expansion` decides it for every move
//! at once (each determinant expanded once in the moves' variables); `Exact` (for the tests)
//! forms each move's cubic on its own, the reference it is checked against.
//!
//! The arithmetic is big-integer ([`num_bigint`]); it is reached only for determinants that the
//! float evaluation cannot sign (see [`crate::hull`]).

#[cfg(test)]
use crate::grasp::Demand;
use crate::grasp::{Grasp, PlacedContact};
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
    pub(crate) fn zero() -> Dyadic {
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
#[cfg(test)]
pub(crate) struct Poly(Vec<Dyadic>);

#[cfg(test)]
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
/// polynomial in the infinitesimal of a move. Each contact's wrenches are formed when a
/// determinant first asks for one of them (a verdict usually needs a few).
#[derive(Debug)]
#[cfg(test)]
pub(crate) struct Exact<'a> {
    grasp: &'a Grasp,
    ds: &'a [i8],
    dmu: i8,
    /// Per wrench: its contact (the demand's is the contact count) and its place there.
    owner: Vec<(usize, usize)>,
    /// Per contact (and the demand), its wrenches once formed.
    formed: Vec<std::cell::OnceCell<Option<Vec<[Poly; 3]>>>>,
}

/// The exact numbers of a contact's edge (start, end) and position `s`, or `None` for a non-finite one.
pub(crate) fn contact_numbers(c: &PlacedContact) -> Option<[Dyadic; 5]> {
    Some([
        Dyadic::of(c.edge_start.x)?,
        Dyadic::of(c.edge_start.y)?,
        Dyadic::of(c.edge_end.x)?,
        Dyadic::of(c.edge_end.y)?,
        Dyadic::of(c.s)?,
    ])
}

/// The exact wrenches of contact `c` moved by `ds` along its edge and `dmu` in `mu`.
#[cfg(test)]
fn contact_wrenches(c: &PlacedContact, ds: i8, dmu: i8) -> Option<Vec<[Poly; 3]>> {
    let [ax, ay, bx, by, s] = contact_numbers(c)?;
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
    Some(match c.model {
        ContactModel::Frictional { mu } => {
            let mu = Poly::moving(Dyadic::of(mu)?, dmu);
            let (tx, ty) = (mu.mul(&ux), mu.mul(&uy));
            vec![
                force(nx.add(&tx), ny.add(&ty)),
                force(nx.sub(&tx), ny.sub(&ty)),
            ]
        }
        ContactModel::Frictionless => vec![force(nx, ny)],
    })
}

#[cfg(test)]
impl<'a> Exact<'a> {
    /// The exact wrenches of `grasp` moved infinitesimally: contact `i` by `ds[i]` (-1, 0 or 1;
    /// 0 beyond the list) along its edge, every frictional `mu` by `dmu` (0 or 1).
    pub(crate) fn of(grasp: &'a Grasp, ds: &'a [i8], dmu: i8) -> Exact<'a> {
        let contacts = grasp.contacts();
        let mut owner: Vec<(usize, usize)> = grasp.wrench_owners().collect();
        if grasp.demand().is_some() {
            owner.push((contacts.len(), 0));
        }
        Exact {
            grasp,
            ds,
            dmu,
            owner,
            formed: (0..=contacts.len())
                .map(|_| std::cell::OnceCell::new())
                .collect(),
        }
    }

    /// Wrench `j`, or `None` when a number of the grasp is not finite.
    fn wrench(&self, j: usize) -> Option<&[Poly; 3]> {
        let (i, k) = self.owner[j];
        let contacts = self.grasp.contacts();
        self.formed[i]
            .get_or_init(|| match contacts.get(i) {
                Some(c) => contact_wrenches(c, self.ds.get(i).copied().unwrap_or(0), self.dmu),
                None => self
                    .grasp
                    .demand()
                    .and_then(|d| demand_wrench(&d, self.grasp))
                    .map(|w| vec![w]),
            })
            .as_ref()
            .map(|w| &w[k])
    }

    /// The exact polynomial `det(w_a, w_b, w_c)`, expanded along the moment row.
    fn det(&self, a: usize, b: usize, c: usize) -> Option<Poly> {
        let (wa, wb, wc) = (self.wrench(a)?, self.wrench(b)?, self.wrench(c)?);
        let cross = |p: &[Poly; 3], q: &[Poly; 3]| p[0].mul(&q[1]).sub(&p[1].mul(&q[0]));
        Some(
            wa[2]
                .mul(&cross(wb, wc))
                .sub(&wb[2].mul(&cross(wa, wc)))
                .add(&wc[2].mul(&cross(wa, wb))),
        )
    }

    /// The exact sign of `det(w_a, w_b, w_c)` just after the move (at it, without one); `None`
    /// when a number of the grasp is not finite.
    pub(crate) fn det_sign(&self, a: usize, b: usize, c: usize) -> Option<i8> {
        Some(self.det(a, b, c)?.sign_above_zero())
    }
}

/// A double-double number `hi + lo` with a magnitude `mag` that bounds its distance from the
/// exact value it stands for: the filter between the float determinant and the big integers.
///
/// The bound is semi-static. Each operation's rounding is within [`DD_U`] times its operands'
/// magnitudes (`|a| + |b|` for a sum, `|a| |b|` for a product: the double-double sum and
/// product, with the last cross term dropped, are within a few `2^-106` of them). Let `M(x)`
/// be the value of the same expression with every input replaced by its absolute value (`mag`:
/// a sum's is the sum of its operands', a product's the product) and `d(x)` its depth (0 for an
/// input, `max(d(a), d(b)) + 1` for a sum, `d(a) + d(b) + 1` for a product). By induction on
/// the expression, `|x~| <= (1 + u)^d M(x)` and `|x~ - x| <= ((1 + u)^d - 1) M(x)` (a sum:
/// `E_a + E_b + u (|a~| + |b~|)`; a product: `E_a |b~| + |a| E_b + u |a~| |b~|`, each within the
/// next power). Every value read here has depth at most 19 (the deepest: a three-contact
/// cubic's coefficient, 13, evaluated by Horner's rule, 19; the determinant of
/// [`det_sign_dd_of`], 19), so its error is within `20 u M(x)`; [`Dd::err`] takes `128 u M(x)`,
/// which also covers the float rounding of `M` itself (each of its operations within `2^-53`,
/// fewer than `10^4` in any one). Unit tests track the depth (`cfg(test)`) and check the bound
/// holds wherever it is read. One add or multiply per operation, where a running bound took
/// ten.
#[derive(Debug, Clone, Copy, Default)]
struct Dd {
    hi: f64,
    lo: f64,
    mag: f64,
    /// The expression's depth, checked where the bound is read (tests only).
    #[cfg(test)]
    depth: u32,
}

/// The relative rounding bound of one double-double operation, with a wide margin.
const DD_U: f64 = 1.0 / (1u64 << 50) as f64 / (1u64 << 50) as f64;

/// The error bound of a value per unit of its magnitude ([`Dd`]): for a depth up to 64.
const DD_BOUND: f64 = 128.0 * DD_U;

/// The greatest depth [`DD_BOUND`] covers.
#[cfg(test)]
const DD_DEPTH: u32 = 64;

/// The factor that covers the float rounding of a bound's own arithmetic (a few units of
/// `2^-53` per operation).
const UP: f64 = 1.0 + 1e-15;

/// The rounding error `a b - p` of the product `p = fl(a b)`, exactly (Dekker's product, with
/// Veltkamp's split of each factor into parts of 26 and 27 bits): no fused multiply-add, which
/// without it in the instruction set the build targets is a call into the math library on
/// every product. Exact where nothing overflows or underflows; an overflow makes it infinite
/// or NaN, which [`Dd::sign`] refuses.
#[inline]
fn two_product_error(a: f64, b: f64, p: f64) -> f64 {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let split = |x: f64| {
        let t = SPLIT * x;
        let high = t - (t - x);
        (high, x - high)
    };
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    ((ah * bh - p) + ah * bl + al * bh) + al * bl
}

/// The rounding error `a b - p` of `p = fl(a b)`, exactly: one fused multiply-add where the
/// code is compiled for a processor that has it (`FMA`, [`fused`]), [`two_product_error`]
/// otherwise. The two are the same number (both exact), so that what is computed does not
/// depend on the processor.
#[inline(always)]
fn product_error<const FMA: bool>(a: f64, b: f64, p: f64) -> f64 {
    if FMA {
        a.mul_add(b, -p)
    } else {
        two_product_error(a, b, p)
    }
}

/// Work on double-doubles that can run with either rounding-error product
/// ([`product_error`]`::<FMA>`): the same numbers either way.
trait Fused {
    type Output;
    fn run<const FMA: bool>(self) -> Self::Output;
}

/// [`Fused::run`] with the fused multiply-add as `pulp`'s operation: inlined, with everything
/// it calls (`#[inline(always)]`, no closures), into the function compiled for the instruction
/// set.
struct WithFma<T>(T);

impl<T: Fused> pulp::WithSimd for WithFma<T> {
    type Output = T::Output;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> T::Output {
        self.0.run::<true>()
    }
}

/// `work` compiled for the processor's fused multiply-add where it has one (x86-64 with AVX2
/// and FMA, chosen at run time through `pulp`; every aarch64), with Dekker's product otherwise:
/// the same numbers, the first in fewer instructions.
#[inline(always)]
fn fused<T: Fused>(work: T) -> T::Output {
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    if let Some(simd) = pulp::x86::V3::try_new() {
        return pulp::Simd::vectorize(simd, WithFma(work));
    }
    if cfg!(target_arch = "aarch64") {
        work.run::<true>()
    } else {
        work.run::<false>()
    }
}

/// [`WrenchParts::pair`] as [`Fused`] work.
struct PairOf<'a>(&'a mut WrenchParts, usize, usize);

impl Fused for PairOf<'_> {
    type Output = Option<PairDd>;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> Option<PairDd> {
        self.0.pair_with::<FMA>(self.1, self.2)
    }
}

/// [`WrenchParts::cubic`] as [`Fused`] work.
struct CubicOf<'a>(&'a mut WrenchParts, [usize; 3]);

impl Fused for CubicOf<'_> {
    type Output = Option<CubicDd>;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> Option<CubicDd> {
        self.0.cubic_with::<FMA>(self.1)
    }
}

/// [`PairDd::at`] as [`Fused`] work.
struct CrossAt<'a>(&'a PairDd, f64);

impl Fused for CrossAt<'_> {
    type Output = CrossDd;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> CrossDd {
        self.0.at_with::<FMA>(self.1)
    }
}

/// [`CubicDd::sign_at`] as [`Fused`] work.
struct SignAt<'a>(&'a CubicDd, f64);

impl Fused for SignAt<'_> {
    type Output = Option<i8>;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> Option<i8> {
        self.0.value::<FMA>(self.1).sign()
    }
}

/// [`CubicDd::polish`] as [`Fused`] work.
struct Polish<'a>(&'a CubicDd, f64);

impl Fused for Polish<'_> {
    type Output = f64;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> f64 {
        self.0.polish_with::<FMA>(self.1)
    }
}

#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a + b` and its rounding error, exactly, where `|a| >= |b|` or `a` is zero (Dekker's fast
/// two-sum: three operations where [`two_sum`] takes six; the same two numbers).
#[inline(always)]
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

impl Dd {
    /// The value `hi + lo` of magnitude `mag` and depth `depth` (the latter in tests only).
    #[inline(always)]
    fn new(hi: f64, lo: f64, mag: f64, depth: u32) -> Dd {
        let _ = depth;
        Dd {
            hi,
            lo,
            mag,
            #[cfg(test)]
            depth,
        }
    }

    #[cfg(test)]
    fn depth(&self) -> u32 {
        self.depth
    }

    #[cfg(not(test))]
    #[inline(always)]
    fn depth(&self) -> u32 {
        0
    }

    #[inline(always)]
    fn of(x: f64) -> Dd {
        Dd::new(x, 0.0, x.abs(), 0)
    }

    /// `a - b` exactly (Knuth's two-sum): an input, its error zero. (An overflow gives a value
    /// that is not finite, which no sign test reads as firm.)
    #[inline(always)]
    fn diff(a: f64, b: f64) -> Dd {
        let (hi, lo) = two_sum(a, -b);
        Dd::new(hi, lo, hi.abs() + lo.abs(), 0)
    }

    /// The bound on its distance from the exact value ([`Dd`]).
    #[inline(always)]
    fn err(&self) -> f64 {
        #[cfg(test)]
        assert!(
            self.depth <= DD_DEPTH,
            "depth {} beyond the bound's",
            self.depth
        );
        DD_BOUND * self.mag
    }

    #[inline(always)]
    fn add(&self, o: &Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (hi, lo) = two_sum(s, e + self.lo + o.lo);
        Dd::new(hi, lo, self.mag + o.mag, self.depth().max(o.depth()) + 1)
    }

    /// Times a small integer `k` (-2 to 2): exact (the error scales with the magnitude).
    #[inline(always)]
    fn times(&self, k: i8) -> Dd {
        let f = f64::from(k);
        Dd::new(self.hi * f, self.lo * f, self.mag * f.abs(), self.depth())
    }

    #[inline(always)]
    fn neg(&self) -> Dd {
        Dd::new(-self.hi, -self.lo, self.mag, self.depth())
    }

    #[inline(always)]
    fn sub(&self, o: &Dd) -> Dd {
        self.add(&o.neg())
    }

    #[inline(always)]
    fn mul(&self, o: &Dd) -> Dd {
        self.mul_with::<false>(o)
    }

    /// The product, its error term by [`product_error`]. (Every `Dd` is normalised, `|lo| <=
    /// ulp(hi) / 2`, as a two-sum leaves it and a scaling by a power of two keeps it, so the
    /// terms added to `p` are within `3 2^-53 |p|` of each other's sum and the renormalisation
    /// is a [`fast_two_sum`]; both factors' `lo` are zero where their `hi` is.)
    #[inline(always)]
    fn mul_with<const FMA: bool>(&self, o: &Dd) -> Dd {
        let p = self.hi * o.hi;
        let e = product_error::<FMA>(self.hi, o.hi, p);
        let (hi, lo) = fast_two_sum(p, e + self.hi * o.lo + self.lo * o.hi);
        Dd::new(hi, lo, self.mag * o.mag, self.depth() + o.depth() + 1)
    }

    /// The exact sign when the bound decides it.
    fn sign(&self) -> Option<i8> {
        // |hi| beyond |lo| and the error: the exact value has hi's sign.
        let bound = (self.lo.abs() + self.err()) * UP;
        (self.hi.is_finite() && bound.is_finite() && self.hi.abs() > bound)
            .then_some(if self.hi > 0.0 { 1 } else { -1 })
    }
}

/// A contact as the exact arithmetic reads it: its edge's vertices, `s`, and `mu` (`None`
/// frictionless).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ContactInput {
    /// The edge's number (for the closed forms of parallel rays, `crate::parallel`).
    pub edge: usize,
    pub start: polygrasp_geometry::Point,
    pub end: polygrasp_geometry::Point,
    pub s: f64,
    pub mu: Option<f64>,
}

impl ContactInput {
    pub(crate) fn of(c: &PlacedContact) -> ContactInput {
        ContactInput {
            edge: c.edge,
            start: c.edge_start,
            end: c.edge_end,
            s: c.s,
            mu: match c.model {
                ContactModel::Frictional { mu } => Some(mu),
                ContactModel::Frictionless => None,
            },
        }
    }

    pub(crate) fn primitives(&self) -> usize {
        1 + usize::from(self.mu.is_some())
    }
}

/// The exact wrench of one ray of contact `c` at `mu` (`side` 0 for `n + mu u`, 1 for
/// `n - mu u`; a frictionless contact's `n` whatever `side` and `mu`), its moment about the
/// origin; `None` for a number that is not finite.
pub(crate) fn ray_exactly(c: &ContactInput, side: usize, mu: f64) -> Option<[Dyadic; 3]> {
    let [fx, fy, ax, ay, ux, uy] = force_exactly(c, side, mu)?;
    let s = Dyadic::of(c.s)?;
    let (px, py) = (ax.add(&s.mul(&ux)), ay.add(&s.mul(&uy)));
    let m = px.mul(&fy).sub(&py.mul(&fx));
    Some([fx, fy, m])
}

/// The force of [`ray_exactly`]'s ray, exactly, with the edge's start and vector after it.
fn force_exactly(c: &ContactInput, side: usize, mu: f64) -> Option<[Dyadic; 6]> {
    let (ax, ay) = (Dyadic::of(c.start.x)?, Dyadic::of(c.start.y)?);
    let (ux, uy) = (Dyadic::of(c.end.x)?.sub(&ax), Dyadic::of(c.end.y)?.sub(&ay));
    let (mut fx, mut fy) = (uy.neg(), ux.clone());
    if c.mu.is_some() {
        let mu = Dyadic::of(mu)?;
        let (tx, ty) = (mu.mul(&ux), mu.mul(&uy));
        (fx, fy) = if side == 0 {
            (fx.add(&tx), fy.add(&ty))
        } else {
            (fx.sub(&tx), fy.sub(&ty))
        };
    }
    Some([fx, fy, ax, ay, ux, uy])
}

/// Whether the forces of three rays (each a contact and its side, as [`ray_exactly`]'s), every
/// frictional `mu` set to `mu`, are exactly parallel (each force a nonzero multiple of the
/// first): then their wrenches' force parts have rank 1, and the determinant of the three is
/// exactly zero (as of two fingers on one side of a square and one on the next at `mu = 1`,
/// where the cone edges of perpendicular sides meet); `None` for a number that is not finite.
pub(crate) fn forces_parallel_exactly(rays: [(&ContactInput, usize); 3], mu: f64) -> Option<bool> {
    let [a, b, c] = rays.map(|(contact, side)| force_exactly(contact, side, mu));
    let (a, b, c) = (a?, b?, c?);
    let cross = |p: &[Dyadic; 6], q: &[Dyadic; 6]| p[0].mul(&q[1]).sub(&p[1].mul(&q[0]));
    Some(cross(&a, &b).is_zero() && cross(&a, &c).is_zero())
}

/// Whether ray `a.1` of contact `a.0` and ray `b.1` of contact `b.0` (as [`ray_exactly`]), every
/// frictional `mu` set to `mu`, are exactly parallel wrenches (their cross product zero: lines of
/// action that coincide, as of fingers on opposite sides of a square at the friction whose
/// tangent is their line's slope), in big integers; `None` for a number that is not finite. Then
/// every determinant holding both is exactly zero, which no float bound can show.
pub(crate) fn rays_parallel_exactly(
    a: (&ContactInput, usize),
    b: (&ContactInput, usize),
    mu: f64,
) -> Option<bool> {
    let (p, q) = (ray_exactly(a.0, a.1, mu)?, ray_exactly(b.0, b.1, mu)?);
    let zero = |i: usize, j: usize| p[i].mul(&q[j]).sub(&p[j].mul(&q[i])).is_zero();
    Some(zero(0, 1) && zero(0, 2) && zero(1, 2))
}

/// The wrenches of contact `c` (as [`contact_wrenches`] without a move) in double-double.
fn contact_wrenches_dd(c: &ContactInput, out: &mut [[Dd; 3]; 2]) -> usize {
    let (ax, ay) = (Dd::of(c.start.x), Dd::of(c.start.y));
    let (ux, uy) = (Dd::of(c.end.x).sub(&ax), Dd::of(c.end.y).sub(&ay));
    let s = Dd::of(c.s);
    let (px, py) = (ax.add(&s.mul(&ux)), ay.add(&s.mul(&uy)));
    let (nx, ny) = (uy.neg(), ux);
    let force = |fx: Dd, fy: Dd| [fx, fy, px.mul(&fy).sub(&py.mul(&fx))];
    match c.mu {
        Some(mu) => {
            let mu = Dd::of(mu);
            let (tx, ty) = (mu.mul(&ux), mu.mul(&uy));
            out[0] = force(nx.add(&tx), ny.add(&ty));
            out[1] = force(nx.sub(&tx), ny.sub(&ty));
            2
        }
        None => {
            out[0] = force(nx, ny);
            1
        }
    }
}

/// The exact sign of `det(w_a, w_b, w_c)` of the grasp's exact wrenches (no move) from a
/// double-double evaluation with its error bound, when the bound decides it; `None` otherwise
/// (the big integers decide) and for the demand's wrench.
pub(crate) fn det_sign_dd(grasp: &Grasp, a: usize, b: usize, c: usize) -> Option<i8> {
    let mut inputs = [ContactInput::default(); 8];
    let contacts = grasp.contacts();
    if contacts.len() > inputs.len() {
        let all: Vec<ContactInput> = contacts.iter().map(ContactInput::of).collect();
        return det_sign_dd_of(&all, a, b, c);
    }
    for (slot, c) in inputs.iter_mut().zip(contacts) {
        *slot = ContactInput::of(c);
    }
    det_sign_dd_of(&inputs[..contacts.len()], a, b, c)
}

/// [`det_sign_dd`] of the wrenches of `contacts` in order (each frictional one's `n + mu u`,
/// then `n - mu u`).
pub(crate) fn det_sign_dd_of(
    contacts: &[ContactInput],
    a: usize,
    b: usize,
    c: usize,
) -> Option<i8> {
    let mut w = [[Dd::of(0.0); 3]; 3];
    let mut at = 0;
    let mut found = 0;
    let mut buf = [[Dd::of(0.0); 3]; 2];
    for contact in contacts {
        let n = contact.primitives();
        if [a, b, c].iter().any(|&j| (at..at + n).contains(&j)) {
            contact_wrenches_dd(contact, &mut buf);
            for (slot, &j) in [a, b, c].iter().enumerate() {
                if (at..at + n).contains(&j) {
                    w[slot] = buf[j - at];
                    found += 1;
                }
            }
        }
        at += n;
    }
    if found < 3 {
        return None;
    }
    det_dd(&w[0], &w[1], &w[2]).sign()
}

/// `det(p, q, r)` along the moment row, in double-double.
fn det_dd(p: &[Dd; 3], q: &[Dd; 3], r: &[Dd; 3]) -> Dd {
    let cross = |p: &[Dd; 3], q: &[Dd; 3]| p[0].mul(&q[1]).sub(&p[1].mul(&q[0]));
    p[2].mul(&cross(q, r))
        .sub(&q[2].mul(&cross(p, r)))
        .add(&r[2].mul(&cross(p, q)))
}

/// The determinant of three exact wrenches of a grasp as the cubic in a shared `mu` that it is
/// (each wrench affine in `mu`, the determinant multi-affine in them), its coefficients in
/// double-double: what the critical friction polishes its root on, so that the float it
/// reports is the exact root's to the last bits, not the float cubic's.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct CubicDd([Dd; 4]);

/// One contact's exact wrenches as the determinants read them: a frictional contact's two are
/// `N + mu T` and `N - mu T`, a frictionless one's `N`, with (the edge vector `u = b - a`
/// unnormalised, `n = J u = (-u_y, u_x)`, the point `p = a + s u`) `N = (n, p . u)` and
/// `T = (u, a x u)` (their moments `p x n = p . u = a . u + s |u|^2` and `p x u = a x u`,
/// `u x u` being zero): `u`, `|u|^2` and the two moments, in double-double.
#[derive(Debug, Clone, Copy, Default)]
struct ContactDd {
    u: [Dd; 2],
    squared: Dd,
    normal: Dd,
    tangent: Dd,
}

/// The exact wrenches of up to five contacts (ten wrenches) in double-double, from the
/// contacts' parts ([`ContactDd`]) and, per pair of contacts, `u_a x u_b` and `u_a . u_b`: the
/// forces are `n = J u` and `u`, whose planar cross products are those two (up to sign), so a
/// determinant's cubic in `mu` takes a dozen products ([`WrenchParts::cubic`]). Each contact's
/// parts and each pair's products are formed when a cubic, a pair or a sign first needs them
/// (most grasps' critical friction needs one determinant's cubic, of two contacts' rays).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct WrenchParts {
    inputs: [ContactInput; 5],
    contacts: [ContactDd; 5],
    /// Bit `a`: contact `a`'s parts formed.
    formed: u8,
    /// `[u_a x u_b, u_a . u_b]` at `a 5 + b` for `a < b`, bit `a 5 + b` of `planar_formed`
    /// once formed.
    planar: [[Dd; 2]; 25],
    planar_formed: u32,
    /// Per wrench, its contact and the sign of its tangent part (1, -1, or 0 frictionless).
    rays: [(u8, i8); 10],
    m: usize,
    /// The wrenches' parts as floats in lanes, once every contact's are formed
    /// (`floats_ready`).
    floats: FloatParts,
    floats_ready: bool,
}

impl WrenchParts {
    /// The wrenches of `contacts` (at most five) in order, in place of these, none of their
    /// parts formed yet; `false` (and none) beyond five.
    pub(crate) fn set<I>(&mut self, contacts: I) -> bool
    where
        I: IntoIterator<Item = ContactInput>,
        I::IntoIter: ExactSizeIterator,
    {
        let contacts = contacts.into_iter();
        self.m = 0;
        self.formed = 0;
        self.planar_formed = 0;
        self.floats_ready = false;
        if contacts.len() > self.contacts.len() {
            return false;
        }
        for (at, (c, slot)) in contacts.zip(&mut self.inputs).enumerate() {
            *slot = c;
            let signs: &[i8] = if c.mu.is_some() { &[1, -1] } else { &[0] };
            for &sign in signs {
                self.rays[self.m] = (at as u8, sign);
                self.m += 1;
            }
        }
        true
    }

    /// Every contact's parts and every pair's products formed (tests compare them).
    #[cfg(test)]
    fn form_all<const FMA: bool>(&mut self) {
        for b in 0..self.contact_count() {
            self.contact_with::<FMA>(b);
            for a in 0..b {
                self.planar_with::<FMA>(a, b);
            }
        }
    }

    /// The number of contacts (the last wrench's contact and those before it).
    fn contact_count(&self) -> usize {
        self.rays[..self.m]
            .last()
            .map_or(0, |&(c, _)| usize::from(c) + 1)
    }

    /// Contact `a`'s parts, formed when first asked for.
    #[inline(always)]
    fn contact_with<const FMA: bool>(&mut self, a: usize) -> &ContactDd {
        if self.formed >> a & 1 == 0 {
            let c = &self.inputs[a];
            let (ax, ay) = (Dd::of(c.start.x), Dd::of(c.start.y));
            let (ux, uy) = (Dd::diff(c.end.x, c.start.x), Dd::diff(c.end.y, c.start.y));
            let squared = ux.mul_with::<FMA>(&ux).add(&uy.mul_with::<FMA>(&uy));
            let along = ax.mul_with::<FMA>(&ux).add(&ay.mul_with::<FMA>(&uy));
            self.contacts[a] = ContactDd {
                u: [ux, uy],
                squared,
                normal: along.add(&Dd::of(c.s).mul_with::<FMA>(&squared)),
                tangent: ax.mul_with::<FMA>(&uy).sub(&ay.mul_with::<FMA>(&ux)),
            };
            self.formed |= 1 << a;
        }
        &self.contacts[a]
    }

    /// `u_a x u_b` and `u_a . u_b` of two contacts, formed (with the contacts' parts) when first
    /// asked for.
    #[inline(always)]
    fn planar_with<const FMA: bool>(&mut self, a: usize, b: usize) -> (Dd, Dd) {
        let (first, second) = (a.min(b), a.max(b));
        let squared = self.contact_with::<FMA>(first).squared;
        self.contact_with::<FMA>(second);
        if a == b {
            return (Dd::of(0.0), squared);
        }
        let at = first * 5 + second;
        if self.planar_formed >> at & 1 == 0 {
            let (p, q) = (&self.contacts[first].u, &self.contacts[second].u);
            self.planar[at] = [
                p[0].mul_with::<FMA>(&q[1])
                    .sub(&p[1].mul_with::<FMA>(&q[0])),
                p[0].mul_with::<FMA>(&q[0])
                    .add(&p[1].mul_with::<FMA>(&q[1])),
            ];
            self.planar_formed |= 1 << at;
        }
        let [x, y] = self.planar[at];
        if a < b {
            (x, y)
        } else {
            (x.neg(), y)
        }
    }

    /// Wrench `w`'s parts `a + mu b`: `a = N`, `b` its tangent sign times `T` (its contact's
    /// parts formed).
    #[inline(always)]
    fn wrench(&self, w: usize) -> [[Dd; 3]; 2] {
        let (c, sign) = self.rays[w];
        let c = &self.contacts[usize::from(c)];
        let [ux, uy] = c.u;
        let b = [ux, uy, c.tangent].map(|x| x.times(sign));
        [[uy.neg(), ux, c.normal], b]
    }

    /// The pair's part of the cubics of `det(w_a, w_b, w_c)` for every `c`: the cross product
    /// `(a_a + mu b_a) x (a_b + mu b_b) = x0 + mu x1 + mu^2 x2`; `None` for an index beyond the
    /// wrenches.
    pub(crate) fn pair(&mut self, a: usize, b: usize) -> Option<PairDd> {
        fused(PairOf(self, a, b))
    }

    #[inline(always)]
    fn pair_with<const FMA: bool>(&mut self, a: usize, b: usize) -> Option<PairDd> {
        if a.max(b) >= self.m {
            return None;
        }
        // With `w = N + mu s T` (`N = (-u_y, u_x, m_N)`, `T = (u_x, u_y, m_T)`) the cross
        // product of rays `(c, s)` and `(d, t)` is `N_c x N_d + mu (t N_c x T_d + s T_c x N_d)
        // + mu^2 s t T_c x T_d`, whose third components are `X`, `(s - t) Y` and `s t X`
        // (`X = u_c x u_d`, `Y = u_c . u_d`, formed once per pair of contacts) and whose
        // first two take eight products of `u` and the moments.
        let ((c, s), (d, t)) = (self.rays[a], self.rays[b]);
        let (c, d) = (usize::from(c), usize::from(d));
        let (x, y) = self.planar_with::<FMA>(c, d);
        let (p, q) = (&self.contacts[c], &self.contacts[d]);
        let mul = |u: &Dd, v: &Dd| u.mul_with::<FMA>(v);
        let [pux, puy] = &p.u;
        let [qux, quy] = &q.u;
        let (ux_nq, nu_xq) = (mul(pux, &q.normal), mul(&p.normal, qux));
        let (uy_nq, nu_yq) = (mul(puy, &q.normal), mul(&p.normal, quy));
        let (uy_tq, tu_yq) = (mul(puy, &q.tangent), mul(&p.tangent, quy));
        let (ux_tq, tu_xq) = (mul(pux, &q.tangent), mul(&p.tangent, qux));
        // N_c x T_d = (u_x m_T' - m_N u_y', m_N u_x' + u_y m_T', -Y), T_c x N_d = (u_y m_N' -
        // m_T u_x', -(m_T u_y' + u_x m_N'), Y).
        let nt = [ux_tq.sub(&nu_yq), nu_xq.add(&uy_tq)];
        let tn = [uy_nq.sub(&tu_xq), tu_yq.add(&ux_nq).neg()];
        let middle = |i: usize| nt[i].times(t).add(&tn[i].times(s));
        let st = s * t;
        Some(PairDd([
            [ux_nq.sub(&nu_xq), uy_nq.sub(&nu_yq), x],
            [middle(0), middle(1), y.times(s - t)],
            [
                uy_tq.sub(&tu_yq).times(st),
                tu_xq.sub(&ux_tq).times(st),
                x.times(st),
            ],
        ]))
    }

    /// The cubic of `det(w_j, w_k, w_l)` in `mu`; `None` for an index beyond the wrenches or a
    /// repeated one.
    pub(crate) fn cubic(&mut self, triple: [usize; 3]) -> Option<CubicDd> {
        fused(CubicOf(self, triple))
    }

    #[inline(always)]
    fn cubic_with<const FMA: bool>(&mut self, [j, k, l]: [usize; 3]) -> Option<CubicDd> {
        if j.max(k).max(l) >= self.m || j == k || k == l || j == l {
            return None;
        }
        let ray = |w: usize| {
            let (c, sign) = self.rays[w];
            (usize::from(c), sign)
        };
        let rays = [ray(j), ray(k), ray(l)];
        let zero = Dd::of(0.0);
        // Two rays of one contact `a` and a ray `(d, sign)`: (cyclically) the pair first,
        // det(N + mu T, N - mu T, w) = -2 mu det(N, T, w), and with `w = N_d + mu sign T_d`
        // det(N, T, N_d) = m_N Y - m_T X - m_N,d |u|^2, det(N, T, T_d) = m_N X + m_T Y -
        // m_T,d |u|^2 (X = u x u_d, Y = u . u_d).
        let pair = if rays[0].0 == rays[1].0 {
            Some((rays[0], rays[2], 1))
        } else if rays[1].0 == rays[2].0 {
            Some((rays[1], rays[0], 1))
        } else if rays[0].0 == rays[2].0 {
            // (Not sorted: det(w_j, w_k, w_l) = -det(w_j, w_l, w_k).)
            Some((rays[0], rays[1], -1))
        } else {
            None
        };
        if let Some(((a, first), (d, sign), order)) = pair {
            let (x, y) = self.planar_with::<FMA>(a, d);
            let (ca, cd) = (&self.contacts[a], &self.contacts[d]);
            let normal = ca
                .normal
                .mul_with::<FMA>(&y)
                .sub(&ca.tangent.mul_with::<FMA>(&x))
                .sub(&cd.normal.mul_with::<FMA>(&ca.squared));
            let tangent = ca
                .normal
                .mul_with::<FMA>(&x)
                .add(&ca.tangent.mul_with::<FMA>(&y))
                .sub(&cd.tangent.mul_with::<FMA>(&ca.squared));
            // (The pair's first ray is N + mu T when its sign is 1.)
            let k = -2 * first * order;
            return Some(CubicDd([
                zero,
                normal.times(k),
                tangent.times(k * sign),
                zero,
            ]));
        }
        // Three contacts: det = sum over the cyclic (i, a, b) of m_i(mu) C_ab(mu), with
        // m_i(mu) = m_N,i + mu s_i m_T,i and the planar cross product of the two forces
        // C_ab(mu) = X_ab (1 + s_a s_b mu^2) + mu (s_a - s_b) Y_ab.
        let mut out = [zero; 4];
        for i in 0..3 {
            let ((ci, si), (ca, sa), (cb, sb)) = (rays[i], rays[(i + 1) % 3], rays[(i + 2) % 3]);
            let (x, y) = self.planar_with::<FMA>(ca, cb);
            let ci = self.contact_with::<FMA>(ci);
            let (normal, tangent) = (&ci.normal, &ci.tangent);
            let nx = normal.mul_with::<FMA>(&x);
            let tx = tangent.mul_with::<FMA>(&x);
            out[0] = out[0].add(&nx);
            out[1] = out[1].add(&tx.times(si));
            out[2] = out[2].add(&nx.times(sa * sb));
            out[3] = out[3].add(&tx.times(si * sa * sb));
            if sa != sb {
                let ny = normal.mul_with::<FMA>(&y);
                let ty = tangent.mul_with::<FMA>(&y);
                out[1] = out[1].add(&ny.times(sa - sb));
                out[2] = out[2].add(&ty.times(si * (sa - sb)));
            }
        }
        Some(CubicDd(out))
    }
}

/// The cross product of two exact wrenches as the quadratic in `mu` that it is, coefficients
/// from the constant term up, in double-double ([`WrenchParts::pair`]): shared by the cubics of
/// every determinant holding the pair.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct PairDd([[Dd; 3]; 3]);

impl PairDd {
    /// The cross product of the two exact wrenches at `mu`, in double-double with its bound.
    pub(crate) fn at(&self, mu: f64) -> CrossDd {
        fused(CrossAt(self, mu))
    }

    #[inline(always)]
    fn at_with<const FMA: bool>(&self, mu: f64) -> CrossDd {
        let x = Dd::of(mu);
        let [x0, x1, x2] = &self.0;
        let mut out = [Dd::default(); 3];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = x2[i]
                .mul_with::<FMA>(&x)
                .add(&x1[i])
                .mul_with::<FMA>(&x)
                .add(&x0[i]);
        }
        CrossDd(out)
    }
}

/// The cross product of two exact wrenches at one `mu` ([`PairDd::at`]): shared by the
/// determinants holding the pair at that `mu`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CrossDd([Dd; 3]);

/// Every wrench's parts `a + mu b` as floats with the bounds on their distance from the exact
/// values, by component and wrench (a structure of arrays, the wrenches in lanes), for
/// [`WrenchParts::signs_with`]: `a`'s leading parts, `|lo| + err` of each, the same of `b`.
#[derive(Debug, Clone, Copy, Default)]
struct FloatParts {
    a: [[f64; 10]; 3],
    ea: [[f64; 10]; 3],
    b: [[f64; 10]; 3],
    eb: [[f64; 10]; 3],
}

/// [`WrenchParts::signs_with`]'s arithmetic as [`Fused`] work (compiled for the processor's
/// vectors: the ten wrenches in lanes).
struct SignsWith<'a>(&'a FloatParts, &'a CrossDd, f64, usize);

impl Fused for SignsWith<'_> {
    type Output = (u32, u32);

    #[inline(always)]
    fn run<const FMA: bool>(self) -> (u32, u32) {
        let SignsWith(parts, cross, mu, m) = self;
        // Float rounding: the product and the sum of `a + mu b`, each within 2^-53 of its
        // value (`U2`, two units), and the dot's three products and two sums (`DOT`, eight
        // units where five would do).
        const U2: f64 = f64::EPSILON;
        const DOT: f64 = 4.0 * f64::EPSILON;
        let (mut dot, mut bound, mut size) = ([0.0; 10], [0.0; 10], [0.0; 10]);
        for (i, q) in cross.0.iter().enumerate() {
            let eq = (q.lo.abs() + q.err()) * UP;
            let (a, ea, b, eb) = (&parts.a[i], &parts.ea[i], &parts.b[i], &parts.eb[i]);
            for w in 0..10 {
                let value = a[w] + mu * b[w];
                let ew = (ea[w] + mu * eb[w] + U2 * (a[w].abs() + mu * b[w].abs())) * UP;
                dot[w] += q.hi * value;
                bound[w] += eq * (value.abs() + ew) + q.hi.abs() * ew;
                size[w] += (q.hi * value).abs();
            }
        }
        let (mut negative, mut decided) = (0u32, 0u32);
        for w in 0..m.min(10) {
            // (The bound's own float arithmetic, some twenty roundings of nonnegative terms,
            // each within 2^-53: covered many times over.)
            let bound = (bound[w] + DOT * size[w]) * (1.0 + 1e-12);
            let firm = dot[w].is_finite() && bound.is_finite() && dot[w].abs() > bound;
            decided |= u32::from(firm) << w;
            negative |= u32::from(dot[w] < 0.0) << w;
        }
        (negative & decided, decided)
    }
}

impl WrenchParts {
    /// The exact signs of `det(w_a, w_b, w_r)` at `mu` for every wrench `r`, from the pair's
    /// cross product `cross` at `mu` ([`PairDd::at`] of `(a, b)`) and each wrench at `mu` in
    /// floats, with a rigorous bound on both's distance from the exact values: bit `r` of the
    /// first mask set where the determinant is negative, of the second where the bound decides
    /// (never for `a` and `b` themselves, whose determinants are zero). Where the determinant
    /// is small because the pair's lines of action (nearly) coincide, as for two fingers on
    /// opposite parallel sides at the friction that aligns them, the smallness is in the cross
    /// product, computed in double-double, and the dot with the third wrench is well
    /// conditioned: floats suffice for it, one cross product serves every third wrench, all of
    /// them at once in lanes. (Every contact's parts formed on the first call.)
    pub(crate) fn signs_with(&mut self, cross: &CrossDd, mu: f64) -> (u32, u32) {
        if mu.is_nan() || mu < 0.0 {
            return (0, 0);
        }
        if !self.floats_ready {
            fused(FormFloats(self));
        }
        fused(SignsWith(&self.floats, cross, mu, self.m))
    }

    /// Every contact's parts formed and the wrenches' float parts laid out for
    /// [`WrenchParts::signs_with`].
    #[inline(always)]
    fn form_floats<const FMA: bool>(&mut self) {
        for c in 0..self.contact_count() {
            self.contact_with::<FMA>(c);
        }
        self.floats = FloatParts::default();
        for w in 0..self.m {
            let [a, b] = self.wrench(w);
            for i in 0..3 {
                self.floats.a[i][w] = a[i].hi;
                self.floats.ea[i][w] = a[i].lo.abs() + a[i].err();
                self.floats.b[i][w] = b[i].hi;
                self.floats.eb[i][w] = b[i].lo.abs() + b[i].err();
            }
        }
        self.floats_ready = true;
    }
}

/// [`WrenchParts::form_floats`] as [`Fused`] work.
struct FormFloats<'a>(&'a mut WrenchParts);

impl Fused for FormFloats<'_> {
    type Output = ();

    #[inline(always)]
    fn run<const FMA: bool>(self) {
        self.0.form_floats::<FMA>();
    }
}

impl CubicDd {
    /// Its value at `mu` in double-double, with the bound on its distance from the exact value.
    #[inline(always)]
    fn value<const FMA: bool>(&self, mu: f64) -> Dd {
        let x = Dd::of(mu);
        let c = &self.0;
        if c[0].mag == 0.0 && c[3].mag == 0.0 {
            // Two rays of one contact and a third, `mu (c1 + c2 mu)` (a magnitude of zero is an
            // exact zero): half the products.
            return c[2].mul_with::<FMA>(&x).add(&c[1]).mul_with::<FMA>(&x);
        }
        c[3].mul_with::<FMA>(&x)
            .add(&c[2])
            .mul_with::<FMA>(&x)
            .add(&c[1])
            .mul_with::<FMA>(&x)
            .add(&c[0])
    }

    /// The exact sign of the determinant at `mu` (a float), when the bound decides it.
    pub(crate) fn sign_at(&self, mu: f64) -> Option<i8> {
        fused(SignAt(self, mu))
    }

    /// Its coefficients' leading parts, from the constant term up: the exact cubic to a
    /// float's precision of each coefficient, with zero for a coefficient whose sign the
    /// double-double cannot tell (exactly zero, as for three exactly parallel forces, or within
    /// its bound of zero).
    pub(crate) fn leading(&self) -> [f64; 4] {
        self.0.map(|c| if c.sign().is_some() { c.hi } else { 0.0 })
    }

    /// Its derivative at `mu`, in floats.
    fn slope(&self, mu: f64) -> f64 {
        let c = &self.0;
        (3.0 * c[3].hi * mu + 2.0 * c[2].hi) * mu + c[1].hi
    }

    /// The root near `guess` (a float root of a cubic within rounding of this one) to the last
    /// bits, by Newton's steps on the double-double values; `guess` itself when the steps do
    /// not settle within `1e-8` of it.
    pub(crate) fn polish(&self, guess: f64) -> f64 {
        fused(Polish(self, guess))
    }

    #[inline(always)]
    fn polish_with<const FMA: bool>(&self, guess: f64) -> f64 {
        let mut x = guess;
        for _ in 0..6 {
            // (The value to about `2^-100` of its terms: the double-double's leading part.)
            let (f, d) = (self.value::<FMA>(x).hi, self.slope(x));
            if f == 0.0 || d == 0.0 || !(f / d).is_finite() {
                break;
            }
            let next = x - f / d;
            let done = (next - x).abs() <= f64::EPSILON * x.abs();
            x = next;
            if done {
                break;
            }
        }
        if x.is_finite() && (x - guess).abs() <= 1e-8 * guess.abs() {
            x
        } else {
            guess
        }
    }
}

/// The wrenches of up to eight contacts in double-double, each contact's formed when a
/// determinant first needs it and kept, for the exact signs of several determinants
/// ([`det_sign_dd_of`] forms the three it needs each time).
#[derive(Debug, Clone)]
pub(crate) struct DdWrenches<'a> {
    contacts: &'a [ContactInput],
    /// Per wrench: its contact and its index among the contact's wrenches.
    owner: [(u8, u8); 16],
    m: usize,
    w: [[Dd; 3]; 16],
    formed: u8,
}

impl<'a> DdWrenches<'a> {
    /// The wrenches of `contacts` (at most eight) in order, none formed yet.
    pub(crate) fn of(contacts: &'a [ContactInput]) -> DdWrenches<'a> {
        let contacts = &contacts[..contacts.len().min(8)];
        let mut owner = [(0u8, 0u8); 16];
        let mut m = 0;
        for (i, c) in contacts.iter().enumerate() {
            for k in 0..c.primitives() {
                owner[m] = (i as u8, k as u8);
                m += 1;
            }
        }
        DdWrenches {
            contacts,
            owner,
            m,
            w: [[Dd::of(0.0); 3]; 16],
            formed: 0,
        }
    }

    fn wrench(&mut self, j: usize) -> [Dd; 3] {
        let (i, k) = self.owner[j];
        if self.formed >> i & 1 == 0 {
            let mut buf = [[Dd::of(0.0); 3]; 2];
            let n = contact_wrenches_dd(&self.contacts[i as usize], &mut buf);
            let first = j - k as usize;
            self.w[first..first + n].copy_from_slice(&buf[..n]);
            self.formed |= 1 << i;
        }
        self.w[j]
    }

    /// The exact sign of `det(w_a, w_b, w_c)` when the error bound decides it.
    pub(crate) fn det_sign(&mut self, a: usize, b: usize, c: usize) -> Option<i8> {
        if a.max(b).max(c) >= self.m {
            return None;
        }
        let (p, q, r) = (self.wrench(a), self.wrench(b), self.wrench(c));
        det_dd(&p, &q, &r).sign()
    }
}

/// The demand's wrench, negated (the grasp must supply `-w`), its moment `m + c x f` about the
/// origin from the moment `m` about the center `c`.
#[cfg(test)]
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

    /// [`rays_parallel_exactly`] and [`forces_parallel_exactly`] against rational arithmetic
    /// (`num_rational`, an independent route), on rays of edges between points of a dyadic grid
    /// at `s` and `mu` of a dyadic grid (so that many pairs are exactly parallel: lines of
    /// action that coincide, cone edges of sides at right angles at `mu = 1`) and again with
    /// `s` or `mu` moved by one unit in the last place (parallel within 1e-16, not exactly).
    #[test]
    fn exact_parallels_are_the_rationals() {
        use num_rational::BigRational;
        use num_traits::Zero;
        let q = |x: f64| BigRational::from_float(x).unwrap();
        // The ray's force and moment about the origin, in rationals.
        let ray = |c: &ContactInput, side: usize, mu: f64| {
            let (ux, uy) = (q(c.end.x) - q(c.start.x), q(c.end.y) - q(c.start.y));
            let (px, py) = (q(c.start.x) + q(c.s) * &ux, q(c.start.y) + q(c.s) * &uy);
            let sign = if side == 0 { q(mu) } else { -q(mu) };
            let (fx, fy) = match c.mu {
                Some(_) => (-&uy + &sign * &ux, ux.clone() + &sign * &uy),
                None => (-uy, ux),
            };
            let m = &px * &fy - &py * &fx;
            [fx, fy, m]
        };
        let mut next = crate::testing::uniform(0x9a_4a11e1);
        let mut pick = |k: f64| (next() * k).floor();
        let (mut seen, mut forces_seen) = ([0usize; 2], [0usize; 2]);
        for trial in 0..4000 {
            let mut contact = || {
                let point = |x: f64, y: f64| polygrasp_geometry::Point::new(x, y);
                let (start, end) = loop {
                    let (a, b) = (
                        point(pick(3.0) / 2.0, pick(3.0) / 2.0),
                        point(pick(3.0) / 2.0, pick(3.0) / 2.0),
                    );
                    if a != b {
                        break (a, b);
                    }
                };
                ContactInput {
                    edge: 0,
                    start,
                    end,
                    s: (1.0 + pick(7.0)) / 8.0,
                    mu: (pick(5.0) > 0.0).then_some(1.0),
                }
            };
            let (mut a, mut b, c) = (contact(), contact(), contact());
            let mut mu = (1.0 + pick(8.0)) / 4.0;
            let sides = [trial % 2, trial / 2 % 2, trial / 4 % 2];
            if trial % 2 == 0 && a.mu.is_some() {
                // `b` on the line of action of `a`'s ray, facing it: its edge `a`'s reversed and
                // moved along the ray, at the mirrored `s`, the same side.
                let (ux, uy) = (a.end.x - a.start.x, a.end.y - a.start.y);
                let sign = if sides[0] == 0 { mu } else { -mu };
                let k = (1.0 + pick(2.0)) / 2.0;
                let (dx, dy) = (k * (-uy + sign * ux), k * (ux + sign * uy));
                let shift = |p: polygrasp_geometry::Point| {
                    polygrasp_geometry::Point::new(p.x + dx, p.y + dy)
                };
                b = ContactInput {
                    start: shift(a.end),
                    end: shift(a.start),
                    s: 1.0 - a.s,
                    mu: a.mu,
                    ..b
                };
            }
            if trial % 3 == 1 {
                a.s = f64::from_bits(a.s.to_bits() + 1);
            } else if trial % 3 == 2 {
                mu = f64::from_bits(mu.to_bits() + 1);
            }
            let (p, r) = (ray(&a, sides[0], mu), ray(&b, sides[1], mu));
            let cross = |i: usize, j: usize, p: &[BigRational; 3], r: &[BigRational; 3]| {
                (&p[i] * &r[j] - &p[j] * &r[i]).is_zero()
            };
            let want = cross(0, 1, &p, &r) && cross(0, 2, &p, &r) && cross(1, 2, &p, &r);
            let got = rays_parallel_exactly((&a, sides[0]), (&b, sides[1]), mu).unwrap();
            assert_eq!(got, want, "{a:?} {b:?} {sides:?} {mu}");
            seen[usize::from(want)] += 1;
            let t = ray(&c, sides[2], mu);
            let want = cross(0, 1, &p, &r) && cross(0, 1, &p, &t);
            let got = forces_parallel_exactly([(&a, sides[0]), (&b, sides[1]), (&c, sides[2])], mu)
                .unwrap();
            assert_eq!(got, want, "{a:?} {b:?} {c:?} {sides:?} {mu}");
            forces_seen[usize::from(want)] += 1;
        }
        assert!(
            seen[1] >= 100 && seen[0] >= 1000 && forces_seen[1] >= 20,
            "{seen:?} {forces_seen:?}"
        );
    }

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

    /// Where the double-double filter signs a determinant, its sign is the big integers'; and
    /// it signs most of them, also those the float filter cannot (exact zeros excepted).
    #[test]
    fn the_fused_products_compute_the_same_numbers_as_dekkers() {
        // Every operation of the exact cubics, with the fused multiply-add (as `fused` runs it
        // where the processor has one) and with Dekker's product (where it has none), bit for
        // bit: the error term of a product is exact either way.
        use crate::{testing, Contact};
        use polygrasp_geometry::Polygon;
        let hexagon = Polygon::from_coords(&testing::HEXAGON).unwrap();
        let bits = |d: &Dd| [d.hi.to_bits(), d.lo.to_bits(), d.mag.to_bits()];
        let mut rng = testing::uniform(7);
        let mut compared = 0;
        for _ in 0..200 {
            let contacts: Vec<Contact> = (0..3)
                .map(|i| {
                    let (edge, s) = ((rng() * 6.0) as usize % 6, 0.01 + 0.98 * rng());
                    if i == 2 && rng() < 0.3 {
                        Contact::frictionless(edge, s)
                    } else {
                        Contact::frictional(edge, s, 0.5)
                    }
                })
                .collect();
            let g = Grasp::new(&hexagon, None, &contacts).unwrap();
            let inputs: Vec<ContactInput> = g.contacts().iter().map(ContactInput::of).collect();
            let (mut plain, mut fma) = (WrenchParts::default(), WrenchParts::default());
            assert!(plain.set(inputs.iter().copied()) && fma.set(inputs.iter().copied()));
            plain.form_all::<false>();
            fma.form_all::<true>();
            let m = plain.m;
            for w in 0..m {
                for (p, f) in plain
                    .wrench(w)
                    .iter()
                    .flatten()
                    .zip(fma.wrench(w).iter().flatten())
                {
                    assert_eq!(bits(p), bits(f));
                }
            }
            for (p, f) in plain
                .planar
                .iter()
                .flatten()
                .zip(fma.planar.iter().flatten())
            {
                assert_eq!(bits(p), bits(f));
            }
            let mu = 0.05 + 2.0 * rng();
            for a in 0..m {
                for b in a + 1..m {
                    let (p, f) = (
                        plain.pair_with::<false>(a, b).unwrap(),
                        plain.pair_with::<true>(a, b).unwrap(),
                    );
                    for (x, y) in p.0.iter().flatten().zip(f.0.iter().flatten()) {
                        assert_eq!(bits(x), bits(y));
                    }
                    let (cp, cf) = (p.at_with::<false>(mu), p.at_with::<true>(mu));
                    for (x, y) in cp.0.iter().zip(&cf.0) {
                        assert_eq!(bits(x), bits(y));
                    }
                    for c in (0..m).filter(|&c| c != a && c != b) {
                        let (x, y) = (
                            plain.cubic_with::<false>([a, b, c]).unwrap(),
                            plain.cubic_with::<true>([a, b, c]).unwrap(),
                        );
                        for (u, v) in x.0.iter().zip(&y.0) {
                            assert_eq!(bits(u), bits(v));
                        }
                        assert_eq!(bits(&x.value::<false>(mu)), bits(&x.value::<true>(mu)));
                        assert_eq!(
                            x.polish_with::<false>(mu).to_bits(),
                            x.polish_with::<true>(mu).to_bits()
                        );
                        compared += 1;
                    }
                }
            }
        }
        assert!(compared > 10_000, "{compared}");
    }

    #[test]
    fn a_pairs_cross_product_signs_only_what_the_big_integers_say() {
        // Two fingers on opposite sides (antiparallel within rounding on the shipped hexagon,
        // exactly on the square) and a third: at the friction that puts the two on one line
        // (the pair's critical friction) and a few floats either side, every determinant
        // signed from a pair's exact cross product ([`WrenchParts::signs_with`]) has the big
        // integers' sign, and those of the aligned pair are signed so.
        use crate::critical::{critical_mu, CriticalMu};
        use crate::{testing, Contact};
        use polygrasp_geometry::Polygon;
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let hexagon = Polygon::from_coords(&testing::HEXAGON).unwrap();
        let (mut signed, mut aligned, mut total) = (0, 0, 0);
        for (poly, opposite, third) in [
            (&square, (0, 2), 1),
            (&hexagon, (0, 3), 1),
            (&hexagon, (4, 1), 2),
        ] {
            for i in 0..24 {
                let (sa, sb, sc) = (
                    0.05 + 0.9 * ((i * 7) % 24) as f64 / 24.0,
                    0.1 + 0.8 * (i % 5) as f64 / 5.0,
                    0.3 + 0.02 * i as f64,
                );
                let pair = [
                    Contact::frictional(opposite.0, sa, 0.5),
                    Contact::frictional(opposite.1, sb, 0.5),
                ];
                let two = Grasp::new(poly, None, &pair).unwrap();
                let CriticalMu::At(align) = critical_mu(poly, &two) else {
                    continue;
                };
                let contacts = [pair[0], pair[1], Contact::frictional(third, sc, 0.5)];
                let g = Grasp::new(poly, None, &contacts).unwrap();
                let inputs: Vec<ContactInput> = g.contacts().iter().map(ContactInput::of).collect();
                let mut parts = WrenchParts::default();
                assert!(parts.set(inputs.iter().copied()));
                for d in -3i64..=3 {
                    let mu = f64::from_bits((align.to_bits() as i64 + d) as u64);
                    let mut moved = g.clone();
                    moved.set_friction(mu);
                    let exact = Exact::of(&moved, &[], 0);
                    for p in 0..6 {
                        for q in p + 1..6 {
                            let cross = parts.pair(p, q).unwrap().at(mu);
                            let (negative, decided) = parts.signs_with(&cross, mu);
                            assert_eq!(decided & (1 << p | 1 << q), 0);
                            for r in (0..6).filter(|&r| r != p && r != q) {
                                total += 1;
                                if decided >> r & 1 == 1 {
                                    let sign = if negative >> r & 1 == 1 { -1 } else { 1 };
                                    assert_eq!(
                                        Some(sign),
                                        exact.det_sign(p, q, r),
                                        "{contacts:?} at {mu:e}: ({p}, {q}) {r}"
                                    );
                                    signed += 1;
                                    // (The first finger's rays are 0, 1; the second's 2, 3.)
                                    aligned += usize::from(p < 2 && (2..4).contains(&q));
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(
            signed * 2 > total && aligned > 1000,
            "{signed} ({aligned} aligned) of {total}"
        );
    }

    /// The cubic of a determinant of exact wrenches in `mu`, in big integers: each wrench
    /// `a + mu b` (`a = (n, p x n)`, `b = sign (u, p x u)`, `p = a + s u`, as the input says),
    /// the coefficients the sums of the determinants with `b` in 0 to 3 of the columns.
    fn exact_cubic(inputs: &[ContactInput], triple: [usize; 3]) -> [Dyadic; 4] {
        let mut parts = Vec::new();
        for c in inputs {
            let d = |x: f64| Dyadic::of(x).unwrap();
            let (ax, ay) = (d(c.start.x), d(c.start.y));
            let (ux, uy) = (d(c.end.x).sub(&ax), d(c.end.y).sub(&ay));
            let (px, py) = (ax.add(&d(c.s).mul(&ux)), ay.add(&d(c.s).mul(&uy)));
            let (nx, ny) = (uy.neg(), ux.clone());
            let a = [nx.clone(), ny.clone(), px.mul(&ny).sub(&py.mul(&nx))];
            let b = [ux.clone(), uy.clone(), px.mul(&uy).sub(&py.mul(&ux))];
            if c.mu.is_some() {
                parts.push((a.clone(), b.clone()));
                parts.push((a, b.map(|x| x.neg())));
            } else {
                parts.push((a, [Dyadic::zero(), Dyadic::zero(), Dyadic::zero()]));
            }
        }
        let det = |p: &[Dyadic; 3], q: &[Dyadic; 3], r: &[Dyadic; 3]| {
            let cross = |p: &[Dyadic; 3], q: &[Dyadic; 3]| p[0].mul(&q[1]).sub(&p[1].mul(&q[0]));
            p[2].mul(&cross(q, r))
                .sub(&q[2].mul(&cross(p, r)))
                .add(&r[2].mul(&cross(p, q)))
        };
        let mut out = [
            Dyadic::zero(),
            Dyadic::zero(),
            Dyadic::zero(),
            Dyadic::zero(),
        ];
        for mask in 0..8usize {
            let pick = |i: usize| {
                let (a, b) = &parts[triple[i]];
                if mask >> i & 1 == 1 {
                    b
                } else {
                    a
                }
            };
            let term = det(pick(0), pick(1), pick(2));
            let degree = mask.count_ones() as usize;
            out[degree] = out[degree].add(&term);
        }
        out
    }

    #[test]
    fn the_contacts_cubics_hold_the_big_integers_within_their_bounds() {
        // Every triple of the wrenches of random grasps (frictional and frictionless, fingers on
        // one side, on opposite sides, on a part far from the origin): each double-double
        // coefficient of [`WrenchParts::cubic`] is within its bound of the big integers' (the
        // exact cubic), and its signs at random `mu` are theirs where it gives one.
        use crate::{testing, Contact};
        use polygrasp_geometry::Polygon;
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let hexagon = Polygon::from_coords(&testing::HEXAGON).unwrap();
        let far: Vec<[f64; 2]> = testing::HEXAGON
            .iter()
            .map(|p| [3e5 + 7.0 * p[0], -1e6 + 7.0 * p[1]])
            .collect();
        let far = Polygon::from_coords(&far).unwrap();
        let mut rng = testing::uniform(11);
        let (mut checked, mut signed) = (0, 0);
        for (trial, poly) in [&square, &hexagon, &far]
            .iter()
            .cycle()
            .take(300)
            .enumerate()
        {
            let n = poly.num_edges();
            let k = 2 + trial % 3;
            let contacts: Vec<Contact> = (0..k)
                .map(|i| {
                    let edge = if i > 0 && rng() < 0.3 {
                        0
                    } else {
                        (rng() * n as f64) as usize % n
                    };
                    let s = if rng() < 0.2 { 0.5 } else { rng() };
                    if rng() < 0.25 {
                        Contact::frictionless(edge, s)
                    } else {
                        Contact::frictional(edge, s, 0.5)
                    }
                })
                .collect();
            let g = Grasp::new(poly, None, &contacts).unwrap();
            let inputs: Vec<ContactInput> = g.contacts().iter().map(ContactInput::of).collect();
            let mut rays = WrenchParts::default();
            assert!(rays.set(inputs.iter().copied()));
            let m = rays.m;
            for j in 0..m {
                for k in 0..m {
                    for l in 0..m {
                        let Some(cubic) = rays.cubic([j, k, l]) else {
                            assert!(j == k || k == l || j == l);
                            continue;
                        };
                        let exact = exact_cubic(&inputs, [j, k, l]);
                        for (c, e) in cubic.0.iter().zip(&exact) {
                            let off = e
                                .sub(&Dyadic::of(c.hi).unwrap())
                                .sub(&Dyadic::of(c.lo).unwrap());
                            assert!(
                                off.to_f64().abs() <= c.err() * (1.0 + 1e-9),
                                "{contacts:?} ({j}, {k}, {l}): {c:?} against {}",
                                e.to_f64()
                            );
                        }
                        let mu = 0.01 + 3.0 * rng();
                        if let Some(sign) = cubic.sign_at(mu) {
                            let x = Dyadic::of(mu).unwrap();
                            let mut value = Dyadic::zero();
                            for c in exact.iter().rev() {
                                value = value.mul(&x).add(c);
                            }
                            assert_eq!(sign, value.signum(), "{contacts:?} ({j}, {k}, {l})");
                            signed += 1;
                        }
                        checked += 1;
                    }
                }
            }
        }
        assert!(
            checked > 5000 && signed * 2 > checked,
            "{signed} of {checked}"
        );
    }

    #[test]
    fn the_double_double_filter_signs_only_what_the_big_integers_say() {
        use crate::Contact;
        use polygrasp_geometry::Polygon;
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let near = [1e-12, 0.25, 0.5, 0.75, 1.0 - 1e-12, 0.1, 0.3];
        let (mut signed, mut total) = (0, 0);
        for i in 0..400usize {
            let pick = |k: usize| near[(i / 7usize.pow(k as u32)) % near.len()];
            let contacts = [
                Contact::frictional(0, pick(0), 0.5),
                Contact::frictional(2, pick(1), [0.5, 0.25, 1e-6][i % 3]),
                Contact::frictionless(1 + 2 * (i % 2), pick(2)),
            ];
            let g = Grasp::new(&square, None, &contacts).unwrap();
            let exact = Exact::of(&g, &[], 0);
            for a in 0..5 {
                for b in a + 1..5 {
                    for c in b + 1..5 {
                        total += 1;
                        if let Some(sign) = det_sign_dd(&g, a, b, c) {
                            assert_eq!(Some(sign), exact.det_sign(a, b, c), "{contacts:?}");
                            signed += 1;
                        }
                    }
                }
            }
        }
        assert!(signed * 2 > total, "{signed} of {total}");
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
