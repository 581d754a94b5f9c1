//! The figure of one grasp.

use super::canvas::{finger_colour, Canvas, Swatch};
use crate::SlideIntervals;
use parry2d_f64::bounding_volume::Aabb;
use polygrasp_closure::{CheckReport, Configuration, Grasp};
use polygrasp_geometry::{Point, Polygon, Vector};
use svg::Document;

/// Draws a grasp: the polygon with its edge numbers, the center, each numbered contact with its
/// inward normal and friction cone (half-angle `atan(mu)`), the normal force focus or the modified
/// one with the normal lines through it, each finger's safe-slide intervals from `slides` (drawn
/// just inside its edge), and the paper's points A to E' where a slide carries them.
pub fn grasp_figure(
    polygon: &Polygon,
    grasp: &Grasp,
    report: &CheckReport,
    slides: &[SlideIntervals],
    title: &str,
) -> Document {
    grasp_figure_of_discs(polygon, grasp, report, slides, title, 0.0)
}

/// [`grasp_figure`] for fingers that are discs of `radius` (0: points): each finger's disc is
/// drawn touching its contact from outside, dashed in the finger's colour, and named in the
/// legend.
pub fn grasp_figure_of_discs(
    polygon: &Polygon,
    grasp: &Grasp,
    report: &CheckReport,
    slides: &[SlideIntervals],
    title: &str,
    radius: f64,
) -> Document {
    let v = polygon.vertices();
    let (mut lo, mut hi) = v
        .iter()
        .fold((v[0], v[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
    let radius = if radius.is_finite() {
        radius.max(0.0)
    } else {
        0.0
    };
    // The discs outside the object stay in the frame.
    for k in grasp.contacts() {
        let centre = k.point - k.normal * radius;
        lo = lo.inf(&(centre - Vector::new(radius, radius)));
        hi = hi.sup(&(centre + Vector::new(radius, radius)));
    }
    let diag = (hi - lo).norm();
    // The object's own extent, before a focus widens the frame.
    let size = hi - lo;
    let focus = report.configuration.and_then(|c| c.focus());
    // Keep a focus in the frame unless it is far away: then the lines toward it stop at the
    // frame's edge and the legend says where it is.
    let focus_shown =
        focus.is_some_and(|f| (f - lo).norm() < 2.5 * diag && (f - hi).norm() < 2.5 * diag);
    if let Some(f) = focus.filter(|_| focus_shown) {
        lo = lo.inf(&f);
        hi = hi.sup(&f);
    }
    let margin = Vector::new(0.16, 0.16) * (hi - lo).norm();
    // Where a line from `from` toward `to` leaves the frame (`to` itself when inside it).
    let frame = Aabb::new(lo - margin * 0.9, hi + margin * 0.9);
    let in_frame = |from: &Point, to: &Point| -> Point {
        let along = to - from;
        let t = frame
            .clip_line_parameters(from, &along)
            .map_or(1.0, |(_, t1)| t1.clamp(0.0, 1.0));
        from + along * t
    };
    let mut c = Canvas::new(lo - margin, hi + margin, 720.0, 56.0, 110.0).in_given_frame(polygon);
    let px = 1.0 / c.scale();

    c.polygon(v, "#f3f3f1", "#333", 1.6);
    let taken: Vec<(usize, f64)> = grasp.contacts().iter().map(|k| (k.edge, k.s)).collect();
    c.edge_labels(polygon, &taken);

    // Safe-slide intervals first, under the contacts.
    for (k, sl) in slides.iter().enumerate() {
        let e = &polygon.edges()[sl.edge];
        // Fingers sharing an edge get their bars at their own depths, side by side, neither
        // drawn over the other.
        let depth = slides[..k].iter().filter(|o| o.edge == sl.edge).count() as f64;
        // Within a thin object's thickness, each finger's at its own depth.
        let (inset, width) = super::canvas::band_inside(depth, 6.0, size.x.min(size.y), px);
        for iv in &sl.intervals {
            let inset = e.normal * inset;
            c.line(
                &(e.point_at(iv.lo) + inset),
                &(e.point_at(iv.hi) + inset),
                finger_colour(sl.finger),
                width,
                "",
            );
        }
        if let Some(paper) = &sl.paper {
            for p in paper.points.iter().filter(|p| (0.0..=1.0).contains(&p.s)) {
                let tick = e.normal * (9.0 * px);
                c.line(&(p.point - tick), &(p.point + tick), "#555", 1.2, "");
                let inside = p.point + e.normal * (20.0 * px);
                c.text(&inside, (0.0, 4.0), p.name, 12.0, "#333", "middle");
            }
        }
    }

    // Normals and cones scale with the drawing, and stay inside a thin object: at most 0.6 of
    // its short side (so a cone from one long side of a 10 x 0.5 bar stops short of the other).
    let len = (0.1 * diag).min(0.6 * size.x.min(size.y) / 1.25);
    let contacts = grasp.contacts();
    if let Some(f) = focus {
        let through: Vec<usize> = match report.configuration {
            Some(Configuration::NormalForceFocus { .. }) => (0..contacts.len()).collect(),
            Some(Configuration::TwoParallel { pair, .. })
            | Some(Configuration::TwoOpposite { pair, .. }) => {
                vec![3 - pair.0 - pair.1]
            }
            _ => vec![],
        };
        let mut exit = None;
        for i in through {
            let end = in_frame(&contacts[i].point, &f);
            c.line(&contacts[i].point, &end, "#777", 1.0, "5 4");
            exit.get_or_insert(end);
        }
        if let Some(Configuration::TwoParallel { pair, .. }) = report.configuration {
            c.line(
                &contacts[pair.0].point,
                &contacts[pair.1].point,
                "#777",
                1.0,
                "2 3",
            );
        }
        let label = match report.configuration {
            Some(Configuration::NormalForceFocus { .. }) => "focus",
            _ => "modified focus",
        };
        if focus_shown {
            c.dot(&f, 4.5, "#ffcc00", "#7a5c00");
            c.text(&f, (8.0, -8.0), label, 12.0, "#7a5c00", "start");
        } else if let Some(end) = exit {
            c.text(
                &end,
                (0.0, -8.0),
                &format!("to the {label}"),
                12.0,
                "#7a5c00",
                "middle",
            );
        }
    }
    for (i, k) in contacts.iter().enumerate() {
        let colour = finger_colour(i);
        if radius > 0.0 {
            c.circle(&(k.point - k.normal * radius), radius, colour, "4 3");
        }
        if let Some(mu) = k.model.mu() {
            let a = mu.atan();
            let d1 = k.normal * a.cos() + k.tangent * a.sin();
            let d2 = k.normal * a.cos() - k.tangent * a.sin();
            c.wedge(&k.point, &d1, &d2, 1.25 * len, colour);
        }
        c.arrow(&k.point, &(k.point + k.normal * len), colour, 2.0, 9.0);
        c.dot(&k.point, 5.0, colour, "#fff");
        let out = k.point - k.normal * (16.0 * px);
        c.text(
            &out,
            (0.0, 5.0),
            &format!("{}", i + 1),
            14.0,
            colour,
            "middle",
        );
    }
    c.dot(&grasp.center(), 3.0, "#fff", "#111");
    c.text(
        &grasp.center(),
        (6.0, 14.0),
        "center",
        11.0,
        "#111",
        "start",
    );

    for (i, k) in contacts.iter().enumerate().take(6) {
        let model = match k.model.mu() {
            Some(mu) => format!(
                "finger {}: frictional, mu = {mu}, cone half-angle {:.1}°",
                i + 1,
                mu.atan().to_degrees()
            ),
            None => format!("finger {}: frictionless (normal force only)", i + 1),
        };
        c.legend(i % 3, i / 3, finger_colour(i), Swatch::Box, &model);
    }
    let mut row = 0;
    if !slides.is_empty() {
        let frictional: Vec<String> = slides
            .iter()
            .filter(|s| s.model.is_frictional() && !s.intervals.is_empty())
            .map(|s| (s.finger + 1).to_string())
            .collect();
        let label = if frictional.is_empty() {
            "exact safe-slide intervals (each finger frictionless while it slides)".to_string()
        } else {
            format!(
                "exact slide intervals (frictionless while sliding; finger {} kept frictional: where it may be placed)",
                frictional.join(", ")
            )
        };
        // The bars are in each finger's colour: the swatch shows finger 1's.
        c.legend(
            3,
            0,
            finger_colour(0),
            Swatch::Line,
            &format!("{label}, in each finger's colour"),
        );
        row = 1;
    }
    if radius > 0.0 {
        c.legend(
            3 + row,
            0,
            finger_colour(0),
            Swatch::Dashed,
            &format!("each finger a disc of radius {radius}, touching its contact from outside"),
        );
        row += 1;
    }
    if focus.is_some() {
        // Which of the two was drawn: the focus of the normal forces, or the modified one of
        // two parallel or opposite normals.
        let what = match report.configuration {
            Some(Configuration::NormalForceFocus { .. }) => "normal force focus (eq. 14)",
            _ => "modified focus (§4)",
        };
        match focus {
            Some(f) if !focus_shown => {
                let at = polygon.given_point(f);
                let line = format!(
                    "{what} off the figure, at ({:.3}, {:.3}): the dashed lines lead to it",
                    at.x, at.y
                );
                c.legend(3 + row, 0, "#777", Swatch::Dashed, &line);
            }
            _ => c.legend(3 + row, 0, "#ffcc00", Swatch::Dot, what),
        }
    }
    let eps = format!(
        "epsilon {:.4} ({})",
        report.epsilon,
        report.metric.name().to_uppercase()
    );
    let class = report
        .configuration
        .map_or(String::new(), |c| format!(", {}", c.name()));
    c.scale_bar(None);
    c.finish(title, &format!("{}, {eps}{class}", report.verdict.as_str()))
}
