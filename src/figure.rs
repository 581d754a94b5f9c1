//! Figures written to files: SVG as drawn, PNG and PDF rendered from it in pure Rust (`resvg`
//! with `tiny-skia` for PNG, `svg2pdf` for PDF), by the file's extension.
//!
//! Text is set in the shipped DejaVu Sans (`assets/fonts/`, embedded in the library; no system
//! font is ever looked up), so a figure renders to the same bytes on every machine and every
//! run. The SVG's unit is the CSS pixel, 1/96 inch: a PNG at `dpi` has `dpi / 96` pixels per
//! unit, and a PDF page has the SVG's size at 96 units to the inch (720 units are 7.5 inches).

use std::path::Path;
use std::sync::{Arc, OnceLock};

use resvg::{tiny_skia, usvg};

/// DejaVu Sans, regular and bold (Bitstream Vera license, `assets/fonts/LICENSE-DejaVu.txt`).
const FONTS: [&[u8]; 2] = [
    include_bytes!("../assets/fonts/DejaVuSans.ttf"),
    include_bytes!("../assets/fonts/DejaVuSans-Bold.ttf"),
];

/// The PNG resolution when none is asked for.
pub const DEFAULT_DPI: f32 = 150.0;

/// The resolutions accepted, in dots per inch.
pub const DPI_RANGE: std::ops::RangeInclusive<f32> = 10.0..=2400.0;

/// The most pixels a PNG may have (256 MiB of RGBA), refused before the image is allocated.
pub const MAX_PIXELS: u64 = 1 << 26;

/// A figure file's format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// The SVG as drawn.
    Svg,
    /// A raster image at a resolution.
    Png,
    /// A vector page, text as embedded (subset) glyphs.
    Pdf,
}

impl Format {
    /// The format named by a path's extension (`.svg`, `.png`, `.pdf`, any case), or a one-line
    /// reason.
    ///
    /// ```
    /// use polygrasp::figure::Format;
    /// use std::path::Path;
    /// assert_eq!(Format::of_path(Path::new("plan.PNG")), Ok(Format::Png));
    /// assert!(Format::of_path(Path::new("plan.gif")).unwrap_err().contains(".svg, .png or .pdf"));
    /// ```
    pub fn of_path(path: &Path) -> Result<Format, String> {
        let extension = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match extension.as_deref() {
            Some("svg") => Ok(Format::Svg),
            Some("png") => Ok(Format::Png),
            Some("pdf") => Ok(Format::Pdf),
            _ => Err("a figure is written as .svg, .png or .pdf, by the file's extension".into()),
        }
    }
}

/// Checks a PNG resolution: a finite number in [`DPI_RANGE`].
///
/// ```
/// assert!(polygrasp::figure::check_dpi(300.0).is_ok());
/// assert!(polygrasp::figure::check_dpi(0.0).is_err());
/// ```
pub fn check_dpi(dpi: f32) -> Result<f32, String> {
    if DPI_RANGE.contains(&dpi) {
        Ok(dpi)
    } else {
        Err(format!(
            "must be a number of dots per inch from {} to {}, got {dpi}",
            DPI_RANGE.start(),
            DPI_RANGE.end()
        ))
    }
}

/// The font database: the shipped fonts only, DejaVu Sans standing for every generic family.
fn fonts() -> Arc<usvg::fontdb::Database> {
    static FONT_DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    FONT_DB
        .get_or_init(|| {
            let mut db = usvg::fontdb::Database::new();
            for font in FONTS {
                db.load_font_data(font.to_vec());
            }
            db.set_sans_serif_family("DejaVu Sans");
            db.set_serif_family("DejaVu Sans");
            db.set_monospace_family("DejaVu Sans");
            Arc::new(db)
        })
        .clone()
}

