//! Determinants of three parallel forces, signed from the edges alone: the fast path's
//! structural zeros (DESIGN §3, issue #29).
//!
//! Two fingers on one edge, or on exactly parallel or antiparallel edges, with one coefficient
//! of friction: their friction rays `n ± mu t` on the same side are parallel, and a determinant
//! of three such wrenches is zero, or so near zero that no float evaluation signs it. They are
//! how people grasp (two fingers on a long side: 11% of uniform random grasps of a hexagon),
//! and they used to leave the fast path for the exact expansion at twelve times its cost.
//! Their exact sign follows from the input in closed form.
//!
//! With the unnormalised edge vector `u`, a friction ray is `F = (J + sigma mu) u` (`J` the
//! quarter turn, `sigma = ±1` the side; the exact path's rays), so two rays of one side and
//! one `mu` have `F_1 x F_2 = det(J + sigma mu) (u_1 x u_2) = (1 + mu^2) (u_1 x u_2)`. For wrenches
//! `W_i = (F_i, (p_i - o) x F_i)` (eq. 3) of which `i` and `j` share an edge (`F_i = F_j = F`,
//! `p_i - p_j = (s_i - s_j) u`),
//!
//! `det(W_i, W_j, W_l) = (tau_i - tau_j) (F x F_l) = (s_i - s_j) |u|^2 (1 + mu^2) (u x u_l)`,
//!
//! so its sign is `sign(s_i - s_j) sign(u x u_l)`: the edges' exact cross product, a property
//! of the polygon found once ([`ParallelEdges`]). Three rays on pairwise exactly parallel edges
//! have every planar cross zero: the determinant is exactly zero. Any other determinant within
//! the band is signed by the double-double evaluation on the input (a grasp within rounding of
//! a verdict change, as at its critical friction); what that cannot sign (a true zero) is left
//! to the exact path.
//!
//! Fingers at one point (one edge, one `s`) give zeros of their own, known from the contacts
//! alone (`structural_zeros`): two of the same ray are equal columns, and any three rays at
//! the point are three forces through it (a frictionless finger at a frictional one's point:
//! one row in fifteen of a grid of `s` with models mixed).

use crate::exact::{ContactInput, DdWrenches, Dyadic};
use crate::hull::{decide_exact_signs, Verdict};
use crate::signs::{C3, FIRM_MAX, HOLDING, TRIPLES};
use polygrasp_geometry::{Point, Polygon};

/// The unit roundoff.
const EPS: f64 = f64::EPSILON / 2.0;

/// Where a float cross product of edge vectors is too small to be signed: below this many units
/// of its terms' size, the exact sign is computed (a generous bound: the two differences, the
/// two products and the subtraction round at most five times).
const CROSS_FILTER: f64 = 16.0 * EPS;

/// The float value of `(b - a) x (d - c)` when its sign is certainly its exact sign, else `None`.
#[inline]
fn float_cross(a: &Point, b: &Point, c: &Point, d: &Point) -> Option<f64> {
    let (ux, uy, vx, vy) = (b.x - a.x, b.y - a.y, d.x - c.x, d.y - c.y);
    let (p, q) = (ux * vy, uy * vx);
    let size = p.abs() + q.abs();
    // Below the normal range the products' rounding is absolute, not relative: exact path.
    let x = p - q;
    (x.abs() > CROSS_FILTER * size && size > 1e-250 && size.is_finite()).then_some(x)
}

/// The exact sign of `(b - a) x (d - c)` when one of the two is exactly horizontal or vertical:
/// the cross product is then one product of two differences (`u_x v_y` for a horizontal `u`),
/// and the sign of a float difference is the sign of the exact one. The common case of traced
/// parts, whose outlines have thousands of axis-parallel edges.
#[inline]
fn axis_cross(a: &Point, b: &Point, c: &Point, d: &Point) -> Option<i8> {
    if a.y == b.y || c.x == d.x {
        // u_y = 0 or v_x = 0: the cross is u_x v_y.
        Some(sign_of(b.x - a.x) * sign_of(d.y - c.y))
    } else if c.y == d.y || a.x == b.x {
        // v_y = 0 or u_x = 0: the cross is -u_y v_x.
        Some(-sign_of(b.y - a.y) * sign_of(d.x - c.x))
    } else {
        None
    }
}

