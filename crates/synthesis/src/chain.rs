//! Certified bounds of the L1 epsilon over *chains*: every grasp whose finger `i` is anywhere on
//! a run of consecutive edges `C_i` (or, on one edge, anywhere in `[lo, hi]` of it).
//!
//! As in [`crate::bound`], for any unit `u` and any grasp `x`, `epsilon(x) <= max(0, h_x(u))`
//! with `h_x(u) = max_j u . w_j(x)` over its primitive wrenches `w_j = (f, (p - c) x f / rho)`.
//! Over a chain the maximum of `u . w` for one finger is the largest over the chain's edges and
//! the primitive forces `f` of the finger's model on each (`n +- mu t`, constant along an edge)
//! of `u . w` at the edge's two ends (the moment `(p - c) x f` is affine in the edge's `s`, so a
//! linear function of it peaks at an end). So
//!
//! `epsilon(x) <= max(0, max_i M_i(u))`, `M_i(u) = max over e in C_i, f of e, s in {lo, hi} of
//! u . (f, (p_e(s) - c) x f / rho)`,
//!
//! for every grasp of the chain tuple at once, and the bound is the least of these over a set
//! of directions: the supporting planes of the hull of a representative grasp's wrenches (the
//! facets among them, so that the bound shrinks to epsilon as the chains shrink to points), the
//! force plane (`u_z = 0`, where only the forces count: a tuple whose cones leave a half-turn
//! gap is bounded by 0 there) sampled every [`FORCE_DIRECTIONS`]-th of a turn, and `+-z`. A
//! slack of [`crate::bound::SLACK`] covers the rounding. Computing it costs `O(|C_1| + ... +
//! |C_k|)` per direction.

use crate::bound::SLACK;
use polygrasp_closure::epsilon::supporting_planes;
use polygrasp_closure::{ContactModel, Wrench};
use polygrasp_geometry::{Point, Polygon};

/// Directions sampled in the force plane.
pub const FORCE_DIRECTIONS: usize = 16;

/// Where one finger may be: edges of the polygon (consecutive for a useful bound, any for a
/// sound one), each over `[lo, hi]` of its parameter.
#[derive(Debug, Clone, Copy)]
pub struct Chain<'a> {
    /// The edges.
    pub edges: &'a [usize],
    /// The parameter range on each edge (`[0, 1]` for a chain of several).
    pub lo: f64,
    /// See `lo`.
    pub hi: f64,
    /// The finger's contact model.
    pub model: ContactModel,
}

/// The force plane's directions and `+-z`, computed once.
pub(crate) fn fixed_directions() -> &'static [Wrench] {
    static FIXED: std::sync::OnceLock<Vec<Wrench>> = std::sync::OnceLock::new();
    FIXED.get_or_init(|| {
        let mut out: Vec<Wrench> = (0..FORCE_DIRECTIONS)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / FORCE_DIRECTIONS as f64;
                Wrench::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        out.push(Wrench::new(0.0, 0.0, 1.0));
        out.push(Wrench::new(0.0, 0.0, -1.0));
        out
    })
}

/// The directions the bound is taken over: the supporting planes of `representative` (the
/// primitive wrenches of one grasp of the tuple, if one could be placed), the force plane and
/// `+-z`.
pub fn directions(representative: Option<&[Wrench]>) -> Vec<Wrench> {
    let mut out = facet_directions(representative);
    out.extend_from_slice(fixed_directions());
    out
}

/// The normals of the supporting planes of `representative`'s wrenches (none without one): the
/// directions that make the bound tight as the chains shrink, [`directions`] without the fixed
/// ones.
pub fn facet_directions(representative: Option<&[Wrench]>) -> Vec<Wrench> {
    let mut out = Vec::with_capacity(FORCE_DIRECTIONS + 32);
    if let Some(w) = representative {
        supporting_planes(w, |plane| out.push(plane.normal));
    }
    out
}

/// Folds into `h[j]` (by maximum) the largest `u_j . w` over every primitive wrench of a finger
/// anywhere on `chain`, for each direction `u_j`: each wrench formed once, then dotted with every
/// direction.
pub(crate) fn fold_chain(
    polygon: &Polygon,
    center: &Point,
    rho: f64,
    chain: &Chain,
    directions: &[Wrench],
    h: &mut [f64],
) {
    let count = chain.model.num_primitives();
    for &e in chain.edges {
        let edge = &polygon.edges()[e];
        let forces = match chain.model {
            ContactModel::Frictional { mu } => [
                edge.normal + edge.tangent * mu,
                edge.normal - edge.tangent * mu,
            ],
            ContactModel::Frictionless => [edge.normal, edge.normal],
        };
        for s in [chain.lo, chain.hi] {
            let r = edge.point_at(s) - center;
            for f in &forces[..count] {
                let moment = (r.x * f.y - r.y * f.x) / rho;
                for (best, u) in h.iter_mut().zip(directions) {
                    *best = best.max(u.x * f.x + u.y * f.y + u.z * moment);
                }
            }
        }
    }
}

