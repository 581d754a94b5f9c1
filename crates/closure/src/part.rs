//! One polygon and many grasps of it: the center and the characteristic length `rho` found once,
//! and grasps given as columns of numbers (edge, `s`, model, `mu` per contact) checked row by row
//! with no allocation per grasp: the array path of the Python package and of `check_batch`.

use crate::check::{check, CheckOptions};
use crate::critical::critical_mu_and_verdict;
use crate::exact::ContactInput;
use crate::grasp::{cone_wrenches, fast_frame_of};
use crate::grasp::{Contact, Grasp};
use crate::hull::{self, Verdict};
use crate::lanes::{firm_block, Isa, BLOCK, LANES};
use crate::model::{ContactModel, MU_MAX, MU_MIN};
use crate::parallel::ParallelEdges;
use crate::pow2;
use crate::signs::FIRM_MAX;
use crate::ClosureError;
use crate::Wrench;
use polygrasp_geometry::{Point, Polygon};
use std::fmt;

/// A polygon with the center its moments are taken about and its `rho`, for many grasps.
///
/// ```
/// use polygrasp_closure::part::Part;
/// use polygrasp_closure::{Contact, Grasp};
/// use polygrasp_geometry::Polygon;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let part = Part::new(&square, None).unwrap();
/// let contacts = [Contact::frictional(0, 0.5, 0.5), Contact::frictional(2, 0.5, 0.5)];
/// assert_eq!(part.grasp(&contacts).unwrap(), Grasp::new(&square, None, &contacts).unwrap());
/// ```
#[derive(Debug, Clone)]
pub struct Part<'a> {
    polygon: &'a Polygon,
    center: Point,
    rho: f64,
    /// Its edges within rounding of parallel, signed exactly: the fast path's structural zeros,
    /// found when first needed (most batches never need them; a part of many edges pays the
    /// sort only then).
    parallel: std::sync::OnceLock<ParallelEdges>,
    /// Per edge, what the lanes read: start, vector `b - a`, unit normal, unit tangent.
    edge_rows: Vec<[f64; 8]>,
}

impl<'a> Part<'a> {
    /// The polygon with moments about `center` (the area centroid when `None`), as
    /// [`Grasp::new`] would take them.
    pub fn new(polygon: &'a Polygon, center: Option<Point>) -> Result<Part<'a>, ClosureError> {
        let center = center.unwrap_or_else(|| polygon.centroid());
        if !(center.x.is_finite() && center.y.is_finite()) {
            return Err(ClosureError::NonFiniteCenter);
        }
        Ok(Part {
            polygon,
            center,
            rho: polygon.max_radius(&center),
            parallel: std::sync::OnceLock::new(),
            edge_rows: polygon
                .edges()
                .iter()
                .map(|e| {
                    let (n, t) = (e.normal, e.tangent);
                    [
                        e.a.x,
                        e.a.y,
                        e.b.x - e.a.x,
                        e.b.y - e.a.y,
                        n.x,
                        n.y,
                        t.x,
                        t.y,
                    ]
                })
                .collect(),
        })
    }

    /// The exact sign of the cross product of edges `e` and `f`'s vectors, from the polygon's
    /// table of edges within rounding of parallel.
    #[inline]
    pub(crate) fn parallel_sign(&self, e: usize, f: usize) -> Option<i8> {
        self.parallel
            .get_or_init(|| ParallelEdges::new(self.polygon))
            .sign(self.polygon, e, f)
    }

    /// Per edge: start, vector `b - a`, unit normal and tangent ([`crate::lanes`] reads them).
    #[inline]
    pub(crate) fn edge_rows(&self) -> &[[f64; 8]] {
        &self.edge_rows
    }

    /// The polygon.
    pub fn polygon(&self) -> &'a Polygon {
        self.polygon
    }

    /// The center moments are taken about.
    pub fn center(&self) -> Point {
        self.center
    }

