//! Where labels go: every text's box from the shipped font's advance widths, and a placement
//! step that puts each label where its box overlaps no other label and no mark (a contact's
//! dot, a bar) and crosses no stroke (an edge, an arrow, a normal line), trying the spots around
//! its point in order, or else the spot of least cost; a label that ends up far from its point
//! gets a leader line back to it.

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Point;

/// The advance widths of DejaVu Sans (the font figures are set in, `assets/fonts`) for ASCII
/// 32 to 126, in 1/2048 em, read from its `hmtx` table.
const ADVANCES: [u16; 95] = [
    651, 821, 942, 1716, 1303, 1946, 1597, 563, 799, 799, 1024, 1716, 651, 739, 651, 690, 1303,
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690, 690, 1716, 1716, 1716, 1087, 2048,
    1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604, 604, 1343, 1141, 1767, 1532, 1612, 1235,
    1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799, 690, 799, 1716, 1024, 1024,
    1255, 1300, 1126, 1300, 1260, 721, 1300, 1298, 569, 569, 1186, 569, 1995, 1298, 1253, 1300,
    1300, 842, 1067, 803, 1298, 1212, 1675, 1212, 1212, 1075, 1303, 690, 1303, 1716,
];

/// The same of DejaVu Sans Bold (titles), from its `hmtx` table.
const ADVANCES_BOLD: [u16; 95] = [
    713, 934, 1067, 1716, 1425, 2052, 1786, 627, 936, 936, 1071, 1716, 778, 850, 778, 748, 1425,
    1425, 1425, 1425, 1425, 1425, 1425, 1425, 1425, 1425, 819, 819, 1716, 1716, 1716, 1188, 2048,
    1585, 1561, 1503, 1700, 1399, 1399, 1681, 1714, 762, 762, 1587, 1305, 2038, 1714, 1741, 1501,
    1741, 1577, 1475, 1397, 1663, 1585, 2259, 1579, 1483, 1485, 936, 748, 936, 1716, 1024, 1024,
    1382, 1466, 1214, 1466, 1389, 891, 1466, 1458, 702, 702, 1362, 702, 2134, 1458, 1407, 1466,
    1466, 1010, 1219, 979, 1458, 1335, 1892, 1321, 1335, 1192, 1458, 748, 1458, 1716,
];

/// The two faces figures are set in, both shipped (`assets/fonts`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    /// DejaVu Sans: labels, legends, subtitles.
    Regular,
    /// DejaVu Sans Bold: titles.
    Bold,
}

impl Face {
    /// The width in pixels of `text` set in this face at `size` pixels (characters beyond
    /// ASCII counted as a digit, about what `°`, `–`, `≥` take).
    ///
    /// ```
    /// use polygrasp_region::svg::layout::Face;
    /// let w = |face: Face| face.width("e0", 11.0);
    /// assert!((w(Face::Regular) - 11.0 * (1260.0 + 1303.0) / 2048.0).abs() < 1e-12);
    /// assert!((w(Face::Bold) - 11.0 * (1389.0 + 1425.0) / 2048.0).abs() < 1e-12);
    /// ```
    pub fn width(self, text: &str, size: f64) -> f64 {
        let table = match self {
            Face::Regular => &ADVANCES,
            Face::Bold => &ADVANCES_BOLD,
        };
        let digit = table[usize::from(b'0' - 32)];
        let units: u32 = text
            .chars()
            .map(|c| {
                let code = c as u32;
                u32::from(if (32..127).contains(&code) {
                    table[(code - 32) as usize]
                } else {
                    digit
                })
            })
            .sum();
        size * f64::from(units) / 2048.0
    }
}

/// The width in pixels of `text` set in DejaVu Sans at `size` pixels ([`Face::width`] of the
/// regular face).
///
/// ```
/// use polygrasp_region::svg::layout::text_width;
/// assert!((text_width("e0", 11.0) - 11.0 * (1260.0 + 1303.0) / 2048.0).abs() < 1e-12);
/// ```
pub fn text_width(text: &str, size: f64) -> f64 {
    Face::Regular.width(text, size)
}

