//! What the unit tests share: the shipped hexagon and a seeded stream of uniform numbers.

/// The shipped hexagon's vertices (`assets/objects/hexagon.json`): opposite sides antiparallel
/// within rounding only.
pub(crate) const HEXAGON: [[f64; 2]; 6] = [
    [1.0, 0.0],
    [0.5000000000000001, 0.8660254037844386],
    [-0.4999999999999998, 0.8660254037844387],
    [-1.0, 1.2e-16],
    [-0.5000000000000004, -0.8660254037844384],
    [0.49999999999999933, -0.866025403784439],
];

/// Uniform numbers in `[0, 1)` from a xorshift generator seeded with `seed` (nonzero).
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut x = seed;
    move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The unit square (sides exactly parallel and at right angles, dyadic points), the shipped
/// hexagon (opposite sides antiparallel within rounding only) and a triangle: the polygons the
/// exact-zero tests range over.
pub(crate) fn square_hexagon_triangle() -> [polygrasp_geometry::Polygon; 3] {
    use polygrasp_geometry::Polygon;
    [
        Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap(),
        Polygon::from_coords(&HEXAGON).unwrap(),
        Polygon::from_coords(&[[0.0, 0.0], [3.0, 0.0], [1.0, 2.0]]).unwrap(),
    ]
}
