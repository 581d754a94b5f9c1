//! The array path (`polygrasp::arrays`, `closure::part`) against the grasp path it replaces:
//! every verdict, epsilon and critical friction equal bit for bit to `check` and `critical_mu`
//! on grasps built one by one, whatever the chunking, broadcasting and thread count; errors name
//! the first bad cell.

use polygrasp::arrays::{check_arrays, CHUNK_ROWS};
use polygrasp::closure::critical::critical_mu;
use polygrasp::closure::lanes::Isa;
use polygrasp::closure::part::{
    check_columns_on, status_code, Answers, Cells, Columns, Part, Wanted,
};
use polygrasp::closure::{check, CheckOptions, Contact, ContactModel, Grasp};
use polygrasp::geometry::Polygon;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

fn l_shape() -> Polygon {
    Polygon::from_coords(&[[0., 0.], [2., 0.], [2., 1.], [1., 1.], [1., 2.], [0., 2.]]).unwrap()
}

struct Random {
    edges: Vec<i64>,
    s: Vec<f64>,
    frictional: Vec<bool>,
    mu: Vec<f64>,
}

fn random(rows: usize, k: usize, n: usize, seed: u64) -> Random {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let cells = rows * k;
    Random {
        edges: (0..cells)
            .map(|_| (rng.next_u64() % n as u64) as i64)
            .collect(),
        s: (0..cells).map(|_| 0.001 + 0.998 * unit(&mut rng)).collect(),
        frictional: (0..cells).map(|_| rng.next_u64() % 3 != 0).collect(),
        mu: (0..cells).map(|_| 0.05 + 1.5 * unit(&mut rng)).collect(),
    }
}

/// The grasp of row `i` built the ordinary way.
fn grasp_of(polygon: &Polygon, columns: &Columns, i: usize) -> Grasp {
    let k = columns.contacts;
    let contacts: Vec<Contact> = (0..k)
        .map(|j| {
            let at = i * k + j;
            let f = columns.frictional.data[if columns.frictional.per_row { i * k } else { 0 }
                + if columns.frictional.per_contact { j } else { 0 }];
            let mu = columns.mu.data[if columns.mu.per_row { i * k } else { 0 }
                + if columns.mu.per_contact { j } else { 0 }];
            Contact {
                edge: columns.edges[at] as usize,
                s: columns.s[at],
                model: if f {
                    ContactModel::Frictional { mu }
                } else {
                    ContactModel::Frictionless
                },
            }
        })
        .collect();
    Grasp::new(polygon, None, &contacts).unwrap()
}

/// Every answer equals the one-by-one path's, for 2 to 5 contacts, over more rows than one chunk.
#[test]
fn arrays_equal_the_grasp_path_bit_for_bit() {
    let polygon = l_shape();
    let part = Part::new(&polygon, None).unwrap();
    let options = CheckOptions::default();
    for k in 2..=5 {
        let rows = CHUNK_ROWS + 1500;
        let r = random(rows, k, 6, k as u64);
        let columns = Columns {
            contacts: k,
            edges: &r.edges,
            s: &r.s,
            frictional: Cells::each(&r.frictional),
            mu: Cells::each(&r.mu),
        };
        let verdicts = check_arrays(&part, &columns, Wanted::default()).unwrap();
        let all = check_arrays(
            &part,
            &columns,
            Wanted {
                epsilon: true,
                critical_mu: k <= 3,
            },
        )
        .unwrap();
        assert_eq!(verdicts.status, all.status, "k {k}");
        // Critical friction without epsilon: the verdicts from the lanes (on every instruction
        // set, the scalar fallback and row by row), the grasps built for critical friction
        // alone; the same answers as with epsilon, which takes every row one by one.
        if k <= 3 {
            let mu_star = all.critical_mu.as_ref().unwrap();
            for isa in [
                Isa::Best,
                Isa::Scalar,
                Isa::Avx2,
                Isa::Avx512,
                Isa::RowByRow,
            ] {
                let (mut status, mut critical) = (vec![9i8; rows], vec![-1.0; rows]);
                let answers = Answers {
                    status: &mut status,
                    epsilon: None,
                    critical_mu: Some(&mut critical),
                };
                check_columns_on(&part, &columns, answers, isa).unwrap();
                assert_eq!(status, all.status, "k {k} {isa:?}");
                let bits = |v: &[f64]| -> Vec<u64> { v.iter().map(|x| x.to_bits()).collect() };
                assert_eq!(bits(&critical), bits(mu_star), "k {k} {isa:?}");
            }
        }
        let eps = all.epsilon.unwrap();
        let mut seen = [0usize; 3];
        // Every row of the first 600 and of the last chunk, and every 7th row between.
        for i in (0..rows).filter(|i| *i < 600 || *i > CHUNK_ROWS || i % 7 == 0) {
            let g = grasp_of(&polygon, &columns, i);
            let report = check(&g, &options).unwrap();
            assert_eq!(all.status[i], status_code(report.verdict), "k {k} row {i}");
            assert_eq!(eps[i].to_bits(), report.epsilon.to_bits(), "k {k} row {i}");
            if let Some(crit) = &all.critical_mu {
                let want = critical_mu(&polygon, &g).value().unwrap_or(f64::INFINITY);
                assert_eq!(crit[i].to_bits(), want.to_bits(), "k {k} row {i}");
            }
            seen[(all.status[i] + 1) as usize] += 1;
        }
        // Teeth: both verdicts occur (the comparison is not between two constant answers).
        assert!(seen[1] > 50 && seen[2] > 50, "k {k}: {seen:?}");
    }
}

