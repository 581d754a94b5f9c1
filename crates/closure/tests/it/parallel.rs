//! The fast path's structural zeros (`polygrasp_closure::parallel`, issue #29): grasps with two
//! fingers on one edge or on parallel edges, one `mu`, decided on the fast path exactly as the
//! exact path decides them, and as the independent rational reference does on a sample.
//!
//! The families: the shipped hexagon (its opposite sides antiparallel within rounding, exactly
//! not), the same hexagon turned by an arbitrary angle, a 2 x 1 rectangle and the L-shape
//! (sides exactly parallel), three and four fingers, all frictional or mixed, `s` uniform or on
//! exact quarters (coincident fingers, exact symmetries: the boundary cases).

use crate::rational;
use crate::support::l_shape;
use polygrasp_closure::hull::{verdict, verdict_without_fast_path, Verdict};
use polygrasp_closure::part::{check_columns, fast_verdict, Answers, Cells, Columns, Part};
use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::Polygon;

/// The shipped hexagon's vertices (`assets/objects/hexagon.json`).
const HEXAGON: [[f64; 2]; 6] = [
    [1.0, 0.0],
    [0.5000000000000001, 0.8660254037844386],
    [-0.4999999999999998, 0.8660254037844387],
    [-1.0, 1.2e-16],
    [-0.5000000000000004, -0.8660254037844384],
    [0.49999999999999933, -0.866025403784439],
];

fn stream(seed: u64) -> impl FnMut() -> f64 {
    let mut x = seed;
    move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn turned(v: &[[f64; 2]], angle: f64) -> Polygon {
    let (c, s) = (angle.cos(), angle.sin());
    let w: Vec<[f64; 2]> = v
        .iter()
        .map(|p| [c * p[0] - s * p[1] + 3.0, s * p[0] + c * p[1] - 1.0])
        .collect();
    Polygon::from_coords(&w).unwrap()
}

/// One family's rows: `k` contacts, the edges drawn so that most rows put two fingers on one
/// edge or on parallel edges.
struct Rows {
    k: usize,
    edges: Vec<i64>,
    s: Vec<f64>,
    frictional: Vec<bool>,
    mu: Vec<f64>,
}

fn rows(polygon: &Polygon, k: usize, n: usize, mixed: bool, quarters: bool, seed: u64) -> Rows {
    let mut u = stream(seed);
    let edges = polygon.num_edges();
    let mut out = Rows {
        k,
        edges: vec![],
        s: vec![],
        frictional: vec![],
        mu: vec![],
    };
    for _ in 0..n {
        let mu = [0.1, 0.5, 1.0, 0.3 + u()][(u() * 4.0) as usize];
        let first = (u() * edges as f64) as usize;
        for j in 0..k {
            // The first finger anywhere; each other on its edge, the next, or anywhere.
            let e = match (u() * 3.0) as usize {
                0 if j > 0 => first,
                1 => (first + edges / 2) % edges,
                _ => (u() * edges as f64) as usize,
            };
            out.edges.push(e as i64);
            out.s.push(if quarters {
                [0.25, 0.5, 0.75][(u() * 3.0) as usize]
            } else {
                0.01 + 0.98 * u()
            });
            out.frictional.push(!mixed || u() < 0.7);
            out.mu.push(mu);
        }
    }
    out
}

fn contacts(r: &Rows, row: usize) -> Vec<Contact> {
    (row * r.k..row * r.k + r.k)
        .map(|i| {
            if r.frictional[i] {
                Contact::frictional(r.edges[i] as usize, r.s[i], r.mu[i])
            } else {
                Contact::frictionless(r.edges[i] as usize, r.s[i])
            }
        })
        .collect()
}

/// Whether some two of a row's fingers are on one edge or on edges exactly or nearly parallel.
fn parallel_row(polygon: &Polygon, c: &[Contact]) -> bool {
    let e = polygon.edges();
    c.iter().enumerate().any(|(i, x)| {
        c[i + 1..].iter().any(|y| {
            let (t, u) = (e[x.edge].tangent, e[y.edge].tangent);
            (t.x * u.y - t.y * u.x).abs() < 1e-12
        })
    })
}

#[test]
fn parallel_fingers_are_decided_on_the_fast_path_as_the_exact_path_decides() {
    let families: Vec<(&str, Polygon)> = vec![
        ("hexagon", Polygon::from_coords(&HEXAGON).unwrap()),
        ("hexagon turned", turned(&HEXAGON, 0.3719)),
        (
            "rectangle",
            Polygon::from_coords(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]).unwrap(),
        ),
        ("l-shape", l_shape()),
    ];
    let mut seed = 1;
    for (name, polygon) in &families {
        let part = Part::new(polygon, None).unwrap();
        for (k, mixed, quarters) in [
            (3, false, false),
            (3, false, true),
            (3, true, false),
            (4, false, false),
            (4, true, true),
        ] {
            seed += 1;
            let r = rows(polygon, k, 1000, mixed, quarters, seed);
            let n = r.edges.len() / k;
            let mut status = vec![9i8; n];
            let columns = Columns {
                contacts: k,
                edges: &r.edges,
                s: &r.s,
                frictional: Cells::each(&r.frictional),
                mu: Cells::each(&r.mu),
            };
            let answers = Answers {
                status: &mut status,
                epsilon: None,
                critical_mu: None,
            };
            check_columns(&part, &columns, answers).unwrap();
            let (mut parallel, mut fast, mut verdicts) = (0, 0, [0usize; 3]);
            for (row, &status) in status.iter().enumerate() {
                let c = contacts(&r, row);
                let grasp = Grasp::new(polygon, None, &c).unwrap();
                let want = verdict_without_fast_path(&grasp, 0.0);
                let at = row * k..row * k + k;
                let got = fast_verdict(
                    &part,
                    &r.edges[at.clone()],
                    &r.s[at.clone()],
                    &r.frictional[at.clone()],
                    &r.mu[at],
                );
                let case = format!("{name}, row {row}: {c:?}");
                if let Some(v) = got {
                    assert_eq!(v, want, "fast path, {case}");
                }
                assert_eq!(verdict(&grasp, 1e-12), want, "hull::verdict, {case}");
                let code = match want {
                    Verdict::Closure => 1,
                    Verdict::NoClosure => 0,
                    Verdict::Boundary => -1,
                };
                assert_eq!(status, code, "check_columns, {case}");
                if parallel_row(polygon, &c) {
                    parallel += 1;
                    fast += usize::from(got.is_some());
                }
                verdicts[(code + 1) as usize] += 1;
                // Every 25th grasp of three fingers against the rational reference as well.
                if row % 25 == 0 && k <= 3 {
                    assert_eq!(rational::verdict(&grasp), want, "rational, {case}");
                }
            }
            // Most rows put fingers on parallel edges, and the fast path decides most of them
            // (before, none).
            assert!(parallel > n / 2, "{name} k {k}: {parallel} of {n}");
            // On the hexagons with `s` uniform, every such row (three on one edge: exact zeros;
            // two on one side and one opposite: the sides' exact cross product); elsewhere those
            // whose zeros hold up a facet may be the boundary, for the exact path to try.
            let least = if name.starts_with("hexagon") && !quarters {
                100
            } else if quarters {
                15
            } else {
                75
            };
            assert!(
                fast * 100 >= parallel * least,
                "{name} k {k} mixed {mixed} quarters {quarters}: {fast} of {parallel} on the fast path"
            );
            // Both firm verdicts occur; and the boundary where the sides are exactly parallel.
            assert!(
                verdicts[2] > n / 20 && verdicts[1] > n / 20,
                "{name}: {verdicts:?}"
            );
            if !name.starts_with("hexagon") {
                assert!(verdicts[0] > 0, "{name}: {verdicts:?}");
            }
        }
    }
}