/// -1, 0 or 1.
#[inline]
fn sign_of(x: f64) -> i8 {
    i8::from(x > 0.0) - i8::from(x < 0.0)
}

/// The exact sign of `(b - a) x (d - c)` where no big integer is needed: the float sign where it
/// is certain ([`float_cross`]), or one product's sign ([`axis_cross`]).
#[inline]
fn quick_sign(a: &Point, b: &Point, c: &Point, d: &Point) -> Option<i8> {
    float_cross(a, b, c, d)
        .map(sign_of)
        .or_else(|| axis_cross(a, b, c, d))
}

/// The exact sign of `(b - a) x (d - c)` for finite points: [`quick_sign`] where it decides,
/// else big-integer arithmetic on the floats as written.
pub(crate) fn cross_sign(a: &Point, b: &Point, c: &Point, d: &Point) -> Option<i8> {
    if let Some(sign) = quick_sign(a, b, c, d) {
        return Some(sign);
    }
    let [ax, ay, bx, by, cx, cy, dx, dy] = [a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y].map(Dyadic::of);
    let u = (bx?.sub(ax.as_ref()?), by?.sub(ay.as_ref()?));
    let v = (dx?.sub(cx.as_ref()?), dy?.sub(cy.as_ref()?));
    Some(u.0.mul(&v.1).sub(&u.1.mul(&v.0)).signum())
}

/// The exact sign of `u_e x u_f` for edges `e` and `f` that contacts of `contacts` are on (the
/// contacts carry their edges' vertices): 0 for one edge; `None` where no contact is on one of
/// them, or a coordinate is not finite.
pub(crate) fn contacts_cross_sign(
    contacts: &[crate::grasp::PlacedContact],
    e: usize,
    f: usize,
) -> Option<i8> {
    if e == f {
        return Some(0);
    }
    let on = |edge: usize| contacts.iter().find(|c| c.edge == edge);
    let (p, q) = (on(e)?, on(f)?);
    cross_sign(&p.edge_start, &p.edge_end, &q.edge_start, &q.edge_end)
}

/// The exact sign of `u_i x u_j` for edges `i` and `j` of `polygon` (the edge vectors as the
/// vertices are written): 0 exactly when the edges are parallel. `None` for an edge out of range
/// or a coordinate that is not finite.
pub fn edge_cross_sign(polygon: &Polygon, i: usize, j: usize) -> Option<i8> {
    let edges = polygon.edges();
    let (p, q) = (edges.get(i)?, edges.get(j)?);
    if i == j {
        return Some(0);
    }
    cross_sign(&p.a, &p.b, &q.a, &q.b)
}

/// The most pairs of edges within rounding of parallel that [`ParallelEdges`] keeps (each one
/// signed exactly when the polygon is read); pairs beyond it are left to the exact path.
pub const MAX_PARALLEL_PAIRS: usize = 1 << 16;

/// Angles (of edge directions modulo a half turn) closer than this are tried as a pair within
/// rounding of parallel: far wider than any pair whose float cross product cannot be signed.
const ANGLE_WINDOW: f64 = 1e-9;

/// The pairs of a polygon's edges whose float cross product cannot be signed, with their exact
/// signs: found once per polygon by sorting the edges' directions (`O(n log n)` and the pairs;
/// an exactly horizontal or vertical edge needs no table, `axis_cross`).
#[derive(Debug, Clone, Default)]
pub struct ParallelEdges {
    /// `(i, j, sign of u_i x u_j)` for `i < j`, sorted.
    pairs: Vec<(u32, u32, i8)>,
    /// Whether every pair within the angle window was signed (else [`MAX_PARALLEL_PAIRS`] cut
    /// the table short, and a pair not in it may still be one the floats cannot sign).
    complete: bool,
}

