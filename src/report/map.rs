//! The records of `map`: a feasibility map's rows, and an atlas's panels.

use serde::Serialize;

/// One row of a map as reported.
#[derive(Debug, Clone, Serialize)]
pub struct MapRowRecord {
    /// The first mapped finger's parameter (finger 2's by default).
    pub s2: f64,
    /// The second mapped finger's exact intervals with closure.
    pub intervals: Vec<[f64; 2]>,
    /// Pieces of finger 3's edge out of the fingers' reach (only with `--finger-radius` or
    /// `--min-spacing`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub blocked: Vec<[f64; 2]>,
}

/// The result of `map`.
#[derive(Debug, Clone, Serialize)]
pub struct MapRecord {
    /// Every finger's edge, finger 1 first (the mapped fingers' are the mapped edges).
    pub edges: Vec<usize>,
    /// Finger 1's parameter, when finger 1 is fixed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s1: Option<f64>,
    /// Every finger's model.
    pub models: Vec<&'static str>,
    /// The mapped fingers, from 1 (rows over the first, the second exact): given unless they
    /// are fingers 2 and 3 of three.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fingers: Option<[usize; 2]>,
    /// Every finger's parameter (the fixed fingers' places), given with `fingers`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub s: Option<Vec<f64>>,
    /// The fraction of the square of the two mapped fingers' parameters with closure.
    pub fraction: f64,
    /// The largest epsilon sampled.
    pub max_epsilon: f64,
    /// The rows.
    pub rows: Vec<MapRowRecord>,
}

/// Makes the record of a map.
pub fn map_record(map: &polygrasp_region::map::FeasibilityMap) -> MapRecord {
    let (a, b) = map.fingers;
    let default = map.edges.len() == 3 && (a, b) == (1, 2);
    MapRecord {
        edges: map.edges.clone(),
        s1: (a != 0 && b != 0).then(|| map.s[0]),
        models: map.models.iter().map(|m| m.name()).collect(),
        fingers: (!default).then_some([a + 1, b + 1]),
        s: (!default).then(|| map.s.clone()),
        fraction: map.fraction,
        max_epsilon: map.max_epsilon,
        rows: map
            .rows
            .iter()
            .map(|r| MapRowRecord {
                s2: r.s2,
                intervals: r.set.intervals.iter().map(|iv| [iv.lo, iv.hi]).collect(),
                blocked: r.blocked.iter().map(|iv| [iv.lo, iv.hi]).collect(),
            })
            .collect(),
    }
}

/// One atlas panel as reported.
#[derive(Debug, Clone, Serialize)]
pub struct AtlasPanelRecord {
    /// The edges of fingers 1, 2, 3.
    pub edges: [usize; 3],
    /// The fraction of the cube with closure.
    pub fraction: f64,
}

/// The result of `map --atlas`.
#[derive(Debug, Clone, Serialize)]
pub struct AtlasRecord {
    /// Cells per side of each panel.
    pub grid: usize,
    /// The models of fingers 1, 2, 3.
    pub models: [&'static str; 3],
    /// One per triple of distinct edges.
    pub panels: Vec<AtlasPanelRecord>,
}

/// Makes the record of an atlas.
pub fn atlas_record(atlas: &polygrasp_region::map::Atlas) -> AtlasRecord {
    AtlasRecord {
        grid: atlas.grid,
        models: atlas.models.map(|m| m.name()),
        panels: atlas
            .panels
            .iter()
            .map(|p| AtlasPanelRecord {
                edges: p.edges,
                fraction: p.fraction,
            })
            .collect(),
    }
}
