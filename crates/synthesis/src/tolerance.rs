//! Position tolerance: how far each finger may be misplaced, along its own edge, before the
//! grasp can fail.
//!
//! For a three-finger grasp, the tolerance is the largest arc length `delta` such that every
//! grasp with each finger anywhere within `delta` of its place on its own edge (clipped to the
//! edge) has closure, or, with a required epsilon `E`, epsilon at least `E`. The box of those
//! grasps is decided as certified regions are (`polygrasp_region::certify`: every determinant is
//! multi-affine in the three `s`, so a sign held at the eight corners holds on the box), and for
//! `E` by the certified lower bound of [`crate::regions::epsilon_range`]. The boxes are nested, so
//! the largest `delta` is found by bisection to [`RESOLUTION`] of the longest edge.
//!
//! The certificate is sufficient, not necessary: at `delta (1 + 1e-2)` it fails by construction,
//! and [`Tolerance::tight`] says whether some corner of that larger box really has no closure
//! (or an epsilon below `E`), in which case the true tolerance is within 1% of `delta`.

use crate::regions::epsilon_range;
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::certify::{certify, Setup, VERTEX_GAP};

/// The bisection's resolution, relative to the longest edge of the grasp.
pub const RESOLUTION: f64 = 1e-6;

/// A certified position tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Tolerance {
    /// The largest certified arc length (object units); 0 when the grasp itself does not hold,
    /// or the certificate covers no box around it.
    pub delta: f64,
    /// Whether a corner of the box `1.01 delta` fails: the true tolerance is then below
    /// `1.01 delta` (at `delta = 0`: whether the grasp itself fails).
    pub tight: bool,
}

/// The tolerance of the three-contact `grasp` on `polygon`: closure everywhere when
/// `min_epsilon` is `None`, else epsilon at least that. `None` when the grasp does not have three
/// contacts.
///
/// ```
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
/// use polygrasp_synthesis::tolerance::position_tolerance;
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = Grasp::new(&square, None, &[Contact::frictional(0, 0.5, 0.5), Contact::frictional(1, 0.5, 0.5),
///     Contact::frictional(2, 0.5, 0.5)]).unwrap();
/// let t = position_tolerance(&square, &g, None).unwrap();
/// assert!(t.delta > 0.1 && t.delta < 0.5);
/// ```
pub fn position_tolerance(
    polygon: &Polygon,
    grasp: &Grasp,
    min_epsilon: Option<f64>,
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
    let boxed = |delta: f64| {
        let lo = [0, 1, 2].map(|i| (s[i] - delta / lengths[i]).max(VERTEX_GAP).min(s[i]));
        let hi = [0, 1, 2].map(|i| (s[i] + delta / lengths[i]).min(1.0 - VERTEX_GAP).max(s[i]));
        (lo, hi)
    };
    let holds = |delta: f64| {
        let (lo, hi) = boxed(delta);
        certify(&setup, lo, hi).is_some()
            && min_epsilon.is_none_or(|e| epsilon_range(&setup, &lo, &hi, Some(e)).0 >= e)
    };
    if !holds(0.0) {
        // Nothing certified. Tight only when the grasp itself fails: a grasp with closure that
        // the certificate cannot cover even at its own place (coincident fingers, whose
        // determinants vanish there) may well hold in a box around it.
        let fails = hull::verdict(grasp, HULL_TOL) != Verdict::Closure
            || min_epsilon.is_some_and(|e| epsilon_l1(grasp) < e);
        return Some(Tolerance {
            delta: 0.0,
            tight: fails,
        });
    }
    let longest = lengths.iter().copied().fold(0.0, f64::max);
    let (mut good, mut bad) = (0.0, longest);
    if holds(bad) {
        good = bad;
    } else {
        while bad - good > RESOLUTION * longest {
            let mid = 0.5 * (good + bad);
            if holds(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
    }
    // Is the certificate also necessary here? A corner of the box 1% larger that fails.
    let (lo, hi) = boxed(good * 1.01);
    let tight = (0..8).any(|corner| {
        let contacts: Vec<Contact> = (0..3)
            .map(|i| Contact {
                edge: setup.edges[i],
                s: if (corner >> i) & 1 == 1 { hi[i] } else { lo[i] },
                model: setup.models[i],
            })
            .collect();
        let Ok(g) = Grasp::new(polygon, setup.center, &contacts) else {
            return false;
        };
        hull::verdict(&g, HULL_TOL) != Verdict::Closure
            || min_epsilon.is_some_and(|e| epsilon_l1(&g) < e)
    });
    Some(Tolerance { delta: good, tight })
}
