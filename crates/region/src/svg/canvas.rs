//! A drawing surface in world coordinates: the figure's frame, its y axis pointing up as the
//! paper's figures do, and the handful of marks every figure uses.

use super::layout::{around, place, wrap, Face, Heading, Rect, Request, Stroke};
use polygrasp_geometry::{Point, Polygon, Vector};
use svg::node::element::path::Data;
use svg::node::element::{Circle, Group, Line, Path, Rectangle, Text};
use svg::Document;

/// Finger colours (1 to 5, then again): the Okabe–Ito palette (Okabe and Ito, "Color Universal
/// Design", 2002), which stays distinct for readers with any common colour-vision deficiency:
/// vermillion, blue, bluish green, orange, reddish purple.
pub const FINGER_COLOURS: [&str; 5] = ["#d55e00", "#0072b2", "#009e73", "#e69f00", "#cc79a7"];

/// The most edges a figure labels every one of (beyond, only the edges the fingers touch).
pub const MAX_EDGE_LABELS: usize = 64;

/// The colour of finger `i` (from 0).
pub fn finger_colour(i: usize) -> &'static str {
    FINGER_COLOURS[i % FINGER_COLOURS.len()]
}

/// A text at a pixel position (its baseline's anchor).
fn text_node(x: f64, y: f64, s: &str, size: f64, fill: &str, anchor: &str) -> Text {
    Text::new(s)
        .set("x", x)
        .set("y", y)
        .set("font-size", size)
        .set("font-family", "Helvetica, Arial, sans-serif")
        .set("fill", fill)
        .set("text-anchor", anchor)
}

/// A line between two pixel positions.
fn segment(a: (f64, f64), b: (f64, f64), stroke: &str, width: f64) -> Line {
    Line::new()
        .set("x1", a.0)
        .set("y1", a.1)
        .set("x2", b.0)
        .set("y2", b.1)
        .set("stroke", stroke)
        .set("stroke-width", width)
}

/// A figure: world coordinates mapped to pixels, y up, with room above for a title and below
/// for a legend.
pub struct Canvas {
    lo: Point,
    x0: f64,
    scale: f64,
    plot_h: f64,
    width: f64,
    top: f64,
    bottom: f64,
    /// Twice the `x` of the vertical line world points are mirrored in before drawing, for a
    /// polygon computed on as its mirror image ([`Polygon::is_mirror`]).
    mirror_axis: Option<f64>,
    /// The world shift of the panel being drawn (a storyboard's), which the mirror leaves alone.
    panel: Vector,
    items: Vec<Box<dyn svg::Node>>,
    /// The boxes labels must keep off: marks (dots) and texts set where they were asked.
    taken: Vec<Rect>,
    /// The lines labels should not cross: edges, arrows, long thin lines, cones' sides.
    strokes: Vec<Stroke>,
    /// Labels to place when the figure is finished, every mark being known by then.
    labels: Vec<Request>,
    /// The legend's rows so far, each with the lines its longest entry was wrapped into.
    legend_lines: Vec<usize>,
}

/// The height of a legend line, in pixels.
const LEGEND_LINE: f64 = 20.0;

impl Canvas {
    /// A canvas `width` pixels wide showing the box `lo..hi` at one scale in x and y (the plot
    /// at most `0.9 width` tall, centred), with `top` and `bottom` pixels of margin for the
    /// title and the legend.
    pub fn new(lo: Point, hi: Point, width: f64, top: f64, bottom: f64) -> Canvas {
        let span = (hi - lo).abs();
        let scale = (width / span.x.max(1e-300)).min(0.9 * width / span.y.max(1e-300));
        let plot_h = span.y * scale;
        Canvas {
            lo,
            x0: 0.5 * (width - span.x * scale),
            scale,
            plot_h,
            width,
            top,
            bottom,
            mirror_axis: None,
            panel: Vector::zeros(),
            items: Vec::new(),
            taken: Vec::new(),
            strokes: Vec::new(),
            labels: Vec::new(),
            legend_lines: Vec::new(),
        }
    }