    /// The grasp of `contacts`, exactly [`Grasp::new`]'s (same checks, same errors), without
    /// finding the center and `rho` again.
    pub fn grasp(&self, contacts: &[Contact]) -> Result<Grasp, ClosureError> {
        Grasp::in_frame(self.polygon, self.center, self.rho, contacts)
    }

    /// [`Part::grasp`] into `grasp`, in place ([`Grasp::refill_in_frame`]).
    pub fn grasp_into(&self, contacts: &[Contact], grasp: &mut Grasp) -> Result<(), ClosureError> {
        grasp.refill_in_frame(self.polygon, self.center, self.rho, contacts)
    }
}

/// The most contacts a row of [`Columns`] may have: the number a scene may have.
pub const MAX_COLUMNS: usize = 32;

/// Grasps of `contacts` contacts each, as row-major columns of `rows x contacts` numbers: row `i`,
/// contact `j` is at `i * contacts + j` in `edges` and `s`; the models and coefficients may be
/// given per cell like them, or broadcast (one per contact, one per row, or one for all), as
/// NumPy broadcasts an array of shape `(1, k)`, `(n, 1)` or `(1, 1)`.
#[derive(Debug, Clone, Copy)]
pub struct Columns<'a> {
    /// Contacts per grasp, 1 to [`MAX_COLUMNS`].
    pub contacts: usize,
    /// Each contact's edge (counter-clockwise numbering, from 0).
    pub edges: &'a [i64],
    /// Each contact's parameter along its edge, in `(0, 1)`.
    pub s: &'a [f64],
    /// Whether each contact is frictional.
    pub frictional: Cells<'a, bool>,
    /// Each contact's coefficient of friction (read only where `frictional`).
    pub mu: Cells<'a, f64>,
}

/// A column that may be broadcast: `data` holds one value per row (or one for all rows) and per
/// contact (or one for all contacts).
#[derive(Debug, Clone, Copy)]
pub struct Cells<'a, T> {
    /// The values, row-major.
    pub data: &'a [T],
    /// Whether there is a value per row (else one for every row).
    pub per_row: bool,
    /// Whether there is a value per contact (else one for every contact of a row).
    pub per_contact: bool,
}

impl<'a, T: Copy> Cells<'a, T> {
    /// A value per cell, as `edges` and `s` are.
    pub fn each(data: &'a [T]) -> Cells<'a, T> {
        Cells {
            data,
            per_row: true,
            per_contact: true,
        }
    }

    /// One value for every cell (`data` of length 1).
    pub fn all(data: &'a [T]) -> Cells<'a, T> {
        Cells {
            data,
            per_row: false,
            per_contact: false,
        }
    }

    /// Row `row`'s `k` values: a slice of `data` when it has one per cell, else written to
    /// `scratch` (which, when the values are the same for every row, holds them from the first
    /// row on and is written once: `filled`).
    #[inline(always)]
    fn row<'s>(&'s self, row: usize, k: usize, scratch: &'s mut [T], filled: &mut bool) -> &'s [T] {
        if self.per_row && self.per_contact {
            return &self.data[row * k..row * k + k];
        }
        if self.per_row || !*filled {
            for (j, x) in scratch[..k].iter_mut().enumerate() {
                let at = if self.per_row { row } else { 0 };
                *x = self.data[if self.per_contact { at * k + j } else { at }];
            }
            *filled = !self.per_row;
        }
        &scratch[..k]
    }

    /// How many values it must hold for `rows` rows of `k` contacts.
    fn expected(&self, rows: usize, k: usize) -> usize {
        (if self.per_row { rows } else { 1 }) * (if self.per_contact { k } else { 1 })
    }

    /// The cells of rows `from..to`.
    fn rows(&self, from: usize, to: usize, k: usize) -> Cells<'a, T> {
        if !self.per_row {
            return *self;
        }
        let per_row = if self.per_contact { k } else { 1 };
        Cells {
            data: &self.data[from * per_row..to * per_row],
            ..*self
        }
    }
}

impl<'a> Columns<'a> {
    /// How many grasps.
    pub fn rows(&self) -> usize {
        self.edges.len() / self.contacts.max(1)
    }

