//! Messages of the error catalogue that no other test drove, each produced and checked whole
//! (the line the user sees, exit code included).

use crate::util::{assert_bad_input, polygrasp, ring_vertices, root, scene_file};

/// A triangle 1e-13 high: simple, edges long enough, but no area.
#[test]
fn a_polygon_without_area() {
    let f = scene_file(
        "thin.json",
        r#"{"vertices": [[0,0],[1,0],[0.5,1e-13]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.5}]}"#,
    );
    let r = polygrasp(&["check", &f]);
    assert_eq!(r.code, 2);
    assert_eq!(
        r.stderr,
        format!("polygrasp: {f}: vertices: the polygon has zero area\n")
    );
}

/// Five contacts and the L-inf epsilon (it enumerates one force per contact: at most four).
#[test]
fn the_linf_epsilon_contact_limit() {
    let f = scene_file(
        "five.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5, "contacts": [
            {"edge": 0, "s": 0.2}, {"edge": 0, "s": 0.8}, {"edge": 1, "s": 0.5},
            {"edge": 2, "s": 0.5}, {"edge": 3, "s": 0.5}]}"#,
    );
    let r = polygrasp(&["check", &f, "--epsilon", "linf"]);
    assert_eq!(r.code, 2);
    assert_eq!(
        r.stderr,
        format!("polygrasp: {f}: --epsilon linf: the L-inf epsilon supports at most 4 contacts, the grasp has 5\n")
    );
    // Four are fine.
    let four = scene_file(
        "four.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5, "contacts": [
            {"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}, {"edge": 2, "s": 0.5}, {"edge": 3, "s": 0.5}]}"#,
    );
    assert_eq!(polygrasp(&["check", &four, "--epsilon", "linf"]).code, 0);
}

/// Two fingers on the unit square, at x = 0.25 below and x = 0.75 above, whose line makes
/// atan(0.5) with both normals, at mu 0.5: every number exact in binary, so the input is exactly
/// on the boundary of closure (a larger mu closes it), and the forces that would hold it are
/// unbounded (exit 1: a valid answer that is "no"). (With s 0.1 and mu 0.4 the floats' exact
/// values put the line inside the cones: closure.)
#[test]
fn forces_at_the_boundary_of_closure() {
    let f = scene_file(
        "edge.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.25}, {"edge": 2, "s": 0.25}]}"#,
    );
    assert!(polygrasp(&["check", &f]).stdout.starts_with(
        "grasp: boundary\n  boundary       no closure here, but an arbitrarily small rise of mu gives closure\n"
    ));
    let near = scene_file(
        "inside.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.4, "contacts": [{"edge": 0, "s": 0.1}, {"edge": 2, "s": 0.5}]}"#,
    );
    assert!(polygrasp(&["check", &near])
        .stdout
        .starts_with("grasp: closure"));
    let r = polygrasp(&["forces", &f, "--wrench", "0,1,0"]);
    assert_eq!((r.code, r.stderr.as_str()), (1, ""));
    assert_eq!(
        r.stdout,
        "no forces: the grasp is at the boundary of closure: contact forces would be unbounded\n"
    );
    let r = polygrasp(&["forces", &f, "--wrench", "0,1,0", "--json"]);
    let v: serde_json::Value = r.json();
    assert_eq!(
        (r.code, &v["status"], &v["unreachable"]),
        (1, &"boundary".into(), &serde_json::Value::Null)
    );
}

