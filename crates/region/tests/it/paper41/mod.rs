//! The paper's §4.1 configuration shared by the region tests: a wedge of angle `phi` at vertex 0,
//! fingers 1 and 2 on edge 0 at s = 0.25 and 0.65, finger 3 sliding on edge 2.

use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::{slide, SlideIntervals};

pub use crate::support::models;

/// The triangle `(0, 0), (1, 0), (cos phi, sin phi)`: edges 0 and 2 meet at angle `phi`.
pub fn wedge(phi_deg: f64) -> Polygon {
    let phi = phi_deg.to_radians();
    Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [phi.cos(), phi.sin()]]).unwrap()
}

/// Slides finger 3 with the combination `combo` ("FNN", ...) and the same mu at every frictional
/// finger.
pub fn run(p: &Polygon, combo: &str, mu: f64) -> SlideIntervals {
    let m = models(combo, mu);
    let c = [
        Contact {
            edge: 0,
            s: 0.25,
            model: m[0],
        },
        Contact {
            edge: 0,
            s: 0.65,
            model: m[1],
        },
        Contact {
            edge: 2,
            s: 0.5,
            model: m[2],
        },
    ];
    let g = Grasp::new(p, None, &c).unwrap();
    slide(&g, 2, m[2]).unwrap()
}