    /// The columns of rows `from..to` only.
    ///
    /// # Panics
    /// If `to` is beyond the last row or `from > to`.
    pub fn slice(&self, from: usize, to: usize) -> Columns<'a> {
        let k = self.contacts;
        Columns {
            contacts: k,
            edges: &self.edges[from * k..to * k],
            s: &self.s[from * k..to * k],
            frictional: self.frictional.rows(from, to, k),
            mu: self.mu.rows(from, to, k),
        }
    }

    /// Whether the columns have one length, a whole number of rows.
    fn consistent(&self) -> bool {
        let n = self.edges.len();
        let k = self.contacts;
        (1..=MAX_COLUMNS).contains(&k)
            && n.is_multiple_of(k)
            && self.s.len() == n
            && self.frictional.data.len() == self.frictional.expected(n / k, k)
            && self.mu.data.len() == self.mu.expected(n / k, k)
    }
}

/// What to compute besides the verdict.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Wanted {
    /// The L1 epsilon of every grasp (0 without closure), as `check` reports it.
    pub epsilon: bool,
    /// The critical coefficient of friction of every grasp
    /// ([`critical_mu`](crate::critical::critical_mu)).
    pub critical_mu: bool,
}

/// Where the answers go, one slot per row: a verdict code (1 closure, 0 none, -1 boundary) and,
/// when wanted, epsilon and the critical friction (`+inf` where no friction gives closure).
#[derive(Debug)]
pub struct Answers<'a> {
    /// The verdict codes.
    pub status: &'a mut [i8],
    /// The epsilons, when wanted (then as long as `status`).
    pub epsilon: Option<&'a mut [f64]>,
    /// The critical friction coefficients, when wanted.
    pub critical_mu: Option<&'a mut [f64]>,
}

/// A row that cannot be checked: the column and place it is about (`s[12, 1]`, row 12, contact
/// 1, both from 0) and what is wrong, in the words of a scene's message.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnError {
    /// The column: `edges`, `s` or `mu` (empty when the columns themselves disagree).
    pub column: &'static str,
    /// The row, from 0.
    pub row: usize,
    /// The contact in the row, from 0.
    pub contact: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ColumnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.column.is_empty() {
            return f.write_str(&self.message);
        }
        write!(
            f,
            "{}[{}, {}]: {}",
            self.column, self.row, self.contact, self.message
        )
    }
}

impl std::error::Error for ColumnError {}

/// The code of a verdict in [`Answers::status`].
pub fn status_code(v: Verdict) -> i8 {
    match v {
        Verdict::Closure => 1,
        Verdict::NoClosure => 0,
        Verdict::Boundary => -1,
    }
}

/// Checks every row of `columns` on `part`, writing the answers: the verdict of
/// [`hull::verdict`] (the one `check` gives), epsilon and the critical friction as `check
/// --critical-mu` reports them. Stops at the first row that cannot be checked (rows before it
/// are answered).
///
/// ```
/// use polygrasp_closure::part::{check_columns, Answers, Cells, Columns, Part, Wanted};
/// use polygrasp_geometry::Polygon;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let part = Part::new(&square, None).unwrap();
/// // Two grasps of two frictional fingers: opposite (closure at mu 0.5, and at any mu), then
/// // at the middles of neighbouring edges: their line is at 45 degrees to both normals, so
/// // closure needs mu > tan 45 = 1.
/// let columns = Columns {
///     contacts: 2,
///     edges: &[0, 2, 0, 1],
///     s: &[0.5, 0.5, 0.5, 0.5],
///     frictional: Cells::all(&[true]),
///     mu: Cells::all(&[0.5]),
/// };
/// let mut status = [9i8; 2];
/// let mut mu_star = [0.0; 2];
/// let answers = Answers { status: &mut status, epsilon: None, critical_mu: Some(&mut mu_star) };
/// check_columns(&part, &columns, answers).unwrap();
/// assert_eq!(status, [1, 0]);
/// assert_eq!(mu_star, [0.0, 1.0]);
/// ```
pub fn check_columns(part: &Part, columns: &Columns, answers: Answers) -> Result<(), ColumnError> {
    check_columns_on(part, columns, answers, Isa::Best)
}

