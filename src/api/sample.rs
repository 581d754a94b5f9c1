//! `sample`: feasible placements drawn exactly uniformly (by arc length, given closure and the
//! constraints), and their figure. The call itself is the synthesis crate's
//! [`Problem::sample`](crate::synthesis::Problem); the problem is built by [`super::hand`].

use super::hand::{blocked, constraints, hand_words};
use crate::synthesis::Problem;

/// The most placements one `sample` run may ask for.
pub const MAX_SAMPLES: usize = 10_000_000;
/// The most placements drawn in a figure of `sample` (the first ones).
pub const FIGURE_SAMPLES: usize = 20_000;

/// The figure of placements (the first ones, with their epsilons) of a problem.
pub fn samples_figure(
    problem: &Problem,
    placements: &[(Vec<crate::geometry::Point>, f64)],
    name: &str,
    seed: u64,
) -> crate::region::svg::Document {
    let words = hand_words(problem);
    crate::region::svg::samples_figure(
        problem.polygon(),
        placements,
        &blocked(problem),
        &format!(
            "{name}: {} feasible placements of {words}",
            placements.len()
        ),
        &format!(
            "uniform by arc length given closure{}; seed {seed}",
            constraints(problem)
        ),
    )
}
