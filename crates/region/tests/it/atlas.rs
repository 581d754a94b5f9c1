//! The atlas over features: features the same under renumbering, reversal, rigid motion and
//! scaling, within 10 to 40 on noisy outlines of 300 to 10,000 edges and one per edge on the
//! paper's polygons; every cell of a panel (one edge per feature or many) equal to the share of
//! finger 3's feature on which the hull test finds closure, on a fine grid along the feature.

use crate::support::{l_shape, regular, spread};
use polygrasp_closure::hull::{has_closure, HULL_TOL};
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::atlas::{atlas, AtlasOptions};
use polygrasp_region::features::{features, Feature, DEFAULT_FEATURE_ANGLE};
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A blob of `n` vertices with a sub-unit zigzag at every vertex (as a trace at half a pixel has),
/// radius about 300.
fn noisy_blob(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut u = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r =
                300.0 * (1.0 + 0.15 * (2.0 * t).cos() + 0.08 * (5.0 * t + 1.0).sin()) + (u() - 0.5);
            [r * t.cos(), r * t.sin()]
        })
        .collect()
}

/// Each feature's edges as the set of its edges' start vertices (coordinates), to compare
/// features across renumberings: sorted lists of sorted coordinate lists.
fn by_vertices(polygon: &Polygon, f: &[Feature]) -> Vec<Vec<[i64; 2]>> {
    let key = |e: usize| {
        let v = polygon.vertices()[e];
        [(v.x * 1e6).round() as i64, (v.y * 1e6).round() as i64]
    };
    let mut out: Vec<Vec<[i64; 2]>> = f
        .iter()
        .map(|x| {
            let mut k: Vec<[i64; 2]> = x.edges.iter().map(|&e| key(e)).collect();
            k.sort_unstable();
            k
        })
        .collect();
    out.sort();
    out
}

#[test]
fn features_are_the_same_under_renumbering_reversal_and_motion() {
    for (n, seed) in [(300, 1), (1000, 2)] {
        let v = noisy_blob(n, seed);
        let polygon = Polygon::from_coords(&v).unwrap();
        let base = features(&polygon, DEFAULT_FEATURE_ANGLE);
        // Renumbered: start at vertex 37.
        let shifted: Vec<[f64; 2]> = (0..n).map(|i| v[(i + 37) % n]).collect();
        let p = Polygon::from_coords(&shifted).unwrap();
        assert_eq!(
            by_vertices(&polygon, &base),
            by_vertices(&p, &features(&p, DEFAULT_FEATURE_ANGLE))
        );
        // Reversed: a feature is then the run of the same edges, each named by its other end.
        let reversed: Vec<[f64; 2]> = v.iter().rev().copied().collect();
        let r = Polygon::from_coords(&reversed).unwrap();
        let mut a: Vec<f64> = base.iter().map(|f| f.length).collect();
        let mut b: Vec<f64> = features(&r, DEFAULT_FEATURE_ANGLE)
            .iter()
            .map(|f| f.length)
            .collect();
        a.sort_by(f64::total_cmp);
        b.sort_by(f64::total_cmp);
        assert_eq!(a.len(), b.len(), "{n} edges reversed");
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-9 * x, "{x} against {y}");
        }
        // Turned by 0.7 rad, scaled by 3, moved: the same edges in every feature.
        let (c, s) = (0.7f64.cos(), 0.7f64.sin());
        let moved: Vec<[f64; 2]> = v
            .iter()
            .map(|p| {
                [
                    3.0 * (c * p[0] - s * p[1]) + 50.0,
                    3.0 * (s * p[0] + c * p[1]) - 20.0,
                ]
            })
            .collect();
        let m = Polygon::from_coords(&moved).unwrap();
        let edges = |f: &[Feature]| f.iter().map(|x| x.edges.clone()).collect::<Vec<_>>();
        assert_eq!(edges(&base), edges(&features(&m, DEFAULT_FEATURE_ANGLE)));
    }
}

