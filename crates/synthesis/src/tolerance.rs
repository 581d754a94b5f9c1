//! Position tolerance: how far each finger may be misplaced, along its own edge, before the
//! grasp can fail.
//!
//! For a three-finger grasp, the tolerance is the largest arc length `delta` such that every
//! grasp with each finger anywhere within `delta` of its place on its own edge (clipped to the
//! edge, or to the edge less a margin at each end) has closure, or, with a required epsilon `E`,
//! epsilon at least `E`. Each cube of those grasps is decided exactly for closure
//! ([`polygrasp_region::decide`]: the corner certificate on a cover of the cube, or a grasp of
//! it without closure), and for `E` by the certified cover of [`crate::regions::epsilon_range`]
//! (a lower bound at least `E`, or a grasp below it). The cubes are nested, so the largest
//! `delta` is found by bisection to [`RESOLUTION`] of the longest edge.
//!
//! Both ends are reported: `delta`, certified, and `upper`, the smallest cube found to hold a
//! grasp that fails (the true tolerance is below it). Only a cube neither proven nor refuted
//! within the decision's budget can separate them by more than the resolution.

use crate::regions::epsilon_at_least;
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::Grasp;
use polygrasp_geometry::Polygon;
use polygrasp_region::certify::{Setup, VERTEX_GAP};
use polygrasp_region::decide::{decide, Decision, DEFAULT_BOXES};

/// The bisection's resolution, relative to the longest edge of the grasp.
pub const RESOLUTION: f64 = 1e-6;

/// A certified position tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Tolerance {
    /// The largest certified arc length (object units); 0 when the grasp itself does not hold,
    /// or no cube around it could be proven.
    pub delta: f64,
    /// The smallest arc length at which a grasp within it was found to fail (no closure, or an
    /// epsilon below the one required): the true tolerance is below it. `None` when no cube up
    /// to the longest edge was refuted.
    pub upper: Option<f64>,
    /// A grasp without closure in the cube of `upper` (edge parameters of fingers 1 to 3), when
    /// that is what failed there (`None` for an epsilon below the one required).
    pub counterexample: Option<[f64; 3]>,
    /// Whether `upper` is within 1% above `delta` (at `delta = 0`: whether the grasp itself
    /// fails).
    pub tight: bool,
}

/// The tolerance of the three-contact `grasp` on `polygon`: closure everywhere when
/// `min_epsilon` is `None`, else epsilon at least that. `None` when the grasp does not have three
/// contacts. No cube reaches within `edge_margin` (arc length) of a vertex, beyond the grasp's own
/// places.
///
/// ```
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
/// use polygrasp_synthesis::tolerance::position_tolerance;
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.5, 0.5), Contact::frictional(1, 0.5, 0.5),
///     Contact::frictional(2, 0.5, 0.5)]).unwrap();
/// let t = position_tolerance(&square, &g, None, 0.0).unwrap();
/// assert!(t.delta > 0.1 && t.delta < 0.5);
/// ```
pub fn position_tolerance(
    polygon: &Polygon,
    grasp: &Grasp,
    min_epsilon: Option<f64>,
    edge_margin: f64,
) -> Option<Tolerance> {
    let c = grasp.contacts();
    if c.len() != 3 {
        return None;
    }
    let setup = Setup {
        polygon,
        center: Some(grasp.center()),
        edges: [c[0].edge, c[1].edge, c[2].edge],
        models: [c[0].model, c[1].model, c[2].model],
    };
    let s = [c[0].s, c[1].s, c[2].s];
    let lengths = setup.edges.map(|e| polygon.edges()[e].length);
    let gap = lengths.map(|l| (edge_margin / l).max(VERTEX_GAP));
    let boxed = |delta: f64| {
        let lo = [0, 1, 2].map(|i| (s[i] - delta / lengths[i]).max(gap[i]).min(s[i]));
        let hi = [0, 1, 2].map(|i| (s[i] + delta / lengths[i]).min(1.0 - gap[i]).max(s[i]));
        (lo, hi)
    };
    // Some(Ok(())): every grasp of the cube holds; Some(Err(at)): one was found that fails
    // (`at` the grasp without closure, if that is the failure).
    let decided = |delta: f64| -> Option<Result<(), Option<[f64; 3]>>> {
        let (lo, hi) = boxed(delta);
        match decide(&setup, lo, hi, DEFAULT_BOXES) {
            Decision::Holds { .. } => {}
            Decision::Fails { at } => return Some(Err(Some(at))),
            Decision::Unknown => return None,
        }
        let Some(e) = min_epsilon else {
            return Some(Ok(()));
        };
        epsilon_at_least(&setup, &lo, &hi, e).map(|holds| if holds { Ok(()) } else { Err(None) })
    };
    if decided(0.0) != Some(Ok(())) {
        // Nothing certified. Tight only when the grasp itself fails: a grasp with closure that
        // no cover can prove at its own place (coincident fingers, whose determinants vanish
        // there) may well hold in a cube around it.
        let no_closure = hull::verdict(grasp, HULL_TOL) != Verdict::Closure;
        let fails = no_closure || min_epsilon.is_some_and(|e| epsilon_l1(grasp) < e);
        return Some(Tolerance {
            delta: 0.0,
            upper: fails.then_some(0.0),
            counterexample: no_closure.then_some(s),
            tight: fails,
        });
    }
    let longest = lengths.iter().copied().fold(0.0, f64::max);
    let (mut good, mut bad) = (0.0, longest);
    let mut upper: Option<f64> = None;
    let mut counterexample = None;
    let mut refute = |delta: f64, d: Option<Result<(), Option<[f64; 3]>>>| {
        if let Some(Err(at)) = d {
            if upper.is_none_or(|u| delta < u) {
                upper = Some(delta);
                counterexample = at;
            }
        }
    };
    let at_longest = decided(bad);
    refute(bad, at_longest);
    if at_longest == Some(Ok(())) {
        good = bad;
    } else {
        while bad - good > RESOLUTION * longest {
            let mid = 0.5 * (good + bad);
            let d = decided(mid);
            refute(mid, d);
            if d == Some(Ok(())) {
                good = mid;
            } else {
                bad = mid;
            }
        }
    }
    Some(Tolerance {
        delta: good,
        upper,
        counterexample,
        tight: upper.is_some_and(|u| u <= 1.01 * good),
    })
}
