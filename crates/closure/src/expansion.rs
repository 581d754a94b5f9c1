//! The determinants of the boundary search ([`crate::input`]) expanded once in the moves'
//! variables, so that each move's sign is read off the coefficients instead of a determinant
//! being formed again, in big integers, for every move.
//!
//! A move (`crate::exact`'s module doc) sets `s_i + eps ds_i` and `mu + eps dmu` with `ds_i` in
//! `{-1, 0, 1}` and `dmu` in `{0, 1}`. Write `x_i = eps ds_i` and `y = eps dmu` as independent
//! variables. Each primitive wrench of contact `i` is then affine in `(x_i, y)`: with the
//! unnormalised edge vector `u`, `p = p_0 + x_i u`, a ray `f = f_0 + sigma y u` (`sigma = ±1`
//! its side; `n` for a frictionless contact, no `y`), and its moment
//!
//! `p x f = p_0 x f_0 + x_i (u x f_0) + sigma y (p_0 x u)`,
//!
//! the term in `x_i y` being `sigma (u x u) = 0`. A determinant of three wrenches, expanded along
//! its moment row (`tau_a (f_b x f_c) - ...`), is a polynomial of degree at most 3 in the
//! variables, found exactly once ([`Expanded`]); under a move each monomial becomes its
//! coefficient times `eps^degree` times a product of the move's `ds_i` and `dmu`, each -1, 0 or
//! 1, so the move's cubic in `eps` is a signed sum of the coefficients, degree by degree
//! ([`Expanded::sign_under`]). It is the polynomial that `exact::Exact` (the tests' reference)
//! forms for each move on its own (exact arithmetic both ways: the same sign), at the cost of
//! one such formation for all the moves together.

use crate::exact::{contact_numbers, ray_exactly, ContactInput, Dyadic};
use crate::grasp::{Grasp, PlacedContact};
use crate::ContactModel;

/// A monomial: the indices of its variables (with repetition), ascending, [`NONE`] after them.
/// Variable `i < k` is contact `i`'s `x_i`; variable `k` (`k` contacts) is `y`.
type Monomial = [u8; 3];

/// The filler of a [`Monomial`]'s unused places.
const NONE: u8 = u8::MAX;

/// The constant monomial.
const ONE: Monomial = [NONE; 3];

/// A polynomial in the moves' variables: its nonzero terms, each monomial once.
#[derive(Debug, Clone, Default)]
struct Poly(Vec<(Monomial, Dyadic)>);

impl Poly {
    fn constant(c: Dyadic) -> Poly {
        Poly::term(ONE, c)
    }

    fn term(m: Monomial, c: Dyadic) -> Poly {
        if c.is_zero() {
            Poly::default()
        } else {
            Poly(vec![(m, c)])
        }
    }

    /// Adds `c` times monomial `m`.
    fn push(&mut self, m: Monomial, c: Dyadic) {
        if c.is_zero() {
            return;
        }
        match self.0.iter_mut().find(|(n, _)| *n == m) {
            Some((_, d)) => *d = d.add(&c),
            None => self.0.push((m, c)),
        }
    }

    fn add(mut self, other: &Poly) -> Poly {
        for (m, c) in &other.0 {
            self.push(*m, c.clone());
        }
        self
    }

    fn sub(self, other: &Poly) -> Poly {
        self.add(&other.neg())
    }

    fn neg(&self) -> Poly {
        Poly(self.0.iter().map(|(m, c)| (*m, c.neg())).collect())
    }

    fn mul(&self, other: &Poly) -> Option<Poly> {
        let mut out = Poly::default();
        for (m, a) in &self.0 {
            for (n, b) in &other.0 {
                out.push(times(m, n)?, a.mul(b));
            }
        }
        Some(out)
    }
}

/// The product of two monomials; `None` beyond degree 3, which no determinant reaches (a
/// moment is affine in the variables, a force affine in `y` alone: `tau (f x f)` is a cubic).
fn times(m: &Monomial, n: &Monomial) -> Option<Monomial> {
    let mut out = ONE;
    for (at, &v) in m.iter().chain(n).filter(|&&v| v != NONE).enumerate() {
        *out.get_mut(at)? = v;
    }
    out.sort_unstable();
    Some(out)
}

/// One wrench's components (force `x`, `y`, moment about the origin), each affine in its
/// contact's variables.
type Wrench = [Poly; 3];

