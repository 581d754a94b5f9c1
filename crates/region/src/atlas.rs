//! The atlas of a polygon: for every triple of *features* (runs of consecutive edges,
//! [`crate::features`]; on the paper's polygons one per edge), two fingers on one feature among
//! them (two fingers on one long side, the grasp a person would use on a bar; not all three,
//! which cannot hold on one side), the fraction of grasps with closure, fingers 1 and 2 on a
//! grid along their features and finger 3 exact along its own.
//!
//! Finger `f` on feature `F_f` is placed by arc-length fraction `t_f` in `[0, 1]` along it
//! ([`Feature::place`]). A panel's cell at `(t1, t2)` holds the measure of finger 3's closure set
//! along `F_3`: on each edge of `F_3` the exact closure set of the sweep (the determinants are
//! affine in its `s`), weighted by the edge's share of the feature's length. When every feature
//! is one edge, `t` is `s` and this is the atlas of every edge triple, as before. The panel's
//! fraction is the mean of its cells: the closure fraction of the `(t1, t2, t3)` cube.

use crate::features::{features_at, Feature, COARSE, DEFAULT_FEATURE_ANGLE};
use crate::map::{check_resolution, choose};
use crate::sweep::Sweeper;
use crate::RegionError;
use polygrasp_closure::{Contact, ContactModel, Grasp};
use polygrasp_geometry::{Point, Polygon};
use rayon::prelude::*;

/// The most cells an atlas keeps (panels times cells per panel, 8 bytes each: 160 MB).
pub const MAX_ATLAS_CELLS: u128 = 20_000_000;
/// The most exact sweeps an atlas makes (cells times the edges of finger 3's feature): about
/// half a microsecond each, so about a minute on one core.
pub const MAX_ATLAS_SWEEPS: u128 = 100_000_000;
/// The default grid when the default can be afforded; else the largest power of two down to
/// [`MIN_DEFAULT_GRID`] within [`DEFAULT_SWEEPS`].
pub const DEFAULT_GRID: usize = 64;
/// See [`DEFAULT_GRID`].
pub const MIN_DEFAULT_GRID: usize = 8;
/// The coarsest outline the default features are read on, as a share of the diagonal.
pub const MAX_COARSE: f64 = 0.08;
/// The most features the default angle is raised to stay within.
pub const MAX_DEFAULT_FEATURES: usize = 40;
/// The sweeps a default grid is chosen to stay within (a few seconds).
pub const DEFAULT_SWEEPS: u128 = 20_000_000;

/// One panel of an atlas: fingers on features `features`, the measure of finger 3's closure set
/// at each cell center of a `grid x grid` grid over `(t1, t2)`.
#[derive(Debug, Clone, PartialEq)]
pub struct AtlasPanel {
    /// The features of fingers 1, 2, 3 (indices into [`Atlas::features`]).
    pub features: [usize; 3],
    /// The first edge of each (the edges themselves when every feature is one edge).
    pub edges: [usize; 3],
    /// Row-major (`t2` rows, `t1` columns) measures in `[0, 1]`.
    pub cells: Vec<f64>,
    /// The fraction of the `(t1, t2, t3)` cube with closure.
    pub fraction: f64,
}

/// Closure fractions over every triple of features `a <= b <= c`, not all one.
#[derive(Debug, Clone, PartialEq)]
pub struct Atlas {
    /// Cells per side of each panel.
    pub grid: usize,
    /// The models of fingers 1, 2, 3.
    pub models: [ContactModel; 3],
    /// The angle the features were cut at, in degrees (the default may have been raised).
    pub feature_angle: f64,
    /// The coarse outline's tolerance the features were read on, as a share of the bounding
    /// diagonal ([`COARSE`], or coarser for a wiggly outline).
    pub coarse: f64,
    /// The features, in order along the boundary.
    pub features: Vec<Feature>,
    /// One panel per triple of features `a <= b <= c` (not `a = c`), in lexicographic order.
    pub panels: Vec<AtlasPanel>,
}

impl Atlas {
    /// Whether every feature is one edge (the atlas of every edge triple).
    pub fn per_edge(&self) -> bool {
        self.features.iter().all(|f| f.edges.len() == 1)
    }
}

