//! The chain bound of [`crate::chain`] at a cost independent of the chains' lengths: a segment
//! tree over the edges holding, for each of a fixed set of directions `u`, the largest `u . w`
//! over the primitive wrenches a finger can have on the edges below each node.
//!
//! [`chain_bound`] loops over every edge of every chain, for every
//! direction: on a part of 10,000 edges the first nodes of a search (chains of thousands of edges)
//! cost milliseconds each, and the profile of `regions` with five fingers had 95% of its time
//! there. Here a chain's largest `u . w` for each fixed direction is the largest over the
//! `O(log n)` tree nodes that cover it, the same number (a maximum of maxima), so the bound over
//! the fixed directions costs `O(k D log n)` for `k` fingers and `D` directions. The fixed
//! directions are the force plane's of [`crate::chain::directions`], `+-z`, and rings at
//! elevations of 22.5, 45 and 67.5 degrees either side ([`FIXED_DIRECTIONS`] in all). The
//! representative grasp's facet normals (what makes the bound tight as chains shrink) are still
//! taken by the direct loop, when the chains hold at most [`DIRECT_EDGES`] edges in all: the
//! bound is the least over both sets of directions, each sound, so it is sound.

use crate::bound::SLACK;
use crate::chain::{chain_bound, Chain, FORCE_DIRECTIONS};
use polygrasp_closure::{ContactModel, Wrench};
use polygrasp_geometry::{Point, Polygon};

/// Azimuths of each tilted ring of directions.
const RING: usize = 12;
/// Elevations of the tilted rings, in degrees, each taken up and down.
const ELEVATIONS: [f64; 3] = [22.5, 45.0, 67.5];
/// The number of fixed directions: the force plane's, `+-z`, and the tilted rings.
pub const FIXED_DIRECTIONS: usize = FORCE_DIRECTIONS + 2 + 2 * ELEVATIONS.len() * RING;
/// Below this many edges in all the chains, the representative's facet normals are also taken
/// (by the direct loop of [`chain_bound`]).
pub const DIRECT_EDGES: usize = 256;
/// The most bytes the trees may take; beyond, the bound is the direct loop's alone.
pub const MAX_BYTES: usize = 256 << 20;

/// The fixed directions, unit vectors: the chain bound's own ([`crate::chain::directions`] without
/// a representative), then the tilted rings.
fn fixed_directions() -> Vec<Wrench> {
    let mut out = Vec::with_capacity(FIXED_DIRECTIONS);
    out.extend_from_slice(crate::chain::fixed_directions());
    for elevation in ELEVATIONS {
        let (z, r) = (elevation.to_radians().sin(), elevation.to_radians().cos());
        for k in 0..RING {
            // Each ring turned half a step from the last, to spread the directions.
            let a =
                std::f64::consts::TAU * (k as f64 + 0.5 * (elevation / 22.5 - 1.0)) / RING as f64;
            out.push(Wrench::new(r * a.cos(), r * a.sin(), z));
            out.push(Wrench::new(r * a.cos(), r * a.sin(), -z));
        }
    }
    out
}

/// The segment trees of one polygon, center and torque scale, one per contact model.
#[derive(Debug, Clone)]
pub struct ChainIndex {
    n: usize,
    directions: Vec<Wrench>,
    /// Per model: `2 n` nodes of `D` maxima (node 1 the root, leaves at `n..2n`).
    trees: Vec<(ContactModel, Vec<f64>)>,
}

impl ChainIndex {
    /// The trees for `models` (duplicates kept once); `None` when they would take more than
    /// [`MAX_BYTES`].
    pub fn new(
        polygon: &Polygon,
        center: &Point,
        rho: f64,
        models: &[ContactModel],
    ) -> Option<ChainIndex> {
        let n = polygon.num_edges();
        let directions = fixed_directions();
        let d = directions.len();
        let mut distinct: Vec<ContactModel> = Vec::new();
        for m in models {
            if !distinct.contains(m) {
                distinct.push(*m);
            }
        }
        let bytes = distinct.len().checked_mul(2 * n * d * 8)?;
        if bytes > MAX_BYTES {
            return None;
        }
        let trees = distinct
            .into_iter()
            .map(|model| {
                let mut tree = vec![f64::NEG_INFINITY; 2 * n * d];
                for e in 0..n {
                    let leaf = &mut tree[(n + e) * d..(n + e + 1) * d];
                    let one = [e];
                    let chain = Chain {
                        edges: &one,
                        lo: 0.0,
                        hi: 1.0,
                        model,
                    };
                    crate::chain::fold_chain(polygon, center, rho, &chain, &directions, leaf);
                }
                for node in (1..n).rev() {
                    for j in 0..d {
                        let v = tree[2 * node * d + j].max(tree[(2 * node + 1) * d + j]);
                        tree[node * d + j] = v;
                    }
                }
                (model, tree)
            })
            .collect();
        Some(ChainIndex {
            n,
            directions,
            trees,
        })
    }

    /// The fixed directions, in the order of [`support`](ChainIndex::support).
    pub fn directions(&self) -> &[Wrench] {
        &self.directions
    }

