//! Feasibility maps: two fingers mapped, one over edge J (rows), the other over edge K, each
//! row's closure set computed exactly as intervals, every other finger fixed (of a three-finger
//! grasp, fingers 2 and 3 by default, finger 1 fixed); the atlas over a polygon's feature
//! triples is in [`crate::atlas`], re-exported here.

use crate::reach::Reach;
use crate::set::{self, WHOLE};
use crate::sweep::{ClosureSet, Sweeper};
use crate::{Interval, RegionError};
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::Polygon;
use rayon::prelude::*;

/// The most rows (or atlas grid cells per side) a map accepts.
pub const MAX_RESOLUTION: usize = 100_000;

pub use crate::atlas::{atlas, Atlas, AtlasOptions, AtlasPanel, MAX_ATLAS_CELLS, MAX_ATLAS_SWEEPS};

/// One row of a map: the first mapped finger (finger 2 by default) at `s2`, the second's exact
/// closure set on its edge.
#[derive(Debug, Clone, PartialEq)]
pub struct MapRow {
    /// The first mapped finger's edge parameter (the row's center).
    pub s2: f64,
    /// The second mapped finger's closure set.
    pub set: ClosureSet,
    /// For each interval, L1 epsilon at the centers of `shade` equal cells across it.
    pub epsilon: Vec<Vec<f64>>,
    /// Pieces of the second mapped finger's edge out of the fingers' reach in this row (all of it
    /// when the first cannot be at `s2`); empty for point fingers. `set` leaves them out.
    pub blocked: Vec<Interval>,
}

/// A feasibility map over two fingers, the others fixed.
#[derive(Debug, Clone, PartialEq)]
pub struct FeasibilityMap {
    /// Every finger's edge, finger 1 first (the mapped fingers' are the mapped edges).
    pub edges: Vec<usize>,
    /// Every finger's model.
    pub models: Vec<ContactModel>,
    /// Every finger's parameter (the mapped fingers' are meaningless: they vary).
    pub s: Vec<f64>,
    /// The mapped fingers, from 0: rows over the first, the second exact.
    pub fingers: (usize, usize),
    /// The grasp the map was made from, as a point of it: the mapped fingers' `(s, s)` when
    /// they are on the mapped edges (else `None`: the map is of other edges).
    pub own: Option<(f64, f64)>,
    /// The rows, `s2` increasing.
    pub rows: Vec<MapRow>,
    /// The fraction of the `(s2, s3)` square with closure (rows as equal strips, `s3` exact).
    pub fraction: f64,
    /// The largest epsilon sampled.
    pub max_epsilon: f64,
}

pub(crate) fn check_resolution(n: usize, what: &'static str) -> Result<(), RegionError> {
    if n == 0 || n > MAX_RESOLUTION {
        return Err(RegionError::Resolution {
            what,
            value: n,
            max: MAX_RESOLUTION,
        });
    }
    Ok(())
}

/// Builds the grasp with fingers `a` and `b` moved to edges `j` and `k` (keeping their models).
fn on_edges(
    polygon: &Polygon,
    grasp: &Grasp,
    (a, b): (usize, usize),
    (j, k): (usize, usize),
) -> Result<Grasp, RegionError> {
    let c = grasp.contacts();
    let g = grasp.with_contact(
        polygon,
        a,
        &Contact {
            edge: j,
            s: 0.5,
            model: c[a].model,
        },
    )?;
    Ok(g.with_contact(
        polygon,
        b,
        &Contact {
            edge: k,
            s: 0.5,
            model: c[b].model,
        },
    )?)
}

