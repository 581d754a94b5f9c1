//! polygrasp plans three-fingered grasps of planar polygonal objects whose fingers may be
//! frictional or frictionless, after "On the Form-Closure of Polygonal Objects with Frictional
//! and Frictionless Contact Models". It decides closure exactly (the paper's *form-closure*,
//! today's *force closure*), measures it, and answers where fingers may go.
//!
//! The crates, re-exported here:
//! - [`geometry`]: simple polygons, validated and counter-clockwise; edges, normals, tangents
//!   (eq. 1), the area centroid, projections onto edges;
//! - [`closure`]: contact models, primitive wrenches, the exact three-valued closure test, the
//!   Ferrari–Canny epsilon and the paper's configuration classes;
//! - [`region`]: sweeps along edges;
//! - [`synthesis`]: where the fingers should go: exactly uniform feasible placements, the best
//!   grasp with a certified bound, fingers with a size.
//!
//! **Numbering.** In the library a finger is an index into the grasp's contacts, from 0, in
//! every parameter, result field and error field (`slide(&grasp, 0, ..)`, `Move::finger`,
//! `RegionError::FingerOutOfRange::finger`); everything a person reads counts fingers from 1:
//! the command line, the JSON records ([`report`], [`verb`]), the Python package, every error
//! message and every figure. Edges count from 0 everywhere, in the file's own numbering.
//!
//! [`scene`] reads the scene JSON of the command line and the batch format, [`report`] makes
//! the records the command line prints, [`batch`] streams NDJSON scenes through the check,
//! [`arrays`] checks grasps given as arrays on every core, and `figure` (feature `figures`, on
//! with the default `cli`) writes figures as SVG, PNG or PDF. [`verb`] has the verbs as library
//! calls, scene and options in, the command line's records out.

pub use polygrasp_closure as closure;
pub use polygrasp_geometry as geometry;
pub use polygrasp_region as region;
pub use polygrasp_synthesis as synthesis;

pub mod arrays;
pub mod batch;
#[cfg(feature = "figures")]
pub mod figure;
pub mod report;
pub mod scene;
pub mod verb;

/// The README's Rust examples, compiled and run as doc-tests (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeExamples;
