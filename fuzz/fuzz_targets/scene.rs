//! Scene parsing and validation on arbitrary bytes: an error or a scene, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use polygrasp::scene::{Scene, SceneOverrides};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(scene) = Scene::from_json(&text, &SceneOverrides::default()) {
        // Every valid scene has a polygon whose edges have unit normals and a finite centroid.
        for e in scene.polygon.edges() {
            assert!((e.normal.norm() - 1.0).abs() < 1e-9);
        }
        assert!(scene.polygon.centroid().x.is_finite());
        assert!(scene.grasp.rho() >= 0.0);
    }
});
