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
//! 1. the cubic of every triple, from the contacts' normal and tangent wrenches `N`, `T` (each
//!    ray is `N + mu s T`, `s = ±1`, or `N`): by multilinearity a sum of the eight triple
//!    products of `N`s and `T`s of its three contacts, formed once per three contacts and
//!    shared by their eight triples of rays; two rays of one contact give `-2 mu (N x T) . w`,
//!    exactly zero at `mu = 0` and in `mu^3`; a cubic that is noise (three rays parallel within
//!    the input's rounding) replaced by the exact one;
//!
//! then, up to eight wrenches (the sign tables'), a binary search on the verdict from the
//! cubics' float signs over the closed-form roots of the same-contact triples, a bisection in
//! log scale after it until few cubics change sign in the bracket, and only those cubics'
//! roots, in order, searched the same way (`by_signs`); beyond eight wrenches, or with a cubic
//! identically zero, every root:
//!
//! 2. its roots in `(MU_MIN, MU_MAX)`, isolated between the roots of its derivative (each piece
//!    monotone, so a sign change at its ends is exactly one root), each bracketed tightly from
//!    the closed form's guess (checked by the signs either side; halving in log scale where a
//!    guess is spoiled) and polished by safeguarded Newton steps to the last bits where needed;
//! 3. the roots in order; between two consecutive ones the verdict is constant. One pass flips
//!    each cubic's sign at its root and counts, per pair of wrenches, its determinants of each
//!    sign (the hull test's condition): the first root after which every pair has both is
//!    `mu*`, confirmed by the cubics' signs either side being the pass's with every unit
//!    determinant beyond [`FAST_MARGIN`]. Anything that is not so (a value near zero, an
//!    identically zero cubic) goes to a binary search over the intervals;
//! 4. the root polished on the exact determinant's cubic in double-double (the float cubic's
//!    root can be tens of units in the last place off where its terms cancel), then confirmed:
//!    no closure at it and closure at the next float, by exact verdicts. Every verdict of the
//!    search and of the confirmation is exact on the input and costs a few cubic evaluations:
//!    the cubics' signs where their unit determinants are beyond [`FAST_MARGIN`], the exact
//!    cubics' signs in double-double with a rigorous bound for the others (formed once per
//!    grasp; where two wrenches' lines of action nearly coincide, the pair's exact cross product
//!    at `mu` dotted with each third wrench instead), the determinants exactly zero on exact
//!    inputs by their closed forms (three rays parallel at every `mu` on parallel sides, a
//!    pair whose lines of action coincide exactly, three forces exactly parallel at `mu`: the
//!    verdict then the signs' with zeros among them), the hull test on the grasp only where
//!    none tells.
//!
//! `Zero` when the grasp has closure between `MU_MIN` and the first root, hence at `MU_MIN`
//! already (two antipodal frictional fingers); `Never` when it has none between the last root and
//! `MU_MAX`, hence nowhere below `MU_MAX` (three frictionless fingers; normals that cannot be
//! balanced). Every finger on one edge is `Never` at once, without the search: each contact
//! force has a positive component along that edge's inward normal, whatever `mu`.

use crate::cubic_lanes::CubicLanes;
use crate::exact::{ContactInput, CubicDd, PairDd, WrenchParts};
use crate::grasp::Grasp;
use crate::hull::{self, Verdict, HULL_TOL};
use crate::model::{MU_MAX, MU_MIN};
use crate::wrench::Wrench;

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