/// The exact wrenches of contact `c` (number `i` of `k`) as polynomials in the moves'
/// variables: two rays `n + mu u`, `n - mu u` if frictional, `n` if not. `None` when a number
/// is not finite or the variables would not fit a byte.
fn contact_wrenches(c: &PlacedContact, i: usize, k: usize) -> Option<Vec<Wrench>> {
    let (x, y) = (u8::try_from(i).ok()?, u8::try_from(k).ok()?);
    if y == NONE {
        return None;
    }
    let [ax, ay, bx, by, s] = contact_numbers(c)?;
    let (ux, uy) = (bx.sub(&ax), by.sub(&ay));
    let (px, py) = (ax.add(&s.mul(&ux)), ay.add(&s.mul(&uy)));
    // n = (-u_y, u_x); a ray's force n + sigma mu u, its moment about the origin.
    let (nx, ny) = (uy.neg(), ux.clone());
    let ray = |fx: Dyadic, fy: Dyadic, sigma: Option<bool>| -> Wrench {
        let tau = px.mul(&fy).sub(&py.mul(&fx));
        // The moment's coefficient of x_i: u x f_0.
        let along = ux.mul(&fy).sub(&uy.mul(&fx));
        let mut moment = Poly::constant(tau);
        moment.push([x, NONE, NONE], along);
        let (mut force_x, mut force_y) = (Poly::constant(fx), Poly::constant(fy));
        if let Some(plus) = sigma {
            // The rise of mu: sigma y u in the force, sigma y (p_0 x u) in the moment.
            let side = |d: &Dyadic| if plus { d.clone() } else { d.neg() };
            force_x.push([y, NONE, NONE], side(&ux));
            force_y.push([y, NONE, NONE], side(&uy));
            moment.push([y, NONE, NONE], side(&px.mul(&uy).sub(&py.mul(&ux))));
        }
        [force_x, force_y, moment]
    };
    Some(match c.model {
        ContactModel::Frictional { mu } => {
            let mu = Dyadic::of(mu)?;
            let (tx, ty) = (mu.mul(&ux), mu.mul(&uy));
            vec![
                ray(nx.add(&tx), ny.add(&ty), Some(true)),
                ray(nx.sub(&tx), ny.sub(&ty), Some(false)),
            ]
        }
        ContactModel::Frictionless => vec![ray(nx, ny, None)],
    })
}

/// The demand's wrench `-w`, its moment about the origin, constant.
fn demand_wrench(grasp: &Grasp) -> Option<Vec<Wrench>> {
    let d = grasp.demand()?;
    let (fx, fy, mz) = (Dyadic::of(d.fx)?, Dyadic::of(d.fy)?, Dyadic::of(d.mz)?);
    let center = grasp.center();
    let (cx, cy) = (Dyadic::of(center.x)?, Dyadic::of(center.y)?);
    let moment = mz.add(&cx.mul(&fy)).sub(&cy.mul(&fx));
    Some(vec![[
        Poly::constant(fx.neg()),
        Poly::constant(fy.neg()),
        Poly::constant(moment.neg()),
    ]])
}

/// The exact wrenches of a grasp as polynomials in the moves' variables, in the order of
/// [`Grasp::primitive_wrenches_about`] (the demand's `-w` last, constant). Each contact's are
/// formed when a determinant first asks for one of them.
#[derive(Debug)]
pub(crate) struct Expansions<'a> {
    grasp: &'a Grasp,
    /// Per wrench: its contact (the demand's is the contact count) and its place there.
    owner: Vec<(usize, usize)>,
    /// Per contact (and the demand), its wrenches once formed.
    formed: Vec<std::cell::OnceCell<Option<Vec<Wrench>>>>,
    /// Per wrench, its value without a move, once asked (for the signs of the grasp as given,
    /// which need no variable).
    constant: Vec<std::cell::OnceCell<Option<[Dyadic; 3]>>>,
}

