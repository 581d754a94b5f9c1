//! What `sample` and `best` share: the synthesis problem their flags describe (the hand, where it
//! may go, how big its fingers are), and the words that describe it.

use super::VerbError;
use crate::scene::Scene;
use crate::synthesis::{Hand, Problem};

/// The hand, where it may go, and its size, as `sample` and `best` take them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HandRequest {
    /// The fingers' models, one letter per finger: F frictional, N frictionless (`--models`).
    pub models: String,
    /// One edge per finger (`--edges`; default anywhere).
    pub edges: Option<Vec<usize>>,
    /// Disc fingers of this radius (`--finger-radius`).
    pub finger_radius: Option<f64>,
    /// Contacts at least this far apart (`--min-spacing`).
    pub min_spacing: Option<f64>,
    /// No contact closer than this to a vertex, along its edge (`--edge-margin`).
    pub edge_margin: Option<f64>,
}

/// The synthesis problem: the scene's polygon and center (its contacts are not used), the hand
/// with the scene's mu.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::hand::{problem, HandRequest};
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let hand = HandRequest { models: "FFN".into(), ..HandRequest::default() };
/// assert_eq!(problem(&scene, &hand).unwrap().hand().fingers(), 3);
/// let bad = HandRequest { models: "FFX".into(), ..HandRequest::default() };
/// assert!(problem(&scene, &bad).unwrap_err().message.starts_with("--models FFX: "));
/// ```
pub fn problem(scene: &Scene, hand: &HandRequest) -> Result<Problem, VerbError> {
    let models = Hand::parse(&hand.models, scene.default_mu)
        .map_err(|e| VerbError::flag(format!("--models {}: {e}", hand.models)))?;
    let center = scene.center_given.then(|| scene.grasp.center());
    let mut problem = Problem::new(scene.polygon.clone(), center, models);
    if let Some(edges) = &hand.edges {
        let text = edges
            .iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
            .join(",");
        problem = problem
            .on_edges(edges)
            .map_err(|e| VerbError::flag(format!("--edges {text}: {e}")))?;
    }
    let reach = super::reach(
        scene,
        hand.finger_radius.unwrap_or(0.0),
        hand.min_spacing.unwrap_or(0.0),
        hand.edge_margin.unwrap_or(0.0),
    )?;
    Ok(problem.with_given_reach(reach))
}

/// The hand in words: `FFN (mu 0.5)`.
pub fn hand_words(problem: &Problem) -> String {
    let mu = problem.hand().models().iter().find_map(|m| m.mu());
    match mu {
        Some(mu) => format!("{} (mu {mu})", problem.hand().letters()),
        None => problem.hand().letters(),
    }
}

/// What the fingers cannot reach, edge by edge (for a figure or a message).
pub fn blocked(problem: &Problem) -> Vec<(usize, crate::region::Interval)> {
    let reach = problem.reach();
    (0..problem.polygon().num_edges())
        .flat_map(|e| {
            crate::synthesis::set::subtract(&[crate::synthesis::set::WHOLE], reach.allowed(e))
                .into_iter()
                .map(move |iv| (e, iv))
        })
        .collect()
}

/// The constraints besides closure, in words (empty, or `, disc fingers of radius 0.1, ...`).
pub fn constraints(problem: &Problem) -> String {
    let mut parts = Vec::new();
    let reach = problem.reach();
    if reach.radius() > 0.0 {
        parts.push(format!(
            "disc fingers of radius {}",
            crate::geometry::Short(reach.radius())
        ));
    }
    if reach.spacing() > 0.0 {
        parts.push(format!(
            "contacts at least {} apart",
            crate::geometry::Short(reach.spacing())
        ));
    }
    if problem.min_epsilon() > 0.0 {
        parts.push(format!("epsilon at least {}", problem.min_epsilon()));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!(", {}", parts.join(", "))
    }
}