    /// Draws in the frame `polygon`'s vertices were given in: when it is the mirror image of
    /// a clockwise list ([`Polygon::is_mirror`]), every world point is mirrored back across the
    /// middle of the canvas's box, so the figure shows the object as given (text is placed at
    /// the mirrored points, never mirrored itself).
    pub fn in_given_frame(self, polygon: &Polygon) -> Canvas {
        let width = (self.width - 2.0 * self.x0) / self.scale;
        self.in_given_frame_panels(polygon, width)
    }

    /// [`in_given_frame`](Canvas::in_given_frame) for a canvas of panels `width` world units
    /// wide (a storyboard's), each mirrored across its own middle (see [`Canvas::set_panel`]).
    pub fn in_given_frame_panels(mut self, polygon: &Polygon, width: f64) -> Canvas {
        if polygon.is_mirror() {
            self.mirror_axis = Some(2.0 * self.lo.x + width);
        }
        self
    }

    /// The world shift of the panel drawn next: points are mirrored (if at all) before it.
    pub fn set_panel(&mut self, shift: Vector) {
        self.panel = shift;
    }

    /// Pixels per world unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// A world point in pixels.
    pub fn px(&self, p: &Point) -> (f64, f64) {
        let p = match self.mirror_axis {
            Some(axis) => Point::new(axis - (p.x - self.panel.x) + self.panel.x, p.y),
            None => *p,
        };
        (
            self.x0 + (p.x - self.lo.x) * self.scale,
            self.top + self.plot_h - (p.y - self.lo.y) * self.scale,
        )
    }

    /// Adds a node as is.
    pub fn add(&mut self, node: impl svg::Node + 'static) {
        self.items.push(Box::new(node));
    }

    /// A closed polygon; labels keep off its edges (not its inside).
    pub fn polygon(&mut self, pts: &[Point], fill: &str, stroke: &str, width: f64) {
        let mut d = Data::new();
        for (i, p) in pts.iter().enumerate() {
            let q = self.px(p);
            d = if i == 0 { d.move_to(q) } else { d.line_to(q) };
        }
        self.keep_off_outline(pts, width);
        self.add(
            Path::new()
                .set("d", d.close())
                .set("fill", fill)
                .set("stroke", stroke)
                .set("stroke-width", width)
                .set("stroke-linejoin", "round"),
        );
    }

    /// The closed outline through `pts` as strokes labels keep off.
    fn keep_off_outline(&mut self, pts: &[Point], width: f64) {
        for (i, p) in pts.iter().enumerate() {
            let q = &pts[(i + 1) % pts.len()];
            self.strokes.push(Stroke {
                a: self.px(p),
                b: self.px(q),
                width,
            });
        }
    }

    /// Marks labels keep off along the segment `pa`-`pb` of `width` pixels: boxes a few pixels
    /// long end to end, so that a slanted bar blocks only where it is.
    fn mark_segment(&mut self, pa: (f64, f64), pb: (f64, f64), width: f64) {
        let length = (pa.0 - pb.0).hypot(pa.1 - pb.1);
        let pieces = (length / 6.0).ceil().max(1.0) as usize;
        let h = 0.5 * width;
        for i in 0..pieces {
            let (t0, t1) = (i as f64 / pieces as f64, (i + 1) as f64 / pieces as f64);
            let p = (pa.0 + t0 * (pb.0 - pa.0), pa.1 + t0 * (pb.1 - pa.1));
            let q = (pa.0 + t1 * (pb.0 - pa.0), pa.1 + t1 * (pb.1 - pa.1));
            self.taken.push(Rect {
                x0: p.0.min(q.0) - h,
                y0: p.1.min(q.1) - h,
                x1: p.0.max(q.0) + h,
                y1: p.1.max(q.1) + h,
            });
        }
    }

