//! The sampler's distribution, tested statistically with fixed seeds against closure fractions
//! computed independently (dense grids of the exact hull test, not the sweeps the sampler uses),
//! and every sample against both exact tests and every constraint.

use crate::support::{l_shape, regular, spread, square};

use polygrasp_closure::hull::{verdict, HULL_TOL};
use polygrasp_closure::paper::paper_verdict;
use polygrasp_closure::{Contact, Grasp, Verdict};
use polygrasp_geometry::Polygon;
use polygrasp_region::sweep::Sweeper;
use polygrasp_synthesis::{
    choose_regime, sample, Hand, Problem, Regime, Sample, SampleOptions, Shortfall,
};

fn draw(problem: &Problem, n: usize, seed: u64) -> Vec<Sample> {
    let mut out = Vec::with_capacity(n);
    let summary = sample(problem, &SampleOptions::new(n, seed), |s| {
        out.push(s.clone())
    });
    assert_eq!(summary.accepted as usize, n);
    out
}

/// Whether the hand has closure at these places, by the hull test on a fresh grasp.
fn closes(polygon: &Polygon, hand: &Hand, places: &[(usize, f64)]) -> bool {
    let contacts: Vec<Contact> = places
        .iter()
        .zip(hand.models())
        .map(|(&(edge, s), &model)| Contact { edge, s, model })
        .collect();
    verdict(&Grasp::new(polygon, None, &contacts).unwrap(), HULL_TOL) == Verdict::Closure
}

/// The upper tail of the chi-square distribution with `df` degrees of freedom at `x`, by the
/// Wilson–Hilferty cube-root normal approximation (ample for a 1e-3 threshold at df > 30).
fn chi_square_tail(x: f64, df: f64) -> f64 {
    let z = ((x / df).cbrt() - (1.0 - 2.0 / (9.0 * df))) / (2.0 / (9.0 * df)).sqrt();
    0.5 * erfc(z / 2f64.sqrt())
}

fn erfc(x: f64) -> f64 {
    // Abramowitz and Stegun 7.1.26, |error| < 1.5e-7.
    let t = 1.0 / (1.0 + 0.3275911 * x.abs());
    let y = t
        * (0.254829592
            + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429))));
    let v = y * (-x * x).exp();
    if x >= 0.0 {
        v
    } else {
        2.0 - v
    }
}

#[test]
fn edge_triples_are_drawn_in_proportion_to_their_closure_measure() {
    let polygon = square();
    let hand = Hand::parse("FFF", Some(0.5)).unwrap();
    let problem = Problem::new(polygon.clone(), None, hand.clone());
    // Independent expectation: the fraction of a 40^3 grid of each edge triple with closure by
    // the hull test (edges all of length 1, so the measure is the fraction).
    let g = 40;
    let at = |i: usize| (i as f64 + 0.5) / g as f64;
    let mut weight = vec![0.0; 64];
    for (t, w) in weight.iter_mut().enumerate() {
        let edges = [t / 16, t / 4 % 4, t % 4];
        let mut hits = 0u32;
        for a in 0..g {
            for b in 0..g {
                for c in 0..g {
                    hits += u32::from(closes(
                        &polygon,
                        &hand,
                        &[(edges[0], at(a)), (edges[1], at(b)), (edges[2], at(c))],
                    ));
                }
            }
        }
        *w = hits as f64;
    }
    let total: f64 = weight.iter().sum();
    let n = 12_000;
    let samples = draw(&problem, n, 2026);
    let mut counts = vec![0.0; 64];
    for s in &samples {
        let e: Vec<usize> = s.contacts.iter().map(|c| c.edge).collect();
        counts[e[0] * 16 + e[1] * 4 + e[2]] += 1.0;
    }
    let mut chi2 = 0.0;
    let mut cells = 0;
    for t in 0..64 {
        let expected = n as f64 * weight[t] / total;
        if weight[t] == 0.0 {
            assert_eq!(counts[t], 0.0, "triple {t} has no closure but was sampled");
            continue;
        }
        cells += 1;
        chi2 += (counts[t] - expected).powi(2) / expected;
    }
    let p = chi_square_tail(chi2, (cells - 1) as f64);
    assert!(p > 1e-3, "chi-square {chi2} over {cells} triples: p = {p}");
    // And the test can fail: the same counts against a uniform choice of triple are far off.
    let flat: f64 = (0..64)
        .filter(|&t| weight[t] > 0.0)
        .map(|t| {
            let e = n as f64 / cells as f64;
            (counts[t] - e).powi(2) / e
        })
        .sum();
    assert!(chi_square_tail(flat, (cells - 1) as f64) < 1e-6, "{flat}");
}

