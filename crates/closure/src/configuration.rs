//! The paper's classes of three-contact grasps, decided by the contact normals alone.

use crate::grasp::PlacedContact;
use polygrasp_geometry::{cross, Point, Vector};

/// Two normals are parallel when the sine of their angle is at most this.
pub const PARALLEL_TOL: f64 = 1e-9;

/// Three normal lines are concurrent when the third passes within `CONCURRENT_TOL * rho` of the
/// crossing of the other two, `rho` the grasp's characteristic length.
pub const CONCURRENT_TOL: f64 = 1e-9;

/// The configuration class of a three-contact grasp (fingers numbered from 0 here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Configuration {
    /// No two normals parallel, and the normal lines not concurrent (§3, eqs. 5-12).
    General,
    /// The three normal lines meet in one point, the *normal force focus* (§3, eq. 14).
    NormalForceFocus {
        /// Where they meet.
        focus: Point,
    },
    /// Two normals point the same way (§4.1, eqs. 15-28), e.g. two fingers on one edge.
    TwoParallel {
        /// The two fingers, in increasing order.
        pair: (usize, usize),
        /// The *modified normal force focus*: where the third normal line crosses the line
        /// through the two parallel contacts (`None` if it does not cross it).
        modified_focus: Option<Point>,
    },
    /// Two normals point opposite ways (§4.2, eqs. 29-37).
    TwoOpposite {
        /// The two fingers, in increasing order.
        pair: (usize, usize),
        /// The *modified normal force focus*: where the third normal line crosses the normal
        /// line of the second finger of the pair (the paper's finger 2, eq. 29).
        modified_focus: Option<Point>,
    },
    /// All three normals parallel (§5, eqs. 38-41).
    AllParallel,
}

impl Configuration {
    /// The class of three placed contacts; `None` for any other number of contacts.
    pub fn classify(contacts: &[PlacedContact], rho: f64) -> Option<Configuration> {
        let [c0, c1, c2] = contacts else {
            return None;
        };
        let c = [c0, c1, c2];
        let parallel = |i: usize, j: usize| cross(&c[i].normal, &c[j].normal).abs() <= PARALLEL_TOL;
        let pairs = [(0, 1), (0, 2), (1, 2)];
        let par: Vec<(usize, usize)> = pairs.into_iter().filter(|&(i, j)| parallel(i, j)).collect();
        match par.len() {
            0 => {
                let q = line_crossing(&c[0].point, &c[0].normal, &c[1].point, &c[1].normal)?;
                let off = cross(&c[2].normal, &(q - c[2].point)).abs();
                Some(if off <= CONCURRENT_TOL * rho {
                    Configuration::NormalForceFocus { focus: q }
                } else {
                    Configuration::General
                })
            }
            1 => {
                let (i, j) = par[0];
                let k = 3 - i - j;
                if c[i].normal.dot(&c[j].normal) > 0.0 {
                    let along = c[j].point - c[i].point;
                    let modified_focus = if along.norm() > 0.0 {
                        line_crossing(&c[k].point, &c[k].normal, &c[i].point, &along)
                    } else {
                        None
                    };
                    Some(Configuration::TwoParallel {
                        pair: (i, j),
                        modified_focus,
                    })
                } else {
                    Some(Configuration::TwoOpposite {
                        pair: (i, j),
                        modified_focus: line_crossing(
                            &c[k].point,
                            &c[k].normal,
                            &c[j].point,
                            &c[j].normal,
                        ),
                    })
                }
            }
            _ => Some(Configuration::AllParallel),
        }
    }

    /// The kebab-case name the CLI and JSON use.
    pub fn name(&self) -> &'static str {
        match self {
            Configuration::General => "general",
            Configuration::NormalForceFocus { .. } => "normal-force-focus",
            Configuration::TwoParallel { .. } => "two-parallel",
            Configuration::TwoOpposite { .. } => "two-opposite",
            Configuration::AllParallel => "all-parallel",
        }
    }

    /// The focus (plain or modified) where the class defines one.
    pub fn focus(&self) -> Option<Point> {
        match *self {
            Configuration::NormalForceFocus { focus } => Some(focus),
            Configuration::TwoParallel { modified_focus, .. }
            | Configuration::TwoOpposite { modified_focus, .. } => modified_focus,
            _ => None,
        }
    }
}

/// Where the lines `p + t u` and `q + s v` cross, `None` when parallel.
fn line_crossing(p: &Point, u: &Vector, q: &Point, v: &Vector) -> Option<Point> {
    let denom = cross(u, v);
    if denom.abs() <= PARALLEL_TOL * u.norm() * v.norm() {
        return None;
    }
    let t = cross(&(q - p), v) / denom;
    Some(p + u * t)
}