impl<'a> Expansions<'a> {
    /// The wrenches of `grasp`, none formed yet.
    pub(crate) fn of(grasp: &'a Grasp) -> Expansions<'a> {
        let k = grasp.contacts().len();
        let mut owner: Vec<(usize, usize)> = grasp.wrench_owners().collect();
        if grasp.demand().is_some() {
            owner.push((k, 0));
        }
        Expansions {
            grasp,
            formed: (0..=k).map(|_| std::cell::OnceCell::new()).collect(),
            constant: (0..owner.len())
                .map(|_| std::cell::OnceCell::new())
                .collect(),
            owner,
        }
    }

    /// Wrench `j`; `None` when a number of its contact is not finite, or `j` is out of range.
    fn wrench(&self, j: usize) -> Option<&Wrench> {
        let &(i, place) = self.owner.get(j)?;
        let contacts = self.grasp.contacts();
        self.formed[i]
            .get_or_init(|| match contacts.get(i) {
                Some(c) => contact_wrenches(c, i, contacts.len()),
                None => demand_wrench(self.grasp),
            })
            .as_ref()?
            .get(place)
    }

    /// `det(w_a, w_b, w_c)` expanded along the moment row, exactly; `None` where a wrench is not
    /// formed ([`Self::wrench`]).
    pub(crate) fn det(&self, a: usize, b: usize, c: usize) -> Option<Expanded> {
        let (wa, wb, wc) = (self.wrench(a)?, self.wrench(b)?, self.wrench(c)?);
        let cross = |p: &Wrench, q: &Wrench| Some(p[0].mul(&q[1])?.sub(&p[1].mul(&q[0])?));
        let det = wa[2]
            .mul(&cross(wb, wc)?)?
            .sub(&wb[2].mul(&cross(wa, wc)?)?)
            .add(&wc[2].mul(&cross(wa, wb)?)?);
        Some(Expanded {
            terms: det.0,
            y: u8::try_from(self.grasp.contacts().len()).ok()?,
        })
    }

    /// Wrench `j` without a move ([`crate::exact::ray_exactly`]; the demand's from its
    /// expansion, constant); `None` as [`Self::wrench`].
    fn constant(&self, j: usize) -> Option<&[Dyadic; 3]> {
        let &(i, place) = self.owner.get(j)?;
        self.constant[j]
            .get_or_init(|| match self.grasp.contacts().get(i) {
                Some(c) => {
                    let input = ContactInput::of(c);
                    ray_exactly(&input, place, input.mu.unwrap_or(0.0))
                }
                None => {
                    let w = self.wrench(j)?;
                    Some(std::array::from_fn(|r| {
                        w[r].0
                            .iter()
                            .find(|(m, _)| *m == ONE)
                            .map_or_else(Dyadic::zero, |(_, c)| c.clone())
                    }))
                }
            })
            .as_ref()
    }

    /// The exact sign of `det(w_a, w_b, w_c)` without a move, expanded as [`Self::det`]; `None`
    /// where a wrench is not formed.
    pub(crate) fn sign(&self, a: usize, b: usize, c: usize) -> Option<i8> {
        let (wa, wb, wc) = (self.constant(a)?, self.constant(b)?, self.constant(c)?);
        let cross = |p: &[Dyadic; 3], q: &[Dyadic; 3]| p[0].mul(&q[1]).sub(&p[1].mul(&q[0]));
        let det = wa[2]
            .mul(&cross(wb, wc))
            .sub(&wb[2].mul(&cross(wa, wc)))
            .add(&wc[2].mul(&cross(wa, wb)));
        Some(det.signum())
    }
}

/// A determinant as a polynomial in the moves' variables ([`Expansions::det`]).
#[derive(Debug, Clone)]
pub(crate) struct Expanded {
    terms: Vec<(Monomial, Dyadic)>,
    /// The number of the variable `y`.
    y: u8,
}

impl Expanded {
    /// The sign of the determinant just after the move `ds` (per contact; 0 beyond the list)
    /// with `mu` rising or not: the first nonzero coefficient of its cubic in `eps`, each the
    /// signed sum of the terms of that degree.
    pub(crate) fn sign_under(&self, ds: &[i8], mu_rises: bool) -> i8 {
        let value = |v: u8| -> i8 {
            if v == self.y {
                i8::from(mu_rises)
            } else {
                ds.get(usize::from(v)).copied().unwrap_or(0)
            }
        };
        for degree in 0..=3 {
            let mut sum: Option<Dyadic> = None;
            for (m, c) in &self.terms {
                let vars = m.iter().filter(|&&v| v != NONE);
                if vars.clone().count() != degree {
                    continue;
                }
                let factor: i8 = vars.map(|&v| value(v)).product();
                let term = match factor {
                    0 => continue,
                    1 => c.clone(),
                    _ => c.neg(),
                };
                sum = Some(match sum {
                    Some(s) => s.add(&term),
                    None => term,
                });
            }
            if let Some(s) = sum {
                let sign = s.signum();
                if sign != 0 {
                    return sign;
                }
            }
        }
        0
    }
}
