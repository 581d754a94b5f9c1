//! Polygon validation (the simplicity sweep and the rest of `Polygon::new`) on combs whose edges
//! all overlap in x, thick spirals and random star-shaped polygons, 10^3 to 10^6 vertices.

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use polygrasp::geometry::Polygon;

/// Teeth 99 long stacked in y: every edge's x-extent overlaps every other's.
pub fn comb(n: usize) -> Vec<[f64; 2]> {
    let teeth = (n - 4) / 4;
    let mut v = vec![[0.0, 0.0], [1.0, 0.0]];
    for i in 0..teeth {
        let y = 4.0 * i as f64;
        v.extend([
            [1.0, y + 1.0],
            [100.0, y + 1.0],
            [100.0, y + 3.0],
            [1.0, y + 3.0],
        ]);
    }
    v.extend([[1.0, 4.0 * teeth as f64], [0.0, 4.0 * teeth as f64]]);
    v
}

/// A thick spiral of many turns: an outer arm out, an inner arm back.
pub fn spiral(n: usize) -> Vec<[f64; 2]> {
    let half = n / 2;
    let turns = 20.0;
    let arm = |r0: f64, i: usize| {
        let t = i as f64 / half as f64;
        let a = t * turns * std::f64::consts::TAU;
        let r = r0 + 2.0 * t * turns;
        [r * a.cos(), r * a.sin()]
    };
    let mut v: Vec<[f64; 2]> = (0..half).map(|i| arm(1.0, i)).collect();
    v.extend((0..half).rev().map(|i| arm(1.8, i)));
    v
}

/// Random angles and radii, sorted by angle: star-shaped, so simple.
pub fn random(n: usize) -> Vec<[f64; 2]> {
    let mut x = 0x853c49e6748fea9bu64;
    let mut u = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut pts: Vec<(f64, f64)> = (0..n)
        .map(|_| (u() * std::f64::consts::TAU, 0.5 + u()))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts.iter()
        .map(|&(a, r)| [r * a.cos(), r * a.sin()])
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("validation");
    group.sample_size(10);
    for n in [1_000, 10_000, 100_000, 1_000_000] {
        for (name, make) in [
            ("comb", comb as fn(usize) -> Vec<[f64; 2]>),
            ("spiral", spiral),
            ("random", random),
        ] {
            let coords = make(n);
            assert!(Polygon::from_coords(&coords).is_ok(), "{name} {n}");
            group.bench_with_input(BenchmarkId::new(name, n), &coords, |b, c| {
                b.iter(|| Polygon::from_coords(black_box(c)).unwrap())
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
