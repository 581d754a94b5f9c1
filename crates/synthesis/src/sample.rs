//! Feasible placements drawn exactly uniformly.
//!
//! # The distribution
//!
//! Each finger's contact point is uniform by arc length over its domain (the whole boundary, or
//! its own edge), the fingers independent, *conditioned on* closure and on every constraint of
//! the [`Problem`] (disc fingers clear of the object and of each other, contact spacing, a
//! smallest epsilon). That is what rejection from the product measure gives; it is produced
//! exactly, with less waste, as follows.
//!
//! # How (one try)
//!
//! 1. Fingers `1..k-1` are drawn independently, uniformly by arc length over their domains
//!    (one uniform number picks the edge in proportion to its length and the place on it). If
//!    one of them violates a constraint that does not involve finger `k` (its disc, a pair), the
//!    try is rejected.
//! 2. Given them, finger `k`'s feasible set `F` is computed exactly on every edge of its domain:
//!    its closure set (the exact sweep of `polygrasp-region`: every determinant is affine in its
//!    `s`, so the set is a union of intervals between their roots; skipped, as empty, on an edge
//!    where the fingers' force directions leave a gap of more than a half turn, since then no
//!    placement there can have closure), intersected with the places
//!    its disc can reach and minus the places too close to the other fingers (each an interval;
//!    [`Reach`](crate::Reach)).
//! 3. A uniform `v` in `[0, |D_k|)` (`|D_k|` the length of finger `k`'s domain) is drawn; the
//!    try is accepted when `v < |F|` (so with probability `|F| / |D_k|`, which is exactly the
//!    conditional probability that a uniform finger `k` would have been feasible), and then
//!    finger `k` is the point at arc length `v` along `F`, which, given acceptance, is uniform on
//!    `F`. Edges of the domain are swept only until `v` is reached.
//! 4. The accepted placement is confirmed by the exact hull test (a place within rounding of the
//!    set's end is rejected, a null event) and, with a required epsilon, rejected when its L1
//!    epsilon is below it: a rejection on the drawn point itself, which keeps the distribution
//!    exact.
//!
//! The joint density of an accepted try is then the product measure restricted to the feasible
//! placements, times a constant: the conditional distribution, exactly, with no grid and no
//! approximation beyond the floating-point roots of the sweep.
//!
//! # Two regimes, one distribution
//!
//! Plain rejection is itself an exact sampler of the same distribution: draw every finger
//! uniformly by arc length (an edge by bisection of the running lengths, `O(log n)`), keep the
//! placement when the constraints hold, the exact hull test says closure and the epsilon is
//! high enough. A try costs one verdict (tens of nanoseconds) whatever the number of edges,
//! where a sweep try costs a sweep of every edge of the last finger's domain up to the one drawn:
//! on a part of a thousand edges, hundreds of sweeps. The sweep pays off only where acceptance
//! is tiny. So each run first makes [`PILOT_TRIES`] rejection tries on a stream of its own (from
//! the seed: the choice is the same on every machine and thread count) and takes
//! [`Regime::Rejection`] when the estimated acceptance `p` is at least `1 / (SWEEP_COST m)`,
//! `m` the number of edges of the last finger's domain and [`SWEEP_COST`] the measured cost of
//! one edge's sweep in verdicts (a rejection try costs `1 / p` verdicts per placement, a sweep
//! try at most `SWEEP_COST m`, accepted at most always); else [`Regime::Sweep`].
//!
//! # Reproducibility
//!
//! Tries run in chunks; chunk `c` draws from `ChaCha8Rng::seed_from_u64(seed)` on stream `c`
//! (`set_stream`), and keeps trying until it has [`CHUNK_SAMPLES`] accepted placements or has
//! made [`CHUNK_TRIES`] tries. Chunks are computed in parallel and consumed in order, so the
//! output depends on the seed alone, byte for byte, on every machine and thread count. Each
//! chunk's accepted placements are independent draws from the distribution, whatever the number
//! of tries they took.
//!
//! # When there is too little to sample
//!
//! After [`FLOOR_TRIES`] tries, a run whose acceptance (accepted over tried) is below
//! [`FLOOR_ACCEPTANCE`] stops: the feasible set is empty (nothing accepted) or too thin to sample.
//! A run also stops when it has made `max_tries` tries, exactly: a placement found by a later
//! try than that is not reported (the placements reported are the same first ones as with a
//! larger budget).

