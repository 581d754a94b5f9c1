//! Helpers shared by the property tests of the closure and region crates (the region crate's
//! tests include this file by path).

// Each test binary uses some of these.
#![allow(dead_code)]

use polygrasp_closure::geometry::Polygon;
use polygrasp_closure::ContactModel;

/// A star-shaped polygon around the origin from polar samples: the angles sorted, those closer
/// than 0.05 merged, vertex `i` at `radii[i]`. Convex when the radii are equal. `None` when fewer
/// than three angles remain or they wrap around.
pub fn star(angles: &[f64], radii: &[f64]) -> Option<Polygon> {
    let mut a = angles.to_vec();
    a.sort_by(f64::total_cmp);
    a.dedup_by(|x, y| (*x - *y).abs() < 0.05);
    if a.len() < 3 || a.last().unwrap() - a[0] > std::f64::consts::TAU - 0.05 {
        return None;
    }
    let v: Vec<[f64; 2]> = a
        .iter()
        .zip(radii)
        .map(|(t, r)| [r * t.cos(), r * t.sin()])
        .collect();
    Polygon::from_coords(&v).ok()
}

/// The paper's Fig. 2.b wedge of angle `phi_deg` at vertex 0: `(0, 0)`, `(3, 0)` and the foot of
/// the perpendicular from `(3, 0)` onto the line at `phi`, so edge 2 meets edge 0 at `phi`.
pub fn fig2b_wedge(phi_deg: f64) -> Polygon {
    let phi = phi_deg.to_radians();
    Polygon::from_coords(&[
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0 * phi.cos() * phi.cos(), 3.0 * phi.cos() * phi.sin()],
    ])
    .unwrap()
}

/// The regular polygon of `n` sides inscribed in the unit circle, vertex 0 at `(1, 0)`.
pub fn regular(n: usize) -> Polygon {
    let v: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / n as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    Polygon::from_coords(&v).unwrap()
}

/// Frictional with `mu`, or frictionless for `None`.
pub fn model(mu: Option<f64>) -> ContactModel {
    mu.map_or(ContactModel::Frictionless, |mu| ContactModel::Frictional {
        mu,
    })
}

/// The models of a combination in the paper's letters (`"FNF"`), one `mu` for every `F`.
pub fn models(combo: &str, mu: f64) -> Vec<ContactModel> {
    combo
        .chars()
        .map(|c| model((c == 'F').then_some(mu)))
        .collect()
}

/// The unit square, counter-clockwise from the origin.
pub fn square() -> Polygon {
    Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap()
}

/// The vertices of [`l_shape`], for tests that move them.
pub const L_COORDS: [[f64; 2]; 6] = [
    [0.0, 0.0],
    [2.0, 0.0],
    [2.0, 1.0],
    [1.0, 1.0],
    [1.0, 2.0],
    [0.0, 2.0],
];

/// The L-shape of `assets/objects/l-shape.json`: a 2 x 2 square less its top-right quarter; its
/// reflex corner is `(1, 1)`, between edge 2 (from `(2, 1)`) and edge 3 (to `(1, 2)`).
pub fn l_shape() -> Polygon {
    Polygon::from_coords(&L_COORDS).unwrap()
}

/// A star of `points` points of radius 1 and `inner` between them, vertex 0 at `(1, 0)`.
pub fn pointed_star(points: usize, inner: f64) -> Polygon {
    let v: Vec<[f64; 2]> = (0..2 * points)
        .map(|i| {
            let a = i as f64 * std::f64::consts::PI / points as f64;
            let r = if i % 2 == 0 { 1.0 } else { inner };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    Polygon::from_coords(&v).unwrap()
}

/// A star-shaped polygon of `n` edges whose lengths spread from about 1 to 20 (the angles between
/// vertices wander), radius about 10.
pub fn spread(n: usize) -> Polygon {
    let mut weights: Vec<f64> = (0..n)
        .map(|i| 1.0 + 19.0 * (0.5 + 0.5 * (i as f64 * 0.37).sin()).powi(3))
        .collect();
    let total: f64 = weights.iter().sum();
    let mut angle = 0.0;
    let coords: Vec<[f64; 2]> = weights
        .iter_mut()
        .map(|w| {
            let a = angle;
            angle += *w / total * std::f64::consts::TAU;
            let r = 10.0 + 1.5 * (3.0 * a).sin();
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    Polygon::from_coords(&coords).unwrap()
}

/// The C-shaped part of issue #30: a 3 x 3 square less a notch, arms 0.8 thick; edge 1 is the
/// end face of the lower arm (x = 3, y 0 to 0.8), edge 5 that of the upper arm (x = 3, y 2.2 to
/// 3), edge 7 the back (x = 0, from y = 3 down to 0).
pub fn c_part() -> Polygon {
    Polygon::from_coords(&[
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0, 0.8],
        [0.8, 0.8],
        [0.8, 2.2],
        [3.0, 2.2],
        [3.0, 3.0],
        [0.0, 3.0],
    ])
    .unwrap()
}
