//! Figures whose labels cannot collide: every shipped figure (the committed `assets/figures`,
//! which `scripts/figures` regenerates and CI compares) and figures of a thin 10 x 0.5 bar, the
//! ten-pointed star and the 32-edge gear, and the bar under a name too long for a title line
//! (draw, map, atlas, plan), read back as SVG: every text is on the page, no two
//! texts overlap, no text covers a dot (a contact, a seed, a goal ring, the focus), and no label crosses a stroke
//! (an edge, an arrow, a normal line, a cone's side). Boxes are computed as the layout computes
//! them ([`Rect::of_text`] from the shipped font's advance widths).

use crate::util::{polygrasp, root, scene_file};
use polygrasp::region::svg::layout::{Face, Rect, Stroke};

/// What an SVG made by polygrasp draws, read back: its texts (box, content), dots (box) and
/// stroked lines (segments of `<line>`s and of stroked `<path>` outlines).
struct Drawn {
    texts: Vec<(Rect, String)>,
    dots: Vec<Rect>,
    strokes: Vec<Stroke>,
}

/// The points of a path's `d` (`M x,y L x,y ... z`), closed back to the first.
fn outline(d: &str) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = d
        .split_whitespace()
        .filter_map(|w| {
            let (x, y) = w.trim_start_matches(['M', 'L']).split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect();
    if d.trim_end().ends_with('z') && !pts.is_empty() {
        pts.push(pts[0]);
    }
    pts
}

/// What `svg` draws (see [`Drawn`]).
fn drawn(svg: &str) -> Drawn {
    let word = |tag: &str, name: &str| -> Option<String> {
        let key = format!(" {name}=\"");
        let at = tag.find(&key)? + key.len();
        Some(tag[at..at + tag[at..].find('"')?].to_string())
    };
    let attr = |tag: &str, name: &str| -> Option<f64> { word(tag, name)?.parse().ok() };
    // `translate(a b)` and `translate(a b) rotate(-90)`, the only transforms polygrasp writes.
    let transform = |tag: &str| -> ((f64, f64), bool) {
        let Some(t) = word(tag, "transform") else {
            return ((0.0, 0.0), false);
        };
        let inner = &t[t.find('(').unwrap() + 1..t.find(')').unwrap()];
        let mut n = inner.split([' ', ',']).filter(|w| !w.is_empty());
        let mut next = || n.next().unwrap().parse::<f64>().unwrap();
        ((next(), next()), t.contains("rotate(-90)"))
    };
    let mut texts = Vec::new();
    let mut dots = Vec::new();
    let mut strokes = Vec::new();
    // The shift of the groups the line is in.
    let mut groups: Vec<(f64, f64)> = Vec::new();
    let lines: Vec<&str> = svg.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        let (dx, dy) = groups
            .iter()
            .fold((0.0, 0.0), |(x, y), g| (x + g.0, y + g.1));
        let moved = |r: Rect| Rect {
            x0: r.x0 + dx,
            y0: r.y0 + dy,
            x1: r.x1 + dx,
            y1: r.y1 + dy,
        };
        if line.starts_with("<g") {
            groups.push(transform(line).0);
        } else if line.starts_with("</g") {
            groups.pop();
        } else if line.starts_with("<text") {
            let content = lines.get(i + 1).copied().unwrap_or("").to_string();
            let (Some(x), Some(y), Some(size)) =
                (attr(line, "x"), attr(line, "y"), attr(line, "font-size"))
            else {
                continue;
            };
            let bold = line.contains("font-weight=\"bold\"");
            let anchor = word(line, "text-anchor").unwrap_or_else(|| "start".into());
            let face = if bold { Face::Bold } else { Face::Regular };
            let r = Rect::of_text_in(face, x, y, &content, size, &anchor);
            let ((tx, ty), turned) = transform(line);
            // Turned a quarter anticlockwise: (u, v) goes to (tx + v, ty - u).
            let r = if turned {
                Rect {
                    x0: tx + r.y0,
                    y0: ty - r.x1,
                    x1: tx + r.y1,
                    y1: ty - r.x0,
                }
            } else {
                Rect {
                    x0: r.x0 + tx,
                    y0: r.y0 + ty,
                    x1: r.x1 + tx,
                    y1: r.y1 + ty,
                }
            };
            texts.push((moved(r), content));
        } else if line.starts_with("<circle") {
            if let (Some(x), Some(y), Some(r)) =
                (attr(line, "cx"), attr(line, "cy"), attr(line, "r"))
            {
                // A dashed ring is a disc finger's outline, not a dot: its number may sit
                // inside it, beside the contact.
                if r >= 4.0 && !line.contains("stroke-dasharray") {
                    dots.push(moved(Rect::of_dot(x, y, r)));
                }
            }
        } else if line.starts_with("<line") {
            if let (Some(x1), Some(y1), Some(x2), Some(y2), Some(width)) = (
                attr(line, "x1"),
                attr(line, "y1"),
                attr(line, "x2"),
                attr(line, "y2"),
                attr(line, "stroke-width"),
            ) {
                strokes.push(Stroke {
                    a: (x1 + dx, y1 + dy),
                    b: (x2 + dx, y2 + dy),
                    width,
                });
            }
        } else if line.starts_with("<path") && word(line, "stroke").is_some() {
            let width = attr(line, "stroke-width").unwrap_or(1.0);
            let pts = outline(&word(line, "d").unwrap_or_default());
            for w in pts.windows(2) {
                strokes.push(Stroke {
                    a: (w[0].0 + dx, w[0].1 + dy),
                    b: (w[1].0 + dx, w[1].1 + dy),
                    width,
                });
            }
        }
    }
    Drawn {
        texts,
        dots,
        strokes,
    }
}

