//! `import` on arbitrary bytes, as an image, an SVG, GeoJSON and WKT: an error or a part, never a
//! panic; a part is a valid polygon (it validates again as an object file), counter-clockwise,
//! and its stated Hausdorff distance within the tolerance.
#![no_main]

use libfuzzer_sys::fuzz_target;
use polygrasp::import::{import_bytes, Format, ImportOptions};
use polygrasp::scene::{Scene, SceneOverrides};

fuzz_target!(|data: &[u8]| {
    let options = ImportOptions::default();
    for format in [Format::Image, Format::Svg, Format::GeoJson, Format::Wkt] {
        if let Ok(imported) = import_bytes(data, format, None, &options) {
            let part = &imported.part;
            assert!(part.vertices.len() >= 3);
            assert!(polygrasp::import::signed_area(&part.vertices) > 0.0);
            assert!(part.simplified.hausdorff <= part.simplified.tolerance);
            let json = serde_json::to_string(part).unwrap();
            Scene::from_json(&json, &SceneOverrides::default()).expect("an imported part reads back");
        }
    }
});