/// Critical friction of one `mu` a row takes each row's verdict from its search (closure above
/// `mu*`, `no-closure` at or below it where every determinant is firm, the hull test else): the
/// verdicts are the lanes' (critical friction not asked) on random rows of two to four contacts,
/// and again with each row's `mu` set to its own `mu*` and to the float above it, where the
/// verdict must flip (none at `mu*`, closure just above: checked, and that many rows do).
#[test]
fn critical_friction_of_one_mu_a_row_gives_the_lanes_verdicts() {
    let polygon = l_shape();
    let part = Part::new(&polygon, None).unwrap();
    for k in 2..=4 {
        let rows = 3000;
        let r = random(rows, k, 6, 40 + k as u64);
        let mut mu: Vec<f64> = (0..rows).map(|i| r.mu[i * k]).collect();
        let run = |mu: &[f64], critical: bool| {
            let columns = Columns {
                contacts: k,
                edges: &r.edges,
                s: &r.s,
                frictional: Cells::each(&r.frictional),
                mu: Cells {
                    data: mu,
                    per_row: true,
                    per_contact: false,
                },
            };
            let (mut status, mut found) = (vec![9i8; rows], vec![-1.0; rows]);
            let answers = Answers {
                status: &mut status,
                epsilon: None,
                critical_mu: critical.then_some(&mut found[..]),
            };
            check_columns_on(&part, &columns, answers, Isa::Best).unwrap();
            (status, found)
        };
        let (lanes, _) = run(&mu, false);
        let (status, found) = run(&mu, true);
        assert_eq!(status, lanes, "k {k}");
        // Each row at its own `mu*` (no closure) and at the float above it (closure).
        let at: Vec<Option<f64>> = found
            .iter()
            .map(|&c| (c > 1e-6 && c < 1e6).then_some(c))
            .collect();
        for (i, c) in at.iter().enumerate() {
            if let Some(c) = c {
                mu[i] = if i % 2 == 0 {
                    *c
                } else {
                    f64::from_bits(c.to_bits() + 1)
                };
            }
        }
        let (lanes, _) = run(&mu, false);
        let (status, again) = run(&mu, true);
        assert_eq!(status, lanes, "k {k} at mu*");
        let bits = |v: &[f64]| -> Vec<u64> { v.iter().map(|x| x.to_bits()).collect() };
        assert_eq!(bits(&again), bits(&found), "k {k}");
        let mut flipped = 0;
        for (i, c) in at.iter().enumerate() {
            if c.is_some() {
                let want_closure = i % 2 == 1;
                assert_eq!(status[i] == 1, want_closure, "k {k} row {i}");
                flipped += 1;
            }
        }
        assert!(flipped > 500, "k {k}: {flipped} rows with a mu* in range");
    }
}