#[test]
fn a_noisy_outline_has_ten_to_forty_features_and_the_papers_polygons_one_per_edge() {
    for n in [300, 1000, 3000, 10_000] {
        let polygon = Polygon::from_coords(&noisy_blob(n, n as u64)).unwrap();
        let f = features(&polygon, DEFAULT_FEATURE_ANGLE);
        assert!(
            (10..=40).contains(&f.len()),
            "{n} edges: {} features",
            f.len()
        );
        // A partition of the boundary into runs of consecutive edges.
        let mut all: Vec<usize> = f.iter().flat_map(|x| x.edges.clone()).collect();
        all.sort_unstable();
        assert_eq!(all, (0..n).collect::<Vec<_>>());
        for x in &f {
            for w in x.edges.windows(2) {
                assert_eq!(w[1], (w[0] + 1) % n);
            }
        }
    }
    for polygon in [regular(3), regular(6), regular(12), l_shape()] {
        let f = features(&polygon, DEFAULT_FEATURE_ANGLE);
        assert_eq!(f.len(), polygon.num_edges());
    }
}

/// The share of finger 3's feature with closure by the hull test at `samples` points along it
/// (arc length), fingers 1 and 2 where the cell puts them.
fn brute_cell(
    polygon: &Polygon,
    f: [&Feature; 3],
    models: [ContactModel; 3],
    (t1, t2): (f64, f64),
    samples: usize,
) -> f64 {
    let p1 = f[0].place(polygon, t1);
    let p2 = f[1].place(polygon, t2);
    let mut closure = 0;
    for k in 0..samples {
        let p3 = f[2].place(polygon, (k as f64 + 0.5) / samples as f64);
        let contacts = [
            Contact {
                edge: p1.0,
                s: p1.1,
                model: models[0],
            },
            Contact {
                edge: p2.0,
                s: p2.1,
                model: models[1],
            },
            Contact {
                edge: p3.0,
                s: p3.1,
                model: models[2],
            },
        ];
        let g = Grasp::new(polygon, None, &contacts).unwrap();
        closure += usize::from(has_closure(&g, HULL_TOL));
    }
    closure as f64 / samples as f64
}

/// Every cell checked on the hexagon and the L (a feature per edge: `t` is `s`, the atlas of
/// every edge triple) and on a 120-edge outline whose features hold many edges: the cell's
/// exact measure against 4,000 hull tests along the feature, within the grid's resolution (a
/// closure set of a few intervals moves the count by at most one sample at each end).
#[test]
fn every_cell_is_the_share_of_the_third_feature_with_closure() {
    let f = ContactModel::Frictional { mu: 0.4 };
    let n = ContactModel::Frictionless;
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for (name, polygon, models, grid, cells) in [
        ("hexagon", regular(6), [f, f, f], 4, 16),
        ("L-shape", l_shape(), [f, n, f], 4, 16),
        ("spread 120", spread(120), [f, f, f], 3, 9),
    ] {
        let options = AtlasOptions {
            grid: Some(grid),
            ..AtlasOptions::default()
        };
        let a = atlas(&polygon, models, &options).unwrap();
        assert_eq!(a.per_edge(), name != "spread 120", "{name}");
        assert!(a.panels.iter().any(|p| p.fraction > 0.0), "{name}");
        // The panels with closure somewhere, and a few without, sampled.
        let panels: Vec<_> = a
            .panels
            .iter()
            .filter(|p| p.fraction > 0.0 || rng.next_u64() % 8 == 0)
            .take(24)
            .collect();
        for panel in panels {
            let feats = panel.features.map(|i| &a.features[i]);
            for cell in 0..cells.min(grid * grid) {
                let (row, col) = (cell / grid, cell % grid);
                let t = (
                    (col as f64 + 0.5) / grid as f64,
                    (row as f64 + 0.5) / grid as f64,
                );
                let exact = panel.cells[row * grid + col];
                let brute = brute_cell(&polygon, feats, models, t, 4000);
                assert!(
                    (exact - brute).abs() <= 8.0 / 4000.0,
                    "{name} {:?} cell {cell}: {exact} against {brute}",
                    panel.features
                );
            }
        }
    }
}
