//! The scene JSON of DESIGN §5: a polygon, an optional center and default `mu`, and contacts.
//!
//! ```json
//! {"name": "wedge-20", "vertices": [[0,0],[4,0],[0,3]], "center": [1.33,1.0], "mu": 0.5,
//!  "contacts": [{"edge": 0, "s": 0.25, "model": "frictional", "mu": 0.4},
//!               {"edge": 1, "s": 0.5, "model": "frictionless"},
//!               {"edge": 2, "s": 0.6}]}
//! ```
//!
//! `center`, `mu`, `contacts`, `name`, `id` and a contact's `model`/`mu` are optional: `model`
//! defaults to frictional, a contact's `mu` to the default (`--mu`, else the scene's `mu`). Unknown
//! fields are refused, to catch typos. Edges keep the file's numbering whichever way the vertices
//! turn (edge `i` from vertex `i` to `i + 1`, `s` from vertex `i`): a clockwise polygon is computed
//! on as its mirror image and every point, normal and wrench reported back in the file's frame.
//! Every error names the field it is about (`contacts[1].s: ...`).

mod contact;
mod error;
mod overrides;
mod polygon_cache;

pub use contact::{parse_model, ContactSpec};
pub use error::{SceneError, SceneFailure};
pub use overrides::SceneOverrides;
use polygon_cache::{validated_polygon, validated_polygon_text};

use crate::closure::model::check_mu;
use crate::closure::{ClosureError, Contact, ContactModel, Grasp};
use crate::geometry::{GeometryError, Point, Polygon, COORD_MAX};
use serde::Deserialize;
use serde_json::value::RawValue;

/// The most contacts a scene may have: the hull test is `O(m^3)` and the epsilon `O(m^4)` in the
/// primitive wrenches, and a three-fingered planner needs few.
pub const MAX_CONTACTS: usize = 32;

/// The range polygrasp works in, as messages state it.
pub const RANGE: &str =
    "polygrasp works with coordinates up to 1e100 and polygons from 1e-100 to 1e100 across";

/// The raw document, as serde reads it: the vertices as numbers (`V = Vec<[f64; 2]>`), or as
/// their JSON text (`V = &RawValue`) for the polygon cache to recognise before any number is
/// read.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScene<V = Vec<[f64; 2]>> {
    name: Option<String>,
    id: Option<Box<RawValue>>,
    vertices: V,
    center: Option<[f64; 2]>,
    mu: Option<f64>,
    contacts: Option<Vec<RawContact>>,
    /// What `import` says of its simplification; read and not used.
    #[allow(dead_code)]
    simplified: Option<serde::de::IgnoredAny>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawContact {
    edge: usize,
    s: f64,
    model: Option<String>,
    mu: Option<f64>,
}

/// A validated scene: a polygon and a grasp on it.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The scene's name, if it has one.
    pub name: Option<String>,
    /// The batch line's `id`, echoed back as it was written (the JSON text of the value).
    pub id: Option<Box<RawValue>>,
    /// The polygon as computed on: counter-clockwise with the file's numbering kept, so a
    /// clockwise file's polygon is its mirror image ([`Polygon::numbered_as_given`]; reports and
    /// figures map points, vectors and wrenches back with [`Polygon::given_point`] and its kin).
    pub polygon: Polygon,
    /// The contacts with their models resolved, in order (file first, then `--contact`).
    pub contacts: Vec<Contact>,
    /// The grasp: the contacts placed, moments about the center.
    pub grasp: Grasp,
    /// Whether `center` was given (else it is the area centroid).
    pub center_given: bool,
    /// The default coefficient of friction (`--mu`, else the scene's), if any.
    pub default_mu: Option<f64>,
}

/// Where a contact came from, named only when a message needs it (a batch line names none).
#[derive(Debug, Clone, Copy)]
enum Source<'a> {
    /// `contacts[i]` of the document.
    File(usize),
    /// A `--contact` flag, as typed.
    Flag(&'a str),
}

