//! SVG drawings: every filled shape (paths, polygons, rects, circles, ellipses: usvg turns them
//! all into paths) with its transforms applied, curves flattened within the tolerance, in the
//! SVG's physical unit where its `width` carries one, y up. External references are refused
//! before anything is parsed: nothing is ever fetched.

use super::{pick, ImportError, ImportOptions, Outline};
use usvg::tiny_skia_path::{PathSegment, Point};

/// A closed ring read, with the element that drew it.
type Named = (Vec<[f64; 2]>, String);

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

/// The filled closed rings of a group and its children, each with the element that drew it;
/// stroke-only elements and open paths are passed over, each with the reason in `passed`.
fn rings(
    group: &usvg::Group,
    tol: f64,
    out: &mut Vec<Named>,
    curves: &mut bool,
    passed: &mut Vec<ImportError>,
) {
    for (k, node) in group.children().iter().enumerate() {
        match node {
            usvg::Node::Group(g) => rings(g, tol, out, curves, passed),
            usvg::Node::Path(path) => {
                let name = if path.id().is_empty() {
                    format!("path {}", k + 1)
                } else {
                    format!("'{}'", path.id())
                };
                if path.fill().is_none() {
                    passed.push(ImportError::file(format!(
                        "element {name} is stroked, not filled: a part is a filled closed shape"
                    )));
                    continue;
                }
                match path_rings(path, &name, tol, curves) {
                    Ok(mut found) => out.append(&mut found),
                    Err(e) => passed.push(e),
                }
            }
            usvg::Node::Image(_) | usvg::Node::Text(_) => {}
        }
    }
}

/// The closed rings of one filled path element, its transforms applied and curves flattened
/// within `tol`; an open subpath refuses the element.
fn path_rings(
    path: &usvg::Path,
    name: &str,
    tol: f64,
    curves: &mut bool,
) -> Result<Vec<Named>, ImportError> {
    let tr = path.abs_transform();
    let map = |p: Point| {
        let (x, y) = (f64::from(p.x), f64::from(p.y));
        [
            f64::from(tr.sx) * x + f64::from(tr.kx) * y + f64::from(tr.tx),
            f64::from(tr.ky) * x + f64::from(tr.sy) * y + f64::from(tr.ty),
        ]
    };
    let mut out = Vec::new();
    let mut ring: Vec<[f64; 2]> = Vec::new();
    let mut closed = true;
    let finish = |ring: &mut Vec<[f64; 2]>, closed: bool, out: &mut Vec<_>| {
        if ring.len() > 1 {
            if !closed && ring.first() != ring.last() {
                return Err(ImportError::file(format!(
                    "element {name} has an open path: a part is a filled closed shape"
                )));
            }
            out.push((std::mem::take(ring), name.to_string()));
        }
        ring.clear();
        Ok(())
    };
    for seg in path.data().segments() {
        match seg {
            PathSegment::MoveTo(p) => {
                finish(&mut ring, closed, &mut out)?;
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
                finish(&mut ring, true, &mut out)?;
            }
        }
    }
    finish(&mut ring, closed, &mut out)?;
    Ok(out)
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
    let mut passed = Vec::new();
    rings(tree.root(), tol, &mut found, &mut curves, &mut passed);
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
        return Err(passed
            .into_iter()
            .next()
            .unwrap_or_else(|| ImportError::file("no filled closed shape in the drawing")));
    }
    // A background covering the whole page (a figure's white page) is not a part, where there
    // is anything else.
    let page = |r: &[[f64; 2]]| {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in r {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let (pw, ph) = (w * per_px, h * per_px);
        lo[0] <= 1e-6 * pw
            && lo[1] <= 1e-6 * ph
            && hi[0] >= pw * (1.0 - 1e-6)
            && hi[1] >= ph * (1.0 - 1e-6)
    };
    if found.iter().any(|(_, r, _)| !page(r)) {
        found.retain(|(_, r, _)| !page(r));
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
    if !passed.is_empty() {
        left_out.push(format!(
            "{} open or stroke-only element{} passed over",
            passed.len(),
            if passed.len() == 1 { "" } else { "s" }
        ));
    }
    Ok(Outline {
        read: format!("read {name} of {} points{curve_words}", ring.len()),
        ring,
        left_out,
        unit,
        default_tolerance: 0.0,
    })
}