/// Whether `grasp` has closure with every frictional contact's coefficient set to `mu` (no
/// closure for an invalid `mu`): the exact verdict, on a copy of the grasp (no allocation for up
/// to four contacts).
fn closes_at(grasp: &Grasp, mu: f64) -> bool {
    if crate::model::check_mu(mu).is_err() {
        return false;
    }
    let mut moved = grasp.clone();
    moved.set_friction(mu);
    hull::has_closure(&moved, HULL_TOL)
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

    /// The root of `mu (c1 + c2 mu)`, the cubic of a triple holding both cone edges of one
    /// contact (`det(n + mu t, n - mu t, w) = -2 mu det(n, t, w)`, exactly zero at `mu = 0` and
    /// in `mu^3`: two equal columns), in closed form; `None` for a cubic of another form.
    fn linear_root(&self) -> Option<f64> {
        let [c0, c1, c2, c3] = self.0;
        (c0 == 0.0 && c3 == 0.0 && c2 != 0.0).then(|| -c1 / c2)
    }

    /// Brackets of its roots in `(lo, hi)` where it changes sign, each narrowed by halving in
    /// log scale to less than a factor of two (Newton from far off crawls), tagged with `id`.
    fn brackets(&self, lo: f64, hi: f64, id: usize, out: &mut Vec<Bracket>) {
        let c = &self.0;
        if let Some(r) = self.linear_root() {
            // One root, in closed form.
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
        // The derivative's roots split the range into monotone pieces; the cubic's value at
        // each cut, once.
        let mut cuts = [lo, hi, hi, hi];
        let mut count = 1;
        let (a, b, cc) = (3.0 * c[3], 2.0 * c[2], c[1]);
        if a != 0.0 {
            let disc = b * b - 4.0 * a * cc;
            if disc > 0.0 {
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                let (r0, r1) = (q / a, if q != 0.0 { cc / q } else { f64::NAN });
                let (r0, r1) = if r1 < r0 { (r1, r0) } else { (r0, r1) };
                for r in [r0, r1] {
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
        let mut values = [0.0; 4];
        for (v, &x) in values.iter_mut().zip(&cuts[..=count]) {
            *v = self.at(x);
        }
        let mut guesses = None;
        for i in 0..count {
            let (mut x0, mut x1) = (cuts[i], cuts[i + 1]);
            let (f0, f1) = (values[i], values[i + 1]);
            if f0 == 0.0 || f1 == 0.0 || (f0 > 0.0) == (f1 > 0.0) {
                continue;
            }
            let rising = f1 > 0.0;
            if let Some(tight) = guesses
                .get_or_insert_with(|| self.guesses())
                .iter()
                .find(|&&g| g > x0 && g < x1)
                .and_then(|&g| self.tighten(x0, x1, rising, g))
            {
                out.push(Bracket { id, ..tight });
                continue;
            }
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

    /// Its real roots, roughly, as guesses for the brackets (NaN for none): the closed forms of
    /// the depressed cubic (Cardano's with one real root, the trigonometric one with three),
    /// the quadratic's or the line's when the leading terms vanish. Cancellation can spoil them;
    /// [`tighten`](Cubic::tighten) checks every guess before it is used.
    #[inline(never)]
    fn guesses(&self) -> [f64; 3] {
        let [c0, c1, c2, c3] = self.0;
        let mut out = [f64::NAN; 3];
        // A leading coefficient at rounding level (a determinant that is structurally zero, as
        // of three tangents through one point) would blow the monic form up: the roots of
        // interest are then the quadratic's.
        if c3.abs() <= 1e-12 * c0.abs().max(c1.abs()).max(c2.abs()) {
            if c2 == 0.0 {
                out[0] = -c0 / c1;
            } else {
                let disc = c1 * c1 - 4.0 * c2 * c0;
                if disc >= 0.0 {
                    let q = -0.5 * (c1 + c1.signum() * disc.sqrt());
                    out[0] = q / c2;
                    out[1] = c0 / q;
                }
            }
            return out;
        }
        // x = y - a / 3 turns x^3 + a x^2 + b x + c into y^3 + p y + q.
        let (a, b, c) = (c2 / c3, c1 / c3, c0 / c3);
        let shift = a / 3.0;
        let p = b - a * shift;
        let q = (2.0 * shift * shift - b) * shift + c;
        let (half_q, third_p) = (0.5 * q, p / 3.0);
        let disc = half_q * half_q + third_p * third_p * third_p;
        if disc > 0.0 {
            // One real root: u^3 = -q/2 - sign(q) sqrt(disc) (no cancellation), y = u - p/(3u).
            let u = (-half_q - half_q.signum() * disc.sqrt()).cbrt();
            out[0] = if u != 0.0 { u - third_p / u } else { 0.0 } - shift;
        } else if third_p < 0.0 {
            // Three real roots: y = 2 sqrt(-p/3) cos(phi/3 - 2 pi k/3).
            let r = (-third_p).sqrt();
            let phi = (half_q / (third_p * r)).clamp(-1.0, 1.0).acos() / 3.0;
            for (k, root) in out.iter_mut().enumerate() {
                *root =
                    2.0 * r * (phi - 2.0 * std::f64::consts::FRAC_PI_3 * k as f64).cos() - shift;
            }
        } else {
            // p = q = 0: a triple root.
            out[0] = -shift;
        }
        out
    }

    /// A tight bracket of the root in the monotone piece `(x0, x1)`, where the cubic changes
    /// sign (rising when `rising`), from a guess: a few Newton steps that stay inside, then the
    /// signs either side of the result at a relative distance of 1e-12, 1e-8 or 1e-4. `None`
    /// when none of them brackets it (the guess was spoiled).
    fn tighten(&self, x0: f64, x1: f64, rising: bool, guess: f64) -> Option<Bracket> {
        let mut x = guess;
        for _ in 0..3 {
            let (f, d) = (self.at(x), self.slope(x));
            if f == 0.0 {
                return Some(Bracket {
                    lo: x,
                    hi: x,
                    rising,
                    id: 0,
                });
            }
            let next = x - f / d;
            if !(next > x0 && next < x1) {
                break;
            }
            let done = (next - x).abs() <= 4.0 * f64::EPSILON * x;
            x = next;
            if done {
                break;
            }
        }
        for delta in [1e-12, 1e-8, 1e-4] {
            let (lo, hi) = ((x * (1.0 - delta)).max(x0), (x * (1.0 + delta)).min(x1));
            let (flo, fhi) = (self.at(lo), self.at(hi));
            let below = |f: f64| if rising { f < 0.0 } else { f > 0.0 };
            let above = |f: f64| if rising { f > 0.0 } else { f < 0.0 };
            if below(flo) && above(fhi) {
                return Some(Bracket {
                    lo,
                    hi,
                    rising,
                    id: 0,
                });
            }
        }
        None
    }

    /// The root in `bracket` to the last bits: safeguarded Newton, bisection in log scale when
    /// a step leaves the bracket.
    fn polish(&self, bracket: &Bracket) -> f64 {
        let (mut x0, mut x1, rising) = (bracket.lo, bracket.hi, bracket.rising);
        if x0 == x1 {
            return x0;
        }
        // From the secant's zero through the ends (the middle where it is not inside): the
        // root is often near an end, where Newton from the middle took a dozen steps.
        let (f0, f1) = (self.at(x0), self.at(x1));
        let secant = x0 - f0 * (x1 - x0) / (f1 - f0);
        let mut x = if secant > x0 && secant < x1 {
            secant
        } else {
            0.5 * (x0 + x1)
        };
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
            // Converged: the step is at the last bits (onto an end of the bracket included:
            // halving from there would only narrow the bracket onto it), or the bracket is.
            if (step - x).abs() <= 2.0 * f64::EPSILON * x && step >= x0 && step <= x1 {
                return step;
            }
            let next = if step > x0 && step < x1 {
                step
            } else {
                (x0 * x1).sqrt()
            };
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
    with_verdict(polygon, grasp, false).0
}

/// [`critical_mu`] and, where it tells at little cost, the grasp's own verdict (the one
/// [`hull::verdict`] gives) when every frictional contact has one `mu`: closure where `mu` is
/// above `mu*` (the confirmation's exact verdicts and monotony: closure at every float above
/// `c` for `At(c)`, at every `mu` for `Zero`); at or below it none, and `no-closure` rather
/// than `boundary` where every determinant at `mu` is firm (its cubic beyond the band, as in
/// [`closes`]: a move of the contacts or a rise of `mu` small enough keeps every sign, so the
/// verdict, a function of them, stays); `None` where neither tells (a determinant within the
/// band at `mu`, contacts of several `mu`, a demand).
pub(crate) fn critical_mu_and_verdict(
    polygon: &Polygon,
    grasp: &Grasp,
) -> (CriticalMu, Option<Verdict>) {
    with_verdict(polygon, grasp, true)
}

/// [`critical_mu`], and where `wanted` the verdict of [`critical_mu_and_verdict`] (`None`
/// without).
fn with_verdict(polygon: &Polygon, grasp: &Grasp, wanted: bool) -> (CriticalMu, Option<Verdict>) {
    if !grasp.contacts().iter().any(|c| c.model.is_frictional()) {
        // No friction to find: the verdict does not depend on mu.
        let verdict = hull::verdict(grasp, HULL_TOL);
        let found = if verdict == Verdict::Closure {
            CriticalMu::Zero
        } else {
            CriticalMu::Never
        };
        return (found, Some(verdict));
    }
    // The grasp carries its edges; `polygon` is the one it was placed on.
    let _ = polygon;
    // Every finger on one edge: each contact force, `n + lambda t` with `|lambda| <= mu`, has
    // the component `1` along that edge's inward normal `n` whatever `mu`, so no sum of them
    // balances a force along `-n`: no closure at any friction (exactly; the search would find
    // the same after two hull tests on determinants that are all exactly zero or of one sign).
    let contacts = grasp.contacts();
    // (The grasp's own `mu`, where its frictional contacts share one.)
    let mut own = contacts.iter().filter_map(|c| c.model.mu());
    let own = own
        .next()
        .filter(|&mu| wanted && own.all(|other| other == mu));
    if grasp.demand().is_none() && grasp.on_one_edge() {
        // (No move along the edge, no rise of `mu` gives closure either: `no-closure`.)
        return (CriticalMu::Never, own.map(|_| Verdict::NoClosure));
    }
    // Two frictional fingers at one point (the same edge and `s`; one `mu` is set on both):
    // the same wrenches twice, so the same closure at every `mu` with one of them left out.
    // Every determinant holding both is exactly zero, which neither the floats nor the
    // double-double can sign: with them, each of the search's verdicts took the hull test's
    // exact path. The verdict beside `mu*` stays the grasp's own: closure is the same, and
    // `no-closure` with every determinant firm is a facet of distinct wrenches with only the
    // repeats of its own on its plane, which no small move breaks (`input`'s `strict_facet`).
    let repeats = grasp.without_repeats(true);
    let grasp = repeats.as_ref().unwrap_or(grasp);
    let run = |scratch: &mut Scratch| {
        let found = search(scratch, grasp);
        let Scratch {
            rays, lanes, exact, ..
        } = scratch;
        let m = rays.len();
        // (The float signs of the last verdict kept for the next, at a float beside it.)
        let mut last = None;
        let found = consistent(found, &mut |mu| {
            closes_near(grasp, mu, m, lanes, exact, &mut last)
        });
        let verdict = own.and_then(|mu| match found {
            _ if crate::model::check_mu(mu).is_err() => None,
            CriticalMu::Zero => Some(Verdict::Closure),
            CriticalMu::At(c) if mu > c => Some(Verdict::Closure),
            _ => firm_at(grasp, mu, m, lanes, exact).then_some(Verdict::NoClosure),
        });
        (found, verdict)
    };
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut scratch) => run(&mut scratch),
        Err(_) => run(&mut Scratch::default()),
    })
}

/// The root `c` of cubic `id` (of the sorted triples of `m` wrenches) polished on the exact
/// wrenches: the float cubic's coefficients are rounded from the unit wrenches, which can move
/// its root by tens of units in the last place where its terms cancel; the double-double cubic
/// of the input moves it by less than one, so that the exact verdicts that confirm it are two,
/// not a search.
fn polish_exactly(exact: &mut ExactCubics, m: usize, id: usize, c: f64) -> f64 {
    match triple_at(m, id).and_then(|t| exact.cubic(id, t)) {
        Some(cubic) => cubic.polish(c),
        None => c,
    }
}

/// Whether `grasp` has closure with every frictional contact's coefficient set to `mu`,
/// exactly on its input, from the cubics [`solve`] left: the same answer as [`closes_at`]
/// at a fraction of its cost. Each determinant of unit wrenches whose cubic puts it beyond
/// [`FAST_MARGIN`] widened by four times the contact points' drift (the hull test's band,
/// [`hull::decide_firm`]) has the cubic's sign: the float normals, the cubic's coefficients and
/// its evaluation are each within a few `1e-16` of the exact values relative to the wrenches'
/// norms, and the float points within their drift of the exact ones, relative to the frame's
/// scale (which can be far from `1e-16` when the contacts are close together on a large
/// part); the others, the one that vanishes at `mu*` among them, are signed by the exact
/// determinant's cubic in double-double with its rigorous bound ([`ExactCubics`]), or, where
/// two of its wrenches' lines of action nearly coincide (two fingers on opposite parallel
/// sides at the friction that aligns them, which zeroes every determinant holding both: a pair
/// whose determinants are all weak), by that pair's exact cross product at `mu`, one for all
/// of them. With every sign known and none zero, the verdict is a function of the signs (every
/// pair of wrenches with determinants of both signs). Anything else (a sign the double-double cannot tell, a
/// demand, more than [`FIRM_MAX`](crate::signs::FIRM_MAX) wrenches) is [`closes_at`]'s.
/// (`m` wrenches, `lanes` their cubics as [`form`] keeps them.)
fn closes(grasp: &Grasp, mu: f64, m: usize, lanes: &CubicLanes, exact: &mut ExactCubics) -> bool {
    closes_near(grasp, mu, m, lanes, exact, &mut None)
}

/// Whether every determinant at `mu` is beyond the band [`closes_near`] signs by the cubics
/// alone (`false` where it cannot tell).
fn firm_at(grasp: &Grasp, mu: f64, m: usize, lanes: &CubicLanes, exact: &ExactCubics) -> bool {
    use crate::signs::{C3, FIRM_MAX};
    if !(4..=FIRM_MAX).contains(&m) || lanes.len() != C3[m] || !exact.ready {
        return false;
    }
    grasp.demand().is_none() && {
        let (_, weak) = lanes.signs(mu, Some(band(exact.margin, mu)));
        weak | exact.exact_only == 0
    }
}

/// The band beyond which a determinant of unit wrenches at `mu` has its cubic's sign, from
/// the frame's `margin` ([`ExactCubics::margin`]), by a bound on the norms: in the search's frame
/// a wrench's force part is `n + mu t` (or `n`), its moment part `(r x f) / scale` with `|r| <=
/// scale`, so `|w| <= sqrt(2 (1 + mu^2))` (one percent added for rounding); widened by `1e-5`
/// of itself for the floats beside `mu` ([`closes_near`]).
fn band(margin: f64, mu: f64) -> f64 {
    let squared = 2.02 * (1.0 + mu * mu);
    margin * squared * squared.sqrt() * (1.0 + 1e-5)
}

/// The cubics' float signs at one `mu` as [`closes_near`] read them: the `mu`'s bits, the sign
/// bits and the weak ones.
type FirmSigns = (u64, u64, u64);

/// [`closes`], the cubics' float signs taken from `last` where it holds them for a float next
/// to `mu` (the confirmation of a root `c` asks at `c` and at a float beside it), and, computed
/// afresh, left there for the next question. A determinant of unit wrenches beyond the band at `mu` is
/// beyond it, with the same sign, at the floats either side: its derivative in `mu` is within
/// `3 |w|^2 |T|` (each wrench affine in `mu`, its tangent part of norm at most `sqrt(2.02)`),
/// so over one unit in the last place it moves by less than `1e-15 (1 + mu^2) mu`, a millionth
/// of the band (`FAST_MARGIN (2.02 (1 + mu^2))^(3/2)` at least), which is widened by `1e-5` of
/// itself for it. Only the weak determinants are signed again.
fn closes_near(
    grasp: &Grasp,
    mu: f64,
    m: usize,
    lanes: &CubicLanes,
    exact: &mut ExactCubics,
    last: &mut Option<FirmSigns>,
) -> bool {
    use crate::signs::{C3, FIRM_MAX};
    if crate::model::check_mu(mu).is_err()
        || !(4..=FIRM_MAX).contains(&m)
        || lanes.len() != C3[m]
        || !exact.ready
        || grasp.demand().is_some()
    {
        return closes_at(grasp, mu);
    }
    let bits = mu.to_bits();
    // (Only signs computed at their own `mu` are kept: a float beside one beside it is two
    // units away.)
    let (negative, weak) = match *last {
        Some((at, negative, weak)) if at.abs_diff(bits) == 1 => (negative, weak),
        _ => {
            // (A NaN is not firm.)
            let (negative, weak) = lanes.signs(mu, Some(band(exact.margin, mu)));
            let weak = weak | exact.exact_only;
            *last = Some((bits, negative, weak));
            (negative, weak)
        }
    };
    if weak == 0 {
        // Every sign known and none zero: closure iff every pair has both (the table's bit).
        return hull::spans_from_signs(m, negative);
    }
    // The firm signs alone may tell: a pair with both signs among them is no facet, a pair
    // whose determinants are all firm and of one sign is one. (Not asked where every weak
    // determinant's exact cubic is at hand: signing them costs less, measured.)
    let at_hand = u128::from(weak) & !exact.formed() == 0;
    if !at_hand {
        if let Some(verdict) = hull::decide_signs(m, negative, weak) {
            return verdict == Verdict::Closure;
        }
    }
    weak_signed(grasp, m, negative, weak, mu, exact).unwrap_or_else(|| closes_at(grasp, mu))
}

/// The verdict at `mu` from the firm signs `negative` and the `weak` determinants signed
/// exactly ([`ExactCubics::sign_at`]); `None` where one cannot be.
fn weak_signed(
    grasp: &Grasp,
    m: usize,
    negative: u64,
    weak: u64,
    mu: f64,
    exact: &mut ExactCubics,
) -> Option<bool> {
    use crate::signs::{C3, FIRM_MAX};
    // A pair all of whose determinants are weak has wrenches whose lines of action (nearly)
    // coincide at `mu`: the smallness is its cross product's, shared by them all.
    let all = (1u64 << C3[m]) - 1;
    let whole = |p: usize, q: usize| {
        let (same, flip) = crate::signs::PAIR_MASKS[p * FIRM_MAX + q];
        (same | flip) & all & !weak == 0
    };
    let (mut negative, mut zero) = (negative, 0u64);
    let mut rest = weak;
    while rest != 0 {
        let at = rest.trailing_zeros() as usize;
        rest &= rest - 1;
        let (j, k, l) = crate::signs::TRIPLES[at];
        let (j, k, l) = (usize::from(j), usize::from(k), usize::from(l));
        let aligned = if whole(j, k) {
            Some(((j, k), l, false))
        } else if whole(j, l) {
            Some(((j, l), k, true))
        } else if whole(k, l) {
            Some(((k, l), j, false))
        } else {
            None
        };
        let sign = match exact.sign_at(at, (j, k, l), mu, aligned) {
            Some(sign) => sign,
            // Within the double-double's bound: on exact inputs, often exactly zero.
            None => exact.zero_at(&Zeros(grasp), (j, k, l), mu, aligned)?,
        };
        zero |= u64::from(sign == 0) << at;
        negative = negative & !(1 << at) | u64::from(sign < 0) << at;
    }
    if zero != 0 {
        // Exact signs with zeros among them: closure iff every pair with a nonzero one has both.
        return hull::decide_exact_signs(m, negative, zero, 0, true).map(|v| v.is_closure());
    }
    Some(hull::spans_from_signs(m, negative))
}

/// The exact determinants of one grasp's wrenches as cubics in `mu` ([`CubicDd`]), each formed
/// when a verdict first needs it and kept for the grasp's other verdicts (a determinant near
/// zero at one `mu` is near zero at the others the search asks about).
#[derive(Default)]
struct ExactCubics {
    /// The wrenches' exact parts (each contact's formed when a cubic or a pair first needs it).
    parts: WrenchParts,
    /// Per pair of wrenches `j < k` (at `j m + k`, bit `j m + k` of `pairs_formed` once
    /// formed), its part of the cubics, formed when first needed: the determinants that vanish
    /// together at `mu*` share pairs (the two cone edges of one contact; two opposite cone
    /// edges on one line).
    pairs: Vec<PairDd>,
    pairs_formed: u128,
    /// The number of wrenches.
    m: usize,
    /// Per sorted triple, its cubic once asked for (bit `at` of `cubics_asked`; of
    /// `cubics_failed` when it cannot be formed).
    cubics: Vec<CubicDd>,
    cubics_asked: u128,
    cubics_failed: u128,
    /// Whether the grasp's contacts fit (at most five).
    ready: bool,
    /// The band beyond which a unit determinant from its float cubic has its sign:
    /// [`FAST_MARGIN`] and four times the contact points' drift over the frame's scale.
    margin: f64,
    /// The triples (bit per number) whose float cubic is the exact one's in place of one that
    /// was noise ([`form`]): their signs always from the exact cubic.
    exact_only: u64,
    /// The signs from the last cross product of a pair at one `mu` ([`ExactCubics::sign_at`],
    /// [`WrenchParts::signs_with`]'s masks), with the pair's number (`j m + k`) and the `mu`'s
    /// bits.
    crossed: Option<((usize, u64), (u32, u32))>,
    /// The last answer of [`Zeros::rays_parallel`] ([`ExactCubics::zero_at`]), with the pair's
    /// number and the `mu`'s bits.
    parallel: Option<((usize, u64), bool)>,
}

impl ExactCubics {
    /// Ready for `grasp`'s `m` wrenches and their `triples` sorted triples, none formed, its
    /// wrenches' moments taken over `scale`.
    fn reset(&mut self, grasp: &Grasp, m: usize, triples: usize, scale: f64) {
        let contacts = grasp.contacts();
        self.margin = FAST_MARGIN + 4.0 * grasp.contact_drift() / scale;
        self.ready =
            self.margin.is_finite() && self.parts.set(contacts.iter().map(ContactInput::of));
        self.m = m;
        // (Ten wrenches at most: 100 pairs and 120 triples fit the masks.)
        self.ready &= m * m <= 128 && triples <= 128;
        if self.pairs.len() < m * m {
            self.pairs.resize(m * m, PairDd::default());
        }
        if self.cubics.len() < triples {
            self.cubics.resize(triples, CubicDd::default());
        }
        self.pairs_formed = 0;
        self.cubics_asked = 0;
        self.cubics_failed = 0;
        self.exact_only = 0;
        self.crossed = None;
        self.parallel = None;
    }

    /// The exact cubic of triple number `at`, `(j, k, l)`.
    fn cubic(&mut self, at: usize, (j, k, l): (usize, usize, usize)) -> Option<&CubicDd> {
        if !self.ready || at >= self.cubics.len() {
            return None;
        }
        let bit = 1u128 << at;
        if self.cubics_asked & bit == 0 {
            // (Failed until formed: a slot of an earlier grasp is never read.)
            self.cubics_asked |= bit;
            self.cubics_failed |= bit;
            if let Some(cubic) = self.ready_parts().and_then(|p| p.cubic([j, k, l])) {
                self.cubics[at] = cubic;
                self.cubics_failed &= !bit;
            }
        }
        (self.cubics_failed & bit == 0).then(|| &self.cubics[at])
    }

    /// The wrenches' exact parts, when the grasp's contacts fit.
    fn ready_parts(&mut self) -> Option<&mut WrenchParts> {
        self.ready.then_some(&mut self.parts)
    }

    /// The triples (bit per number) whose exact cubic is formed.
    fn formed(&self) -> u128 {
        self.cubics_asked & !self.cubics_failed
    }

    /// The exact parts of the pair `(j, k)`'s cross product, formed when first asked for (and
    /// the wrenches' parts with them).
    fn pair(&mut self, j: usize, k: usize) -> Option<&PairDd> {
        if j.max(k) >= self.m {
            return None;
        }
        self.ready_parts()?;
        let at = j * self.m + k;
        if self.pairs_formed >> at & 1 == 0 {
            self.pairs[at] = self.parts.pair(j, k)?;
            self.pairs_formed |= 1 << at;
        }
        Some(&self.pairs[at])
    }

    /// The exact sign of the determinant of triple number `at`, `(j, k, l)`, at `mu`, when the
    /// double-double decides it. Where the pair `(p, q)` of the triple (with `r` the third, `flip`
    /// when `det(p, q, r)` is the triple's negated) has wrenches whose lines of action nearly
    /// coincide at `mu`, from the pair's exact cross product at `mu` (one for every third
    /// wrench: [`WrenchParts::signs_with`]); else, or where that does not decide, from the
    /// triple's exact cubic.
    fn sign_at(
        &mut self,
        at: usize,
        triple: (usize, usize, usize),
        mu: f64,
        aligned: Option<((usize, usize), usize, bool)>,
    ) -> Option<i8> {
        if let Some(((p, q), r, flip)) = aligned {
            let key = (p * self.m + q, mu.to_bits());
            let (negative, decided) = match self.crossed {
                Some((k, masks)) if k == key => masks,
                _ => {
                    let cross = self.pair(p, q)?.at(mu);
                    let masks = self.parts.signs_with(&cross, mu);
                    self.crossed = Some((key, masks));
                    masks
                }
            };
            if decided >> r & 1 == 1 {
                let sign = if negative >> r & 1 == 1 { -1 } else { 1 };
                return Some(if flip { -sign } else { sign });
            }
        }
        self.cubic(at, triple)?.sign_at(mu)
    }

    /// The exact sign of the determinant of rays `(j, k, l)` at `mu` that [`Self::sign_at`]
    /// could not tell, where a closed form of `zeros` gives it: three rays at one point (zero at
    /// every `mu`) or parallel at every `mu` ([`Zeros::structural_sign`]), an aligned pair (as
    /// `sign_at`'s) whose lines of action coincide exactly at `mu` (zero; asked once per pair
    /// and `mu`), three forces exactly parallel at `mu` (zero). `None` where none does.
    #[cold]
    #[inline(never)]
    fn zero_at(
        &mut self,
        zeros: &Zeros,
        (j, k, l): (usize, usize, usize),
        mu: f64,
        aligned: Option<((usize, usize), usize, bool)>,
    ) -> Option<i8> {
        if let Some(sign) = zeros.structural_sign((j, k, l)) {
            return Some(sign);
        }
        if let Some(((p, q), _, _)) = aligned {
            let key = (p * self.m + q, mu.to_bits());
            let parallel = match self.parallel {
                Some((k, parallel)) if k == key => parallel,
                _ => {
                    let parallel = zeros.rays_parallel(p, q, mu) == Some(true);
                    self.parallel = Some((key, parallel));
                    parallel
                }
            };
            if parallel {
                return Some(0);
            }
        }
        zeros.forces_parallel((j, k, l), mu)?.then_some(0)
    }
}

/// The closed forms of determinants that are exactly zero on exact inputs (sides exactly
/// parallel or at right angles, points and `mu` of few bits), read from the grasp's contacts
/// only where the double-double cannot sign one; every frictional `mu` is the one asked
/// (critical friction sets one on all). Wrench `w` is numbered as [`form`] numbers them.
struct Zeros<'a>(&'a Grasp);

impl Zeros<'_> {
    /// Wrench `w`'s contact and side (0 for `n + mu t`, 1 for `n - mu t`; 0 for a frictionless
    /// `n`).
    fn ray(&self, w: usize) -> Option<(&crate::grasp::PlacedContact, usize)> {
        let (i, side) = self.0.wrench_owners().nth(w)?;
        Some((&self.0.contacts()[i], side))
    }

    /// The exact sign of the determinant of rays `(j, k, l)` where it is known from the contacts
    /// alone, at every `mu`: zero for three rays of contacts at one point (one edge, one `s`,
    /// bit for bit: a frictionless finger at a frictional one's point; three forces through it,
    /// so three wrenches in the plane of the wrenches through it); for three rays parallel at
    /// every `mu`, [`crate::parallel::triple_sign`]'s closed forms (zero, or the order of two on
    /// one edge times the edges' exact cross product); `None` for any other three.
    fn structural_sign(&self, (j, k, l): (usize, usize, usize)) -> Option<i8> {
        let (a, b, c) = (self.ray(j)?, self.ray(k)?, self.ray(l)?);
        if a.0.at_point_of(b.0) && a.0.at_point_of(c.0) {
            return Some(0);
        }
        let parallel = |(c, side): (&crate::grasp::PlacedContact, usize)| crate::parallel::Ray {
            edge: c.edge,
            s: c.s,
            mu: u64::from(c.model.is_frictional()),
            plus: side == 0,
        };
        let cross = |e, f| crate::parallel::contacts_cross_sign(self.0.contacts(), e, f);
        crate::parallel::triple_sign(&parallel(a), &parallel(b), &parallel(c), &cross)
    }

    /// Whether rays `p` and `q` at `mu` are exactly parallel wrenches
    /// ([`crate::exact::rays_parallel_exactly`]).
    fn rays_parallel(&self, p: usize, q: usize, mu: f64) -> Option<bool> {
        let ((a, side_a), (b, side_b)) = (self.input(p, mu)?, self.input(q, mu)?);
        crate::exact::rays_parallel_exactly((&a, side_a), (&b, side_b), mu)
    }

    /// Whether the forces of rays `(j, k, l)` at `mu` are exactly parallel
    /// ([`crate::exact::forces_parallel_exactly`]).
    fn forces_parallel(&self, (j, k, l): (usize, usize, usize), mu: f64) -> Option<bool> {
        let (a, b, c) = (self.input(j, mu)?, self.input(k, mu)?, self.input(l, mu)?);
        crate::exact::forces_parallel_exactly([(&a.0, a.1), (&b.0, b.1), (&c.0, c.1)], mu)
    }

    /// Ray `w`'s contact as the exact arithmetic reads it (its `mu`, if frictional, set to
    /// `mu`), and its side.
    fn input(&self, w: usize, mu: f64) -> Option<(ContactInput, usize)> {
        let (c, side) = self.ray(w)?;
        let mut input = ContactInput::of(c);
        input.mu = input.mu.map(|_| mu);
        Some((input, side))
    }
}

/// The next float above a positive finite `x`.
fn next_above(x: f64) -> f64 {
    f64::from_bits(x.to_bits() + 1)
}

/// `found` made exactly consistent with the exact verdict `closes(mu)` (monotone in `mu`) on every
/// float `mu` from [`MU_MIN`] to [`MU_MAX`]: `Zero` iff closure at `MU_MIN`, `Never` iff none at
/// `MU_MAX`, else `At(c)` with no closure at `c` and closure at the next float above it, so that
/// closure holds iff `mu > c`. The roots of the cubics are computed in floating point; this
/// confirms them with two exact verdicts, and where a root is off by some units in the last place
/// (or a cluster of roots was decided on rounded values) finds the float by [`gallop`] from it
/// and [`bisect`] after; where that leaves the range, by bisection over all of it (at most 64
/// exact verdicts).
fn consistent(found: CriticalMu, closes: &mut impl FnMut(f64) -> bool) -> CriticalMu {
    match found {
        CriticalMu::Zero if closes(MU_MIN) => return CriticalMu::Zero,
        CriticalMu::Never if !closes(MU_MAX) => return CriticalMu::Never,
        CriticalMu::At(c) if (MU_MIN..MU_MAX).contains(&c) => {
            if let Some((lo, hi)) = gallop(c, closes) {
                return bisect(lo, hi, closes);
            }
        }
        _ => {}
    }
    if !closes(MU_MAX) {
        return CriticalMu::Never;
    }
    if closes(MU_MIN) {
        return CriticalMu::Zero;
    }
    bisect(MU_MIN, MU_MAX, closes)
}

/// Floats `lo < hi` with no closure at `lo` and closure at `hi`, found from `c` outward (down
/// where `c` has closure, up where it has none) in steps that double from one unit in the last
/// place: two verdicts for a root that is the float, about `2 log2 d` with the bisection after
/// for one `d` units away. `None` when the steps leave `[MU_MIN, MU_MAX]`.
fn gallop(c: f64, closes: &mut impl FnMut(f64) -> bool) -> Option<(f64, f64)> {
    let closed = closes(c);
    let (mut edge, mut step) = (c, 1u64);
    loop {
        let bits = if closed {
            edge.to_bits().checked_sub(step)?
        } else {
            edge.to_bits().checked_add(step)?
        };
        let probe = f64::from_bits(bits);
        if !(MU_MIN..=MU_MAX).contains(&probe) {
            return None;
        }
        if closes(probe) != closed {
            return Some(if closed { (probe, edge) } else { (edge, probe) });
        }
        edge = probe;
        step = step.saturating_mul(2);
    }
}

/// `At(c)` for the float `c` in `[lo, hi)` with no closure at `c` and closure at the next float,
/// given none at `lo` and closure at `hi`: bisection over the floats' bit patterns (ordered as
/// the positive floats are).
fn bisect(mut lo: f64, mut hi: f64, closes: &mut impl FnMut(f64) -> bool) -> CriticalMu {
    while next_above(lo) < hi {
        let mid = f64::from_bits(lo.to_bits() + (hi.to_bits() - lo.to_bits()) / 2);
        if closes(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    CriticalMu::At(lo)
}

/// One call's buffers, kept per thread so that a batch allocates them once.
#[derive(Default)]
struct Scratch {
    /// Per wrench, its contact and the sign of its tangent part (`b_j = s T_c`, `s` 1, -1 or
    /// 0); per contact, its normal `N`, tangent `T` (as wrenches) and `N x T`.
    rays: Vec<(usize, f64)>,
    contacts: Vec<[Wrench; 3]>,
    /// The cubic of every sorted triple `j < k < l`, in that order, and up to the sign tables'
    /// eight wrenches the same by coefficient for their signs in lanes (none beyond).
    cubics: Vec<Cubic>,
    lanes: CubicLanes,
    /// The roots of the same-contact triples' cubics (`-2 mu (c1 + c2 mu)`) in closed form, as
    /// [`form`] forms them: where [`by_signs`] splits the range first.
    splits: Vec<f64>,
    /// Every root's bracket, sorted by its low end, and their clusters.
    brackets: Vec<Bracket>,
    clusters: Vec<Cluster>,
    /// The sign sweep's state.
    sweep: SweepState,
    /// One cluster's roots, polished, with their cubics.
    roots: Vec<(f64, usize)>,
    /// The cubic whose root [`solve`] found `mu*` at, when it found one.
    root_of: Option<usize>,
    /// The other roots of `root_of`'s group of coinciding roots ([`by_signs`]), with their
    /// cubics, and the float signs just below the group: where the exact polish of each says
    /// which root the verdict flips at ([`search`]).
    group: Vec<(f64, usize)>,
    below: u64,
    /// The exact determinants as cubics in `mu`, as the verdicts need them.
    exact: ExactCubics,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

/// Brackets that overlap, `brackets[from..to]`, spanning `[lo, hi]`: between two clusters no
/// cubic changes sign.
#[derive(Debug, Clone, Copy)]
struct Cluster {
    lo: f64,
    hi: f64,
    from: usize,
    to: usize,
}

/// Calls `f(at, j, k, l)` for every sorted triple `j < k < l` of `0..m`, `at` counting them in
/// the order of the hull test's sign bits (by `l`, then `k`, then `j`: triple `C(l, 3) +
/// C(k, 2) + j`, the same for every `m`, so that a cubic's number is its sign's bit).
fn each_triple(m: usize, mut f: impl FnMut(usize, usize, usize, usize)) {
    let mut at = 0;
    for l in 2..m {
        for k in 1..l {
            for j in 0..k {
                f(at, j, k, l);
                at += 1;
            }
        }
    }
}

/// The wrenches' parts `a + mu b` of a grasp with a frictional contact and the cubic of every
/// sorted triple, into `scratch`.
#[inline(always)]
fn form(scratch: &mut Scratch, grasp: &Grasp) {
    let Scratch {
        rays,
        contacts,
        cubics,
        lanes,
        splits,
        exact,
        root_of,
        ..
    } = scratch;
    *root_of = None;
    // The wrenches, in the grasp's fast frame (moments about the contacts' box's middle over a
    // power of two beyond every contact's distance from it: no square root, and the scale's
    // reciprocal exact): a frictional contact's two are N + mu T and N - mu T (its normal and
    // tangent as wrenches), a frictionless one's N. (Any frame gives the same answer: every
    // verdict the search ends on is exact.)
    let (origin, scale) = grasp.fast_frame();
    let per_scale = 1.0 / scale;
    rays.clear();
    contacts.clear();
    for (at, c) in grasp.contacts().iter().enumerate() {
        let r = c.point - origin;
        let n = Wrench::new(c.normal.x, c.normal.y, cross(&r, &c.normal) * per_scale);
        let t = Wrench::new(c.tangent.x, c.tangent.y, cross(&r, &c.tangent) * per_scale);
        contacts.push([n, t, n.cross(&t)]);
        if c.model.is_frictional() {
            rays.extend([(at, 1.0), (at, -1.0)]);
        } else {
            rays.push((at, 0.0));
        }
    }
    let (rays, contacts) = (&rays[..], &contacts[..]);
    // Each wrench is N_c + mu s T_c (contact c, s = 1 or -1, 0 for a frictionless one), so by
    // multilinearity the determinant of three from different contacts is the sum over the
    // eight choices of N or T for each of D(x, y, z) = x_j . (y_k x z_l) times the signs and
    // powers of mu of the T's chosen: the eight D formed once per three contacts (the cross
    // products once per two), shared by the eight triples of their rays. Two rays of one
    // contact: det(N + mu T, N - mu T, w) = -2 mu (N x T) . w, exactly zero at mu = 0 and in
    // mu^3 (likewise with the pair last).
    cubics.clear();
    splits.clear();
    if let ([a, b, c], true) = (contacts, rays.len() == 6) {
        three_frictional([a, b, c], cubics, splits);
    } else {
        any_rays(rays, contacts, cubics, splits);
    }
    exact.reset(grasp, rays.len(), cubics.len(), scale);
    // A cubic whose coefficients are all within rounding of zero (three rays whose forces are
    // parallel up to the input's rounding: two fingers on one side and one on the opposite side
    // of a polygon whose sides are antiparallel only within rounding) has float signs and roots
    // that are noise: the exact one takes its place (its coefficients' leading parts, the exact
    // cubic times a positive factor, so the same signs and roots), and its signs are always
    // taken from the exact cubic.
    // (Up to the sign tables' eight wrenches: beyond them the search over every root and the
    // hull test decide, on the float cubics.)
    let noise = 100.0 * exact.margin;
    let tabled = rays.len() <= crate::signs::FIRM_MAX;
    for (at, cubic) in cubics.iter_mut().enumerate().filter(|_| tabled) {
        if cubic.0.iter().all(|c| c.abs() <= noise) {
            let triple = triple_at(rays.len(), at);
            if let Some(e) = triple.and_then(|t| exact.cubic(at, t)) {
                *cubic = Cubic(e.leading());
                exact.exact_only |= 1 << at;
            }
        }
    }
    lanes.set(if tabled { &cubics[..] } else { &[] }, |c| c.0);
}

/// The cubic of every sorted triple of `rays` (see [`form`]), in [`each_triple`]'s order.
fn any_rays(
    rays: &[(usize, f64)],
    contacts: &[[Wrench; 3]],
    cubics: &mut Vec<Cubic>,
    splits: &mut Vec<f64>,
) {
    let (mut pair, mut three) = ((usize::MAX, usize::MAX), (usize::MAX, 0, 0));
    let mut y = [[Wrench::zeros(); 2]; 2];
    let mut d = [[[0.0; 2]; 2]; 2];
    each_triple(rays.len(), |_, j, k, l| {
        let ((cj, sj), (ck, sk), (cl, sl)) = (rays[j], rays[k], rays[l]);
        let cubic = if cj == ck {
            let (nt, w) = (&contacts[cj][2], &contacts[cl]);
            let c = [0.0, -2.0 * nt.dot(&w[0]), -2.0 * sl * nt.dot(&w[1]), 0.0];
            splits.push(-c[1] / c[2]);
            c
        } else if ck == cl {
            let (w, nt) = (&contacts[cj], &contacts[ck][2]);
            let c = [0.0, -2.0 * w[0].dot(nt), -2.0 * sj * w[1].dot(nt), 0.0];
            splits.push(-c[1] / c[2]);
            c
        } else {
            if pair != (ck, cl) {
                pair = (ck, cl);
                let (p, q) = (&contacts[ck], &contacts[cl]);
                y = [
                    [p[0].cross(&q[0]), p[0].cross(&q[1])],
                    [p[1].cross(&q[0]), p[1].cross(&q[1])],
                ];
                three = (usize::MAX, 0, 0);
            }
            if three != (cj, ck, cl) {
                three = (cj, ck, cl);
                let x = &contacts[cj];
                for (i, plane) in d.iter_mut().enumerate() {
                    for (u, row) in plane.iter_mut().enumerate() {
                        for (v, value) in row.iter_mut().enumerate() {
                            *value = x[i].dot(&y[u][v]);
                        }
                    }
                }
            }
            [
                d[0][0][0],
                sl * d[0][0][1] + sk * d[0][1][0] + sj * d[1][0][0],
                sk * sl * d[0][1][1] + sj * sl * d[1][0][1] + sj * sk * d[1][1][0],
                sj * sk * sl * d[1][1][1],
            ]
        };
        cubics.push(Cubic(cubic));
    });
}

/// The twenty cubics of three frictional contacts' six rays (`2c` is `N_c + mu T_c`, `2c + 1`
/// is `N_c - mu T_c`), as [`any_rays`] forms them, to the bit (the same products, summed in the
/// same order; the signs `+-1` exact), written out in [`each_triple`]'s order: the twelve with
/// two rays of one contact `c` and one `(e, s)` of another are `-2 mu (N_c x T_c) . (N_e + mu s
/// T_e)`, the eight with one ray of each sum the eight `D` of the three contacts.
#[inline(always)]
fn three_frictional(contacts: [&[Wrench; 3]; 3], cubics: &mut Vec<Cubic>, splits: &mut Vec<f64>) {
    let [x, p, q] = contacts;
    let y = [
        [p[0].cross(&q[0]), p[0].cross(&q[1])],
        [p[1].cross(&q[0]), p[1].cross(&q[1])],
    ];
    let d = |i: usize, u: usize, v: usize| x[i].dot(&y[u][v]);
    let (d000, d001, d010, d100) = (d(0, 0, 0), d(0, 0, 1), d(0, 1, 0), d(1, 0, 0));
    let (d011, d101, d110, d111) = (d(0, 1, 1), d(1, 0, 1), d(1, 1, 0), d(1, 1, 1));
    let one = |sj: f64, sk: f64, sl: f64| {
        Cubic([
            d000,
            sl * d001 + sk * d010 + sj * d100,
            sk * sl * d011 + sj * sl * d101 + sj * sk * d110,
            sj * sk * sl * d111,
        ])
    };
    // Per ordered pair of contacts `(c, e)`, `(N_c x T_c) . N_e` and `(N_c x T_c) . T_e`.
    let mut dots = [[(0.0, 0.0); 3]; 3];
    for (c, e) in [(0, 1), (1, 0), (0, 2), (1, 2), (2, 0), (2, 1)] {
        let (nt, w) = (&contacts[c][2], contacts[e]);
        dots[c][e] = (nt.dot(&w[0]), nt.dot(&w[1]));
        // The two rays `(e, +-1)` with the pair of contact `c`: roots `-+ n / t`, of which one
        // is positive: its magnitude, once per pair of contacts.
        let (n, t) = dots[c][e];
        splits.push((n / t).abs());
    }
    let two = |c: usize, e: usize, s: f64| {
        let (n, t) = dots[c][e];
        Cubic([0.0, -2.0 * n, -2.0 * s * t, 0.0])
    };
    cubics.extend([
        two(0, 1, 1.0),
        two(0, 1, -1.0),
        two(1, 0, 1.0),
        two(1, 0, -1.0),
        two(0, 2, 1.0),
        one(1.0, 1.0, 1.0),
        one(-1.0, 1.0, 1.0),
        one(1.0, -1.0, 1.0),
        one(-1.0, -1.0, 1.0),
        two(1, 2, 1.0),
        two(0, 2, -1.0),
        one(1.0, 1.0, -1.0),
        one(-1.0, 1.0, -1.0),
        one(1.0, -1.0, -1.0),
        one(-1.0, -1.0, -1.0),
        two(1, 2, -1.0),
        two(2, 0, 1.0),
        two(2, 0, -1.0),
        two(2, 1, 1.0),
        two(2, 1, -1.0),
    ]);
}

/// The sorted triple `(j, k, l)` of `m` wrenches numbered `at` (in [`each_triple`]'s order).
fn triple_at(m: usize, at: usize) -> Option<(usize, usize, usize)> {
    use crate::signs::{C3, TRIPLES};
    if at < C3[m.min(crate::signs::FIRM_MAX)] {
        let (j, k, l) = TRIPLES[at];
        return Some((usize::from(j), usize::from(k), usize::from(l)));
    }
    let mut triple = None;
    each_triple(m, |i, j, k, l| {
        if i == at {
            triple = Some((j, k, l));
        }
    });
    triple
}

/// The search for `mu*`: the cubics formed ([`form`]), then [`by_signs`] where it applies, else
/// [`solve`], the root found polished on the exact cubic ([`polish_exactly`]). Not yet
/// confirmed ([`consistent`] does).
fn search(scratch: &mut Scratch, grasp: &Grasp) -> CriticalMu {
    scratch.group.clear();
    let found = in_lanes(scratch, grasp).unwrap_or_else(|| solve(scratch, grasp));
    let (CriticalMu::At(c), Some(id)) = (found, scratch.root_of) else {
        return found;
    };
    let Scratch {
        rays,
        exact,
        group,
        below,
        ..
    } = scratch;
    let m = rays.len();
    let polished = polish_exactly(exact, m, id, c);
    if group.is_empty() {
        return CriticalMu::At(polished);
    }
    // A group of roots within a few units in the last place (the determinants holding two rays
    // that come onto one line, on sides antiparallel within rounding): each polished on its
    // exact cubic, in order, each flipping its cubic's sign from the signs below the group;
    // the first after which the signs span is where the verdict flips (a start for the
    // confirmation, which decides).
    for (root, other) in group.iter_mut() {
        *root = polish_exactly(exact, m, *other, *root);
    }
    group.push((polished, id));
    group.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
    let mut negative = *below;
    for &(root, other) in group.iter() {
        negative ^= 1 << other;
        if hull::spans_from_signs(m, negative) {
            return CriticalMu::At(root);
        }
    }
    CriticalMu::At(polished)
}

/// [`form`] and [`by_signs`], compiled for the processor's AVX2 where it has it (the lanes'
/// evaluations inlined, not a call each).
fn in_lanes(scratch: &mut Scratch, grasp: &Grasp) -> Option<CriticalMu> {
    #[cfg(target_arch = "x86_64")]
    if let Some(simd) = scratch.lanes.avx2() {
        return simd.vectorize(BySigns(scratch, grasp));
    }
    form(scratch, grasp);
    by_signs(scratch)
}

/// [`form`] and [`by_signs`] as one AVX2 function's work.
#[cfg(target_arch = "x86_64")]
struct BySigns<'a>(&'a mut Scratch, &'a Grasp);

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for BySigns<'_> {
    type Output = Option<CriticalMu>;

    #[inline(always)]
    fn call(self) -> Option<CriticalMu> {
        form(self.0, self.1);
        by_signs(self.0)
    }
}

/// `mu*` from the verdicts of the cubics' float signs over `[MU_MIN, MU_MAX]`: first a binary
/// search over the closed-form roots of the determinants holding two rays of one contact (most
/// grasps' `mu*` is one of them), then bisection in log scale until one cubic alone changes
/// sign between the ends of the bracket (no closure at its low end, closure at its high end)
/// or the bracket is narrow, then the roots in it of the cubics that change sign there, in
/// order, and a binary search over them: each verdict twenty cubic evaluations and a table's
/// bit for three frictional contacts, six or seven of them, no root of any other cubic
/// computed. `Zero` and `Never` from the verdicts at the ends (the high one's asked only where
/// the bracket reaches it). `None` for fewer than four or
/// more than [`FIRM_MAX`](crate::signs::FIRM_MAX) wrenches, or a cubic identically zero (the
/// search over every root, [`solve`], decides those). What it finds is a float verdict's;
/// [`consistent`] makes it the exact one's.
#[inline(always)]
fn by_signs(scratch: &mut Scratch) -> Option<CriticalMu> {
    use crate::signs::FIRM_MAX;
    let Scratch {
        rays,
        cubics,
        lanes,
        splits,
        roots,
        root_of,
        group,
        below,
        ..
    } = scratch;
    let m = rays.len();
    if !(4..=FIRM_MAX).contains(&m)
        || lanes.len() != cubics.len()
        || cubics.iter().any(|c| c.0 == [0.0; 4])
    {
        return None;
    }
    let cubics = &cubics[..];
    let signs = |mu: f64| {
        let (negative, _) = lanes.signs(mu, None);
        (hull::spans_from_signs(m, negative), negative)
    };
    // (Closure at the low end first: where determinants vanish identically, as for three
    // parallel forces, the float verdicts between can be noise, and `Zero` is the answer.)
    let (closed, low) = signs(MU_MIN);
    if closed {
        return Some(CriticalMu::Zero);
    }
    let (mut lo, mut hi) = (MU_MIN, MU_MAX);
    // The determinants holding two rays of one contact, `-2 mu (c1 + c2 mu)`, vanish at `-c1 /
    // c2` (the third ray's line through the contact: where most grasps' `mu*` lies): those in
    // the range, sorted (by insertion: a handful), split it, and the verdicts between
    // consecutive ones, in a binary search, leave a bracket holding one of them (two or three
    // verdicts where halving took eight). (At most 24: four frictional contacts, each pair of
    // rays with six others.)
    let mut kept = [0.0; 24];
    let mut count = 0;
    for &r in splits.iter() {
        if r > MU_MIN && r < MU_MAX && count < kept.len() {
            let mut at = count;
            while at > 0 && kept[at - 1] > r {
                kept[at] = kept[at - 1];
                at -= 1;
            }
            kept[at] = r;
            count += 1;
        }
    }
    let splits = &kept[..count];
    // Probe `i` between splits `i` and `i + 1`; the bracket's ends are probes, or the range's,
    // the high one's verdict asked only then (`Never` without closure there: the search's,
    // which the confirmation makes the exact verdict's).
    let (mut first, mut last) = (0, count.saturating_sub(1));
    let (mut low, mut high) = (low, None);
    while first < last {
        let mid = (first + last) / 2;
        let at = (splits[mid] * splits[mid + 1]).sqrt();
        if !(at > splits[mid] && at < splits[mid + 1] && at > lo && at < hi) {
            break;
        }
        let (closed, signs_at) = signs(at);
        if closed {
            (hi, high, last) = (at, Some(signs_at), mid);
        } else {
            (lo, low, first) = (at, signs_at, mid + 1);
        }
    }
    let mut high = match high {
        Some(high) => high,
        None => match signs(MU_MAX) {
            (false, _) => return Some(CriticalMu::Never),
            (true, high) => high,
        },
    };
    // Halving the bracket in log scale while several cubics change sign in it, down to ten
    // percent (eight halvings from the whole range; narrower costs more halvings than it
    // saves roots, measured).
    while (low ^ high).count_ones() > 1 && hi > lo * 1.1 {
        let mid = (lo * hi).sqrt();
        if !(mid > lo && mid < hi) {
            break;
        }
        let (closed, at) = signs(mid);
        if closed {
            (hi, high) = (mid, at);
        } else {
            (lo, low) = (mid, at);
        }
    }
    // The roots in the bracket of the cubics that change sign there, in order; the verdict is
    // constant between two of them, so the first interval with closure starts at `mu*` (the
    // one after the last root has closure, the one before the first none).
    let mut flipped = low ^ high;
    roots.clear();
    while flipped != 0 {
        let id = flipped.trailing_zeros() as usize;
        flipped &= flipped - 1;
        // (Rising when negative at the low end: the signs the masks saw, a zero at an end
        // counting as positive.)
        let bracket = Bracket {
            lo,
            hi,
            rising: low >> id & 1 == 1,
            id,
        };
        // (A pair of one contact's rays and a third: its root in closed form.)
        let root = cubics[id]
            .linear_root()
            .unwrap_or_else(|| cubics[id].polish(&bracket));
        roots.push((root.clamp(lo, hi), id));
    }
    if roots.is_empty() {
        return None;
    }
    let roots = &mut roots[..];
    roots.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
    // Roots that coincide (several determinants vanishing at one `mu`, as where two fingers'
    // cones meet a third's edge at once, or every determinant holding two rays on one line) to
    // a few units in the last place count once: the verdict between them is noise. Each such
    // group stands for its last root in the binary search; the chosen group's other roots are
    // kept, with the float signs just below it, for [`search`] to find which of them the exact
    // verdict flips at (on sides antiparallel within rounding it was the last only about half
    // the time, and the confirmation galloped from there).
    let mut groups = [(0u8, 0u8); 64];
    let (mut count, mut start) = (0, f64::NAN);
    for (i, r) in roots.iter().enumerate() {
        if count > 0 && r.0 <= start * (1.0 + 8.0 * f64::EPSILON) {
            groups[count - 1].1 = i as u8;
        } else {
            start = r.0;
            groups[count] = (i as u8, i as u8);
            count += 1;
        }
    }
    let last_of = |g: usize| roots[usize::from(groups[g].1)];
    let (mut first, mut last) = (0, count - 1);
    while first < last {
        let mid = (first + last) / 2;
        if signs((last_of(mid).0 * last_of(mid + 1).0).sqrt()).0 {
            last = mid;
        } else {
            first = mid + 1;
        }
    }
    let (root, id) = last_of(first);
    *root_of = Some(id);
    let (from, to) = (usize::from(groups[first].0), usize::from(groups[first].1));
    if from < to {
        group.extend_from_slice(&roots[from..to]);
        let at = if first == 0 {
            lo
        } else {
            (last_of(first - 1).0 * roots[from].0).sqrt()
        };
        *below = signs(at).1;
    }
    Some(CriticalMu::At(root))
}

/// `mu*` from every cubic's roots in order (the module's steps 2 and 3), on the formed cubics.
fn solve(scratch: &mut Scratch, grasp: &Grasp) -> CriticalMu {
    let Scratch {
        rays,
        cubics,
        brackets,
        clusters,
        sweep: state,
        roots,
        lanes,
        exact,
        root_of,
        ..
    } = scratch;
    *root_of = None;
    let m = rays.len();
    let cubics = &cubics[..];
    // Every root's bracket, then clusters of overlapping brackets: between two clusters (in a
    // gap) no cubic changes sign, so the verdict is constant there and known from one test.
    brackets.clear();
    for (id, c) in cubics.iter().enumerate() {
        c.brackets(MU_MIN, MU_MAX, id, brackets);
    }
    brackets.sort_by(|x, y| x.lo.total_cmp(&y.lo));
    let brackets = &brackets[..];
    clusters.clear();
    for (i, b) in brackets.iter().enumerate() {
        match clusters.last_mut() {
            Some(last) if b.lo <= last.hi => {
                last.hi = last.hi.max(b.hi);
                last.to = i + 1;
            }
            _ => clusters.push(Cluster {
                lo: b.lo,
                hi: b.hi,
                from: i,
                to: i + 1,
            }),
        }
    }
    let clusters = &clusters[..];
    // Gap g runs from the end of cluster g - 1 (MU_MIN for g = 0) to the start of cluster g
    // (MU_MAX for the last); an empty gap cannot be tested.
    let gap = |g: usize| {
        let lo = if g == 0 { MU_MIN } else { clusters[g - 1].hi };
        let hi = clusters.get(g).map_or(MU_MAX, |c| c.lo);
        (hi > lo).then(|| (lo * hi).sqrt())
    };
    // The common case in one pass: the signs of every cubic at the start, then each root in
    // order flips its cubic's sign; closure holds exactly when every pair of wrenches has a
    // determinant of each sign (the hull test's condition), so the first root after which every
    // pair does is mu*. Confirmed either side of it: where every unit determinant there is
    // beyond FAST_MARGIN with the sign the sweep gave it, the verdicts are the sweep's (the
    // hull test's fast path decides from those signs alone); else by the verdicts themselves.
    // Anything the signs alone cannot tell (an identically zero cubic, a sign exactly zero)
    // goes to the search below.
    // Whether every cubic at mu has the sign the sweep gave it (`flipped`'s reversed) with a
    // unit determinant beyond FAST_MARGIN, by a bound on the norms: in the search's frame a
    // wrench's force part is n + mu t (or n), its moment part (r x f) / scale with |r| <= scale,
    // so |w| <= sqrt(2 (1 + mu^2)) (one percent added for rounding). Where it holds, the hull
    // test's fast path decides from these signs alone, hence as the sweep did.
    let firm = |mu: f64, flipped: Option<usize>, sign: &[i8]| {
        let squared = 2.02 * (1.0 + mu * mu);
        let bound = FAST_MARGIN * squared * squared.sqrt();
        cubics.iter().zip(sign).enumerate().all(|(at, (c, &sign))| {
            let d = c.at(mu);
            let positive = (sign > 0) != (flipped == Some(at));
            d.abs() > bound && (d > 0.0) == positive
        })
    };
    let unconfirmed = match sweep(cubics, brackets, clusters, m, state) {
        Swept::Found(found) => {
            let (before, after) = (
                (found.before * found.mu).sqrt(),
                (found.mu * found.after).sqrt(),
            );
            *root_of = Some(found.cubic);
            if firm(before, Some(found.cubic), &state.sign) && firm(after, None, &state.sign) {
                return CriticalMu::At(found.mu);
            }
            Some((before, found.mu, after))
        }
        Swept::ClosedAt(start) if firm(start, None, &state.sign) => return CriticalMu::Zero,
        Swept::NeverClosed(end) if firm(end, None, &state.sign) => return CriticalMu::Never,
        _ => None,
    };
    // The exact verdict at mu, from the cubics' signs where they are firm.
    let mut closes = |mu: f64| closes(grasp, mu, rays.len(), lanes, exact);
    if let Some((before, mu, after)) = unconfirmed {
        if !closes(before) && closes(after) {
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
    let cluster = clusters[lo - 1];
    roots.clear();
    roots.extend(
        brackets[cluster.from..cluster.to]
            .iter()
            .map(|b| (cubics[b.id].polish(b), b.id)),
    );
    roots.sort_by(|x, y| x.0.total_cmp(&y.0));
    roots.dedup_by(|x, y| x.0 == y.0);
    // (The last root needs no test: after it comes the gap with closure.)
    let (mut a, mut z) = (0usize, roots.len() - 1);
    while a < z {
        let mid = (a + z) / 2;
        if closes((roots[mid].0 * roots[mid + 1].0).sqrt()) {
            z = mid;
        } else {
            a = mid + 1;
        }
    }
    *root_of = Some(roots[a].1);
    CriticalMu::At(roots[a].0)
}

/// The sign sweep's buffers: each cubic's sign, its three pairs of wrenches (`j m + k`) with the
/// sign of its determinant in each pair's order, per pair how many of its determinants are
/// positive, and one cluster's roots in order (with their brackets' indices).
#[derive(Default)]
struct SweepState {
    sign: Vec<i8>,
    triples: Vec<[(usize, i8); 3]>,
    pos: Vec<u16>,
    order: Vec<(f64, usize)>,
}

/// What the sign sweep found.
enum Swept {
    /// `mu*`, between two roots.
    Found(Found),
    /// Closure at this `mu` in the first gap, before every root: `mu* = 0`.
    ClosedAt(f64),
    /// No closure after the last root, at this `mu` in the last gap: none below `MU_MAX`.
    NeverClosed(f64),
    /// The signs alone cannot tell.
    Unknown,
}

/// `mu*`, the root of cubic `cubic`, with `before` and `after` the roots (or the bounds of their
/// clusters, or of the range) on either side.
struct Found {
    before: f64,
    mu: f64,
    after: f64,
    cubic: usize,
}

/// The sign sweep of [`critical_mu`]'s fast path: what the signs decide, with `state.sign` every
/// cubic's sign there (for `Found`, just after `mu*`).
fn sweep(
    cubics: &[Cubic],
    brackets: &[Bracket],
    clusters: &[Cluster],
    m: usize,
    state: &mut SweepState,
) -> Swept {
    if cubics.iter().any(|c| c.0.iter().all(|&x| x == 0.0)) {
        return Swept::Unknown;
    }
    // The signs just above MU_MIN: at the middle of the first gap, or MU_MIN itself.
    let start = match clusters.first() {
        Some(c) if c.lo > MU_MIN => (MU_MIN * c.lo).sqrt(),
        Some(_) => MU_MIN,
        None => return Swept::Unknown,
    };
    let SweepState {
        sign,
        triples,
        pos,
        order,
    } = state;
    sign.clear();
    for c in cubics {
        let v = c.at(start);
        if v == 0.0 {
            return Swept::Unknown;
        }
        sign.push(if v > 0.0 { 1 } else { -1 });
    }
    // Pair counts: a sorted triple (a, b, c) counts for (a, b) with its sign, for (a, c)
    // against it, for (b, c) with it.
    triples.clear();
    each_triple(m, |_, a, b, c| {
        triples.push([(a * m + b, 1i8), (a * m + c, -1), (b * m + c, 1)]);
    });
    pos.clear();
    pos.resize(m * m, 0);
    for (t, pairs) in triples.iter().enumerate() {
        for &(p, d) in pairs {
            // (Without branches: the signs are as good as random.)
            pos[p] += u16::from(sign[t] * d > 0);
        }
    }
    // Each pair has m - 2 determinants: both signs when between none and all are positive.
    let all = (m - 2) as u16;
    let ok = |pos: &[u16], p: usize| pos[p] > 0 && pos[p] < all;
    let mut bad = 0;
    for a in 0..m {
        for b in a + 1..m {
            bad += usize::from(!ok(pos, a * m + b));
        }
    }
    if bad == 0 {
        return Swept::ClosedAt(start);
    }
    for (ci, cluster) in clusters.iter().enumerate() {
        // The cluster's roots in order (a lone root needs no polishing to be ordered).
        let (from, to) = (cluster.from, cluster.to);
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
                let was = ok(pos, p);
                let up = u16::from(sign[t] * d > 0);
                pos[p] = pos[p] + 1 - 2 * up;
                let now = ok(pos, p);
                bad = bad + usize::from(was && !now) - usize::from(!was && now);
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
                    clusters[ci - 1].hi
                } else {
                    MU_MIN
                };
                let after = match order.get(oi + 1) {
                    Some(o) => o.0,
                    None => clusters.get(ci + 1).map_or(MU_MAX, |c| c.lo),
                };
                return if before < mu && mu < after {
                    Swept::Found(Found {
                        before,
                        mu,
                        after,
                        cubic: t,
                    })
                } else {
                    Swept::Unknown
                };
            }
        }
    }
    match clusters.last() {
        Some(last) if last.hi < MU_MAX => Swept::NeverClosed((last.hi * MU_MAX).sqrt()),
        _ => Swept::Unknown,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::Contact;

    /// The fast path alone, before [`consistent`]'s exact confirmation (which would hide its
    /// mistakes).
    fn fast(grasp: &Grasp) -> CriticalMu {
        search(&mut Scratch::default(), grasp)
    }

    /// Every finger on one edge: `Never` at once, what the search and its exact confirmation
    /// find without the shortcut (the hull test at `MU_MAX` says no closure), for two to five
    /// fingers, frictionless ones mixed in, on the square and the shipped hexagon.
    #[test]
    fn fingers_on_one_edge_never_close() {
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let hexagon = Polygon::from_coords(&crate::testing::HEXAGON).unwrap();
        let mut next = crate::testing::uniform(0x0ed6e);
        for trial in 0..300 {
            let poly = if trial % 2 == 0 { &square } else { &hexagon };
            let edge = (next() * poly.num_edges() as f64) as usize;
            let contacts: Vec<Contact> = (0..2 + trial % 4)
                .map(|i| {
                    let s = 0.01 + 0.98 * next();
                    if i > 0 && next() < 0.3 {
                        Contact::frictionless(edge, s)
                    } else {
                        Contact::frictional(edge, s, 0.5)
                    }
                })
                .collect();
            let g = Grasp::new(poly, None, &contacts).unwrap();
            assert_eq!(critical_mu(poly, &g), CriticalMu::Never, "{contacts:?}");
            assert!(!closes_at(&g, MU_MAX), "{contacts:?}");
            let found = fast(&g);
            assert_eq!(
                consistent(found, &mut |mu| closes_at(&g, mu)),
                CriticalMu::Never,
                "{contacts:?}"
            );
        }
    }

    /// The verdict [`critical_mu_and_verdict`] gives beside `mu*` is the hull test's on its
    /// full (exact) path wherever it gives one: on the square (dyadic points, so that many
    /// `mu*` are floats and the grasp at `mu = mu*` is on the boundary), the shipped hexagon
    /// and a triangle, two to five contacts, some frictionless, some on one edge, each at a
    /// random `mu`, at `mu*` itself and at the floats either side of it. It fails where closure
    /// is claimed at `mu*` itself (`mu >= c`), or `no-closure` without the firm signs (the
    /// boundary grasps), and where contacts of several `mu` get a verdict.
    #[test]
    fn the_verdict_beside_critical_friction_is_the_hull_tests() {
        let polygons = crate::testing::square_hexagon_triangle();
        let mut next = crate::testing::uniform(0x7e_d1c7);
        let (mut told, mut asked, mut boundary, mut closure) = (0, 0, 0, 0);
        // (Of the random `mu`, up to three contacts: beside `mu*` the determinant that vanishes
        // there is weak, and more wrenches than the sign tables' or three forces parallel
        // leave the verdict to the hull test.)
        let (mut told_random, mut random) = (0, 0);
        for trial in 0..1500 {
            let poly = &polygons[trial % 3];
            let n = poly.num_edges();
            let one_edge = trial % 7 == 0;
            let edge0 = (next() * n as f64) as usize;
            let count = 2 + trial % 4;
            let contacts: Vec<Contact> = (0..count)
                .map(|i| {
                    let edge = if one_edge {
                        edge0
                    } else {
                        (next() * n as f64) as usize
                    };
                    let s = if trial % 3 == 0 {
                        (next() * 5.0).floor() / 4.0
                    } else {
                        0.01 + 0.98 * next()
                    };
                    if i > 0 && next() < 0.15 {
                        Contact::frictionless(edge, s)
                    } else {
                        Contact::frictional(edge, s, 0.5)
                    }
                })
                .collect();
            let Ok(g) = Grasp::new(poly, None, &contacts) else {
                continue;
            };
            let found = critical_mu(poly, &g);
            let mut at = vec![0.05 + 2.0 * next()];
            if let CriticalMu::At(c) = found {
                at.extend([c, next_above(c), f64::from_bits(c.to_bits() - 1)]);
            }
            for (i, mu) in at.into_iter().enumerate() {
                let mut moved = g.clone();
                moved.set_friction(mu);
                let exact = hull::verdict_without_fast_path(&moved, HULL_TOL);
                let (again, verdict) = critical_mu_and_verdict(poly, &moved);
                assert_eq!(again, found, "{contacts:?}");
                asked += 1;
                boundary += usize::from(exact == Verdict::Boundary);
                closure += usize::from(exact == Verdict::Closure);
                if let Some(verdict) = verdict {
                    assert_eq!(verdict, exact, "{contacts:?} at mu {mu}");
                    told += 1;
                    told_random += usize::from(i == 0 && count <= 3);
                }
                random += usize::from(i == 0 && count <= 3);
                // Two values of `mu` among the frictional contacts: no verdict.
                let frictional: Vec<usize> = (0..count)
                    .filter(|&i| contacts[i].model.is_frictional())
                    .collect();
                if let [first, .., last] = frictional[..] {
                    let mut mixed = contacts.clone();
                    mixed[first].model = crate::ContactModel::Frictional { mu };
                    mixed[last].model = crate::ContactModel::Frictional { mu: mu * 1.5 };
                    let mixed = Grasp::new(poly, None, &mixed).unwrap();
                    assert_eq!(critical_mu_and_verdict(poly, &mixed).1, None);
                }
            }
        }
        // Boundary grasps and closure were both among them, and almost every verdict at a random
        // `mu` told (where two fingers are at one point, not).
        assert!(
            boundary >= 50 && closure >= 500,
            "{boundary} {closure} {told} of {asked}"
        );
        assert!(
            told_random * 100 >= random * 95,
            "{told_random} of {random}"
        );
    }

    /// Checks [`critical_mu`] of `g` against `exact(g, mu)`, its exact verdict at `mu` by an
    /// independent route: `mu*` is the float at which it says no closure and after which it says
    /// closure (`Zero` closure at `MU_MIN`, `Never` none at `MU_MAX`), and the verdict beside
    /// it, where [`critical_mu_and_verdict`] gives one, is `exact`'s at `random`, at `mu*` and
    /// at the float above. Whether `mu*` was a float, and how many verdicts were given.
    fn confirmed_by(
        poly: &Polygon,
        g: &Grasp,
        random: f64,
        exact: impl Fn(&Grasp, f64) -> Verdict,
    ) -> (bool, usize) {
        let found = critical_mu(poly, g);
        let closes = |mu: f64| exact(g, mu).is_closure();
        let mut at = vec![random];
        match found {
            CriticalMu::Zero => assert!(closes(MU_MIN), "{g:?}"),
            CriticalMu::Never => assert!(!closes(MU_MAX), "{g:?}"),
            CriticalMu::At(c) => {
                assert!(!closes(c) && closes(next_above(c)), "{g:?} {c}");
                at.extend([c, next_above(c)]);
            }
        }
        let mut told = 0;
        for &mu in &at {
            let mut moved = g.clone();
            moved.set_friction(mu);
            let (again, verdict) = critical_mu_and_verdict(poly, &moved);
            assert_eq!(again, found, "{g:?}");
            if let Some(verdict) = verdict {
                assert_eq!(verdict, exact(g, mu), "{g:?} at {mu}");
                told += 1;
            }
        }
        (at.len() > 1, told)
    }

    /// Fingers at one point (the same edge and `s`; frictional ones of several `mu` among
    /// them, which critical friction makes one): `mu*` is the float after which the definition
    /// ([`crate::input::by_definition`], every determinant in big integers) says closure of the
    /// grasp as given, repeats and all, and not at it; `Zero` and `Never` likewise at the ends;
    /// the verdict beside it, where one is given, is the definition's at a random `mu`, at `mu*`
    /// and the float above. On the square (many `mu*` exact floats), the shipped hexagon and a
    /// triangle, two to four contacts at `s` of a grid.
    #[test]
    fn fingers_at_one_point_get_the_critical_friction_of_the_definition() {
        let polygons = crate::testing::square_hexagon_triangle();
        let mut next = crate::testing::uniform(0xc0_1ac7);
        let (mut found_at, mut told) = (0, 0);
        for trial in 0..300 {
            let poly = &polygons[trial % 3];
            let n = poly.num_edges();
            let mut contacts: Vec<Contact> = Vec::new();
            for i in 0..2 + trial % 3 {
                let mut c = Contact {
                    edge: (next() * n as f64) as usize,
                    s: (1.0 + (next() * 3.0).floor()) / 4.0,
                    model: crate::ContactModel::Frictional { mu: 0.5 },
                };
                if i == 1 {
                    // A repeat of the first finger.
                    (c.edge, c.s) = (contacts[0].edge, contacts[0].s);
                }
                if next() < 0.2 {
                    c.model = if next() < 0.5 {
                        crate::ContactModel::Frictionless
                    } else {
                        crate::ContactModel::Frictional { mu: 2.0 }
                    };
                }
                contacts.push(c);
            }
            let g = Grasp::new(poly, None, &contacts).unwrap();
            let (at, verdicts) = confirmed_by(poly, &g, 0.05 + 2.0 * next(), |g, mu| {
                let mut moved = g.clone();
                moved.set_friction(mu);
                crate::input::by_definition(&moved)
            });
            found_at += usize::from(at);
            told += verdicts;
        }
        assert!(found_at >= 100 && told >= 300, "{found_at} {told}");
    }

    /// Exact sides (a square, a 2 x 1 rectangle, a right triangle): opposite sides exactly
    /// antiparallel, so that at `mu*` the lines of action of two fingers facing each other
    /// coincide exactly where their slope is a float, three rays on two opposite sides are
    /// parallel at every `mu`, and cone edges of sides at right angles are parallel at `mu =
    /// 1`: determinants exactly zero, which the search now signs without the hull test. `mu*`
    /// is still the float after which the exact verdict (`verdict_without_fast_path`) says
    /// closure and at which it does not, and the verdict beside it the exact one, on random
    /// grasps of two to four frictional fingers. Fails where those zeros are taken for a sign
    /// (28 grasps in 300 of the square, measured), or a pair is taken for coinciding when it
    /// does not.
    #[test]
    fn critical_friction_on_exact_sides_is_the_exact_tests() {
        let polygons = [
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap(),
            Polygon::from_coords(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]).unwrap(),
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]).unwrap(),
        ];
        let mut next = crate::testing::uniform(0x5a_c0de);
        let (mut found_at, mut told) = (0, 0);
        for trial in 0..600 {
            let poly = &polygons[trial % 3];
            let n = poly.num_edges();
            let contacts: Vec<Contact> = (0..2 + trial % 3)
                .map(|_| {
                    let edge = (next() * n as f64) as usize;
                    Contact::frictional(edge, 0.01 + 0.98 * next(), 0.5)
                })
                .collect();
            let g = Grasp::new(poly, None, &contacts).unwrap();
            let (at, verdicts) = confirmed_by(poly, &g, 0.05 + 2.0 * next(), |g, mu| {
                let mut moved = g.clone();
                moved.set_friction(mu);
                hull::verdict_without_fast_path(&moved, HULL_TOL)
            });
            found_at += usize::from(at);
            told += verdicts;
        }
        assert!(found_at >= 250 && told >= 500, "{found_at} {told}");
    }

    /// Three frictional contacts' twenty cubics by [`three_frictional`] are [`any_rays`]'s to
    /// the bit, on random wrenches of every magnitude (the rays as [`form`] numbers them).
    #[test]
    fn three_frictional_contacts_cubics_are_any_rays_to_the_bit() {
        let mut next = crate::testing::uniform(0x5eed_f00d);
        let rays = [
            (0, 1.0),
            (0, -1.0),
            (1, 1.0),
            (1, -1.0),
            (2, 1.0),
            (2, -1.0),
        ];
        for _ in 0..2000 {
            let scale = 10f64.powf(8.0 * next() - 4.0);
            let mut wrench = || Wrench::new(next() - 0.5, next() - 0.5, scale * (next() - 0.5));
            let contacts: Vec<[Wrench; 3]> = (0..3)
                .map(|_| {
                    let (n, t) = (wrench(), wrench());
                    [n, t, n.cross(&t)]
                })
                .collect();
            let (mut general, mut three) = (Vec::new(), Vec::new());
            let (mut general_splits, mut three_splits) = (Vec::new(), Vec::new());
            any_rays(&rays, &contacts, &mut general, &mut general_splits);
            three_frictional(
                [&contacts[0], &contacts[1], &contacts[2]],
                &mut three,
                &mut three_splits,
            );
            let bits = |c: &[Cubic]| -> Vec<[u64; 4]> {
                c.iter().map(|c| c.0.map(f64::to_bits)).collect()
            };
            assert_eq!(general.len(), 20);
            assert_eq!(bits(&general), bits(&three), "{contacts:?}");
            // The same-contact roots: every one of the twelve, and the positive one of each
            // pair of signs, to the bit.
            let positive = |splits: &[f64]| -> Vec<u64> {
                let mut kept: Vec<u64> = splits
                    .iter()
                    .filter(|r| **r > 0.0)
                    .map(|r| r.to_bits())
                    .collect();
                kept.sort_unstable();
                kept
            };
            assert_eq!((general_splits.len(), three_splits.len()), (12, 6));
            assert_eq!(positive(&general_splits), positive(&three_splits));
            assert_eq!(three_splits.iter().filter(|r| **r > 0.0).count(), 6);
        }
    }

    /// The exact verdict from the cubics ([`closes`]) is [`closes_at`]'s (the hull test on the
    /// grasp) at every `mu` the search asks about and around: each cubic's roots, one and two
    /// floats either side of them, `mu*` and its neighbours, and a spread of values, on the
    /// shipped hexagon (whose opposite sides are antiparallel within rounding only), the unit
    /// square (exactly parallel sides), and the hexagon turned by rounded coordinates; random
    /// grasps of three and four contacts, with two and three on one edge and pairs on opposite
    /// edges among them, frictionless contacts mixed in. It fails when a determinant near zero
    /// is signed from the float cubic instead of the exact one (the `FAST_MARGIN` test
    /// dropped) or when the exact cubic's wrenches are taken in the
    /// wrong order.
    #[test]
    fn the_verdict_from_the_cubics_is_the_hull_tests() {
        let hexagon = crate::testing::HEXAGON;
        let turned: Vec<[f64; 2]> = hexagon
            .iter()
            .map(|&[x, y]| {
                let (c, s) = (0.3f64.cos(), 0.3f64.sin());
                [3.0 * (c * x - s * y) + 1.0, 3.0 * (s * x + c * y) - 2.0]
            })
            .collect();
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let polygons = [
            Polygon::from_coords(&hexagon).unwrap(),
            Polygon::from_coords(&turned).unwrap(),
            Polygon::from_coords(&square).unwrap(),
        ];
        let mut next = crate::testing::uniform(0x9e37_79b9_7f4a_7c15);
        let (mut compared, mut near) = (0usize, 0usize);
        for poly in &polygons {
            let n = poly.num_edges();
            for trial in 0..1500 {
                let k = 3 + trial % 2;
                let first = (next() * n as f64) as usize % n;
                let contacts: Vec<Contact> = (0..k)
                    .map(|i| {
                        // Edges crowd: the first edge, its opposite, or any.
                        let edge = match (next() * 3.0) as usize {
                            0 => first,
                            1 => (first + n / 2) % n,
                            _ => (next() * n as f64) as usize % n,
                        };
                        let s = next();
                        if i == k - 1 && trial % 5 == 0 {
                            Contact::frictionless(edge, s)
                        } else {
                            Contact::frictional(edge, s, 0.5)
                        }
                    })
                    .collect();
                let g = Grasp::new(poly, None, &contacts).unwrap();
                let mut scratch = Scratch::default();
                let found = search(&mut scratch, &g);
                let Scratch {
                    rays,
                    cubics,
                    lanes,
                    exact,
                    ..
                } = &mut scratch;
                let mut brackets = Vec::new();
                for (id, c) in cubics.iter().enumerate() {
                    c.brackets(MU_MIN, MU_MAX, id, &mut brackets);
                }
                let mut probes: Vec<f64> = [1e-6, 1e-3, 0.05, 0.3, 1.0, 2.5, 40.0, 1e6].to_vec();
                let roots = brackets.iter().map(|b| cubics[b.id].polish(b));
                probes.extend(roots.chain(found.value().filter(|&v| v > 0.0)));
                for x in probes.clone() {
                    for d in [-2i64, -1, 1, 2] {
                        probes.push(f64::from_bits((x.to_bits() as i64 + d) as u64));
                    }
                }
                for mu in probes {
                    if !(MU_MIN..=MU_MAX).contains(&mu) {
                        continue;
                    }
                    let fast = closes(&g, mu, rays.len(), lanes, exact);
                    assert_eq!(fast, closes_at(&g, mu), "{contacts:?} at mu {mu:e}");
                    // The floats either side with the signs at `mu` kept ([`closes_near`]).
                    for beside in [next_above(mu), f64::from_bits(mu.to_bits() - 1)] {
                        let mut last = None;
                        closes_near(&g, mu, rays.len(), lanes, exact, &mut last);
                        let kept = closes_near(&g, beside, rays.len(), lanes, exact, &mut last);
                        assert_eq!(kept, closes_at(&g, beside), "{contacts:?} beside {mu:e}");
                    }
                    // And a walk up the floats with one memory (each reuse one unit from signs
                    // computed at their own float).
                    let mut last = None;
                    let mut x = mu;
                    for _ in 0..4 {
                        let kept = closes_near(&g, x, rays.len(), lanes, exact, &mut last);
                        assert_eq!(kept, closes_at(&g, x), "{contacts:?} walking at {x:e}");
                        x = next_above(x);
                    }
                    compared += 1;
                }
                // The exact cubics and pairs the verdicts formed.
                near +=
                    (exact.cubics_asked.count_ones() + exact.pairs_formed.count_ones()) as usize;
            }
        }
        // Contacts a hair apart near a corner (the degenerate corpus's), on the triangle as
        // given and moved far from the origin: the frame's scale is tiny, so the float points'
        // rounding is large relative to it (without the drift in the band, the verdict at
        // 0.57735033 here is wrong).
        for shift in [0.0, 1000.0] {
            let tri = [[0.0, 0.0], [1.0, 0.0], [0.5, 0.8660254037844386]]
                .map(|[x, y]| [x + shift, y - shift]);
            let tri = Polygon::from_coords(&tri).unwrap();
            for near in [1e-3, 1e-6, 1e-9, 1e-12] {
                for (ea, eb, sa, sb) in [(0, 1, 1.0 - near, near), (1, 2, 1.0 - near, 2.0 * near)] {
                    let contacts = [
                        Contact::frictional(ea, sa, 0.5),
                        Contact::frictional(eb, sb, 0.5),
                    ];
                    let g = Grasp::new(&tri, None, &contacts).unwrap();
                    let mut scratch = Scratch::default();
                    let found = search(&mut scratch, &g);
                    let Scratch {
                        rays, lanes, exact, ..
                    } = &mut scratch;
                    let around = found.value().unwrap_or(0.5773);
                    for i in -200i32..200 {
                        let mu = around * (1.0 + 1e-9 * f64::from(i) * f64::from(i.abs()));
                        let fast = closes(&g, mu, rays.len(), lanes, exact);
                        assert_eq!(
                            fast,
                            closes_at(&g, mu),
                            "{contacts:?} shift {shift} at mu {mu:e}"
                        );
                        compared += 1;
                    }
                }
            }
        }
        assert!(compared > 100_000, "{compared}");
        // Many verdicts rest on a sign the float cubic cannot give.
        assert!(near > 3000, "{near}");
    }

    /// Five frictional contacts (ten wrenches, 120 triples: beyond the sign tables, so the search
    /// over every root and the hull test decide) on the shipped hexagon, two or three on one
    /// side and others on the opposite one (cubics that are noise among them): `mu*` is the
    /// exact verdict's flip, no closure at it and closure at the next float, as four-contact
    /// grasps on the same sides are (the sign bisection's).
    #[test]
    fn five_contacts_on_parallel_sides_flip_at_mu_star() {
        let hexagon = Polygon::from_coords(&crate::testing::HEXAGON).unwrap();
        let mut next = crate::testing::uniform(0x2545_f491_4f6c_dd1d);
        let mut positive = 0;
        for trial in 0..60 {
            let k = 4 + trial % 2;
            let side = trial % 6;
            let contacts: Vec<Contact> = (0..k)
                .map(|i| {
                    let edge = if i % 2 == 0 { side } else { (side + 3) % 6 };
                    Contact::frictional(if i == k - 1 { (side + 1) % 6 } else { edge }, next(), 0.5)
                })
                .collect();
            let g = Grasp::new(&hexagon, None, &contacts).unwrap();
            match critical_mu(&hexagon, &g) {
                CriticalMu::At(mu) => {
                    let above = f64::from_bits(mu.to_bits() + 1);
                    assert!(
                        !closes_at(&g, mu) && closes_at(&g, above),
                        "{contacts:?}: {mu}"
                    );
                    positive += 1;
                }
                CriticalMu::Zero => assert!(closes_at(&g, MU_MIN), "{contacts:?}"),
                CriticalMu::Never => assert!(!closes_at(&g, MU_MAX), "{contacts:?}"),
            }
        }
        assert!(positive > 20, "{positive}");
    }

    /// Degenerate grasps whose determinants vanish at the root, with `mu*` in closed form: on a
    /// `w x h` rectangle, fingers at `x = a` and `x = b` (`a < b`) on the bottom edge and one at
    /// `x = c` on the top, all frictional. The forces of the two bottom fingers are parallel (one
    /// edge), the top one's antiparallel to them; closure iff the top finger and the nearer
    /// bottom finger are an antipodal pair, `|c - nearest| < mu h`, so
    /// `mu* = dist(c, [a, b]) / h` (zero when `a <= c <= b`). At that `mu` the top cone's edge
    /// runs through the bottom finger: several cubics share the root, the case where the sign
    /// sweep's order of roots is decided on rounded values and its confirmation is what keeps
    /// it right. Also the two-finger pair alone (`mu* = |c - a| / h`) and the same grasps with
    /// the fingers relabelled; and a frictional finger at `a` on the bottom with a frictional one
    /// at `c` and a frictionless one at `d` on the top: `mu* = 0` when `a` is strictly between
    /// `c` and `d` (the two pushes down straddle the push up, so the normal forces alone balance
    /// every force across the edges and every moment, and any friction the rest), else the
    /// frictional pair's `|c - a| / h` (the frictionless finger's push is on the same side of
    /// `a` as the frictional one's, so it cannot turn the object back). On the rectangle as
    /// given, turned (rounded coordinates), and the square of unit circumradius from `cos` and
    /// `sin`. The fast path's answer alone must be the closed form (1e-12) and the exact answer
    /// on the input (1e-13). Without the sweep's confirmations this fails: `Zero` for
    /// `mu* = 1/4` (the `ClosedAt` check skipped) and `0.0041` for `0.1875` where rounding put
    /// `d = a` on one side (the `Found` check skipped), both caught here and nowhere else, as
    /// [`critical_mu`] itself is made right by [`consistent`].
    #[test]
    fn the_fast_path_alone_is_exact_where_determinants_vanish_at_the_root() {
        let mut checked = 0;
        let side = std::f64::consts::SQRT_2;
        for (w, h, turn) in [
            (4.0, 1.0, 0.0),
            (3.0, 0.5, 0.0),
            (1.0, 2.0, 0.0),
            (3.0, 1.0, 0.7),
            (2.0, 0.3, 2.3),
            (side, side, 0.0),
        ] {
            // The rectangle turned by `turn` about a point off the origin: its coordinates (and
            // the determinants that vanish identically, three parallel forces) are then rounded.
            let (sin, cos) = f64::sin_cos(turn);
            let at = |x: f64, y: f64| [0.3 + cos * x - sin * y, -1.7 + sin * x + cos * y];
            let rect = if w == side {
                let corner = |i: u32| {
                    let t = std::f64::consts::TAU * f64::from(i) / 4.0
                        - std::f64::consts::FRAC_PI_4 * 3.0;
                    [t.cos(), t.sin()]
                };
                Polygon::from_coords(&[corner(0), corner(1), corner(2), corner(3)]).unwrap()
            } else {
                Polygon::from_coords(&[at(0.0, 0.0), at(w, 0.0), at(w, h), at(0.0, h)]).unwrap()
            };
            // Edge 0 runs from (0, 0) to (w, 0), edge 2 from (w, h) to (0, h).
            let bottom = |x: f64| Contact::frictional(0, x / w, 1.0);
            let top = |x: f64| Contact::frictional(2, (w - x) / w, 1.0);
            let xs: Vec<f64> = (1..16).map(|i| w * f64::from(i) / 16.0).collect();
            let mut expect = |contacts: &[Contact], mu: Option<f64>, what: String| {
                let g = Grasp::new(&rect, None, contacts).unwrap();
                let found = fast(&g);
                // The exact answer on this input (the rounded rectangle's own mu*, which the fast
                // path finds as a root in floating point: to 1e-13), and the closed form.
                match (found, critical_mu(&rect, &g)) {
                    (CriticalMu::At(x), CriticalMu::At(y)) => {
                        assert!(
                            (x - y).abs() <= 1e-13 * y.max(1.0),
                            "{what}: {x}, exactly {y}"
                        );
                    }
                    (x, y) => assert_eq!(x, y, "{what}"),
                }
                match (found, mu) {
                    (_, None) => {}
                    (CriticalMu::Zero, Some(mu)) => {
                        assert_eq!(mu, 0.0, "{what}: Zero, expected {mu}")
                    }
                    (CriticalMu::At(found), Some(mu)) => {
                        assert!(
                            (found - mu).abs() <= 1e-12 * mu.max(1.0),
                            "{what}: {found}, expected {mu}"
                        )
                    }
                    (CriticalMu::Never, _) => panic!("{what}: Never, expected {mu:?}"),
                }
                checked += 1;
            };
            for (i, &a) in xs.iter().enumerate() {
                for &b in &xs[i + 1..] {
                    for &c in &xs {
                        let dist = if c < a {
                            a - c
                        } else if c > b {
                            c - b
                        } else {
                            0.0
                        };
                        let what = format!("{w}x{h} turned {turn}: {a} {b} | {c}");
                        expect(
                            &[bottom(a), bottom(b), top(c)],
                            Some(dist / h),
                            what.clone(),
                        );
                        expect(&[top(c), bottom(b), bottom(a)], Some(dist / h), what);
                    }
                }
                for &c in &xs {
                    let what = format!("{w}x{h} turned {turn}: {a} | {c}");
                    expect(&[bottom(a), top(c)], Some((a - c).abs() / h), what);
                    // (With `d = a` on a rounded rectangle, rounding puts the frictionless finger on
                    // either side: the input's own answer only, not the closed form's.)
                    let rounded = turn != 0.0 || w == side;
                    for &d in &xs {
                        let pressed = Contact::frictionless(2, (w - d) / w);
                        let mu = if rounded && d == a {
                            None
                        } else if (c - a) * (d - a) < 0.0 {
                            Some(0.0)
                        } else {
                            Some((a - c).abs() / h)
                        };
                        let what = format!("{w}x{h} turned {turn}: {a} | {c} {d}");
                        expect(&[top(c), pressed, bottom(a)], mu, what);
                    }
                }
            }
        }
        assert!(checked > 10_000, "{checked}");
    }

    /// Two fingers on opposite sides of the shipped hexagon (antiparallel within rounding) and a
    /// third anywhere: the determinants holding the two rays that come onto one line vanish a
    /// few units in the last place apart, and the search's answer, from its group of roots
    /// polished exactly and swept in order, is within a unit in the last place of the confirmed
    /// float on nearly all of them (the confirmation is then two exact verdicts; the group's
    /// last root, as the search took it before, was on about half).
    #[test]
    fn the_search_finds_the_flip_among_coinciding_roots() {
        let hexagon = Polygon::from_coords(&crate::testing::HEXAGON).unwrap();
        let mut next = crate::testing::uniform(0xa11e);
        let (mut exact, mut total) = (0, 0);
        for _ in 0..3000 {
            let side = (next() * 6.0) as usize % 6;
            let third = (next() * 6.0) as usize % 6;
            let contacts = [
                Contact::frictional(side, 0.01 + 0.98 * next(), 0.5),
                Contact::frictional((side + 3) % 6, 0.01 + 0.98 * next(), 0.5),
                Contact::frictional(third, 0.01 + 0.98 * next(), 0.5),
            ];
            let g = Grasp::new(&hexagon, None, &contacts).unwrap();
            if let (CriticalMu::At(x), CriticalMu::At(y)) = (fast(&g), critical_mu(&hexagon, &g)) {
                total += 1;
                exact += usize::from(x.to_bits().abs_diff(y.to_bits()) <= 1);
            }
        }
        assert!(
            total > 1000 && exact * 10 >= total * 9,
            "{exact} of {total}"
        );
    }

    /// Near-degenerate grasps: the same three fingers on a trapezoid whose top edge is tilted by
    /// `delta` (1e-6 down to 1e-15), so that the determinants that vanished above are tiny
    /// rather than zero and the sign sweep sees their rounded signs. The fast path's answer must
    /// be the exact test's (the bisection on exact verdicts of [`consistent`]) to 1e-13.
    #[test]
    fn the_fast_path_alone_is_exact_on_nearly_parallel_edges() {
        let (w, h) = (4.0, 1.0);
        let mut checked = 0;
        for delta in [1e-6, 1e-9, 1e-12, 1e-15, -1e-13] {
            let poly =
                Polygon::from_coords(&[[0.0, 0.0], [w, 0.0], [w, h + delta], [0.0, h]]).unwrap();
            let xs: Vec<f64> = (1..16).map(|i| w * f64::from(i) / 16.0).collect();
            for (i, &a) in xs.iter().enumerate() {
                for &b in &xs[i + 1..] {
                    for &c in &xs {
                        let contacts = [
                            Contact::frictional(0, a / w, 1.0),
                            Contact::frictional(0, b / w, 1.0),
                            Contact::frictional(2, (w - c) / w, 1.0),
                        ];
                        let g = Grasp::new(&poly, None, &contacts).unwrap();
                        let what = format!("delta {delta}: {a} {b} | {c}");
                        match (fast(&g), critical_mu(&poly, &g)) {
                            (CriticalMu::At(x), CriticalMu::At(y)) => {
                                assert!(
                                    (x - y).abs() <= 1e-13 * y.max(1.0),
                                    "{what}: {x}, exactly {y}"
                                );
                            }
                            (x, y) => assert_eq!(x, y, "{what}"),
                        }
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 5000, "{checked}");
    }
}