/// What [`atlas`] computes besides the models: the center moments are taken about, the grid,
/// the feature angle and a progress callback.
#[derive(Clone, Copy, Default)]
pub struct AtlasOptions<'a> {
    /// The center moments are taken about; `None`: the polygon's centroid.
    pub center: Option<Point>,
    /// Cells per side of each panel (fingers 1 and 2 at cell centers); `None`: [`DEFAULT_GRID`]
    /// or less, as the work allows.
    pub grid: Option<usize>,
    /// Features are cut where the normal turns this much, in degrees (more than 0, less than
    /// 180); `None`: [`DEFAULT_FEATURE_ANGLE`], raised by a quarter at a time while the work is
    /// too large or the features more than [`MAX_DEFAULT_FEATURES`].
    pub feature_angle: Option<f64>,
    /// Called with the number of panels done.
    pub progress: Option<&'a (dyn Fn(usize) + Sync)>,
}

/// The atlas of a polygon over its features (see the module's doc). The work (cells kept and
/// sweeps made) is estimated and refused before anything is allocated when it is too large;
/// without a grid the largest that fits is taken.
///
/// ```
/// use polygrasp_closure::ContactModel;
/// use polygrasp_geometry::Polygon;
/// use polygrasp_region::map::{atlas, AtlasOptions};
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let f = ContactModel::Frictional { mu: 0.5 };
/// let options = AtlasOptions { grid: Some(8), ..AtlasOptions::default() };
/// let a = atlas(&square, [f, f, f], &options).unwrap();
/// // Every corner is sharp: a feature per edge; the triples of a square's edges, two fingers on
/// // one edge among them (16 = C(6, 3) - 4).
/// assert!(a.per_edge());
/// let triples: Vec<[usize; 3]> = a.panels.iter().map(|p| p.edges).collect();
/// assert_eq!(triples.len(), 16);
/// assert_eq!(&triples[..4], [[0, 0, 1], [0, 0, 2], [0, 0, 3], [0, 1, 1]]);
/// // A quarter turn carries edges 0, 1, 2 to 1, 2, 3, finger by finger, `s` kept.
/// let at = |t: [usize; 3]| a.panels[triples.iter().position(|&x| x == t).unwrap()].fraction;
/// assert!((at([0, 1, 2]) - at([1, 2, 3])).abs() < 1e-12);
/// // Two fingers on the bottom and one on the top hold, about as often as one and two (a half
/// // turn and a relabelling of the fingers; equal but for the grid of fingers 1 and 2).
/// assert!(at([0, 0, 2]) > 0.1 && (at([0, 0, 2]) - at([0, 2, 2])).abs() < 0.05);
/// // Two fingers on one side and one on the next never hold (all push into one quadrant).
/// assert_eq!(at([0, 0, 1]), 0.0);
/// ```
pub fn atlas(
    polygon: &Polygon,
    models: [ContactModel; 3],
    options: &AtlasOptions,
) -> Result<Atlas, RegionError> {
    let AtlasOptions {
        center,
        grid,
        feature_angle,
        progress,
    } = *options;
    if let Some(angle) = feature_angle {
        if !(angle > 0.0 && angle < 180.0) {
            return Err(RegionError::TooLarge {
                message: format!(
                    "--feature-angle {angle}: must be more than 0 and less than 180 degrees"
                ),
            });
        }
    }
    if let Some(g) = grid {
        check_resolution(g, "--resolution")?;
    }
    // Without an angle, the default; while the work is too large or the features more than
    // MAX_DEFAULT_FEATURES (a wiggly coastline has a hundred), the coarse outline is made coarser
    // (doubled up to MAX_COARSE), then the angle raised by a quarter at a time.
    let mut angle = feature_angle.unwrap_or(DEFAULT_FEATURE_ANGLE);
    let mut coarse = COARSE;
    let (features, grid, triples, cells, sweeps) = loop {
        let plan = work(polygon, angle, coarse, grid);
        let (ref f, _, _, cells, sweeps) = plan;
        let fits = cells <= MAX_ATLAS_CELLS
            && sweeps <= MAX_ATLAS_SWEEPS
            && f.len() <= MAX_DEFAULT_FEATURES;
        // Ten features or fewer are not made fewer: the grid is then what is too large.
        if fits || feature_angle.is_some() || f.len() <= 10 || angle * 1.25 >= 180.0 {
            break plan;
        }
        if coarse * 2.0 <= MAX_COARSE {
            coarse *= 2.0;
        } else {
            angle *= 1.25;
        }
    };
    let m = features.len();
    if cells > MAX_ATLAS_CELLS || sweeps > MAX_ATLAS_SWEEPS {
        return Err(RegionError::TooLarge {
            message: format!(
                "--atlas: {m} features at {angle} degrees make {triples} {} of {grid} x {grid} cells, {cells} cells and {sweeps} exact sweeps, more than {MAX_ATLAS_CELLS} cells or {MAX_ATLAS_SWEEPS} sweeps: raise --feature-angle, lower --resolution, or map one triple with --edges",
                if triples == 1 { "triple" } else { "triples" }
            ),
        });
    }
    let c = center.unwrap_or_else(|| polygon.centroid());
    let rho = polygon.max_radius(&c);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let cells_of = |ids: [usize; 3]| -> Result<Vec<f64>, RegionError> {
        let [f1, f2, f3] = ids.map(|i| &features[i]);
        (0..grid * grid)
            .into_par_iter()
            .map_init(Sweeper::pieces_only, |sweeper, cell| {
                if crate::interrupt::stop_requested() {
                    return Err(RegionError::Stopped);
                }
                let (row, col) = (cell / grid, cell % grid);
                let p1 = f1.place(polygon, (col as f64 + 0.5) / grid as f64);
                let p2 = f2.place(polygon, (row as f64 + 0.5) / grid as f64);
                let mut measure = 0.0;
                for &e in &f3.edges {
                    let contacts = [
                        Contact {
                            edge: p1.0,
                            s: p1.1,
                            model: models[0],
                        },
                        Contact {
                            edge: p2.0,
                            s: p2.1,
                            model: models[1],
                        },
                        Contact {
                            edge: e,
                            s: 0.5,
                            model: models[2],
                        },
                    ];
                    let mut g = Grasp::in_frame(polygon, c, rho, &contacts)?;
                    let share = polygon.edges()[e].length / f3.length;
                    measure += share * sweeper.closure_set(&mut g, 2).measure();
                }
                Ok(measure.min(1.0))
            })
            .collect()
    };
    let mut panels = Vec::with_capacity(triples as usize);
    for a in 0..m {
        for b in a..m {
            for k in b.max(a + 1)..m {
                let ids = [a, b, k];
                let cells = cells_of(ids)?;
                let fraction = cells.iter().fold(0.0, |acc, c| acc + c) / cells.len() as f64;
                let finished = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if let Some(report) = progress {
                    report(finished);
                }
                panels.push(AtlasPanel {
                    features: ids,
                    edges: ids.map(|i| features[i].edges[0]),
                    cells,
                    fraction,
                });
            }
        }
    }
    Ok(Atlas {
        grid,
        models,
        feature_angle: angle,
        coarse,
        features,
        panels,
    })
}