/// `text` broken at spaces into lines at most `width` pixels wide when set in `face` at `size`
/// pixels (a word longer than that stands alone on its line), as few lines as fit and of
/// balanced lengths: the narrowest width that needs no more lines than `width` does, so that no
/// word is left alone on a last line ("... cube after / them").
///
/// ```
/// use polygrasp_region::svg::layout::{wrap, Face};
/// let text = "goal places; a hollow dot is where the finger was";
/// let lines = wrap(text, Face::Regular, 12.0, 150.0);
/// assert_eq!(lines.join(" "), text);
/// assert!(lines.len() > 1 && lines.iter().all(|l| Face::Regular.width(l, 12.0) <= 150.0));
/// assert_eq!(wrap("short", Face::Bold, 12.0, 150.0), ["short"]);
/// ```
pub fn wrap(text: &str, face: Face, size: f64, width: f64) -> Vec<String> {
    let greedy = fill(text, face, size, width);
    if greedy.len() < 2 {
        return greedy;
    }
    // Bisect on the width: the count of lines only grows as the width shrinks.
    let (mut lo, mut hi) = (0.0, width);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if fill(text, face, size, mid).len() <= greedy.len() {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    fill(text, face, size, hi)
}

/// Greedy filling: each line takes words while they fit in `width`.
fn fill(text: &str, face: Face, size: f64, width: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(line) if face.width(&format!("{line} {word}"), size) <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// A box in pixels, `x0 <= x1`, `y0 <= y1` (y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left.
    pub x0: f64,
    /// Top.
    pub y0: f64,
    /// Right.
    pub x1: f64,
    /// Bottom.
    pub y1: f64,
}

impl Rect {
    /// The box of a text at `(x, y)` (its baseline), `size` pixels, `anchor` `start`, `middle`
    /// or `end`: from the font's cap height above the baseline to its descent below.
    pub fn of_text(x: f64, y: f64, text: &str, size: f64, anchor: &str) -> Rect {
        Rect::of_text_in(Face::Regular, x, y, text, size, anchor)
    }

    /// [`Rect::of_text`] for a text set in `face`.
    pub fn of_text_in(face: Face, x: f64, y: f64, text: &str, size: f64, anchor: &str) -> Rect {
        let w = face.width(text, size);
        let x0 = match anchor {
            "middle" => x - 0.5 * w,
            "end" => x - w,
            _ => x,
        };
        Rect {
            x0,
            y0: y - 0.76 * size,
            x1: x0 + w,
            y1: y + 0.24 * size,
        }
    }

    /// The square about a dot of radius `r` at `(x, y)`.
    pub fn of_dot(x: f64, y: f64, r: f64) -> Rect {
        Rect {
            x0: x - r,
            y0: y - r,
            x1: x + r,
            y1: y + r,
        }
    }

    /// The area two boxes share (0 when they only touch).
    pub fn overlap(&self, other: &Rect) -> f64 {
        let w = self.x1.min(other.x1) - self.x0.max(other.x0);
        let h = self.y1.min(other.y1) - self.y0.max(other.y0);
        if w > 0.0 && h > 0.0 {
            w * h
        } else {
            0.0
        }
    }
}

/// A line a label should not cross (an edge of the object, an arrow, a dashed normal line), in
/// pixels, with its width.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    /// One end.
    pub a: (f64, f64),
    /// The other end.
    pub b: (f64, f64),
    /// Its width in pixels.
    pub width: f64,
}

impl Stroke {
    /// How long a piece of the stroke lies in `rect` (grown by half the stroke's width): 0 when
    /// the stroke passes by.
    ///
    /// ```
    /// use polygrasp_region::svg::layout::{Rect, Stroke};
    /// let r = Rect { x0: 0.0, y0: 0.0, x1: 10.0, y1: 4.0 };
    /// let across = Stroke { a: (-5.0, 2.0), b: (20.0, 2.0), width: 1.0 };
    /// assert!((across.length_in(&r) - 11.0).abs() < 1e-12);
    /// let by = Stroke { a: (-5.0, 6.0), b: (20.0, 6.0), width: 1.0 };
    /// assert_eq!(by.length_in(&r), 0.0);
    /// let short = Stroke { a: (-9.0, 2.0), b: (-1.0, 2.0), width: 1.0 };
    /// assert_eq!(short.length_in(&r), 0.0);
    /// ```
    pub fn length_in(&self, rect: &Rect) -> f64 {
        let h = 0.5 * self.width;
        // A stroke whose own box misses the grown rectangle passes by (the common case on an
        // outline of thousands of edges: skip the clip).
        if self.a.0.max(self.b.0) < rect.x0 - h
            || self.a.0.min(self.b.0) > rect.x1 + h
            || self.a.1.max(self.b.1) < rect.y0 - h
            || self.a.1.min(self.b.1) > rect.y1 + h
        {
            return 0.0;
        }
        let grown = Aabb::new(
            Point::new(rect.x0 - h, rect.y0 - h),
            Point::new(rect.x1 + h, rect.y1 + h),
        );
        let from = Point::new(self.a.0, self.a.1);
        let along = Point::new(self.b.0, self.b.1) - from;
        // The line's piece in the box, cut to the segment (parry's `clip_segment` clips the
        // whole line, so it answers for a segment that stops short of the box too).
        grown
            .clip_line_parameters(&from, &along)
            .map_or(0.0, |(t0, t1)| {
                (t1.min(1.0) - t0.max(0.0)).max(0.0) * along.norm()
            })
    }
}