/// What a feasibility map covers and how finely: the options of [`feasibility_map`]. The
/// default is the command line's: fingers 2 and 3 (indices `(1, 2)`) on the edges the grasp
/// puts them, 200 rows, 8 epsilon samples per interval, point fingers, no progress report.
#[derive(Clone, Copy)]
pub struct MapOptions<'a> {
    /// The two mapped fingers, indices from 0: rows over the first, the second exact.
    pub fingers: (usize, usize),
    /// Their edges `(j, k)`; `None`: where the grasp puts them.
    pub edges: Option<(usize, usize)>,
    /// Rows of the map (positions of the first finger, at cell centers).
    pub rows: usize,
    /// Epsilon samples per interval, for shading.
    pub shade: usize,
    /// Fingers with a size: the second finger's set is cut to the places its disc reaches.
    pub reach: Option<&'a Reach>,
    /// Called with the number of rows done (from the worker threads).
    pub progress: Option<&'a (dyn Fn(usize) + Sync)>,
}

impl Default for MapOptions<'_> {
    fn default() -> Self {
        MapOptions {
            fingers: (1, 2),
            edges: None,
            rows: 200,
            shade: 8,
            reach: None,
            progress: None,
        }
    }
}

/// The feasibility map of a grasp of two or more fingers over two of them, every other finger
/// fixed where the grasp puts it ([`MapOptions`]): one row per position of the first finger,
/// and in each row the exact set of the second finger's places with closure (the determinants
/// are affine in its `s` whatever the number of fingers). With a [`Reach`], the second finger's
/// set is cut to the places its disc reaches clear of the object and of every other finger (a
/// row where the first or a fixed finger cannot be, or two of them overlap, is empty), the
/// places cut kept in `blocked`.
///
/// ```
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::map::{feasibility_map, MapOptions};
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let contacts = [Contact::frictional(0, 0.5, 0.5), Contact::frictional(1, 0.5, 0.5), Contact::frictional(2, 0.5, 0.5)];
/// let grasp = Grasp::new(&square, None, &contacts).unwrap();
/// let map = feasibility_map(&square, &grasp, &MapOptions { rows: 10, ..MapOptions::default() }).unwrap();
/// assert_eq!(map.rows.len(), 10);
/// assert!(map.fraction > 0.0);
/// ```
pub fn feasibility_map(
    polygon: &Polygon,
    grasp: &Grasp,
    options: &MapOptions,
) -> Result<FeasibilityMap, RegionError> {
    let (a, b) = options.fingers;
    // A finger out of range is refused by `map_of`, whatever edge stands in for it here.
    let edge_of = |f: usize| grasp.contacts().get(f).map_or(0, |c| c.edge);
    let edges = options.edges.unwrap_or((edge_of(a), edge_of(b)));
    map_of(
        polygon,
        grasp,
        (a, b),
        edges,
        options.rows,
        options.shade,
        options.reach,
        options.progress.unwrap_or(&|_| {}),
    )
}

