//! `polygrasp import`: an object file from a drawing, an image or a GIS file.

use super::fail::{fail, Fail};
use super::output::emit;
use clap::Args;
use polygrasp::import::{import_bytes, import_file, ImportOptions, Select};
use std::path::PathBuf;
use std::process::ExitCode;

/// Flags of `import`.
#[derive(Args)]
pub struct ImportArgs {
    /// The part: an image (.png, .pgm, .ppm, .pbm, .jpg, .bmp), a drawing (.svg), GeoJSON
    /// (.geojson, .json) or WKT (.wkt).
    pub file: PathBuf,
    /// Simplify the outline so that it stays within T of the one read (Hausdorff), in the
    /// input's units (pixels for images; default 0.5 for images, 0 for vector files).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// Output units per input unit (per pixel for images; default 1).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub scale: Option<f64>,
    /// The part's coefficient of friction, written into the object file.
    #[arg(long, value_name = "MU", allow_negative_numbers = true)]
    pub mu: Option<f64>,
    /// The part's name (default the file's name without its extension).
    #[arg(long, value_name = "NAME")]
    pub name: Option<String>,
    /// Which outline of several: an index from 0 (images and SVG: by decreasing area; GeoJSON
    /// and WKT: in the file's order), or a GeoJSON feature's name property.
    #[arg(long, value_name = "N")]
    pub select: Option<String>,
    /// Images: the grey level from 0 to 255 between background and part (default Otsu's).
    #[arg(long, value_name = "V", allow_negative_numbers = true)]
    pub threshold: Option<f64>,
    /// Write the object file here instead of stdout.
    #[arg(short = 'o', long = "output", value_name = "OUT.json")]
    pub output: Option<PathBuf>,
}

/// Runs `import`: the object file on stdout (or into `-o`), what was read on stderr.
pub fn run(a: ImportArgs) -> Result<ExitCode, Fail> {
    let file = a.file.display().to_string();
    let select = a.select.map(|s| match s.trim().parse::<usize>() {
        Ok(i) => Select::Index(i),
        Err(_) => Select::Name(s),
    });
    let options = ImportOptions {
        tolerance: a.tolerance,
        scale: a.scale,
        mu: a.mu,
        name: a.name,
        select,
        threshold: a.threshold,
    };
    // Served: the part is the request's body, its format the name's extension.
    let read = match super::served::read_bytes(&a.file) {
        Some(bytes) => bytes.map_err(fail).and_then(|bytes| {
            let format = polygrasp::import::Format::of(&a.file).map_err(|e| fail(e.message))?;
            let name = options.name.clone();
            Ok(import_bytes(&bytes, format, name, &options))
        })?,
        None => import_file(&a.file, &options),
    };
    let imported = read.map_err(|e| {
        if e.of_file {
            fail(format!("{file}: {}", e.message))
        } else {
            fail(e.message)
        }
    })?;
    let mut json = serde_json::to_string(&imported.part).map_err(fail)?;
    json.push('\n');
    match &a.output {
        Some(out) => {
            std::fs::write(out, &json)
                .map_err(|e| fail(format!("{}: cannot write: {e}", out.display())))?;
            eprintln!(
                "polygrasp: {file}: {}; wrote {}",
                imported.summary,
                out.display()
            );
        }
        None => {
            emit(&json)?;
            if !super::served::serving() {
                eprintln!("polygrasp: {file}: {}", imported.summary);
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}