impl ParallelEdges {
    /// The table of `polygon`.
    pub fn new(polygon: &Polygon) -> ParallelEdges {
        let edges = polygon.edges();
        let half_turn = std::f64::consts::PI;
        // Axis-parallel edges are left out: their pairs are signed in closed form (`axis_cross`).
        let mut angles: Vec<(f64, u32)> = edges
            .iter()
            .enumerate()
            .filter(|(_, e)| e.a.x != e.b.x && e.a.y != e.b.y)
            .map(|(i, e)| {
                let a = e.tangent.y.atan2(e.tangent.x);
                (if a < 0.0 { a + half_turn } else { a }, i as u32)
            })
            .collect();
        angles.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut out = ParallelEdges {
            pairs: Vec::new(),
            complete: true,
        };
        let n = angles.len();
        'scan: for i in 0..n {
            // Each edge with those after it in angle, wrapping once past the half turn.
            for step in 1..n {
                let (ai, ei) = angles[i];
                let (aj, ej) = angles[(i + step) % n];
                let gap = if i + step < n {
                    aj - ai
                } else {
                    aj + half_turn - ai
                };
                if gap > ANGLE_WINDOW {
                    break;
                }
                let (x, y) = (ei.min(ej), ei.max(ej));
                let (p, q) = (&edges[x as usize], &edges[y as usize]);
                if quick_sign(&p.a, &p.b, &q.a, &q.b).is_some() {
                    continue;
                }
                if out.pairs.len() == MAX_PARALLEL_PAIRS {
                    out.complete = false;
                    break 'scan;
                }
                if let Some(sign) = cross_sign(&p.a, &p.b, &q.a, &q.b) {
                    out.pairs.push((x, y, sign));
                }
            }
        }
        out.pairs.sort_unstable();
        out.pairs.dedup_by_key(|p| (p.0, p.1));
        out
    }

    /// The exact sign of `u_i x u_j` for edges `i`, `j` of the polygon it was built from, or
    /// `None` where the table was cut short.
    #[inline]
    pub fn sign(&self, polygon: &Polygon, i: usize, j: usize) -> Option<i8> {
        if i == j {
            return Some(0);
        }
        let edges = polygon.edges();
        let (p, q) = (edges.get(i)?, edges.get(j)?);
        if let Some(sign) = quick_sign(&p.a, &p.b, &q.a, &q.b) {
            return Some(sign);
        }
        let (x, y, flip) = if i < j { (i, j, 1) } else { (j, i, -1) };
        match self
            .pairs
            .binary_search_by_key(&(x as u32, y as u32), |p| (p.0, p.1))
        {
            Ok(at) => Some(flip * self.pairs[at].2),
            // Outside the angle window yet unsigned by the float filter: only for edges so short
            // that the filter's normal range failed; signed exactly, `p` and `q` in the order
            // asked (no flip).
            Err(_) if self.complete => cross_sign(&p.a, &p.b, &q.a, &q.b),
            Err(_) => None,
        }
    }

    /// How many pairs the table holds.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }
}

/// One primitive wrench as the fast path made it: its contact's edge and `s`, and its ray's
/// `mu` (0 for a frictionless contact) and side.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Ray {
    /// The contact's edge.
    pub edge: usize,
    /// The contact's `s`.
    pub s: f64,
    /// The bits of `mu` (of `0.0` for a frictionless contact): rays compare as the input wrote
    /// them.
    pub mu: u64,
    /// `n + mu t` (true) or `n - mu t`.
    pub plus: bool,
}

impl Ray {
    fn parallel_to(&self, other: &Ray) -> bool {
        self.mu == other.mu && self.plus == other.plus
    }

