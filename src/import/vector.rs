//! GeoJSON and WKT: the exterior ring of a polygon, as given (holes reported and ignored).

use super::{pick, ImportError, ImportOptions, Outline, Select};
use geo::{Geometry, Polygon};

/// A polygon with the name its feature gives it.
type Named = (Polygon<f64>, Option<String>);

/// The polygons of a geometry, in order.
fn polygons(g: Geometry<f64>, name: Option<String>, out: &mut Vec<Named>) {
    match g {
        Geometry::Polygon(p) => out.push((p, name)),
        Geometry::MultiPolygon(m) => out.extend(m.0.into_iter().map(|p| (p, name.clone()))),
        Geometry::GeometryCollection(c) => {
            for g in c.0 {
                polygons(g, name.clone(), out);
            }
        }
        _ => {}
    }
}

/// The chosen polygon's outline.
fn outline(
    mut found: Vec<Named>,
    options: &ImportOptions,
    kind: &str,
) -> Result<Outline, ImportError> {
    if found.is_empty() {
        return Err(ImportError::file(format!(
            "no Polygon or MultiPolygon in the {kind}"
        )));
    }
    let count = found.len();
    let at = match &options.select {
        Some(Select::Name(n)) => found
            .iter()
            .position(|(_, name)| name.as_deref() == Some(n.as_str()))
            .ok_or_else(|| ImportError::flag(format!("--select {n}: no feature has that name")))?,
        s => pick(s, count, "polygons")?,
    };
    let (polygon, _) = found.swap_remove(at);
    let holes = polygon.interiors().len();
    let ring = super::open_ring(polygon.exterior().0.iter().map(|c| [c.x, c.y]));
    let mut left_out = Vec::new();
    if holes > 0 {
        left_out.push(format!(
            "{holes} hole{} ignored",
            if holes == 1 { "" } else { "s" }
        ));
    }
    if count > 1 {
        left_out.push(format!(
            "{} other polygon{} left out (--select N or NAME)",
            count - 1,
            if count == 2 { "" } else { "s" }
        ));
    }
    Ok(Outline {
        read: format!("read polygon {at} of {}, {} points", count, ring.len()),
        ring,
        left_out,
        unit: "",
        default_tolerance: 0.0,
    })
}

/// Reads GeoJSON: a geometry, a Feature or a FeatureCollection.
pub fn read_geojson(text: &str, options: &ImportOptions) -> Result<Outline, ImportError> {
    let gj: geojson::GeoJson = text
        .parse()
        .map_err(|e| ImportError::file(format!("not GeoJSON: {e}")))?;
    let mut found = Vec::new();
    let geometry = |g: &geojson::Geometry| {
        Geometry::<f64>::try_from(g).map_err(|e| ImportError::file(format!("bad geometry: {e}")))
    };
    let name_of = |f: &geojson::Feature| {
        f.property("name")
            .and_then(|v| v.as_str())
            .map(str::to_string)
    };
    match gj {
        geojson::GeoJson::Geometry(g) => polygons(geometry(&g)?, None, &mut found),
        geojson::GeoJson::Feature(f) => {
            if let Some(g) = &f.geometry {
                polygons(geometry(g)?, name_of(&f), &mut found);
            }
        }
        geojson::GeoJson::FeatureCollection(c) => {
            for f in &c.features {
                if let Some(g) = &f.geometry {
                    polygons(geometry(g)?, name_of(f), &mut found);
                }
            }
        }
    }
    outline(found, options, "GeoJSON")
}

/// Reads WKT: a POLYGON, MULTIPOLYGON or GEOMETRYCOLLECTION.
pub fn read_wkt(text: &str, options: &ImportOptions) -> Result<Outline, ImportError> {
    let w: wkt::Wkt<f64> = text
        .trim()
        .parse()
        .map_err(|e| ImportError::file(format!("not WKT: {e}")))?;
    let g: Geometry<f64> = w
        .try_into()
        .map_err(|e| ImportError::file(format!("bad WKT geometry: {e:?}")))?;
    let mut found = Vec::new();
    polygons(g, None, &mut found);
    outline(found, options, "WKT")
}
