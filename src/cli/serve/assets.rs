//! What the server sends that is not an answer: the page (embedded: no network, no build step),
//! the shipped objects and grasps to pick from, and the API's OpenAPI description.

/// The page.
pub const INDEX: &str = include_str!("page/index.html");
/// Its script.
pub const APP: &str = include_str!("page/app.js");
/// Its style.
pub const STYLE: &str = include_str!("page/style.css");

macro_rules! shipped {
    ($($dir:literal / $name:literal),* $(,)?) => {
        /// The shipped assets: `(name, text)`, `grasps/...` scenes and `objects/...` objects.
        const SHIPPED: &[(&str, &str)] = &[
            $((concat!($dir, "/", $name), include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/", $dir, "/", $name)))),*
        ];
    };
}

shipped!(
    "grasps" / "hexagon-three.json",
    "grasps" / "hexagon-antipodal.json",
    "grasps" / "l-shape-three.json",
    "grasps" / "rectangle-antipodal.json",
    "grasps" / "square-four-frictionless.json",
    "grasps" / "star-four-fingers.json",
    "grasps" / "triangle-midpoints.json",
    "grasps" / "wedge-20-fnn.json",
    "objects" / "c-part.json",
    "objects" / "dodecagon.json",
    "objects" / "gear-32.json",
    "objects" / "hexagon.json",
    "objects" / "l-shape.json",
    "objects" / "star-10.json",
    "objects" / "unit-square.json",
    "objects" / "wedge-20.json",
);

/// The scene the page opens with when the command line names none.
pub const DEFAULT_SCENE: &str = SHIPPED[0].1;

/// The shipped assets' names, as a JSON list.
pub fn list() -> String {
    let names: Vec<&str> = SHIPPED.iter().map(|(n, _)| *n).collect();
    serde_json::to_string(&names).expect("names serialize")
}

/// A shipped asset's text, by name (`grasps/hexagon-three.json`).
pub fn get(name: &str) -> Option<&'static str> {
    // The route's one segment: `grasps/x.json` arrives as `grasps%2Fx.json` or `grasps:x.json`.
    let name = name.replace("%2F", "/").replace(':', "/");
    SHIPPED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// The OpenAPI 3 description of the API.
pub fn openapi() -> String {
    let verb = |name: &str, summary: &str, flags: &[(&str, &str)]| {
        let parameters: Vec<serde_json::Value> = flags
            .iter()
            .map(|(flag, what)| {
                serde_json::json!({"name": flag, "in": "query", "required": false,
                    "description": what, "schema": {"type": "string"}})
            })
            .collect();
        let kind = if name == "draw" {
            "image/svg+xml"
        } else {
            "application/json"
        };
        (
            format!("/api/{name}"),
            serde_json::json!({"post": {
                "summary": summary,
                "description": format!("The document `polygrasp {name} --json` prints for the scene in the body; the query's FLAG=VALUE pairs are the command line's --FLAG VALUE (a switch: FLAG= or FLAG=true)."),
                "parameters": parameters,
                "requestBody": {"required": true, "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Scene"}}}},
                "responses": {
                    "200": {"description": "the answer; header x-polygrasp-exit: the command line's exit code (0 yes, 1 a valid no, 3 stopped at a limit)", "content": {kind: {}}},
                    "400": {"description": "bad input: {\"error\": the command line's one line}", "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Error"}}}},
                    "413": {"description": "a body over 16 MiB"},
                    "422": {"description": "more work than the server does for one request"}
                }
            }}),
        )
    };
    let verbs = [
        verb(
            "check",
            "Closure, epsilon, configuration",
            &[
                ("explain", "the paper's explanation"),
                ("critical-mu", "the least friction with closure"),
                ("mu", "the default friction"),
            ],
        ),
        verb(
            "slide",
            "A finger's exact safe-slide intervals",
            &[
                ("finger", "the finger, from 1"),
                ("model", "frictionless or frictional while it slides"),
            ],
        ),
        verb(
            "forces",
            "Contact forces that apply a wrench",
            &[("wrench", "FX,FY,MZ")],
        ),
        verb("draw", "The grasp's figure (SVG), as polygrasp draw", &[]),
        verb(
            "map",
            "A feasibility map of two fingers",
            &[
                ("fingers", "A,B"),
                ("resolution", "rows (at most 4000)"),
                ("atlas", "every edge triple"),
            ],
        ),
        verb(
            "regions",
            "Certified independent regions",
            &[
                ("models", "FFF, ..."),
                ("top", "how many"),
                ("time-limit", "seconds (at most 20)"),
            ],
        ),
        verb(
            "plan",
            "A regrasp plan to a goal",
            &[("to", "E:S,E:S,..."), ("max-moves", "the most moves")],
        ),
        verb(
            "sample",
            "Feasible placements, exactly uniform",
            &[
                ("n", "how many (at most 100000)"),
                ("models", "FFF, ..."),
                ("seed", "the seed"),
            ],
        ),
        verb(
            "best",
            "The best grasp with a certified bound",
            &[
                ("models", "FFF, ..."),
                ("gap", "the certified gap"),
                ("time-limit", "seconds (at most 20)"),
            ],
        ),
    ];
    let mut paths = serde_json::Map::new();
    for (path, item) in verbs {
        paths.insert(path, item);
    }
    paths.insert("/api/scene".into(), serde_json::json!({"get": {"summary": "The scene the page opened with", "responses": {"200": {"description": "scene JSON"}}}}));
    paths.insert("/api/assets".into(), serde_json::json!({"get": {"summary": "The shipped objects and grasps", "responses": {"200": {"description": "a list of names"}}}}));
    serde_json::json!({
        "openapi": "3.0.3",
        "info": {"title": "polygrasp", "version": env!("CARGO_PKG_VERSION"),
                 "description": "Exact grasp analysis of planar polygons: the command line's verbs over HTTP."},
        "paths": paths,
        "components": {"schemas": {
            "Scene": {"type": "object", "required": ["vertices"], "properties": {
                "vertices": {"type": "array", "items": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}},
                "mu": {"type": "number"}, "center": {"type": "array", "items": {"type": "number"}},
                "contacts": {"type": "array", "items": {"type": "object", "properties": {
                    "edge": {"type": "integer"}, "s": {"type": "number"}, "model": {"type": "string"}, "mu": {"type": "number"}}}}}},
            "Error": {"type": "object", "properties": {"error": {"type": "string"}}}
        }}
    })
    .to_string()
}