/// The page: from the origin to the root's `width` and `height`.
fn page(svg: &str) -> Rect {
    let attr = |name: &str| -> f64 {
        let from = svg.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        svg[from..from + svg[from..].find('"').unwrap()]
            .parse()
            .unwrap()
    };
    Rect {
        x0: 0.0,
        y0: 0.0,
        x1: attr("width"),
        y1: attr("height"),
    }
}

/// The overlaps of a figure, in words (empty when none).
fn collisions(svg: &str) -> Vec<String> {
    let Drawn {
        texts,
        dots,
        strokes,
    } = drawn(svg);
    let mut found = Vec::new();
    let page = page(svg);
    for (i, (a, ta)) in texts.iter().enumerate() {
        if a.x0 < page.x0 - 0.5 || a.x1 > page.x1 + 0.5 || a.y0 < page.y0 || a.y1 > page.y1 {
            found.push(format!("{ta:?} runs off the page"));
        }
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
        for l in &strokes {
            if l.length_in(a) > 1.0 {
                found.push(format!(
                    "{ta:?} crosses a stroke from ({:.0}, {:.0}) to ({:.0}, {:.0})",
                    l.a.0, l.a.1, l.b.0, l.b.1
                ));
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
    // A name too long for any page: every title wraps.
    let long = scene_file(
        "layout-long.json",
        r#"{"name": "a bar ten units long and half a unit wide, named at length so that every title must wrap on its page", "vertices": [[0,0],[10,0],[10,0.5],[0,0.5]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.3}, {"edge": 2, "s": 0.6}, {"edge": 1, "s": 0.5, "model": "frictionless"}]}"#,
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
        figure("long.svg", &["draw", &long]),
        figure("long-map.svg", &["map", &long]),
        figure(
            "long-atlas.svg",
            &["map", &long, "--atlas", "--resolution", "8"],
        ),
        figure(
            "long-plan.svg",
            &["plan", &long, "--to", "0:0.5,2:0.4,1:0.5"],
        ),
    ];
    let mut all = Vec::new();
    for (k, svg) in cases.iter().enumerate() {
        for c in collisions(svg) {
            all.push(format!("case {k}: {c}"));
        }
    }
    assert!(all.is_empty(), "{}", all.join("\n"));
}

/// The check can fail: two labels set on one spot, a label on a dot, a label across a line, a
/// label past the page's edge and one across a moved group's edge are each found.
#[test]
fn the_check_finds_a_collision() {
    let svg = concat!(
        "<svg height=\"100\" width=\"200\">\n",
        "<text font-size=\"12\" x=\"10\" y=\"20\">\nlabel\n</text>\n",
        "<text font-size=\"12\" x=\"14\" y=\"22\">\nother\n</text>\n",
        "<circle cx=\"100\" cy=\"18\" r=\"5\"/>\n",
        "<text font-size=\"12\" x=\"96\" y=\"20\">\nx\n</text>\n",
        "<line stroke-width=\"1\" x1=\"150\" x2=\"150\" y1=\"40\" y2=\"90\"/>\n",
        "<text font-size=\"12\" x=\"140\" y=\"60\">\nacross\n</text>\n",
        "<text font-size=\"12\" text-anchor=\"end\" x=\"20\" y=\"80\">\nleft of the page\n</text>\n",
        "<g transform=\"translate(0 30)\">\n",
        "<path d=\"M60,30 L90,30 L90,60 z\" stroke=\"#333\"/>\n",
        "</g>\n",
        "<text font-size=\"12\" x=\"70\" y=\"64\">\nmoved\n</text>\n",
        "<text font-size=\"12\" x=\"60\" y=\"40\">\nclear\n</text>\n",
        "</svg>\n"
    );
    let found = collisions(svg);
    // "moved" crosses two sides of the moved triangle; "clear" is inside it, and above it
    // as the group is not moved.
    assert_eq!(found.len(), 6, "{found:?}");
    for (needle, what) in [
        ("\"label\" overlaps \"other\"", "overlap"),
        ("\"x\" covers a dot", "dot"),
        ("\"across\" crosses a stroke", "line"),
        ("\"left of the page\" runs off the page", "page"),
        ("\"moved\" crosses a stroke from (60, 60)", "group"),
    ] {
        assert!(
            found.iter().any(|f| f.starts_with(needle)),
            "{what}: {found:?}"
        );
    }
}