/// What a pixel of stroke inside a label's box costs, against a square pixel of overlap with a
/// label or a mark: a label crosses a line sooner than it covers another text.
const STROKE_COST: f64 = 3.0;

/// A label to place: its point, the spots to try (pixel offsets of the baseline anchor, with
/// their anchor), its text.
#[derive(Debug, Clone)]
pub(crate) struct Request {
    pub(crate) at: (f64, f64),
    pub(crate) spots: Vec<(f64, f64, &'static str)>,
    pub(crate) text: String,
    pub(crate) size: f64,
    pub(crate) fill: String,
    pub(crate) priority: u8,
    /// How many of the first spots are the label's own places (an edge's label anywhere along
    /// it), which need no leader line however far from `at`.
    pub(crate) own: usize,
}

/// A placed label: where its text goes, and a leader line from its point when it had to move
/// away from the spot asked and sits far from its point.
#[derive(Debug, Clone)]
pub(crate) struct Placed {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) anchor: &'static str,
    pub(crate) leader: Option<((f64, f64), (f64, f64))>,
    pub(crate) rect: Rect,
}

/// The spots around a point at `d` pixels, after the ones asked: right, left, above, below and
/// the four diagonals, then the same twice as far.
pub(crate) fn around(d: f64) -> Vec<(f64, f64, &'static str)> {
    let mut spots = Vec::new();
    for k in [1.0, 2.0] {
        let d = d * k;
        spots.extend([
            (d, 4.0, "start"),
            (-d, 4.0, "end"),
            (0.0, -d, "middle"),
            (0.0, d + 8.0, "middle"),
            (0.7 * d, -0.7 * d, "start"),
            (-0.7 * d, -0.7 * d, "end"),
            (0.7 * d, 0.7 * d + 8.0, "start"),
            (-0.7 * d, 0.7 * d + 8.0, "end"),
        ]);
    }
    spots
}

/// Places `request` against the boxes already taken (`taken`, labels and marks) and the strokes
/// drawn (`strokes`) inside `bounds`: the first spot whose box overlaps nothing, crosses
/// nothing and stays inside, else the spot of least cost (out of bounds and strokes counted as
/// overlap); with a leader line when the spot is not one of the label's own and its box is more
/// than [`LEADER_GAP`] pixels from the point.
pub(crate) fn place(
    request: &Request,
    taken: &[Rect],
    strokes: &[Stroke],
    bounds: &Rect,
) -> Placed {
    let (px, py) = request.at;
    let cost = |r: &Rect| -> f64 {
        let outside = (bounds.x0 - r.x0).max(0.0)
            + (r.x1 - bounds.x1).max(0.0)
            + (bounds.y0 - r.y0).max(0.0)
            + (r.y1 - bounds.y1).max(0.0);
        taken.iter().map(|t| t.overlap(r)).sum::<f64>()
            + STROKE_COST * strokes.iter().map(|l| l.length_in(r)).sum::<f64>()
            + 100.0 * outside
    };
    let mut best: Option<(f64, usize, Rect)> = None;
    for (i, &(dx, dy, anchor)) in request.spots.iter().enumerate() {
        let r = Rect::of_text(px + dx, py + dy, &request.text, request.size, anchor);
        let c = cost(&r);
        if c == 0.0 {
            return Placed {
                x: px + dx,
                y: py + dy,
                anchor,
                leader: if i < request.own {
                    None
                } else {
                    leader((px, py), &r)
                },
                rect: r,
            };
        }
        if best.is_none_or(|(b, _, _)| c < b) {
            best = Some((c, i, r));
        }
    }
    let (_, i, rect) = best.expect("a label has at least one spot");
    let (dx, dy, anchor) = request.spots[i];
    Placed {
        x: px + dx,
        y: py + dy,
        anchor,
        leader: (i >= request.own)
            .then(|| leader((px, py), &rect))
            .flatten(),
        rect,
    }
}

