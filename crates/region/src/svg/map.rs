//! Figures of feasibility maps (exact vector bands, epsilon as a shade) and of atlases (small
//! multiples).

use crate::map::{Atlas, FeasibilityMap};
use svg::node::element::{Group, Line, Rectangle, Text};
use svg::Document;

const FONT: &str = "Helvetica, Arial, sans-serif";

/// A shade of blue for `t` in `[0, 1]`: light for low epsilon, dark for high.
fn shade(t: f64) -> String {
    let t = t.clamp(0.0, 1.0);
    let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        lerp(198.0, 8.0),
        lerp(219.0, 48.0),
        lerp(239.0, 107.0)
    )
}

fn text(x: f64, y: f64, s: &str, size: f64, anchor: &str) -> Text {
    Text::new(s)
        .set("x", x)
        .set("y", y)
        .set("font-size", size)
        .set("font-family", FONT)
        .set("fill", "#222")
        .set("text-anchor", anchor)
}

fn model_letters(models: &[polygrasp_closure::ContactModel]) -> String {
    models
        .iter()
        .map(|m| if m.is_frictional() { 'F' } else { 'N' })
        .collect()
}

/// A white page `width x height` with a bold title and a subtitle of `size` points.
fn page(width: f64, height: f64, title: &str, subtitle: &str, size: f64) -> Document {
    Document::new()
        .set("viewBox", (0, 0, width, height))
        .set("width", width)
        .set("height", height)
        .add(
            Rectangle::new()
                .set("width", "100%")
                .set("height", "100%")
                .set("fill", "white"),
        )
        .add(text(16.0, 24.0, title, 16.0, "start").set("font-weight", "bold"))
        .add(text(16.0, 44.0, subtitle, size, "start"))
}

/// Draws a feasibility map: `s3` across, `s2` up; each row a strip, each exact interval of it a
/// band, shaded by L1 epsilon; axes with ticks and labels, and a colour bar.
pub fn map_figure(map: &FeasibilityMap, title: &str) -> Document {
    let (left, top, size) = (70.0, 64.0, 560.0);
    let rows = map.rows.len().max(1);
    let h = size / rows as f64;
    let mut bands = Group::new();
    let max = if map.max_epsilon > 0.0 {
        map.max_epsilon
    } else {
        1.0
    };
    let any_blocked = map.rows.iter().any(|r| !r.blocked.is_empty());
    for (r, row) in map.rows.iter().enumerate() {
        let y = top + size - (r + 1) as f64 * h;
        for iv in &row.blocked {
            bands = bands.add(
                Rectangle::new()
                    .set("x", left + iv.lo * size)
                    .set("y", y)
                    .set("width", iv.width() * size)
                    .set("height", h)
                    .set("fill", "#e8c3d8")
                    .set("shape-rendering", "crispEdges"),
            );
        }
        for (iv, eps) in row.set.intervals.iter().zip(&row.epsilon) {
            let cells = eps.len().max(1);
            let w = iv.width() / cells as f64;
            for (c, e) in eps.iter().enumerate() {
                bands = bands.add(
                    Rectangle::new()
                        .set("x", left + (iv.lo + c as f64 * w) * size)
                        .set("y", y)
                        .set("width", w * size)
                        .set("height", h)
                        .set("fill", shade(e / max))
                        .set("shape-rendering", "crispEdges"),
                );
            }
        }
    }
    let mut axes = Group::new().add(
        Rectangle::new()
            .set("x", left)
            .set("y", top)
            .set("width", size)
            .set("height", size)
            .set("fill", "none")
            .set("stroke", "#333"),
    );
    for i in 0..=4 {
        let t = i as f64 / 4.0;
        let label = format!("{t:.2}");
        let (x, y) = (left + t * size, top + size - t * size);
        axes = axes
            .add(
                Line::new()
                    .set("x1", x)
                    .set("y1", top + size)
                    .set("x2", x)
                    .set("y2", top + size + 6.0)
                    .set("stroke", "#333"),
            )
            .add(text(x, top + size + 20.0, &label, 12.0, "middle"))
            .add(
                Line::new()
                    .set("x1", left - 6.0)
                    .set("y1", y)
                    .set("x2", left)
                    .set("y2", y)
                    .set("stroke", "#333"),
            )
            .add(text(left - 10.0, y + 4.0, &label, 12.0, "end"));
    }
    let (a, b) = (map.fingers.0 + 1, map.fingers.1 + 1);
    let (ea, eb) = (map.edges[a - 1], map.edges[b - 1]);
    axes = axes
        .add(text(
            left + size / 2.0,
            top + size + 42.0,
            &format!("s{b}: finger {b} on edge {eb} (exact)"),
            13.0,
            "middle",
        ))
        .add(
            text(
                0.0,
                0.0,
                &format!("s{a}: finger {a} on edge {ea} ({rows} rows)"),
                13.0,
                "middle",
            )
            .set(
                "transform",
                format!("translate(22 {}) rotate(-90)", top + size / 2.0),
            ),
        );
    // Colour bar.
    let (bx, by, bh) = (left + size + 30.0, top, size * 0.6);
    let mut bar = Group::new();
    for i in 0..50 {
        let t = i as f64 / 49.0;
        bar = bar.add(
            Rectangle::new()
                .set("x", bx)
                .set("y", by + bh - (i + 1) as f64 * bh / 50.0)
                .set("width", 18)
                .set("height", bh / 50.0 + 0.5)
                .set("fill", shade(t)),
        );
    }
    bar = bar
        .add(text(
            bx + 24.0,
            by + 10.0,
            &format!("{:.4}", map.max_epsilon),
            11.0,
            "start",
        ))
        .add(text(bx + 24.0, by + bh, "0", 11.0, "start"))
        .add(text(bx, by + bh + 20.0, "epsilon (L1)", 12.0, "start"))
        .add(text(bx, by + bh + 38.0, "white: no closure", 12.0, "start"));
    if any_blocked {
        bar = bar
            .add(
                Rectangle::new()
                    .set("x", bx)
                    .set("y", by + bh + 48.0)
                    .set("width", 18)
                    .set("height", 12)
                    .set("fill", "#e8c3d8"),
            )
            .add(text(
                bx + 24.0,
                by + bh + 58.0,
                "out of reach",
                12.0,
                "start",
            ));
    }
    let width = left + size + 160.0;
    let height = top + size + 60.0;
    let fixed: Vec<String> = (0..map.edges.len())
        .filter(|&f| f != map.fingers.0 && f != map.fingers.1)
        .map(|f| {
            format!(
                "finger {} fixed on edge {} at s{} = {}",
                f + 1,
                map.edges[f],
                f + 1,
                map.s[f]
            )
        })
        .collect();
    let subtitle = format!(
        "{}{}models {}; closure on {:.2}% of the square",
        fixed.join(", "),
        if fixed.is_empty() { "" } else { "; " },
        model_letters(&map.models),
        100.0 * map.fraction
    );
    page(width, height, title, &subtitle, 13.0)
        .add(bands)
        .add(axes)
        .add(bar)
}