    /// A segment; `dash` like `"4 3"` or empty. Labels keep off a short one (a tick, under 30
    /// pixels) and a thick one (a bar, 4 pixels or more) as a mark, and do not cross others.
    pub fn line(&mut self, a: &Point, b: &Point, stroke: &str, width: f64, dash: &str) {
        let (pa, pb) = (self.px(a), self.px(b));
        if width >= 4.0 || (pa.0 - pb.0).hypot(pa.1 - pb.1) < 30.0 {
            self.mark_segment(pa, pb, width);
        } else {
            self.strokes.push(Stroke {
                a: pa,
                b: pb,
                width,
            });
        }
        // Bands end where their segment does (a round cap would run past an edge's end); thin
        // lines and arrows keep round ends.
        let cap = if width >= 4.0 { "butt" } else { "round" };
        let mut l = segment(pa, pb, stroke, width).set("stroke-linecap", cap);
        if !dash.is_empty() {
            l = l.set("stroke-dasharray", dash);
        }
        self.add(l);
    }

    /// A band from `a` to `b` that ends exactly there (square-cut, not rounded past its ends):
    /// a segment of an edge that must not seem to run past a vertex.
    pub fn band(&mut self, a: &Point, b: &Point, stroke: &str, width: f64) {
        let (pa, pb) = (self.px(a), self.px(b));
        self.mark_segment(pa, pb, width);
        self.add(segment(pa, pb, stroke, width).set("stroke-linecap", "butt"));
    }

    /// A scale bar: a round length (1, 2 or 5 times a power of ten, in the file's units) at most
    /// a fifth of the plot's width, with its length written; in the plot's lower right corner,
    /// or with `row` as that legend row's swatch.
    pub fn scale_bar(&mut self, row: Option<usize>) {
        let world = (self.width - 2.0 * self.x0) / self.scale;
        let target = world / 5.0;
        let power = 10f64.powf(target.log10().floor());
        let length = [5.0, 2.0, 1.0]
            .into_iter()
            .map(|m| m * power)
            .find(|&l| l <= target)
            .unwrap_or(power);
        let w = length * self.scale;
        let (x0, y) = match row {
            None => (self.width - 16.0 - w, self.top + self.plot_h - 10.0),
            Some(r) => (16.0, self.legend_row(r, 1) - 4.0),
        };
        let x1 = x0 + w;
        for (a, b) in [
            ((x0, y), (x1, y)),
            ((x0, y - 4.0), (x0, y + 4.0)),
            ((x1, y - 4.0), (x1, y + 4.0)),
        ] {
            self.add(segment(a, b, "#222", 1.2));
        }
        let label = format!("{}", polygrasp_geometry::Short(length));
        match row {
            None => self.text_px(0.5 * (x0 + x1), y - 7.0, &label, 11.0, "#222", "middle"),
            Some(_) => self.text_px(
                x1 + 8.0,
                y + 4.0,
                &format!("{label} (scale, in the file's units)"),
                12.0,
                "#222",
                "start",
            ),
        }
    }

    /// An arrow from `a` to `b`, its head `head` pixels long.
    pub fn arrow(&mut self, a: &Point, b: &Point, stroke: &str, width: f64, head: f64) {
        self.line(a, b, stroke, width, "");
        let dir = (b - a).normalize();
        let side = Vector::new(-dir.y, dir.x);
        let h = head / self.scale;
        let l = b - dir * h + side * (0.45 * h);
        let r = b - dir * h - side * (0.45 * h);
        self.polygon(&[*b, l, r], stroke, stroke, 0.5);
    }

    /// A filled wedge (a planar friction cone): apex, two unit directions, length in world units.
    pub fn wedge(&mut self, apex: &Point, d1: &Vector, d2: &Vector, length: f64, fill: &str) {
        let pts = [*apex, apex + d1 * length, apex + d2 * length];
        self.keep_off_outline(&pts, 1.0);
        let mut d = Data::new().move_to(self.px(&pts[0]));
        d = d
            .line_to(self.px(&pts[1]))
            .line_to(self.px(&pts[2]))
            .close();
        self.add(
            Path::new()
                .set("d", d)
                .set("fill", fill)
                .set("fill-opacity", 0.18)
                .set("stroke", fill)
                .set("stroke-opacity", 0.6)
                .set("stroke-width", 1),
        );
    }