/// A leader line from a label's point to the nearest point of its box, when the box is more
/// than [`LEADER_GAP`] pixels away (a label that near reads as its point's without one).
fn leader(point: (f64, f64), rect: &Rect) -> Option<((f64, f64), (f64, f64))> {
    let near = (
        point.0.clamp(rect.x0, rect.x1),
        point.1.clamp(rect.y0, rect.y1),
    );
    ((near.0 - point.0).hypot(near.1 - point.1) > LEADER_GAP).then_some((point, near))
}

/// How far, in pixels, a label's box may be from its point without a leader line.
const LEADER_GAP: f64 = 16.0;

/// One line of a figure's heading: its text, baseline, size in pixels and face.
#[derive(Debug, Clone)]
pub(crate) struct HeadingLine {
    pub(crate) text: String,
    pub(crate) y: f64,
    pub(crate) size: f64,
    pub(crate) face: Face,
}

/// A figure's title (bold, 16 px, lines 19 px apart from a baseline at 24) and subtitle lines
/// (of `size` px, 16 px apart from 20 px under the title), each wrapped to a page `width` wide,
/// and how far the drawing must move down for the lines the wrapping added: the drawing is laid
/// out for one title line and one line per subtitle line asked.
#[derive(Debug, Clone)]
pub(crate) struct Heading {
    pub(crate) lines: Vec<HeadingLine>,
    pub(crate) shift: f64,
}

impl Heading {
    pub(crate) fn new(width: f64, title: &str, subtitle: &[&str], size: f64) -> Heading {
        let room = width - 32.0;
        let title_lines = wrap(title, Face::Bold, 16.0, room);
        let subtitle_lines: Vec<String> = subtitle
            .iter()
            .flat_map(|l| wrap(l, Face::Regular, size, room))
            .collect();
        let below = 44.0 + (title_lines.len() - 1) as f64 * 19.0;
        let shift = below - 44.0 + (subtitle_lines.len() - subtitle.len()) as f64 * 16.0;
        let titles = title_lines
            .into_iter()
            .enumerate()
            .map(|(k, text)| HeadingLine {
                text,
                y: 24.0 + 19.0 * k as f64,
                size: 16.0,
                face: Face::Bold,
            });
        let subtitles = subtitle_lines
            .into_iter()
            .enumerate()
            .map(|(k, text)| HeadingLine {
                text,
                y: below + 16.0 * k as f64,
                size,
                face: Face::Regular,
            });
        Heading {
            lines: titles.chain(subtitles).collect(),
            shift,
        }
    }

    /// The lines' boxes in the frame of the drawing under them (which is moved by `shift`).
    pub(crate) fn boxes(&self) -> Vec<Rect> {
        self.lines
            .iter()
            .map(|l| Rect::of_text_in(l.face, 16.0, l.y - self.shift, &l.text, l.size, "start"))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::{fill, wrap, Face};

    #[test]
    fn a_wrapped_line_leaves_no_word_alone() {
        let text = "fingers 1, 2, 3 on the edges named under each panel (models FFF, mu 0.4); \
                    closure fraction of the (s1, s2, s3) cube after them";
        let all_but_last = text.trim_end_matches(" them");
        let width = Face::Regular.width(all_but_last, 11.0) + 1.0;
        // Greedy filling leaves the last word alone on its line.
        assert_eq!(
            fill(text, Face::Regular, 11.0, width).last().unwrap(),
            "them"
        );
        // Balanced: as few lines, each of many words, neither much over half the text.
        let lines = wrap(text, Face::Regular, 11.0, width);
        assert_eq!(lines.len(), 2);
        assert_eq!(lines.join(" "), text);
        let total = Face::Regular.width(text, 11.0);
        for line in &lines {
            assert!(line.split(' ').count() >= 8, "{lines:?}");
            assert!(Face::Regular.width(line, 11.0) < 0.6 * total, "{lines:?}");
        }
    }
}
