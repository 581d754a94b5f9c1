//! Figures whose labels cannot collide: every shipped figure (the committed `assets/figures`,
//! which `scripts/figures` regenerates and CI compares) and figures of a thin 10 x 0.5 bar, the
//! ten-pointed star and the 32-edge gear, read back as SVG: no two texts overlap and no text
//! covers a dot (a contact, a seed, a goal ring, the focus). Boxes are computed as the layout
//! computes them ([`Rect::of_text`] from the shipped font's advance widths).

mod util;
use polygrasp::region::svg::layout::Rect;
use util::{polygrasp, root, scene_file};

/// The texts (box, content) and dots (box) of an SVG made by polygrasp.
fn boxes(svg: &str) -> (Vec<(Rect, String)>, Vec<Rect>) {
    let word = |tag: &str, name: &str| -> Option<String> {
        let key = format!(" {name}=\"");
        let at = tag.find(&key)? + key.len();
        Some(tag[at..at + tag[at..].find('"')?].to_string())
    };
    let attr = |tag: &str, name: &str| -> Option<f64> { word(tag, name)?.parse().ok() };
    let mut texts = Vec::new();
    let mut dots = Vec::new();
    let lines: Vec<&str> = svg.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        if line.starts_with("<text") {
            let content = lines.get(i + 1).copied().unwrap_or("").to_string();
            let (Some(x), Some(y), Some(size)) =
                (attr(line, "x"), attr(line, "y"), attr(line, "font-size"))
            else {
                continue;
            };
            let bold = line.contains("font-weight=\"bold\"");
            let anchor = word(line, "text-anchor").unwrap_or_else(|| "start".into());
            let size = if bold { size * 1.08 } else { size };
            texts.push((Rect::of_text(x, y, &content, size, &anchor), content));
        } else if line.starts_with("<circle") {
            if let (Some(x), Some(y), Some(r)) =
                (attr(line, "cx"), attr(line, "cy"), attr(line, "r"))
            {
                if r >= 4.0 {
                    dots.push(Rect::of_dot(x, y, r));
                }
            }
        }
    }
    (texts, dots)
}

/// The overlaps of a figure, in words (empty when none).
fn collisions(svg: &str) -> Vec<String> {
    let (texts, dots) = boxes(svg);
    let mut found = Vec::new();
    for (i, (a, ta)) in texts.iter().enumerate() {
        for (b, tb) in &texts[i + 1..] {
            if a.overlap(b) > 0.5 {
                found.push(format!("{ta:?} overlaps {tb:?}"));
            }
        }
        for d in &dots {
            if a.overlap(d) > 0.5 {
                found.push(format!("{ta:?} covers a dot at ({:.0}, {:.0})", d.x0, d.y0));
            }
        }
    }
    found
}

#[test]
fn no_shipped_figure_has_a_label_over_another_or_over_a_dot() {
    let mut checked = 0;
    let mut all = Vec::new();
    for entry in std::fs::read_dir(root("assets/figures")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "svg") {
            let svg = std::fs::read_to_string(&path).unwrap();
            for c in collisions(&svg) {
                all.push(format!("{}: {c}", path.display()));
            }
            checked += 1;
        }
    }
    assert!(checked >= 19, "{checked}");
    assert!(all.is_empty(), "{}", all.join("\n"));
}

#[test]
fn thin_star_and_gear_figures_do_not_collide() {
    let thin = scene_file(
        "layout-thin.json",
        r#"{"name": "10 x 0.5 bar", "vertices": [[0,0],[10,0],[10,0.5],[0,0.5]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.3}, {"edge": 2, "s": 0.6}, {"edge": 1, "s": 0.5, "model": "frictionless"}]}"#,
    );
    let star = root("assets/objects/star-10.json")
        .to_string_lossy()
        .into_owned();
    let gear = root("assets/objects/gear-32.json")
        .to_string_lossy()
        .into_owned();
    let figure = |name: &str, args: &[&str]| {
        let out = scene_file(name, "");
        let mut all: Vec<&str> = args.to_vec();
        all.extend(["-o", out.as_str()]);
        let r = polygrasp(&all);
        assert!(r.code <= 1, "{args:?}: {}", r.stderr);
        std::fs::read_to_string(&out).unwrap()
    };
    let cases = [
        figure("thin.svg", &["draw", &thin]),
        figure(
            "thin-plan.svg",
            &["plan", &thin, "--to", "0:0.5,2:0.4,1:0.5"],
        ),
        figure("thin-regions.svg", &["regions", &thin, "--edges", "0,2,1"]),
        figure(
            "star.svg",
            &[
                "draw",
                &star,
                "--mu",
                "0.3",
                "--contact",
                "0:0.5",
                "--contact",
                "3:0.9",
                "--contact",
                "7:0.2",
            ],
        ),
        figure("star-best.svg", &["best", &star, "--mu", "0.3"]),
        figure(
            "gear.svg",
            &[
                "draw",
                &gear,
                "--mu",
                "0.5",
                "--contact",
                "5:0.04",
                "--contact",
                "15:0.98",
                "--contact",
                "26:0.48",
            ],
        ),
        figure("gear-best.svg", &["best", &gear, "--mu", "0.5"]),
    ];
    let mut all = Vec::new();
    for (k, svg) in cases.iter().enumerate() {
        for c in collisions(svg) {
            all.push(format!("case {k}: {c}"));
        }
    }
    assert!(all.is_empty(), "{}", all.join("\n"));
}

/// The check can fail: two labels set on one spot are found.
#[test]
fn the_check_finds_a_collision() {
    let svg = "<text font-size=\"12\" x=\"10\" y=\"20\">\nlabel\n</text>\n<text font-size=\"12\" x=\"14\" y=\"22\">\nother\n</text>\n<circle cx=\"100\" cy=\"18\" r=\"5\"/>\n<text font-size=\"12\" x=\"96\" y=\"20\">\nx\n</text>\n";
    assert_eq!(collisions(svg).len(), 2, "{:?}", collisions(svg));
}
