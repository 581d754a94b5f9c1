//! Real parts in: an object file (the scene JSON without contacts) from a drawing, an image or a
//! GIS file, with normals that mean something.
//!
//! - **Images** ([`raster`]: PNG, PGM/PPM/PBM, JPEG, BMP): the part is the foreground, the
//!   background being the colour of the image's border; the outer boundary of the largest
//!   foreground component is traced at sub-pixel precision by marching squares on the grey levels
//!   (linear interpolation between pixel centres, not the pixel staircase), sharp corners restored
//!   where the iso-line cuts them ([`corners`]), holes reported and
//!   ignored (fingers touch from outside). x to the right, **y up** (rows flipped, so the part is
//!   not mirrored), in pixels times the scale.
//! - **SVG** ([`svg`], usvg): filled paths, polygons, rects, circles and ellipses with every
//!   transform applied, curves flattened within the tolerance; the SVG's physical unit where its
//!   width carries one (mm, cm, in, pt), else user units; y flipped as for images.
//! - **GeoJSON** and **WKT** ([`vector`]): the exterior ring of a Polygon or of one polygon of a
//!   MultiPolygon, Feature or FeatureCollection, as given.
//!
//! Every outline is then simplified within a stated bound ([`simplify`]: Ramer–Douglas–Peucker,
//! each dropped point within `tolerance` of the kept outline) and checked simple with the same
//! validation every verb uses; a simplification that is not simple is retried with half the
//! tolerance, and an outline that is not simple even unsimplified is refused.

pub mod corners;
pub mod raster;
pub mod simplify;
pub mod svg;
pub mod vector;

use crate::geometry::Polygon;
use serde::Serialize;
use std::fmt;
use std::path::Path;

/// The largest file `import` reads (vector files and compressed images alike).
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// An import that cannot be done: one line, naming the flag, or (`of_file`) about the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportError {
    /// What is wrong.
    pub message: String,
    /// Whether it is about the file (the command line writes the file's name before it).
    pub of_file: bool,
}

impl ImportError {
    /// An error about the file's content.
    pub fn file(message: impl fmt::Display) -> ImportError {
        ImportError {
            message: message.to_string(),
            of_file: true,
        }
    }

    /// An error about an option (`--select 3: ...`).
    pub fn flag(message: impl fmt::Display) -> ImportError {
        ImportError {
            message: message.to_string(),
            of_file: false,
        }
    }
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ImportError {}

/// Which outline of several to take.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Select {
    /// By index from 0: for images and SVG among the outlines by decreasing area, for GeoJSON and
    /// WKT among the polygons in the file's order.
    Index(usize),
    /// A GeoJSON feature by its `name` property.
    Name(String),
}

/// What `import` is asked.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImportOptions {
    /// The simplification's bound, in the input's units (pixels for images); default half a
    /// pixel for images, 0 (no simplification) for vector files.
    pub tolerance: Option<f64>,
    /// Output units per input unit (default 1).
    pub scale: Option<f64>,
    /// The part's coefficient of friction, written into the object file.
    pub mu: Option<f64>,
    /// The part's name (default the file's stem).
    pub name: Option<String>,
    /// Which outline, when there are several (default the largest, or the first polygon).
    pub select: Option<Select>,
    /// Images: the grey level (0 to 255) between background and part (default Otsu's).
    pub threshold: Option<f64>,
}

/// How the outline was simplified: the bound asked, the Hausdorff distance between the
/// vertices of the outline read and the simplified outline (both ways), and how many vertices it
/// had. In the input's units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Simplified {
    /// The bound asked.
    pub tolerance: f64,
    /// The Hausdorff distance between the outline read and the one written (vertex to outline,
    /// both ways), at most `tolerance`.
    pub hausdorff: f64,
    /// The vertices of the outline read.
    pub from: usize,
}

/// The object file `import` writes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Part {
    /// The part's name.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The outline, counter-clockwise, in the output's units, y up.
    pub vertices: Vec<[f64; 2]>,
    /// The coefficient of friction asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu: Option<f64>,
    /// How the outline was simplified.
    pub simplified: Simplified,
}

/// A part and what was read, in words for one line on stderr.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The object file.
    pub part: Part,
    /// What was read: `traced 1 outline of 2210 points, simplified to 286 vertices within 0.5
    /// px; 1 hole ignored`.
    pub summary: String,
}

/// An outline as read, before simplification: its ring (closed implicitly, no repeated last
/// point) in the input's units with y up, and the words for the summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    /// The ring.
    pub ring: Vec<[f64; 2]>,
    /// What was read (`traced 1 outline of 2210 points`).
    pub read: String,
    /// What was left out (`1 hole ignored`, `2 other components`), if anything.
    pub left_out: Vec<String>,
    /// The input's unit in words (`px`, `mm`, or empty).
    pub unit: &'static str,
    /// The default tolerance for this kind of input.
    pub default_tolerance: f64,
}

/// The formats `import` reads, by the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// PNG, PGM/PPM/PBM/PNM, JPEG, BMP.
    Image,
    /// SVG.
    Svg,
    /// GeoJSON (`.geojson`, or `.json` holding GeoJSON).
    GeoJson,
    /// WKT (`.wkt`).
    Wkt,
}

