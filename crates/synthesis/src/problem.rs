//! A synthesis problem: an object, a hand, where each finger may go, and how big the fingers
//! are.

use crate::{Hand, SynthesisError};
use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::{Point, Polygon};
use polygrasp_region::reach::Reach;

/// Where a hand may be placed on an object, and what a placement must satisfy besides closure.
///
/// Each finger ranges over its *domain*: the whole boundary, or one edge per finger
/// ([`on_edges`](Problem::on_edges)). A finger's position is measured by arc length, so the
/// natural measure of placements is the product of the fingers' arc-length measures: the
/// distribution [`sample`](crate::sample()) draws from (conditioned on the constraints) and the
/// space [`best`](crate::best()) searches.
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_synthesis::{Hand, Problem};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let problem = Problem::new(square, None, Hand::parse("FF", Some(0.5)).unwrap())
///     .on_edges(&[0, 2]).unwrap()
///     .with_reach(0.05, 0.1).unwrap();
/// assert_eq!(problem.domain(1), &[2]);
/// assert!((problem.domain_length(0) - 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone)]
pub struct Problem {
    polygon: Polygon,
    center: Point,
    /// The largest distance from the center to a vertex, computed once (`O(n)`), not per grasp.
    rho: f64,
    center_given: bool,
    hand: Hand,
    domains: Vec<Vec<usize>>,
    domain_lengths: Vec<f64>,
    /// Per finger, the running sums of its domain's edge lengths: entry `i` is the arc length
    /// up to the end of `domains[finger][i]`.
    cumulative: Vec<Vec<f64>>,
    reach: Reach,
    min_epsilon: f64,
}

impl Problem {
    /// The hand anywhere on the polygon's boundary, point fingers, moments about `center` (the
    /// area centroid when `None`), no required epsilon.
    pub fn new(polygon: Polygon, center: Option<Point>, hand: Hand) -> Problem {
        let all: Vec<usize> = (0..polygon.num_edges()).collect();
        let cumulative = running(&polygon, &all);
        let perimeter = cumulative.last().copied().unwrap_or(0.0);
        let reach = Reach::points(&polygon);
        let center_given = center.is_some();
        let center = center.unwrap_or_else(|| polygon.centroid());
        Problem {
            rho: polygon.max_radius(&center),
            center,
            center_given,
            domains: vec![all; hand.fingers()],
            domain_lengths: vec![perimeter; hand.fingers()],
            cumulative: vec![cumulative; hand.fingers()],
            polygon,
            hand,
            reach,
            min_epsilon: 0.0,
        }
    }

    /// Each finger on its own edge, `edges[i]` for finger `i + 1`.
    pub fn on_edges(mut self, edges: &[usize]) -> Result<Problem, SynthesisError> {
        if edges.len() != self.hand.fingers() {
            return Err(SynthesisError::EdgeCount {
                fingers: self.hand.fingers(),
                found: edges.len(),
            });
        }
        let count = self.polygon.num_edges();
        if let Some(&edge) = edges.iter().find(|&&e| e >= count) {
            return Err(SynthesisError::Edge { edge, count });
        }
        self.domains = edges.iter().map(|&e| vec![e]).collect();
        self.domain_lengths = edges
            .iter()
            .map(|&e| self.polygon.edges()[e].length)
            .collect();
        self.cumulative = self
            .domains
            .iter()
            .map(|d| running(&self.polygon, d))
            .collect();
        Ok(self)
    }

    /// Disc fingers of `radius` (0: points) whose contacts are at least `spacing` apart (0: no
    /// spacing); see [`Reach`].
    pub fn with_reach(mut self, radius: f64, spacing: f64) -> Result<Problem, SynthesisError> {
        self.reach = Reach::new(&self.polygon, radius, spacing)?;
        Ok(self)
    }

    /// Fingers of the size and spacing of `reach`, built on this problem's polygon (the same
    /// vertices; see [`with_reach`](Problem::with_reach)): a way to share one.
    pub fn with_given_reach(mut self, reach: Reach) -> Problem {
        self.reach = reach;
        self
    }

    /// Only placements whose L1 epsilon is at least `min_epsilon`.
    pub fn with_min_epsilon(mut self, min_epsilon: f64) -> Result<Problem, SynthesisError> {
        if !(min_epsilon.is_finite() && min_epsilon >= 0.0) {
            return Err(SynthesisError::MinEpsilon { value: min_epsilon });
        }
        self.min_epsilon = min_epsilon;
        Ok(self)
    }

    /// The polygon.
    pub fn polygon(&self) -> &Polygon {
        &self.polygon
    }

    /// The center moments are taken about.
    pub fn center(&self) -> Point {
        self.center
    }

    /// Whether the center was given (else it is the area centroid).
    pub fn center_given(&self) -> bool {
        self.center_given
    }

    /// The hand.
    pub fn hand(&self) -> &Hand {
        &self.hand
    }

    /// The edges finger `finger` (from 0) may touch.
    pub fn domain(&self, finger: usize) -> &[usize] {
        &self.domains[finger]
    }

    /// The largest distance from the center to a vertex: the grasps' torque scale.
    pub fn rho(&self) -> f64 {
        self.rho
    }

    /// The total length of finger `finger`'s domain.
    pub fn domain_length(&self, finger: usize) -> f64 {
        self.domain_lengths[finger]
    }

    /// Whether every finger ranges over the whole boundary.
    pub fn anywhere(&self) -> bool {
        self.domains
            .iter()
            .all(|d| d.len() == self.polygon.num_edges())
    }

    /// The finger size and spacing.
    pub fn reach(&self) -> &Reach {
        &self.reach
    }

    /// The required epsilon.
    pub fn min_epsilon(&self) -> f64 {
        self.min_epsilon
    }

    /// The place at arc length `t` along finger `finger`'s domain (`0 <= t < domain_length`),
    /// found by bisection of the running lengths (`O(log n)`), or `None` for the null event of a
    /// vertex.
    pub fn locate(&self, finger: usize, t: f64) -> Option<(usize, f64)> {
        let cumulative = &self.cumulative[finger];
        let i = cumulative.partition_point(|&c| c <= t);
        let &e = self.domains[finger].get(i)?;
        let start = if i == 0 { 0.0 } else { cumulative[i - 1] };
        let s = (t - start) / self.polygon.edges()[e].length;
        (s > 0.0 && s < 1.0).then_some((e, s))
    }

    /// The contacts of the hand at `places` (edge and `s` per finger, finger 1 first).
    pub fn contacts(&self, places: &[(usize, f64)]) -> Vec<Contact> {
        places
            .iter()
            .zip(self.hand.models())
            .map(|(&(edge, s), &model)| Contact { edge, s, model })
            .collect()
    }

    /// The grasp of the hand at `places`, or `None` when a place is not strictly inside its edge.
    pub fn grasp(&self, places: &[(usize, f64)]) -> Option<Grasp> {
        Grasp::in_frame(&self.polygon, self.center, self.rho, &self.contacts(places)).ok()
    }
}

/// The running sums of the edges' lengths.
fn running(polygon: &Polygon, edges: &[usize]) -> Vec<f64> {
    let mut sum = 0.0;
    edges
        .iter()
        .map(|&e| {
            sum += polygon.edges()[e].length;
            sum
        })
        .collect()
}
