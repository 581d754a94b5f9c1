//! Projections onto edges: the helpers behind the paper's points A to E' (§4.1, Figure 2).

use crate::{cross, Edge, Point, Vector};

/// The parameter `s` of the point of `edge` whose normal line passes through `p`: the foot of the
/// perpendicular from `p` to the edge's line, as a parameter along the edge.
///
/// The result is any real; it lies on the edge itself when it is in `[0, 1]`. (The paper's points
/// A and C of Figure 2.b are the feet of contacts 1 and 2 on edge 3.)
pub fn normal_foot(edge: &Edge, p: &Point) -> f64 {
    edge.parameter_of(p)
}

/// Where the line through `origin` with direction `dir` crosses the segment of `edge`: the edge
/// parameter `s` of the crossing, or `None` when the line is parallel to the edge (within
/// `1e-12` of the angle) or misses the closed segment.
///
/// (The paper's points B and D of Figure 2.c are where the perpendiculars to edge 1 through
/// contacts 1 and 2 cross edge 3.)
pub fn line_crosses_segment(edge: &Edge, origin: &Point, dir: &Vector) -> Option<f64> {
    line_crosses_line(edge, origin, dir).filter(|s| (0.0..=1.0).contains(s))
}

/// Where the line through `origin` with direction `dir` crosses the *line* of `edge`, as an edge
/// parameter (any real), or `None` when the lines are parallel (within `1e-12` of the angle).
pub fn line_crosses_line(edge: &Edge, origin: &Point, dir: &Vector) -> Option<f64> {
    let e = edge.b - edge.a;
    let denom = cross(dir, &e);
    if denom.abs() <= 1e-12 * dir.norm() * e.norm() {
        return None;
    }
    // origin + t dir = a + s e; crossing both sides with dir leaves s cross(dir, e).
    Some(cross(dir, &(origin - edge.a)) / denom)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn foot_of_a_point_above_the_middle_is_one_half() {
        let e = Edge::new(Point::new(0.0, 0.0), Point::new(4.0, 0.0));
        assert_eq!(normal_foot(&e, &Point::new(2.0, 3.0)), 0.5);
        assert_eq!(normal_foot(&e, &Point::new(-4.0, 1.0)), -1.0);
    }

    #[test]
    fn a_vertical_line_crosses_a_slanted_edge_where_expected() {
        // Edge from (0,0) to (2,2); the line x = 1.5 crosses it at s = 0.75.
        let e = Edge::new(Point::new(0.0, 0.0), Point::new(2.0, 2.0));
        let s = line_crosses_segment(&e, &Point::new(1.5, -7.0), &Vector::new(0.0, 1.0)).unwrap();
        assert!((s - 0.75).abs() < 1e-15);
        assert_eq!(
            line_crosses_segment(&e, &Point::new(3.0, 0.0), &Vector::new(0.0, 1.0)),
            None
        );
        assert_eq!(
            line_crosses_segment(&e, &Point::new(0.0, 1.0), &Vector::new(1.0, 1.0)),
            None
        );
    }
}