impl Format {
    /// The format of a file name, by its extension.
    pub fn of(path: &Path) -> Result<Format, ImportError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .unwrap_or_default();
        Ok(match ext.as_str() {
            "png" | "pgm" | "ppm" | "pbm" | "pnm" | "jpg" | "jpeg" | "bmp" => Format::Image,
            "svg" => Format::Svg,
            "geojson" | "json" => Format::GeoJson,
            "wkt" => Format::Wkt,
            "dxf" => return Err(ImportError::file(
                "DXF is not read (no maintained crate parses it for us): export the drawing as SVG",
            )),
            _ => {
                let which = if ext.is_empty() {
                    "no extension to tell the format by".to_string()
                } else {
                    format!("unknown format '.{ext}'")
                };
                return Err(ImportError::file(format!(
                    "{which}: import reads .png, .pgm, .ppm, .pbm, .jpg, .bmp, .svg, .geojson, .json and .wkt"
                )));
            }
        })
    }
}

/// Reads the part in `path` (the format by its extension) and makes its object file, named
/// after the file unless the options name it.
pub fn import_file(path: &Path, options: &ImportOptions) -> Result<Imported, ImportError> {
    let format = Format::of(path)?;
    let size = std::fs::metadata(path)
        .map_err(|e| ImportError::file(format!("cannot read: {e}")))?
        .len();
    if size > MAX_FILE_BYTES {
        return Err(ImportError::file(format!(
            "the file has {size} bytes, more than the {MAX_FILE_BYTES} import reads"
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| ImportError::file(format!("cannot read: {e}")))?;
    let name = options.name.clone().or_else(|| {
        path.file_stem()
            .and_then(|s| s.to_str())
            .map(str::to_string)
    });
    import_bytes(&bytes, format, name, options)
}

/// Reads a part from a file's bytes in `format` and makes its object file named `name`.
///
/// ```
/// use polygrasp::import::{import_bytes, Format, ImportOptions};
///
/// let wkt = b"POLYGON((0 0, 2 0, 2 1, 0 1, 0 0))";
/// let part = import_bytes(wkt, Format::Wkt, Some("bar".into()), &ImportOptions::default()).unwrap();
/// assert_eq!(part.part.vertices, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
/// ```
pub fn import_bytes(
    bytes: &[u8],
    format: Format,
    name: Option<String>,
    options: &ImportOptions,
) -> Result<Imported, ImportError> {
    let outline = match format {
        Format::Image => raster::read(bytes, options)?,
        _ => {
            let text = std::str::from_utf8(bytes)
                .map_err(|e| ImportError::file(format!("not UTF-8 text: {e}")))?;
            match format {
                Format::Svg => svg::read(text, options)?,
                Format::GeoJson => vector::read_geojson(text, options)?,
                _ => vector::read_wkt(text, options)?,
            }
        }
    };
    make_part(outline, name, options)
}

/// Simplifies, validates and scales an outline into the object file.
pub fn make_part(
    outline: Outline,
    name: Option<String>,
    options: &ImportOptions,
) -> Result<Imported, ImportError> {
    let tolerance = options.tolerance.unwrap_or(outline.default_tolerance);
    if !(tolerance.is_finite() && tolerance >= 0.0) {
        return Err(ImportError::flag(format!(
            "--tolerance {tolerance}: must be a finite number >= 0"
        )));
    }
    let scale = options.scale.unwrap_or(1.0);
    if !(scale.is_finite() && scale > 0.0) {
        return Err(ImportError::flag(format!(
            "--scale {scale}: must be a finite number > 0"
        )));
    }
    if let Some(mu) = options.mu {
        crate::closure::model::check_mu(mu)
            .map_err(|e| ImportError::flag(format!("--mu {mu}: {e}")))?;
    }
    let from = outline.ring.len();
    let (ring, hausdorff) = simplify::simplify_simple(&outline.ring, tolerance)?;
    let mut vertices: Vec<[f64; 2]> = ring.iter().map(|p| [p[0] * scale, p[1] * scale]).collect();
    if signed_area(&vertices) < 0.0 {
        vertices.reverse();
    }
    Polygon::from_coords(&vertices).map_err(|e| {
        ImportError::file(format!(
            "the outline scaled by {scale} is not a polygon: {e}"
        ))
    })?;
    let unit = if outline.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", outline.unit)
    };
    let mut summary = if tolerance > 0.0 {
        format!(
            "{}, simplified to {} vertices within {tolerance}{unit} (Hausdorff {:.3}{unit})",
            outline.read,
            vertices.len(),
            hausdorff
        )
    } else {
        format!("{}, {} vertices as given", outline.read, vertices.len())
    };
    if !outline.left_out.is_empty() {
        summary.push_str("; ");
        summary.push_str(&outline.left_out.join(", "));
    }
    Ok(Imported {
        part: Part {
            name,
            vertices,
            mu: options.mu,
            simplified: Simplified {
                tolerance,
                hausdorff,
                from,
            },
        },
        summary,
    })
}

/// Twice the signed area of a ring (positive counter-clockwise).
pub fn signed_area(ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (p, q) = (ring[i], ring[(i + 1) % n]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum()
}

/// A ring without its closing repeat and without consecutive repeated points.
pub fn open_ring(points: impl IntoIterator<Item = [f64; 2]>) -> Vec<[f64; 2]> {
    let mut ring: Vec<[f64; 2]> = Vec::new();
    for p in points {
        if ring.last() != Some(&p) {
            ring.push(p);
        }
    }
    while ring.len() > 1 && ring.first() == ring.last() {
        ring.pop();
    }
    ring
}

/// The index `select` picks among `count` outlines (its error names `--select`).
pub fn pick(select: &Option<Select>, count: usize, what: &str) -> Result<usize, ImportError> {
    match select {
        None => Ok(0),
        Some(Select::Index(i)) if *i < count => Ok(*i),
        Some(Select::Index(i)) => Err(ImportError::flag(format!(
            "--select {i}: the file has {count} {what} (indices from 0)"
        ))),
        Some(Select::Name(n)) => Err(ImportError::flag(format!(
            "--select {n}: only GeoJSON features are selected by name; give an index"
        ))),
    }
}