/// Three fingers on the five-pointed star at mu 0.3 turned by 72 degrees: the search expands
/// its 20,000 grasps without reaching the goal, and says so (exit 1).
#[test]
fn the_plan_search_limit() {
    let f = scene_file(
        "star-three.json",
        r#"{"vertices": [[0.0, 1.0], [-0.264503363532, 0.364057647469], [-0.951056516295, 0.309016994375], [-0.427975432333, -0.139057647469], [-0.587785252292, -0.809016994375], [-0.0, -0.45], [0.587785252292, -0.809016994375], [0.427975432333, -0.139057647469], [0.951056516295, 0.309016994375], [0.264503363532, 0.364057647469]],
            "mu": 0.3, "contacts": [{"edge": 2, "s": 0.28}, {"edge": 4, "s": 0.2}, {"edge": 9, "s": 0.72}]}"#,
    );
    let r = polygrasp(&[
        "plan",
        &f,
        "--to",
        "4:0.28,6:0.2,1:0.72",
        "--max-moves",
        "12",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert_eq!(
        r.stdout.lines().last(),
        Some("no plan: the search stopped after 20001 grasps without reaching the goal")
    );
}

/// Contacts and fingers named wrongly on the command line, and a scene's own grasp with two
/// fingers at one place.
#[test]
fn flags_and_the_start_of_a_plan() {
    let f = scene_file(
        "cat-same.json",
        r#"{"vertices": [[0,0],[4,0],[0,3]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.5}, {"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}]}"#,
    );
    assert_bad_input(
        &polygrasp(&["plan", &f, "--to", "0:0.3,1:0.5,2:0.5"]),
        "start: fingers 1 and 2 are at the same place (edge 0, s 0.5)",
    );
    assert_bad_input(
        &polygrasp(&["check", &f, "--contact", "x:0.5"]),
        "--contact x:0.5: EDGE must be a whole number >= 0, got 'x'",
    );
    assert_bad_input(
        &polygrasp(&["slide", &f, "--finger", "6"]),
        "--finger: must be from 1 to 5, got 6",
    );
    assert_bad_input(
        &polygrasp(&["slide", &f]),
        "the following required arguments were not provided: --finger <N> (see polygrasp --help)",
    );
    let negative = scene_file(
        "cat-negative.json",
        r#"{"vertices": [[0,0],[4,0],[0,3]], "mu": 0.5, "contacts": [{"edge": -1, "s": 0.5}]}"#,
    );
    assert_bad_input(
        &polygrasp(&["check", &negative]),
        "contacts[0].edge: invalid value: integer `-1`, expected usize at line 1 column 69",
    );
}

/// A regular 1000-gon at mu 0.5 whose fingers 1 and 2 must each go 100 edges round: the search
/// meets its budget of exact sweeps and says where it stopped (exit 1, the answer printed).
#[test]
fn the_plan_search_budget() {
    let f = scene_file(
        "cat-1000-gon.json",
        &format!(
            r#"{{"vertices": {}, "mu": 0.5, "contacts": [{{"edge": 0, "s": 0.5}}, {{"edge": 500, "s": 0.5}}, {{"edge": 250, "s": 0.5}}]}}"#,
            ring_vertices(1000)
        ),
    );
    let r = polygrasp(&["plan", &f, "--to", "100:0.5,600:0.5,250:0.5"]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert_eq!(
        r.stdout.lines().last(),
        Some("no plan: the search stopped at its budget (501752 exact sweeps, 70522 grasps kept, at most 500000 and 2000000) after expanding 137 grasps, without reaching the goal")
    );
}

/// Every message the book's error catalogue shows is one some test produces and compares: each
/// piece of a message between the catalogue's `...` and `FILE` placeholders is found in a string
/// literal inside a comparison of the tests' sources (`assert_bad_input(..)`, `assert_eq!(..)`,
/// `assert!(..)`, `assert_ne!(..)`, read with their strings and nesting), or in a table of
/// expected messages that a comparison in a loop reads (a `let` of literals whose name a
/// comparison uses). A comment, or a string that no comparison reads, does not count.
#[test]
fn the_readme_catalogue_is_what_the_tests_check() {
    let readme = std::fs::read_to_string(root("docs/src/limits.md")).unwrap();
    let start = readme.find("## Error catalogue").expect("the catalogue");
    let end = start
        + 1
        + readme[start + 1..]
            .find("\n## ")
            .unwrap_or(readme.len() - start - 1);
    let mut compared = String::new();
    for dir in [
        "tests/it",
        "crates/closure/tests/it",
        "crates/region/tests/it",
        "crates/synthesis/tests/it",
    ] {
        for entry in std::fs::read_dir(root(dir)).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "rs") && !path.ends_with("catalogue.rs") {
                compared.push_str(&compared_literals(&std::fs::read_to_string(path).unwrap()));
            }
        }
    }
    // This file's own tests, but not this function (its doc names the forms it reads).
    let own = std::fs::read_to_string(root("tests/it/catalogue.rs")).unwrap();
    let cut = own
        .find("/// Every message the book's error catalogue")
        .unwrap();
    compared.push_str(&compared_literals(&own[..cut]));
    let mut checked = 0;
    for row in readme[start..end].lines().filter(|l| l.starts_with("| ")) {
        let Some((_, cell)) = row.rsplit_once(" | ") else {
            continue;
        };
        // The message cell's code spans: `...` (a span may hold backticks when written ``...``).
        for message in code_spans(cell) {
            for piece in message.split("...").flat_map(|p| p.split("FILE")) {
                let piece = piece.trim_matches(|c: char| c == ' ' || c == ',' || c == ':');
                if piece.len() < 12 {
                    continue;
                }
                assert!(
                    compared.contains(piece),
                    "no test compares {piece:?} (the book: {message:?})"
                );
                checked += 1;
            }
        }
    }
    assert!(
        checked >= 95,
        "only {checked} pieces of the catalogue were found to check"
    );
}