#[allow(clippy::too_many_arguments)]
fn map_of(
    polygon: &Polygon,
    grasp: &Grasp,
    (a, b): (usize, usize),
    (j, k): (usize, usize),
    rows: usize,
    shade: usize,
    reach: Option<&Reach>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<FeasibilityMap, RegionError> {
    check_resolution(rows, "--resolution")?;
    let count = grasp.contacts().len();
    if count < 2 {
        return Err(RegionError::TooFewContacts { found: count });
    }
    for f in [a, b] {
        if f >= count {
            return Err(RegionError::FingerOutOfRange { finger: f, count });
        }
    }
    if a == b {
        return Err(RegionError::SameFinger { finger: a });
    }
    let base = on_edges(polygon, grasp, (a, b), (j, k))?;
    let fixed: Vec<(usize, f64)> = base
        .contacts()
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != a && i != b)
        .map(|(_, c)| (c.edge, c.s))
        .collect();
    // Whether the fixed fingers can be where they are, clear of each other.
    let fixed_ok = reach.is_none_or(|reach| {
        fixed.iter().all(|&(e, s)| reach.is_clear(e, s))
            && fixed
                .iter()
                .enumerate()
                .all(|(i, &p)| fixed[i + 1..].iter().all(|&q| reach.pair_ok(p, q)))
    });
    let done = std::sync::atomic::AtomicUsize::new(0);
    let out: Vec<MapRow> = (0..rows)
        .into_par_iter()
        .map_init(
            || (Sweeper::new(), base.clone()),
            |(sweeper, g), i| {
                let s2 = (i as f64 + 0.5) / rows as f64;
                if crate::interrupt::stop_requested() {
                    // (The map is discarded below: a row of nothing stands in.)
                    return MapRow {
                        s2,
                        set: ClosureSet::default(),
                        epsilon: Vec::new(),
                        blocked: Vec::new(),
                    };
                }
                g.move_contact(a, s2);
                let mut set = sweeper.closure_set(g, b);
                let mut blocked = Vec::new();
                if let Some(reach) = reach {
                    let first = (j, s2);
                    let free = if fixed_ok
                        && reach.is_clear(j, s2)
                        && fixed.iter().all(|&p| reach.pair_ok(p, first))
                    {
                        let mut free =
                            set::subtract(reach.allowed(k), &reach.excluded_by(k, j, s2));
                        for &(e, s) in &fixed {
                            free = set::subtract(&free, &reach.excluded_by(k, e, s));
                        }
                        free
                    } else {
                        Vec::new()
                    };
                    blocked = set::subtract(&[WHOLE], &free);
                    set.intervals = set::intersect(&set.intervals, &free);
                    set.undecided = set::intersect(&set.undecided, &free);
                }
                let epsilon = set
                    .intervals
                    .iter()
                    .map(|iv| {
                        (0..shade)
                            .map(|c| {
                                g.move_contact(
                                    b,
                                    iv.lo + (c as f64 + 0.5) / shade as f64 * iv.width(),
                                );
                                epsilon_l1(g)
                            })
                            .collect()
                    })
                    .collect();
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if n.is_multiple_of(64) || n == rows {
                    progress(n);
                }
                MapRow {
                    s2,
                    set,
                    epsilon,
                    blocked,
                }
            },
        )
        .collect();
    let fraction = out.iter().fold(0.0, |acc, r| acc + r.set.measure()) / rows as f64;
    let max_epsilon = out
        .iter()
        .flat_map(|r| r.epsilon.iter().flatten())
        .fold(0.0f64, |acc, &e| acc.max(e));
    let c = base.contacts();
    if crate::interrupt::stop_requested() {
        return Err(RegionError::Stopped);
    }
    Ok(FeasibilityMap {
        edges: c.iter().map(|c| c.edge).collect(),
        models: c.iter().map(|c| c.model).collect(),
        s: grasp.contacts().iter().map(|c| c.s).collect(),
        fingers: (a, b),
        own: {
            let g = grasp.contacts();
            (g[a].edge == j && g[b].edge == k).then_some((g[a].s, g[b].s))
        },
        rows: out,
        fraction,
        max_epsilon,
    })
}

/// Every `K` distinct edges of an `n`-gon in increasing order (`C(n, K)` tuples), in
/// lexicographic order.
pub fn edge_tuples<const K: usize>(n: usize) -> Vec<[usize; K]> {
    let mut out = Vec::new();
    if K == 0 || K > n {
        return out;
    }
    let mut t: [usize; K] = std::array::from_fn(|i| i);
    loop {
        out.push(t);
        // The last place that can still move up, then every place after it just above it.
        let Some(i) = (0..K).rev().find(|&i| t[i] < n - K + i) else {
            return out;
        };
        t[i] += 1;
        for j in i + 1..K {
            t[j] = t[j - 1] + 1;
        }
    }
}

/// The number of `k`-element subsets of `n` things, saturating.
pub fn choose(n: usize, k: usize) -> usize {
    if k > n {
        return 0;
    }
    let k = k.min(n - k);
    (0..k).fold(1usize, |acc, i| acc.saturating_mul(n - i) / (i + 1))
}

/// Every triple of distinct edges `i < j < k` of an `n`-gon, in lexicographic order.
pub fn edge_triples(n: usize) -> Vec<[usize; 3]> {
    let mut triples = Vec::with_capacity(n * n.saturating_sub(1) * n.saturating_sub(2) / 6);
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                triples.push([i, j, k]);
            }
        }
    }
    triples
}
