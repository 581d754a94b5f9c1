//! `regions`: independent regions of contact (the paper's §3 certificates), grown around the best
//! grasp of each choice of edges, ranked by their certified quality; for hands of two to five
//! fingers (a region is one segment per finger, certified at the `2^k` corners of its box).

use super::VerbError;
use crate::closure::ContactModel;
use crate::region::certify::Setup;
use crate::region::certify::{Segment, Witness};
use crate::region::map::choose;
use crate::region::reach::Reach;
use crate::region::svg::Document;
use crate::scene::Scene;
use crate::synthesis::region_search::{top_regions, SearchOptions};
use crate::synthesis::regions::{
    best_seed, lists_every_region, quality_region, rank, QualityRegion,
};
use serde::Serialize;

/// The regions listed when `top` is not given and the choices of edges are too many to list
/// every region ([`lists_every_region`]: below, all of them).
pub const LARGE_TOP: usize = 10;

/// What `regions` is asked.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RegionsRequest {
    /// The fingers' models, one letter each (`--models`; default the scene's contacts', else
    /// three frictional fingers with the scene's mu).
    pub models: Option<String>,
    /// One edge per finger (`--edges`; default every choice of edges, two fingers on one edge
    /// among them).
    pub edges: Option<Vec<usize>>,
    /// Every grasp of a region has L1 epsilon at least this (`--min-epsilon`; default 0).
    pub min_epsilon: Option<f64>,
    /// The best this many (`--top`; default all, or [`LARGE_TOP`] when the choices of edges are
    /// too many, [`lists_every_region`]).
    pub top: Option<usize>,
    /// Stop searching when this much time has passed (`--time-limit`): the regions found so far,
    /// `complete: false`.
    pub time_limit: Option<std::time::Duration>,
    /// The regions listed are the best to within this (`--gap`; default
    /// [`DEFAULT_GAP`](crate::synthesis::region_search::DEFAULT_GAP)): no region not listed has
    /// a certified lower bound above the last one's by more.
    pub gap: Option<f64>,
    /// Disc fingers of this radius (`--finger-radius`).
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (`--min-spacing`).
    pub min_spacing: Option<f64>,
    /// No contact closer than this to a vertex, along its edge (`--edge-margin`).
    pub edge_margin: Option<f64>,
    /// The title of the best region's figure, when one is wanted.
    pub figure: Option<String>,
}