use crate::problem::Problem;
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::hull::{self, Verdict, HULL_TOL};
use polygrasp_closure::part::{check_columns, Answers, Cells, Columns, Part};
use polygrasp_closure::{Contact, Grasp};
use polygrasp_region::set;
use polygrasp_region::sweep::Sweeper;
use polygrasp_region::Interval;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Accepted placements per chunk of tries.
pub const CHUNK_SAMPLES: usize = 256;
/// The most tries one chunk makes.
pub const CHUNK_TRIES: u64 = 20_000;
/// The tries after which a low acceptance stops a run.
pub const FLOOR_TRIES: u64 = 1_000_000;
/// The lowest acceptance a run goes on with after [`FLOOR_TRIES`] tries.
pub const FLOOR_ACCEPTANCE: f64 = 1e-5;
/// The default largest number of tries.
pub const DEFAULT_MAX_TRIES: u64 = 1_000_000_000;
/// The rejection tries of the pilot that chooses the regime.
pub const PILOT_TRIES: u64 = 4_000;
/// What one edge's sweep costs, in rejection tries (measured: `cargo bench --bench synthesis`).
pub const SWEEP_COST: f64 = 2.0;

/// How the placements are drawn (the same distribution either way; see the module's doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Regime {
    /// Every finger drawn, the placement kept when feasible.
    Rejection,
    /// The last finger's feasible set swept exactly given the others.
    Sweep,
}

/// The regime a run of `problem` from `seed` takes: [`PILOT_TRIES`] rejection tries on a stream
/// of their own, and rejection where their acceptance makes it the cheaper (see the module's doc).
pub fn choose_regime(problem: &Problem, seed: u64) -> Regime {
    if !problem.hand().can_hold() {
        return Regime::Sweep;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(u64::MAX);
    let mut sampler = Sampler::new(problem);
    let accepted = (0..PILOT_TRIES)
        .filter(|_| sampler.try_reject(&mut rng).is_some())
        .count();
    let p = accepted as f64 / PILOT_TRIES as f64;
    let m = problem.domain(problem.hand().fingers() - 1).len() as f64;
    if accepted > 0 && p * SWEEP_COST * m >= 1.0 {
        Regime::Rejection
    } else {
        Regime::Sweep
    }
}

/// How many placements to draw, from which seed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SampleOptions {
    /// How many accepted placements are wanted.
    pub count: usize,
    /// The seed of the generator.
    pub seed: u64,
    /// The most tries to make.
    pub max_tries: u64,
    /// The regime, or `None` to choose it by [`choose_regime`].
    pub regime: Option<Regime>,
}

impl SampleOptions {
    /// `count` placements from `seed`, at most [`DEFAULT_MAX_TRIES`] tries.
    pub fn new(count: usize, seed: u64) -> SampleOptions {
        SampleOptions {
            count,
            seed,
            max_tries: DEFAULT_MAX_TRIES,
            regime: None,
        }
    }
}

/// One accepted placement.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// The contacts, finger 1 first, with the hand's models.
    pub contacts: Vec<Contact>,
    /// Its L1 epsilon (as `check` computes it).
    pub epsilon: f64,
}

/// Why a run stopped before it had every placement asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Shortfall {
    /// Nothing was accepted in [`FLOOR_TRIES`] tries.
    Empty,
    /// The acceptance was below [`FLOOR_ACCEPTANCE`] after [`FLOOR_TRIES`] tries.
    Thin,
    /// `max_tries` tries were made.
    Budget,
    /// The sink asked to stop.
    Stopped,
}

