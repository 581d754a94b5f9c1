//! `regions`: independent regions of contact (the paper's §3 certificates), grown around the best
//! grasp of each triple of edges, ranked by their certified quality.

use super::VerbError;
use crate::region::certify::Setup;
use crate::report::{regions_record, RegionsRecord};
use crate::scene::Scene;
use crate::synthesis::regions::{best_seed, quality_region, rank, QualityRegion, MAX_TRIPLES};

/// What `regions` is asked.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RegionsRequest {
    /// The edges of fingers 1, 2, 3 (`--edges`; default every triple).
    pub edges: Option<[usize; 3]>,
    /// Every grasp of a region has L1 epsilon at least this (`--min-epsilon`; default 0).
    pub min_epsilon: Option<f64>,
    /// The best this many (`--top`; default all).
    pub top: Option<usize>,
    /// Disc fingers of this radius (`--finger-radius`).
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (`--min-spacing`).
    pub min_spacing: Option<f64>,
}

/// The regions, best first, as their record, and the best one's region (for a figure);
/// `progress` is called with the triples done.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::verb::regions::{regions, RegionsRequest};
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let request = RegionsRequest { edges: Some([0, 1, 2]), ..RegionsRequest::default() };
/// let (record, best) = regions(&scene, &request, &|_| {}).unwrap();
/// assert_eq!(record.found, 1);
/// assert!(best.is_some());
/// ```
pub fn regions(
    scene: &Scene,
    request: &RegionsRequest,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<(RegionsRecord, Option<QualityRegion>), VerbError> {
    let models = super::three_models(scene, "regions")?;
    let n = scene.polygon.num_edges();
    let center = scene.center_given.then(|| scene.grasp.center());
    let setup = |edges: [usize; 3]| Setup {
        polygon: &scene.polygon,
        center,
        edges,
        models,
    };
    let min_epsilon = request.min_epsilon.unwrap_or(0.0);
    if !(min_epsilon.is_finite() && min_epsilon >= 0.0) {
        return Err(VerbError::flag(format!(
            "--min-epsilon {min_epsilon}: must be a finite number >= 0"
        )));
    }
    if request.top == Some(0) {
        return Err(VerbError::flag("--top: must be at least 1"));
    }
    let (radius, spacing) = (
        request.finger_radius.unwrap_or(0.0),
        request.min_spacing.unwrap_or(0.0),
    );
    let reach = super::reach(scene, radius, spacing)?;
    let mut found: Vec<(QualityRegion, &'static str)> = Vec::new();
    match request.edges {
        Some(edges) => {
            let text = format!("{},{},{}", edges[0], edges[1], edges[2]);
            super::map::check_edges(scene, &text, &edges)?;
            let st = setup(edges);
            let from_grasp = (scene.contacts.len() == 3
                && (0..3).all(|i| scene.contacts[i].edge == edges[i]))
            .then(|| {
                quality_region(
                    &st,
                    [0, 1, 2].map(|i| scene.contacts[i].s),
                    min_epsilon,
                    &reach,
                )
            })
            .flatten();
            match from_grasp {
                Some(r) => found.push((r, "grasp")),
                None => found.extend(
                    best_seed(&st, &reach)
                        .and_then(|(seed, _)| quality_region(&st, seed, min_epsilon, &reach))
                        .map(|r| (r, "best grasp")),
                ),
            }
        }
        None => {
            let count = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
            if count > MAX_TRIPLES {
                return Err(VerbError::flag(format!(
                    "regions: the polygon's {n} edges make {count} edge triples, more than {MAX_TRIPLES}: give one with --edges"
                )));
            }
            let triples = crate::region::map::edge_triples(n);
            let done = std::sync::atomic::AtomicUsize::new(0);
            use rayon::prelude::*;
            let regions: Vec<_> = triples
                .par_iter()
                .filter_map(|&t| {
                    let st = setup(t);
                    let r = best_seed(&st, &reach)
                        .and_then(|(seed, _)| quality_region(&st, seed, min_epsilon, &reach));
                    progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
                    r
                })
                .collect();
            found.extend(regions.into_iter().map(|r| (r, "best grasp")));
        }
    }
    let total = found.len();
    let mut ranked: Vec<QualityRegion> = found.iter().map(|(r, _)| r.clone()).collect();
    rank(&mut ranked, &scene.polygon);
    let from = |r: &QualityRegion| {
        found
            .iter()
            .find(|(q, _)| q == r)
            .map_or("best grasp", |(_, f)| *f)
    };
    let mut found: Vec<(QualityRegion, &'static str)> = ranked
        .into_iter()
        .map(|r| {
            let f = from(&r);
            (r, f)
        })
        .collect();
    found.truncate(request.top.unwrap_or(usize::MAX));
    let mut record = regions_record(&scene.polygon, &found);
    record.found = total;
    record.min_epsilon = min_epsilon;
    Ok((record, found.into_iter().next().map(|(r, _)| r)))
}
