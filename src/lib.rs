//! polygrasp analyses and plans grasps of planar polygonal objects by two to five fingers, each
//! frictional or frictionless, after "On the Form-Closure of Polygonal Objects with Frictional
//! and Frictionless Contact Models". It decides closure exactly (the paper's *form-closure*,
//! today's *force closure*), measures it, and answers where fingers may go.
//!
//! The crates, re-exported here:
//! - [`geometry`]: simple polygons, validated and counter-clockwise; edges, normals, tangents
//!   (eq. 1), the area centroid, projections onto edges;
//! - [`closure`]: contact models, primitive wrenches, the exact three-valued closure test, the
//!   Ferrari–Canny epsilon, contact forces and the paper's configuration classes;
//! - [`region`]: sweeps along edges: slide intervals, feasibility maps and atlases, certified
//!   regions, regrasp plans, and the figures of all of them;
//! - [`synthesis`]: where the fingers should go: exactly uniform feasible placements, the best
//!   grasp with a certified bound, fingers with a size.
//!
//! **Numbering.** In the library a finger is an index into the grasp's contacts, from 0, in
//! every parameter, result field and error field (`slide(&grasp, 0, ..)`, `Move::finger`,
//! `RegionError::FingerOutOfRange::finger`); everything a person reads counts fingers from 1:
//! the command line, the JSON records ([`api`]), the Python package, every error message and
//! every figure. Edges count from 0 everywhere, in the file's own numbering.
//!
//! [`api`] has the verbs as library calls, one module per verb: a scene and the verb's request
//! in, its record (the command line's `--json` document) out. [`scene`] reads the scene JSON of
//! the command line and the batch format, [`batch`] streams NDJSON scenes through the check,
//! [`arrays`] checks grasps given as arrays on every core, and `figure` (feature `figures`, on
//! with the default `cli`) writes figures as SVG, PNG or PDF. The command line itself is the
//! `polygrasp` binary (`src/cli/`, feature `cli`), a thin face over [`api`].

pub use polygrasp_closure as closure;
pub use polygrasp_geometry as geometry;
pub use polygrasp_region as region;
pub use polygrasp_synthesis as synthesis;

pub mod api;
pub mod arrays;
pub mod batch;
#[cfg(feature = "figures")]
pub mod figure;
#[cfg(feature = "import")]
pub mod import;
pub mod scene;

/// The README's Rust examples, compiled and run as doc-tests (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeExamples;

/// The book's Rust examples (its library and synthesis chapters), compiled and run likewise.
#[cfg(doctest)]
#[doc = include_str!("../docs/src/library.md")]
#[doc = include_str!("../docs/src/synthesis.md")]
pub struct BookExamples;