    /// A circle of radius `r` in the drawing's units around `centre`, unfilled, stroked in
    /// `stroke` with `dash` (`""` for a solid line).
    pub fn circle(&mut self, centre: &Point, r: f64, stroke: &str, dash: &str) {
        let q = self.px(centre);
        let mut c = Circle::new()
            .set("cx", q.0)
            .set("cy", q.1)
            .set("r", r * self.scale())
            .set("fill", "none")
            .set("stroke", stroke)
            .set("stroke-width", 1.2);
        if !dash.is_empty() {
            c = c.set("stroke-dasharray", dash);
        }
        self.add(c);
    }

    /// A dot of `r` pixels.
    pub fn dot(&mut self, p: &Point, r: f64, fill: &str, stroke: &str) {
        let (x, y) = self.px(p);
        self.taken.push(Rect::of_dot(x, y, r + 1.5));
        let q = self.px(p);
        self.add(
            Circle::new()
                .set("cx", q.0)
                .set("cy", q.1)
                .set("r", r)
                .set("fill", fill)
                .set("stroke", stroke)
                .set("stroke-width", 1.2),
        );
    }

    /// A label at a world point, offset by `(dx, dy)` pixels; `anchor` `start`, `middle` or
    /// `end`. It is placed when the figure is finished: there if its box overlaps no mark and
    /// no other label, else at the first free spot around the point (see [`super::layout`]).
    pub fn text(
        &mut self,
        p: &Point,
        (dx, dy): (f64, f64),
        s: &str,
        size: f64,
        fill: &str,
        anchor: &str,
    ) {
        let at = self.px(p);
        let anchor = match anchor {
            "middle" => "middle",
            "end" => "end",
            _ => "start",
        };
        let mut spots = vec![(dx, dy, anchor)];
        spots.extend(around(dx.abs().max(dy.abs()).max(10.0)));
        self.labels.push(Request {
            at,
            spots,
            text: s.to_string(),
            size,
            fill: fill.to_string(),
            priority: 1,
            own: 1,
        });
    }

    /// Text at a pixel position, set there (a title, a legend, a caption), and kept off by the
    /// labels placed later.
    pub fn text_px(&mut self, x: f64, y: f64, s: &str, size: f64, fill: &str, anchor: &str) {
        self.taken.push(Rect::of_text(x, y, s, size, anchor));
        self.add(text_node(x, y, s, size, fill, anchor));
    }

    /// Labels `e0`, `e1`, ... just outside each edge, each where it is farthest from the
    /// `(edge, s)` places in `taken` (contacts, whose own labels sit there). On a polygon of more
    /// than `MAX_EDGE_LABELS` (64) edges only the edges in `taken` are labelled (a traced part's
    /// thousand labels would cover it, and placing them costs the square of their number).
    pub fn edge_labels(&mut self, polygon: &Polygon, taken: &[(usize, f64)]) {
        self.edge_labels_of(polygon, taken, Vector::zeros(), |_| true);
    }

