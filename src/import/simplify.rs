//! Simplification with a bound: Ramer–Douglas–Peucker (the `geo` crate's), which keeps every
//! dropped vertex within `tolerance` of the kept outline, followed by the validation every verb
//! uses; where the simplified ring is not simple, the tolerance is halved until it is.

use super::ImportError;
use crate::geometry::Polygon;
use geo::{Coord, LineString, SimplifyIdx};

/// The most halvings of the tolerance tried before the outline is kept as read.
const HALVINGS: usize = 12;

/// The distance from `p` to the segment `a b`.
fn to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// The ring simplified within `tolerance` and simple, with the Hausdorff distance between the
/// vertices read and the simplified outline: each dropped vertex's distance to the chord that
/// replaced it (the kept vertices are vertices read, at distance 0).
pub fn simplify_simple(
    ring: &[[f64; 2]],
    tolerance: f64,
) -> Result<(Vec<[f64; 2]>, f64), ImportError> {
    let n = ring.len();
    if n < 3 {
        return Err(ImportError::file(format!(
            "the outline has {n} points: no polygon"
        )));
    }
    let mut coords: Vec<Coord<f64>> = ring.iter().map(|p| Coord { x: p[0], y: p[1] }).collect();
    coords.push(coords[0]);
    let read = LineString::new(coords);
    let at = |i: usize| ring[i % n];
    // The largest distance from a read point between kept `i` and `j` (ring indices, `j` may
    // pass `n`) to the chord `i j`.
    let span = |i: usize, j: usize| {
        (i + 1..j)
            .map(|k| to_segment(at(k), at(i), at(j)))
            .fold(0.0, f64::max)
    };
    let mut t = tolerance;
    for _ in 0..=HALVINGS {
        if t <= 0.0 {
            break;
        }
        // Ramer–Douglas–Peucker on the closed ring (its first point is always kept); then that
        // first point too is dropped where the chord over it stays within the bound.
        let mut idx = read.simplify_idx(t);
        idx.pop();
        if idx.len() > 3 {
            let (last, second) = (idx[idx.len() - 1], idx[1]);
            if span(last, second + n) <= t {
                idx.remove(0);
            }
        }
        let kept: Vec<[f64; 2]> = idx.iter().map(|&i| at(i)).collect();
        if kept.len() >= 3 && Polygon::from_coords(&kept).is_ok() {
            let h = (0..idx.len())
                .map(|k| {
                    let (i, j) = (idx[k], idx[(k + 1) % idx.len()]);
                    span(i, if j > i { j } else { j + n })
                })
                .fold(0.0, f64::max);
            return Ok((kept, h));
        }
        t /= 2.0;
    }
    Polygon::from_coords(ring)
        .map_err(|e| ImportError::file(format!("the outline is not a simple polygon: {e}")))?;
    Ok((ring.to_vec(), 0.0))
}