/// The Kolmogorov–Smirnov distance between the samples' `s` of `finger` and the marginal CDF
/// from a dense hull-test grid over the given edges (bins of width 1/g, linear inside a bin).
fn ks_distance(
    polygon: &Polygon,
    hand: &Hand,
    edges: &[usize; 3],
    samples: &[Sample],
    finger: usize,
    g: usize,
) -> f64 {
    let at = |i: usize| (i as f64 + 0.5) / g as f64;
    let mut hist = vec![0.0; g];
    for a in 0..g {
        for b in 0..g {
            for c in 0..g {
                let idx = [a, b, c];
                if closes(
                    polygon,
                    hand,
                    &[(edges[0], at(a)), (edges[1], at(b)), (edges[2], at(c))],
                ) {
                    hist[idx[finger]] += 1.0;
                }
            }
        }
    }
    let total: f64 = hist.iter().sum();
    let mut cdf = vec![0.0; g + 1];
    for i in 0..g {
        cdf[i + 1] = cdf[i] + hist[i] / total;
    }
    let model = |s: f64| {
        let x = s * g as f64;
        let i = (x.floor() as usize).min(g - 1);
        cdf[i] + (x - i as f64) * (cdf[i + 1] - cdf[i])
    };
    let mut s: Vec<f64> = samples.iter().map(|x| x.contacts[finger].s).collect();
    s.sort_by(f64::total_cmp);
    let n = s.len() as f64;
    s.iter()
        .enumerate()
        .map(|(i, &v)| {
            let f = model(v);
            (f - i as f64 / n).abs().max((f - (i + 1) as f64 / n).abs())
        })
        .fold(0.0, f64::max)
}