    /// Whether `other` is of a contact at this one's point: the same edge and `s`, bit for bit.
    fn at_point_of(&self, other: &Ray) -> bool {
        self.edge == other.edge && self.s.to_bits() == other.s.to_bits()
    }

    /// Whether `other` is the same exact wrench: the same ray of a contact at the same point
    /// (two fingers at one point).
    fn same_as(&self, other: &Ray) -> bool {
        self.parallel_to(other) && self.at_point_of(other)
    }
}

/// The triples (bit per number, as the sign tables number them) whose determinants are zero by
/// the rays' structure alone, found from the groups of rays at one point (contacts on the same
/// edge at the same `s`, bit for bit, models and `mu` as they come):
///
/// - those with two of the same exact wrench (two equal columns: the same ray of two fingers
///   at one point, [`Ray::same_as`]), the third anywhere;
/// - those of three rays at one point: three forces through it, so three wrenches
///   `(F, (p - o) x F)` in one plane, the plane of the wrenches through `p`, with or without
///   two equal columns (a frictionless finger at a frictional one's point has none).
///
/// A facet may rest on either and still rule out every small move ([`decide_exact_signs`]'s
/// `exempt`; the proofs are there).
fn structural_zeros(rays: &[Ray]) -> u64 {
    let m = rays.len();
    let all = (1u64 << C3[m]) - 1;
    // Each contact has one `n + mu t` ray (a frictionless one's `n`): without two contacts at
    // one point there is nothing to find.
    let shared = rays
        .iter()
        .enumerate()
        .any(|(j, x)| x.plus && rays[j + 1..].iter().any(|y| y.plus && x.at_point_of(y)));
    if !shared {
        return 0;
    }
    let (mut out, mut grouped) = (0u64, 0u32);
    for (j, x) in rays.iter().enumerate() {
        if grouped >> j & 1 == 1 {
            continue;
        }
        let mut group = 1u32 << j;
        for (k, y) in rays.iter().enumerate().skip(j + 1) {
            group |= u32::from(x.at_point_of(y)) << k;
        }
        grouped |= group;
        // (Bit tricks, not `count_ones`: no popcount instruction in the baseline.)
        let beyond_one = group & (group - 1);
        if beyond_one == 0 {
            continue;
        }
        // Equal wrenches among the group: the triples holding both, the third anywhere.
        let mut left = group;
        while left != 0 {
            let a = left.trailing_zeros() as usize;
            left &= left - 1;
            let mut rest = left;
            while rest != 0 {
                let b = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                if rays[a].same_as(&rays[b]) {
                    let (same, flip) = crate::signs::PAIR_MASKS[a * FIRM_MAX + b];
                    out |= same | flip;
                }
            }
        }
        // Three or more at the point: the triples holding none but them.
        if beyond_one & (beyond_one - 1) != 0 {
            let mut outside = 0;
            for (w, holding) in HOLDING.iter().enumerate().take(m) {
                if group >> w & 1 == 0 {
                    outside |= holding;
                }
            }
            out |= !outside;
        }
    }
    out & all
}

/// The exact sign of `det(W_x, W_y, W_z)` where the module's closed forms give it, from the
/// rays and `cross(e, f)`, the exact sign of `u_e x u_f`.
pub(crate) fn triple_sign(
    x: &Ray,
    y: &Ray,
    z: &Ray,
    cross: &impl Fn(usize, usize) -> Option<i8>,
) -> Option<i8> {
    if !(x.parallel_to(y) && x.parallel_to(z)) {
        return None;
    }
    // The sign of a difference of two floats is the sign of the exact difference.
    let order = |p: f64, q: f64| sign_of(p - q);
    // det(i, j, l) = sign(s_i - s_j) sign(u_i x u_l) for i, j on one edge; the determinant is
    // alternating, so each sharing pair is brought to the front by an even permutation or
    // negated.
    if x.edge == y.edge {
        return Some(order(x.s, y.s) * cross(x.edge, z.edge)?);
    }
    if y.edge == z.edge {
        return Some(order(y.s, z.s) * cross(y.edge, x.edge)?);
    }
    if x.edge == z.edge {
        return Some(-order(x.s, z.s) * cross(x.edge, y.edge)?);
    }
    (cross(x.edge, y.edge)? == 0 && cross(x.edge, z.edge)? == 0).then_some(0)
}

