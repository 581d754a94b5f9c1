//! Figures as PNG and PDF: every verb that draws writes them by the extension of `-o`, the
//! same bytes on every run (separate processes, whose hash maps are seeded differently), PNGs
//! of the SVG's size times `dpi / 96` with the text set (the shipped font found), PDF pages of
//! the SVG's size in points; bad extensions and `--dpi` misuse are one-line errors, exit 2.

use crate::util::{assert_bad_input, polygrasp, root};
use polygrasp::figure::{render, Format};
use resvg::tiny_skia::Pixmap;

fn asset(rel: &str) -> String {
    root(&format!("assets/{rel}")).display().to_string()
}

/// A fresh file path in the test's own directory.
fn out(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("polygrasp-figures-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).display().to_string()
}

/// The `width` and `height` attributes of an SVG document's root.
fn svg_size(svg: &str) -> (f64, f64) {
    let attr = |name: &str| -> f64 {
        let from = svg.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        svg[from..from + svg[from..].find('"').unwrap()]
            .parse()
            .unwrap()
    };
    (attr("width"), attr("height"))
}

/// The numbers of an SVG path's `d` (`M x y L x y ... z`), in order: x, y, x, y, ...
fn path_numbers(d: &str) -> Vec<f64> {
    d.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
        .filter_map(|t| t.parse().ok())
        .collect()
}

/// A scene file the test writes: `text` as `name` in a scratch directory; its path.
fn scene_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("polygrasp-scenes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

/// Runs a drawing command with `-o FILE` (and any more flags), returning the file's bytes.
fn drawn(args: &[&str], file: &str, more: &[&str]) -> Vec<u8> {
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["-o", file]);
    all.extend(more);
    let run = polygrasp(&all);
    assert!(run.code == 0 || run.code == 1, "{all:?}: {}", run.stderr);
    assert!(
        run.stderr.contains(&format!("wrote {file}")),
        "{}",
        run.stderr
    );
    std::fs::read(file).unwrap()
}

#[test]
fn every_verb_that_draws_writes_png_and_pdf_the_same_on_every_run() {
    let hexagon = asset("grasps/hexagon-antipodal.json");
    let l_shape = asset("grasps/l-shape-three.json");
    let verbs: [(&str, Vec<&str>); 6] = [
        ("draw", vec!["draw", &hexagon]),
        ("map", vec!["map", &hexagon, "--resolution", "30"]),
        ("regions", vec!["regions", &hexagon, "--edges", "0,3,1"]),
        ("plan", vec!["plan", &hexagon, "--to", "0:0.5,4:0.5,3:0.3"]),
        (
            "sample",
            vec!["sample", &l_shape, "-n", "40", "--seed", "3"],
        ),
        ("best", vec!["best", &l_shape]),
    ];
    for (name, args) in &verbs {
        let svg = String::from_utf8(drawn(args, &out(&format!("{name}.svg")), &[])).unwrap();
        let (width, height) = svg_size(&svg);
        // PNG at 96 dpi: one pixel to the unit; twice the dpi, twice the pixels.
        for (dpi, scale) in [("96", 1.0), ("192", 2.0)] {
            let file = out(&format!("{name}-{dpi}.png"));
            let png = drawn(args, &file, &["--dpi", dpi]);
            assert_eq!(
                drawn(args, &file, &["--dpi", dpi]),
                png,
                "{name}: PNG bytes"
            );
            let image = Pixmap::decode_png(&png).unwrap();
            assert_eq!(
                (image.width(), image.height()),
                (
                    (width * scale).ceil() as u32,
                    (height * scale).ceil() as u32
                ),
                "{name}"
            );
            // Drawn on: a good share of the pixels is not the white background.
            let inked = image
                .pixels()
                .iter()
                .filter(|p| p.red() < 200 || p.green() < 200 || p.blue() < 200)
                .count();
            assert!(
                inked * 100 > image.pixels().len(),
                "{name}: {inked} inked pixels"
            );
        }
        let file = out(&format!("{name}.pdf"));
        let pdf = drawn(args, &file, &[]);
        assert_eq!(drawn(args, &file, &[]), pdf, "{name}: PDF bytes");
        assert!(
            pdf.starts_with(b"%PDF-") && pdf.ends_with(b"%%EOF"),
            "{name}"
        );
        // The page: the SVG's size at 96 units to the inch, in points.
        let text = String::from_utf8_lossy(&pdf);
        let from = text.find("/MediaBox [0 0 ").unwrap() + 15;
        let page: Vec<f64> = text[from..from + text[from..].find(']').unwrap()]
            .split(' ')
            .map(|x| x.parse().unwrap())
            .collect();
        assert!(
            (page[0] - width * 0.75).abs() < 1e-3 && (page[1] - height * 0.75).abs() < 1e-3,
            "{name}: page {page:?} for {width} x {height}"
        );
    }
}

#[test]
fn text_is_set_in_the_shipped_font() {
    // A document of text alone: without a font it would render blank.
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="40" viewBox="0 0 200 40">
        <text x="4" y="28" font-size="24" font-family="Helvetica, Arial, sans-serif">epsilon 0.35</text>
        </svg>"#;
    let image = Pixmap::decode_png(&render(svg, Format::Png, 96.0).unwrap()).unwrap();
    let inked = image.pixels().iter().filter(|p| p.alpha() > 128).count();
    // Twelve glyphs of 24 px: hundreds of pixels, but far from all 8,000.
    assert!(inked > 300 && inked < 4000, "{inked}");
    // Bold is shipped too: bolder text inks more.
    let bold = svg.replace("<text ", "<text font-weight=\"bold\" ");
    let image = Pixmap::decode_png(&render(&bold, Format::Png, 96.0).unwrap()).unwrap();
    let bolder = image.pixels().iter().filter(|p| p.alpha() > 128).count();
    assert!(bolder > inked * 11 / 10, "{bolder} against {inked}");
}

#[test]
fn figure_flags_are_checked_before_any_work() {
    let g = asset("grasps/hexagon-antipodal.json");
    assert_bad_input(
        &polygrasp(&["draw", &g, "-o", "figure.gif"]),
        "invalid value 'figure.gif' for '--output <FILE>': a figure is written as .svg, .png or .pdf, by the file's extension (see polygrasp --help)",
    );
    assert_bad_input(
        &polygrasp(&["plan", &g, "--to", "0:0.5,4:0.5,3:0.3", "-o", "plan"]),
        "invalid value 'plan' for '--output <FILE>': a figure is written as .svg, .png or .pdf, by the file's extension (see polygrasp --help)",
    );
    assert_bad_input(
        &polygrasp(&["draw", &g, "--json"]),
        "--json: draw writes a figure, not a JSON document (check --json gives the grasp's numbers)",
    );
    assert_bad_input(
        &polygrasp(&["draw", &g, "-o", &out("x.svg"), "--dpi", "300"]),
        "--dpi: applies to a PNG figure (-o FILE.png)",
    );
    assert_bad_input(
        &polygrasp(&["map", &g, "--dpi", "300"]),
        "--dpi: applies to a PNG figure (-o FILE.png)",
    );
    for (dpi, message) in [
        (
            "0",
            "--dpi: must be a number of dots per inch from 10 to 2400, got 0",
        ),
        (
            "-96",
            "--dpi: must be a number of dots per inch from 10 to 2400, got -96",
        ),
        (
            "5000",
            "--dpi: must be a number of dots per inch from 10 to 2400, got 5000",
        ),
        (
            "NaN",
            "--dpi: must be a number of dots per inch from 10 to 2400, got NaN",
        ),
    ] {
        assert_bad_input(
            &polygrasp(&["draw", &g, "-o", &out("x.png"), "--dpi", dpi]),
            message,
        );
    }
    // Too many pixels: refused with the size, and nothing written.
    let file = out("huge.png");
    assert_bad_input(
        &polygrasp(&[
            "plan",
            &g,
            "--to",
            "0:0.5,4:0.5,3:0.3",
            "-o",
            &file,
            "--dpi",
            "2400",
        ]),
        &format!("-o {file}: a PNG of 26000 x 16927 pixels at 2400 dpi is over the limit of 67108864 pixels: lower --dpi"),
    );
    assert!(!std::path::Path::new(&file).exists());
}

#[test]
fn with_json_stdout_is_the_json_alone() {
    let g = asset("grasps/hexagon-antipodal.json");
    let file = out("plan.pdf");
    let run = polygrasp(&[
        "plan",
        &g,
        "--to",
        "0:0.5,4:0.5,3:0.3",
        "--json",
        "-o",
        &file,
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = run.json();
    assert_eq!(doc["found"], true);
    assert_eq!(run.stderr.trim(), format!("polygrasp: wrote {file}"));
}

/// The panel captions of an atlas figure (`i,j,k  f%`), in drawing order.
fn captions(svg: &str) -> Vec<([usize; 3], f64)> {
    svg.lines()
        .filter_map(|line| {
            let (edges, fraction) = line.split_once("  ")?;
            let e: Vec<usize> = edges
                .split(',')
                .map(|x| x.parse().ok())
                .collect::<Option<_>>()?;
            let f: f64 = fraction.strip_suffix('%')?.parse().ok()?;
            Some(([*e.first()?, *e.get(1)?, *e.get(2)?], f))
        })
        .collect()
}

#[test]
fn an_atlas_figure_shows_the_panels_asked_for() {
    let hexagon = asset("objects/hexagon.json");
    let base = [
        "map",
        &hexagon,
        "--atlas",
        "--mu",
        "0.4",
        "--resolution",
        "16",
    ];
    let json = polygrasp(&[&base[..], &["--json"]].concat());
    assert_eq!(json.code, 0, "{}", json.stderr);
    let doc: serde_json::Value = json.json();
    let mut all: Vec<([usize; 3], f64)> = doc["panels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let e: Vec<usize> = p["edges"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_u64().unwrap() as usize)
                .collect();
            ([e[0], e[1], e[2]], p["fraction"].as_f64().unwrap())
        })
        .collect();
    assert_eq!(all.len(), 50);
    // By default the panels with closure, in the atlas's order; the caption says so.
    let file = out("atlas-closure.svg");
    let svg = String::from_utf8(drawn(&base, &file, &[])).unwrap();
    let some: Vec<[usize; 3]> = all.iter().filter(|c| c.1 > 0.0).map(|c| c.0).collect();
    assert_eq!(captions(&svg).iter().map(|c| c.0).collect::<Vec<_>>(), some);
    assert_eq!(some.len(), 20);
    assert!(svg.contains("20 of 50 edge triples shown: those with closure"));
    // Every panel with --min-fraction 0, in the atlas's order.
    let file = out("atlas-all.svg");
    let every =
        captions(&String::from_utf8(drawn(&base, &file, &["--min-fraction", "0"])).unwrap());
    assert_eq!(
        every.iter().map(|c| c.0).collect::<Vec<_>>(),
        all.iter().map(|c| c.0).collect::<Vec<_>>()
    );
    // The three of largest fraction, best first (ties in the atlas's order).
    let file = out("atlas-top.svg");
    let svg = String::from_utf8(drawn(&base, &file, &["--top", "3"])).unwrap();
    all.sort_by(|a, b| b.1.total_cmp(&a.1));
    let top = captions(&svg);
    assert_eq!(
        top.iter().map(|c| c.0).collect::<Vec<_>>(),
        all[..3].iter().map(|c| c.0).collect::<Vec<_>>()
    );
    assert!(
        svg.contains("3 of 50 edge triples shown: those with closure, the 3 of largest fraction")
    );
    // At least 95%: exactly the triples the JSON gives at least 0.95.
    let file = out("atlas-min.svg");
    let svg = String::from_utf8(drawn(&base, &file, &["--min-fraction", "0.95"])).unwrap();
    let mut kept: Vec<[usize; 3]> = captions(&svg).iter().map(|c| c.0).collect();
    let mut want: Vec<[usize; 3]> = all.iter().filter(|c| c.1 >= 0.95).map(|c| c.0).collect();
    kept.sort();
    want.sort();
    assert!(!want.is_empty() && want.len() < 50, "{want:?}");
    assert_eq!(kept, want);
    assert!(svg.contains("fraction at least 95.00%"));
    // The text and JSON list every triple whatever the figure shows.
    let run = polygrasp(&[&base[..], &["--top", "3", "--json"]].concat());
    assert_eq!(run.stdout, json.stdout);
    for (flags, needle) in [
        (
            &["--min-fraction", "1.5"][..],
            "--min-fraction: must be a fraction from 0 to 1, got 1.5",
        ),
        (&["--top", "0"][..], "--top: must be at least 1, got 0"),
    ] {
        assert_bad_input(&polygrasp(&[&base[..], flags].concat()), needle);
    }
    assert_bad_input(
        &polygrasp(&["map", &asset("grasps/hexagon-three.json"), "--top", "3"]),
        "--min-fraction and --top choose an atlas's panels: give --atlas",
    );
}

#[test]
fn a_storyboard_labels_every_edge_its_captions_cite() {
    let file = out("star.svg");
    let star = asset("grasps/star-four-fingers.json");
    let args = [
        "plan",
        &star,
        "--to",
        "2:0.27,3:0.48,5:0.35,9:0.53",
        "--max-moves",
        "12",
    ];
    let svg = String::from_utf8(drawn(&args, &file, &[])).unwrap();
    let texts: Vec<&str> = svg.lines().collect();
    // Captions "off e1 at s 0.480" / "on e3 at s 0.480" (one edge each: lifts and places).
    let cited: Vec<usize> = texts
        .iter()
        .filter_map(|t| {
            let rest = t.strip_prefix("off e").or_else(|| t.strip_prefix("on e"))?;
            rest.split(' ').next()?.parse().ok()
        })
        .collect();
    assert_eq!(cited.len(), 10, "{cited:?}");
    for edge in 0..10 {
        let labels = texts.iter().filter(|t| **t == format!("e{edge}")).count();
        let wanted = 1 + cited.iter().filter(|&&e| e == edge).count();
        assert_eq!(labels, wanted, "e{edge}");
    }
    // The legend's swatch is the ring the panels draw, and the subtitle says what was kept.
    assert!(svg.contains("closure at every instant") && !svg.contains("(or the wrench)"));
}

/// Each storyboard panel gives the epsilon of the grasp after its move, as `check` computes it
/// (the start and the goal, checked through `--contacts-only`), and draws a cone at every
/// frictional finger on the object.
#[test]
fn a_storyboard_gives_each_steps_epsilon_and_cones() {
    let file = out("hexagon-plan.svg");
    let hexagon = asset("grasps/hexagon-antipodal.json");
    let goal = "0:0.5,4:0.5,3:0.3";
    let svg = String::from_utf8(drawn(&["plan", &hexagon, "--to", goal], &file, &[])).unwrap();
    let epsilons: Vec<&str> = svg
        .lines()
        .filter_map(|l| l.strip_prefix("epsilon "))
        .collect();
    let held: Vec<&str> = svg
        .lines()
        .filter_map(|l| l.strip_prefix("the other fingers: epsilon "))
        .collect();
    // 4 moves: start, lift, place, lift, place.
    assert_eq!(
        (epsilons.len(), held.len()),
        (3, 2),
        "{epsilons:?} {held:?}"
    );
    let check = |extra: &[&str]| {
        let mut args = vec!["check", hexagon.as_str(), "--json"];
        args.extend(extra);
        let r = polygrasp(&args);
        let v: serde_json::Value = r.json();
        format!("{:.4}", v["epsilon"].as_f64().unwrap())
    };
    assert_eq!(epsilons[0], check(&[]));
    let at_goal = [
        "--contacts-only",
        "--contact",
        "0:0.5",
        "--contact",
        "4:0.5",
        "--contact",
        "3:0.3",
    ];
    assert_eq!(*epsilons.last().unwrap(), check(&at_goal));
    // Three frictional fingers: a cone (a filled wedge path) per finger on the object in each
    // panel: 3 at the start and after each place, 2 after each lift.
    let wedges = svg.matches("fill-opacity=\"0.18\"").count();
    assert_eq!(wedges, 3 + 2 + 3 + 2 + 3, "{wedges}");
}

/// A focus far outside the object (the star's best grasp of FFF at mu 0.3: its modified focus
/// lies about 9 units out) is not drawn somewhere off the page: the lines toward it stop at the
/// frame, are labelled, and the legend gives its coordinates, those `check` reports.
#[test]
fn a_focus_off_the_figure_is_named_with_its_place() {
    let star = asset("objects/star-10.json");
    let grasp = [
        "--mu",
        "0.3",
        "--contact",
        "3:0.0078125",
        "--contact",
        "6:0.0078125",
        "--contact",
        "13:0.0078125",
    ];
    let mut args = vec!["check", star.as_str(), "--json"];
    args.extend(grasp);
    let v: serde_json::Value = polygrasp(&args).json();
    let focus = [
        v["focus"][0].as_f64().unwrap(),
        v["focus"][1].as_f64().unwrap(),
    ];
    // Far: more than twice the star's width (2) from its middle.
    assert!(focus[0].hypot(focus[1]) > 4.0, "{focus:?}");
    let file = out("star-far-focus.svg");
    let mut draw = vec!["draw", star.as_str()];
    draw.extend(grasp);
    let svg = String::from_utf8(drawn(&draw, &file, &[])).unwrap();
    let legend = format!(
        "modified focus (§4) off the figure, at ({:.3}, {:.3}): the dashed lines lead to it",
        focus[0], focus[1]
    );
    assert!(svg.lines().any(|l| l == legend), "{legend}");
    assert!(svg.lines().any(|l| l == "to the modified focus"));
    // Every circle (the contacts, the center) and every line end is on the page.
    let (width, height) = svg_size(&svg);
    for tag in svg
        .lines()
        .filter(|l| l.starts_with("<circle") || l.starts_with("<line"))
    {
        for key in [" cx=\"", " cy=\"", " x1=\"", " x2=\"", " y1=\"", " y2=\""] {
            if let Some(at) = tag.find(key) {
                let rest = &tag[at + key.len()..];
                let value: f64 = rest[..rest.find('"').unwrap()].parse().unwrap();
                let limit = if key.contains('x') { width } else { height };
                assert!((0.0..=limit).contains(&value), "{tag}");
            }
        }
    }
}

#[test]
fn a_regions_figure_says_which_region_it_draws() {
    let hexagon = asset("objects/hexagon.json");
    let base = ["regions", &hexagon, "--mu", "0.4", "--models", "FFF"];
    let one = String::from_utf8(drawn(&base, &out("regions-one.svg"), &["--top", "1"])).unwrap();
    let five = String::from_utf8(drawn(&base, &out("regions-five.svg"), &["--top", "5"])).unwrap();
    assert!(!one.contains("listed"));
    assert!(
        five.contains("region 1 (the best) of the 5 listed"),
        "{five}"
    );
}

/// The band and arrow of a slide on a bar 20 long and 1 thick stay on the sliding finger's side:
/// no point of them past the bar's middle, toward the other long edge (in the figure's pixels,
/// y down: finger 1 slides on the bottom edge).
#[test]
fn a_slide_on_a_thin_bar_is_drawn_on_its_own_side() {
    let scene = scene_file(
        "bar.json",
        r#"{"vertices": [[0, 0], [20, 0], [20, 1], [0, 1]], "mu": 0.5,
            "contacts": [{"edge": 0, "s": 0.3}, {"edge": 0, "s": 0.7}, {"edge": 2, "s": 0.5}]}"#,
    );
    let scene = scene.as_str();
    let svg = String::from_utf8(drawn(
        &["plan", scene, "--to", "0:0.2,0:0.7,2:0.5"],
        &out("thin-plan.svg"),
        &[],
    ))
    .unwrap();
    // The object's outline: its path's y values are the bar's two long edges, in pixels.
    let ys = |element: &str, names: &[&str]| -> Vec<f64> {
        names
            .iter()
            .filter_map(|n| {
                let from = element.find(&format!(" {n}=\""))? + n.len() + 3;
                element[from..].split('"').next()?.parse().ok()
            })
            .collect()
    };
    // The slide's band: finger 1's colour, 4 pixels or more wide; its arrow: the same colour, thin.
    let lines: Vec<&str> = svg
        .split("<line")
        .skip(1)
        .map(|l| l.split('>').next().unwrap())
        .filter(|l| l.contains("stroke=\"#d55e00\""))
        .collect();
    assert!(lines.len() >= 2, "{svg}");
    let polygon = svg
        .split("<path")
        .nth(1)
        .unwrap()
        .split('>')
        .next()
        .unwrap();
    let d = polygon
        .split(" d=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    let numbers = path_numbers(d);
    let y: Vec<f64> = numbers.iter().skip(1).step_by(2).copied().collect();
    let (top, bottom) = (
        y.iter().copied().fold(f64::INFINITY, f64::min),
        y.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let thick = bottom - top;
    assert!(thick > 3.0, "{d}");
    for l in lines {
        for v in ys(l, &["y1", "y2"]) {
            assert!(
                v > top + 0.5 * thick,
                "{l}: at {v}, past the middle of the bar from {top} to {bottom}"
            );
        }
    }
}

/// Two fingers 0.04 apart at the bottom vertex of a kite (fingers 1 and 4, on edges 0 and 3 at
/// s 0.02 and 0.98) get shorter cones in a plan's panels than the fingers with room (2 and 3),
/// so that theirs do not reach across each other.
#[test]
fn crowded_fingers_get_shorter_cones_in_a_plan() {
    let scene = scene_file(
        "kite.json",
        r#"{"vertices": [[0, 0], [-1, 2], [0, 5], [1, 2]], "mu": 0.4,
            "contacts": [{"edge": 0, "s": 0.02}, {"edge": 1, "s": 0.5}, {"edge": 2, "s": 0.5},
                         {"edge": 3, "s": 0.98}]}"#,
    );
    let svg = String::from_utf8(drawn(
        &["plan", &scene, "--to", "0:0.5,1:0.3,2:0.7,3:0.5"],
        &out("kite-plan.svg"),
        &[],
    ))
    .unwrap();
    // The start panel's cone of each finger: the first wedge in its colour, apex first.
    let cone = |colour: &str| -> f64 {
        let path = svg
            .split("<path d=\"")
            .skip(1)
            .find(|p| p.contains(&format!("fill=\"{colour}\" fill-opacity")))
            .unwrap();
        let d = path.split('"').next().unwrap();
        let xy = path_numbers(d);
        (xy[2] - xy[0]).hypot(xy[3] - xy[1])
    };
    let [one, two, three, four] = ["#d55e00", "#0072b2", "#009e73", "#e69f00"].map(cone);
    assert!((two - three).abs() < 1e-3, "{two} {three}");
    assert!(
        one < 0.7 * two && four < 0.7 * two,
        "{one} {four} against {two}"
    );
}
