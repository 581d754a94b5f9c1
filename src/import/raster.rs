//! Images: the part's outline traced at sub-pixel precision.
//!
//! The grey levels (or, where the image's border is transparent, the opacity) are read as
//! values; the background is the level of the image's border (its median), so white-on-black and
//! black-on-white both work; the threshold between background and part is Otsu's (the level that
//! best separates two classes of the histogram) unless given. Marching squares (the `contour`
//! crate, d3-contour's algorithm) trace the iso-line at the threshold with linear interpolation
//! between pixel centres: an anti-aliased edge comes back where it was drawn, to a fraction of a
//! pixel, and a hard edge as a line through the pixels' midpoints, its half-pixel staircase
//! within the default tolerance of half a pixel. Pixel `(i, j)` (column, row) covers
//! `[i, i + 1] x [H - j - 1, H - j]`: x to the right, y up.

use super::{pick, ImportError, ImportOptions, Outline};
use contour::ContourBuilder;
use image::{DynamicImage, ImageReader, Limits};

/// The most pixels an image may have (refused from its header, before it is decoded).
pub const MAX_PIXELS: u64 = 64_000_000;

/// Decodes and traces an image file's bytes (the format from its content).
pub fn read(bytes: &[u8], options: &ImportOptions) -> Result<Outline, ImportError> {
    let open = || {
        ImageReader::new(std::io::Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| ImportError::file(format!("cannot read: {e}")))
    };
    let (w, h) = open()?
        .into_dimensions()
        .map_err(|e| ImportError::file(format!("not an image polygrasp reads: {e}")))?;
    let pixels = u64::from(w) * u64::from(h);
    if pixels > MAX_PIXELS {
        return Err(ImportError::file(format!(
            "the image is {w} x {h} pixels, more than the {MAX_PIXELS} import traces: scale it down"
        )));
    }
    let mut reader = open()?;
    let mut limits = Limits::default();
    limits.max_alloc = Some(pixels * 16 + (64 << 20));
    reader.limits(limits);
    let image = reader
        .decode()
        .map_err(|e| ImportError::file(format!("cannot decode the image: {e}")))?;
    trace(&image, options)
}

/// The median of a list of values.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// The values of every pixel of one image, row by row, from 0 to 1: the grey level, or the opacity
/// where the image has an alpha channel and its border is transparent. Eight-bit grey images are
/// read straight from their bytes; others through `image`'s conversions.
fn values(image: &DynamicImage) -> Vec<f64> {
    let (w, h) = (image.width(), image.height());
    if image.color().has_alpha() {
        let rgba = image.to_rgba8();
        let alpha = median(
            border(w, h)
                .map(|(x, y)| f64::from(rgba.get_pixel(x, y)[3]) / 255.0)
                .collect(),
        );
        if alpha < 0.5 {
            return rgba.pixels().map(|p| f64::from(p[3]) / 255.0).collect();
        }
    }
    match image {
        DynamicImage::ImageLuma8(g) => g.as_raw().iter().map(|&v| f64::from(v) / 255.0).collect(),
        DynamicImage::ImageLuma16(g) => {
            g.as_raw().iter().map(|&v| f64::from(v) / 65535.0).collect()
        }
        _ => image
            .to_luma16()
            .into_raw()
            .into_iter()
            .map(|v| f64::from(v) / 65535.0)
            .collect(),
    }
}

/// The pixels of the image's border.
fn border(w: u32, h: u32) -> impl Iterator<Item = (u32, u32)> {
    let rows = (0..w).flat_map(move |x| [(x, 0), (x, h - 1)]);
    let cols = (0..h).flat_map(move |y| [(0, y), (w - 1, y)]);
    rows.chain(cols)
}

