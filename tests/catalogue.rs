//! Messages of the error catalogue that no other test drove, each produced and checked whole
//! (the line the user sees, exit code included).

mod util;
use util::{polygrasp, scene_file};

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

/// Two fingers on the unit square whose line makes atan(0.4) with both normals, at mu 0.4
/// exactly: the grasp is at the boundary of closure, and the forces that would hold it are
/// unbounded (exit 1: a valid answer that is "no").
#[test]
fn forces_at_the_boundary_of_closure() {
    let f = scene_file(
        "edge.json",
        r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.4, "contacts": [{"edge": 0, "s": 0.1}, {"edge": 2, "s": 0.5}]}"#,
    );
    assert!(polygrasp(&["check", &f])
        .stdout
        .starts_with("grasp: boundary"));
    let r = polygrasp(&["forces", &f, "--wrench", "0,1,0"]);
    assert_eq!(r.code, 1);
    assert_eq!(
        r.stderr,
        "polygrasp: the grasp is at the boundary of closure: contact forces would be unbounded\n"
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
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert_eq!(
        r.stdout.lines().last(),
        Some("no plan: the search stopped after 20001 grasps without reaching the goal")
    );
}