/// The text of the string literals a test source compares, one per line (escaped quotes read
/// as quotes): those inside the parentheses of a comparison; those of a `for` loop's header
/// (`for .. in [..]`) whose body has a comparison (a table of cases); and those of a `let`
/// whose name such a header or a comparison mentions. Comments are skipped.
fn compared_literals(source: &str) -> String {
    let code = without_comments(source);
    let calls = [
        "assert_bad_input(",
        "assert_eq!(",
        "assert_ne!(",
        "assert!(",
    ];
    let compares = |text: &str| calls.iter().any(|c| text.contains(c));
    let mut spans: Vec<&str> = Vec::new();
    for call in calls {
        let mut from = 0;
        while let Some(at) = code[from..].find(call) {
            let open = from + at + call.len() - 1;
            let close = matching_paren(&code, open);
            spans.push(&code[open..close]);
            from = open + 1;
        }
    }
    // Loop headers over tables: `for PATTERN in EXPR {BODY}` with a comparison in BODY.
    let mut from = 0;
    while let Some(at) = code[from..].find("for ") {
        let begin = from + at;
        from = begin + 4;
        let Some(inside) = code[from..].find(" in ") else {
            break;
        };
        let expr = from + inside + 4;
        // The body's brace: the first `{` at depth 0 after the expression.
        let i = scan(&code, expr, |depth, b| b == b'{' && depth == 1);
        if i >= code.len() {
            break;
        }
        let body = &code[i..matching_paren(&code, i)];
        if compares(body) {
            spans.push(&code[expr..i]);
        }
    }
    let mut out = String::new();
    for span in &spans {
        for lit in literals(span) {
            out.push_str(&lit);
            out.push('\n');
        }
    }
    // Tables: `let NAME ... = ...;` whose NAME a comparison or a compared loop's header mentions.
    let mut from = 0;
    while let Some(at) = code[from..].find("let ") {
        let begin = from + at + 4;
        let name: String = code[begin..]
            .trim_start_matches("mut ")
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let end = statement_end(&code, begin);
        let used = |n: &str| {
            spans.iter().any(|s| {
                s.match_indices(n).any(|(i, _)| {
                    let before = s[..i].chars().next_back();
                    let after = s[i + n.len()..].chars().next();
                    !before.is_some_and(|c| c.is_alphanumeric() || c == '_')
                        && !after.is_some_and(|c| c.is_alphanumeric() || c == '_')
                })
            })
        };
        if name.len() > 1 && used(&name) {
            for lit in literals(&code[begin..end]) {
                out.push_str(&lit);
                out.push('\n');
            }
        }
        from = begin;
    }
    out
}

/// `source` with its `//` comments blanked (strings kept as they are).
fn without_comments(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    let b = source.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if let Some(len) = literal_len(&source[i..]) {
            out.push_str(&source[i..i + len]);
            i += len;
        } else if source[i..].starts_with("//") {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else {
            let c = source[i..].chars().next().unwrap();
            out.push(c);
            i += c.len_utf8();
        }
    }
    out
}

/// The length of the string literal (`"..."`, `r"..."`, `r#"..."#`) at the start of `text`.
fn literal_len(text: &str) -> Option<usize> {
    if let Some(rest) = text.strip_prefix('r') {
        let hashes = rest.chars().take_while(|&c| c == '#').count();
        let body = rest[hashes..].strip_prefix('"')?;
        let fence = format!("\"{}", "#".repeat(hashes));
        let close = body.find(&fence)?;
        return Some(1 + hashes + 1 + close + fence.len());
    }
    let body = text.strip_prefix('"')?;
    let mut escaped = false;
    for (i, c) in body.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '"' => return Some(i + 2),
            _ => {}
        }
    }
    None
}

/// The string literals of `code`, their escaped quotes read as quotes.
fn literals(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < code.len() {
        let starts_word = i == 0 || {
            let c = code[..i].chars().next_back().unwrap();
            !(c.is_alphanumeric() || c == '_')
        };
        // (A byte string `b".."` read as its string.)
        if starts_word && code[i..].starts_with('b') && literal_len(&code[i + 1..]).is_some() {
            i += 1;
        }
        match starts_word.then(|| literal_len(&code[i..])).flatten() {
            Some(len) => {
                let text = &code[i..i + len];
                let body = if let Some(raw) = text.strip_prefix('r') {
                    let hashes = raw.chars().take_while(|&c| c == '#').count();
                    &raw[1 + hashes..raw.len() - 1 - hashes]
                } else {
                    &text[1..text.len() - 1]
                };
                out.push(body.replace("\\\"", "\""));
                i += len;
            }
            None => i += code[i..].chars().next().unwrap().len_utf8(),
        }
    }
    out
}

