//! Synthesis: exactly uniform sampling (100,000 accepted placements on the regular hexagon, FFF,
//! mu 0.5, on the L-shape at mu 0.3, and on star-shaped polygons of 1,000 and 10,000 edges of
//! lengths spread 1:20, each in the regime the pilot chooses; 10,000 on the 1,000-edge polygon
//! forced into the sweep, for the ratio; 2 threads), the best grasp to a gap of 1e-3 on the
//! hexagon, the regular 12-gon, a 32-edge gear and the polygons of 1,000 and 10,000 edges.
//!
//! Beside `sample`, the plain rejection loop a user would write over the project's own array
//! kernel (`check_arrays`, as Python's `check_batch`): every finger drawn uniformly by arc
//! length, batches of 65,536 checked with epsilon, the closures kept, until as many placements.

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

#[path = "../crates/closure/tests/it/support/mod.rs"]
mod support;
use support::{l_shape, regular, spread};

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use polygrasp::arrays::check_arrays;
use polygrasp::closure::part::{Cells, Columns, Part, Wanted};
use polygrasp::geometry::Polygon;
use polygrasp::synthesis::{best, sample, BestOptions, Hand, Problem, Regime, SampleOptions};
use rand_chacha::rand_core::{Rng, SeedableRng};

/// `count` closures of three frictional fingers at `mu` on `polygon` by rejection over
/// `check_arrays` (epsilon computed, as `sample` computes it), each finger uniform by arc
/// length: the accepted rows' epsilons summed (so that nothing is optimised away).
fn reject_over_arrays(polygon: &Polygon, mu: f64, count: usize, seed: u64) -> f64 {
    const BATCH: usize = 65_536;
    let part = Part::new(polygon, None).unwrap();
    let mut running = Vec::with_capacity(polygon.num_edges());
    let mut total = 0.0;
    for e in polygon.edges() {
        total += e.length;
        running.push(total);
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut edges, mut s) = (vec![0i64; 3 * BATCH], vec![0.0; 3 * BATCH]);
    let (frictional, mus) = ([true], [mu]);
    let (mut found, mut sum) = (0, 0.0);
    while found < count {
        for (e, t) in edges.iter_mut().zip(s.iter_mut()) {
            let at = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * total;
            let i = running.partition_point(|&r| r <= at).min(running.len() - 1);
            let start = if i == 0 { 0.0 } else { running[i - 1] };
            *e = i as i64;
            *t = ((at - start) / polygon.edges()[i].length).clamp(1e-12, 1.0 - 1e-12);
        }
        let columns = Columns {
            contacts: 3,
            edges: &edges,
            s: &s,
            frictional: Cells::all(&frictional),
            mu: Cells::all(&mus),
        };
        let wanted = Wanted {
            epsilon: true,
            critical_mu: false,
        };
        let out = check_arrays(&part, &columns, wanted).unwrap();
        let eps = out.epsilon.unwrap();
        for (&v, &e) in out.status.iter().zip(&eps) {
            if v == 1 && found < count {
                found += 1;
                sum += e;
            }
        }
    }
    sum
}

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
    let thousand = Problem::new(spread(1000), None, Hand::parse("FFF", Some(0.5)).unwrap());
    let ten_thousand = Problem::new(spread(10_000), None, Hand::parse("FFF", Some(0.5)).unwrap());
    for (name, problem, count, regime) in [
        ("sample_100k_hexagon_fff", &hexagon, 100_000, None),
        (
            "sample_100k_hexagon_fff_sweep",
            &hexagon,
            100_000,
            Some(Regime::Sweep),
        ),
        ("sample_100k_l_shape_fff", &l, 100_000, None),
        ("sample_100k_1000_edges_fff", &thousand, 100_000, None),
        (
            "sample_10k_1000_edges_fff_sweep",
            &thousand,
            10_000,
            Some(Regime::Sweep),
        ),
        ("sample_100k_10000_edges_fff", &ten_thousand, 100_000, None),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let mut n = 0usize;
                let mut options = SampleOptions::new(count, 1);
                options.regime = regime;
                sample(black_box(problem), &options, |_| n += 1);
                n
            })
        });
    }
    let (hexagon_polygon, thousand_polygon) = (regular(6), spread(1000));
    for (name, polygon, mu) in [
        ("reject_over_arrays_100k_hexagon_fff", &hexagon_polygon, 0.5),
        (
            "reject_over_arrays_100k_1000_edges_fff",
            &thousand_polygon,
            0.5,
        ),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| reject_over_arrays(black_box(polygon), mu, 100_000, 1))
        });
    }
    let dodecagon = Problem::new(regular(12), None, Hand::parse("FFF", Some(0.5)).unwrap());
    let gear = Problem::new(gear(), None, Hand::parse("FFF", Some(0.5)).unwrap());
    for (name, problem) in [
        ("best_hexagon_fff", &hexagon),
        ("best_12gon_fff", &dodecagon),
        ("best_gear32_fff", &gear),
        ("best_1000_edges_fff", &thousand),
        ("best_10000_edges_fff", &ten_thousand),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| best(black_box(problem), &BestOptions::default()).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