/// Every instruction set the lanes run on, forced in turn, and the row-by-row path: the same
/// status on every row, the same error on a bad row, and each decided row's verdict the exact
/// path's (`polygrasp_closure::lanes`). Two to four contacts, all frictional or mixed, `mu` per
/// cell, per row or one for all; row counts not a multiple of the lanes.
#[test]
fn every_instruction_set_gives_the_row_by_row_answers() {
    use polygrasp_closure::lanes::Isa;
    use polygrasp_closure::part::check_columns_on;
    let isas = [
        Isa::RowByRow,
        Isa::Scalar,
        Isa::Avx2,
        Isa::Avx512,
        Isa::Best,
    ];
    let polygons = [
        Polygon::from_coords(&HEXAGON).unwrap(),
        turned(&HEXAGON, 1.234),
        l_shape(),
    ];
    let mut seed = 100;
    for polygon in &polygons {
        let part = Part::new(polygon, None).unwrap();
        for k in 2..=4 {
            for (mixed, broadcast) in [(false, 0), (false, 1), (false, 2), (true, 0)] {
                seed += 1;
                let r = rows(polygon, k, 523, mixed, seed % 3 == 0, seed);
                let n = r.edges.len() / k;
                let one_mu = [0.35];
                let row_mu: Vec<f64> = (0..n).map(|i| r.mu[i * k]).collect();
                let mu = match broadcast {
                    0 => Cells::each(&r.mu),
                    1 => Cells {
                        data: &row_mu,
                        per_row: true,
                        per_contact: false,
                    },
                    _ => Cells::all(&one_mu),
                };
                let columns = Columns {
                    contacts: k,
                    edges: &r.edges,
                    s: &r.s,
                    frictional: Cells::each(&r.frictional),
                    mu,
                };
                let mut answers: Vec<Vec<i8>> = Vec::new();
                for &isa in &isas {
                    let mut status = vec![9i8; n];
                    let out = Answers {
                        status: &mut status,
                        epsilon: None,
                        critical_mu: None,
                    };
                    check_columns_on(&part, &columns, out, isa).unwrap();
                    answers.push(status);
                }
                for (i, a) in answers.iter().enumerate() {
                    assert_eq!(a, &answers[0], "{:?} k {k} mixed {mixed}", isas[i]);
                }
                // A sample of rows against the exact path.
                for row in (0..n).step_by(7) {
                    let c: Vec<Contact> = (0..k)
                        .map(|j| {
                            let i = row * k + j;
                            let m = match broadcast {
                                0 => r.mu[i],
                                1 => row_mu[row],
                                _ => one_mu[0],
                            };
                            if r.frictional[i] {
                                Contact::frictional(r.edges[i] as usize, r.s[i], m)
                            } else {
                                Contact::frictionless(r.edges[i] as usize, r.s[i])
                            }
                        })
                        .collect();
                    let want =
                        verdict_without_fast_path(&Grasp::new(polygon, None, &c).unwrap(), 0.0);
                    let code = match want {
                        Verdict::Closure => 1,
                        Verdict::NoClosure => 0,
                        Verdict::Boundary => -1,
                    };
                    assert_eq!(answers[0][row], code, "row {row}: {c:?}");
                }
            }
        }
    }
    // A bad cell inside a batch of lanes: the same error from every path, rows before it answered.
    let polygon = Polygon::from_coords(&HEXAGON).unwrap();
    let part = Part::new(&polygon, None).unwrap();
    let mut r = rows(&polygon, 3, 40, false, false, 7);
    r.s[3 * 21 + 1] = 1.5;
    let columns = Columns {
        contacts: 3,
        edges: &r.edges,
        s: &r.s,
        frictional: Cells::each(&r.frictional),
        mu: Cells::each(&r.mu),
    };
    let mut first: Option<(String, Vec<i8>)> = None;
    for &isa in &isas {
        let mut status = vec![9i8; 40];
        let out = Answers {
            status: &mut status,
            epsilon: None,
            critical_mu: None,
        };
        let e = check_columns_on(&part, &columns, out, isa)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("s[21, 1]"), "{e}");
        let head = status[..21].to_vec();
        assert!(head.iter().all(|&v| v != 9));
        match &first {
            None => first = Some((e, head)),
            Some(f) => assert_eq!(f, &(e, head), "{isa:?}"),
        }
    }
}

