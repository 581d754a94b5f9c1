//! Sweeps: one exact slide query, a 1000-row feasibility map, the atlas of a regular 12-gon
//! (220 edge triples, 64 x 64 positions of fingers 1 and 2, finger 3 exact), and certified
//! regions on one edge triple of the hexagon.

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use polygrasp::closure::{Contact, ContactModel, Grasp};
use polygrasp::geometry::Polygon;
use polygrasp::region::map::{atlas, feasibility_map, AtlasOptions, MapOptions};
use polygrasp::region::slide;

fn wedge() -> (Polygon, Grasp) {
    let phi = 20f64.to_radians();
    let p = Polygon::from_coords(&[
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0 * phi.cos() * phi.cos(), 3.0 * phi.cos() * phi.sin()],
    ])
    .unwrap();
    let c = [
        Contact::frictional(0, 0.3, 0.5),
        Contact::frictionless(0, 0.7),
        Contact::frictionless(2, 0.6),
    ];
    let g = Grasp::new(&p, None, &c).unwrap();
    (p, g)
}

fn bench(c: &mut Criterion) {
    let (p, g) = wedge();
    let mut group = c.benchmark_group("region");
    group.bench_function("slide_query_with_epsilon_and_paper", |b| {
        b.iter(|| slide(black_box(&g), 2, ContactModel::Frictionless).unwrap())
    });
    let mut sweeper = polygrasp::region::sweep::Sweeper::new();
    let mut moved = g.clone();
    group.bench_function("closure_set_alone", |b| {
        b.iter(|| sweeper.closure_set(black_box(&mut moved), 2))
    });
    group.sample_size(20);
    group.bench_function("map_1000_rows_shaded", |b| {
        b.iter(|| {
            feasibility_map(
                &p,
                &g,
                &MapOptions {
                    fingers: (1, 2),
                    edges: Some((0, 2)),
                    rows: 1000,
                    ..MapOptions::default()
                },
            )
            .unwrap()
        })
    });
    let n = 12;
    let v: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    let dodecagon = Polygon::from_coords(&v).unwrap();
    let hexagon: Vec<[f64; 2]> = (0..6)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 6.0;
            [t.cos(), t.sin()]
        })
        .collect();
    let hexagon = Polygon::from_coords(&hexagon).unwrap();
    let setup = polygrasp::region::certify::Setup {
        polygon: &hexagon,
        center: None,
        edges: [0, 2, 4],
        models: [ContactModel::Frictional { mu: 0.4 }; 3],
    };
    group.bench_function("regions_one_triple_from_a_seed", |b| {
        b.iter(|| polygrasp::region::certify::grow(&setup, [0.5; 3]).unwrap())
    });
    group.bench_function("regions_one_triple_best_seed_searched", |b| {
        b.iter(|| polygrasp::region::certify::best_on_edges(&setup, 7, 5).unwrap())
    });
    // Hands of 3, 4 and 5 frictional fingers on the 12-gon (mu 0.4): one finger's slide query,
    // and one region grown from the middle of its edges.
    let f = ContactModel::Frictional { mu: 0.4 };
    let ring = [0usize, 3, 6, 8, 10];
    for k in [3usize, 4, 5] {
        let contacts: Vec<Contact> = ring[..k]
            .iter()
            .map(|&e| Contact {
                edge: e,
                s: 0.5,
                model: f,
            })
            .collect();
        let g = Grasp::new(&dodecagon, None, &contacts).unwrap();
        group.bench_function(format!("slide_query_{k}_fingers_12gon"), |b| {
            b.iter(|| slide(black_box(&g), 0, f).unwrap())
        });
    }
    fn grow_k<const K: usize>(polygon: &Polygon, edges: [usize; K], f: ContactModel) {
        let setup = polygrasp::region::certify::Setup {
            polygon,
            center: None,
            edges,
            models: [f; K],
        };
        black_box(polygrasp::region::certify::grow(&setup, [0.5; K]).unwrap());
    }
    group.bench_function("region_grown_3_fingers_12gon", |b| {
        b.iter(|| grow_k(&dodecagon, [0, 4, 8], f))
    });
    group.bench_function("region_grown_4_fingers_12gon", |b| {
        b.iter(|| grow_k(&dodecagon, [0, 3, 6, 9], f))
    });
    group.bench_function("region_grown_5_fingers_12gon", |b| {
        b.iter(|| grow_k(&dodecagon, [0, 3, 5, 8, 10], f))
    });
    group.sample_size(10);
    group.bench_function("atlas_12gon_64x64", |b| {
        b.iter(|| {
            atlas(
                &dodecagon,
                [ContactModel::Frictional { mu: 0.5 }; 3],
                &AtlasOptions {
                    grid: Some(64),
                    ..AtlasOptions::default()
                },
            )
            .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
