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
use crate::RegionError;
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::{Configuration, Contact, ContactModel, Grasp, Wrench};
use polygrasp_geometry::Polygon;

/// An open interval `(lo, hi)` of edge parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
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
}

/// The number of points at which the epsilon range of an interval is sampled.
pub const EPSILON_SAMPLES: usize = 33;

/// Computes where finger `finger` (from 0) may slide along its edge, with `model` while it
/// slides (the paper's sliding finger is frictionless), the other contacts fixed.
pub fn slide(
    polygon: &Polygon,
    grasp: &Grasp,
    finger: usize,
    model: ContactModel,
) -> Result<SlideIntervals, RegionError> {
    let count = grasp.contacts().len();
    if finger >= count {
        return Err(RegionError::FingerOutOfRange {
            finger: finger + 1,
            count,
        });
    }
    let edge = grasp.contacts()[finger].edge;
    let mut g = grasp.with_contact(
        polygon,
        finger,
        &Contact {
            edge,
            s: 0.5,
            model,
        },
    )?;
    let breakpoints = breakpoints(&mut g, finger);

    // Pieces between consecutive breakpoints, each decided at its midpoint.
    let mut cuts = Vec::with_capacity(breakpoints.len() + 2);
    cuts.push(0.0);
    cuts.extend_from_slice(&breakpoints);
    cuts.push(1.0);
    let mut verdict_at = |s: f64| {
        g.move_contact(finger, s);
        hull::verdict(&g, HULL_TOL)
    };
    let mut intervals: Vec<Interval> = Vec::new();
    let mut undecided = Vec::new();
    for w in cuts.windows(2) {
        let piece = Interval { lo: w[0], hi: w[1] };
        match verdict_at(0.5 * (piece.lo + piece.hi)) {
            Verdict::Closure => match intervals.last_mut() {
                // Adjacent closure pieces: one interval unless the root between them is an
                // isolated point without closure.
                Some(last) if last.hi == piece.lo && verdict_at(piece.lo) == Verdict::Closure => {
                    last.hi = piece.hi
                }
                _ => intervals.push(piece),
            },
            Verdict::Boundary => undecided.push(piece),
            Verdict::NoClosure => {}
        }
    }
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
    let paper = match Configuration::classify(grasp.contacts(), grasp.rho()) {
        Some(Configuration::TwoParallel { pair, .. }) if pair.0 != finger && pair.1 != finger => {
            paper_41(grasp.contacts(), pair, finger, polygon.edge(edge)?, model)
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
    })
}

/// The roots in `(0, 1)` of every determinant of three primitive wrenches that involves the
/// moving finger's, sorted and without repeats. Each determinant is affine in `s`, so it is
/// evaluated at `s = 0` and `s = 1` (the edge's ends, as points of its line) and its root is
/// `D0 / (D0 - D1)`.
fn breakpoints(g: &mut Grasp, finger: usize) -> Vec<f64> {
    let offset: usize = g.contacts()[..finger]
        .iter()
        .map(|c| c.model.num_primitives())
        .sum();
    let moving = offset..offset + g.contacts()[finger].model.num_primitives();
    g.move_contact(finger, 0.0);
    let w0 = g.primitive_wrenches();
    g.move_contact(finger, 1.0);
    let w1 = g.primitive_wrenches();
    let (w0, w1) = (w0.as_slice(), w1.as_slice());
    let det = |w: &[Wrench], j: usize, k: usize, l: usize| w[j].cross(&w[k]).dot(&w[l]);
    let m = w0.len();
    let mut roots = Vec::new();
    for j in 0..m {
        for k in j + 1..m {
            for l in k + 1..m {
                if !(moving.contains(&j) || moving.contains(&k) || moving.contains(&l)) {
                    continue;
                }
                let (d0, d1) = (det(w0, j, k, l), det(w1, j, k, l));
                if (d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0) || d0 == d1 {
                    continue;
                }
                let s = d0 / (d0 - d1);
                if s > 0.0 && s < 1.0 {
                    roots.push(s);
                }
            }
        }
    }
    roots.sort_by(f64::total_cmp);
    // Roots of different determinants that agree to rounding are one breakpoint.
    roots.dedup_by(|a, b| (*a - *b).abs() <= 1e-14);
    roots
}
