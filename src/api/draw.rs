//! `draw`: the figure of a grasp, its check and, for three fingers, each one's slide intervals.

use super::VerbError;
use crate::closure::{CheckOptions, ContactModel, Grasp};
use crate::geometry::Polygon;
use crate::region::svg::Document;

/// The figure of a grasp: its check, and for three fingers each one's safe-slide intervals
/// (frictionless while sliding, as in the paper).
///
/// ```
/// use polygrasp::closure::{Contact, Grasp};
/// use polygrasp::geometry::Polygon;
/// use polygrasp::api::draw::grasp_figure;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let contacts = [Contact::frictional(0, 0.5, 0.5), Contact::frictional(2, 0.5, 0.5)];
/// let grasp = Grasp::new(&square, None, &contacts).unwrap();
/// let svg = grasp_figure(&square, &grasp, "two fingers").unwrap().to_string();
/// assert!(svg.starts_with("<svg") && svg.contains("two fingers"));
/// ```
pub fn grasp_figure(polygon: &Polygon, grasp: &Grasp, title: &str) -> Result<Document, VerbError> {
    grasp_figure_of_discs(polygon, grasp, title, 0.0)
}

/// [`grasp_figure`] for fingers that are discs of `radius` (0: points), each drawn touching its
/// contact from outside (`best -o` with `--finger-radius`).
///
/// ```
/// use polygrasp::closure::{Contact, Grasp};
/// use polygrasp::geometry::Polygon;
/// use polygrasp::api::draw::grasp_figure_of_discs;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let contacts = [Contact::frictional(0, 0.5, 0.5), Contact::frictional(2, 0.5, 0.5)];
/// let grasp = Grasp::new(&square, None, &contacts).unwrap();
/// let svg = grasp_figure_of_discs(&square, &grasp, "discs", 0.2).unwrap().to_string();
/// assert!(svg.contains("each finger a disc of radius 0.2"));
/// ```
pub fn grasp_figure_of_discs(
    polygon: &Polygon,
    grasp: &Grasp,
    title: &str,
    radius: f64,
) -> Result<Document, VerbError> {
    let report = crate::closure::check(grasp, &CheckOptions::default()).map_err(VerbError::flag)?;
    let slides = if grasp.contacts().len() == 3 {
        (0..3)
            .map(|f| crate::region::slide(grasp, f, ContactModel::Frictionless))
            .collect::<Result<Vec<_>, _>>()
            .map_err(VerbError::flag)?
    } else {
        Vec::new()
    };
    Ok(crate::region::svg::grasp_figure_of_discs(
        polygon, grasp, &report, &slides, title, radius,
    ))
}