impl Source<'_> {
    /// The contact as messages name it: `contacts[1]`, or the flag.
    fn name(&self) -> String {
        match self {
            Source::File(i) => format!("contacts[{i}]"),
            Source::Flag(flag) => (*flag).to_string(),
        }
    }

    /// One of the contact's fields: `contacts[1].mu`, or the flag (named whole).
    fn field(&self, f: &str) -> String {
        match self {
            Source::File(i) => format!("contacts[{i}].{f}"),
            Source::Flag(flag) => (*flag).to_string(),
        }
    }
}

/// A contact as read, before its model is resolved.
struct Spec<'a> {
    source: Source<'a>,
    edge: usize,
    s: f64,
    frictional: Option<bool>,
    mu: Option<f64>,
}

impl Scene {
    /// Parses and validates a scene document: one JSON object (a UTF-8 byte-order mark before
    /// it is allowed; anything after it but white space is refused), numbers read exactly
    /// (correctly rounded to the nearest `f64`).
    pub fn from_json(text: &str, overrides: &SceneOverrides) -> Result<Scene, SceneFailure> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let document = |message: String| SceneFailure {
            id: None,
            error: SceneError::new("", message),
        };
        match text.trim_start().as_bytes().first() {
            Some(b'{') => {}
            None => {
                return Err(document(
                    "empty document: expected a scene, a JSON object".into(),
                ))
            }
            Some(_) => {
                let found = match serde_json::from_str::<serde_json::Value>(text) {
                    Ok(serde_json::Value::Array(_)) => "an array",
                    Ok(serde_json::Value::String(_)) => "a string",
                    Ok(serde_json::Value::Bool(_)) => "a boolean",
                    Ok(serde_json::Value::Null) => "null",
                    Ok(_) => "a number",
                    Err(e) => return Err(document(json_message(&e))),
                };
                return Err(document(format!(
                    "a scene is a JSON object {{\"vertices\": ...}}, found {found}"
                )));
            }
        }
        // The plain parse first; the path-tracking one only to word an error (it costs on every
        // field, and batches are mostly good lines).
        // The vertices' text first: a batch of grasps on one part reads its numbers once.
        if let Ok(raw) = serde_json::from_str::<RawScene<&RawValue>>(text) {
            if let Some(polygon) = validated_polygon_text(raw.vertices.get()) {
                let id = raw.id.clone();
                return Scene::from_raw(raw, overrides, |_| polygon)
                    .map_err(|error| SceneFailure { id, error });
            }
        }
        if let Ok(raw) = serde_json::from_str::<RawScene>(text) {
            let id = raw.id.clone();
            return Scene::from_raw(raw, overrides, |v| validated_polygon(v))
                .map_err(|error| SceneFailure { id, error });
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let raw: RawScene = match serde_path_to_error::deserialize(&mut de) {
            Ok(raw) => raw,
            Err(e) => {
                let path = e.path().to_string();
                let inner = e.into_inner();
                let field = if path == "." || path == "?" {
                    String::new()
                } else {
                    path
                };
                let pair =
                    field == "center" || (field.starts_with("vertices[") && !field.contains("]["));
                let message = if pair && inner.to_string().starts_with("trailing characters") {
                    format!(
                        "expected [x, y], two numbers, {}",
                        inner.to_string().trim_start_matches("trailing characters ")
                    )
                } else {
                    json_message(&inner)
                };
                return Err(SceneFailure {
                    id: salvage_id(text),
                    error: SceneError::new(field, message),
                });
            }
        };
        // Only white space may follow the document (the plain parse refused what did).
        if let Err(e) = de.end() {
            return Err(SceneFailure {
                id: raw.id,
                error: SceneError::new(
                    "",
                    format!(
                        "trailing characters after the scene: {}",
                        e.to_string().trim_start_matches("trailing characters ")
                    ),
                ),
            });
        }
        let id = raw.id.clone();
        Scene::from_raw(raw, overrides, |v| validated_polygon(v))
            .map_err(|error| SceneFailure { id, error })
    }