/// At a grasp's critical friction one determinant is within rounding of zero by construction:
/// the fast path signs it by the double-double evaluation on the input (no longer the whole
/// exact path), and the verdicts at `mu*` and at the next float above it are the exact path's:
/// none, then closure.
#[test]
fn at_the_critical_friction_the_fast_path_signs_the_vanishing_determinant() {
    use polygrasp_closure::critical::{critical_mu, CriticalMu};
    let polygon = turned(&HEXAGON, 0.77);
    let part = Part::new(&polygon, None).unwrap();
    let mut u = stream(99);
    let (mut tried, mut fast) = (0, 0);
    for _ in 0..400 {
        // Three fingers on three different sides: no parallel rays.
        let mut e = [0usize; 3];
        e[0] = (u() * 6.0) as usize;
        e[1] = (e[0] + 1 + (u() * 2.0) as usize) % 6;
        e[2] = (e[0] + 3 + (u() * 2.0) as usize) % 6;
        let s: Vec<f64> = (0..3).map(|_| 0.05 + 0.9 * u()).collect();
        let c: Vec<Contact> = (0..3)
            .map(|j| Contact::frictional(e[j], s[j], 0.5))
            .collect();
        let g = Grasp::new(&polygon, None, &c).unwrap();
        let CriticalMu::At(star) = critical_mu(&polygon, &g) else {
            continue;
        };
        let above = f64::from_bits(star.to_bits() + 1);
        for (mu, want) in [(star, Verdict::NoClosure), (above, Verdict::Closure)] {
            let at: Vec<Contact> = (0..3)
                .map(|j| Contact::frictional(e[j], s[j], mu))
                .collect();
            let grasp = Grasp::new(&polygon, None, &at).unwrap();
            assert_eq!(verdict_without_fast_path(&grasp, 0.0), want, "{at:?}");
            let edges: Vec<i64> = e.iter().map(|&x| x as i64).collect();
            let got = fast_verdict(&part, &edges, &s, &[true; 3], &[mu; 3]);
            if let Some(v) = got {
                assert_eq!(v, want, "{at:?}");
            }
            tried += 1;
            fast += usize::from(got.is_some());
        }
    }
    assert!(tried > 200, "{tried}");
    assert!(
        fast * 100 >= tried * 95,
        "{fast} of {tried} on the fast path"
    );
}