/// What a run did.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SampleSummary {
    /// Tries made (draws of the first `k - 1` fingers).
    pub tried: u64,
    /// Placements accepted (and passed to the sink).
    pub accepted: u64,
    /// `accepted / tried`: an unbiased estimate of the fraction of placements (under the product
    /// measure) that are feasible.
    pub acceptance: f64,
    /// Why the run stopped early, if it did.
    pub shortfall: Option<Shortfall>,
    /// How the placements were drawn.
    pub regime: Regime,
}

/// Draws `options.count` feasible placements of `problem` (see the module's doc for the
/// distribution and how), passing each to `sink` in order, and says how it went.
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_closure::hull::{verdict, HULL_TOL};
/// use polygrasp_synthesis::{sample, Hand, Problem, SampleOptions};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let problem = Problem::new(square.clone(), None, Hand::parse("FFF", Some(0.5)).unwrap());
/// let mut got = Vec::new();
/// let summary = sample(&problem, &SampleOptions::new(100, 7), |s| got.push(s.clone()));
/// assert_eq!((summary.accepted, got.len()), (100, 100));
/// for s in &got {
///     let g = polygrasp_closure::Grasp::new(&square, None, &s.contacts).unwrap();
///     assert!(verdict(&g, HULL_TOL).is_closure());
/// }
/// ```
pub fn sample(
    problem: &Problem,
    options: &SampleOptions,
    mut sink: impl FnMut(&Sample),
) -> SampleSummary {
    sample_while(problem, options, |s| {
        sink(s);
        true
    })
}

/// [`sample`], with a sink that may stop the run (a closed output pipe): when it returns
/// `false`, no more tries are made and the summary's shortfall is [`Shortfall::Stopped`].
pub fn sample_while(
    problem: &Problem,
    options: &SampleOptions,
    mut sink: impl FnMut(&Sample) -> bool,
) -> SampleSummary {
    let regime = options
        .regime
        .unwrap_or_else(|| choose_regime(problem, options.seed));
    let mut summary = SampleSummary {
        tried: 0,
        accepted: 0,
        acceptance: 0.0,
        shortfall: None,
        regime,
    };
    let wanted = options.count as u64;
    if !problem.hand().can_hold() {
        summary.shortfall = Some(Shortfall::Empty);
        return summary;
    }
    let per_round = 2 * rayon::current_num_threads().max(1);
    let mut next = 0u64;
    // Rejection decides the tries' verdicts in batches on the array kernel's lanes.
    let part = (regime == Regime::Rejection)
        .then(|| Part::new(problem.polygon(), Some(problem.center())).ok())
        .flatten();
    'rounds: while summary.accepted < wanted {
        if polygrasp_region::interrupt::stop_requested() {
            summary.shortfall = Some(Shortfall::Stopped);
            break;
        }
        // Enough chunks for what is left (at the acceptance so far), at least one per thread.
        let left = wanted - summary.accepted;
        // (Each chunk makes at least one try: no more chunks than tries are left.)
        let tries_left = options.max_tries - summary.tried;
        let chunks = (left.div_ceil(CHUNK_SAMPLES as u64) as usize)
            .clamp(1, per_round)
            .min(usize::try_from(tries_left).unwrap_or(usize::MAX));
        let done: Vec<Chunk> = (next..next + chunks as u64)
            .into_par_iter()
            .map(|c| run_chunk(problem, part.as_ref(), options.seed, c, regime))
            .collect();
        next += chunks as u64;
        for chunk in done {
            for (s, tries) in chunk.samples {
                // `max_tries` exactly: the tries ran out before this placement was found.
                if summary.tried + tries > options.max_tries {
                    summary.tried = options.max_tries;
                    summary.shortfall = Some(Shortfall::Budget);
                    break 'rounds;
                }
                summary.tried += tries;
                summary.accepted += 1;
                if !sink(&s) {
                    summary.shortfall = Some(Shortfall::Stopped);
                    break 'rounds;
                }
                if summary.accepted == wanted {
                    break 'rounds;
                }
            }
            summary.tried = (summary.tried + chunk.tail_tries).min(options.max_tries);
            if summary.tried >= options.max_tries {
                summary.shortfall = Some(Shortfall::Budget);
                break 'rounds;
            }
            if summary.tried >= FLOOR_TRIES
                && (summary.accepted as f64) < FLOOR_ACCEPTANCE * summary.tried as f64
            {
                summary.shortfall = Some(if summary.accepted == 0 {
                    Shortfall::Empty
                } else {
                    Shortfall::Thin
                });
                break 'rounds;
            }
        }
    }
    summary.acceptance = if summary.tried > 0 {
        summary.accepted as f64 / summary.tried as f64
    } else {
        0.0
    };
    summary
}

