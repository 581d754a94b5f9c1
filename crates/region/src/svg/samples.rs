//! The figure of sampled placements: every contact point of every placement, coloured by the
//! placement's epsilon.

use super::canvas::{Canvas, Swatch};
use crate::Interval;
use polygrasp_geometry::{Point, Polygon, Vector};
use svg::Document;

/// The colour of `t` in `[0, 1]` on the viridis ramp (perceptually uniform, readable in grey
/// and by colour-blind readers), by linear interpolation between five of its stops.
pub fn viridis(t: f64) -> String {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let c: Vec<u8> = (0..3)
        .map(|k| (STOPS[i][k] + f * (STOPS[i + 1][k] - STOPS[i][k])).round() as u8)
        .collect();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// Draws `placements` (each its contact points and its epsilon) on `polygon`, the points
/// coloured by epsilon from 0 to the largest, with a colour bar; `blocked` marks, just outside
/// their edges, the places a finger cannot reach (drawn as such).
pub fn samples_figure(
    polygon: &Polygon,
    placements: &[(Vec<Point>, f64)],
    blocked: &[(usize, Interval)],
    title: &str,
    subtitle: &str,
) -> Document {
    let v = polygon.vertices();
    let (lo, hi) = v
        .iter()
        .fold((v[0], v[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
    let margin = Vector::new(0.08, 0.08) * (hi - lo).norm();
    let mut c = Canvas::new(lo - margin, hi + margin, 720.0, 56.0, 70.0).in_given_frame(polygon);
    let px = 1.0 / c.scale();
    c.polygon(v, "#f3f3f1", "#333", 1.6);
    c.edge_labels(polygon, &[]);
    for (edge, iv) in blocked {
        let e = &polygon.edges()[*edge];
        let out = e.normal * (-4.0 * px);
        c.line(
            &(e.point_at(iv.lo) + out),
            &(e.point_at(iv.hi) + out),
            "#cc79a7",
            4.0,
            "",
        );
    }
    let top = placements
        .iter()
        .map(|p| p.1)
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    // Best last, so that the good placements are on top.
    let mut order: Vec<usize> = (0..placements.len()).collect();
    order.sort_by(|&a, &b| placements[a].1.total_cmp(&placements[b].1).then(a.cmp(&b)));
    for i in order {
        let (points, eps) = &placements[i];
        let colour = viridis(eps / top);
        for p in points {
            c.dot(p, 2.2, &colour, "none");
        }
    }
    // The legend entry only where something is out of reach.
    let reach_row = usize::from(!blocked.is_empty());
    if !blocked.is_empty() {
        c.legend(0, 0, "#cc79a7", Swatch::Line, "out of a finger's reach");
    }
    c.colour_bar(
        0,
        reach_row,
        viridis,
        ("0", &format!("{top:.4}")),
        "epsilon of the placement",
    );
    c.scale_bar(None);
    c.finish(title, subtitle)
}
