//! The figure of certified regions.

use super::canvas::{finger_colour, Canvas, Swatch};
use crate::certify::Region;
use polygrasp_geometry::{Polygon, Vector};
use svg::Document;

/// Draws a region on its polygon: each finger's certified segment as a thick band just inside
/// its edge, the seed contacts, and a legend with the lengths and the worst-corner epsilon.
pub fn regions_figure<const K: usize>(
    polygon: &Polygon,
    region: &Region<K>,
    title: &str,
) -> Document {
    let v = polygon.vertices();
    let (lo, hi) = v
        .iter()
        .fold((v[0], v[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
    let margin = Vector::new(0.12, 0.12) * (hi - lo).norm();
    let rows = region.segments.len() + 1;
    let mut c = Canvas::new(
        lo - margin,
        hi + margin,
        720.0,
        56.0,
        30.0 + 20.0 * rows as f64,
    )
    .in_given_frame(polygon);
    let px = 1.0 / c.scale();
    c.polygon(v, "#f3f3f1", "#333", 1.6);
    let taken: Vec<(usize, f64)> = region
        .segments
        .iter()
        .zip(region.seed)
        .map(|(g, s)| (g.edge, s))
        .collect();
    c.edge_labels(polygon, &taken);
    let lengths = region.lengths(polygon);
    let size = hi - lo;
    for (i, seg) in region.segments.iter().enumerate() {
        let e = &polygon.edges()[seg.edge];
        // Fingers sharing an edge get their bands at their own depths, within a thin object.
        let depth = region.segments[..i]
            .iter()
            .filter(|o| o.edge == seg.edge)
            .count() as f64;
        let (inset, width) = super::canvas::band_inside(depth, 7.0, size.x.min(size.y), px);
        let inset = e.normal * inset;
        c.band(
            &(e.point_at(seg.lo) + inset),
            &(e.point_at(seg.hi) + inset),
            finger_colour(i),
            width,
        );
        c.dot(&e.point_at(region.seed[i]), 4.5, finger_colour(i), "#fff");
        let out = e.point_at(region.seed[i]) - e.normal * (16.0 * px);
        c.text(
            &out,
            (0.0, 5.0),
            &format!("{}", i + 1),
            14.0,
            finger_colour(i),
            "middle",
        );
        c.legend(
            i,
            0,
            finger_colour(i),
            Swatch::Line,
            &format!(
                "finger {}: edge {}, s {:.4} .. {:.4}, length {:.4}",
                i + 1,
                seg.edge,
                seg.lo,
                seg.hi,
                lengths[i]
            ),
        );
    }
    let k = region.segments.len();
    c.legend(
        k,
        0,
        "#555",
        Swatch::Dot,
        "the seed grasp each segment was grown from (one dot per finger)",
    );
    c.scale_bar(None);
    // Epsilon in four significant digits: a region near its boundary has a tiny one, which
    // four decimals would print as zero.
    c.finish(
        title,
        &format!(
            "certified independent regions: every choice of the {k} contacts holds; L1 epsilon {} at its worst corner",
            significant(region.epsilon_worst_corner)
        ),
    )
}

/// `x` to four significant digits, in plain or scientific notation as fits.
fn significant(x: f64) -> String {
    if x == 0.0 || (1e-3..1e4).contains(&x.abs()) {
        let digits = if x == 0.0 {
            0
        } else {
            (3 - x.abs().log10().floor() as i32).max(0) as usize
        };
        format!("{x:.digits$}")
    } else {
        format!("{x:.3e}")
    }
}