/// The verdict of the fast path's signs with its weak determinants (bits of `weak`) signed
/// exactly: in closed form where the rays are parallel, else by `exact(a, b, c)` (the
/// double-double evaluation on the input with its error bound). `None` unless
/// every weak one is signed, and the signs then decide firmly ([`decide_exact_signs`]:
/// closure, or a facet none of whose determinants is zero; with `closure_only`, any answer but
/// closure `no-closure`, boundary or not); the exact path decides the rest.
fn resolve(
    rays: &[Ray],
    negative: u64,
    weak: u64,
    cross: impl Fn(usize, usize) -> Option<i8>,
    mut exact: impl FnMut(usize, usize, usize) -> Option<i8>,
    closure_only: bool,
) -> Option<Verdict> {
    let m = rays.len();
    if !(4..=FIRM_MAX).contains(&m) {
        return None;
    }
    // (Two equal columns, or three rays at one point: zero, whatever the floats said.)
    let structural = structural_zeros(rays);
    let (mut negative, mut zero) = (negative & !weak & !structural, structural);
    let mut left = weak & !structural;
    while left != 0 {
        let t = left.trailing_zeros() as usize;
        left &= left - 1;
        let (a, b, c) = TRIPLES[t];
        let (a, b, c) = (a as usize, b as usize, c as usize);
        let sign = triple_sign(&rays[a], &rays[b], &rays[c], &cross).or_else(|| exact(a, b, c));
        match sign? {
            0 => zero |= 1 << t,
            s if s < 0 => negative |= 1 << t,
            _ => {}
        }
    }
    decide_exact_signs(m, negative, zero, structural, closure_only)
}

