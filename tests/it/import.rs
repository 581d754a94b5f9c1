//! `import`: parts from images, SVG, GeoJSON and WKT come back as the polygons they were made
//! from. Images are rasterised here (each pixel's grey level its covered fraction, from 8 x 8
//! samples), traced back by the command line, and compared with the true polygon by a dense
//! Hausdorff distance (boundaries sampled every 0.02 px, each sample's distance to the other
//! boundary's segments) and by area; vector files come back exactly (GeoJSON, WKT) or within f32
//! rounding and the flattening bound (SVG).

use crate::util::{assert_bad_input, polygrasp, root, Run};
use std::path::PathBuf;

/// A scratch file of this test run.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polygrasp-import-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Whether `p` is inside the ring (even-odd).
fn inside(ring: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = ring.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            c = !c;
        }
    }
    c
}

/// The rings (outer, then holes) rasterised into `w x h` pixels, y up: the part `part` (0..255)
/// on `ground`, anti-aliased.
fn raster(rings: &[Vec<[f64; 2]>], w: u32, h: u32, part: u8, ground: u8) -> image::GrayImage {
    image::GrayImage::from_fn(w, h, |i, j| {
        let mut covered = 0;
        for a in 0..8 {
            for b in 0..8 {
                let p = [
                    i as f64 + (a as f64 + 0.5) / 8.0,
                    (h - j - 1) as f64 + (b as f64 + 0.5) / 8.0,
                ];
                let count = rings.iter().filter(|r| inside(r, p)).count();
                covered += (count % 2) as i32;
            }
        }
        let f = covered as f64 / 64.0;
        image::Luma([(ground as f64 + f * (part as f64 - ground as f64)).round() as u8])
    })
}

/// The distance from `p` to the ring's boundary.
fn to_boundary(ring: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let t =
                (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Points along the ring's boundary, every `step`.
fn along(ring: &[[f64; 2]], step: f64) -> Vec<[f64; 2]> {
    let n = ring.len();
    let mut out = Vec::new();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let k = ((b[0] - a[0]).hypot(b[1] - a[1]) / step).ceil().max(1.0) as usize;
        out.extend((0..k).map(|j| {
            let t = j as f64 / k as f64;
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        }));
    }
    out
}

/// The Hausdorff distance between two rings' boundaries, densely sampled.
fn hausdorff(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    let one = |x: &[[f64; 2]], y: &[[f64; 2]]| {
        along(x, 0.02)
            .into_iter()
            .map(|p| to_boundary(y, p))
            .fold(0.0, f64::max)
    };
    one(a, b).max(one(b, a))
}

fn area(r: &[[f64; 2]]) -> f64 {
    polygrasp::import::signed_area(r) / 2.0
}

/// The vertices of an object file written by `import`.
fn vertices(run: &Run) -> Vec<[f64; 2]> {
    assert_eq!(run.code, 0, "{}", run.stderr);
    serde_json::from_value(run.json()["vertices"].clone()).unwrap()
}

fn rotated_rectangle() -> Vec<[f64; 2]> {
    let (c, s) = (0.5f64.cos(), 0.5f64.sin());
    [[-60.0, -25.0], [60.0, -25.0], [60.0, 25.0], [-60.0, 25.0]]
        .iter()
        .map(|p| [100.0 + c * p[0] - s * p[1], 90.0 + s * p[0] + c * p[1]])
        .collect()
}

fn l_shape() -> Vec<[f64; 2]> {
    vec![
        [20.0, 20.0],
        [150.0, 20.0],
        [150.0, 60.3],
        [62.7, 60.3],
        [62.7, 160.0],
        [20.0, 160.0],
    ]
}

fn disc(cx: f64, cy: f64, r: f64, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// A non-convex blob: a radius that wanders with the angle.
fn blob() -> Vec<[f64; 2]> {
    (0..360)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 360.0;
            let r = 60.0 + 18.0 * (3.0 * a).sin() + 9.0 * (5.0 * a + 1.0).cos();
            [100.0 + r * a.cos(), 100.0 + r * a.sin()]
        })
        .collect()
}

