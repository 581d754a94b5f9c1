//! The paper's §4.1 segments against the exact slide intervals, on wedges of several angles and
//! coefficients: fingers 1 and 2 on edge 0 at s = 0.25 and 0.65, finger 3 sliding on edge 2.

use crate::paper41::{run, wedge};

use polygrasp_geometry::normal_foot;
use polygrasp_region::segments::{compare, Comparison, Paper41};
use polygrasp_region::Interval;

const ANGLES: [f64; 6] = [10.0, 20.0, 25.0, 30.0, 40.0, 55.0];
const MUS: [f64; 4] = [0.3, 0.6, 1.0, 1.6];

fn segment(paper: &Paper41, name: &str) -> Option<Interval> {
    paper
        .segments
        .iter()
        .find(|s| s.name == name)
        .unwrap()
        .range
}

#[test]
fn one_frictional_finger_or_fingers_one_and_two_the_paper_is_exact() {
    for phi in ANGLES {
        let p = wedge(phi);
        let tan = phi.to_radians().tan();
        for mu in MUS {
            for (combo, name) in [("FNN", "AE"), ("NFN", "E'C'"), ("NNF", "BD"), ("FFN", "AC")] {
                let r = run(&p, combo, mu);
                let paper = r.paper.as_ref().expect("the 4.1 configuration");
                assert_eq!(paper.combination, combo);
                assert_eq!(paper.region, vec![name]);
                assert!((paper.phi.to_degrees() - phi).abs() < 1e-9);
                let seg = segment(paper, name);
                if tan < mu {
                    // (23) holds: the paper's segment is the exact closure set.
                    let seg = seg.unwrap_or_else(|| panic!("{combo} phi {phi} mu {mu}"));
                    assert_eq!(r.intervals.len(), 1, "{combo} phi {phi} mu {mu}");
                    assert_eq!(
                        compare(&seg, &r.intervals),
                        Comparison::Exact,
                        "{combo} {phi} {mu}"
                    );
                } else {
                    // (23) fails: no segment, and indeed no closure anywhere on the edge.
                    assert_eq!(seg, None);
                    assert!(
                        r.intervals.is_empty(),
                        "{combo} phi {phi} mu {mu}: {:?}",
                        r.intervals
                    );
                }
            }
        }
    }
}

#[test]
fn eqs_20_and_21_give_the_lengths_of_the_exact_intervals() {
    for phi in ANGLES {
        let p = wedge(phi);
        let tan = phi.to_radians().tan();
        let e3 = p.edge(2).unwrap();
        // A and C: the feet of contacts 1 and 2 on edge 2, independently of the construction.
        let s_a = normal_foot(e3, &p.edge(0).unwrap().point_at(0.25));
        let s_c = normal_foot(e3, &p.edge(0).unwrap().point_at(0.65));
        let ac = (s_a - s_c).abs() * e3.length;
        for mu in MUS.into_iter().filter(|&mu| tan < mu) {
            for combo in ["FNN", "NFN"] {
                let r = run(&p, combo, mu);
                let exact = r.intervals[0].width() * e3.length;
                let want = (1.0 - tan / mu) * ac;
                assert!(
                    (exact - want).abs() < 1e-12,
                    "{combo} phi {phi} mu {mu}: {exact} vs {want}"
                );
                // The FNN interval starts at A (focus at contact 1), the NFN one ends at C.
                let iv = r.intervals[0];
                let end = if combo == "FNN" { iv.hi } else { iv.lo };
                let at = if combo == "FNN" { s_a } else { s_c };
                assert!((end - at).abs() < 1e-12, "{combo}: {iv:?} vs {at}");
            }
        }
    }
}

#[test]
fn the_strip_of_22_is_the_nnf_interval() {
    // B and D: where the verticals x = 0.25 and x = 0.65 cross edge 2, from (cos, sin) to 0,
    // so at s = 1 - x / cos(phi), clipped to the edge (at 55 degrees x = 0.65 passes its end).
    for phi in ANGLES
        .into_iter()
        .filter(|&phi| phi.to_radians().tan() < 1.6)
    {
        let r = run(&wedge(phi), "NNF", 1.6);
        let c = phi.to_radians().cos();
        let iv = r.intervals[0];
        let lo = (1.0 - 0.65 / c).max(0.0);
        assert!(
            (iv.lo - lo).abs() < 1e-12 && (iv.hi - (1.0 - 0.25 / c)).abs() < 1e-12,
            "{phi}: {iv:?}"
        );
    }
}

#[test]
fn with_more_friction_the_paper_is_conservative_never_wrong() {
    let mut conservative = 0;
    for phi in ANGLES {
        let p = wedge(phi);
        for mu in MUS {
            for combo in ["FFF", "FNF", "NFF"] {
                let r = run(&p, combo, mu);
                let paper = r.paper.as_ref().unwrap();
                for name in &paper.region {
                    if let Some(seg) = segment(paper, name) {
                        match compare(&seg, &r.intervals) {
                            Comparison::Outside => {
                                panic!("{combo} {phi} {mu}: {name} {seg:?} vs {:?}", r.intervals)
                            }
                            Comparison::Conservative(f) => {
                                assert!(f > 0.0 && f < 1.0);
                                conservative += 1;
                            }
                            Comparison::Exact => {}
                        }
                    }
                }
            }
        }
    }
    assert!(conservative > 30, "{conservative}");
}
