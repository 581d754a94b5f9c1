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
    if ring.len() < 3 {
        return Err(ImportError::file(format!(
            "the outline has {} points: no polygon",
            ring.len()
        )));
    }
    let closed = |r: &[[f64; 2]]| {
        let mut c: Vec<Coord<f64>> = r.iter().map(|p| Coord { x: p[0], y: p[1] }).collect();
        c.push(c[0]);
        LineString::new(c)
    };
    let read = closed(ring);
    let mut t = tolerance;
    for _ in 0..=HALVINGS {
        if t <= 0.0 {
            break;
        }
        let idx = read.simplify_idx(t);
        let at = |i: usize| ring[i % ring.len()];
        let kept = super::open_ring(idx.iter().map(|&i| at(i)));
        if kept.len() >= 3 && Polygon::from_coords(&kept).is_ok() {
            let h = idx
                .windows(2)
                .flat_map(|w| (w[0] + 1..w[1]).map(move |k| (k, w[0], w[1])))
                .map(|(k, i, j)| to_segment(at(k), at(i), at(j)))
                .fold(0.0, f64::max);
            return Ok((kept, h));
        }
        t /= 2.0;
    }
    Polygon::from_coords(ring)
        .map_err(|e| ImportError::file(format!("the outline is not a simple polygon: {e}")))?;
    Ok((ring.to_vec(), 0.0))
}
