//! Regrasp plans on the hexagon (side 1, mu 0.4): three slides, two fingers moved to other edges
//! by lifts and places, a plan that must prove no lift is ever possible, and on the square a
//! detour that makes room for a slide.

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use polygrasp::closure::Contact;
use polygrasp::geometry::Polygon;
use polygrasp::region::plan::{plan, Problem, Stop, DEFAULT_MAX_MOVES};

fn stops(p: [(usize, f64); 3]) -> [Stop; 3] {
    p.map(|(edge, s)| Stop { edge, s })
}

fn fingers(p: [(usize, f64); 3], mu: f64) -> [Contact; 3] {
    p.map(|(e, s)| Contact::frictional(e, s, mu))
}

fn bench(c: &mut Criterion) {
    let hexagon: Vec<[f64; 2]> = (0..6)
        .map(|i| {
            let t = i as f64 * std::f64::consts::PI / 3.0;
            [t.cos(), t.sin()]
        })
        .collect();
    let hexagon = Polygon::from_coords(&hexagon).unwrap();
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
            reach: None,
        };
        group.bench_function(name, |b| b.iter(|| plan(black_box(&problem)).unwrap()));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
