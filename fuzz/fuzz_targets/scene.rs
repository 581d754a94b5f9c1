//! Scene parsing and validation on arbitrary bytes: an error or a scene, never a panic; a scene
//! only from one JSON object with nothing after it; numbers in a valid scene finite and within
//! the documented range; every number of a check's record finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use polygrasp::closure::CheckOptions;
use polygrasp::api::check::check_scene;
use polygrasp::api::Method;
use polygrasp::scene::{Scene, SceneOverrides};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(scene) = Scene::from_json(&text, &SceneOverrides::default()) {
        // One JSON object, nothing after it (a BOM before it is allowed).
        let body = text.strip_prefix('\u{feff}').unwrap_or(&text);
        assert!(body.trim_start().starts_with('{'), "{text}");
        assert!(serde_json::from_str::<serde_json::Value>(body).is_ok(), "{text}");
        // Every valid scene has a polygon whose edges have unit normals and a finite centroid,
        // within the range.
        for e in scene.polygon.edges() {
            assert!((e.normal.norm() - 1.0).abs() < 1e-9);
            assert!(e.a.x.abs() <= 1e100 && e.a.y.abs() <= 1e100);
        }
        assert!(scene.polygon.centroid().x.is_finite());
        assert!(scene.grasp.rho() >= 0.0 && scene.grasp.rho().is_finite());
        if !scene.contacts.is_empty() {
            if let Ok((record, _)) = check_scene(&scene, Method::Hull, &CheckOptions::default(), false) {
                let json = serde_json::to_string(&record).unwrap();
                assert!(!json.contains("null,\"epsilon_metric\""), "{json}");
                assert!(record.epsilon.is_finite() && record.rho.is_finite());
                for c in &record.contacts {
                    assert!(c.point.iter().chain(&c.normal).all(|x| x.is_finite()), "{json}");
                }
            }
        }
    }
});