    /// The largest `u . w` over every primitive wrench of a finger of `model` anywhere on the
    /// edges `first..end`, for each fixed direction `u`; `None` when the model has no tree.
    pub fn support(&self, model: ContactModel, first: usize, end: usize) -> Option<Vec<f64>> {
        let mut acc = vec![f64::NEG_INFINITY; self.directions.len()];
        (first < end && end <= self.n && self.fold(model, first, end, &mut acc)).then_some(acc)
    }

    /// The largest `u . w` for each fixed direction over the edges `first..end`, folded into
    /// `acc` by maximum; `false` when the model has no tree.
    fn fold(&self, model: ContactModel, first: usize, end: usize, acc: &mut [f64]) -> bool {
        let Some((_, tree)) = self.trees.iter().find(|(m, _)| *m == model) else {
            return false;
        };
        let d = self.directions.len();
        let mut take = |node: usize| {
            for (a, v) in acc.iter_mut().zip(&tree[node * d..(node + 1) * d]) {
                *a = a.max(*v);
            }
        };
        let (mut l, mut r) = (first + self.n, end + self.n);
        while l < r {
            if l & 1 == 1 {
                take(l);
                l += 1;
            }
            if r & 1 == 1 {
                r -= 1;
                take(r);
            }
            l >>= 1;
            r >>= 1;
        }
        true
    }

    /// A certified upper bound of L1 epsilon over every grasp of the chain tuple: the least of
    /// the fixed directions' bound (from the trees, for chains of consecutive edges over their
    /// whole parameter range) and, when the chains are short or not of that form, the direct
    /// bound over `facets` (the representative's facet normals,
    /// [`crate::chain::facet_directions`]; with the chain bound's fixed directions added where
    /// the chains are not of that form, the trees then not answering for them).
    ///
    /// ```
    /// use polygrasp_closure::ContactModel;
    /// use polygrasp_geometry::{Point, Polygon};
    /// use polygrasp_synthesis::chain::{chain_bound, directions, Chain};
    /// use polygrasp_synthesis::chain_index::ChainIndex;
    /// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let (c, rho) = (Point::new(0.5, 0.5), 0.5f64.sqrt());
    /// let f = ContactModel::Frictional { mu: 0.5 };
    /// let index = ChainIndex::new(&square, &c, rho, &[f]).unwrap();
    /// let on = |e: &'static [usize]| Chain { edges: e, lo: 0.0, hi: 1.0, model: f };
    /// let chains = [on(&[0, 1]), on(&[1, 2]), on(&[2, 3])];
    /// let fast = index.bound(&square, &c, rho, &chains, &directions(None));
    /// // Sound like the direct bound, and never looser than it over the same directions.
    /// assert!(fast > 0.0 && fast <= chain_bound(&square, &c, rho, &chains, &directions(None)));
    /// ```
    pub fn bound(
        &self,
        polygon: &Polygon,
        center: &Point,
        rho: f64,
        chains: &[Chain],
        facets: &[Wrench],
    ) -> f64 {
        let d = self.directions.len();
        let mut acc = vec![f64::NEG_INFINITY; d];
        let total: usize = chains.iter().map(|c| c.edges.len()).sum();
        let indexed = chains.iter().all(|c| {
            let (Some(&first), Some(&last)) = (c.edges.first(), c.edges.last()) else {
                return false;
            };
            c.lo == 0.0
                && c.hi == 1.0
                && last < self.n
                && last + 1 - first == c.edges.len()
                && self.fold(c.model, first, last + 1, &mut acc)
        });
        let fixed = if indexed {
            acc.iter().fold(f64::INFINITY, |m, &h| m.min(h.max(0.0))) + SLACK
        } else {
            f64::INFINITY
        };
        if fixed <= SLACK {
            return 0.0;
        }
        if !indexed {
            let mut all = facets.to_vec();
            all.extend_from_slice(crate::chain::fixed_directions());
            chain_bound(polygon, center, rho, chains, &all)
        } else if total <= DIRECT_EDGES {
            // The chain bound's fixed directions are among the trees' (the same maxima): only
            // the facet normals are left to the direct loop.
            fixed.min(chain_bound(polygon, center, rho, chains, facets))
        } else {
            fixed
        }
    }
}

/// The certified bound of a chain tuple ([`crate::chain`]), from the trees when there are some,
/// else by the direct loop, over the facet normals of `representative` (the primitive wrenches of
/// one grasp of the tuple, when one could be placed) and the fixed directions.
pub fn tuple_bound(
    index: Option<&ChainIndex>,
    polygon: &Polygon,
    center: &Point,
    rho: f64,
    chains: &[Chain],
    representative: Option<&[Wrench]>,
) -> f64 {
    let facets = crate::chain::facet_directions(representative);
    match index {
        Some(index) => index.bound(polygon, center, rho, chains, &facets),
        None => {
            let mut all = facets;
            all.extend_from_slice(crate::chain::fixed_directions());
            chain_bound(polygon, center, rho, chains, &all)
        }
    }
}
