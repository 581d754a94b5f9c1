//! `import` of a silhouette: a 2,000 x 2,000 grey image of a non-convex blob (anti-aliased,
//! decoded already) traced by marching squares and simplified within half a pixel, and the same
//! from a PNG file (decoding included).

// criterion's macros generate undocumented items.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use polygrasp::import::{import_file, raster::trace, ImportOptions};

/// A blob of radius about 700 px on white, 2 x 2 samples per pixel.
fn blob(size: u32) -> image::GrayImage {
    let c = size as f64 / 2.0;
    image::GrayImage::from_fn(size, size, |i, j| {
        let mut n = 0;
        for (a, b) in [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)] {
            let (x, y) = (i as f64 + a - c, j as f64 + b - c);
            let t = y.atan2(x);
            let r =
                0.35 * size as f64 * (1.0 + 0.25 * (3.0 * t).sin() + 0.1 * (7.0 * t + 1.0).cos());
            n += i32::from(x.hypot(y) <= r);
        }
        image::Luma([255 - (n * 255 / 4) as u8])
    })
}

fn bench(c: &mut Criterion) {
    let image = image::DynamicImage::ImageLuma8(blob(2000));
    let options = ImportOptions::default();
    let path = std::env::temp_dir().join(format!("polygrasp-bench-{}.png", std::process::id()));
    image.save(&path).unwrap();
    let mut g = c.benchmark_group("import");
    g.sample_size(10);
    g.bench_function("trace_and_simplify_2000x2000", |b| {
        b.iter(|| {
            let outline = trace(black_box(&image), &options).unwrap();
            polygrasp::import::make_part(outline, None, &options).unwrap()
        })
    });
    g.bench_function("png_file_2000x2000", |b| {
        b.iter(|| import_file(black_box(&path), &options).unwrap())
    });
    g.finish();
    let _ = std::fs::remove_file(&path);
}

criterion_group!(benches, bench);
criterion_main!(benches);
