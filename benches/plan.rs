//! Regrasp plans on the hexagon (side 1, mu 0.4): three slides, two fingers moved to other edges
//! by lifts and places, a plan that must prove no lift is ever possible, and on the square a
//! detour that makes room for a slide; then finger gaiting with four and five fingers (each
//! finger to the next edge on the hexagon and the square, the five-pointed star at mu 0.3, five
//! fingers on the 12-gon).

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use polygrasp::closure::Contact;
use polygrasp::geometry::Polygon;
use polygrasp::region::plan::{plan, Problem, Stop, DEFAULT_MAX_MOVES};

fn stops<const K: usize>(p: [(usize, f64); K]) -> [Stop; K] {
    p.map(|(edge, s)| Stop { edge, s })
}

fn fingers<const K: usize>(p: [(usize, f64); K], mu: f64) -> [Contact; K] {
    p.map(|(e, s)| Contact::frictional(e, s, mu))
}

/// The regular `n`-gon inscribed in the unit circle, vertex 0 at (1, 0).
fn regular(n: usize) -> Polygon {
    let v: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / n as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    Polygon::from_coords(&v).unwrap()
}

fn bench(c: &mut Criterion) {
    let hexagon = regular(6);
    let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    let cases = [
        (
            "hexagon_three_slides",
            &hexagon,
            fingers([(0, 0.5), (2, 0.5), (4, 0.5)], 0.4),
            stops([(0, 0.2), (2, 0.8), (4, 0.3)]),
        ),
        (
            "hexagon_two_lifts_four_moves",
            &hexagon,
            fingers([(0, 0.5), (3, 0.5), (1, 0.5)], 0.4),
            stops([(0, 0.5), (4, 0.5), (3, 0.3)]),
        ),
        (
            "hexagon_no_lift_ever_proved",
            &hexagon,
            fingers([(0, 0.5), (2, 0.5), (4, 0.5)], 0.4),
            stops([(1, 0.5), (3, 0.5), (5, 0.5)]),
        ),
        (
            "square_detour_three_moves",
            &square,
            fingers([(0, 0.4), (1, 0.5), (2, 0.5)], 0.5),
            stops([(0, 0.6), (1, 0.5), (2, 0.5)]),
        ),
    ];
    let mut group = c.benchmark_group("plan");
    for (name, polygon, start, goal) in cases {
        let problem = Problem {
            polygon,
            center: None,
            start,
            goal,
            demand: None,
            max_moves: DEFAULT_MAX_MOVES,
            budget: Default::default(),
            reach: None,
        };
        group.bench_function(name, |b| b.iter(|| plan(black_box(&problem)).unwrap()));
    }
    let star: Vec<[f64; 2]> = (0..10)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2 + i as f64 * std::f64::consts::PI / 5.0;
            let r = if i % 2 == 0 { 1.0 } else { 0.45 };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let star = Polygon::from_coords(&star).unwrap();
    let dodecagon = regular(12);
    let gaits = [
        (
            "four_fingers_hexagon_each_to_the_next_edge",
            &hexagon,
            fingers([(0, 0.5), (2, 0.5), (3, 0.5), (5, 0.5)], 0.5),
            stops([(1, 0.5), (3, 0.5), (4, 0.5), (0, 0.5)]),
        ),
        (
            "four_fingers_square_each_to_the_next_edge",
            &square,
            fingers([(0, 0.3), (1, 0.5), (2, 0.7), (3, 0.5)], 0.5),
            stops([(1, 0.3), (2, 0.5), (3, 0.7), (0, 0.5)]),
        ),
        (
            "four_fingers_star_turned_72_degrees",
            &star,
            fingers([(0, 0.27), (1, 0.48), (3, 0.35), (7, 0.53)], 0.3),
            stops([(2, 0.27), (3, 0.48), (5, 0.35), (9, 0.53)]),
        ),
    ];
    for (name, polygon, start, goal) in gaits {
        let problem = Problem {
            polygon,
            center: None,
            start,
            goal,
            demand: None,
            max_moves: 12,
            budget: Default::default(),
            reach: None,
        };
        group.bench_function(name, |b| b.iter(|| plan(black_box(&problem)).unwrap()));
    }
    let five = Problem {
        polygon: &dodecagon,
        center: None,
        start: fingers([(0, 0.5), (2, 0.5), (5, 0.5), (7, 0.5), (9, 0.5)], 0.4),
        goal: stops([(1, 0.5), (2, 0.5), (5, 0.5), (8, 0.5), (9, 0.5)]),
        demand: None,
        max_moves: DEFAULT_MAX_MOVES,
        budget: Default::default(),
        reach: None,
    };
    group.bench_function("five_fingers_12gon_two_to_the_next_edge", |b| {
        b.iter(|| plan(black_box(&five)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
