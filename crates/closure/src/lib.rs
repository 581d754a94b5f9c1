//! Contact models, primitive wrenches and the exact closure test of polygrasp.
//!
//! The paper says *form-closure*; today's literature calls the same property *force closure*:
//! the contact forces the models allow (`a_i > 0`, `|d_i| < mu a_i`, `d_i = 0` when frictionless,
//! eq. 2) can balance any force and moment. This crate says *closure*.
//!
//! - [`model`]: frictional (Coulomb, `mu > 0`) and frictionless point contacts;
//! - [`grasp`]: contacts placed on a polygon, moments about a center (eq. 3);
//! - [`wrench`]: the primitive wrenches `(n ± mu t, r x (n ± mu t) / rho)` of the planar friction
//!   cones, torques divided by the characteristic length `rho`;
//! - [`hull`]: the closure decision on wrenches (DESIGN §3), for any number of contacts, and its
//!   fast path;
//! - [`input`]: the verdict decided exactly on the input as written, `boundary` only exactly
//!   on the boundary (DESIGN §7), with big-integer arithmetic where floats cannot sign;
//! - [`epsilon`]: the Ferrari–Canny quality, L1 and L-inf;
//! - [`configuration`]: the paper's classes of three-contact grasps (general, normal force focus
//!   eq. 14, two parallel §4.1, two opposite §4.2, all parallel §5);
//! - [`paper`]: the paper's own test: the null space of the contact matrix in closed form
//!   (Appendix A) and the squeezing and friction inequalities of eq. (2);
//! - [`forces`]: contact forces that apply a wrench, by the paper's Lemma, and the
//!   minimum-squeeze ones;
//! - [`metrics`]: the volume of the grasp wrench space, the smallest singular value of the
//!   grasp matrix and the isotropy index;
//! - [`task`]: the largest multiple of a task set of wrenches the grasp can apply within its
//!   force bounds;
//! - [`part`]: one polygon, many grasps: the center and `rho` found once, grasps given as
//!   columns of numbers checked with no allocation per grasp;
//! - [`critical`]: the critical coefficient of friction `mu*`, exactly, as a root of the
//!   determinants' cubics in `mu`;
//! - [`check`](mod@check): all of the above for one grasp, as a report.

pub mod check;
pub mod configuration;
pub mod critical;
mod cubic_lanes;
pub mod epsilon;
mod error;
mod exact;
mod expansion;
mod facets;
pub mod forces;
pub mod grasp;
pub mod hull;
pub mod input;
pub mod lanes;
pub mod metrics;
pub mod model;
pub mod paper;
pub mod parallel;
pub mod part;
mod pow2;
mod signs;
pub mod task;
#[cfg(test)]
mod testing;
pub mod wrench;

pub use check::{check, CheckOptions, CheckReport, EpsilonMetric};
pub use configuration::Configuration;
pub use error::ClosureError;
pub use grasp::{Contact, Demand, Grasp, PlacedContact};
pub use hull::Verdict;
pub use model::ContactModel;
pub use polygrasp_geometry as geometry;
pub use wrench::{Wrench, WrenchSet};
