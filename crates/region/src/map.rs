//! Feasibility maps: finger 1 fixed, finger 2 over edge J (rows), finger 3 over edge K, each
//! row's closure set computed exactly as intervals; and the atlas over the edge triples of a
//! polygon.

use crate::reach::Reach;
use crate::set::{self, WHOLE};
use crate::sweep::{ClosureSet, Sweeper};
use crate::{Interval, RegionError};
use polygrasp_closure::epsilon::epsilon_l1;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::{Point, Polygon};
use rayon::prelude::*;

/// The most rows (or atlas grid cells per side) a map accepts.
pub const MAX_RESOLUTION: usize = 100_000;

/// The most cells an atlas computes (edge triples times cells per panel): each is one exact
/// sweep and 8 bytes, so this bounds an atlas to about 20 seconds on one core and 160 MB.
pub const MAX_ATLAS_CELLS: u128 = 20_000_000;

/// One row of a map: finger 2 at `s2`, finger 3's exact closure set on its edge.
#[derive(Debug, Clone, PartialEq)]
pub struct MapRow {
    /// Finger 2's edge parameter (the row's center).
    pub s2: f64,
    /// Finger 3's closure set.
    pub set: ClosureSet,
    /// For each interval, L1 epsilon at the centers of `shade` equal cells across it.
    pub epsilon: Vec<Vec<f64>>,
    /// Pieces of finger 3's edge out of the fingers' reach in this row (all of it when finger 2
    /// itself cannot be at `s2`); empty for point fingers. `set` leaves them out.
    pub blocked: Vec<Interval>,
}

/// A feasibility map over fingers 2 and 3 for a fixed finger 1.
#[derive(Debug, Clone, PartialEq)]
pub struct FeasibilityMap {
    /// The edges of fingers 1, 2 and 3.
    pub edges: [usize; 3],
    /// The models of fingers 1, 2 and 3.
    pub models: [ContactModel; 3],
    /// Finger 1's parameter.
    pub s1: f64,
    /// The rows, `s2` increasing.
    pub rows: Vec<MapRow>,
    /// The fraction of the `(s2, s3)` square with closure (rows as equal strips, `s3` exact).
    pub fraction: f64,
    /// The largest epsilon sampled.
    pub max_epsilon: f64,
}

fn check_resolution(n: usize, what: &'static str) -> Result<(), RegionError> {
    if n == 0 || n > MAX_RESOLUTION {
        return Err(RegionError::Resolution {
            what,
            value: n,
            max: MAX_RESOLUTION,
        });
    }
    Ok(())
}

/// Builds the grasp with fingers 2 and 3 moved to edges `j` and `k` (keeping their models).
fn on_edges(polygon: &Polygon, grasp: &Grasp, j: usize, k: usize) -> Result<Grasp, RegionError> {
    let c = grasp.contacts();
    let g = grasp.with_contact(
        polygon,
        1,
        &Contact {
            edge: j,
            s: 0.5,
            model: c[1].model,
        },
    )?;
    Ok(g.with_contact(
        polygon,
        2,
        &Contact {
            edge: k,
            s: 0.5,
            model: c[2].model,
        },
    )?)
}