/// [`check_columns`] with the fast path's lanes on a chosen instruction set ([`Isa`]): for
/// tests that force each width in turn and the scalar fallback, and for benchmarks that compare
/// them. The answers are the same on every one.
pub fn check_columns_on(
    part: &Part,
    columns: &Columns,
    mut answers: Answers,
    isa: Isa,
) -> Result<(), ColumnError> {
    let rows = columns.rows();
    // An error about a whole row (or, row 0, the columns themselves).
    let wrong = |row: usize, message: String| ColumnError {
        column: "",
        row,
        contact: 0,
        message,
    };
    if !columns.consistent() {
        return Err(wrong(
            0,
            format!(
                "the columns must all hold rows x contacts numbers, with 1 to {MAX_COLUMNS} contacts"
            ),
        ));
    }
    let lengths_ok = answers.status.len() == rows
        && answers.epsilon.as_ref().is_none_or(|e| e.len() == rows)
        && answers.critical_mu.as_ref().is_none_or(|e| e.len() == rows);
    if !lengths_ok {
        return Err(wrong(0, "the answers must have one slot per row".into()));
    }
    let k = columns.contacts;
    let options = CheckOptions::default();
    let verdicts_only = answers.epsilon.is_none() && answers.critical_mu.is_none();
    let mut contacts = [Contact::frictionless(0, 0.5); MAX_COLUMNS];
    let (mut frictional, mut frictional_filled) = ([false; MAX_COLUMNS], false);
    let (mut mu, mut mu_filled) = ([0.0; MAX_COLUMNS], false);
    // The lanes decide the verdicts unless epsilon is asked (`check`'s report gives it with its
    // verdict) or critical friction is of one `mu` a row (its search gives the verdict at the
    // row's `mu` too, almost always: `critical_mu_and_verdict`).
    let own_mu = answers.critical_mu.is_some() && !columns.mu.per_contact;
    let lanes =
        answers.epsilon.is_none() && !own_mu && (2..=4).contains(&k) && isa != Isa::RowByRow;
    {
        // One grasp, placed row after row in place.
        let mut grasp = part.grasp(&[]).map_err(|e| wrong(0, e.to_string()))?;
        // Row `row`'s answers; with `decided`, its verdict is already in (from the lanes).
        let mut one_row = |answers: &mut Answers,
                           row: usize,
                           decided: bool|
         -> Result<(), ColumnError> {
            let at = row * k;
            let cells = Row {
                edges: &columns.edges[at..at + k],
                s: &columns.s[at..at + k],
                frictional: columns
                    .frictional
                    .row(row, k, &mut frictional, &mut frictional_filled),
                mu: columns.mu.row(row, k, &mut mu, &mut mu_filled),
            };
            if verdicts_only && !decided {
                if let Some(v) = firm_verdict(part, &cells, options.tolerance) {
                    answers.status[row] = status_code(v);
                    return Ok(());
                }
            }
            for (j, c) in contacts[..k].iter_mut().enumerate() {
                let e = cells.edges[j];
                let edges = part.polygon.num_edges();
                let edge = usize::try_from(e)
                    .ok()
                    .filter(|&e| e < edges)
                    .ok_or_else(|| ColumnError {
                        column: "edges",
                        row,
                        contact: j,
                        // The words of `GeometryError::EdgeOutOfRange`, for a negative edge too.
                        message: format!(
                            "edge {e} is out of range: the polygon has {edges} edges (0 to {})",
                            edges - 1
                        ),
                    })?;
                let model = if cells.frictional[j] {
                    ContactModel::Frictional { mu: cells.mu[j] }
                } else {
                    ContactModel::Frictionless
                };
                *c = Contact {
                    edge,
                    s: cells.s[j],
                    model,
                };
            }
            part.grasp_into(&contacts[..k], &mut grasp)
                .map_err(|e| match e {
                    ClosureError::Contact { index, source } => ColumnError {
                        column: "s",
                        row,
                        contact: index,
                        message: source.to_string(),
                    },
                    ClosureError::InvalidMu { index, mu } => ColumnError {
                        column: "mu",
                        row,
                        contact: index,
                        message: crate::model::check_mu(mu).err().unwrap_or_default(),
                    },
                    other => wrong(row, other.to_string()),
                })?;
            let mut verdict = match answers.epsilon.as_deref_mut() {
                Some(eps) if !decided => {
                    // `check` itself: the verdict and the epsilon the CLI reports, bit for bit.
                    let report = check(&grasp, &options).map_err(|e| wrong(row, e.to_string()))?;
                    eps[row] = report.epsilon;
                    Some(report.verdict)
                }
                _ => None,
            };
            // (Critical friction's search gives the verdict beside it where it can: the hull
            // test's, at less cost.)
            let mut own = None;
            if let Some(out) = answers.critical_mu.as_deref_mut() {
                let found;
                (found, own) = critical_mu_and_verdict(part.polygon, &grasp);
                out[row] = found.value().unwrap_or(f64::INFINITY);
            }
            if verdict.is_none() && !decided {
                verdict = Some(own.unwrap_or_else(|| hull::verdict(&grasp, options.tolerance)));
            }
            if let Some(verdict) = verdict {
                answers.status[row] = status_code(verdict);
            }
            Ok(())
        };
        let mut row = 0;
        if lanes {
            let (mut status, mut decided) = ([0i8; BLOCK], [0u32; BLOCK / LANES]);
            while row + LANES <= rows {
                let batches = ((rows - row) / LANES).min(BLOCK / LANES);
                firm_block(
                    isa,
                    k,
                    part,
                    columns,
                    row,
                    &mut status,
                    &mut decided[..batches],
                );
                for (c, &mask) in decided[..batches].iter().enumerate() {
                    for l in 0..LANES {
                        let at = row + c * LANES + l;
                        let decided = mask >> l & 1 == 1;
                        if decided {
                            answers.status[at] = status[c * LANES + l];
                        }
                        if !decided || answers.critical_mu.is_some() {
                            one_row(&mut answers, at, decided)?;
                        }
                    }
                }
                row += batches * LANES;
            }
        }
        while row < rows {
            one_row(&mut answers, row, false)?;
            row += 1;
        }
        Ok(())
    }
}

