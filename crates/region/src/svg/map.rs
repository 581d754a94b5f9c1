//! Figures of feasibility maps (exact vector bands, epsilon as a shade) and of atlases (small
//! multiples).

use super::canvas::white_page;
use super::layout::{Face, Heading};
use crate::map::{Atlas, FeasibilityMap};
use svg::node::element::{Circle, Definitions, Group, Line, LinearGradient, Rectangle, Stop, Text};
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

/// A vertical colour bar of [`shade`], 0 at the bottom to 1 at the top: fifty steps in the box
/// at `(x, y)`, `width` by `height`.
fn colour_bar(x: f64, y: f64, width: f64, height: f64) -> Group {
    let mut bar = Group::new();
    for i in 0..50 {
        let t = i as f64 / 49.0;
        bar = bar.add(
            Rectangle::new()
                .set("x", x)
                .set("y", y + height - (i + 1) as f64 * height / 50.0)
                .set("width", width)
                .set("height", height / 50.0 + 0.5)
                .set("fill", shade(t)),
        );
    }
    bar
}

/// A thin line from `(x1, y1)` to `(x2, y2)`: an axis tick.
fn tick(x1: f64, y1: f64, x2: f64, y2: f64, stroke: &str) -> Line {
    Line::new()
        .set("x1", x1)
        .set("y1", y1)
        .set("x2", x2)
        .set("y2", y2)
        .set("stroke", stroke)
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

/// A white page `width` wide with a bold title and the subtitle's lines (of `size` points, 16
/// pixels apart) over `content`, which was laid out for a one-line title and `subtitle.len()`
/// lines under it on a page `height` tall: a title or a line wider than the page is wrapped,
/// and the content and the page's bottom move down by the lines that adds.
fn page(
    width: f64,
    height: f64,
    title: &str,
    subtitle: &[&str],
    size: f64,
    content: Group,
) -> Document {
    let heading = Heading::new(width, title, subtitle, size);
    let shift = heading.shift;
    let mut document = white_page(width, height + shift);
    for line in heading.lines {
        let mut node = text(16.0, line.y, &line.text, line.size, "start");
        if line.face == Face::Bold {
            node = node.set("font-weight", "bold");
        }
        document = document.add(node);
    }
    let content = if shift > 0.0 {
        content.set("transform", format!("translate(0 {shift})"))
    } else {
        content
    };
    document.add(content)
}

/// The most rows [`map_figure`] draws: each is a strip of bands (about 13 kB of figure while it
/// is rendered), on a plot 560 units high, so that 10,000 are already far below a pixel each at
/// any resolution a figure is printed at. The command line refuses a map figure of more before
/// it computes the map.
pub const MAX_FIGURE_ROWS: usize = 10_000;

/// Draws a feasibility map: `s3` across, `s2` up; each row a strip, each exact interval of it a
/// band, shaded by L1 epsilon; axes with ticks and labels, and a colour bar. Meant for at most
/// [`MAX_FIGURE_ROWS`] rows.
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
    let mut gradients = Definitions::new();
    let mut gradient_count = 0usize;
    for (r, row) in map.rows.iter().enumerate() {
        let y = top + size - (r + 1) as f64 * h;
        // Each row reaches half a unit into the one below (drawn before it): with crisp edges,
        // rounding would otherwise leave white seams between rows that tile exactly.
        let h = if r == 0 { h } else { h + 0.5 };
        // One interval of the row as a band.
        let band = |iv: &crate::Interval, fill: &str| {
            Rectangle::new()
                .set("x", left + iv.lo * size)
                .set("y", y)
                .set("width", iv.width() * size)
                .set("height", h)
                .set("fill", fill)
                .set("shape-rendering", "crispEdges")
        };
        for iv in &row.blocked {
            bands = bands.add(band(iv, "#e8c3d8"));
        }
        for (iv, eps) in row.set.intervals.iter().zip(&row.epsilon) {
            // One band per exact interval, shaded smoothly through its sampled epsilons (each
            // at its cell's middle): a horizontal gradient, no staircase.
            let fill = match eps.as_slice() {
                [] => shade(0.0),
                [e] => shade(e / max),
                _ => {
                    let id = format!("g{gradient_count}");
                    gradient_count += 1;
                    let mut gradient = LinearGradient::new()
                        .set("id", id.as_str())
                        .set("x1", 0)
                        .set("x2", 1)
                        .set("y1", 0)
                        .set("y2", 0);
                    for (c, e) in eps.iter().enumerate() {
                        gradient = gradient.add(
                            Stop::new()
                                .set("offset", (c as f64 + 0.5) / eps.len() as f64)
                                .set("stop-color", shade(e / max)),
                        );
                    }
                    gradients = gradients.add(gradient);
                    format!("url(#{id})")
                }
            };
            bands = bands.add(band(iv, &fill));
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
            .add(tick(x, top + size, x, top + size + 6.0, "#333"))
            .add(text(x, top + size + 20.0, &label, 12.0, "middle"))
            .add(tick(left - 6.0, y, left, y, "#333"))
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
                &format!("s{a}: finger {a} on edge {ea} ({rows} exact rows)"),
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
    let mut bar = colour_bar(bx, by, 18.0, bh)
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
    let width = left + size + 180.0;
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
    // The scene's own grasp, where it is on this map: a ring, named in the legend.
    let mut own = Group::new();
    if let Some((sa, sb)) = map.own {
        let (x, y) = (left + sb * size, top + size - sa * size);
        own = own
            .add(
                Circle::new()
                    .set("cx", x)
                    .set("cy", y)
                    .set("r", 6)
                    .set("fill", "none")
                    .set("stroke", "#d55e00")
                    .set("stroke-width", 2.5),
            )
            .add(
                Circle::new()
                    .set("cx", bx + 9.0)
                    .set("cy", by + bh + 82.0)
                    .set("r", 6)
                    .set("fill", "none")
                    .set("stroke", "#d55e00")
                    .set("stroke-width", 2.5),
            )
            .add(text(
                bx + 24.0,
                by + bh + 86.0,
                "the scene's grasp",
                12.0,
                "start",
            ));
    }
    let content = Group::new()
        .add(gradients)
        .add(bands)
        .add(axes)
        .add(bar)
        .add(own);
    page(width, height, title, &[subtitle.as_str()], 13.0, content)
}

/// Which panels an atlas figure shows: those whose closure fraction is at least
/// `min_fraction` (when `None`, those with some closure), and of them only the `top` of largest
/// fraction (then best first) when given. The default shows every panel with closure, in the
/// atlas's (lexicographic) order.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AtlasView {
    /// The least closure fraction of a panel shown, in `[0, 1]` (`Some(0.0)`: every panel);
    /// `None`: the panels with some closure.
    pub min_fraction: Option<f64>,
    /// At most this many panels, the best.
    pub top: Option<usize>,
}

/// Draws an atlas as small multiples: one panel per edge or feature triple (those `view` keeps;
/// at most 64, the best, when it keeps more), each cell the fraction of finger 3's edge (or
/// feature) with closure for fingers 1 and 2 at that cell (shown at up to
/// 16 x 16 cells, averaged), titled with the triple and its fraction of the cube; ticks at 0,
/// 0.5 and 1 on every panel, named on the first; a colour bar of the fraction; the models and mu
/// and what was left out in the subtitle, one line per clause.
///
/// ```
/// use polygrasp_closure::ContactModel;
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::map::{atlas, AtlasOptions};
/// use polygrasp_region::svg::{atlas_figure, AtlasView};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let f = ContactModel::Frictional { mu: 0.5 };
/// let options = AtlasOptions { grid: Some(8), ..AtlasOptions::default() };
/// let a = atlas(&square, [f, f, f], &options).unwrap();
/// let view = AtlasView { min_fraction: Some(0.0), top: Some(2) };
/// let svg = atlas_figure(&a, "square", &view).to_string();
/// assert!(svg.contains("2 of 16 edge triples shown: the 2 of largest fraction"));
/// ```
pub fn atlas_figure(atlas: &Atlas, title: &str, view: &AtlasView) -> Document {
    const MAX_PANELS: usize = 64;
    let mut shown: Vec<&crate::map::AtlasPanel> = atlas
        .panels
        .iter()
        .filter(|p| match view.min_fraction {
            Some(f) => p.fraction >= f,
            None => p.fraction > 0.0,
        })
        .collect();
    let per_edge = atlas.per_edge();
    // A figure shows at most MAX_PANELS panels, the best.
    let bounded = view.top.is_none() && shown.len() > MAX_PANELS;
    if let Some(top) = view.top.or(bounded.then_some(MAX_PANELS)) {
        shown.sort_by(|a, b| b.fraction.total_cmp(&a.fraction));
        shown.truncate(top);
    }
    let count = shown.len().max(1);
    let cols = (count as f64).sqrt().ceil() as usize;
    let rows = count.div_ceil(cols);
    let (panel, gap, left) = (96.0, 34.0, 40.0);
    // A panel draws at most 16 x 16 blocks, each the mean of `block x block` cells (the last
    // row and column of blocks narrower where the grid is not a multiple).
    let block = atlas.grid.div_ceil(16);
    let show = atlas.grid.div_ceil(block);
    let mut g = Group::new();
    // The subtitle, one clause a line, so that none runs off the page.
    let mu: Vec<String> = atlas
        .models
        .iter()
        .filter_map(|m| match m {
            polygrasp_closure::ContactModel::Frictional { mu } => Some(format!("{mu}")),
            polygrasp_closure::ContactModel::Frictionless => None,
        })
        .collect();
    let mut mus = mu.clone();
    mus.dedup();
    let friction = match mus.as_slice() {
        [] => String::new(),
        [one] => format!(", mu {one}"),
        _ => format!(", mu {}", mu.join(", ")),
    };
    let total = atlas.panels.len();
    let mut lines = if per_edge {
        vec![
            format!(
                "fingers 1, 2, 3 on the edges named under each panel (models {}{friction}); closure fraction of the (s1, s2, s3) cube after them",
                model_letters(&atlas.models)
            ),
            format!(
                "in each panel s1 across, s2 up ({}), shade: the fraction of finger 3's edge with closure (s3 exact)",
                grid_words(atlas.grid, show)
            ),
        ]
    } else {
        let list: Vec<String> = atlas
            .features
            .iter()
            .enumerate()
            .map(|(i, f)| match f.edges[..] {
                [one] => format!("F{i} {one}"),
                _ => format!("F{i} {}-{}", f.edges[0], f.edges[f.edges.len() - 1]),
            })
            .collect();
        vec![
            format!(
                "fingers 1, 2, 3 on the features named under each panel (models {}{friction}); closure fraction of the (t1, t2, t3) cube after them",
                model_letters(&atlas.models)
            ),
            format!(
                "in each panel t1 across, t2 up: arc-length fractions along the features ({}); shade: the fraction of finger 3's feature with closure (exact)",
                grid_words(atlas.grid, show)
            ),
            format!(
                "{} features, runs of edges whose normal turns less than {} degrees (edges): {}",
                atlas.features.len(),
                atlas.feature_angle,
                list.join(", ")
            ),
        ]
    };
    let what = if per_edge { "edge" } else { "feature" };
    let axes = if per_edge { ("s1", "s2") } else { ("t1", "t2") };
    if shown.len() < total {
        let mut why = Vec::new();
        match view.min_fraction {
            None => why.push("those with closure".to_string()),
            Some(f) if f > 0.0 => why.push(format!("fraction at least {:.2}%", 100.0 * f)),
            Some(_) => {}
        }
        if let Some(top) = view.top {
            why.push(format!("the {top} of largest fraction"));
        } else if bounded {
            why.push(format!(
                "the {MAX_PANELS} of largest fraction (a figure's most)"
            ));
        }
        lines.push(format!(
            "{} of {total} {what} triples shown: {}",
            shown.len(),
            why.join(", ")
        ));
    }
    let top = 40.0 + 16.0 * lines.len() as f64 + 14.0;
    for (p, pan) in shown.iter().enumerate() {
        let (r, c) = (p / cols, p % cols);
        let (x0, y0) = (
            left + c as f64 * (panel + gap),
            top + r as f64 * (panel + gap),
        );
        let unit = panel / atlas.grid as f64;
        // Where block `b`'s cells end (in cells), the last one at the grid's edge.
        let end = |b: usize| ((b + 1) * block).min(atlas.grid) as f64;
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
                                .set("x", x0 + (start * block) as f64 * unit)
                                .set("y", y0 + panel - end(br) * unit)
                                .set("width", (end(bc - 1) - (start * block) as f64) * unit + 0.3)
                                .set("height", (end(br) - (br * block) as f64) * unit + 0.3)
                                .set("fill", fill)
                                .set("shape-rendering", "crispEdges"),
                        );
                    }
                    run = colour.map(|c| (bc, c));
                }
            }
        }
        let label = if per_edge {
            let [i, j, k] = pan.edges;
            format!("{i},{j},{k}  {:.1}%", 100.0 * pan.fraction)
        } else {
            let [a, b, c] = pan.features;
            format!("F{a},F{b},F{c}  {:.1}%", 100.0 * pan.fraction)
        };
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
            .add(text(x0, y0 + panel + 14.0, &label, 11.0, "start"));
        // Ticks at 0, 0.5, 1 along the bottom and the left; numbered on the first panel.
        for t in [0.0, 0.5, 1.0] {
            let (x, y) = (x0 + t * panel, y0 + panel - t * panel);
            g = g
                .add(tick(x, y0 + panel, x, y0 + panel + 3.0, "#666"))
                .add(tick(x0 - 3.0, y, x0, y, "#666"));
            if p == 0 {
                g = g.add(text(x0 - 5.0, y + 3.0, &format!("{t}"), 8.0, "end"));
            }
        }
        if p == 0 {
            g = g
                .add(text(x0 + panel, y0 + panel + 24.0, axes.0, 9.0, "end"))
                .add(text(x0 - 5.0, y0 - 7.0, axes.1, 9.0, "end"));
        }
    }
    let grid_width = cols as f64 * (panel + gap);
    // The colour bar: the fraction of finger 3's edge with closure, 0 to 1.
    let (bx, by, bh) = (left + grid_width + 10.0, top, 160.0);
    g = g
        .add(colour_bar(bx, by, 14.0, bh))
        .add(text(bx + 20.0, by + 8.0, "1", 11.0, "start"))
        .add(text(bx + 20.0, by + bh, "0", 11.0, "start"))
        .add(text(bx, by + bh + 18.0, "fraction of", 11.0, "start"))
        .add(text(
            bx,
            by + bh + 32.0,
            if per_edge {
                "finger 3's edge"
            } else {
                "finger 3's feature"
            },
            11.0,
            "start",
        ))
        .add(text(bx, by + bh + 46.0, "with closure;", 11.0, "start"))
        .add(text(bx, by + bh + 60.0, "white: none", 11.0, "start"));
    let width = (left + grid_width + 110.0).max(720.0);
    let height = (top + rows as f64 * (panel + gap) + 20.0).max(top + bh + 80.0);
    let lines: Vec<&str> = lines.iter().map(String::as_str).collect();
    page(width, height, title, &lines, 11.0, g)
}

