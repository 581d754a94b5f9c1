//! SVG figures, drawn with the `svg` crate: a grasp with its cones, normals, focus, safe-slide
//! intervals and the paper's points ([`grasp_figure`]); feasibility maps ([`map_figure`]) and
//! atlases ([`atlas_figure`]); certified regions ([`regions_figure`]); regrasp storyboards
//! ([`plan_figure`]); sampled placements coloured by epsilon ([`samples_figure`]).

mod canvas;
mod grasp;
pub mod layout;
mod map;
mod plan;
mod regions;
mod samples;

pub use canvas::{finger_colour, Canvas, Swatch, FINGER_COLOURS};
pub use grasp::{grasp_figure, grasp_figure_of_discs};
pub use map::{atlas_figure, map_figure, AtlasView, MAX_FIGURE_ROWS};
pub use plan::plan_figure;
pub use regions::regions_figure;
pub use samples::{samples_figure, viridis};
pub use svg::Document;