/// The verdict of [`check_columns`]'s fast path alone for one grasp of `part` (the contacts'
/// edges, `s`, models and `mu` as a row of [`Columns`] holds them), `None` where it leaves the
/// grasp to the exact path: for tests and benchmarks that must see which path decides. Where it
/// decides, it is the verdict [`hull::verdict`] gives.
///
/// ```
/// use polygrasp_closure::part::{fast_verdict, Part};
/// use polygrasp_closure::hull::Verdict;
/// use polygrasp_geometry::Polygon;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let part = Part::new(&square, None).unwrap();
/// // Two fingers on the bottom side, one on the top, one mu: three parallel rays in each
/// // direction, their determinants exactly zero, decided on the fast path.
/// let v = fast_verdict(&part, &[0, 0, 2], &[0.25, 0.75, 0.5], &[true; 3], &[0.5; 3]);
/// assert_eq!(v, Some(Verdict::Closure));
/// ```
pub fn fast_verdict(
    part: &Part,
    edges: &[i64],
    s: &[f64],
    frictional: &[bool],
    mu: &[f64],
) -> Option<Verdict> {
    let k = edges.len();
    if s.len() != k || frictional.len() != k || mu.len() != k {
        return None;
    }
    let row = Row {
        edges,
        s,
        frictional,
        mu,
    };
    firm_verdict(part, &row, CheckOptions::default().tolerance)
}