/// The grid a panel shows, in words: `64 x 64 grid`, or, drawn coarser, `64 x 64 grid, drawn as
/// 16 x 16 blocks, each the mean of its 4 x 4 cells`.
fn grid_words(grid: usize, show: usize) -> String {
    let k = grid.div_ceil(show);
    if show >= grid {
        format!("{grid} x {grid} grid")
    } else if grid.is_multiple_of(show) {
        format!("{grid} x {grid} grid, drawn as {show} x {show} blocks, each the mean of its {k} x {k} cells")
    } else {
        format!("{grid} x {grid} grid, drawn as {show} x {show} blocks, each the mean of up to {k} x {k} cells")
    }
}

#[cfg(test)]
mod tests {
    use super::{atlas_figure, grid_words, AtlasView};
    use crate::map::{atlas, AtlasOptions};
    use polygrasp_closure::ContactModel;
    use polygrasp_geometry::Polygon;

    /// The numbers after `name="` in every element of `svg` holding `marker`.
    fn attribute(svg: &str, marker: &str, name: &str) -> Vec<f64> {
        svg.split('<')
            .filter(|e| e.contains(marker))
            .map(|e| {
                let from = e.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                e[from..].split('"').next().unwrap().parse().unwrap()
            })
            .collect()
    }

    #[test]
    fn a_grid_not_a_multiple_of_the_blocks_still_fills_its_panel() {
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let f = ContactModel::Frictional { mu: 0.5 };
        let options = AtlasOptions {
            grid: Some(40),
            ..AtlasOptions::default()
        };
        let mut a = atlas(&square, [f, f, f], &options).unwrap();
        for p in &mut a.panels {
            p.cells.iter_mut().for_each(|c| *c = 1.0);
        }
        let view = AtlasView {
            min_fraction: Some(0.0),
            top: Some(1),
        };
        let svg = atlas_figure(&a, "square", &view).to_string();
        // 40 cells in blocks of 3: 14 rows of blocks, each one run of one shade, the top row
        // one cell high; together they cover the 96-unit panel exactly (each drawn 0.3 wider
        // and higher against seams).
        let widths = attribute(&svg, "crispEdges", "width");
        let heights = attribute(&svg, "crispEdges", "height");
        assert_eq!(widths.len(), 14);
        assert!(widths.iter().all(|w| (w - 96.3).abs() < 1e-9));
        let covered: f64 = heights.iter().map(|h| h - 0.3).sum();
        assert!((covered - 96.0).abs() < 1e-9, "{covered}");
        let last = heights.last().unwrap();
        assert!((last - 0.3 - 96.0 / 40.0).abs() < 1e-9, "{heights:?}");
    }

    #[test]
    fn the_caption_says_how_a_coarser_drawing_averages_the_grid() {
        assert_eq!(grid_words(12, 16), "12 x 12 grid");
        assert_eq!(
            grid_words(64, 16),
            "64 x 64 grid, drawn as 16 x 16 blocks, each the mean of its 4 x 4 cells"
        );
        // 40 cells in blocks of 3: 14 blocks, the last of one cell.
        assert_eq!(
            grid_words(40, 14),
            "40 x 40 grid, drawn as 14 x 14 blocks, each the mean of up to 3 x 3 cells"
        );
    }
}
