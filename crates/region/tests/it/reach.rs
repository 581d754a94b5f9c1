//! Disc fingers: the allowed sets against an independent computation (brute-force distances from
//! each disc centre to every other edge) on non-convex shapes, and the reference cases of an
//! independent implementation (`tests/data/accessibility.json`, 300 placements on a U).

use polygrasp_geometry::{Point, Polygon};
use polygrasp_region::reach::Reach;

fn segment_distance(p: &Point, a: &Point, b: &Point) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// The distance from the disc centre of `edge` at `s` to the boundary minus its own edge.
fn clearance(polygon: &Polygon, radius: f64, edge: usize, s: f64) -> f64 {
    let e = &polygon.edges()[edge];
    let c = e.point_at(s) - e.normal * radius;
    polygon
        .edges()
        .iter()
        .enumerate()
        .filter(|(j, _)| *j != edge)
        .map(|(_, o)| segment_distance(&c, &o.a, &o.b))
        .fold(f64::INFINITY, f64::min)
}

fn shapes() -> Vec<(&'static str, Polygon)> {
    let l = crate::support::l_shape();
    // A comb: four teeth 0.3 wide, gaps of 0.2 between them, 0.6 deep.
    let comb = Polygon::from_coords(&[
        [0.0, 0.0],
        [1.7, 0.0],
        [1.7, 1.0],
        [1.4, 1.0],
        [1.4, 0.4],
        [1.2, 0.4],
        [1.2, 1.0],
        [0.9, 1.0],
        [0.9, 0.4],
        [0.7, 0.4],
        [0.7, 1.0],
        [0.4, 1.0],
        [0.4, 0.4],
        [0.2, 0.4],
        [0.2, 1.0],
        [0.0, 1.0],
    ])
    .unwrap();
    vec![
        ("L", l),
        ("comb", comb),
        ("star", crate::support::pointed_star(5, 0.4)),
    ]
}

#[test]
fn allowed_sets_match_brute_force_distances_on_an_l_a_comb_and_a_star() {
    let mut compared = 0;
    let mut blocked = 0;
    for (name, polygon) in shapes() {
        for radius in [0.05, 0.09, 0.15, 0.3] {
            let reach = Reach::new(&polygon, radius, 0.0).unwrap();
            for edge in 0..polygon.num_edges() {
                for k in 0..2000 {
                    let s = (k as f64 + 0.5) / 2000.0;
                    let d = clearance(&polygon, radius, edge, s);
                    if (d - radius).abs() <= 1e-9 * radius {
                        continue;
                    }
                    compared += 1;
                    blocked += usize::from(d < radius);
                    assert_eq!(
                        reach.is_clear(edge, s),
                        d >= radius,
                        "{name} radius {radius} edge {edge} s {s}: clearance {d}"
                    );
                }
            }
        }
    }
    // The test has teeth: a good share of places is blocked.
    assert!(
        compared > 250_000 && blocked > 50_000,
        "{compared} {blocked}"
    );
}

#[test]
fn the_reference_accessibility_cases_agree() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/accessibility.json"
    ))
    .unwrap();
    let data: serde_json::Value = serde_json::from_str(&text).unwrap();
    let coords: Vec<[f64; 2]> = data["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect();
    let u = Polygon::from_coords(&coords).unwrap();
    let cases = data["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 300);
    let mut refused = 0;
    for case in cases {
        let radius = case["finger_radius"].as_f64().unwrap();
        let reach = Reach::new(&u, radius, 0.0).unwrap();
        let places: Vec<(usize, f64)> = case["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                (
                    c["edge"].as_u64().unwrap() as usize,
                    c["s"].as_f64().unwrap(),
                )
            })
            .collect();
        let expected = case["accessible"].as_bool().unwrap();
        refused += usize::from(!expected);
        assert_eq!(reach.check(&places).reachable, expected, "{case}");
    }
    assert_eq!(refused, 77);
}

#[test]
fn two_discs_and_a_spacing_exclude_exactly_the_places_too_close() {
    let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    let reach = Reach::new(&square, 0.1, 0.25).unwrap();
    // Another finger on edge 0 at s = 0.5; excluded on edge 0: discs closer than 0.2 (centres on
    // one line: |s - 0.5| < 0.2) or contacts closer than 0.25: |s - 0.5| < 0.25.
    let cut = reach.excluded_by(0, 0, 0.5);
    assert_eq!(cut.len(), 1);
    // (the tolerance of touching, 1e-9 of the spacing, shrinks it by 2.5e-10 either side)
    assert!(
        (cut[0].lo - 0.25).abs() < 1e-9 && (cut[0].hi - 0.75).abs() < 1e-9,
        "{cut:?}"
    );
    // On edge 1 (x = 1): contact (1, s) against (0.5, 0): sqrt(0.25 + s^2) < 0.25 never; discs
    // (1.1, s) against (0.5, -0.1): sqrt(0.36 + (s + 0.1)^2) < 0.2 never.
    assert!(reach.excluded_by(1, 0, 0.5).is_empty());
    // Against a brute-force check of pair_ok on edge 0 and edge 3 (x = 0).
    for e in [0, 3] {
        let cut = reach.excluded_by(e, 0, 0.3);
        for k in 0..1000 {
            let s = (k as f64 + 0.5) / 1000.0;
            let inside = cut.iter().any(|iv| iv.contains(s));
            assert_eq!(inside, !reach.pair_ok((e, s), (0, 0.3)), "edge {e} s {s}");
        }
    }
}