/// The level between the two classes of values in 0..1 that Otsu's method separates (on a
/// 256-bin histogram, the split maximising the variance between the classes): the midpoint of
/// the two classes' means, which is where an anti-aliased edge covers half a pixel.
fn otsu(values: &[f64]) -> f64 {
    let mut hist = [0u64; 256];
    for &v in values {
        hist[(v.clamp(0.0, 1.0) * 255.0).round() as usize] += 1;
    }
    let total = values.len() as f64;
    let sum: f64 = hist
        .iter()
        .enumerate()
        .map(|(i, &c)| i as f64 * c as f64)
        .sum();
    let (mut w0, mut sum0, mut best, mut means) = (0.0, 0.0, -1.0, (0.0, 255.0));
    for (i, &c) in hist.iter().enumerate().take(255) {
        w0 += c as f64;
        sum0 += i as f64 * c as f64;
        let w1 = total - w0;
        if w0 == 0.0 || w1 == 0.0 {
            continue;
        }
        let (m0, m1) = (sum0 / w0, (sum - sum0) / w1);
        let between = w0 * w1 * (m0 - m1) * (m0 - m1);
        if between > best {
            (best, means) = (between, (m0, m1));
        }
    }
    (means.0 + means.1) / 2.0 / 255.0
}

/// Traces the part in a decoded image.
pub fn trace(image: &DynamicImage, options: &ImportOptions) -> Result<Outline, ImportError> {
    let (w, h) = (image.width(), image.height());
    if w < 2 || h < 2 {
        return Err(ImportError::file(format!(
            "the image is {w} x {h} pixels: too small to hold a part"
        )));
    }
    let mut v = values(image);
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    if hi - lo < 1.0 / 255.0 {
        return Err(ImportError::file(
            "the image is one colour: no part to trace",
        ));
    }
    let t = match options.threshold {
        Some(t) if (0.0..=255.0).contains(&t) => t / 255.0,
        Some(t) => {
            return Err(ImportError::flag(format!(
                "--threshold {t}: must be a grey level from 0 to 255"
            )))
        }
        None => otsu(&v),
    };
    let background = median(border(w, h).map(|(x, y)| v[(y * w + x) as usize]).collect());
    // The part's values above the threshold: flip a bright background.
    let mut t = t;
    if background > t {
        for x in v.iter_mut() {
            *x = 1.0 - *x;
        }
        t = 1.0 - t;
    }
    let contours = ContourBuilder::new(w as usize, h as usize, true)
        .contours(&v, &[t])
        .map_err(|e| ImportError::file(format!("cannot trace the image: {e}")))?;
    let mut parts: Vec<(f64, Vec<[f64; 2]>, usize)> = contours
        .iter()
        .flat_map(|c| c.geometry().0.iter())
        .map(|p| {
            let ring = super::open_ring(p.exterior().0.iter().map(|c| [c.x, f64::from(h) - c.y]));
            (
                super::signed_area(&ring).abs() / 2.0,
                ring,
                p.interiors().len(),
            )
        })
        .filter(|(a, r, _)| *a > 0.0 && r.len() >= 3)
        .collect();
    if parts.is_empty() {
        return Err(ImportError::file(
            "no foreground: every pixel is on the background's side of the threshold",
        ));
    }
    parts.sort_by(|a, b| b.0.total_cmp(&a.0));
    let at = pick(&options.select, parts.len(), "components")?;
    let (_, traced, holes) = parts.swap_remove(at);
    let ring = super::corners::restore(&traced);
    let mut left_out = Vec::new();
    if holes > 0 {
        left_out.push(format!(
            "{holes} hole{} ignored",
            if holes == 1 { "" } else { "s" }
        ));
    }
    let others = parts.len();
    if others > 0 {
        left_out.push(format!(
            "{others} other component{} left out (--select N takes one by decreasing area)",
            if others == 1 { "" } else { "s" }
        ));
    }
    Ok(Outline {
        read: format!(
            "traced 1 outline of {} points from {w} x {h} pixels{}",
            traced.len(),
            match traced.len() - ring.len() {
                0 => String::new(),
                _ => ", sharp corners restored".to_string(),
            }
        ),
        ring,
        left_out,
        unit: "px",
        default_tolerance: 0.5,
    })
}
