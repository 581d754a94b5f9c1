//! Sharp corners restored in a traced outline.
//!
//! The iso-line of an anti-aliased (or hard) edge follows the edge to a fraction of a pixel, but
//! at a sharp corner it cuts across: the grey levels around a corner's pixel average both edges,
//! and the line turns through a short chamfer about half a pixel inside the corner. Where two
//! straight runs of the outline meet through such a chamfer, the corner is where their lines
//! meet: each run's line is fitted by least squares to the traced points along it (away from its
//! ends), and the points between the runs are replaced by the lines' intersection. Curves are
//! left alone: a run is straight only when at least [`RUN`] pixels of the outline lie within
//! [`STRAIGHT`] of one chord, and the runs must turn by at least [`TURN`] within [`GAP`] pixels
//! of outline, which no curve of radius above a few pixels does.

use geo::{Coord, LineString, SimplifyIdx};

/// How far from a chord the points of a straight run may lie (pixels).
pub const STRAIGHT: f64 = 0.25;
/// The least length of a straight run (pixels).
pub const RUN: f64 = 4.0;
/// The most outline between two runs that meet at a corner (pixels).
pub const GAP: f64 = 2.5;
/// The least turn at a corner (radians; 30 degrees).
pub const TURN: f64 = std::f64::consts::PI / 6.0;
/// The farthest a restored corner may be from the traced points it replaces (pixels).
pub const REACH: f64 = 1.5;

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The least-squares line through points: a point on it and its unit direction.
fn fit(points: &[[f64; 2]]) -> Option<([f64; 2], [f64; 2])> {
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0] / n, y + p[1] / n));
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    // The principal axis of the scatter.
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    Some(([mx, my], [angle.cos(), angle.sin()]))
}

/// Where two lines meet, unless they are nearly parallel.
fn meet(a: ([f64; 2], [f64; 2]), b: ([f64; 2], [f64; 2])) -> Option<[f64; 2]> {
    let (p, u) = a;
    let (q, v) = b;
    let cross = u[0] * v[1] - u[1] * v[0];
    if cross.abs() < TURN.sin() {
        return None;
    }
    let t = ((q[0] - p[0]) * v[1] - (q[1] - p[1]) * v[0]) / cross;
    Some([p[0] + t * u[0], p[1] + t * u[1]])
}

/// The traced ring with its sharp corners restored (see the module's doc); a ring without
/// corners comes back as it was.
pub fn restore(ring: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let n = ring.len();
    if n < 8 {
        return ring.to_vec();
    }
    let mut closed: Vec<Coord<f64>> = ring.iter().map(|p| Coord { x: p[0], y: p[1] }).collect();
    closed.push(closed[0]);
    let idx = LineString::new(closed).simplify_idx(STRAIGHT);
    // Straight runs: chords at least RUN long, as index ranges of the ring.
    let runs: Vec<(usize, usize)> = idx
        .windows(2)
        .filter(|w| dist(ring[w[0] % n], ring[w[1] % n]) >= RUN)
        .map(|w| (w[0], w[1]))
        .collect();
    if runs.len() < 2 {
        return ring.to_vec();
    }
    // The points of a run away from its ends (half a pixel of arc at each end is left out).
    let inner = |(i, j): (usize, usize)| -> Vec<[f64; 2]> {
        let (a, b) = (ring[i % n], ring[j % n]);
        (i..=j)
            .map(|k| ring[k % n])
            .filter(|&p| dist(p, a) >= 0.5 && dist(p, b) >= 0.5)
            .collect()
    };
    // Replacements: (first index replaced, last index replaced, the corner), on the ring's
    // indices (a range may wrap past n).
    let mut corners: Vec<(usize, usize, [f64; 2])> = Vec::new();
    for k in 0..runs.len() {
        let (a, b) = (runs[k], runs[(k + 1) % runs.len()]);
        let b_start = if b.0 < a.1 { b.0 + n } else { b.0 };
        if b_start < a.1 {
            continue;
        }
        let gap: f64 = (a.1..b_start)
            .map(|i| dist(ring[i % n], ring[(i + 1) % n]))
            .sum();
        if gap > GAP {
            continue;
        }
        let (Some(la), Some(lb)) = (fit(&inner(a)), fit(&inner((b.0, b.1)))) else {
            continue;
        };
        let Some(p) = meet(la, lb) else { continue };
        let between: Vec<[f64; 2]> = (a.1..=b_start).map(|i| ring[i % n]).collect();
        if between
            .iter()
            .map(|&q| dist(p, q))
            .fold(f64::INFINITY, f64::min)
            > REACH
        {
            continue;
        }
        corners.push((a.1, b_start, p));
    }
    if corners.is_empty() {
        return ring.to_vec();
    }
    // Rebuild: every index not inside a replaced range, each range as its corner.
    let mut replaced = vec![None; n];
    let mut skip = vec![false; n];
    for &(first, last, p) in &corners {
        replaced[first % n] = Some(p);
        for i in first + 1..=last {
            skip[i % n] = true;
        }
    }
    (0..n)
        .filter(|&i| !skip[i] || replaced[i].is_some())
        .map(|i| replaced[i].unwrap_or(ring[i]))
        .collect()
}
