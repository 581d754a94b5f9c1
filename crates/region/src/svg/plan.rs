//! The storyboard of a regrasp plan: one panel for the start, then one per move.

use super::canvas::{band_inside, finger_colour, Canvas, Swatch};
use crate::plan::{MoveKind, Plan, Problem, Stop};
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, ContactModel, Demand, Grasp};
use polygrasp_geometry::{Point, Polygon, Vector};
use svg::Document;

/// Panels per row.
const COLUMNS: usize = 4;

/// Draws the `plan` of `problem`: the start, then each move in its own panel with the moving
/// finger and what it sweeps highlighted (a slide's segment as a thick band with an arrow, a lift
/// as a hollow finger and an arrow off the edge, a place as a dashed jump to the new contact).
/// Every finger on the object carries its friction cone (frictional ones), the goal's places
/// are small grey rings, and each caption gives the L1 epsilon of the grasp after the move (for
/// a lift, of the fingers left holding). The subtitle says what every instant keeps: closure,
/// or the `demand`ed wrench when one was asked for (as the user gave it).
pub fn plan_figure<const K: usize>(
    problem: &Problem<K>,
    plan: &Plan<K>,
    title: &str,
    demand: Option<&Demand>,
) -> Document {
    let polygon = problem.polygon;
    let goal = &problem.goal;
    let v = polygon.vertices();
    let (lo, hi) = v
        .iter()
        .fold((v[0], v[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
    let size = hi - lo;
    let pad = 0.22 * size.x.max(size.y);
    let cell = Vector::new(size.x + 2.0 * pad, size.y + 3.0 * pad);
    let panels = plan.moves.len() + 1;
    let cols = panels.min(COLUMNS);
    let rows = panels.div_ceil(COLUMNS);
    let world_lo = Point::new(lo.x - pad, hi.y + pad - rows as f64 * cell.y);
    let world_hi = Point::new(lo.x - pad + cols as f64 * cell.x, hi.y + pad);
    let mut c = Canvas::new(world_lo, world_hi, 260.0 * cols as f64, 56.0, 70.0)
        .in_given_frame_panels(polygon, cell.x);
    let px = 1.0 / c.scale();
    // Cones as long as the figure allows, and never across a thin object.
    let thickness = size.x.min(size.y);
    let cone_length = (22.0 * px).min(0.4 * thickness);
    let point = |s: &Stop| polygon.edges()[s.edge].point_at(s.s);
    for panel in 0..panels {
        let shift = Vector::new(
            (panel % COLUMNS) as f64 * cell.x,
            -((panel / COLUMNS) as f64) * cell.y,
        );
        c.set_panel(shift);
        let at = |p: Point| p + shift;
        let moved: Vec<Point> = v.iter().map(|p| at(*p)).collect();
        c.polygon(&moved, "#f3f3f1", "#333", 1.4);
        for g in goal {
            c.dot(&at(point(g)), 5.5, "none", "#999");
        }
        let before = plan.states[panel.saturating_sub(1)];
        let step = panel.checked_sub(1).map(|k| plan.moves[k]);
        // Edge labels: every edge on the start, the edges its caption names on a move.
        let after = plan.states[panel];
        let taken: Vec<(usize, f64)> = before
            .iter()
            .chain(after.iter())
            .chain(goal.iter())
            .map(|s| (s.edge, s.s))
            .collect();
        c.edge_labels_of(polygon, &taken, shift, |i| {
            step.is_none_or(|m| match m.kind {
                MoveKind::Lift => i == m.from.edge,
                MoveKind::Slide | MoveKind::Place => i == m.to.edge,
            })
        });
        // The fingers holding in this panel (the moving one where it goes), and how close each
        // is to another: fingers crowded at a vertex get smaller dots and shorter cones, so
        // that neither hides the other.
        let holding: Vec<(usize, Stop)> = (0..K)
            .filter_map(|f| match step {
                Some(m) if m.finger == f => (m.kind != MoveKind::Lift).then_some((f, m.to)),
                _ => Some((f, before[f])),
            })
            .collect();
        let room = |f: usize| -> f64 {
            let here = holding.iter().find(|h| h.0 == f).map(|h| point(&h.1));
            holding
                .iter()
                .filter(|h| h.0 != f)
                .filter_map(|h| here.map(|p| (point(&h.1) - p).norm()))
                .fold(f64::INFINITY, f64::min)
        };
        let dot = |f: usize| (0.45 * room(f) / px).clamp(3.0, 4.5);
        let cone_of = |f: usize| cone_length.min((0.8 * room(f)).max(12.0 * px));
        for (f, s) in before.iter().enumerate() {
            if step.is_some_and(|m| m.finger == f) {
                continue;
            }
            cone(
                &mut c,
                polygon,
                f,
                problem.start[f].model,
                s,
                shift,
                cone_of(f),
            );
            finger(&mut c, polygon, f, &at(point(s)), s, dot(f), px);
        }
        if let Some(m) = step.filter(|m| m.kind != MoveKind::Lift) {
            cone(
                &mut c,
                polygon,
                m.finger,
                problem.start[m.finger].model,
                &m.to,
                shift,
                cone_of(m.finger),
            );
        }
        // The grasp after the move (without the lifted finger) and its epsilon.
        let holding: Vec<Contact> = (0..K)
            .filter(|&f| !step.is_some_and(|m| m.kind == MoveKind::Lift && m.finger == f))
            .map(|f| Contact {
                edge: after[f].edge,
                s: after[f].s,
                model: problem.start[f].model,
            })
            .collect();
        let epsilon = Grasp::new(polygon, problem.center, &holding)
            .map(|g| epsilon_l1(&g))
            .unwrap_or(0.0);
        let quality = match step {
            Some(m) if m.kind == MoveKind::Lift => {
                format!("the other fingers: epsilon {epsilon:.4}")
            }
            _ => format!("epsilon {epsilon:.4}"),
        };
        let caption: (String, String) = match step {
            None => ("start".to_string(), String::new()),
            Some(m) => {
                let (from, to) = (at(point(&m.from)), at(point(&m.to)));
                let e = &polygon.edges()[m.to.edge];
                let colour = finger_colour(m.finger);
                match m.kind {
                    MoveKind::Slide => {
                        // The band just inside the edge, within a thin object's thickness; the
                        // arrow just outside, where nothing else of the object is drawn.
                        let (depth, width) = band_inside(0.0, 6.0, thickness, px);
                        let inset = e.normal * depth;
                        c.line(&(from + inset), &(to + inset), colour, width, "");
                        // The head at most half the slide, so a short slide's arrow stays whole.
                        let head = (0.5 * (to - from).norm() / px).min(8.0);
                        let outset = e.normal * (-7.0 * px);
                        c.arrow(&(from + outset), &(to + outset), colour, 1.4, head);
                        finger(&mut c, polygon, m.finger, &from, &m.from, 0.0, px);
                        finger(&mut c, polygon, m.finger, &to, &m.to, dot(m.finger), px);
                    }
                    MoveKind::Lift => {
                        let out = polygon.edges()[m.from.edge].normal * (-28.0 * px);
                        c.arrow(&from, &(from + out), colour, 1.6, 8.0);
                        finger(&mut c, polygon, m.finger, &from, &m.from, 0.0, px);
                    }
                    MoveKind::Place => {
                        c.line(&from, &to, colour, 1.4, "4 3");
                        finger(&mut c, polygon, m.finger, &from, &m.from, 0.0, px);
                        finger(&mut c, polygon, m.finger, &to, &m.to, dot(m.finger), px);
                    }
                }
                (
                    format!("{}. {} finger {}", panel, m.kind.as_str(), m.finger + 1),
                    match m.kind {
                        MoveKind::Slide => format!(
                            "e{}: s {:.3} to {:.3}, length {:.3}",
                            m.from.edge, m.from.s, m.to.s, m.swept
                        ),
                        MoveKind::Lift => format!("off e{} at s {:.3}", m.from.edge, m.from.s),
                        MoveKind::Place => format!("on e{} at s {:.3}", m.to.edge, m.to.s),
                    },
                )
            }
        };
        let label = Point::new(lo.x - pad + 0.5 * cell.x, lo.y - 1.3 * pad) + shift;
        c.text(&label, (0.0, 0.0), &caption.0, 12.0, "#222", "middle");
        c.text(&label, (0.0, 15.0), &caption.1, 11.0, "#555", "middle");
        let below = if caption.1.is_empty() { 15.0 } else { 29.0 };
        c.text(&label, (0.0, below), &quality, 11.0, "#555", "middle");
    }
    c.legend(
        0,
        0,
        "#999",
        Swatch::Ring,
        "goal places; a hollow dot in a finger's colour is where the moving finger was",
    );
    let subtitle = if plan.found() {
        let kept = match demand {
            None => "closure".to_string(),
            Some(d) => format!("the wrench ({}, {}, {}) applied", d.fx, d.fy, d.mz),
        };
        format!(
            "regrasp plan: {} move{}, swept length {:.4}; {kept} at every instant",
            plan.moves.len(),
            if plan.moves.len() == 1 { "" } else { "s" },
            plan.swept
        )
    } else {
        format!(
            "no plan: {}",
            plan.reason
                .as_ref()
                .map_or(String::new(), |r| r.to_string())
        )
    };
    c.scale_bar(Some(1));
    c.finish(title, &subtitle)
}

/// Finger `f`'s friction cone at its place `s` when it is frictional (half-angle `atan(mu)`),
/// `length` long, in the panel `shift`, in the finger's colour.
fn cone(
    c: &mut Canvas,
    polygon: &Polygon,
    f: usize,
    model: ContactModel,
    s: &Stop,
    shift: Vector,
    length: f64,
) {
    if let Some(mu) = model.mu() {
        let e = &polygon.edges()[s.edge];
        let a = mu.atan();
        let d1 = e.normal * a.cos() + e.tangent * a.sin();
        let d2 = e.normal * a.cos() - e.tangent * a.sin();
        c.wedge(
            &(e.point_at(s.s) + shift),
            &d1,
            &d2,
            length,
            finger_colour(f),
        );
    }
}

/// A finger: a dot of `r` pixels at its contact and its number outside; `r` 0: a hollow dot,
/// where the finger was or is lifted.
fn finger(c: &mut Canvas, polygon: &Polygon, f: usize, p: &Point, s: &Stop, r: f64, px: f64) {
    let colour = finger_colour(f);
    if r == 0.0 {
        // Where the finger was: no number, the filled dot carries it.
        c.dot(p, 4.0, "#fff", colour);
        return;
    }
    c.dot(p, r, colour, "#fff");
    let out = p - polygon.edges()[s.edge].normal * (14.0 * px);
    c.text(
        &out,
        (0.0, 4.0),
        &format!("{}", f + 1),
        12.0,
        colour,
        "middle",
    );
}
