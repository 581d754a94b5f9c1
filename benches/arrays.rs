//! The array path of the Python package's `check_batch`: one million random three-contact grasps
//! of the regular pentagon, verdicts only (mixed models, then all frictional with one mu) and
//! with epsilon, on every core. Then one thread, the shipped hexagon, every finger frictional with
//! one mu per grasp (edges and `s` uniform: 11% of the rows put fingers on one side or on
//! opposite sides): the verdicts row by row and in SIMD lanes on each instruction set, and the
//! critical friction.

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use polygrasp::arrays::check_arrays;
use polygrasp::closure::lanes::Isa;
use polygrasp::closure::part::{check_columns_on, Answers, Cells, Columns, Part, Wanted};
use polygrasp::geometry::Polygon;
use rand_chacha::rand_core::{Rng, SeedableRng};

const ROWS: usize = 1_000_000;
const K: usize = 3;

/// A uniform number in [0, 1) from 53 random bits.
fn unit(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// The reference pentagon and its three-contact grasps as columns, repeated to `rows` rows.
#[allow(clippy::type_complexity)]
fn reference_columns(rows: usize) -> (Polygon, (Vec<i64>, Vec<f64>, Vec<bool>, Vec<f64>)) {
    let path = format!("{}/tests/data/pentagon.json", env!("CARGO_MANIFEST_DIR"));
    let d: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let vertices: Vec<[f64; 2]> = d["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect();
    let grasps: Vec<&serde_json::Value> = d["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|g| g["contacts"].as_array().unwrap().len() == K)
        .collect();
    let mut out = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for g in grasps.iter().cycle().take(rows) {
        for c in g["contacts"].as_array().unwrap() {
            out.0.push(c["edge"].as_i64().unwrap());
            out.1.push(c["s"].as_f64().unwrap());
            let mu = c["mu"].as_f64();
            out.2.push(c["model"] == "frictional" && mu.is_some());
            out.3.push(mu.unwrap_or(0.0));
        }
    }
    (Polygon::from_coords(&vertices).unwrap(), out)
}

fn bench(c: &mut Criterion) {
    let pentagon: Vec<[f64; 2]> = (0..5)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 5.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let polygon = Polygon::from_coords(&pentagon).unwrap();
    let part = Part::new(&polygon, None).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let n = ROWS * K;
    let edges: Vec<i64> = (0..n).map(|_| (rng.next_u64() % 5) as i64).collect();
    let s: Vec<f64> = (0..n).map(|_| 0.01 + 0.98 * unit(&mut rng)).collect();
    let frictional: Vec<bool> = (0..n).map(|_| rng.next_u64() % 4 != 0).collect();
    let mu: Vec<f64> = (0..n).map(|_| 0.1 + unit(&mut rng)).collect();
    let columns = Columns {
        contacts: K,
        edges: &edges,
        s: &s,
        frictional: Cells::each(&frictional),
        mu: Cells::each(&mu),
    };
    let mut group = c.benchmark_group("arrays");
    group.throughput(Throughput::Elements(ROWS as u64));
    group.sample_size(10);
    group.bench_function("check_arrays_verdict_1m", |b| {
        b.iter(|| black_box(check_arrays(&part, black_box(&columns), Wanted::default()).unwrap()))
    });
    // The common dataset case: every finger frictional, one mu for all (broadcast, as NumPy
    // would pass a scalar).
    let frictional_columns = Columns {
        frictional: Cells::all(&[true]),
        mu: Cells::all(&[0.5]),
        ..columns
    };
    group.bench_function("check_arrays_verdict_1m_all_frictional", |b| {
        b.iter(|| {
            black_box(
                check_arrays(&part, black_box(&frictional_columns), Wanted::default()).unwrap(),
            )
        })
    });
    // The grasps of the README's other figures: the 214 three-contact grasps of the reference
    // pentagon (`tests/data/pentagon.json`, all models mixed), repeated to a million rows.
    let (reference, columns_of) = reference_columns(ROWS);
    let reference_part = Part::new(&reference, None).unwrap();
    let reference_columns = Columns {
        contacts: K,
        edges: &columns_of.0,
        s: &columns_of.1,
        frictional: Cells::each(&columns_of.2),
        mu: Cells::each(&columns_of.3),
    };
    group.bench_function("check_arrays_verdict_1m_reference_mix", |b| {
        b.iter(|| {
            black_box(
                check_arrays(
                    &reference_part,
                    black_box(&reference_columns),
                    Wanted::default(),
                )
                .unwrap(),
            )
        })
    });
    let with_critical_mu = Wanted {
        epsilon: false,
        critical_mu: true,
    };
    group.bench_function("check_arrays_critical_mu_1m_reference_mix", |b| {
        b.iter(|| {
            black_box(
                check_arrays(
                    &reference_part,
                    black_box(&reference_columns),
                    with_critical_mu,
                )
                .unwrap(),
            )
        })
    });
    // One thread, the shipped hexagon, all frictional, one mu per grasp.
    let hexagon: Vec<[f64; 2]> = {
        let path = format!("{}/assets/objects/hexagon.json", env!("CARGO_MANIFEST_DIR"));
        let d: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        d["vertices"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
            .collect()
    };
    let hexagon = Polygon::from_coords(&hexagon).unwrap();
    let hexagon_part = Part::new(&hexagon, None).unwrap();
    let hex_edges: Vec<i64> = (0..n).map(|_| (rng.next_u64() % 6) as i64).collect();
    let hex_s: Vec<f64> = (0..n).map(|_| 0.01 + 0.98 * unit(&mut rng)).collect();
    let hex_mu: Vec<f64> = (0..ROWS).map(|_| 0.1 + 0.9 * unit(&mut rng)).collect();
    let hex_columns = Columns {
        contacts: K,
        edges: &hex_edges,
        s: &hex_s,
        frictional: Cells::all(&[true]),
        mu: Cells {
            data: &hex_mu,
            per_row: true,
            per_contact: false,
        },
    };
    let mut status = vec![0i8; ROWS];
    for (name, isa) in [
        ("hexagon_verdict_1m_one_thread_row_by_row", Isa::RowByRow),
        ("hexagon_verdict_1m_one_thread_lanes_scalar", Isa::Scalar),
        ("hexagon_verdict_1m_one_thread_lanes_avx2", Isa::Avx2),
        ("hexagon_verdict_1m_one_thread_lanes_best", Isa::Best),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let answers = Answers {
                    status: &mut status,
                    epsilon: None,
                    critical_mu: None,
                };
                check_columns_on(&hexagon_part, black_box(&hex_columns), answers, isa).unwrap();
            })
        });
    }
    let few = 100_000;
    let hex_few = hex_columns.slice(0, few);
    let mut critical = vec![0.0; few];
    group.throughput(Throughput::Elements(few as u64));
    group.bench_function("hexagon_critical_mu_100k_one_thread", |b| {
        b.iter(|| {
            let answers = Answers {
                status: &mut status[..few],
                epsilon: None,
                critical_mu: Some(&mut critical),
            };
            check_columns_on(&hexagon_part, black_box(&hex_few), answers, Isa::Best).unwrap();
        })
    });
    // A feasibility map's grid: each finger at s = 1/4, 1/2 or 3/4 of a random edge, so that
    // one row in six puts two fingers at one point (their determinants exactly zero).
    let grid_s: Vec<f64> = (0..3 * few)
        .map(|_| (1 + rng.next_u64() % 3) as f64 / 4.0)
        .collect();
    let hex_grid = Columns {
        s: &grid_s,
        ..hex_few
    };
    // The unit square: sides exactly parallel or at right angles, so that at `mu*` the lines
    // of two facing fingers often coincide exactly, and three rays on opposite sides are
    // parallel at every `mu` (determinants exactly zero).
    let square = Polygon::from_coords(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]).unwrap();
    let square_part = Part::new(&square, None).unwrap();
    let square_edges: Vec<i64> = (0..3 * few).map(|_| (rng.next_u64() % 4) as i64).collect();
    let square_columns = Columns {
        edges: &square_edges,
        ..hex_few
    };
    // The grid with models mixed (each finger frictional with probability 0.6): one row in
    // fifteen or so puts a frictionless finger at a frictional one's point, three forces
    // through one point (a determinant exactly zero with no two columns equal).
    let grid_frictional: Vec<bool> = (0..3 * few).map(|_| unit(&mut rng) < 0.6).collect();
    let hex_grid_mixed = Columns {
        frictional: Cells::each(&grid_frictional),
        ..hex_grid
    };
    // The unit square on that grid, models mixed: rows exactly on the boundary of closure
    // (two frictionless fingers facing each other on one line, a finger's line of action
    // through another's point), which only the exact path's search of small moves tells from
    // no closure. 20,000 rows.
    let square_few = 20_000;
    let square_grid_mixed = Columns {
        edges: &square_edges,
        ..hex_grid_mixed
    }
    .slice(0, square_few);
    for (name, part, columns, critical_mu) in [
        (
            "hexagon_grid_verdict_100k_one_thread",
            &hexagon_part,
            &hex_grid,
            false,
        ),
        (
            "hexagon_grid_critical_mu_100k_one_thread",
            &hexagon_part,
            &hex_grid,
            true,
        ),
        (
            "square_critical_mu_100k_one_thread",
            &square_part,
            &square_columns,
            true,
        ),
        (
            "hexagon_grid_mixed_verdict_100k_one_thread",
            &hexagon_part,
            &hex_grid_mixed,
            false,
        ),
        (
            "hexagon_grid_mixed_critical_mu_100k_one_thread",
            &hexagon_part,
            &hex_grid_mixed,
            true,
        ),
        (
            "square_grid_mixed_verdict_20k_one_thread",
            &square_part,
            &square_grid_mixed,
            false,
        ),
    ] {
        let rows = columns.rows();
        group.throughput(Throughput::Elements(rows as u64));
        group.bench_function(name, |b| {
            b.iter(|| {
                let answers = Answers {
                    status: &mut status[..rows],
                    epsilon: None,
                    critical_mu: critical_mu.then_some(&mut critical[..rows]),
                };
                check_columns_on(part, black_box(columns), answers, Isa::Best).unwrap();
            })
        });
    }
    group.throughput(Throughput::Elements(ROWS as u64));
    let with_epsilon = Wanted {
        epsilon: true,
        critical_mu: false,
    };
    group.bench_function("check_arrays_epsilon_1m", |b| {
        b.iter(|| black_box(check_arrays(&part, black_box(&columns), with_epsilon).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