/// [`resolve`] for contacts as the exact arithmetic reads them (each frictional one's rays
/// `n + mu t` then `n - mu t`, a frictionless one's `n`): their rays, and the double-double
/// signs of their wrenches, formed when a determinant first needs them. `None` unless they make
/// the `m` wrenches the signs are of. Every finger on one edge is `no-closure` at once, and the
/// determinants with two of the same wrench (two fingers at one point) are zero without a
/// look. The grasp has no demand (the callers' rows have none, [`crate::hull`] asks only
/// without one).
pub(crate) fn resolve_contacts(
    contacts: &[ContactInput],
    m: usize,
    negative: u64,
    weak: u64,
    cross: impl Fn(usize, usize) -> Option<i8>,
    closure_only: bool,
) -> Option<Verdict> {
    if contacts.len() > 1 && contacts.windows(2).all(|p| p[0].edge == p[1].edge) {
        // Every finger on one edge (no demand here): each contact force has the component 1
        // along the edge's inward normal, whatever the move along it or the rise of `mu`.
        return Some(Verdict::NoClosure);
    }
    let mut rays = [Ray::default(); FIRM_MAX];
    let mut n = 0;
    for c in contacts {
        for side in 0..c.primitives() {
            *rays.get_mut(n)? = Ray {
                edge: c.edge,
                s: c.s,
                mu: c.mu.unwrap_or(0.0).to_bits(),
                plus: side == 0,
            };
            n += 1;
        }
    }
    if n != m {
        return None;
    }
    let mut dd = DdWrenches::of(contacts);
    resolve(
        &rays[..n],
        negative,
        weak,
        cross,
        |a, b, c| dd.det_sign(a, b, c),
        closure_only,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_triples_are_in_the_bit_order() {
        assert_eq!(TRIPLES[0], (0, 1, 2));
        assert_eq!(TRIPLES[1], (0, 1, 3));
        assert_eq!(TRIPLES[3], (1, 2, 3));
        assert_eq!(TRIPLES[TRIPLES.len() - 1], (5, 6, 7));
        // Wrench 0 is in the first triple, not in (1, 2, 3); wrench 7 only from bit 35 on.
        use crate::signs::HOLDING;
        assert_eq!((HOLDING[0] & 1, HOLDING[0] >> 3 & 1), (1, 0));
        assert_eq!(HOLDING[7].trailing_zeros(), 35);
        assert_eq!(HOLDING[7].count_ones(), 21);
    }

    #[test]
    fn the_exact_cross_signs_what_the_floats_cannot() {
        let p = |x: f64, y: f64| Point::new(x, y);
        // Opposite sides of the shipped hexagon: antiparallel within rounding, exactly not.
        let (a, b) = (p(1.0, 0.0), p(0.5000000000000001, 0.8660254037844386));
        let (c, d) = (
            p(-1.0, 1.2e-16),
            p(-0.5000000000000004, -0.8660254037844384),
        );
        assert!(float_cross(&a, &b, &c, &d).is_none());
        let want = {
            use num_rational::BigRational;
            let q = |x: f64| BigRational::from_float(x).unwrap();
            let v = (q(b.x) - q(a.x)) * (q(d.y) - q(c.y)) - (q(b.y) - q(a.y)) * (q(d.x) - q(c.x));
            if v > BigRational::from_integer(0.into()) {
                1
            } else if v < BigRational::from_integer(0.into()) {
                -1
            } else {
                0
            }
        };
        assert_eq!(cross_sign(&a, &b, &c, &d), Some(want));
        assert_ne!(want, 0);
        // Exactly antiparallel: zero; plainly crossing: the float sign.
        assert_eq!(
            cross_sign(&p(0., 0.), &p(2., 0.), &p(3., 1.), &p(1., 1.)),
            Some(0)
        );
        assert_eq!(
            cross_sign(&p(0., 0.), &p(1., 0.), &p(0., 0.), &p(0., 1.)),
            Some(1)
        );
    }

    /// A staircase of 400 axis-parallel edges: no pair is kept (each is signed in closed form),
    /// two horizontal edges cross to exactly zero, a horizontal and a vertical one to the sign
    /// of their product.
    #[test]
    fn axis_parallel_edges_need_no_table() {
        let steps = 100;
        let mut v = vec![[0.0, 0.0]];
        for i in 0..steps {
            let (x, y) = (i as f64, i as f64);
            v.push([x + 1.0, y]);
            v.push([x + 1.0, y + 1.0]);
        }
        let top = steps as f64;
        v.push([0.0, top]);
        let polygon = Polygon::from_coords(&v).unwrap();
        let table = ParallelEdges::new(&polygon);
        assert!(table.is_empty(), "{}", table.len());
        let edges = polygon.edges();
        let horizontal: Vec<usize> = (0..edges.len())
            .filter(|&i| edges[i].a.y == edges[i].b.y)
            .collect();
        let vertical: Vec<usize> = (0..edges.len())
            .filter(|&i| edges[i].a.x == edges[i].b.x)
            .collect();
        assert!(horizontal.len() > 50 && vertical.len() > 50);
        for &h in &horizontal[..10] {
            for &g in &horizontal[..10] {
                assert_eq!(table.sign(&polygon, h, g), Some(0));
            }
            for &u in &vertical[..10] {
                let (e, f) = (&edges[h], &edges[u]);
                let want = (e.b.x - e.a.x) * (f.b.y - f.a.y);
                assert_eq!(
                    table.sign(&polygon, h, u),
                    Some(if want > 0.0 { 1 } else { -1 })
                );
            }
        }
    }
}