/// A certified upper bound of L1 epsilon over every grasp of the chain tuple, taken over
/// `directions` (see the module's doc).
///
/// ```
/// use polygrasp_closure::ContactModel;
/// use polygrasp_geometry::{Point, Polygon};
/// use polygrasp_synthesis::chain::{chain_bound, directions, Chain};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let c = Point::new(0.5, 0.5);
/// let f = ContactModel::Frictional { mu: 0.5 };
/// // Three fingers on one edge each of three adjacent sides, or all on the bottom edge.
/// let on = |e: &'static [usize]| Chain { edges: e, lo: 0.0, hi: 1.0, model: f };
/// let spread = chain_bound(&square, &c, 0.5f64.sqrt(), &[on(&[0]), on(&[1]), on(&[2])], &directions(None));
/// let bottom = chain_bound(&square, &c, 0.5f64.sqrt(), &[on(&[0]), on(&[0]), on(&[0])], &directions(None));
/// assert!(spread > 0.1 && bottom == 0.0);
/// ```
pub fn chain_bound(
    polygon: &Polygon,
    center: &Point,
    rho: f64,
    chains: &[Chain],
    directions: &[Wrench],
) -> f64 {
    let mut h = vec![f64::NEG_INFINITY; directions.len()];
    for c in chains {
        fold_chain(polygon, center, rho, c, directions, &mut h);
    }
    let upper = h.iter().fold(f64::INFINITY, |m, &x| m.min(x.max(0.0)));
    if upper == 0.0 {
        0.0
    } else {
        upper + SLACK
    }
}

/// The running sum along `domain` (edge numbers, in order) of each edge's *spread*: its length
/// over `rho` plus the turn of its normal from the edge before it in the domain (radians), from
/// 0; entry `j` covers the domain's first `j` edges. What loosens the chain bound is a chain's
/// extent (the moment's range) and the spread of its normals: searches cut chains where this is
/// halved ([`cut`]).
pub fn spread_prefix(polygon: &Polygon, rho: f64, domain: &[usize]) -> Vec<f64> {
    let edges = polygon.edges();
    let mut sum = 0.0;
    let mut out = Vec::with_capacity(domain.len() + 1);
    out.push(0.0);
    for (j, &e) in domain.iter().enumerate() {
        let turn = if j == 0 {
            0.0
        } else {
            let (a, b) = (&edges[domain[j - 1]].normal, &edges[e].normal);
            (a.x * b.y - a.y * b.x).atan2(a.x * b.x + a.y * b.y).abs()
        };
        sum += edges[e].length / rho + turn;
        out.push(sum);
    }
    out
}

/// The spread of the chain `first..end` of the domain (its edges' lengths over rho and the turns
/// inside it, not the turn into its first edge).
pub fn spread(
    prefix: &[f64],
    polygon: &Polygon,
    rho: f64,
    domain: &[usize],
    first: usize,
    end: usize,
) -> f64 {
    prefix[end] - prefix[first + 1] + polygon.edges()[domain[first]].length / rho
}

/// Where to cut the chain `first..end` (at least two edges) in two: the first index whose
/// running spread passes half the chain's, kept inside (`first + 1..end`).
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_synthesis::chain::{cut, spread_prefix};
/// // An L of six edges: the long arms are cut at the corner, not at the middle edge.
/// let l = Polygon::from_coords(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]).unwrap();
/// let prefix = spread_prefix(&l, 2.0, &[0, 1, 2, 3, 4, 5]);
/// assert_eq!(cut(&prefix, 0, 2), 1);
/// assert!((1..6).contains(&cut(&prefix, 0, 6)));
/// ```
pub fn cut(prefix: &[f64], first: usize, end: usize) -> usize {
    let half = 0.5 * (prefix[first + 1] + prefix[end]);
    (first + 1..end)
        .find(|&j| prefix[j + 1] > half)
        .unwrap_or(end - 1)
        .clamp(first + 1, end - 1)
}
