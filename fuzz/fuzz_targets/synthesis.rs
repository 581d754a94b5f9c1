//! Synthesis on arbitrary scenes: every sampled placement has closure by the hull test and is
//! reachable; `best`'s bound is never below its epsilon, and its grasp has closure.
#![no_main]

use libfuzzer_sys::fuzz_target;
use polygrasp::closure::hull::{verdict, HULL_TOL};
use polygrasp::closure::{Grasp, Verdict};
use polygrasp::scene::{Scene, SceneOverrides};
use polygrasp::synthesis::{best, sample, BestOptions, Hand, Problem, SampleOptions};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(scene) = Scene::from_json(&text, &SceneOverrides::default()) else {
        return;
    };
    let n = scene.polygon.num_edges();
    if n > 12 {
        return;
    }
    let mu = scene.default_mu.unwrap_or(0.5);
    let letters = ["FF", "FFN", "FNF", "FFF", "NNNN"][data.len() % 5];
    let hand = Hand::parse(letters, Some(mu)).unwrap();
    let center = scene.center_given.then(|| scene.grasp.center());
    let size = scene.polygon.edges().iter().map(|e| e.length).fold(0.0, f64::max);
    let radius = [0.0, 0.05, 0.2][data.len() % 3] * size;
    let Ok(problem) = Problem::new(scene.polygon.clone(), center, hand).with_reach(radius, 0.0) else {
        return;
    };
    let mut options = SampleOptions::new(8, data.len() as u64);
    options.max_tries = 3000;
    sample(&problem, &options, |s| {
        let g = Grasp::new(&scene.polygon, center, &s.contacts).unwrap();
        assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure, "{text}: {s:?}");
        let places: Vec<(usize, f64)> = s.contacts.iter().map(|c| (c.edge, c.s)).collect();
        assert!(problem.reach().check(&places).reachable, "{text}: {s:?}");
    });
    let found = best(&problem, &BestOptions::new(1e-2, 3000)).unwrap();
    assert!(found.upper_bound >= found.epsilon, "{text}: {found:?}");
    if let Some(contacts) = &found.contacts {
        let g = Grasp::new(&scene.polygon, center, contacts).unwrap();
        assert!(found.epsilon > 0.0);
        assert_ne!(verdict(&g, HULL_TOL), Verdict::NoClosure, "{text}: {found:?}");
    }
});
