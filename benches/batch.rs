//! `batch` throughput: NDJSON scenes through parsing, validation, the check and serialisation,
//! in lines per second, from memory to memory (so the pipeline, not the terminal, is measured).

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use polygrasp::batch::{run, BatchOptions};

fn input(lines: usize) -> Vec<u8> {
    let mut s = String::new();
    for i in 0..lines {
        let t = (i % 97) as f64 / 97.0 * 0.9 + 0.05;
        s.push_str(&format!(
            "{{\"id\": {i}, \"vertices\": [[0,0],[3,0],[2.2,1.2],[0.6,1.2]], \"mu\": 0.5, \"contacts\": [{{\"edge\": 0, \"s\": {t}}}, {{\"edge\": 2, \"s\": 0.5, \"model\": \"frictionless\"}}, {{\"edge\": 3, \"s\": 0.4}}]}}\n"
        ));
    }
    s.into_bytes()
}

fn bench(c: &mut Criterion) {
    const LINES: usize = 20_000;
    let data = input(LINES);
    let mut group = c.benchmark_group("batch");
    group.throughput(Throughput::Elements(LINES as u64));
    group.sample_size(20);
    let options = BatchOptions::default();
    group.bench_function("ndjson_lines", |b| {
        let mut out = Vec::with_capacity(data.len() * 2);
        b.iter(|| {
            out.clear();
            run(&data[..], &mut out, &options, |_| {}).unwrap();
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