/// The features at `angle` (on the coarse outline to within `coarse` of the diagonal), the grid (given, else [`DEFAULT_GRID`] halved down to
/// [`MIN_DEFAULT_GRID`] while the work exceeds [`MAX_ATLAS_CELLS`] or [`DEFAULT_SWEEPS`]), and the
/// work: triples, cells kept, sweeps made.
fn work(
    polygon: &Polygon,
    angle: f64,
    coarse: f64,
    grid: Option<usize>,
) -> (Vec<Feature>, usize, u128, u128, u128) {
    let features = features_at(polygon, angle, coarse);
    // Triples a <= b <= c less the m with a = c: (m + 2 choose 3) - m.
    let m = features.len();
    let triples = (choose(m + 2, 3) - m) as u128;
    // Sweeps a cell: the edges of finger 3's feature, summed over the triples (feature c is
    // finger 3's in (c + 2 choose 2) - 1 of them: the pairs a <= b <= c but a = b = c).
    let per_cell: u128 = features
        .iter()
        .enumerate()
        .map(|(c, f)| (choose(c + 2, 2) - 1) as u128 * f.edges.len() as u128)
        .sum();
    let cost = |g: usize| {
        let cells = (g as u128) * (g as u128);
        (triples * cells, per_cell * cells)
    };
    let grid = grid.unwrap_or_else(|| {
        let mut g = DEFAULT_GRID;
        while g > MIN_DEFAULT_GRID && (cost(g).0 > MAX_ATLAS_CELLS || cost(g).1 > DEFAULT_SWEEPS) {
            g /= 2;
        }
        g
    });
    let (cells, sweeps) = cost(grid);
    (features, grid, triples, cells, sweeps)
}