/// The regions, best first, as their record, and the best one's figure when asked for;
/// `progress` is called with the edge choices done.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::regions::{regions, RegionsRequest};
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let request = RegionsRequest { edges: Some(vec![0, 1, 2]), ..RegionsRequest::default() };
/// let (record, _) = regions(&scene, &request, &|_| {}).unwrap();
/// assert_eq!(record.found, 1);
/// // Four frictional fingers, one per side: a region of four segments.
/// let four = RegionsRequest { models: Some("FFFF".into()), ..RegionsRequest::default() };
/// let (record, _) = regions(&scene, &four, &|_| {}).unwrap();
/// assert_eq!(record.regions[0].len(), 4);
/// ```
pub fn regions(
    scene: &Scene,
    request: &RegionsRequest,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<(RegionsRecord, Option<Document>), VerbError> {
    let models = hand_models(scene, request)?;
    match models.len() {
        2 => regions_of::<2>(scene, request, &models, progress),
        3 => regions_of::<3>(scene, request, &models, progress),
        4 => regions_of::<4>(scene, request, &models, progress),
        5 => regions_of::<5>(scene, request, &models, progress),
        k => Err(VerbError::flag(format!(
            "--models: regions takes hands of 2 to {} fingers, got {k}",
            super::MAX_FINGERS
        ))),
    }
}

/// The hand's models: `--models`, else the scene's contacts' (two to five), else three
/// frictional fingers with the scene's mu.
pub fn hand_models(
    scene: &Scene,
    request: &RegionsRequest,
) -> Result<Vec<ContactModel>, VerbError> {
    if let Some(letters) = &request.models {
        let hand = crate::synthesis::Hand::parse(letters, scene.default_mu)
            .map_err(|e| VerbError::flag(format!("--models {letters}: {e}")))?;
        return Ok(hand.models().to_vec());
    }
    if (2..=super::MAX_FINGERS).contains(&scene.contacts.len()) && scene.contacts.len() != 3 {
        return Ok(scene.contacts.iter().map(|c| c.model).collect());
    }
    Ok(super::three_models(scene, "regions")?.to_vec())
}

fn regions_of<const K: usize>(
    scene: &Scene,
    request: &RegionsRequest,
    models: &[ContactModel],
    progress: &(dyn Fn(usize) + Sync),
) -> Result<(RegionsRecord, Option<Document>), VerbError> {
    let models: [ContactModel; K] = std::array::from_fn(|i| models[i]);
    let n = scene.polygon.num_edges();
    let center = scene.center_given.then(|| scene.grasp.center());
    let setup = |edges: [usize; K]| Setup {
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
    let gap = request
        .gap
        .unwrap_or(crate::synthesis::region_search::DEFAULT_GAP);
    if !(gap.is_finite() && gap >= 0.0) {
        return Err(VerbError::flag(format!(
            "--gap {gap}: must be a finite number >= 0"
        )));
    }
    let (radius, spacing) = (
        request.finger_radius.unwrap_or(0.0),
        request.min_spacing.unwrap_or(0.0),
    );
    let reach = super::reach(scene, radius, spacing, request.edge_margin.unwrap_or(0.0))?;
    let mut found: Vec<(QualityRegion<K>, &'static str)> = Vec::new();
    // The chain search's (complete, edge choices sought, bound of the unsought, regions grown).
    let mut search = None;
    match &request.edges {
        Some(edges) => {
            let text = edges
                .iter()
                .map(|e| e.to_string())
                .collect::<Vec<_>>()
                .join(",");
            if edges.len() != K {
                return Err(VerbError::flag(format!(
                    "--edges {text}: expected one edge per finger, {K} edge numbers"
                )));
            }
            super::check_edges(scene, &text, edges)?;
            let edges: [usize; K] = std::array::from_fn(|i| edges[i]);
            let st = setup(edges);
            let from_grasp = (scene.contacts.len() == K
                && (0..K).all(|i| scene.contacts[i].edge == edges[i]))
            .then(|| {
                quality_region(
                    &st,
                    std::array::from_fn(|i| scene.contacts[i].s),
                    min_epsilon,
                    &reach,
                )
            })
            .flatten();
            match from_grasp {
                Some(r) => found.push((r, "grasp")),
                None => found.extend(seeded(&st, min_epsilon, &reach)),
            }
        }
        None => {
            // Choices with repetition: C(n + K - 1, K).
            let count = choose(n + K - 1, K);
            let top = match request.top {
                Some(t) => t,
                None if lists_every_region(count, K) => usize::MAX,
                None => LARGE_TOP,
            };
            let options = SearchOptions {
                top,
                min_epsilon,
                gap,
                time_limit: request.time_limit,
            };
            let result = top_regions(&scene.polygon, center, models, &reach, &options, progress);
            search = Some((
                result.complete,
                result.seeded,
                result.unsearched_bound,
                result.found,
            ));
            found.extend(result.regions.into_iter().map(|r| (r, "best grasp")));
        }
    }
    let total = found.len();
    let mut ranked: Vec<QualityRegion<K>> = found.iter().map(|(r, _)| r.clone()).collect();
    rank(&mut ranked, &scene.polygon);
    let from = |r: &QualityRegion<K>| {
        found
            .iter()
            .find(|(q, _)| q == r)
            .map_or("best grasp", |(_, f)| *f)
    };
    let mut found: Vec<(QualityRegion<K>, &'static str)> = ranked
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
    if let Some((complete, seeded, unsearched, grown)) = search {
        record.found = grown;
        record.complete = complete;
        record.gap = gap;
        record.searched = seeded;
        record.unsearched_bound = unsearched;
    }
    // The figure draws the best region; when more are listed, its title says which it is.
    let figure = match (&request.figure, found.first()) {
        (Some(title), Some((best, _))) => Some(crate::region::svg::regions_figure(
            &scene.polygon,
            &best.region,
            &if found.len() > 1 {
                format!("{title}: region 1 (the best) of the {} listed", found.len())
            } else {
                title.clone()
            },
        )),
        _ => None,
    };
    Ok((record, figure))
}

/// The region about the best grasp of a setup's edges.
fn seeded<const K: usize>(
    setup: &Setup<K>,
    min_epsilon: f64,
    reach: &Reach,
) -> Option<(QualityRegion<K>, &'static str)> {
    best_seed(setup, reach)
        .and_then(|(seed, _)| quality_region(setup, seed, min_epsilon, reach))
        .map(|r| (r, "best grasp"))
}

/// The details of one certified region.
#[derive(Debug, Clone, Serialize)]
pub struct RegionDetail {
    /// Arc lengths of the segments, finger 1 first.
    pub lengths: Vec<f64>,
    /// The shortest of them (what is maximised).
    pub shortest: f64,
    /// L1 epsilon at the box's worst corner.
    pub epsilon_worst_corner: f64,
    /// The seed grasp's edge parameters.
    pub seed: Vec<f64>,
    /// `grasp` (the scene's contacts) or `best grasp` (the best grasp of the edges).
    pub seeded_from: &'static str,
    /// A certified lower bound of L1 epsilon over every grasp of the region: the ranking's key.
    pub epsilon_lower_bound: f64,
    /// The seed grasp's L1 epsilon.
    pub seed_epsilon: f64,
    /// For each pair of primitive wrenches `[j, k]` proven on the whole box at once (every pair
    /// when `cover_boxes` is 1), the witnesses `[l, smallest unit determinant]` positive and
    /// `[l', largest]` negative there.
    pub certificate: Vec<Witness>,
    /// The boxes of the cover proving closure everywhere in the region: the cube the growth
    /// began with and each slab a face added, split where their pairs needed it.
    pub cover_boxes: usize,
    /// How far from maximal, in arc length: every end of a segment that has room to move,
    /// moved out this far, takes in a grasp that fails (`null`: some end could not be refuted).
    pub maximal_within: Option<f64>,
}

/// The result of `regions`.
#[derive(Debug, Clone, Serialize)]
pub struct RegionsRecord {
    /// Each region: one `{"edge", "s": [lo, hi]}` per finger, best first: by the certified lower
    /// bound of epsilon over the region, then by the shortest segment.
    pub regions: Vec<Vec<Segment>>,
    /// The same regions' lengths, epsilon bounds and certificates.
    pub details: Vec<RegionDetail>,
    /// How many regions were found (more than listed with `--top`).
    pub found: usize,
    /// The epsilon every grasp of every region has at least (`--min-epsilon`, 0 for closure).
    pub min_epsilon: f64,
    /// Whether the regions listed are certified the best to within `gap` (else the time limit or
    /// the queue's size ended the search; always true with `--edges`).
    pub complete: bool,
    /// See `complete` (0 with `--edges`).
    pub gap: f64,
    /// Choices of edges whose region was sought (1 with `--edges`).
    pub searched: u64,
    /// A certified upper bound of epsilon over every grasp on the choices of edges not sought,
    /// so of the lower bound of any region not found: the largest bound the search left (0 with
    /// `--edges`).
    pub unsearched_bound: f64,
}

/// Makes the record of certified regions, each with where its seed came from.
pub fn regions_record<const K: usize>(
    polygon: &polygrasp_geometry::Polygon,
    regions: &[(polygrasp_synthesis::regions::QualityRegion<K>, &'static str)],
) -> RegionsRecord {
    RegionsRecord {
        found: regions.len(),
        min_epsilon: 0.0,
        complete: true,
        gap: 0.0,
        searched: 1,
        unsearched_bound: 0.0,
        regions: regions
            .iter()
            .map(|(q, _)| q.region.segments.to_vec())
            .collect(),
        details: regions
            .iter()
            .map(|(q, from)| (&q.region, q, from))
            .map(|(r, q, from)| RegionDetail {
                epsilon_lower_bound: q.epsilon_lower_bound,
                seed_epsilon: q.seed_epsilon,
                lengths: r.lengths(polygon).to_vec(),
                shortest: polygrasp_region::certify::shortest(r, polygon),
                epsilon_worst_corner: r.epsilon_worst_corner,
                seed: r.seed.to_vec(),
                seeded_from: from,
                certificate: r.certificate.clone(),
                cover_boxes: r.cover_boxes,
                maximal_within: r.maximal_within,
            })
            .collect(),
    }
}