/// Broadcast models and coefficients read as their expansion does; one thread or two, the same.
#[test]
fn broadcasting_and_threads_change_nothing() {
    let polygon = l_shape();
    let part = Part::new(&polygon, None).unwrap();
    let rows = 3 * CHUNK_ROWS + 17;
    let k = 3;
    let r = random(rows, k, 6, 99);
    let per_contact_models = [true, false, true];
    let per_contact_mu = [0.3, 0.0, 0.8];
    let expanded_models: Vec<bool> = (0..rows).flat_map(|_| per_contact_models).collect();
    let expanded_mu: Vec<f64> = (0..rows).flat_map(|_| per_contact_mu).collect();
    let row_mu: Vec<f64> = (0..rows).map(|i| 0.1 + (i % 10) as f64 * 0.1).collect();
    let expanded_row_mu: Vec<f64> = row_mu.iter().flat_map(|&m| [m; 3]).collect();
    let base = Columns {
        contacts: k,
        edges: &r.edges,
        s: &r.s,
        frictional: Cells::each(&expanded_models),
        mu: Cells::each(&expanded_mu),
    };
    let broadcast = Columns {
        frictional: Cells {
            data: &per_contact_models,
            per_row: false,
            per_contact: true,
        },
        mu: Cells {
            data: &per_contact_mu,
            per_row: false,
            per_contact: true,
        },
        ..base
    };
    let wanted = Wanted {
        epsilon: true,
        critical_mu: false,
    };
    let want = check_arrays(&part, &base, wanted).unwrap();
    assert_eq!(check_arrays(&part, &broadcast, wanted).unwrap(), want);
    let by_row = Columns {
        frictional: Cells::all(&[true]),
        mu: Cells {
            data: &row_mu,
            per_row: true,
            per_contact: false,
        },
        ..base
    };
    let all_frictional = vec![true; rows * k];
    let by_row_expanded = Columns {
        frictional: Cells::each(&all_frictional),
        mu: Cells::each(&expanded_row_mu),
        ..base
    };
    let want_rows = check_arrays(&part, &by_row_expanded, wanted).unwrap();
    assert_eq!(check_arrays(&part, &by_row, wanted).unwrap(), want_rows);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert_eq!(
        one.install(|| check_arrays(&part, &by_row, wanted))
            .unwrap(),
        want_rows
    );
}

/// The error is the first bad cell's, in row order, however the rows are chunked, and it names
/// the column, the row and the contact.
#[test]
fn the_first_bad_cell_is_named() {
    let polygon = l_shape();
    let part = Part::new(&polygon, None).unwrap();
    let rows = 2 * CHUNK_ROWS + 5;
    let k = 3;
    let run = |r: &Random| {
        let columns = Columns {
            contacts: k,
            edges: &r.edges,
            s: &r.s,
            frictional: Cells::each(&r.frictional),
            mu: Cells::each(&r.mu),
        };
        check_arrays(&part, &columns, Wanted::default())
    };
    let mut r = random(rows, k, 6, 5);
    assert!(run(&r).is_ok());
    r.s[(CHUNK_ROWS + 9) * k + 2] = 1.0;
    r.edges[(2 * CHUNK_ROWS + 1) * k] = -1;
    let e = run(&r).unwrap_err();
    assert_eq!((e.column, e.row, e.contact), ("s", CHUNK_ROWS + 9, 2));
    assert!(
        e.to_string()
            .starts_with(&format!("s[{}, 2]: ", CHUNK_ROWS + 9)),
        "{e}"
    );
    r.s[(CHUNK_ROWS + 9) * k + 2] = 0.5;
    assert_eq!(
        run(&r).unwrap_err().to_string(),
        format!(
            "edges[{}, 0]: edge -1 is out of range: the polygon has 6 edges (0 to 5)",
            2 * CHUNK_ROWS + 1
        )
    );
    r.edges[(2 * CHUNK_ROWS + 1) * k] = 0;
    // A bad mu where the contact is frictionless is never read; where it is frictional, it is
    // named.
    let free = (0..rows * k).find(|&i| !r.frictional[i]).unwrap();
    r.mu[free] = -1.0;
    assert!(run(&r).is_ok());
    let held = (0..rows * k).rev().find(|&i| r.frictional[i]).unwrap();
    r.mu[held] = -1.0;
    let e = run(&r).unwrap_err();
    assert_eq!((e.column, e.row, e.contact), ("mu", held / k, held % k));
    assert!(e.to_string().ends_with("got -1"), "{e}");
}