    /// The scene of a raw document, its polygon from `polygon` (validated from the vertices).
    fn from_raw<V>(
        raw: RawScene<V>,
        overrides: &SceneOverrides,
        polygon: impl FnOnce(&V) -> Result<Polygon, GeometryError>,
    ) -> Result<Scene, SceneError> {
        let polygon = polygon(&raw.vertices).map_err(|e| match e {
            GeometryError::NonFiniteVertex { index } => SceneError::new(
                format!("vertices[{index}]"),
                "coordinate is not a finite number",
            ),
            GeometryError::CoordinateOutOfRange { index, value } => SceneError::new(
                format!("vertices[{index}]"),
                format!("coordinate {value:e} is beyond 1e100 in magnitude: {RANGE}"),
            ),
            other => SceneError::new("vertices", other),
        })?;
        let center = match raw.center {
            Some([x, y]) if x.abs() > COORD_MAX || y.abs() > COORD_MAX => {
                let value = if x.abs() > COORD_MAX { x } else { y };
                return Err(SceneError::new(
                    "center",
                    format!("coordinate {value:e} is beyond 1e100 in magnitude: {RANGE}"),
                ));
            }
            Some([x, y]) if x.is_finite() && y.is_finite() => {
                Some(polygon.given_point(Point::new(x, y)))
            }
            Some(_) => {
                return Err(SceneError::new(
                    "center",
                    "coordinate is not a finite number",
                ))
            }
            None => None,
        };
        if let Some(mu) = raw.mu {
            check_mu(mu).map_err(|m| SceneError::new("mu", m))?;
        }
        if let Some(mu) = overrides.mu {
            check_mu(mu).map_err(|m| SceneError::new("--mu", m))?;
        }
        let default_mu = overrides.mu.or(raw.mu);
        let file = if overrides.replace_contacts {
            Vec::new()
        } else {
            raw.contacts.unwrap_or_default()
        };
        if file.len() + overrides.contacts.len() > MAX_CONTACTS {
            return Err(SceneError::new(
                "contacts",
                format!(
                    "at most {MAX_CONTACTS} contacts are supported, found {}",
                    file.len() + overrides.contacts.len()
                ),
            ));
        }
        let mut specs = Vec::with_capacity(file.len() + overrides.contacts.len());
        for (i, c) in file.iter().enumerate() {
            let frictional = match &c.model {
                Some(m) => Some(
                    parse_model(m, false)
                        .map_err(|e| SceneError::new(Source::File(i).field("model"), e))?,
                ),
                None => None,
            };
            specs.push(Spec {
                source: Source::File(i),
                edge: c.edge,
                s: c.s,
                frictional,
                mu: c.mu,
            });
        }
        specs.extend(overrides.contacts.iter().map(|c| Spec {
            source: Source::Flag(&c.origin),
            edge: c.edge,
            s: c.s,
            frictional: c.frictional,
            mu: c.mu,
        }));
        let mut contacts = Vec::with_capacity(specs.len());
        for spec in &specs {
            let field = |f: &str| spec.source.field(f);
            let model = match (spec.frictional, spec.mu) {
                (Some(false), Some(_)) => {
                    return Err(SceneError::new(field("mu"), "a frictionless contact takes no mu"))
                }
                (Some(false), None) => ContactModel::Frictionless,
                (_, Some(mu)) => {
                    check_mu(mu).map_err(|m| SceneError::new(field("mu"), m))?;
                    ContactModel::Frictional { mu }
                }
                (_, None) => match default_mu {
                    Some(mu) => ContactModel::Frictional { mu },
                    None => {
                        return Err(SceneError::new(
                            spec.source.name(),
                            "frictional contact has no mu: give the contact's mu, the scene's mu, or --mu",
                        ))
                    }
                },
            };
            contacts.push(Contact {
                edge: spec.edge,
                s: spec.s,
                model,
            });
        }
        let grasp = Grasp::new(&polygon, center, &contacts).map_err(|e| match e {
            ClosureError::Contact { index, source } => {
                let f = match source {
                    GeometryError::EdgeOutOfRange { .. } => "edge",
                    _ => "s",
                };
                SceneError::new(specs[index].source.field(f), source)
            }
            other => SceneError::new("", other),
        })?;
        Ok(Scene {
            name: raw.name,
            id: raw.id,
            polygon,
            contacts,
            grasp,
            center_given: center.is_some(),
            default_mu,
        })
    }
}

