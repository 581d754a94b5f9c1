//! SVG drawings: every filled shape (paths, polygons, rects, circles, ellipses: usvg turns them
//! all into paths) with its transforms applied, curves flattened within the tolerance, in the
//! SVG's physical unit where its `width` carries one, y up. External references are refused
//! before anything is parsed: nothing is ever fetched.

use super::{pick, ImportError, ImportOptions, Outline};
use usvg::tiny_skia_path::{PathSegment, Point};

/// The flattening bound of curves when no tolerance is given, as a fraction of the drawing's
/// diagonal.
const CURVE_FRACTION: f64 = 1e-4;

/// The unit the root's `width` is in, and millimetres (or that unit) per px of usvg's.
fn unit(doc: &usvg::roxmltree::Document) -> (&'static str, f64) {
    let width = doc.root_element().attribute("width").unwrap_or("").trim();
    for (suffix, name, per_px) in [
        ("mm", "mm", 25.4 / 96.0),
        ("cm", "cm", 2.54 / 96.0),
        ("in", "in", 1.0 / 96.0),
        ("pt", "pt", 72.0 / 96.0),
    ] {
        if width.ends_with(suffix) {
            return (name, per_px);
        }
    }
    ("", 1.0)
}

/// Refuses an element referring to anything outside the document.
fn refuse_external(doc: &usvg::roxmltree::Document) -> Result<(), ImportError> {
    for node in doc.descendants().filter(|n| n.is_element()) {
        for a in node.attributes() {
            if a.name() == "href" {
                let v = a.value().trim();
                if !(v.starts_with('#') || v.starts_with("data:")) {
                    let line = doc.text_pos_at(node.range().start).row;
                    return Err(ImportError::file(format!(
                        "<{}> at line {line} refers to '{v}' outside the file: import never fetches; embed it or remove it",
                        node.tag_name().name()
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Points along a quadratic or cubic Bézier (its first point excluded), enough that the
/// polyline stays within `tol` of the curve: a uniform split into `n` pieces is within
/// `max|B''| / (8 n^2)`, and `max|B''|` is `2 |p0 - 2 p1 + p2|` for a quadratic and at most `6
/// max(|p0 - 2 p1 + p2|, |p1 - 2 p2 + p3|)` for a cubic.
fn flatten(p: &[[f64; 2]], tol: f64, out: &mut Vec<[f64; 2]>) {
    let dd = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (a[0] - 2.0 * b[0] + c[0]).hypot(a[1] - 2.0 * b[1] + c[1])
    };
    let second = if p.len() == 3 {
        2.0 * dd(p[0], p[1], p[2])
    } else {
        6.0 * dd(p[0], p[1], p[2]).max(dd(p[1], p[2], p[3]))
    };
    let n = ((second / (8.0 * tol)).sqrt().ceil() as usize).clamp(1, 10_000);
    for k in 1..=n {
        let t = k as f64 / n as f64;
        let u = 1.0 - t;
        let q = if p.len() == 3 {
            [
                u * u * p[0][0] + 2.0 * u * t * p[1][0] + t * t * p[2][0],
                u * u * p[0][1] + 2.0 * u * t * p[1][1] + t * t * p[2][1],
            ]
        } else {
            let (a, b, c, d) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
            [
                a * p[0][0] + b * p[1][0] + c * p[2][0] + d * p[3][0],
                a * p[0][1] + b * p[1][1] + c * p[2][1] + d * p[3][1],
            ]
        };
        out.push(q);
    }
}

/// The filled rings of a group and its children, each with the element that drew it.
fn rings(
    group: &usvg::Group,
    tol: f64,
    out: &mut Vec<(Vec<[f64; 2]>, String)>,
    curves: &mut bool,
) -> Result<(), ImportError> {
    for (k, node) in group.children().iter().enumerate() {
        match node {
            usvg::Node::Group(g) => rings(g, tol, out, curves)?,
            usvg::Node::Path(path) => {
                let name = if path.id().is_empty() {
                    format!("path {}", k + 1)
                } else {
                    format!("'{}'", path.id())
                };
                if path.fill().is_none() {
                    return Err(ImportError::file(format!(
                        "element {name} is stroked, not filled: a part is a filled closed shape"
                    )));
                }
                let tr = path.abs_transform();
                let map = |p: Point| {
                    let (x, y) = (f64::from(p.x), f64::from(p.y));
                    [
                        f64::from(tr.sx) * x + f64::from(tr.kx) * y + f64::from(tr.tx),
                        f64::from(tr.ky) * x + f64::from(tr.sy) * y + f64::from(tr.ty),
                    ]
                };
                let mut ring: Vec<[f64; 2]> = Vec::new();
                let mut closed = true;
                let finish = |ring: &mut Vec<[f64; 2]>, closed: bool, out: &mut Vec<_>| {
                    if ring.len() > 1 {
                        let ends_at_start = ring.first() == ring.last();
                        if !closed && !ends_at_start {
                            return Err(ImportError::file(format!(
                                "element {name} has an open path: a part is a filled closed shape"
                            )));
                        }
                        out.push((std::mem::take(ring), name.clone()));
                    }
                    ring.clear();
                    Ok(())
                };
                for seg in path.data().segments() {
                    match seg {
                        PathSegment::MoveTo(p) => {
                            finish(&mut ring, closed, out)?;
                            closed = false;
                            ring.push(map(p));
                        }
                        PathSegment::LineTo(p) => ring.push(map(p)),
                        PathSegment::QuadTo(a, b) => {
                            *curves = true;
                            let start = *ring.last().unwrap_or(&map(a));
                            flatten(&[start, map(a), map(b)], tol, &mut ring);
                        }
                        PathSegment::CubicTo(a, b, c) => {
                            *curves = true;
                            let start = *ring.last().unwrap_or(&map(a));
                            flatten(&[start, map(a), map(b), map(c)], tol, &mut ring);
                        }
                        PathSegment::Close => {
                            closed = true;
                            finish(&mut ring, true, out)?;
                        }
                    }
                }
                finish(&mut ring, closed, out)?;
            }
            usvg::Node::Image(_) | usvg::Node::Text(_) => {}
        }
    }
    Ok(())
}

/// Reads an SVG document's largest filled outline (or `--select`'s).
pub fn read(text: &str, options: &ImportOptions) -> Result<Outline, ImportError> {
    let doc = usvg::roxmltree::Document::parse(text)
        .map_err(|e| ImportError::file(format!("not SVG: {e}")))?;
    refuse_external(&doc)?;
    let (unit, per_px) = unit(&doc);
    let tree = usvg::Tree::from_str(text, &usvg::Options::default())
        .map_err(|e| ImportError::file(format!("not SVG: {e}")))?;
    let size = tree.size();
    let (w, h) = (f64::from(size.width()), f64::from(size.height()));
    // Curves are flattened in px; the tolerance is in the file's unit.
    let tol = match options.tolerance {
        Some(t) if t > 0.0 => t / per_px,
        _ => CURVE_FRACTION * w.hypot(h),
    };
    let mut found = Vec::new();
    let mut curves = false;
    rings(tree.root(), tol, &mut found, &mut curves)?;
    let mut found: Vec<(f64, Vec<[f64; 2]>, String)> = found
        .into_iter()
        .map(|(r, name)| {
            let ring =
                super::open_ring(r.into_iter().map(|p| [p[0] * per_px, (h - p[1]) * per_px]));
            (super::signed_area(&ring).abs() / 2.0, ring, name)
        })
        .filter(|(a, r, _)| *a > 0.0 && r.len() >= 3)
        .collect();
    if found.is_empty() {
        return Err(ImportError::file("no filled closed shape in the drawing"));
    }
    found.sort_by(|a, b| b.0.total_cmp(&a.0));
    let count = found.len();
    let at = pick(&options.select, count, "filled outlines")?;
    let (_, ring, name) = found.swap_remove(at);
    let mut left_out = Vec::new();
    if count > 1 {
        left_out.push(format!(
            "{} other outline{} left out (holes and other shapes; --select N takes one by decreasing area)",
            count - 1,
            if count == 2 { "" } else { "s" }
        ));
    }
    let curve_words = if curves {
        format!(" (curves flattened within {:.3e})", tol * per_px)
    } else {
        String::new()
    };
    Ok(Outline {
        read: format!("read {name} of {} points{curve_words}", ring.len()),
        ring,
        left_out,
        unit,
        default_tolerance: 0.0,
    })
}