/// A chunk's accepted placements, each with the tries it took, and the tries after the last.
struct Chunk {
    samples: Vec<(Sample, u64)>,
    tail_tries: u64,
}

fn run_chunk(
    problem: &Problem,
    part: Option<&Part>,
    seed: u64,
    index: u64,
    regime: Regime,
) -> Chunk {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index);
    let mut sampler = Sampler::new(problem);
    if let (Regime::Rejection, Some(part)) = (regime, part) {
        return sampler.reject_in_batches(part, &mut rng);
    }
    let mut samples = Vec::with_capacity(CHUNK_SAMPLES);
    let mut tries = 0;
    let mut total = 0;
    while samples.len() < CHUNK_SAMPLES && total < CHUNK_TRIES {
        tries += 1;
        total += 1;
        let found = match regime {
            Regime::Rejection => sampler.try_reject(&mut rng),
            Regime::Sweep => sampler.try_once(&mut rng),
        };
        if let Some(s) = found {
            samples.push((s, tries));
            tries = 0;
        }
    }
    Chunk {
        samples,
        tail_tries: tries,
    }
}

/// Tries per batch of [`Sampler::reject_in_batches`].
const BATCH_TRIES: usize = 128;

/// A uniform number in `[0, 1)`: the top 53 bits of one 64-bit draw (portable and exact).
pub fn uniform(rng: &mut impl Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Draws placements one try at a time (see the module's doc), reusing its buffers.
///
/// ```
/// use polygrasp_geometry::Polygon;
/// use polygrasp_synthesis::{Hand, Problem, Sampler};
/// use rand_chacha::{rand_core::SeedableRng, ChaCha8Rng};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let problem = Problem::new(square, None, Hand::parse("FF", Some(0.5)).unwrap());
/// let mut sampler = Sampler::new(&problem);
/// let mut rng = ChaCha8Rng::seed_from_u64(1);
/// let first = (0..1000).find_map(|_| sampler.try_once(&mut rng)).unwrap();
/// assert_eq!(first.contacts.len(), 2);
/// ```
pub struct Sampler<'a> {
    problem: &'a Problem,
    sweeper: Sweeper,
    places: Vec<(usize, f64)>,
    /// The directions of the fixed fingers' primitive forces.
    angles: Vec<f64>,
    /// Per edge, the directions of the last finger's primitive forces there (made on the first
    /// sweep try: rejection tries need none, and they cost `O(n)`).
    edge_angles: Vec<Vec<f64>>,
    /// A buffer.
    all: Vec<f64>,
}

impl<'a> Sampler<'a> {
    /// A sampler for `problem`.
    pub fn new(problem: &'a Problem) -> Sampler<'a> {
        Sampler {
            problem,
            sweeper: Sweeper::pieces_only(),
            places: Vec::with_capacity(problem.hand().fingers()),
            angles: Vec::new(),
            edge_angles: Vec::new(),
            all: Vec::new(),
        }
    }

    /// The directions of the last finger's primitive forces on every edge.
    fn make_edge_angles(&mut self) {
        let p = self.problem;
        let model = p.hand().models()[p.hand().fingers() - 1];
        self.edge_angles = p
            .polygon()
            .edges()
            .iter()
            .map(|e| {
                let (n, t) = (e.normal, e.tangent);
                match model.mu() {
                    Some(mu) => [n + t * mu, n - t * mu]
                        .iter()
                        .map(|f| f.y.atan2(f.x))
                        .collect(),
                    None => vec![n.y.atan2(n.x)],
                }
            })
            .collect();
    }

    /// A necessary condition for closure with the last finger on edge `e`, cheap to test: the
    /// primitive forces (the wrenches' force parts, which do not depend on where on its edge a
    /// finger is) must positively span the plane, so no gap between their directions may exceed
    /// a half turn. A gap within `1e-9` of a half turn does not count against it (the sweep
    /// decides), so only edges where closure is impossible are skipped.
    fn may_span(&mut self, e: usize) -> bool {
        self.all.clear();
        self.all.extend_from_slice(&self.angles);
        self.all.extend_from_slice(&self.edge_angles[e]);
        self.all.sort_by(f64::total_cmp);
        let (first, last) = (self.all[0], self.all[self.all.len() - 1]);
        let mut widest = first + std::f64::consts::TAU - last;
        for w in self.all.windows(2) {
            widest = widest.max(w[1] - w[0]);
        }
        widest <= std::f64::consts::PI + 1e-9
    }

    /// Fingers `0..count` drawn independently, uniformly by arc length over their domains, into
    /// `places`; `None` (the try rejected) when one lands on a vertex, where its disc cannot be,
    /// or too close to another.
    fn draw_fingers(&mut self, rng: &mut impl Rng, count: usize) -> Option<()> {
        let p = self.problem;
        let reach = p.reach();
        self.places.clear();
        for i in 0..count {
            let (e, s) = p.locate(i, uniform(rng) * p.domain_length(i))?;
            if !reach.is_clear(e, s) {
                return None;
            }
            if reach.constrains_pairs() && self.places.iter().any(|&q| !reach.pair_ok(q, (e, s))) {
                return None;
            }
            self.places.push((e, s));
        }
        Some(())
    }

    /// One rejection try: every finger drawn uniformly by arc length, the placement returned
    /// when every constraint holds, the exact hull test says closure and the epsilon is at least
    /// the one required.
    pub fn try_reject(&mut self, rng: &mut impl Rng) -> Option<Sample> {
        let p = self.problem;
        self.draw_fingers(rng, p.hand().fingers())?;
        let g = p.grasp(&self.places)?;
        if hull::verdict(&g, HULL_TOL) != Verdict::Closure {
            return None;
        }
        self.keep(&g)
    }

    /// The placement at `self.places`, whose grasp `g` has closure, when its L1 epsilon is at
    /// least the one required.
    fn keep(&self, g: &Grasp) -> Option<Sample> {
        let epsilon = epsilon_l1(g);
        (epsilon >= self.problem.min_epsilon()).then(|| Sample {
            contacts: self.problem.contacts(&self.places),
            epsilon,
        })
    }

    /// A chunk of rejection tries, the same tries as [`Sampler::try_reject`] one after another
    /// (the same draws from `rng`, in order, the same placements accepted, so the same output),
    /// with the verdicts of each batch of [`BATCH_TRIES`] decided at once on the array kernel's
    /// SIMD lanes (`part`: the problem's polygon and center); the grasp and its epsilon are made
    /// only for the placements with closure.
    fn reject_in_batches(&mut self, part: &Part, rng: &mut impl Rng) -> Chunk {
        let p = self.problem;
        let k = p.hand().fingers();
        let frictional: Vec<bool> = p
            .hand()
            .models()
            .iter()
            .map(|m| m.is_frictional())
            .collect();
        let mu: Vec<f64> = p
            .hand()
            .models()
            .iter()
            .map(|m| m.mu().unwrap_or(0.0))
            .collect();
        let (mut edges, mut s) = (
            Vec::with_capacity(BATCH_TRIES * k),
            Vec::with_capacity(BATCH_TRIES * k),
        );
        let mut ordinals = Vec::with_capacity(BATCH_TRIES);
        let mut status = [0i8; BATCH_TRIES];
        let mut samples = Vec::with_capacity(CHUNK_SAMPLES);
        let (mut total, mut last) = (0u64, 0u64);
        while samples.len() < CHUNK_SAMPLES && total < CHUNK_TRIES {
            edges.clear();
            s.clear();
            ordinals.clear();
            while ordinals.len() < BATCH_TRIES && total < CHUNK_TRIES {
                total += 1;
                if self.draw_fingers(rng, k).is_some() {
                    for &(e, t) in &self.places {
                        edges.push(e as i64);
                        s.push(t);
                    }
                    ordinals.push(total);
                }
            }
            let n = ordinals.len();
            let columns = Columns {
                contacts: k,
                edges: &edges,
                s: &s,
                frictional: Cells {
                    data: &frictional,
                    per_row: false,
                    per_contact: true,
                },
                mu: Cells {
                    data: &mu,
                    per_row: false,
                    per_contact: true,
                },
            };
            let answers = Answers {
                status: &mut status[..n],
                epsilon: None,
                critical_mu: None,
            };
            if check_columns(part, &columns, answers).is_err() {
                // Not for places drawn on the polygon's edges; the grasps themselves decide.
                for (i, v) in status[..n].iter_mut().enumerate() {
                    let places: Vec<(usize, f64)> = (0..k)
                        .map(|j| (edges[i * k + j] as usize, s[i * k + j]))
                        .collect();
                    *v = p.grasp(&places).map_or(0, |g| {
                        polygrasp_closure::part::status_code(hull::verdict(&g, HULL_TOL))
                    });
                }
            }
            for (i, &ordinal) in ordinals.iter().enumerate() {
                if status[i] != 1 {
                    continue;
                }
                self.places.clear();
                self.places
                    .extend((0..k).map(|j| (edges[i * k + j] as usize, s[i * k + j])));
                let Some(sample) = p.grasp(&self.places).and_then(|g| self.keep(&g)) else {
                    continue;
                };
                samples.push((sample, ordinal - last));
                last = ordinal;
                if samples.len() == CHUNK_SAMPLES {
                    // The tries after this one were never made, as far as the output goes.
                    return Chunk {
                        samples,
                        tail_tries: 0,
                    };
                }
            }
        }
        Chunk {
            samples,
            tail_tries: total - last,
        }
    }

    /// One sweep try: an accepted placement, or `None` when the try is rejected.
    pub fn try_once(&mut self, rng: &mut impl Rng) -> Option<Sample> {
        if self.edge_angles.is_empty() {
            self.make_edge_angles();
        }
        let p = self.problem;
        let k = p.hand().fingers();
        self.draw_fingers(rng, k - 1)?;
        let last = k - 1;
        let domain = p.domain(last);
        let v = uniform(rng) * p.domain_length(last);
        self.places.push((domain[0], 0.5));
        let base = p.grasp(&self.places)?;
        let model = p.hand().models()[last];
        // The force directions of the fixed fingers, for the cheap necessary condition below.
        self.angles.clear();
        for c in &base.contacts()[..last] {
            let (forces, n) = c.primitive_forces();
            self.angles
                .extend(forces[..n].iter().map(|f| f.y.atan2(f.x)));
        }
        let mut walked = 0.0;
        for &e in domain {
            let length = p.polygon().edges()[e].length;
            if !self.may_span(e) {
                // No closure anywhere on this edge: its set is empty, exactly.
                continue;
            }
            let mut g = base
                .with_contact(
                    p.polygon(),
                    last,
                    &Contact {
                        edge: e,
                        s: 0.5,
                        model,
                    },
                )
                .ok()?;
            let feasible = self.feasible_on(&mut g, e);
            let arc = set::measure(&feasible) * length;
            if v < walked + arc {
                let s = set::point_at(&feasible, (v - walked) / length);
                return self.confirm(&mut g, s);
            }
            walked += arc;
        }
        None
    }

    /// Finger `k`'s feasible set on edge `e`, the others at their places: its closure set, where
    /// its disc is clear, away from the other fingers.
    fn feasible_on(&mut self, g: &mut Grasp, e: usize) -> Vec<Interval> {
        let reach = self.problem.reach();
        let last = self.places.len() - 1;
        let closure = self.sweeper.closure_set(g, last).intervals;
        let mut feasible = set::intersect(&closure, reach.allowed(e));
        if reach.constrains_pairs() {
            for &(oe, os) in &self.places[..last] {
                feasible = set::subtract(&feasible, &reach.excluded_by(e, oe, os));
            }
        }
        feasible
    }

    /// The placement with finger `k` at `s` of its edge, confirmed by the exact test and the
    /// required epsilon.
    fn confirm(&mut self, g: &mut Grasp, s: f64) -> Option<Sample> {
        if !(s > 0.0 && s < 1.0) {
            return None;
        }
        let last = self.places.len() - 1;
        g.move_contact(last, s);
        if hull::verdict(g, HULL_TOL) != Verdict::Closure {
            return None;
        }
        self.places[last] = (g.contacts()[last].edge, s);
        self.keep(g)
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Sample {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = serializer.serialize_struct("Sample", 2)?;
        st.serialize_field("contacts", &crate::ContactsJson(&self.contacts))?;
        st.serialize_field("epsilon", &self.epsilon)?;
        st.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Hand;
    use polygrasp_geometry::Polygon;

    /// The force-direction test skips only edges whose exact closure set is empty.
    #[test]
    fn the_half_turn_test_never_skips_an_edge_with_closure() {
        let l = Polygon::from_coords(&[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ])
        .unwrap();
        let (mut skipped, mut kept) = (0, 0);
        for letters in ["FFF", "FNN", "NNF", "FF", "NNNF"] {
            let problem = Problem::new(l.clone(), None, Hand::parse(letters, Some(0.3)).unwrap());
            let mut sampler = Sampler::new(&problem);
            sampler.make_edge_angles();
            let mut rng = ChaCha8Rng::seed_from_u64(3);
            let k = problem.hand().fingers();
            for _ in 0..400 {
                let places: Vec<(usize, f64)> = (0..k)
                    .map(|_| {
                        (
                            (rng.next_u64() % 6) as usize,
                            0.05 + 0.9 * uniform(&mut rng),
                        )
                    })
                    .collect();
                let base = problem.grasp(&places).unwrap();
                sampler.angles.clear();
                for c in &base.contacts()[..k - 1] {
                    let (forces, n) = c.primitive_forces();
                    sampler
                        .angles
                        .extend(forces[..n].iter().map(|f| f.y.atan2(f.x)));
                }
                for e in 0..6 {
                    let model = problem.hand().models()[k - 1];
                    let mut g = base
                        .with_contact(
                            &l,
                            k - 1,
                            &Contact {
                                edge: e,
                                s: 0.5,
                                model,
                            },
                        )
                        .unwrap();
                    let set = Sweeper::new().closure_set(&mut g, k - 1);
                    if sampler.may_span(e) {
                        kept += 1;
                    } else {
                        skipped += 1;
                        assert!(
                            set.intervals.is_empty(),
                            "{letters} {places:?} edge {e}: {set:?}"
                        );
                    }
                }
            }
        }
        assert!(skipped > 1000 && kept > 1000, "{skipped} {kept}");
    }
}