/// serde_json's message, made one line and lowercase where it is ours to say.
fn json_message(e: &serde_json::Error) -> String {
    use serde_json::error::Category;
    let msg = e.to_string();
    if msg.starts_with("number out of range") {
        return format!(
            "number is not finite (out of the range of f64) {}",
            &msg[20..]
        );
    }
    match e.classify() {
        Category::Syntax | Category::Eof => format!("malformed JSON: {msg}"),
        Category::Io => format!("could not read: {msg}"),
        Category::Data => msg,
    }
}

/// The `id` of a document that failed validation, if it is a JSON object that has one.
fn salvage_id(text: &str) -> Option<Box<RawValue>> {
    #[derive(Deserialize)]
    struct IdOnly {
        id: Option<Box<RawValue>>,
    }
    serde_json::from_str::<IdOnly>(text).ok()?.id
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        Scene::from_json(text, &SceneOverrides::default())
            .unwrap_err()
            .error
            .to_string()
    }

    const TRI: &str = r#""vertices": [[0,0],[4,0],[0,3]]"#;

    /// The polygon cache returns the polygon of the very coordinates given: a repeat is the
    /// same polygon, a near copy (one coordinate an ulp off, or -0 for 0) is validated afresh,
    /// and an invalid polygon after a valid one of the same length is still refused.
    #[test]
    fn remembered_polygons_are_those_of_the_same_coordinates() {
        let parse = |v: &str| {
            Scene::from_json(
                &format!(r#"{{"vertices": {v}}}"#),
                &SceneOverrides::default(),
            )
        };
        let a = parse("[[0,0],[4,0],[0,3]]").unwrap().polygon;
        assert_eq!(parse("[[0,0],[4,0],[0,3]]").unwrap().polygon, a);
        let b = parse("[[0,0],[4.000000000000001,0],[0,3]]")
            .unwrap()
            .polygon;
        assert_eq!(b.vertices()[1].x, 4.000000000000001);
        let c = parse("[[-0.0,0],[4,0],[0,3]]").unwrap().polygon;
        assert!(c.vertices()[0].x.is_sign_negative());
        // Clockwise: mirrored, and known so, even after the counter-clockwise one.
        assert!(parse("[[0,0],[0,3],[4,0]]").unwrap().polygon.is_mirror());
        assert!(parse("[[0,0],[4,0],[8,0]]").is_err());
        for i in 0..40 {
            let v = format!("[[0,0],[{},0],[0,3]]", 1 + i);
            assert_eq!(parse(&v).unwrap().polygon.vertices()[1].x, (1 + i) as f64);
        }
        assert_eq!(parse("[[0,0],[4,0],[0,3]]").unwrap().polygon, a);
    }

    #[test]
    fn the_design_example_reads_as_documented() {
        let text = r#"{"name": "wedge-20", "vertices": [[0,0],[4,0],[0,3]], "center": [1.33,1.0], "mu": 0.5,
            "contacts": [{"edge": 0, "s": 0.25, "model": "frictional", "mu": 0.4},
                         {"edge": 1, "s": 0.5, "model": "frictionless"},
                         {"edge": 2, "s": 0.6}]}"#;
        let s = Scene::from_json(text, &SceneOverrides::default()).unwrap();
        assert_eq!(s.name.as_deref(), Some("wedge-20"));
        assert_eq!(s.contacts[0].model, ContactModel::Frictional { mu: 0.4 });
        assert_eq!(s.contacts[1].model, ContactModel::Frictionless);
        assert_eq!(s.contacts[2].model, ContactModel::Frictional { mu: 0.5 });
        assert_eq!(s.grasp.center(), Point::new(1.33, 1.0));
        // rho: the farthest vertex from (1.33, 1) is (4, 0).
        assert!((s.grasp.rho() - (2.67f64.powi(2) + 1.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn overrides_add_contacts_and_replace_the_default_mu() {
        let o = SceneOverrides {
            contacts: vec![ContactSpec::parse_flag("1:0.5:frictionl").unwrap()],
            mu: Some(0.3),
            replace_contacts: false,
        };
        let text = format!(r#"{{{TRI}, "mu": 0.9, "contacts": [{{"edge": 0, "s": 0.5}}]}}"#);
        let s = Scene::from_json(&text, &o).unwrap();
        assert_eq!(s.contacts[0].model, ContactModel::Frictional { mu: 0.3 });
        assert_eq!(s.contacts[1].model, ContactModel::Frictionless);
        // A flag's contact is named by the flag.
        let o = SceneOverrides {
            contacts: vec![ContactSpec::parse_flag("7:0.5").unwrap()],
            mu: None,
            replace_contacts: false,
        };
        let e = Scene::from_json(&text, &o).unwrap_err().error;
        assert_eq!(e.field, "--contact 7:0.5");
        assert!(e.message.contains("edge"), "{e}");
    }

    #[test]
    fn each_bad_field_is_named() {
        assert!(err("{").starts_with("malformed JSON: EOF while parsing"));
        assert!(err(r#"{"vertices": [[0,0],[1,0],[0,1]], "colour": 1}"#)
            .starts_with("colour: unknown field `colour`, expected one of `name`"));
        assert!(err(r#"{"name": "x"}"#).starts_with("missing field `vertices`"));
        assert_eq!(
            err(r#"{"vertices": [[0,0],[1,0]]}"#),
            "vertices: at least 3 vertices are needed, found 2"
        );
        assert_eq!(
            err(&format!(
                r#"{{{TRI}, "contacts": [{{"edge": 5, "s": 0.5, "mu": 1}}]}}"#
            )),
            "contacts[0].edge: edge 5 is out of range: the polygon has 3 edges (0 to 2)"
        );
        assert_eq!(
            err(&format!(
                r#"{{{TRI}, "contacts": [{{"edge": 0, "s": 1.5, "mu": 1}}]}}"#
            )),
            "contacts[0].s: s = 1.5 is outside (0, 1)"
        );
        assert_eq!(
            err(&format!(
                r#"{{{TRI}, "contacts": [{{"edge": 0, "s": 0.5, "mu": -1}}]}}"#
            )),
            "contacts[0].mu: must be a finite number from 1e-6 to 1e6, got -1"
        );
        assert_eq!(
            err(&format!(r#"{{{TRI}, "contacts": [{{"edge": 0, "s": 0.5}}]}}"#)),
            "contacts[0]: frictional contact has no mu: give the contact's mu, the scene's mu, or --mu"
        );
        assert_eq!(
            err(&format!(
                r#"{{{TRI}, "contacts": [{{"edge": 0, "s": 0.5, "model": "sticky"}}]}}"#
            )),
            "contacts[0].model: unknown model 'sticky' (frictional or frictionless)"
        );
        assert!(err(&format!(
            r#"{{{TRI}, "contacts": [{{"edge": -1, "s": 0.5}}]}}"#
        ))
        .starts_with("contacts[0].edge: invalid value: integer `-1`"));
        assert_eq!(
            err(r#"{"vertices": [[0,0],[1,0],[0,1e999]]}"#),
            "vertices[2][1]: number is not finite (out of the range of f64) at line 1 column 34"
        );
    }

    #[test]
    fn the_contact_flag_is_parsed_strictly() {
        let c = ContactSpec::parse_flag("2:0.25:frictional:0.4").unwrap();
        assert_eq!(
            (c.edge, c.s, c.frictional, c.mu),
            (2, 0.25, Some(true), Some(0.4))
        );
        for (flag, msg) in [
            ("2", "expected EDGE:S[:MODEL[:MU]], e.g. 0:0.5:frictionless"),
            ("x:0.5", "EDGE must be a whole number >= 0, got 'x'"),
            ("1:half", "S must be a number, got 'half'"),
            (
                "1:0.5:f",
                "model 'f' is ambiguous: frictional or frictionless",
            ),
            (
                "1:0.5:glue",
                "unknown model 'glue' (frictional or frictionless)",
            ),
        ] {
            assert_eq!(
                ContactSpec::parse_flag(flag).unwrap_err().to_string(),
                format!("--contact {flag}: {msg}")
            );
        }
    }
}