/// The index of the first byte from `from` at which `end(depth, byte)` holds, strings skipped and
/// `depth` counting the brackets open since `from` (the byte's own counted first), or the end.
fn scan(code: &str, from: usize, end: impl Fn(i32, u8) -> bool) -> usize {
    let mut depth = 0i32;
    let mut i = from;
    while i < code.len() {
        if let Some(len) = literal_len(&code[i..]) {
            i += len;
            continue;
        }
        let b = code.as_bytes()[i];
        match b {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            _ => {}
        }
        if end(depth, b) {
            return i;
        }
        i += code[i..].chars().next().unwrap().len_utf8();
    }
    code.len()
}

/// The index of the parenthesis closing the one at `open`.
fn matching_paren(code: &str, open: usize) -> usize {
    scan(code, open, |depth, b| {
        depth == 0 && matches!(b, b')' | b']' | b'}')
    })
}

/// The index of the `;` ending the statement begun at `begin` (or of the bracket closing the
/// one it is in).
fn statement_end(code: &str, begin: usize) -> usize {
    scan(code, begin, |depth, b| {
        depth < 0 || (b == b';' && depth <= 0)
    })
}

/// The code spans of a Markdown table cell: `x` and ``x with `ticks` ``.
fn code_spans(cell: &str) -> Vec<&str> {
    let mut spans = Vec::new();
    let mut rest = cell;
    while let Some(open) = rest.find('`') {
        let ticks = rest[open..].chars().take_while(|&c| c == '`').count();
        let fence = &rest[open..open + ticks];
        let body = &rest[open + ticks..];
        let Some(close) = body.find(fence) else { break };
        spans.push(body[..close].trim());
        rest = &body[close + ticks..];
    }
    spans
}

/// One rule for every verb: 0 when the answer is yes, 1 when it is a valid no, and in both
/// cases the verb's JSON document (a single object) on stdout and nothing on stderr but notes.
/// The frictional triangle's midpoint grasp holds; the all-frictionless one never can.
#[test]
fn every_verb_answers_by_one_exit_rule_with_its_document() {
    let yes = root("assets/grasps/triangle-midpoints.json");
    let no = root("assets/grasps/triangle-midpoints-frictionless.json");
    let (yes, no) = (yes.to_str().unwrap(), no.to_str().unwrap());
    let runs: [(&str, &[&str], &str, &[&str]); 8] = [
        ("check", &[], "status", &[]),
        ("slide", &["--finger", "2"], "intervals", &[]),
        ("forces", &["--wrench", "0,1,0"], "found", &[]),
        ("map", &["--resolution", "8"], "rows", &[]),
        ("map", &["--atlas", "--resolution", "4"], "panels", &[]),
        ("regions", &[], "regions", &[]),
        (
            "best",
            &["--models", "FNN"],
            "upper_bound",
            &["--models", "NNN"],
        ),
        (
            "sample",
            &["--models", "FNN", "-n", "2"],
            "samples",
            &["--models", "NNN", "-n", "2"],
        ),
    ];
    for (verb, flags, key, no_flags) in runs {
        for (file, flags, code) in [
            (yes, flags, 0),
            (no, if no_flags.is_empty() { flags } else { no_flags }, 1),
        ] {
            let mut args = vec![verb, file];
            args.extend(flags);
            args.push("--json");
            let r = polygrasp(&args);
            assert_eq!(r.code, code, "{args:?}: {}", r.stderr);
            let v = r.json();
            assert!(v.get(key).is_some(), "{args:?}: no {key} in {v}");
            assert!(
                r.stderr.lines().all(|l| l.starts_with("polygrasp: note: ")
                    || l.starts_with("polygrasp: no feasible placement")),
                "{args:?}: {}",
                r.stderr
            );
        }
    }
    // plan: found, and not (the goal has no closure; with --wrench, the goal cannot apply it).
    let hexagon = root("assets/grasps/hexagon-antipodal.json");
    let hexagon = hexagon.to_str().unwrap();
    for (flags, code, reason) in [
        (vec!["--to", "0:0.5,4:0.5,3:0.3"], 0, None),
        (
            vec!["--to", "0:0.1,1:0.1,2:0.1"],
            1,
            Some("the goal grasp has no closure: no plan can end there"),
        ),
        (
            vec!["--to", "0:0.1,1:0.1,2:0.1", "--wrench", "0,1,0"],
            1,
            Some("the goal grasp cannot apply the wrench: no plan can end there"),
        ),
    ] {
        let mut args = vec!["plan", hexagon];
        args.extend(flags);
        args.push("--json");
        let r = polygrasp(&args);
        assert_eq!(r.code, code, "{args:?}: {}", r.stdout);
        let v: serde_json::Value = r.json();
        assert_eq!(v["found"], serde_json::Value::Bool(code == 0));
        assert_eq!(v["reason"].as_str(), reason, "{args:?}");
    }
}