/// Draws an atlas as small multiples: one panel per edge triple, each cell the fraction of
/// finger 3's edge with closure for fingers 1 and 2 at that cell (shown at up to 16 x 16 cells,
/// averaged), titled with the triple and its fraction of the cube.
pub fn atlas_figure(atlas: &Atlas, title: &str) -> Document {
    let count = atlas.panels.len().max(1);
    let cols = (count as f64).sqrt().ceil() as usize;
    let rows = count.div_ceil(cols);
    let (panel, gap, top, left) = (96.0, 30.0, 70.0, 16.0);
    let show = atlas.grid.min(16);
    let block = atlas.grid.div_ceil(show);
    let mut g = Group::new();
    for (p, pan) in atlas.panels.iter().enumerate() {
        let (r, c) = (p / cols, p % cols);
        let (x0, y0) = (
            left + c as f64 * (panel + gap),
            top + r as f64 * (panel + gap),
        );
        let cell = panel / show as f64;
        for br in 0..show {
            // Runs of cells of one shade in a row become one rectangle.
            let mut run: Option<(usize, String)> = None;
            for bc in 0..=show {
                let colour = (bc < show).then(|| {
                    let (mut sum, mut n) = (0.0, 0);
                    for rr in br * block..((br + 1) * block).min(atlas.grid) {
                        for cc in bc * block..((bc + 1) * block).min(atlas.grid) {
                            sum += pan.cells[rr * atlas.grid + cc];
                            n += 1;
                        }
                    }
                    let v = if n > 0 { sum / n as f64 } else { 0.0 };
                    (v > 0.0).then(|| shade(v))
                });
                let colour = colour.flatten();
                if run.as_ref().map(|r| Some(&r.1)) != Some(colour.as_ref()) {
                    if let Some((start, fill)) = run.take() {
                        g = g.add(
                            Rectangle::new()
                                .set("x", x0 + start as f64 * cell)
                                .set("y", y0 + panel - (br + 1) as f64 * cell)
                                .set("width", (bc - start) as f64 * cell + 0.3)
                                .set("height", cell + 0.3)
                                .set("fill", fill)
                                .set("shape-rendering", "crispEdges"),
                        );
                    }
                    run = colour.map(|c| (bc, c));
                }
            }
        }
        let [i, j, k] = pan.edges;
        g = g
            .add(
                Rectangle::new()
                    .set("x", x0)
                    .set("y", y0)
                    .set("width", panel)
                    .set("height", panel)
                    .set("fill", "none")
                    .set("stroke", "#666"),
            )
            .add(text(
                x0,
                y0 + panel + 13.0,
                &format!("{i},{j},{k}  {:.1}%", 100.0 * pan.fraction),
                11.0,
                "start",
            ));
    }
    let width = (left * 2.0 + cols as f64 * (panel + gap)).max(520.0);
    let height = top + rows as f64 * (panel + gap) + 30.0;
    let subtitle = format!(
        "edges of fingers 1,2,3 and the closure fraction of the (s1, s2, s3) cube; models {}; in each panel s1 across, s2 up, shade = fraction of edge 3 with closure ({} x {} grid, s3 exact)",
        model_letters(&atlas.models),
        atlas.grid,
        atlas.grid
    );
    page(width, height, title, &subtitle, 11.0).add(g)
}
