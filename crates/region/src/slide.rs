//! Exact slide intervals: hold all fingers but one, move that one along its edge.
//!
//! On an edge the force rows of a contact's primitive wrenches are constant and its moment is
//! affine in its own `s`: for `p(s) = a + s (b - a)`, `d/ds (r x f) = (b - a) x f`, and since
//! `b - a = L t` and `t x (n ± mu t) = t x n = 1`, both cone edges of a frictional contact move by
//! the same `(0, 0, L / rho)` per unit `s`. Every 3x3 determinant of primitive wrenches is then
//! affine in `s` (the term in `s^2` pairs two equal columns), and the closure verdict, a function
//! of their signs only, can change only at their roots. So the closure set is found exactly: the
//! roots in `(0, 1)` of the determinants that involve the moving finger, then one exact test
//! between consecutive roots (and at a root between two closure pieces, which may be an isolated
//! point without closure). No sampling.

use crate::segments::{paper_41, Paper41};
use crate::sweep::{ClosureSet, Sweeper};
use crate::terms::{term_regions, TermRegion};
use crate::RegionError;
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Configuration, ContactModel, Grasp};
use polygrasp_geometry::Edge;

/// An open interval `(lo, hi)` of edge parameters; in JSON (feature `serde`) `[lo, hi]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

#[cfg(feature = "serde")]
impl serde::Serialize for Interval {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        [self.lo, self.hi].serialize(serializer)
    }
}

impl Interval {
    /// `hi - lo`.
    pub fn width(&self) -> f64 {
        self.hi - self.lo
    }

    /// Whether `s` is strictly inside.
    pub fn contains(&self, s: f64) -> bool {
        s > self.lo && s < self.hi
    }
}

/// Where one finger may slide.
#[derive(Debug, Clone, PartialEq)]
pub struct SlideIntervals {
    /// The finger, from 0.
    pub finger: usize,
    /// Its edge.
    pub edge: usize,
    /// The model it has while it slides.
    pub model: ContactModel,
    /// The open intervals of `s` with closure, in increasing order.
    pub intervals: Vec<Interval>,
    /// Every root in `(0, 1)` of a determinant involving the finger, sorted: the only places the
    /// verdict may change.
    pub breakpoints: Vec<f64>,
    /// For each interval, the smallest and largest L1 epsilon over it, from
    /// [`EPSILON_SAMPLES`] evenly spaced points including its ends (epsilon is not affine, so
    /// these are sampled; the intervals themselves are exact).
    pub epsilon_range: Vec<(f64, f64)>,
    /// Pieces between breakpoints whose midpoint was `boundary` (a degenerate, identically
    /// near-zero determinant): neither counted as closure nor silently dropped.
    pub undecided: Vec<Interval>,
    /// The paper's §4.1 points and segments, when the other two fingers lie on one edge with
    /// parallel normals and this finger is the third.
    pub paper: Option<Paper41>,
    /// The paper's one-internal-force regions in any configuration (§3, §4.1, §4.2, (37), §5).
    pub terms: Vec<TermRegion>,
}

/// The number of points at which the epsilon range of an interval is sampled.
pub const EPSILON_SAMPLES: usize = 33;

/// Computes where finger `finger` (an index, from 0) may slide along its edge, with `model`
/// while it slides (the paper's sliding finger is frictionless), the other contacts fixed. The
/// grasp knows its contacts' edges, so no polygon is needed.
pub fn slide(
    grasp: &Grasp,
    finger: usize,
    model: ContactModel,
) -> Result<SlideIntervals, RegionError> {
    let count = grasp.contacts().len();
    if finger >= count {
        return Err(RegionError::FingerOutOfRange { finger, count });
    }
    let placed = &grasp.contacts()[finger];
    let edge = placed.edge;
    let edge_line = Edge::new(placed.edge_start, placed.edge_end);
    let mut g = grasp.with_model(finger, model)?;
    // The sweep starts from the middle of the edge, wherever the finger is.
    g.move_contact(finger, 0.5);
    let ClosureSet {
        intervals,
        breakpoints,
        undecided,
    } = Sweeper::new().closure_set(&mut g, finger);
    let epsilon_range = intervals
        .iter()
        .map(|iv| {
            (0..EPSILON_SAMPLES)
                .map(|i| {
                    let t = i as f64 / (EPSILON_SAMPLES - 1) as f64;
                    // The edge's own ends are vertices: stay a hair inside.
                    let s = (iv.lo + t * iv.width()).clamp(1e-12, 1.0 - 1e-12);
                    g.move_contact(finger, s);
                    epsilon_l1(&g)
                })
                .fold((f64::INFINITY, 0.0f64), |(lo, hi), e| {
                    (lo.min(e), hi.max(e))
                })
        })
        .collect();
    let class = Configuration::classify(grasp.contacts(), grasp.rho());
    let terms = term_regions(
        &g,
        finger,
        matches!(class, Some(Configuration::AllParallel)),
    );
    let paper = match class {
        Some(Configuration::TwoParallel { pair, .. }) if pair.0 != finger && pair.1 != finger => {
            paper_41(grasp.contacts(), pair, finger, &edge_line, model)
        }
        _ => None,
    };
    Ok(SlideIntervals {
        finger,
        edge,
        model,
        intervals,
        breakpoints,
        epsilon_range,
        undecided,
        paper,
        terms,
    })
}
