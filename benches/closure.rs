//! The closure check's hot path: the hull test, epsilon and the whole `check`, on the
//! three-contact grasps of the reference cases (a realistic mix of models and verdicts).

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use polygrasp::closure::{check, hull, CheckOptions, Contact, ContactModel, Grasp};
use polygrasp::geometry::Polygon;
use serde_json::Value;

fn reference_polygon(file: &str) -> Polygon {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let d: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let v: Vec<[f64; 2]> = d["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect();
    Polygon::from_coords(&v).unwrap()
}

fn reference_grasps(file: &str) -> Vec<Grasp> {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let d: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let polygon = reference_polygon(file);
    d["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| {
            let contacts: Vec<Contact> = g["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| Contact {
                    edge: c["edge"].as_u64().unwrap() as usize,
                    s: c["s"].as_f64().unwrap(),
                    model: match c["mu"].as_f64() {
                        Some(mu) if c["model"] == "frictional" => ContactModel::Frictional { mu },
                        _ => ContactModel::Frictionless,
                    },
                })
                .collect();
            Grasp::new(&polygon, None, &contacts).unwrap()
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let grasps = reference_grasps("pentagon.json");
    let n = grasps.len() as u64;
    let mut group = c.benchmark_group("closure");
    group.throughput(Throughput::Elements(n));
    let pentagon = reference_polygon("pentagon.json");
    group.bench_function("critical_mu", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(polygrasp::closure::critical::critical_mu(
                    &pentagon,
                    black_box(g),
                ));
            }
        })
    });
    let task = [[0.0, -1.0, 0.0], [0.2, -1.0, 0.05], [-0.2, -1.0, -0.05]];
    group.bench_function("task_scale_three_wrenches", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(
                    polygrasp::closure::task::task_scale(
                        black_box(g),
                        &task,
                        polygrasp::closure::task::ForceBound::L1,
                    )
                    .unwrap(),
                );
            }
        })
    });
    group.bench_function("position_tolerance", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(polygrasp::synthesis::tolerance::position_tolerance(
                    &pentagon,
                    black_box(g),
                    None,
                    0.0,
                ));
            }
        })
    });
    group.bench_function("metrics", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(polygrasp::closure::metrics::metrics(black_box(g)));
            }
        })
    });
    group.bench_function("hull_verdict", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(hull::verdict(black_box(g), hull::HULL_TOL));
            }
        })
    });
    // The full path alone: every determinant signed on the input, exactly where the float
    // bound does not clear it (what a grasp the fast path cannot decide costs).
    group.bench_function("hull_verdict_full_path", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(hull::verdict_without_fast_path(
                    black_box(g),
                    hull::HULL_TOL,
                ));
            }
        })
    });
    let units: Vec<_> = grasps
        .iter()
        .map(|g| g.primitive_wrenches().normalized())
        .collect();
    group.bench_function("hull_decide_prebuilt_wrenches", |b| {
        b.iter(|| {
            for w in &units {
                black_box(hull::decide(black_box(w.as_slice()), hull::HULL_TOL));
            }
        })
    });
    group.bench_function("epsilon_l1", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(polygrasp::closure::epsilon::epsilon_l1(black_box(g)));
            }
        })
    });
    group.bench_function("paper_verdict", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(polygrasp::closure::paper::paper_verdict(black_box(g)));
            }
        })
    });
    group.bench_function("paper_check_explained", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(polygrasp::closure::paper::paper_check(black_box(g)));
            }
        })
    });
    let closure: Vec<&Grasp> = grasps
        .iter()
        .filter(|g| polygrasp::closure::forces::contact_forces(g, [0.3, -1.0, 0.1]).is_ok())
        .collect();
    group.throughput(Throughput::Elements(closure.len() as u64));
    group.bench_function("forces_lemma_and_min_squeeze", |b| {
        b.iter(|| {
            for g in &closure {
                black_box(polygrasp::closure::forces::contact_forces(g, [0.3, -1.0, 0.1]).unwrap());
            }
        })
    });
    group.throughput(Throughput::Elements(n));
    let options = CheckOptions::default();
    group.bench_function("check_verdict_epsilon_class", |b| {
        b.iter(|| {
            for g in &grasps {
                black_box(check(black_box(g), &options).unwrap());
            }
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