/// One row of [`Columns`]: its contacts' cells.
struct Row<'a> {
    edges: &'a [i64],
    s: &'a [f64],
    frictional: &'a [bool],
    mu: &'a [f64],
}

/// The verdict of [`hull::verdict`]'s fast path for a row of valid contacts, straight from the
/// columns and the polygon's edges: no grasp is built (placing one was 60% of a row's time,
/// under `perf`), and no branch is taken on a contact's model (a frictionless contact is a
/// frictional one with `mu = 0`, its second wrench dropped, as in
/// [`Grasp::primitive_wrenches_into`]). The same wrenches in the same frame as the grasp's, so
/// the same verdict. `None` when a contact is invalid (the grasp then names the error) or the
/// fast path cannot decide (the full test does, on the grasp).
///
/// One body per contact count from 2 to 4 (every loop unrolled), one for the rest.
#[inline]
fn firm_verdict(part: &Part, row: &Row, tol: f64) -> Option<Verdict> {
    match row.edges.len() {
        2 => firm_verdict_of::<2>(part, row, tol),
        3 => firm_verdict_of::<3>(part, row, tol),
        4 => firm_verdict_of::<4>(part, row, tol),
        k if k <= FIRM_MAX => firm_verdict_of::<FIRM_MAX>(part, row, tol),
        _ => None,
    }
}

/// [`firm_verdict`] for rows of `K` contacts (`K = FIRM_MAX`: any count up to it).
#[inline(always)]
fn firm_verdict_of<const K: usize>(part: &Part, row: &Row, tol: f64) -> Option<Verdict> {
    let edges = part.polygon.edges();
    let k = if K == FIRM_MAX { row.edges.len() } else { K };
    let mut points = [Point::origin(); K];
    let mut drift = 0.0f64;
    let mut valid = true;
    for (j, point) in points.iter_mut().enumerate().take(k) {
        let edge = edges.get(usize::try_from(row.edges[j]).ok()?)?;
        let (s, mu) = (row.s[j], row.mu[j]);
        valid &= s > 0.0 && s < 1.0;
        valid &= !row.frictional[j] || (mu.is_finite() && (MU_MIN..=MU_MAX).contains(&mu));
        *point = edge.point_at(s);
        drift = drift.max(crate::grasp::point_drift(point, &edge.a, &edge.b));
    }
    if !valid {
        return None;
    }
    let (origin, scale) = fast_frame_of(points[..k].iter().copied(), (part.center, part.rho));
    let inv = pow2::reciprocal(scale);
    let mut raw = [Wrench::zeros(); FIRM_MAX + 1];
    let mut m = 0;
    for (j, &point) in points[..k].iter().enumerate() {
        let edge = &edges[row.edges[j] as usize];
        let f = row.frictional[j];
        let mu = if f { row.mu[j] } else { 0.0 };
        cone_wrenches(
            point,
            edge.normal,
            edge.tangent,
            mu,
            &origin,
            inv,
            raw.get_mut(m..m + 2)?,
        );
        m += 1 + f as usize;
    }
    if m < 4 {
        return hull::decide_firm(raw.get(..m)?, tol, drift * inv);
    }
    let signs = hull::firm_signs(raw.get(..m)?, tol, drift * inv)?;
    if signs.weak == 0 {
        return Some(signs.verdict());
    }
    // Two fingers on one edge, or on parallel ones: the weak determinants in closed form.
    let mut inputs = [ContactInput::default(); FIRM_MAX];
    for (j, slot) in inputs.iter_mut().enumerate().take(k) {
        let e = row.edges[j] as usize;
        *slot = ContactInput {
            edge: e,
            start: edges[e].a,
            end: edges[e].b,
            s: row.s[j],
            mu: row.frictional[j].then_some(row.mu[j]),
        };
    }
    crate::parallel::resolve_contacts(
        &inputs[..k],
        m,
        signs.negative,
        signs.weak,
        |e, f| part.parallel_sign(e, f),
        false,
    )
}
