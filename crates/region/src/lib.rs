//! Sweeps along polygon edges.
//!
//! - [`slide`](mod@slide): the exact slide intervals of one finger while the others stay put: the set of
//!   `s` on its edge where the grasp has closure, a finite union of open intervals found from the
//!   roots of the affine determinants (DESIGN §3, "the key fact"), with no sampling;
//! - [`sweep`]: the closure set of one finger, the core every sweep shares;
//! - [`certify`]: certified independent contact regions, grown maximal from a seed ([`combination`]:
//!   the determinants' positive combinations its witnesses may be); [`decide`]:
//!   whether every grasp of a box has closure, by the corner certificate on a cover, or a grasp
//!   of it without;
//! - [`map`]: feasibility maps over two fingers' positions, rows exact; [`atlas`](mod@atlas): the
//!   atlas of a polygon's triples of [`features`] (runs of edges whose normal turns little; one
//!   edge each on the paper's polygons);
//! - [`segments`]: the paper's points A to E' and segments AE, E'C', AC, BD, BC of §4.1, to set
//!   beside the exact intervals;
//! - [`terms`]: the paper's one-internal-force regions (§3, §4.1, §4.2, (37), §5) as exact
//!   intervals;
//! - [`plan`](mod@plan): regrasp plans, shortest in moves then swept length, over the exact
//!   slide sets, two-finger holds and closure sets;
//! - [`reach`]: fingers with a size (discs clear of the object and of each other) and a contact
//!   spacing, as exact sets of allowed edge parameters; [`set`]: unions of open intervals;
//! - [`svg`]: figures of grasps, drawn with the `svg` crate.

pub mod atlas;
pub mod certify;
pub mod combination;
pub mod decide;
mod error;
pub mod features;
pub mod interrupt;
pub mod map;
#[cfg(feature = "serde")]
mod map_json;
pub mod plan;
pub mod reach;
pub mod segments;
pub mod set;
pub mod slide;
pub mod svg;
pub mod sweep;
pub mod terms;

pub use error::RegionError;
pub use slide::{slide, Interval, SlideIntervals};