/// The SVG text parsed as the renderers see it, with the shipped fonts.
fn tree(svg: &str) -> Result<usvg::Tree, String> {
    let options = usvg::Options {
        font_family: "DejaVu Sans".to_owned(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    usvg::Tree::from_str(svg, &options).map_err(|e| format!("cannot read the figure: {e}"))
}

/// The figure `svg` (an SVG document's text) in `format`: the text itself as SVG, else
/// rendered; `dpi` sets a PNG's resolution (see [`DEFAULT_DPI`]) and is ignored otherwise. The
/// same input gives the same bytes. A one-line reason when the image would exceed
/// [`MAX_PIXELS`] (before it is allocated) or the document cannot be read.
///
/// ```
/// use polygrasp::figure::{render, Format};
/// let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="96" height="48" viewBox="0 0 96 48">
///   <rect width="96" height="48" fill="white"/><text x="4" y="30" font-size="20">mu*</text></svg>"#;
/// let png = render(svg, Format::Png, 192.0).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// // 192 dpi: two pixels to the unit, so 192 x 96 (the IHDR chunk's width and height).
/// assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 192);
/// assert_eq!(u32::from_be_bytes(png[20..24].try_into().unwrap()), 96);
/// let pdf = render(svg, Format::Pdf, 192.0).unwrap();
/// assert!(pdf.starts_with(b"%PDF-"));
/// assert_eq!(render(svg, Format::Pdf, 192.0).unwrap(), pdf);
/// ```
pub fn render(svg: &str, format: Format, dpi: f32) -> Result<Vec<u8>, String> {
    match format {
        Format::Svg => Ok(svg.as_bytes().to_vec()),
        Format::Png => {
            let dpi = check_dpi(dpi)?;
            let tree = tree(svg)?;
            let scale = dpi / 96.0;
            let size = tree.size();
            let (width, height) = (
                (size.width() * scale).ceil(),
                (size.height() * scale).ceil(),
            );
            if !(width >= 1.0 && height >= 1.0) || (width as u64) * (height as u64) > MAX_PIXELS {
                return Err(format!(
                    "a PNG of {width} x {height} pixels at {dpi} dpi is over the limit of {MAX_PIXELS} pixels: lower --dpi"
                ));
            }
            let mut pixmap = tiny_skia::Pixmap::new(width as u32, height as u32)
                .ok_or_else(|| format!("cannot make a PNG of {width} x {height} pixels"))?;
            resvg::render(
                &tree,
                tiny_skia::Transform::from_scale(scale, scale),
                &mut pixmap.as_mut(),
            );
            pixmap
                .encode_png()
                .map_err(|e| format!("cannot encode the PNG: {e}"))
        }
        Format::Pdf => {
            let tree = tree(svg)?;
            // Text as outlines: the PDF then holds no font, and svg2pdf writes fonts in a hash
            // map's order, which would change the bytes from run to run.
            let options = svg2pdf::ConversionOptions {
                embed_text: false,
                ..svg2pdf::ConversionOptions::default()
            };
            svg2pdf::to_pdf(&tree, options, svg2pdf::PageOptions { dpi: 96.0 })
                .map(sort_resource_entries)
                .map_err(|e| format!("cannot make the PDF: {e}"))
        }
    }
}

/// The PDF with the entries of every resource dictionary (`/ExtGState <<`, `/XObject <<`, ...)
/// in sorted order. svg2pdf writes them in a hash map's order, different on every run; each is a
/// line of its own, so sorting the lines of a dictionary keeps every object's length and the
/// cross-reference table's offsets valid. Streams are left alone.
fn sort_resource_entries(mut pdf: Vec<u8>) -> Vec<u8> {
    const KEYS: [&[u8]; 6] = [
        b"/ExtGState <<",
        b"/XObject <<",
        b"/Pattern <<",
        b"/Shading <<",
        b"/ColorSpace <<",
        b"/Font <<",
    ];
    let mut at = 0;
    while at < pdf.len() {
        let line_end = pdf[at..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(pdf.len(), |i| at + i);
        let line = &pdf[at..line_end];
        if line == b"stream" {
            // Skip the stream's bytes, to the line that ends it.
            at = find(&pdf, b"\nendstream", line_end).map_or(pdf.len(), |i| i + 1);
            continue;
        }
        let indent = line.iter().take_while(|&&b| b == b' ').count();
        if KEYS.contains(&&line[indent..]) {
            // The entries: lines indented two more, starting with a name, up to the closing `>>`.
            let mut entries: Vec<Vec<u8>> = Vec::new();
            let mut next = line_end + 1;
            let closing = [vec![b' '; indent], b">>".to_vec()].concat();
            loop {
                let end = pdf[next.min(pdf.len())..]
                    .iter()
                    .position(|&b| b == b'\n')
                    .map_or(pdf.len(), |i| next + i);
                let entry = &pdf[next.min(pdf.len())..end];
                if entry == closing.as_slice() || next >= pdf.len() {
                    break;
                }
                let name = entry.iter().take_while(|&&b| b == b' ').count() == indent + 2
                    && entry.get(indent + 2) == Some(&b'/');
                if !name {
                    entries.clear();
                    break;
                }
                entries.push(entry.to_vec());
                next = end + 1;
            }
            if !entries.is_empty() {
                entries.sort();
                let sorted = entries.join(&b'\n');
                let start = line_end + 1;
                pdf[start..start + sorted.len()].copy_from_slice(&sorted);
            }
        }
        at = line_end + 1;
    }
    pdf
}

/// The first index of `needle` in `haystack` at or after `from`.
fn find(haystack: &[u8], needle: &[u8], from: usize) -> Option<usize> {
    haystack
        .get(from..)?
        .windows(needle.len())
        .position(|w| w == needle)
        .map(|i| from + i)
}