/// The feasibility map of a three-contact grasp over fingers 2 (edge `j`, `rows` rows) and 3
/// (edge `k`, exact), finger 1 fixed; epsilon sampled at `shade` cells per interval for shading.
/// `progress` is called with the number of rows done (from the worker threads).
pub fn feasibility_map(
    polygon: &Polygon,
    grasp: &Grasp,
    edges: (usize, usize),
    rows: usize,
    shade: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<FeasibilityMap, RegionError> {
    feasibility_map_within(polygon, grasp, edges, rows, shade, None, progress)
}

/// [`feasibility_map`] for fingers with a size: each row's set is cut to the places finger 3
/// can reach (its disc clear of the object and of fingers 1 and 2, its contact spaced from
/// theirs: exact intervals, [`Reach`]), a row where finger 2 itself cannot be is empty, and the
/// places cut are kept in each row's `blocked`, to be drawn as such.
pub fn feasibility_map_within(
    polygon: &Polygon,
    grasp: &Grasp,
    (j, k): (usize, usize),
    rows: usize,
    shade: usize,
    reach: Option<&Reach>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<FeasibilityMap, RegionError> {
    check_resolution(rows, "--resolution")?;
    if grasp.contacts().len() != 3 {
        return Err(RegionError::NotThreeContacts {
            found: grasp.contacts().len(),
        });
    }
    let base = on_edges(polygon, grasp, j, k)?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let out: Vec<MapRow> = (0..rows)
        .into_par_iter()
        .map_init(
            || (Sweeper::new(), base.clone()),
            |(sweeper, g), i| {
                let s2 = (i as f64 + 0.5) / rows as f64;
                g.move_contact(1, s2);
                let mut set = sweeper.closure_set(g, 2);
                let mut blocked = Vec::new();
                if let Some(reach) = reach {
                    let c = g.contacts();
                    let (first, second) = ((c[0].edge, c[0].s), (j, s2));
                    let free = if reach.is_clear(first.0, first.1)
                        && reach.is_clear(j, s2)
                        && reach.pair_ok(first, second)
                    {
                        let cut = set::subtract(
                            reach.allowed(k),
                            &reach.excluded_by(k, first.0, first.1),
                        );
                        set::subtract(&cut, &reach.excluded_by(k, j, s2))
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
                                    2,
                                    iv.lo + (c as f64 + 0.5) / shade as f64 * iv.width(),
                                );
                                epsilon_l1(g)
                            })
                            .collect()
                    })
                    .collect();
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if n % 64 == 0 || n == rows {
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
        .fold(0.0f64, |a, &b| a.max(b));
    let c = grasp.contacts();
    Ok(FeasibilityMap {
        edges: [c[0].edge, j, k],
        models: [c[0].model, c[1].model, c[2].model],
        s1: c[0].s,
        rows: out,
        fraction,
        max_epsilon,
    })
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

/// One panel of an atlas: fingers on edges `edges`, the measure of finger 3's closure set at each
/// cell center of a `grid x grid` grid over `(s1, s2)`.
#[derive(Debug, Clone, PartialEq)]
pub struct AtlasPanel {
    /// The edges of fingers 1, 2, 3.
    pub edges: [usize; 3],
    /// Row-major (`s2` rows, `s1` columns) measures in `[0, 1]`.
    pub cells: Vec<f64>,
    /// The fraction of the `(s1, s2, s3)` cube with closure.
    pub fraction: f64,
}

/// Closure fractions over every triple of distinct edges.
#[derive(Debug, Clone, PartialEq)]
pub struct Atlas {
    /// Cells per side of each panel.
    pub grid: usize,
    /// The models of fingers 1, 2, 3.
    pub models: [ContactModel; 3],
    /// One panel per triple `i < j < k`, in lexicographic order.
    pub panels: Vec<AtlasPanel>,
}

/// The atlas of a polygon: for every triple of distinct edges `i < j < k` (fingers 1, 2, 3), the
/// fraction of the `(s1, s2, s3)` cube with closure, fingers 1 and 2 on a `grid x grid` grid of
/// cell centers and finger 3 exact. `progress` is called with the number of panels done.
pub fn atlas(
    polygon: &Polygon,
    center: Option<Point>,
    models: [ContactModel; 3],
    grid: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Atlas, RegionError> {
    check_resolution(grid, "--resolution")?;
    // The work, estimated before anything is allocated.
    let n = polygon.num_edges() as u128;
    let count = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let cells = count * (grid as u128) * (grid as u128);
    if cells > MAX_ATLAS_CELLS {
        return Err(RegionError::TooLarge {
            message: format!(
                "--atlas: {count} edge triples of {grid} x {grid} cells are {cells} exact sweeps, more than {MAX_ATLAS_CELLS}: lower --resolution, or map one triple with --edges"
            ),
        });
    }
    let triples = edge_triples(polygon.num_edges());
    let done = std::sync::atomic::AtomicUsize::new(0);
    let cells_of = |edges: [usize; 3]| -> Result<Vec<f64>, RegionError> {
        let contacts: Vec<Contact> = (0..3)
            .map(|f| Contact {
                edge: edges[f],
                s: 0.5,
                model: models[f],
            })
            .collect();
        let base = Grasp::new(polygon, center, &contacts)?;
        Ok((0..grid * grid)
            .into_par_iter()
            .map_init(
                || (Sweeper::new(), base.clone()),
                |(sweeper, g), cell| {
                    let (row, col) = (cell / grid, cell % grid);
                    g.move_contact(0, (col as f64 + 0.5) / grid as f64);
                    g.move_contact(1, (row as f64 + 0.5) / grid as f64);
                    sweeper.closure_set(g, 2).measure()
                },
            )
            .collect())
    };
    let panels = triples
        .into_iter()
        .map(|edges| {
            let cells = cells_of(edges)?;
            let fraction = cells.iter().fold(0.0, |acc, c| acc + c) / cells.len() as f64;
            progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
            Ok(AtlasPanel {
                edges,
                cells,
                fraction,
            })
        })
        .collect::<Result<Vec<_>, RegionError>>()?;
    Ok(Atlas {
        grid,
        models,
        panels,
    })
}