#[test]
fn within_given_edges_each_finger_is_distributed_as_the_closure_set_says() {
    // The L-shape at mu 0.3, a frictionless finger in the middle: non-convex, mixed models.
    let polygon = l_shape();
    let hand = Hand::parse("FNF", Some(0.3)).unwrap();
    for edges in [[0usize, 2, 4], [0, 3, 5]] {
        let problem = Problem::new(polygon.clone(), None, hand.clone())
            .on_edges(&edges)
            .unwrap();
        let n = 6000;
        let samples = draw(&problem, n, 7);
        // Six KS tests here: the critical value for 1e-3 over all of them (Bonferroni, each at
        // 1.7e-4) is 2.17 / sqrt(n). The grid's own error is far below it: at n = 64,000 (a
        // one-off run) the distances were 0.0017 to 0.0033, a fifth of that n's critical value.
        let critical = 2.17 / (n as f64).sqrt();
        for finger in 0..3 {
            let d = ks_distance(&polygon, &hand, &edges, &samples, finger, 90);
            assert!(
                d < critical,
                "edges {edges:?} finger {}: KS {d} >= {critical}",
                finger + 1
            );
        }
        // Its teeth: against a uniform s the distance is far larger for some finger.
        let uniform = (0..3)
            .map(|f| {
                let mut s: Vec<f64> = samples.iter().map(|x| x.contacts[f].s).collect();
                s.sort_by(f64::total_cmp);
                s.iter()
                    .enumerate()
                    .map(|(i, &v)| (v - i as f64 / n as f64).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        assert!(uniform > 3.0 * critical, "{uniform}");
    }
}

#[test]
fn every_sample_has_closure_by_both_exact_tests_and_meets_every_constraint() {
    let polygon = l_shape();
    for (letters, radius, spacing, min_eps) in [
        ("FFF", 0.0, 0.0, 0.0),
        ("FNF", 0.2, 0.3, 0.0),
        ("FFN", 0.1, 0.0, 0.05),
        ("FF", 0.05, 0.5, 0.0),
    ] {
        let hand = Hand::parse(letters, Some(0.4)).unwrap();
        let problem = Problem::new(polygon.clone(), None, hand)
            .with_reach(radius, spacing)
            .unwrap()
            .with_min_epsilon(min_eps)
            .unwrap();
        let samples = draw(&problem, 1500, 5);
        for s in &samples {
            let g = Grasp::new(&polygon, None, &s.contacts).unwrap();
            assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure);
            if s.contacts.len() <= 3 {
                assert_eq!(paper_verdict(&g), Verdict::Closure, "{s:?}");
            }
            assert!(s.epsilon >= min_eps);
            let places: Vec<(usize, f64)> = s.contacts.iter().map(|c| (c.edge, c.s)).collect();
            assert!(problem.reach().check(&places).reachable, "{letters} {s:?}");
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_samples_on_one_thread_and_on_two() {
    let problem = Problem::new(l_shape(), None, Hand::parse("FFFF", Some(0.3)).unwrap())
        .with_reach(0.1, 0.0)
        .unwrap();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| draw(&problem, 2000, 42))
    };
    assert_eq!(run(1), run(2));
    assert_ne!(run(2), draw(&problem, 2000, 43));
}

#[test]
fn a_rigid_motion_and_a_scaling_give_the_same_samples_from_the_same_seed() {
    let coords = crate::support::L_COORDS;
    let (c, s, k) = (0.7f64.cos(), 0.7f64.sin(), 2.5);
    let moved: Vec<[f64; 2]> = coords
        .iter()
        .map(|p| {
            [
                k * (c * p[0] - s * p[1]) + 3.0,
                k * (s * p[0] + c * p[1]) - 1.0,
            ]
        })
        .collect();
    let hand = Hand::parse("FNF", Some(0.4)).unwrap();
    let a = Problem::new(l_shape(), None, hand.clone())
        .with_reach(0.1, 0.2)
        .unwrap();
    let b = Problem::new(Polygon::from_coords(&moved).unwrap(), None, hand)
        .with_reach(0.1 * k, 0.2 * k)
        .unwrap();
    let (sa, sb) = (draw(&a, 2000, 4), draw(&b, 2000, 4));
    let same = sa
        .iter()
        .zip(&sb)
        .filter(|(x, y)| {
            x.contacts
                .iter()
                .zip(&y.contacts)
                .all(|(p, q)| p.edge == q.edge && (p.s - q.s).abs() < 1e-9)
                && (x.epsilon - y.epsilon).abs() < 1e-9
        })
        .count();
    // Rounding may flip a draw that lands within 1e-15 of a set's end, and then the streams part.
    assert!(same >= 1900, "{same} of 2000 the same");
}

#[test]
fn four_and_five_fingers_sample_grasps_that_hold() {
    let polygon = regular(6);
    for letters in ["FFNN", "NNNNN", "FNNNN"] {
        let hand = Hand::parse(letters, Some(0.3)).unwrap();
        let problem = Problem::new(polygon.clone(), None, hand.clone())
            .with_reach(0.05, 0.0)
            .unwrap();
        for s in draw(&problem, 300, 1) {
            let g = Grasp::new(&polygon, None, &s.contacts).unwrap();
            assert_eq!(verdict(&g, HULL_TOL), Verdict::Closure, "{letters}");
            let places: Vec<(usize, f64)> = s.contacts.iter().map(|c| (c.edge, c.s)).collect();
            assert!(closes(&polygon, &hand, &places) && problem.reach().check(&places).reachable);
        }
    }
}

/// `n` placements in the given regime, with the summary.
fn draw_in(
    problem: &Problem,
    n: usize,
    seed: u64,
    regime: Regime,
) -> (Vec<Sample>, polygrasp_synthesis::SampleSummary) {
    let mut options = SampleOptions::new(n, seed);
    options.regime = Some(regime);
    let mut out = Vec::with_capacity(n);
    let summary = sample(problem, &options, |s| out.push(s.clone()));
    assert_eq!((summary.accepted as usize, summary.regime), (n, regime));
    (out, summary)
}

/// The two-sample Kolmogorov–Smirnov distance between two lists of numbers.
fn ks_two(mut a: Vec<f64>, mut b: Vec<f64>) -> f64 {
    a.sort_by(f64::total_cmp);
    b.sort_by(f64::total_cmp);
    let (mut i, mut j, mut d) = (0, 0, 0.0f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        d = d.max((i as f64 / a.len() as f64 - j as f64 / b.len() as f64).abs());
    }
    d
}

/// Rejection and the exact sweep are two samplers of one distribution: on a 1,000-edge polygon
/// with edges of lengths spread 1:20, each finger's position (arc length along the boundary)
/// drawn by one is distributed as by the other (two-sample KS over 6,000 placements each: at
/// significance 1e-3 the critical distance is 1.95 sqrt(2 / 6000) = 0.036, so a regime whose
/// cumulative distribution were off by 0.05 anywhere would fail with power above 0.99), their
/// edges fall into 20 groups of 50 alike (chi-square homogeneity, 19 degrees of freedom), and
/// their acceptances estimate the same feasible fraction (within 4.5 standard errors).
#[test]
fn rejection_and_the_sweep_draw_one_distribution_on_a_thousand_edges() {
    let polygon = spread(1000);
    let problem = Problem::new(
        polygon.clone(),
        None,
        Hand::parse("FFF", Some(0.5)).unwrap(),
    );
    let n = 6000;
    let (rej, rs) = draw_in(&problem, n, 11, Regime::Rejection);
    let (swp, ss) = draw_in(&problem, n, 12, Regime::Sweep);
    let starts: Vec<f64> = std::iter::once(0.0)
        .chain(polygon.edges().iter().scan(0.0, |acc, e| {
            *acc += e.length;
            Some(*acc)
        }))
        .collect();
    let arc = |c: &Contact| starts[c.edge] + c.s * polygon.edges()[c.edge].length;
    for finger in 0..3 {
        let a = rej.iter().map(|x| arc(&x.contacts[finger])).collect();
        let b = swp.iter().map(|x| arc(&x.contacts[finger])).collect();
        let d = ks_two(a, b);
        assert!(d < 0.036, "finger {}: KS distance {d}", finger + 1);
    }
    let groups = |s: &[Sample]| {
        let mut g = [0.0f64; 20];
        for x in s {
            g[x.contacts[0].edge / 50] += 1.0;
        }
        g
    };
    let (ga, gb) = (groups(&rej), groups(&swp));
    let chi2: f64 = ga
        .iter()
        .zip(&gb)
        .filter(|(a, b)| **a + **b > 0.0)
        .map(|(a, b)| (a - b).powi(2) / (a + b))
        .sum();
    assert!(chi_square_tail(chi2, 19.0) > 1e-3, "chi-square {chi2}");
    let (pa, pb) = (rs.acceptance, ss.acceptance);
    let se = (pa * (1.0 - pa) / rs.tried as f64 + pb * (1.0 - pb) / ss.tried as f64).sqrt();
    assert!(
        (pa - pb).abs() < 4.5 * se,
        "acceptances {pa} and {pb}, se {se}"
    );
    // Every placement of either regime holds by the exact test.
    for x in rej.iter().chain(&swp).step_by(7) {
        assert_eq!(
            verdict(&Grasp::new(&polygon, None, &x.contacts).unwrap(), HULL_TOL),
            Verdict::Closure
        );
    }
}

/// The regime is chosen from the pilot: rejection where acceptance is high (the hexagon, and the
/// 1,000-edge polygon, where one sweep try costs hundreds of verdicts), the sweep where one sweep
/// costs less than the rejections it saves (each finger on its own edge of the hexagon, 0, 1 and
/// 3, at mu 0.1: one edge to sweep, and a third of the placements hold); the run says which it took,
/// and the same seed gives the same bytes either way on one thread and on two.
#[test]
fn the_regime_is_chosen_by_the_pilot_and_reported() {
    let hexagon = Problem::new(regular(6), None, Hand::parse("FFF", Some(0.5)).unwrap());
    assert_eq!(choose_regime(&hexagon, 1), Regime::Rejection);
    let big = Problem::new(spread(1000), None, Hand::parse("FFF", Some(0.5)).unwrap());
    assert_eq!(choose_regime(&big, 1), Regime::Rejection);
    let thin = Problem::new(regular(6), None, Hand::parse("FFF", Some(0.1)).unwrap())
        .on_edges(&[0, 1, 3])
        .unwrap();
    assert_eq!(choose_regime(&thin, 1), Regime::Sweep);
    let (_, by_rejection) = draw_in(&thin, 2000, 3, Regime::Rejection);
    assert!(
        by_rejection.acceptance < 0.45 && by_rejection.acceptance > 0.05,
        "{}",
        by_rejection.acceptance
    );
    for problem in [&hexagon, &thin] {
        let run = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| {
                    let mut out = Vec::new();
                    let summary = sample(problem, &SampleOptions::new(300, 5), |s| {
                        out.push(s.clone())
                    });
                    (out, summary.regime)
                })
        };
        assert_eq!(run(1), run(2));
    }
}

/// Where finger `i` of a placement sits in its conditional feasible set: the arc-length share of
/// that set (over every edge, in edge order, each edge's exact closure set of finger `i` with
/// the others fixed, by the sweep of `polygrasp_region::sweep`; the rejection regime below draws
/// without it, so a wrong sweep could not pass in both) that lies before it. For a placement drawn
/// uniformly by arc length from the feasible set, the conditional law of any one finger given
/// the others is uniform on that set, so this is exactly Uniform(0, 1), whatever the polygon.
fn conditional_share(
    sweeper: &mut Sweeper,
    polygon: &Polygon,
    contacts: &[Contact],
    i: usize,
) -> f64 {
    let (mut before, mut total) = (0.0, 0.0);
    for e in 0..polygon.num_edges() {
        let mut moved = contacts.to_vec();
        moved[i] = Contact {
            edge: e,
            s: 0.5,
            ..contacts[i]
        };
        let mut g = Grasp::new(polygon, None, &moved).unwrap();
        let set = sweeper.closure_set(&mut g, i);
        let length = polygon.edges()[e].length;
        for iv in &set.intervals {
            total += length * (iv.hi - iv.lo);
            if e < contacts[i].edge {
                before += length * (iv.hi - iv.lo);
            } else if e == contacts[i].edge {
                before += length * (contacts[i].s.min(iv.hi) - iv.lo).max(0.0);
            }
        }
    }
    before / total
}

/// Where finger `i` sits within its feasible set on its own edge: the share of that edge's
/// closure set (the others fixed) before it. Given the edge, the finger is uniform on that set,
/// so this too is exactly Uniform(0, 1).
fn share_on_edge(sweeper: &mut Sweeper, polygon: &Polygon, contacts: &[Contact], i: usize) -> f64 {
    let mut g = Grasp::new(polygon, None, contacts).unwrap();
    let s = contacts[i].s;
    let set = sweeper.closure_set(&mut g, i);
    let total: f64 = set.intervals.iter().map(|iv| iv.hi - iv.lo).sum();
    let before: f64 = set
        .intervals
        .iter()
        .map(|iv| (s.min(iv.hi) - iv.lo).max(0.0))
        .sum();
    before / total
}

/// The Kolmogorov–Smirnov distance of `u` from Uniform(0, 1).
fn ks_uniform(mut u: Vec<f64>) -> f64 {
    u.sort_by(f64::total_cmp);
    let n = u.len() as f64;
    u.iter()
        .enumerate()
        .map(|(k, &v)| (v - k as f64 / n).abs().max((v - (k + 1) as f64 / n).abs()))
        .fold(0.0, f64::max)
}

/// On a polygon whose edges' lengths spread 1:20, each finger given the others is uniform by
/// arc length over its whole feasible set (`conditional_share` is Uniform(0, 1)): the draw of
/// the edges of fingers 1 and 2 and the place of the last, in both regimes.
///
/// Power, stated: with `n = 12,000` placements, the KS critical value at 1e-3 over the six tests
/// (Bonferroni, 1.7e-4 each) is `2.17 / sqrt(n) = 0.020`; a sampler choosing edges by count rather
/// than length moves the distance to 0.2 and more (shown below on a reference sampler that does
/// exactly that, which this test rejects; so did the sampler with that mutation, KS 0.155). A 1%
/// bias of the last finger's place within its edge's feasible set (the arc length along it
/// scaled by 0.99, a mutation that passed every earlier test) scales its share on the edge
/// (`share_on_edge`, also Uniform(0, 1)) by 0.99, moving its mean from 1/2 to 0.495; the mean of
/// `N` shares has standard error `1 / sqrt(12 N)`, so the last finger is tested on `N = 120,000`
/// placements: standard error 0.00083, the bias 6.0 of them, against a threshold of 4.0
/// (two-sided 6e-5): power above 0.97 (and the mutation applied to this sampler was caught).
#[test]
fn each_finger_is_uniform_by_arc_length_on_a_polygon_of_unequal_edges() {
    let polygon = spread(12);
    let lengths: Vec<f64> = polygon.edges().iter().map(|e| e.length).collect();
    let (short, long) = lengths
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &l| (a.min(l), b.max(l)));
    assert!(long / short > 10.0, "{lengths:?}");
    let hand = Hand::parse("FFF", Some(0.5)).unwrap();
    let problem = Problem::new(polygon.clone(), None, hand.clone());
    let mut sweeper = Sweeper::pieces_only();
    let n = 12_000;
    let critical = 2.17 / (n as f64).sqrt();
    for regime in [Regime::Rejection, Regime::Sweep] {
        let mut options = SampleOptions::new(n, 11);
        options.regime = Some(regime);
        let mut samples = Vec::with_capacity(n);
        sample(&problem, &options, |s| samples.push(s.contacts.clone()));
        assert_eq!(samples.len(), n);
        for i in 0..3 {
            let u: Vec<f64> = samples
                .iter()
                .map(|c| conditional_share(&mut sweeper, &polygon, c, i))
                .collect();
            let d = ks_uniform(u);
            assert!(
                d < critical,
                "{regime:?} finger {}: KS {d} >= {critical}",
                i + 1
            );
        }
    }
    // Teeth: a reference rejection sampler drawing each finger's edge by count (uniformly among
    // the edges) and its s uniformly: rejected by the same test for some finger.
    let mut seed = 5u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let m = polygon.num_edges();
    let mut by_count = Vec::with_capacity(2000);
    while by_count.len() < 2000 {
        let places: Vec<(usize, f64)> = (0..3)
            .map(|_| (((next() * m as f64) as usize).min(m - 1), next()))
            .collect();
        if closes(&polygon, &hand, &places) {
            by_count.push(
                places
                    .iter()
                    .zip(hand.models())
                    .map(|(&(edge, s), &model)| Contact { edge, s, model })
                    .collect::<Vec<_>>(),
            );
        }
    }
    let worst = (0..3)
        .map(|i| {
            ks_uniform(
                by_count
                    .iter()
                    .map(|c| conditional_share(&mut sweeper, &polygon, c, i))
                    .collect(),
            )
        })
        .fold(0.0, f64::max);
    assert!(worst > 2.17 / 2000f64.sqrt() * 3.0, "{worst}");
    // The last finger's place on many more placements (its share only), and the 1% bias.
    let big = 120_000;
    let mut options = SampleOptions::new(big, 12);
    options.regime = Some(Regime::Sweep);
    let mut shares = Vec::with_capacity(big);
    sample(&problem, &options, |s| {
        shares.push(share_on_edge(&mut sweeper, &polygon, &s.contacts, 2))
    });
    let z = |u: &[f64]| {
        let mean = u.iter().sum::<f64>() / u.len() as f64;
        (mean - 0.5) / (1.0 / (12.0 * u.len() as f64)).sqrt()
    };
    assert!(z(&shares).abs() < 4.0, "{}", z(&shares));
    let biased: Vec<f64> = shares.iter().map(|u| 0.99 * u).collect();
    assert!(z(&biased).abs() > 4.0, "{}", z(&biased));
}