    /// [`edge_labels`](Canvas::edge_labels) of the polygon moved by `shift` (a panel of a
    /// storyboard), for the edges `which` keeps.
    pub fn edge_labels_of(
        &mut self,
        polygon: &Polygon,
        taken: &[(usize, f64)],
        shift: Vector,
        which: impl Fn(usize) -> bool,
    ) {
        let px = 1.0 / self.scale;
        let many = polygon.num_edges() > MAX_EDGE_LABELS;
        for (i, e) in polygon.edges().iter().enumerate() {
            if !which(i) || (many && !taken.iter().any(|t| t.0 == i)) {
                continue;
            }
            let gap = |s: f64| {
                taken
                    .iter()
                    .filter(|t| t.0 == i)
                    .map(|t| (s - t.1).abs())
                    .fold(1.0, f64::min)
                    .min(0.2)
            };
            // The spots along the edge, just outside it, farthest from the contacts first (a
            // stable sort: of equals the middle, listed first, wins).
            let mut along = [0.5, 0.3, 0.7, 0.15, 0.85];
            along.sort_by(|a, b| gap(*b).total_cmp(&gap(*a)));
            let spot = |s: f64| self.px(&(e.point_at(s) - e.normal * (14.0 * px) + shift));
            let at = spot(along[0]);
            let mut spots: Vec<(f64, f64, &'static str)> = along
                .iter()
                .map(|&s| {
                    let q = spot(s);
                    (q.0 - at.0, q.1 - at.1 + 4.0, "middle")
                })
                .collect();
            let own = spots.len();
            spots.extend(super::layout::around(12.0));
            self.labels.push(Request {
                at,
                spots,
                text: format!("e{i}"),
                size: 11.0,
                fill: "#888".to_string(),
                priority: 2,
                own,
            });
        }
    }

    /// A legend row at the bottom: a swatch and its meaning, `row` from 0, `col` from 0 (two
    /// columns). A text wider than the page is wrapped onto lines of its own, and the rows
    /// after it move down.
    pub fn legend(&mut self, row: usize, col: usize, colour: &str, kind: Swatch, label: &str) {
        let x = 16.0 + col as f64 * self.width / 2.0;
        let lines = wrap(label, Face::Regular, 12.0, self.width - 16.0 - (x + 30.0));
        let y = self.legend_row(row, lines.len());
        match kind {
            Swatch::Line => self.add(segment((x, y - 4.0), (x + 22.0, y - 4.0), colour, 5.0)),
            Swatch::Dashed => self.add(
                segment((x, y - 4.0), (x + 22.0, y - 4.0), colour, 1.0)
                    .set("stroke-dasharray", "5 4"),
            ),
            Swatch::Box => self.add(
                Rectangle::new()
                    .set("x", x)
                    .set("y", y - 11.0)
                    .set("width", 22)
                    .set("height", 12)
                    .set("fill", colour)
                    .set("fill-opacity", 0.35)
                    .set("stroke", colour),
            ),
            Swatch::Dot => self.add(
                Circle::new()
                    .set("cx", x + 11.0)
                    .set("cy", y - 4.0)
                    .set("r", 5)
                    .set("fill", colour),
            ),
            Swatch::Ring => self.add(
                Circle::new()
                    .set("cx", x + 11.0)
                    .set("cy", y - 4.0)
                    .set("r", 5.5)
                    .set("fill", "none")
                    .set("stroke", colour)
                    .set("stroke-width", 1.2),
            ),
        }
        for (k, line) in lines.iter().enumerate() {
            let y = y + k as f64 * (LEGEND_LINE - 4.0);
            self.text_px(x + 30.0, y, line, 12.0, "#222", "start");
        }
    }

    /// The baseline of legend row `row`, which takes `lines` lines: below the plot and every
    /// row before it, with the lines those took.
    fn legend_row(&mut self, row: usize, lines: usize) -> f64 {
        if self.legend_lines.len() <= row {
            self.legend_lines.resize(row + 1, 1);
        }
        self.legend_lines[row] = self.legend_lines[row].max(lines);
        let above: usize = self.legend_lines[..row].iter().sum();
        let wrapped = above - row;
        self.top
            + self.plot_h
            + 26.0
            + row as f64 * LEGEND_LINE
            + wrapped as f64 * (LEGEND_LINE - 4.0)
    }

    /// A colour bar as a legend row: `colour(t)` for `t` from 0 to 1 left to right, labelled with
    /// `low` and `high` at its ends and `label` after it.
    pub fn colour_bar(
        &mut self,
        row: usize,
        col: usize,
        colour: impl Fn(f64) -> String,
        (low, high): (&str, &str),
        label: &str,
    ) {
        let x = 16.0 + col as f64 * self.width / 2.0;
        let y = self.legend_row(row, 1);
        let (steps, w) = (48, 2.5);
        self.text_px(x, y, low, 11.0, "#222", "start");
        let x = x + 8.0 + 7.0 * low.len() as f64;
        for k in 0..steps {
            let t = (k as f64 + 0.5) / steps as f64;
            self.add(
                Rectangle::new()
                    .set("x", x + w * k as f64)
                    .set("y", y - 10.0)
                    .set("width", w + 0.3)
                    .set("height", 10)
                    .set("fill", colour(t)),
            );
        }
        let end = x + w * steps as f64 + 4.0;
        self.text_px(end, y, &format!("{high}  {label}"), 11.0, "#222", "start");
    }

    /// Places every label (see [`super::layout`]), those of lower `priority` number first,
    /// each keeping off the marks, the strokes, the texts set in place, the title's lines
    /// (`heading`) and the labels (and leader lines) placed before it, and adds them on top of
    /// the drawing.
    fn place_labels(&mut self, heading: &[Rect], height: f64) {
        self.taken.extend_from_slice(heading);
        let bounds = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: self.width,
            y1: height,
        };
        let mut labels = std::mem::take(&mut self.labels);
        labels.sort_by_key(|l| l.priority);
        for label in &labels {
            let placed = place(label, &self.taken, &self.strokes, &bounds);
            self.taken.push(placed.rect);
            if let Some((a, b)) = placed.leader {
                self.strokes.push(Stroke { a, b, width: 0.6 });
                self.add(segment(a, b, label.fill.as_str(), 0.6));
            }
            self.add(text_node(
                placed.x,
                placed.y,
                &label.text,
                label.size,
                &label.fill,
                placed.anchor,
            ));
        }
    }

