//! SVG figures, drawn with the `svg` crate: a grasp with its cones, normals, focus, safe-slide
//! intervals and the paper's points ([`grasp_figure`]).

mod canvas;
mod grasp;

pub use canvas::{finger_colour, Canvas, Swatch, FINGER_COLOURS};
pub use grasp::grasp_figure;
pub use svg::Document;