/// Traces `rings` drawn in `part` on `ground` and returns the outline with the run.
fn traced(
    name: &str,
    rings: &[Vec<[f64; 2]>],
    part: u8,
    ground: u8,
    extra: &[&str],
) -> (Vec<[f64; 2]>, Run) {
    let file = scratch(&format!("{name}.png"));
    raster(rings, 200, 200, part, ground).save(&file).unwrap();
    let mut args = vec!["import", file.to_str().unwrap()];
    args.extend_from_slice(extra);
    let run = polygrasp(&args);
    (vertices(&run), run)
}

#[test]
fn images_of_known_polygons_are_traced_back_within_half_a_pixel() {
    for (name, ring, sharp) in [
        ("rectangle", rotated_rectangle(), Some(4)),
        ("l-shape", l_shape(), Some(6)),
        ("disc", disc(100.0, 100.0, 70.0, 400), None),
        ("blob", blob(), None),
    ] {
        for (part, ground) in [(0u8, 255u8), (255, 0)] {
            let (raw, _) = traced(
                name,
                std::slice::from_ref(&ring),
                part,
                ground,
                &["--tolerance", "0"],
            );
            let (got, run) = traced(name, std::slice::from_ref(&ring), part, ground, &[]);
            let h = hausdorff(&got, &ring);
            let traced_only = hausdorff(&raw, &ring);
            let da = (area(&got) - area(&ring)).abs() / area(&ring);
            // Measured: 0.10 to 0.13 px traced on every shape (the iso-line's chamfer at a sharp
            // corner, 0.56 px on the turned rectangle, is restored: 0.02 px after), 0.42 to 0.44
            // px simplified on the smooth ones.
            assert!(
                traced_only <= 0.15,
                "{name} {part} on {ground}: traced {traced_only} px"
            );
            if let Some(corners) = sharp {
                assert_eq!(got.len(), corners, "{name}: {got:?}");
            }
            assert!(h <= 0.5, "{name} {part} on {ground}: Hausdorff {h} px");
            // The simplified chords lie inside a convex curve: the disc (radius 70 px) loses
            // 0.52% of its area at half a pixel, the others at most 0.32%.
            let most = if name == "disc" { 0.0055 } else { 0.005 };
            assert!(da <= most, "{name}: area off by {da}");
            assert!(area(&got) > 0.0, "{name}: not counter-clockwise");
            let simplified = &run.json()["simplified"];
            assert_eq!(simplified["tolerance"], 0.5);
            let stated = simplified["hausdorff"].as_f64().unwrap();
            assert!(stated <= 0.5, "{name}: stated Hausdorff {stated}");
            assert!(
                simplified["from"].as_u64().unwrap() as usize > got.len(),
                "{name}: not simplified"
            );
        }
    }
}

#[test]
fn holes_are_ignored_and_said_and_scale_and_mu_are_written() {
    let outer = disc(100.0, 100.0, 70.0, 300);
    let hole = disc(100.0, 100.0, 30.0, 200);
    let (got, run) = traced(
        "ring",
        &[outer.clone(), hole],
        0,
        255,
        &["--scale", "0.01", "--mu", "0.4", "--name", "washer"],
    );
    assert!(run.stderr.contains("; 1 hole ignored"), "{}", run.stderr);
    assert!(run.stderr.starts_with("polygrasp: "), "{}", run.stderr);
    let scaled: Vec<[f64; 2]> = outer.iter().map(|p| [p[0] * 0.01, p[1] * 0.01]).collect();
    assert!(hausdorff(&got, &scaled) <= 0.005);
    let doc = run.json();
    assert_eq!(
        (doc["mu"].as_f64(), doc["name"].as_str()),
        (Some(0.4), Some("washer"))
    );
}

