//! The paper's one-internal-force regions against the exact slide intervals and against the
//! geometric segments of §4.1: two derivations of AE, E'C', BD that must agree.

use crate::paper41::models;

use polygrasp_closure::{Contact, Grasp};
use polygrasp_geometry::Polygon;
use polygrasp_region::segments::{compare, Comparison};
use polygrasp_region::{slide, Interval};

fn close(a: &Interval, b: &Interval) -> bool {
    (a.lo - b.lo).abs() < 1e-9 && (a.hi - b.hi).abs() < 1e-9
}

#[test]
fn in_section_4_1_the_one_term_regions_are_the_geometric_segments() {
    for phi in [10.0f64, 20.0, 25.0, 30.0] {
        let p = crate::paper41::wedge(phi);
        for mu in [0.6, 1.0] {
            for (combo, seg, term) in [("FNN", "AE", 1), ("NFN", "E'C'", 2), ("NNF", "BD", 3)] {
                let r = crate::paper41::run(&p, combo, mu);
                let geometric = r
                    .paper
                    .as_ref()
                    .unwrap()
                    .segments
                    .iter()
                    .find(|s| s.name == seg)
                    .unwrap()
                    .range
                    .unwrap();
                let term_name = format!("finger {term} frictional");
                let t = r
                    .terms
                    .iter()
                    .find(|t| t.name.contains(&term_name))
                    .unwrap();
                assert_eq!(
                    t.intervals.len(),
                    1,
                    "{combo} {phi} {mu}: {:?}",
                    t.intervals
                );
                assert!(
                    close(&t.intervals[0], &geometric),
                    "{combo} phi {phi} mu {mu}: {:?} vs {geometric:?}",
                    t.intervals
                );
            }
        }
    }
}

/// A polygon, the three fingers' edges and parameters.
type Shape = (Vec<[f64; 2]>, [usize; 3], [f64; 3]);

/// Trapezoid (opposite normals on edges 0 and 2), rectangle (all parallel), an irregular
/// quadrilateral (general): each sliding finger, every model combination.
#[test]
fn one_frictional_finger_is_exact_and_more_is_sufficient() {
    let shapes: Vec<Shape> = vec![
        (
            vec![[0.0, 0.0], [3.0, 0.0], [2.2, 1.2], [0.6, 1.2]],
            [2, 0, 1],
            [0.7, 0.45, 0.5],
        ),
        (
            vec![[0.0, 0.0], [3.0, 0.0], [2.2, 1.2], [0.6, 1.2]],
            [0, 2, 3],
            [0.3, 0.6, 0.5],
        ),
        (
            vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            [0, 2, 2],
            [0.5, 0.2, 0.8],
        ),
        (
            vec![[0.0, 0.0], [2.5, 0.3], [2.0, 1.7], [0.2, 1.1]],
            [0, 1, 3],
            [0.4, 0.5, 0.6],
        ),
    ];
    let mut exact = 0;
    let mut sufficient = 0;
    for (v, edges, s) in &shapes {
        let p = Polygon::from_coords(v).unwrap();
        for combo in ["FNN", "NFN", "NNF", "FFN", "FNF", "NFF", "FFF"] {
            for mu in [0.4, 1.2] {
                let m = models(combo, mu);
                let c: Vec<Contact> = (0..3)
                    .map(|i| Contact {
                        edge: edges[i],
                        s: s[i],
                        model: m[i],
                    })
                    .collect();
                let g = Grasp::new(&p, None, &c).unwrap();
                for (finger, &model) in m.iter().enumerate() {
                    let r = slide(&g, finger, model).unwrap();
                    for t in &r.terms {
                        for iv in &t.intervals {
                            assert_ne!(
                                compare(iv, &r.intervals),
                                Comparison::Outside,
                                "{combo} finger {finger} {}: {iv:?} vs {:?}",
                                t.name,
                                r.intervals
                            );
                            sufficient += 1;
                        }
                        if combo.matches('F').count() == 1 && t.name.starts_with("one term") {
                            // The only internal force: its region is the closure set.
                            assert_eq!(
                                t.intervals.len(),
                                r.intervals.len(),
                                "{combo} finger {finger}: {:?} vs {:?}",
                                t.intervals,
                                r.intervals
                            );
                            for (a, b) in t.intervals.iter().zip(&r.intervals) {
                                assert!(close(a, b), "{combo} finger {finger}: {a:?} vs {b:?}");
                            }
                            exact += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(exact >= 60 && sufficient >= 100, "{exact} {sufficient}");
}
