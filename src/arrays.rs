//! Many grasps of one polygon, given as arrays, checked on every core: what the Python
//! package's `check_batch` runs, with the GIL released.

use crate::closure::part::{check_columns, Answers, ColumnError, Columns, Part, Wanted};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Rows checked by one task: large enough that a task's overhead is nothing, small enough that
/// two cores share a million rows evenly.
pub const CHUNK_ROWS: usize = 4096;

/// The answers of [`check_arrays`], one entry per row.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrayAnswers {
    /// 1 closure, 0 no closure, -1 boundary.
    pub status: Vec<i8>,
    /// The L1 epsilon (0 without closure), when asked for.
    pub epsilon: Option<Vec<f64>>,
    /// The critical friction coefficient (`+inf` where no friction gives closure), when asked.
    pub critical_mu: Option<Vec<f64>>,
}

/// Checks every row of `columns` on `part`, in parallel on the current rayon pool (the caller
/// picks the pool: `pool.install(|| check_arrays(...))`). On rows that cannot be checked, the
/// error is the first such row's.
///
/// ```
/// use polygrasp::arrays::check_arrays;
/// use polygrasp::closure::part::{Cells, Columns, Part, Wanted};
/// use polygrasp::geometry::Polygon;
///
/// let square = Polygon::from_coords(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let part = Part::new(&square, None).unwrap();
/// let columns = Columns {
///     contacts: 2,
///     edges: &[0, 2, 0, 1],
///     s: &[0.5; 4],
///     frictional: Cells::all(&[true]),
///     mu: Cells::all(&[0.5]),
/// };
/// let wanted = Wanted { epsilon: true, critical_mu: false };
/// let answers = check_arrays(&part, &columns, wanted).unwrap();
/// assert_eq!(answers.status, [1, 0]);
/// assert!(answers.epsilon.unwrap()[0] > 0.0);
///
/// let bad = Columns { s: &[0.5, 1.0, 0.5, 0.5], ..columns };
/// let e = check_arrays(&part, &bad, wanted).unwrap_err();
/// assert!(e.to_string().starts_with("s[0, 1]: "), "{e}");
/// ```
pub fn check_arrays(
    part: &Part,
    columns: &Columns,
    wanted: Wanted,
) -> Result<ArrayAnswers, ColumnError> {
    check_arrays_until(part, columns, wanted, &AtomicBool::new(false)).map_err(|e| match e {
        ArrayError::Column(e) => e,
        other => ColumnError {
            column: "",
            row: 0,
            contact: 0,
            message: other.to_string(),
        },
    })
}

/// Why [`check_arrays_until`] gave no answers.
#[derive(Debug, Clone, PartialEq)]
pub enum ArrayError {
    /// A row that cannot be checked (the first one).
    Column(ColumnError),
    /// The answers' memory could not be had.
    Memory {
        /// The bytes asked for.
        bytes: usize,
    },
    /// `stop` was set (an interrupt): the chunks under way finished, no others began.
    Stopped,
}

impl std::fmt::Display for ArrayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArrayError::Column(e) => e.fmt(f),
            ArrayError::Memory { bytes } => {
                write!(f, "no memory for the answers ({bytes} bytes)")
            }
            ArrayError::Stopped => f.write_str("stopped"),
        }
    }
}

/// A vector of `rows` copies of `value`, or the error of the memory it could not have.
fn filled<T: Clone>(rows: usize, value: T) -> Result<Vec<T>, ArrayError> {
    let mut v = Vec::new();
    v.try_reserve_exact(rows).map_err(|_| ArrayError::Memory {
        bytes: rows.saturating_mul(std::mem::size_of::<T>()),
    })?;
    v.resize(rows, value);
    Ok(v)
}

/// [`check_arrays`], its answers' memory asked for without aborting when it cannot be had, and
/// stopping between chunks of [`CHUNK_ROWS`] rows once `stop` is set (Python's Ctrl-C).
pub fn check_arrays_until(
    part: &Part,
    columns: &Columns,
    wanted: Wanted,
    stop: &AtomicBool,
) -> Result<ArrayAnswers, ArrayError> {
    let rows = columns.rows();
    let mut status = filled(rows, 0i8)?;
    let mut epsilon = wanted.epsilon.then(|| filled(rows, 0.0)).transpose()?;
    let mut critical = wanted.critical_mu.then(|| filled(rows, 0.0)).transpose()?;
    if rows <= CHUNK_ROWS {
        let answers = Answers {
            status: &mut status,
            epsilon: epsilon.as_deref_mut(),
            critical_mu: critical.as_deref_mut(),
        };
        check_columns(part, columns, answers).map_err(ArrayError::Column)?;
    } else {
        // One task per chunk of rows, each writing its own slices of the answers.
        let mut eps_chunks = chunks(epsilon.as_deref_mut(), rows);
        let mut crit_chunks = chunks(critical.as_deref_mut(), rows);
        let tasks: Vec<_> = status
            .chunks_mut(CHUNK_ROWS)
            .enumerate()
            .map(|(i, st)| (i, st, eps_chunks[i].take(), crit_chunks[i].take()))
            .collect();
        let first_error = tasks
            .into_par_iter()
            .filter_map(|(i, st, eps, crit)| {
                if stop.load(Ordering::Relaxed) {
                    return None;
                }
                let from = i * CHUNK_ROWS;
                let to = from + st.len();
                let part_columns = columns.slice(from, to);
                let answers = Answers {
                    status: st,
                    epsilon: eps,
                    critical_mu: crit,
                };
                check_columns(part, &part_columns, answers)
                    .err()
                    .map(|mut e| {
                        e.row += from;
                        e
                    })
            })
            .min_by_key(|e| e.row);
        if let Some(e) = first_error {
            return Err(ArrayError::Column(e));
        }
        if stop.load(Ordering::Relaxed) {
            return Err(ArrayError::Stopped);
        }
    }
    Ok(ArrayAnswers {
        status,
        epsilon,
        critical_mu: critical,
    })
}

/// `out` cut into chunks of [`CHUNK_ROWS`], or as many `None`s.
fn chunks(out: Option<&mut [f64]>, rows: usize) -> Vec<Option<&mut [f64]>> {
    match out {
        Some(o) => o.chunks_mut(CHUNK_ROWS).map(Some).collect(),
        None => (0..rows.div_ceil(CHUNK_ROWS)).map(|_| None).collect(),
    }
}