#[test]
fn an_image_turned_a_quarter_gives_the_part_turned() {
    let ring = l_shape();
    let file = scratch("l-turned.png");
    let img = raster(std::slice::from_ref(&ring), 200, 200, 0, 255);
    image::imageops::rotate90(&img).save(&file).unwrap();
    let got = vertices(&polygrasp(&["import", file.to_str().unwrap()]));
    // A quarter turn clockwise of the image: (x, y) -> (y, 200 - x) with y up.
    let turned: Vec<[f64; 2]> = ring.iter().map(|p| [p[1], 200.0 - p[0]]).collect();
    assert!(hausdorff(&got, &turned) <= 0.5);
    assert_eq!(got.len(), 6, "{got:?}");
}

#[test]
fn svg_shapes_come_back_with_their_transforms_and_units() {
    let file = scratch("bracket.svg");
    std::fs::write(
        &file,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="80mm" viewBox="0 0 100 80">
  <g transform="translate(50 40)"><g transform="rotate(30)">
    <rect id="plate" x="-20" y="-10" width="40" height="20" fill="black"/>
  </g></g>
  <circle cx="10" cy="10" r="3" fill="red"/>
</svg>"#,
    )
    .unwrap();
    let got = vertices(&polygrasp(&["import", file.to_str().unwrap()]));
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let want: Vec<[f64; 2]> = [[-20.0, -10.0], [20.0, -10.0], [20.0, 10.0], [-20.0, 10.0]]
        .iter()
        .map(|p| {
            [
                50.0 + c * p[0] - s * p[1],
                80.0 - (40.0 + s * p[0] + c * p[1]),
            ]
        })
        .collect();
    assert_eq!(got.len(), 4, "{got:?}");
    for w in &want {
        assert!(
            got.iter().any(|g| (g[0] - w[0]).hypot(g[1] - w[1]) < 1e-4),
            "{w:?} not in {got:?}"
        );
    }
    // A circle flattened within the tolerance asked: every vertex on it, every chord within it.
    let file = scratch("disc.svg");
    std::fs::write(&file, r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><circle cx="50" cy="50" r="30"/></svg>"#).unwrap();
    let run = polygrasp(&["import", file.to_str().unwrap(), "--tolerance", "0.01"]);
    let got = vertices(&run);
    let n = got.len();
    for i in 0..n {
        let (p, q) = (got[i], got[(i + 1) % n]);
        let r = (p[0] - 50.0).hypot(p[1] - 50.0);
        let mid = ((p[0] + q[0]) / 2.0 - 50.0).hypot((p[1] + q[1]) / 2.0 - 50.0);
        // SVG's circle is four cubic arcs, 2.7e-4 of the radius outside the circle at most.
        assert!((r - 30.0).abs() < 30.0 * 2.8e-4, "vertex at radius {r}");
        assert!(mid > 30.0 - 0.01 - 1e-3, "chord {i} sags {}", 30.0 - mid);
    }
}

#[test]
fn geojson_and_wkt_come_back_exactly() {
    let hexagon: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root("assets/objects/hexagon.json")).unwrap(),
    )
    .unwrap();
    let ring: Vec<[f64; 2]> = serde_json::from_value(hexagon["vertices"].clone()).unwrap();
    let mut closed = ring.clone();
    closed.push(ring[0]);
    let file = scratch("parts.geojson");
    let gj = serde_json::json!({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "square"},
         "geometry": {"type": "Polygon", "coordinates": [[[0,0],[1,0],[1,1],[0,1],[0,0]]]}},
        {"type": "Feature", "properties": {"name": "hexagon"},
         "geometry": {"type": "Polygon", "coordinates": [closed]}}]});
    std::fs::write(&file, gj.to_string()).unwrap();
    let by_name = polygrasp(&["import", file.to_str().unwrap(), "--select", "hexagon"]);
    assert_eq!(vertices(&by_name), ring);
    assert!(
        by_name.stderr.contains("1 other polygon left out"),
        "{}",
        by_name.stderr
    );
    assert_eq!(
        vertices(&polygrasp(&[
            "import",
            file.to_str().unwrap(),
            "--select",
            "1"
        ])),
        ring
    );
    let wkt = scratch("hexagon.wkt");
    let text: Vec<String> = closed
        .iter()
        .map(|p| format!("{:?} {:?}", p[0], p[1]))
        .collect();
    std::fs::write(&wkt, format!("POLYGON(({}))", text.join(", "))).unwrap();
    assert_eq!(
        vertices(&polygrasp(&["import", wkt.to_str().unwrap()])),
        ring
    );

    // The imported object answers as the vertex list it stands for.
    let object = scratch("hexagon-imported.json");
    let run = polygrasp(&[
        "import",
        wkt.to_str().unwrap(),
        "--mu",
        "0.5",
        "--name",
        "hexagon",
        "-o",
        object.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let contacts = [
        "--contact",
        "0:0.5",
        "--contact",
        "2:0.3",
        "--contact",
        "4:0.7",
        "--json",
    ];
    let mine = polygrasp(&[&["check", object.to_str().unwrap()], &contacts[..]].concat());
    let shipped = polygrasp(
        &[
            &[
                "check",
                root("assets/objects/hexagon.json").to_str().unwrap(),
                "--mu",
                "0.5",
            ],
            &contacts[..],
        ]
        .concat(),
    );
    assert_eq!(mine.json()["status"], shipped.json()["status"]);
    assert_eq!(mine.json()["epsilon"], shipped.json()["epsilon"]);
    assert_eq!(mine.json()["contacts"], shipped.json()["contacts"]);
}

#[test]
fn what_cannot_be_imported_is_refused_in_one_line() {
    let f = |name: &str, bytes: &[u8]| {
        let p = scratch(name);
        std::fs::write(&p, bytes).unwrap();
        p.to_str().unwrap().to_string()
    };
    let uniform = scratch("uniform.png");
    image::GrayImage::from_pixel(50, 40, image::Luma([200]))
        .save(&uniform)
        .unwrap();
    let u = uniform.to_str().unwrap();
    assert_bad_input(
        &polygrasp(&["import", u]),
        &format!("{u}: the image is one colour: no part to trace"),
    );
    let huge = f("huge.pgm", b"P5\n100000 100000\n255\n");
    assert_bad_input(
        &polygrasp(&["import", &huge]),
        &format!("{huge}: the image is 100000 x 100000 pixels, more than the 64000000 import traces: scale it down"),
    );
    let txt = f("part.txt", b"0 0 1 0 1 1");
    assert_bad_input(
        &polygrasp(&["import", &txt]),
        &format!("{txt}: unknown format '.txt': import reads .png, .pgm, .ppm, .pbm, .jpg, .bmp, .svg, .geojson, .json and .wkt"),
    );
    let bare = f("part", b"0 0 1 0 1 1");
    assert_bad_input(
        &polygrasp(&["import", &bare]),
        &format!("{bare}: no extension to tell the format by: import reads .png, .pgm, .ppm, .pbm, .jpg, .bmp, .svg, .geojson, .json and .wkt"),
    );
    let stroked = f("stroked.svg", br#"<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><rect id="r" width="5" height="5" fill="none" stroke="black"/></svg>"#);
    assert_bad_input(
        &polygrasp(&["import", &stroked]),
        &format!("{stroked}: element 'r' is stroked, not filled: a part is a filled closed shape"),
    );
    let open = f("open.svg", br#"<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><path id="p" d="M 1 1 L 8 1 L 8 8"/></svg>"#);
    assert_bad_input(
        &polygrasp(&["import", &open]),
        &format!("{open}: element 'p' has an open path: a part is a filled closed shape"),
    );
    let external = f("external.svg", br#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="10" height="10">
<image xlink:href="photo.png" width="10" height="10"/></svg>"#);
    assert_bad_input(
        &polygrasp(&["import", &external]),
        &format!("{external}: <image> at line 2 refers to 'photo.png' outside the file: import never fetches; embed it or remove it"),
    );
    let bowtie = f(
        "bowtie.geojson",
        br#"{"type": "Polygon", "coordinates": [[[0,0],[1,1],[1,0],[0,1],[0,0]]]}"#,
    );
    let run = polygrasp(&["import", &bowtie]);
    assert_eq!(run.code, 2);
    assert!(
        run.stderr.starts_with(&format!(
            "polygrasp: {bowtie}: the outline is not a simple polygon: "
        )),
        "{}",
        run.stderr
    );
    let square = f("square.wkt", b"POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))");
    assert_bad_input(
        &polygrasp(&["import", &square, "--select", "2"]),
        "--select 2: the file has 1 polygons (indices from 0)",
    );
    assert_bad_input(
        &polygrasp(&["import", &square, "--tolerance", "-1"]),
        "--tolerance -1: must be a finite number >= 0",
    );
    let dxf = f("part.dxf", b"0\nSECTION\n");
    assert_bad_input(
        &polygrasp(&["import", &dxf]),
        &format!("{dxf}: DXF is not read (no maintained crate parses it for us): export the drawing as SVG"),
    );
}

#[test]
fn the_shipped_parts_are_traced_back_to_their_drawings() {
    // The images of assets/parts/ are drawn by scripts/draw_parts.py from lines and arcs, which it
    // writes beside them (NAME-drawn.json, in pixels, y up).
    for (name, scale, mu, holes) in [("spanner", "0.5", "0.4", 1), ("bracket", "0.25", "0.3", 0)] {
        let drawn: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(root(&format!("assets/parts/{name}-drawn.json"))).unwrap(),
        )
        .unwrap();
        let outline: Vec<[f64; 2]> = serde_json::from_value(drawn["outline"].clone()).unwrap();
        let png = root(&format!("assets/parts/{name}.png"));
        let run = polygrasp(&["import", png.to_str().unwrap()]);
        let got = vertices(&run);
        let h = hausdorff(&got, &outline);
        assert!(h <= 0.5, "{name}: Hausdorff {h} px");
        let da = (area(&got) - area(&outline)).abs() / area(&outline);
        assert!(da <= 0.005, "{name}: area off by {da}");
        assert_eq!(
            run.stderr.contains("; 1 hole ignored"),
            holes == 1,
            "{}",
            run.stderr
        );
        // The shipped object file is this import at the scale and mu of assets/parts/README.md.
        let run = polygrasp(&[
            "import",
            png.to_str().unwrap(),
            "--scale",
            scale,
            "--mu",
            mu,
        ]);
        let shipped = std::fs::read_to_string(root(&format!("assets/parts/{name}.json"))).unwrap();
        assert_eq!(run.stdout, shipped, "{name}");
    }
}

#[test]
fn the_projects_own_figure_comes_back_as_the_polygon_drawn() {
    // `draw` writes the object as a filled outline on a white page, in pixels, y down: imported,
    // it is the object up to the figure's scale and shift (its page is passed over).
    let figure = scratch("l-figure.svg");
    let run = polygrasp(&[
        "draw",
        root("assets/grasps/l-shape-three.json").to_str().unwrap(),
        "-o",
        figure.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let got = vertices(&polygrasp(&["import", figure.to_str().unwrap()]));
    let scene: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root("assets/grasps/l-shape-three.json")).unwrap(),
    )
    .unwrap();
    let want: Vec<[f64; 2]> = serde_json::from_value(scene["vertices"].clone()).unwrap();
    assert_eq!(got.len(), want.len(), "{got:?}");
    let width = |v: &[[f64; 2]]| {
        let xs = v.iter().map(|p| p[0]);
        xs.clone().fold(f64::NEG_INFINITY, f64::max) - xs.fold(f64::INFINITY, f64::min)
    };
    let k = width(&got) / width(&want);
    // Match the first vertex wanted with the nearest got after scaling, then every other.
    let shift = |v: &[f64; 2], a: &[f64; 2]| [v[0] - k * a[0], v[1] - k * a[1]];
    let d = shift(&got[0], &want[0]);
    let offset = (0..want.len())
        .find(|&o| {
            (0..want.len()).all(|i| {
                let (g, w) = (got[i], want[(i + o) % want.len()]);
                let s = shift(&got[0], &want[o % want.len()]);
                (g[0] - k * w[0] - s[0]).abs() < 1e-3 && (g[1] - k * w[1] - s[1]).abs() < 1e-3
            })
        })
        .unwrap_or_else(|| panic!("{got:?} is not {want:?} scaled by {k} and moved by {d:?}"));
    assert!(offset < want.len());
}
