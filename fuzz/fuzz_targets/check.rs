//! `check` on arbitrary scenes: the hull test, the epsilons and, for two or three contacts, the
//! paper's test; the two exact tests must agree wherever neither says boundary.
#![no_main]

use libfuzzer_sys::fuzz_target;
use polygrasp::closure::hull::{verdict, Verdict, HULL_TOL};
use polygrasp::closure::paper::paper_check;
use polygrasp::closure::{check, CheckOptions, EpsilonMetric};
use polygrasp::scene::{Scene, SceneOverrides};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(scene) = Scene::from_json(&text, &SceneOverrides::default()) else {
        return;
    };
    let g = &scene.grasp;
    let l1 = check(g, &CheckOptions::default()).expect("L1 takes any grasp");
    assert!(l1.epsilon >= 0.0 && l1.epsilon.is_finite());
    if g.contacts().len() <= 4 {
        let linf = check(g, &CheckOptions::with_metric(EpsilonMetric::LInf)).unwrap();
        assert!(linf.epsilon >= 0.0);
    }
    if (2..=3).contains(&g.contacts().len()) {
        let h = verdict(g, HULL_TOL);
        let p = paper_check(g).verdict;
        if h != Verdict::Boundary && p != Verdict::Boundary {
            assert_eq!(h, p, "hull and paper disagree on {text}");
        }
        let _ = polygrasp::closure::forces::contact_forces(g, [0.3, -1.0, 0.2]);
    }
});