/// `max_tries` is honoured to the try (#31): with a budget of `b` tries exactly `b` are made
/// when it runs out (never more, though tries run in chunks of up to 20,000), each further try
/// adds at most one placement, and the placements are the first ones of the unlimited run, in
/// both regimes.
#[test]
fn max_tries_is_honoured_exactly() {
    for regime in [Regime::Rejection, Regime::Sweep] {
        let problem = Problem::new(regular(6), None, Hand::parse("FFF", Some(0.5)).unwrap());
        let mut unlimited = SampleOptions::new(40, 7);
        unlimited.regime = Some(regime);
        let mut all = Vec::new();
        let whole = sample(&problem, &unlimited, |s| all.push(s.clone()));
        assert_eq!(whole.accepted, 40);
        let mut before = 0;
        for budget in 1..=whole.tried + 1 {
            let mut options = unlimited;
            options.max_tries = budget;
            let mut got = Vec::new();
            let summary = sample(&problem, &options, |s| got.push(s.clone()));
            assert!(summary.tried <= budget, "{regime:?}: {summary:?}");
            match summary.shortfall {
                Some(Shortfall::Budget) => assert_eq!(summary.tried, budget),
                None => assert_eq!((summary.accepted, summary.tried), (40, whole.tried)),
                other => panic!("{regime:?} {budget}: {other:?}"),
            }
            assert_eq!(
                got[..],
                all[..got.len()],
                "{regime:?} {budget}: not the first ones"
            );
            assert!(
                got.len() - before <= 1,
                "{regime:?} {budget}: {} after {before}",
                got.len()
            );
            before = got.len();
        }
        assert_eq!(before, 40);
    }
}
