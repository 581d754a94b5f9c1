//! Deciding a box of grasps: every grasp in it has closure, or one named grasp in it has not.
//!
//! The corner certificate of [`crate::certify`] is sufficient, not necessary: it asks one
//! witness `l` per pair of primitive wrenches for the whole box, while closure at a point only
//! asks one there, and the witness may change across the box. So a box all of whose grasps have
//! closure can be refused, and a tolerance or region grown with that certificate alone stops
//! short of the truth (eight times short on a C-shaped part).
//!
//! [`decide`] splits instead. A pair with a witness on the whole box is proven there (its
//! determinants are multi-affine in the fingers' parameters, so their extremes are at the
//! corners, DESIGN §3); a pair without one is taken to the two halves of the box (split across
//! the finger of longest segment in arc length), and so on, each half asked only the pairs its
//! parent left unproven. The corners of every box split are tested exactly
//! ([`polygrasp_closure::hull::verdict`], exact on its input): a corner without closure is a
//! grasp of the box without closure, which decides the box the other way. What a budget of
//! boxes cannot decide is [`Decision::Unknown`], never a guess.
//!
//! Every grasp of the box has closure when every pair has both signs at every point (the hull
//! test's condition), and the cover proves exactly that: each pair has a witness of each sign on
//! every box of the cover that holds it, and those boxes tile the box.

use crate::certify::{certify_pairs, Setup};
use polygrasp_closure::hull::{self, HULL_TOL};
use std::collections::HashMap;

/// The most corner verdicts a [`Corners`] keeps.
pub const MAX_CORNERS: usize = 1 << 16;

/// The boxes one decision evaluates at most, by default.
pub const DEFAULT_BOXES: usize = 4096;

/// What [`decide`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Decision<const K: usize = 3> {
    /// Every grasp of the box has closure; the cover had this many boxes (1: the corner
    /// certificate of the whole box).
    Holds {
        /// Boxes evaluated (the box itself and every piece of it split off).
        boxes: usize,
    },
    /// This grasp of the box (its edge parameters) has no closure.
    Fails {
        /// The edge parameters of fingers 1 to `K`.
        at: [f64; K],
    },
    /// Neither was proven within the budget.
    Unknown,
}

impl<const K: usize> Decision<K> {
    /// Whether every grasp of the box was proven to have closure.
    pub fn holds(&self) -> bool {
        matches!(self, Decision::Holds { .. })
    }

    /// Whether a grasp of the box without closure was found.
    pub fn fails(&self) -> bool {
        matches!(self, Decision::Fails { .. })
    }
}

/// Decides the box `lo..hi` of edge parameters (fingers 1 to `K` on the setup's edges) within
/// `budget` boxes; see the module's documentation.
///
/// ```
/// use polygrasp_closure::ContactModel;
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::certify::Setup;
/// use polygrasp_region::decide::{decide, Decision, DEFAULT_BOXES};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let setup = Setup { polygon: &square, center: None, edges: [0, 1, 2],
///     models: [ContactModel::Frictional { mu: 0.5 }; 3] };
/// assert!(decide(&setup, [0.4; 3], [0.6; 3], DEFAULT_BOXES).holds());
/// // Fingers 1 and 3 pressing near one corner's end of their opposite sides cannot hold.
/// assert!(decide(&setup, [0.01, 0.4, 0.9], [0.99, 0.6, 0.99], DEFAULT_BOXES).fails());
/// ```
pub fn decide<const K: usize>(
    setup: &Setup<K>,
    lo: [f64; K],
    hi: [f64; K],
    budget: usize,
) -> Decision<K> {
    decide_with(setup, lo, hi, budget, &mut Corners::default())
}

/// The verdicts of the grasps at corners already tested, by their edge parameters' bits: a box's
/// halves share half its corners, and the boxes of one growth share their faces'. At most
/// [`MAX_CORNERS`] are kept.
#[derive(Debug, Default)]
pub struct Corners<const K: usize = 3> {
    known: HashMap<[u64; K], bool>,
}

impl<const K: usize> Corners<K> {
    /// Whether the grasp at `s` has closure, tested once.
    fn closure(&mut self, setup: &Setup<K>, s: &[f64; K]) -> Option<bool> {
        let key = s.map(f64::to_bits);
        if let Some(&known) = self.known.get(&key) {
            return Some(known);
        }
        let closure = hull::has_closure(&setup.grasp(*s)?, HULL_TOL);
        if self.known.len() >= MAX_CORNERS {
            // Bounded memory (about 4 MB): start afresh rather than grow.
            self.known.clear();
        }
        self.known.insert(key, closure);
        Some(closure)
    }
}

/// [`decide`] with corner verdicts kept in `corners` across calls (for the many decisions of one
/// growth, whose boxes share corners).
pub fn decide_with<const K: usize>(
    setup: &Setup<K>,
    lo: [f64; K],
    hi: [f64; K],
    budget: usize,
    corners: &mut Corners<K>,
) -> Decision<K> {
    let lengths: [f64; K] = std::array::from_fn(|i| setup.length(i));
    let mut stack = vec![(lo, hi, u64::MAX)];
    let mut boxes = 0;
    while let Some((l, h, pairs)) = stack.pop() {
        boxes += 1;
        let Some((_, unproven)) = certify_pairs(setup, l, h, pairs) else {
            return Decision::Unknown;
        };
        if unproven == 0 {
            continue;
        }
        if let Some(at) = failing_corner(setup, &l, &h, corners) {
            return Decision::Fails { at };
        }
        let widest = (0..K)
            .max_by(|&a, &b| (lengths[a] * (h[a] - l[a])).total_cmp(&(lengths[b] * (h[b] - l[b]))))
            .expect("at least one finger");
        // A point, or a box too small to split in floating point, that the corners cannot
        // certify (fingers that coincide there, a determinant that vanishes): undecided.
        let mid = 0.5 * (l[widest] + h[widest]);
        if boxes + stack.len() + 2 > budget || !(l[widest] < mid && mid < h[widest]) {
            return Decision::Unknown;
        }
        let (mut h_a, mut l_b) = (h, l);
        h_a[widest] = mid;
        l_b[widest] = mid;
        stack.push((l_b, h, unproven));
        stack.push((l, h_a, unproven));
    }
    Decision::Holds { boxes }
}

/// A corner of the box `lo..hi` whose grasp has no closure, by the exact verdict.
fn failing_corner<const K: usize>(
    setup: &Setup<K>,
    lo: &[f64; K],
    hi: &[f64; K],
    corners: &mut Corners<K>,
) -> Option<[f64; K]> {
    (0..1usize << K).find_map(|corner| {
        let s: [f64; K] =
            std::array::from_fn(|i| if (corner >> i) & 1 == 1 { hi[i] } else { lo[i] });
        (corners.closure(setup, &s) == Some(false)).then_some(s)
    })
}
