//! `map`: the feasibility map of two fingers of a grasp of 2 to 5 (the rows along the first one's
//! edge, the second one's exact feasible set at each, the others fixed), and the atlas of every
//! triple of edges for three fingers.

use super::{check_edges, VerbError};
use crate::region::map::{Atlas, FeasibilityMap};
use crate::scene::Scene;

/// What `map` is asked.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MapRequest {
    /// The two mapped fingers, from 1 (`--fingers`; default the last two): rows over the first,
    /// the second exact, the others fixed.
    pub fingers: Option<(usize, usize)>,
    /// The edges of the mapped fingers (`--edges`; default where the scene puts them).
    pub edges: Option<(usize, usize)>,
    /// Rows (`--resolution`; default 200).
    pub resolution: Option<usize>,
    /// Disc fingers of this radius (`--finger-radius`).
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (`--min-spacing`).
    pub min_spacing: Option<f64>,
    /// No contact closer than this to a vertex, along its edge (`--edge-margin`).
    pub edge_margin: Option<f64>,
}

/// The feasibility map of the scene's grasp (two to five fingers) over two of its fingers, the
/// others fixed; `progress` is called with the rows done.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::map::{feasibility_map, MapRequest};
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}, {"edge": 3, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let request = MapRequest { resolution: Some(20), ..MapRequest::default() };
/// let map = feasibility_map(&scene, &request, &|_| {}).unwrap();
/// assert_eq!(map.rows.len(), 20);
/// ```
pub fn feasibility_map(
    scene: &Scene,
    request: &MapRequest,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<FeasibilityMap, VerbError> {
    super::require_fingers(scene, "map")?;
    let k = scene.contacts.len();
    let (a, b) = request.fingers.unwrap_or((k - 1, k));
    for f in [a, b] {
        if !(1..=k).contains(&f) {
            return Err(VerbError::flag(format!(
                "--fingers {a},{b}: finger {f} does not exist: the scene has fingers 1 to {k}"
            )));
        }
    }
    if a == b {
        return Err(VerbError::flag(format!(
            "--fingers {a},{b}: the two mapped fingers must be different"
        )));
    }
    let edges = match request.edges {
        Some((j, e)) => {
            check_edges(scene, &format!("{j},{e}"), &[j, e])?;
            (j, e)
        }
        None => (scene.contacts[a - 1].edge, scene.contacts[b - 1].edge),
    };
    let rows = request.resolution.unwrap_or(200);
    let reach = super::reach_if(
        scene,
        request.finger_radius,
        request.min_spacing,
        request.edge_margin,
    )?;
    let options = crate::region::map::MapOptions {
        fingers: (a - 1, b - 1),
        edges: Some(edges),
        rows,
        reach: reach.as_ref(),
        progress: Some(progress),
        ..Default::default()
    };
    crate::region::map::feasibility_map(&scene.polygon, &scene.grasp, &options)
        .map_err(VerbError::flag)
}

/// The atlas: every triple of distinct features (runs of edges whose normal turns less than
/// `feature_angle` degrees, default 25 and raised while the work is too large; one edge each on the paper's polygons), fingers 1 and 2 on
/// a `grid` per side (default 64, or less as the work allows), finger 3 exact; models from the
/// scene's three contacts, else all frictional with its mu.
pub fn atlas(
    scene: &Scene,
    grid: Option<usize>,
    feature_angle: Option<f64>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Atlas, VerbError> {
    let models = super::three_models(scene, "--atlas")?;
    let center = scene.center_given.then(|| scene.grasp.center());
    let options = crate::region::map::AtlasOptions {
        center,
        grid,
        feature_angle,
        progress: Some(progress),
    };
    crate::region::map::atlas(&scene.polygon, models, &options).map_err(VerbError::flag)
}

/// The panels an atlas figure shows, from `--min-fraction` and `--top` (see
/// [`AtlasView`](crate::region::svg::AtlasView)), checked: a fraction from 0 to 1, at least one
/// panel. Without `atlas`, either given is an error (they choose an atlas's panels).
///
/// ```
/// use polygrasp::api::map::atlas_view;
/// assert_eq!(atlas_view(true, Some(0.5), Some(3)).unwrap().top, Some(3));
/// assert!(atlas_view(true, Some(1.5), None).unwrap_err().message.contains("--min-fraction"));
/// assert!(atlas_view(false, None, Some(3)).is_err());
/// assert!(atlas_view(false, None, None).is_ok());
/// ```
pub fn atlas_view(
    atlas: bool,
    min_fraction: Option<f64>,
    top: Option<usize>,
) -> Result<crate::region::svg::AtlasView, VerbError> {
    if !atlas && (min_fraction.is_some() || top.is_some()) {
        return Err(VerbError::flag(
            "--min-fraction and --top choose an atlas's panels: give --atlas",
        ));
    }
    if let Some(f) = min_fraction.filter(|f| !(0.0..=1.0).contains(f)) {
        return Err(VerbError::flag(format!(
            "--min-fraction: must be a fraction from 0 to 1, got {f}"
        )));
    }
    if top == Some(0) {
        return Err(VerbError::flag("--top: must be at least 1, got 0"));
    }
    Ok(crate::region::svg::AtlasView { min_fraction, top })
}
