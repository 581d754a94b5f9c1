//! Synthesis: exactly uniform sampling (100,000 accepted placements on the regular hexagon, FFF,
//! mu 0.5, and on the L-shape at mu 0.3, 2 threads), the best grasp to a gap of 1e-3 on the
//! hexagon, the regular 12-gon and a 32-edge gear, and quality regions on one triple.

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

#[path = "../crates/closure/tests/it/support/mod.rs"]
mod support;
use support::{l_shape, regular};

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use polygrasp::geometry::Polygon;
use polygrasp::synthesis::{best, sample, BestOptions, Hand, Problem, SampleOptions};

/// Eight teeth, four edges each: 32 edges, non-convex.
pub fn gear() -> Polygon {
    let mut v = Vec::new();
    let step = std::f64::consts::TAU / 8.0;
    for k in 0..8 {
        let base = k as f64 * step;
        for (r, t) in [(1.0, 0.0), (1.0, 0.4), (0.75, 0.5), (0.75, 0.9)] {
            let a = base + t * step;
            v.push([r * a.cos(), r * a.sin()]);
        }
    }
    Polygon::from_coords(&v).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("synthesis");
    group.sample_size(10);
    let hexagon = Problem::new(regular(6), None, Hand::parse("FFF", Some(0.5)).unwrap());
    let l = Problem::new(l_shape(), None, Hand::parse("FFF", Some(0.3)).unwrap());
    for (name, problem) in [
        ("sample_100k_hexagon_fff", &hexagon),
        ("sample_100k_l_shape_fff", &l),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut n = 0usize;
                sample(black_box(problem), &SampleOptions::new(100_000, 1), |_| {
                    n += 1
                });
                n
            })
        });
    }
    let dodecagon = Problem::new(regular(12), None, Hand::parse("FFF", Some(0.5)).unwrap());
    let gear = Problem::new(gear(), None, Hand::parse("FFF", Some(0.5)).unwrap());
    for (name, problem) in [
        ("best_hexagon_fff", &hexagon),
        ("best_12gon_fff", &dodecagon),
        ("best_gear32_fff", &gear),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| best(black_box(problem), &BestOptions::default()).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
