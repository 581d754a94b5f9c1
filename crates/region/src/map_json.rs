//! The JSON of maps and atlases (feature `serde`): the contract's fields of `map --json` and
//! `map --atlas --json`, written by the library's own types. A map is written as a view: its
//! rows' exact intervals and blocked pieces, not the epsilon samples that shade its figure; an
//! atlas its panels' fractions, not their cells.

use crate::features::Feature;
use crate::map::{Atlas, AtlasPanel, FeasibilityMap, MapRow};
use serde::ser::{Serialize, SerializeStruct, Serializer};

impl Serialize for MapRow {
    /// `{"s2", "intervals": [[lo, hi], ...], "blocked": [...]}`, `blocked` only when not empty.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let blocked = !self.blocked.is_empty();
        let mut s = serializer.serialize_struct("MapRow", 2 + usize::from(blocked))?;
        s.serialize_field("s2", &self.s2)?;
        s.serialize_field("intervals", &self.set.intervals)?;
        if blocked {
            s.serialize_field("blocked", &self.blocked)?;
        }
        s.end()
    }
}

impl Serialize for FeasibilityMap {
    /// `edges`, `s1` (finger 1's place, when finger 1 is fixed), `models` (names), `fingers`
    /// (from 1) and `s` (every finger's place) unless the map is of fingers 2 and 3 of three,
    /// `fraction`, `max_epsilon`, `rows`.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (a, b) = self.fingers;
        let default = self.edges.len() == 3 && (a, b) == (1, 2);
        let s1 = (a != 0 && b != 0).then(|| self.s[0]);
        let models: Vec<&str> = self.models.iter().map(|m| m.name()).collect();
        let mut s = serializer.serialize_struct("FeasibilityMap", 8)?;
        s.serialize_field("edges", &self.edges)?;
        if let Some(s1) = s1 {
            s.serialize_field("s1", &s1)?;
        }
        s.serialize_field("models", &models)?;
        if !default {
            s.serialize_field("fingers", &[a + 1, b + 1])?;
            s.serialize_field("s", &self.s)?;
        }
        s.serialize_field("fraction", &self.fraction)?;
        s.serialize_field("max_epsilon", &self.max_epsilon)?;
        s.serialize_field("rows", &self.rows)?;
        s.end()
    }
}

/// A panel as the atlas writes it: by its edges when every feature is one edge, else by its
/// features.
struct Panel<'a>(&'a AtlasPanel, bool);

impl Serialize for Panel<'_> {
    /// `{"edges": [i, j, k], "fraction"}`, or `{"features": [a, b, c], "fraction"}`.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut s = serializer.serialize_struct("AtlasPanel", 2)?;
        if self.1 {
            s.serialize_field("edges", &self.0.edges)?;
        } else {
            s.serialize_field("features", &self.0.features)?;
        }
        s.serialize_field("fraction", &self.0.fraction)?;
        s.end()
    }
}

impl Serialize for Feature {
    /// `{"edges": [...], "length"}`.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut s = serializer.serialize_struct("Feature", 2)?;
        s.serialize_field("edges", &self.edges)?;
        s.serialize_field("length", &self.length)?;
        s.end()
    }
}

impl Serialize for Atlas {
    /// `{"grid", "models": [names], "panels": [...]}`, and when some feature has more than one
    /// edge `"feature_angle"`, `"coarse"` and `"features": [{"edges", "length"}, ...]` before the
    /// panels
    /// (each then `{"features": [a, b, c], "fraction"}`).
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let per_edge = self.per_edge();
        let mut s = serializer.serialize_struct("Atlas", if per_edge { 3 } else { 6 })?;
        s.serialize_field("grid", &self.grid)?;
        s.serialize_field("models", &self.models.map(|m| m.name()))?;
        if !per_edge {
            s.serialize_field("feature_angle", &self.feature_angle)?;
            s.serialize_field("coarse", &self.coarse)?;
            s.serialize_field("features", &self.features)?;
        }
        let panels: Vec<Panel> = self.panels.iter().map(|p| Panel(p, per_edge)).collect();
        s.serialize_field("panels", &panels)?;
        s.end()
    }
}

#[cfg(test)]
mod tests {
    use crate::map::{feasibility_map, MapOptions};
    use polygrasp_closure::{Contact, Grasp};
    use polygrasp_geometry::Polygon;

    /// The fields and their order as the contract has them, on a map of fingers 2 and 3 and on
    /// one of fingers 1 and 3.
    #[test]
    fn a_map_is_written_as_the_contract_says() {
        let square =
            Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let contacts = [
            Contact::frictional(0, 0.5, 0.5),
            Contact::frictional(1, 0.5, 0.5),
            Contact::frictionless(2, 0.5),
        ];
        let grasp = Grasp::new(&square, None, &contacts).unwrap();
        let map = feasibility_map(
            &square,
            &grasp,
            &MapOptions {
                rows: 2,
                ..MapOptions::default()
            },
        )
        .unwrap();
        let text = serde_json::to_string(&map).unwrap();
        assert!(text.starts_with(r#"{"edges":[0,1,2],"s1":0.5,"models":["frictional","frictional","frictionless"],"fraction":"#), "{text}");
        assert!(
            text.contains(r#""rows":[{"s2":0.25,"intervals":[["#),
            "{text}"
        );
        assert!(!text.contains("blocked") && !text.contains("fingers"));
        let other = MapOptions {
            fingers: (0, 2),
            rows: 2,
            ..MapOptions::default()
        };
        let text =
            serde_json::to_string(&feasibility_map(&square, &grasp, &other).unwrap()).unwrap();
        assert!(text.starts_with(r#"{"edges":[0,1,2],"models":["frictional","frictional","frictionless"],"fingers":[1,3],"s":[0.5,0.5,0.5],"#), "{text}");
    }
}
