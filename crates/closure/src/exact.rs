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
/// polynomial in the infinitesimal of a move. Each contact's wrenches are formed when a
/// determinant first asks for one of them (a verdict usually needs a few).
#[derive(Debug)]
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
fn contact_numbers(c: &PlacedContact) -> Option<[Dyadic; 5]> {
    Some([
        Dyadic::of(c.edge_start.x)?,
        Dyadic::of(c.edge_start.y)?,
        Dyadic::of(c.edge_end.x)?,
        Dyadic::of(c.edge_end.y)?,
        Dyadic::of(c.s)?,
    ])
}

/// The exact wrenches of contact `c` moved by `ds` along its edge and `dmu` in `mu`.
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

impl<'a> Exact<'a> {
    /// The exact wrenches of `grasp` moved infinitesimally: contact `i` by `ds[i]` (-1, 0 or 1;
    /// 0 beyond the list) along its edge, every frictional `mu` by `dmu` (0 or 1).
    pub(crate) fn of(grasp: &'a Grasp, ds: &'a [i8], dmu: i8) -> Exact<'a> {
        let contacts = grasp.contacts();
        let mut owner = Vec::with_capacity(2 * contacts.len() + 1);
        for (i, c) in contacts.iter().enumerate() {
            for k in 0..c.model.num_primitives() {
                owner.push((i, k));
            }
        }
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

/// A double-double number `hi + lo` with a rigorous bound `err` on its distance from the exact
/// value it stands for: the filter between the float determinant and the big integers. Each
/// operation's rounding is bounded by [`DD_U`] times its operands' magnitudes (the double-double
/// sum and product, with the last cross term dropped, are within a few `2^-106` of them).
#[derive(Debug, Clone, Copy, Default)]
struct Dd {
    hi: f64,
    lo: f64,
    err: f64,
}

/// The relative rounding bound of one double-double operation, with a wide margin.
const DD_U: f64 = 1.0 / (1u64 << 50) as f64 / (1u64 << 50) as f64;

/// The factor that covers the float rounding of the error bounds' own arithmetic (a few units
/// of `2^-53` per operation).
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

/// [`WrenchParts::set`] as [`Fused`] work.
struct Set<'a>(&'a mut WrenchParts, &'a [ContactInput]);

impl Fused for Set<'_> {
    type Output = bool;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> bool {
        self.0.set_with::<FMA>(self.1)
    }
}

/// [`WrenchParts::pair`] as [`Fused`] work.
struct PairOf<'a>(&'a WrenchParts, usize, usize);

impl Fused for PairOf<'_> {
    type Output = Option<PairDd>;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> Option<PairDd> {
        self.0.pair_with::<FMA>(self.1, self.2)
    }
}

/// [`WrenchParts::cubic`] as [`Fused`] work.
struct CubicOf<'a>(&'a WrenchParts, &'a PairDd, usize);