    /// The finished document, with a bold title and a line under it, each wrapped to the
    /// page's width (the drawing moving down by the lines they take beyond one each), and the
    /// page as tall as the legend needs.
    pub fn finish(mut self, title: &str, subtitle: &str) -> Document {
        let heading = Heading::new(self.width, title, &[subtitle], 13.0);
        let shift = heading.shift;
        let legend_end = self.legend_row(self.legend_lines.len(), 1) - 4.0;
        let height = (self.top + self.plot_h + self.bottom).max(legend_end);
        self.place_labels(&heading.boxes(), height);
        let mut g = Group::new();
        if shift > 0.0 {
            g = g.set("transform", format!("translate(0 {shift})"));
        }
        for item in self.items {
            g = g.add(item);
        }
        let mut document = white_page(self.width, height + shift);
        for line in heading.lines {
            let bold = line.face == Face::Bold;
            let mut text = Text::new(line.text)
                .set("x", 16)
                .set("y", line.y)
                .set("font-size", line.size)
                .set("font-family", "Helvetica, Arial, sans-serif")
                .set("fill", if bold { "#111" } else { "#333" });
            if bold {
                text = text.set("font-weight", "bold");
            }
            document = document.add(text);
        }
        document.add(g)
    }
}

/// A white page `width x height` pixels, its view box the same.
pub(crate) fn white_page(width: f64, height: f64) -> Document {
    Document::new()
        .set("viewBox", (0.0, 0.0, width, height))
        .set("width", width)
        .set("height", height)
        .add(
            Rectangle::new()
                .set("width", "100%")
                .set("height", "100%")
                .set("fill", "white"),
        )
}

/// The shape of a legend swatch.
#[derive(Debug, Clone, Copy)]
pub enum Swatch {
    /// A thick line.
    Line,
    /// A thin dashed line (a normal line).
    Dashed,
    /// A translucent box.
    Box,
    /// A dot.
    Dot,
    /// A ring, as a place marked but not taken.
    Ring,
}

/// The depth inside its edge (in the object's units) and the width (in pixels) of the band at
/// `level` (0 the first; fingers sharing an edge take the next levels): `5 + 7 level` and `width_px`
/// pixels where the object has room, and on an object `thickness` thick (`px` a pixel) at most
/// `0.15 + 0.2 level` of it deep and `0.12` of it wide, so that bands neither overlap nor reach
/// across a thin object.
pub fn band_inside(level: f64, width_px: f64, thickness: f64, px: f64) -> (f64, f64) {
    let width = width_px.min(0.12 * thickness / px).max(1.0);
    let depth = ((5.0 + 7.0 * level) * px).min((0.15 + 0.2 * level) * thickness);
    (depth, width)
}