impl Fused for CubicOf<'_> {
    type Output = Option<CubicDd>;

    #[inline(always)]
    fn run<const FMA: bool>(self) -> Option<CubicDd> {
        self.0.cubic_with::<FMA>(self.1, self.2)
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

impl Dd {
    #[inline(always)]
    fn of(x: f64) -> Dd {
        Dd {
            hi: x,
            lo: 0.0,
            err: 0.0,
        }
    }

    #[inline(always)]
    fn abs(&self) -> f64 {
        self.hi.abs() + self.lo.abs()
    }

    #[inline(always)]
    fn add(&self, o: &Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (hi, lo) = two_sum(s, e + self.lo + o.lo);
        Dd {
            hi,
            lo,
            err: (self.err + o.err + DD_U * (self.abs() + o.abs())) * UP,
        }
    }

    #[inline(always)]
    fn neg(&self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
            err: self.err,
        }
    }

    #[inline(always)]
    fn sub(&self, o: &Dd) -> Dd {
        self.add(&o.neg())
    }

    #[inline(always)]
    fn mul(&self, o: &Dd) -> Dd {
        self.mul_with::<false>(o)
    }

    /// The product, its error term by [`product_error`].
    #[inline(always)]
    fn mul_with<const FMA: bool>(&self, o: &Dd) -> Dd {
        let p = self.hi * o.hi;
        let e = product_error::<FMA>(self.hi, o.hi, p);
        let (hi, lo) = two_sum(p, e + self.hi * o.lo + self.lo * o.hi);
        let (x, y) = (self.abs(), o.abs());
        Dd {
            hi,
            lo,
            err: (self.err * (y + o.err) + o.err * x + DD_U * x * y) * UP,
        }
    }

    /// The exact sign when the bound decides it.
    fn sign(&self) -> Option<i8> {
        // |hi| beyond |lo| and the error: the exact value has hi's sign.
        let bound = (self.lo.abs() + self.err) * UP;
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

/// The moment `p x f` in double-double.
#[inline(always)]
fn moment_dd<const FMA: bool>(px: &Dd, py: &Dd, fx: &Dd, fy: &Dd) -> Dd {
    px.mul_with::<FMA>(fy).sub(&py.mul_with::<FMA>(fx))
}

/// The parts `a + mu b` of the exact wrenches of contact `c` with its `mu` left free, in
/// double-double (`n + mu u`, `n - mu u` for a frictional contact, `n` for a frictionless one,
/// moments about the origin as in [`contact_wrenches_dd`]).
#[inline(always)]
fn contact_parts_dd<const FMA: bool>(c: &ContactInput, out: &mut [[[Dd; 3]; 2]; 2]) -> usize {
    let (ax, ay) = (Dd::of(c.start.x), Dd::of(c.start.y));
    let (ux, uy) = (Dd::of(c.end.x).sub(&ax), Dd::of(c.end.y).sub(&ay));
    let s = Dd::of(c.s);
    let (px, py) = (
        ax.add(&s.mul_with::<FMA>(&ux)),
        ay.add(&s.mul_with::<FMA>(&uy)),
    );
    let (nx, ny) = (uy.neg(), ux);
    let a = [nx, ny, moment_dd::<FMA>(&px, &py, &nx, &ny)];
    if c.mu.is_some() {
        let b = [ux, uy, moment_dd::<FMA>(&px, &py, &ux, &uy)];
        out[0] = [a, b];
        out[1] = [a, [b[0].neg(), b[1].neg(), b[2].neg()]];
        2
    } else {
        out[0] = [a, [Dd::of(0.0); 3]];
        1
    }
}

/// The determinant of three exact wrenches of a grasp as the cubic in a shared `mu` that it is
/// (each wrench affine in `mu`, the determinant multi-affine in them), its coefficients in
/// double-double: what the critical friction polishes its root on, so that the float it
/// reports is the exact root's to the last bits, not the float cubic's.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct CubicDd([Dd; 4]);

/// The parts `a + mu b` of the exact wrenches of up to five contacts (ten wrenches), in
/// double-double, formed once for the cubics of their determinants ([`WrenchParts::cubic`]).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct WrenchParts {
    parts: [[[Dd; 3]; 2]; 10],
    m: usize,
}

/// `p x q` in double-double.
#[inline(always)]
fn cross_dd<const FMA: bool>(p: &[Dd; 3], q: &[Dd; 3]) -> [Dd; 3] {
    [
        p[1].mul_with::<FMA>(&q[2])
            .sub(&p[2].mul_with::<FMA>(&q[1])),
        p[2].mul_with::<FMA>(&q[0])
            .sub(&p[0].mul_with::<FMA>(&q[2])),
        p[0].mul_with::<FMA>(&q[1])
            .sub(&p[1].mul_with::<FMA>(&q[0])),
    ]
}

/// `p . q` in double-double.
#[inline(always)]
fn dot_dd<const FMA: bool>(p: &[Dd; 3], q: &[Dd; 3]) -> Dd {
    p[0].mul_with::<FMA>(&q[0])
        .add(&p[1].mul_with::<FMA>(&q[1]))
        .add(&p[2].mul_with::<FMA>(&q[2]))
}

impl WrenchParts {
    /// The parts of the wrenches of `contacts` in order (each frictional one's `n + mu u`, then
    /// `n - mu u`), in place of these; `false` (and none) beyond ten wrenches.
    pub(crate) fn set(&mut self, contacts: &[ContactInput]) -> bool {
        fused(Set(self, contacts))
    }

    #[inline(always)]
    fn set_with<const FMA: bool>(&mut self, contacts: &[ContactInput]) -> bool {
        self.m = 0;
        let mut buf = [[[Dd::of(0.0); 3]; 2]; 2];
        for contact in contacts {
            let n = contact.primitives();
            if self.m + n > self.parts.len() {
                self.m = 0;
                return false;
            }
            contact_parts_dd::<FMA>(contact, &mut buf);
            self.parts[self.m..self.m + n].copy_from_slice(&buf[..n]);
            self.m += n;
        }
        true
    }

    /// The pair's part of the cubics of `det(w_a, w_b, w_c)` for every `c`: the cross product
    /// `(a_a + mu b_a) x (a_b + mu b_b) = x0 + mu x1 + mu^2 x2`; `None` for an index beyond the
    /// wrenches.
    pub(crate) fn pair(&self, a: usize, b: usize) -> Option<PairDd> {
        fused(PairOf(self, a, b))
    }

    #[inline(always)]
    fn pair_with<const FMA: bool>(&self, a: usize, b: usize) -> Option<PairDd> {
        if a.max(b) >= self.m {
            return None;
        }
        let cross = cross_dd::<FMA>;
        let ([a0, b0], [a1, b1]) = (&self.parts[a], &self.parts[b]);
        let (y, z) = (cross(a0, b1), cross(b0, a1));
        Some(PairDd([
            cross(a0, a1),
            [y[0].add(&z[0]), y[1].add(&z[1]), y[2].add(&z[2])],
            cross(b0, b1),
        ]))
    }

    /// The cubic of `det(w_a, w_b, w_c)` from the pair's part `pair` of `(a, b)`: `det(p, q, r)`
    /// is `(p x q) . r`, multilinear. `None` for an index beyond the wrenches.
    pub(crate) fn cubic(&self, pair: &PairDd, c: usize) -> Option<CubicDd> {
        fused(CubicOf(self, pair, c))
    }

    #[inline(always)]
    fn cubic_with<const FMA: bool>(&self, pair: &PairDd, c: usize) -> Option<CubicDd> {
        if c >= self.m {
            return None;
        }
        let dot = dot_dd::<FMA>;
        let [x0, x1, x2] = &pair.0;
        let [a2, b2] = &self.parts[c];
        Some(CubicDd([
            dot(x0, a2),
            dot(x1, a2).add(&dot(x0, b2)),
            dot(x2, a2).add(&dot(x1, b2)),
            dot(x2, b2),
        ]))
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

impl WrenchParts {
    /// The exact sign of `det(w_a, w_b, w_c)` at `mu` from the pair's cross product `cross` at
    /// `mu` ([`PairDd::at`] of `(a, b)`) and wrench `c` at `mu` in floats, with a rigorous bound
    /// on both's distance from the exact values; `None` where the bound does not decide. Where
    /// the determinant is small because the pair's lines of action (nearly) coincide, as for
    /// two fingers on opposite parallel sides at the friction that aligns them, the smallness is
    /// in the cross product, computed in double-double, and the dot with the third wrench is
    /// well conditioned: floats suffice for it, one cross product serves every third wrench.
    pub(crate) fn sign_with(&self, cross: &CrossDd, c: usize, mu: f64) -> Option<i8> {
        if c >= self.m || mu.is_nan() || mu < 0.0 {
            return None;
        }
        // Float rounding: the product and the sum of `a + mu b`, each within 2^-53 of its
        // value (`U2`, two units), and the dot's three products and two sums (`DOT`, eight
        // units where five would do).
        const U2: f64 = f64::EPSILON;
        const DOT: f64 = 4.0 * f64::EPSILON;
        let [a, b] = &self.parts[c];
        let (mut dot, mut bound, mut size) = (0.0, 0.0, 0.0);
        for i in 0..3 {
            let w = a[i].hi + mu * b[i].hi;
            let ew = ((a[i].lo.abs() + a[i].err)
                + mu * (b[i].lo.abs() + b[i].err)
                + U2 * (a[i].hi.abs() + mu * b[i].hi.abs()))
                * UP;
            let q = &cross.0[i];
            let eq = (q.lo.abs() + q.err) * UP;
            dot += q.hi * w;
            bound += eq * (w.abs() + ew) + q.hi.abs() * ew;
            size += (q.hi * w).abs();
        }
        // (The bound's own float arithmetic, some twenty roundings of nonnegative terms, each
        // within 2^-53: covered many times over.)
        let bound = (bound + DOT * size) * (1.0 + 1e-12);
        (dot.is_finite() && bound.is_finite() && dot.abs() > bound).then_some(if dot > 0.0 {
            1
        } else {
            -1
        })
    }
}

impl CubicDd {
    /// Its value at `mu` in double-double, with the bound on its distance from the exact value.
    #[inline(always)]
    fn value<const FMA: bool>(&self, mu: f64) -> Dd {
        let x = Dd::of(mu);
        let c = &self.0;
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
        let bits = |d: &Dd| [d.hi.to_bits(), d.lo.to_bits(), d.err.to_bits()];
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
            assert!(plain.set_with::<false>(&inputs) && fma.set_with::<true>(&inputs));
            let m = plain.m;
            for w in 0..m {
                for (p, f) in plain.parts[w]
                    .iter()
                    .flatten()
                    .zip(fma.parts[w].iter().flatten())
                {
                    assert_eq!(bits(p), bits(f));
                }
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
                            plain.cubic_with::<false>(&p, c).unwrap(),
                            plain.cubic_with::<true>(&p, c).unwrap(),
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
        // signed from a pair's exact cross product ([`WrenchParts::sign_with`]) has the big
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
                assert!(parts.set(&inputs));
                for d in -3i64..=3 {
                    let mu = f64::from_bits((align.to_bits() as i64 + d) as u64);
                    let mut moved = g.clone();
                    moved.set_friction(mu);
                    let exact = Exact::of(&moved, &[], 0);
                    for p in 0..6 {
                        for q in p + 1..6 {
                            let cross = parts.pair(p, q).unwrap().at(mu);
                            for r in (0..6).filter(|&r| r != p && r != q) {
                                total += 1;
                                if let Some(sign) = parts.sign_with(&cross, r, mu) {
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
