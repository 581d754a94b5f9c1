//! The paper's closure test: rank 3 and an internal force that squeezes (eq. 2).
//!
//! By the Lemma (with its proof P0-P2, where P0's right side reads `mu (a_pi + k a_hi)`: the
//! printed `k d_hi` is a misprint), a grasp whose contact matrix `W` (eq. 3) has rank 3 and
//! whose null space holds an internal force with `a_hi > 0` and `|d_hi| < mu_i a_hi` at every
//! contact (`d_hi = 0` at frictionless ones) has closure; conversely closure needs both (a
//! wrench outside the column space, or minus any internal force, cannot be balanced).
//!
//! The null space comes in closed form from Appendix A: three columns of `W` as pivots and each
//! remaining column gives one null vector by (A.2). With the three normal columns as pivots
//! these are the terms of (A.4), eqs. (5)-(9), (16), (30); with the three tangential ones those
//! of (A.5), eq. (10). Where those pivots are singular (the normals meet in a point, eq. 14, or
//! two are parallel, §4) the terms become dependent and the paper turns to special forms; here
//! the best-conditioned pivots are taken instead, which spans the same null space. Then the
//! family `sum k_j x_j` must meet the strict inequalities of eq. 2: a cone in 1 to 3 parameters
//! decided exactly by [`best_margin`](super::cone::best_margin). No wrench hull is involved.

use super::appendix::{a2, det3};
use super::cone::best_margin;
use crate::configuration::Configuration;
use crate::hull::Verdict;
use crate::wrench::Wrench;
use crate::{ContactModel, Grasp};

/// The band of the paper's test: a normalised margin within it is `boundary`, and three pivot
/// columns whose unit determinant is within it make `W` rank-deficient.
pub const PAPER_TOL: f64 = 1e-9;

/// One inequality of eq. (2) at the witness internal force.
#[derive(Debug, Clone, PartialEq)]
pub struct Inequality {
    /// The inequality, in the paper's symbols (`a_h1 > 0`, `|d_h2| < mu_2 a_h2`).
    pub text: String,
    /// Its left side.
    pub lhs: f64,
    /// Its right side.
    pub rhs: f64,
    /// Whether it holds.
    pub holds: bool,
}

/// The paper's test for one grasp, with its reasons.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperReport {
    /// The verdict.
    pub verdict: Verdict,
    /// The models as the paper's letters, finger order (`FNN`, ...).
    pub combination: String,
    /// The configuration class (three contacts).
    pub configuration: Option<Configuration>,
    /// The equations that apply, by number.
    pub equations: Vec<&'static str>,
    /// The pivot columns (`t1`, `n2`, ...) and the appendix formula they amount to.
    pub pivots: String,
    /// The number of free parameters `k` of the internal forces (the null space's dimension).
    pub parameters: usize,
    /// The best margin of the inequalities over the family (positive: feasible): at the best
    /// direction, the smaller of its margin over unit rows and its depth against the largest
    /// row; without closure, the (negative) margin over unit rows.
    pub margin: f64,
    /// The witness internal force `(a_h, d_h)` per contact, scaled so the largest `a_h` is 1
    /// (`d_h` is 0 at frictionless contacts), when one exists.
    pub witness: Option<Vec<(f64, f64)>>,
    /// The inequalities of eq. (2) at the witness (or at the best try without closure).
    pub inequalities: Vec<Inequality>,
    /// Why there is no closure when it is structural (rank, no null space, no squeeze).
    pub reason: Option<String>,
    /// Whether some inequality of eq. (2) is zero on the whole family of internal forces.
    pub dead: bool,
}

/// One column of `W`: a contact's tangential or normal unit force and its moment in the local frame.
#[derive(Debug, Clone, Copy, Default)]
struct Column {
    contact: usize,
    tangential: bool,
    w: Wrench,
}

/// The most columns: three frictional contacts.
const MAX_COLS: usize = 6;
/// The most inequalities of eq. (2): three per frictional contact.
const MAX_ROWS: usize = 9;

/// Which inequality of eq. (2) a row is.
#[derive(Debug, Clone, Copy, Default)]
enum Row {
    /// `a_hi > 0`.
    #[default]
    Squeeze,
    /// `d_hi < mu_i a_hi`.
    Upper,
    /// `-d_hi < mu_i a_hi`.
    Lower,
}

fn row_name(contact: usize, row: Row) -> String {
    let i = contact + 1;
    match row {
        Row::Squeeze => format!("a_h{i} > 0"),
        Row::Upper => format!("d_h{i} < mu_{i} a_h{i}"),
        Row::Lower => format!("-d_h{i} < mu_{i} a_h{i}"),
    }
}

fn letters(grasp: &Grasp) -> String {
    grasp
        .contacts()
        .iter()
        .map(|c| if c.model.is_frictional() { 'F' } else { 'N' })
        .collect()
}

fn equations_for(config: Option<Configuration>, combination: &str, m: usize) -> Vec<&'static str> {
    let friction = combination.chars().filter(|&c| c == 'F').count();
    let mut eq = vec![
        "eq. (3): W = [W_p, W_n], moments about the contacts' mean point (any point gives the same null space)",
        "Lemma, (P0)-(P2)",
    ];
    if m == 2 {
        eq.push("eq. (37): two fingers with opposite normals, |r_2y - r_1y| / (r_1x - r_2x) < mu");
        return eq;
    }
    match (config, friction) {
        (_, 0) => eq.push("§3: three frictionless contacts give W_n alone, 3x3: no internal force"),
        (Some(Configuration::NormalForceFocus { .. }), _) => {
            eq.push("eq. (14): normals meet at the normal force focus; internal force along the normals")
        }
        (Some(Configuration::TwoParallel { .. }), 1) => eq.push(
            "§4.1: eqs. (15)-(16); (17)-(19), (20)-(21) one of fingers 1, 2 frictional; (22)-(23) finger 3 frictional",
        ),
        (Some(Configuration::TwoParallel { .. }), 2) => eq.push("§4.1: eqs. (16), (24): two frictional fingers"),
        (Some(Configuration::TwoParallel { .. }), _) => eq.push("§4.1: eqs. (25)-(28): three frictional fingers"),
        (Some(Configuration::TwoOpposite { .. }), 1) => eq.push("§4.2: eqs. (29)-(30), (31)-(33): one frictional finger"),
        (Some(Configuration::TwoOpposite { .. }), _) => {
            eq.push("§4.2: eqs. (30), (34)-(36): two frictional fingers; (37)")
        }
        (Some(Configuration::AllParallel), _) => eq.push("§5: eqs. (38)-(41), (A.7)"),
        (_, 1) => eq.push("§3: eqs. (5)-(7), one term of (A.4)"),
        (_, 2) => eq.push("§3: eqs. (8)-(9), two terms of (A.4)"),
        (_, _) => eq.push("§3: eqs. (10)-(12), (A.5)"),
    }
    eq
}

/// The paper's test of a grasp of two or three contacts (any models), with its reasons in the
/// paper's terms.
///
/// The paper's inequalities are evaluated in floating point on the closed forms of the null
/// space ([`paper_verdict_in_floats`]); a margin beyond [`PAPER_TOL`] decides. That evaluation
/// has no rigorous error bound: on a grasp within rounding of a verdict change (fingers a few
/// units of rounding from antipodal, say) its margin can exceed the band with the wrong sign. So
/// its answer is confirmed by the exact test on the input ([`crate::input::exact_verdict`]), and
/// where the float evaluation is undecided or contradicted the exact verdict is the verdict, the
/// reason saying so: the paper's test agrees with the hull test on every input, `boundary`
/// included (exactly on the boundary, with the move that shows it).
///
/// # Panics
/// With more than three contacts (the families of internal forces then have more than three
/// parameters).
pub fn paper_check(grasp: &Grasp) -> PaperReport {
    let mut report = analyse(grasp, true);
    let (v, mv) = crate::input::exact_verdict(grasp);
    if report.verdict != v {
        let why = report.reason.take().unwrap_or_default();
        let first = if report.verdict == Verdict::Boundary {
            "within the band of the paper's inequalities in floating point".to_string()
        } else {
            format!(
                "the paper's inequalities in floating point say {} (margin {:.3e}), which their rounding can reach here",
                report.verdict.as_str(),
                report.margin
            )
        };
        let why = if why.is_empty() {
            first
        } else {
            format!("{why}; {first}")
        };
        report.reason = Some(match mv {
            Some(mv) => {
                format!("{why}; decided exactly on the input: no closure, on the boundary ({mv})")
            }
            None => format!("{why}; decided exactly on the input: {}", v.as_str()),
        });
        report.verdict = v;
        if v != Verdict::Closure {
            report.witness = None;
        }
    }
    report
}

/// The verdict of [`paper_check`] alone, without building its explanation.
///
/// # Panics
/// With more than three contacts.
pub fn paper_verdict(grasp: &Grasp) -> Verdict {
    let v = analyse(grasp, false).verdict;
    let exact = crate::hull::verdict(grasp, crate::hull::HULL_TOL);
    if v == exact {
        v
    } else {
        exact
    }
}

/// The paper's test evaluated in floating point alone, three-valued: `boundary` when its margin
/// is within [`PAPER_TOL`] or an inequality is zero on the whole family within rounding. For the
/// agreement tests, which compare it with the hull test as a second, independent method.
///
/// # Panics
/// With more than three contacts.
pub fn paper_verdict_in_floats(grasp: &Grasp) -> Verdict {
    analyse(grasp, false).verdict
}

/// One evaluation of the paper's test, without resolving the band; the text fields are filled
/// only with `explain`.
fn analyse(grasp: &Grasp, explain: bool) -> PaperReport {
    let contacts = grasp.contacts();
    let m = contacts.len();
    assert!(m <= 3, "the paper's test covers at most three contacts");
    // The columns' moments in the grasp's local frame: the null space of W is the same about any
    // reference point (moving it multiplies W on the left by an invertible matrix), and the
    // rounding is better near the contacts.
    let (origin, scale) = grasp.local_frame();
    let moment = |c: &crate::PlacedContact, f: &polygrasp_geometry::Vector| {
        polygrasp_geometry::cross(&(c.point - origin), f) / scale
    };
    let mut report = PaperReport {
        verdict: Verdict::NoClosure,
        combination: String::new(),
        configuration: None,
        equations: Vec::new(),
        pivots: String::new(),
        parameters: 0,
        margin: f64::NEG_INFINITY,
        witness: None,
        inequalities: Vec::new(),
        reason: None,
        dead: false,
    };
    if explain {
        report.combination = letters(grasp);
        report.configuration = Configuration::classify(contacts, grasp.rho());
        report.equations = equations_for(report.configuration, &report.combination, m);
    }
    // The columns of eq. (3): tangential ones of frictional contacts, then every normal one.
    let mut cols = [Column::default(); MAX_COLS];
    let mut q = 0;
    for (i, c) in contacts.iter().enumerate() {
        if c.model.is_frictional() {
            cols[q] = Column {
                contact: i,
                tangential: true,
                w: Wrench::new(c.tangent.x, c.tangent.y, moment(c, &c.tangent)),
            };
            q += 1;
        }
    }
    for (i, c) in contacts.iter().enumerate() {
        cols[q] = Column {
            contact: i,
            tangential: false,
            w: Wrench::new(c.normal.x, c.normal.y, moment(c, &c.normal)),
        };
        q += 1;
    }
    let cols = &cols[..q];
    if q < 4 {
        if explain {
            report.reason = Some(format!(
                "W has {q} columns: no internal force beyond zero exists, so some wrench cannot be balanced"
            ));
        }
        return report;
    }
    // Pivots: the best-conditioned three columns (unit determinant).
    let mut pivots = [0, 1, 2];
    let mut best = -1.0;
    for a in 0..q {
        for b in a + 1..q {
            for c in b + 1..q {
                let (wa, wb, wc) = (&cols[a].w, &cols[b].w, &cols[c].w);
                let d = det3(wa, wb, wc).abs() / (wa.norm() * wb.norm() * wc.norm());
                if d > best {
                    best = d;
                    pivots = [a, b, c];
                }
            }
        }
    }
    let [pa, pb, pc] = pivots;
    if explain {
        let name =
            |c: &Column| format!("{}{}", if c.tangential { 't' } else { 'n' }, c.contact + 1);
        let all = |t: bool| pivots.iter().all(|&p| cols[p].tangential == t);
        report.pivots = format!(
            "{} {} {}{}",
            name(&cols[pa]),
            name(&cols[pb]),
            name(&cols[pc]),
            if all(false) {
                " (A.4)"
            } else if all(true) {
                " (A.5)"
            } else {
                " (A.2 on mixed pivots: the paper's special forms)"
            }
        );
    }
    if best <= PAPER_TOL {
        if explain {
            report.reason = Some(format!(
                "W has rank below 3 (largest unit 3x3 determinant {best:.3e}): some wrench is outside its column space"
            ));
        }
        return report;
    }
    // The null basis: (A.2) on the pivots and each other column; basis[j][col].
    let mut basis = [[0.0; MAX_COLS]; 3];
    let mut dim = 0;
    for j in (0..q).filter(|j| !pivots.contains(j)) {
        let x = a2([&cols[pa].w, &cols[pb].w, &cols[pc].w, &cols[j].w]);
        basis[dim][pa] = x[0];
        basis[dim][pb] = x[1];
        basis[dim][pc] = x[2];
        basis[dim][j] = x[3];
        dim += 1;
    }
    report.parameters = dim;
    let col_of = |i: usize, tangential: bool| {
        cols.iter()
            .position(|c| c.contact == i && c.tangential == tangential)
    };
    // The strict inequalities of eq. (2) as rows g . k > 0.
    let mut rows = [[0.0; 3]; MAX_ROWS];
    let mut kinds = [(0usize, Row::Squeeze); MAX_ROWS];
    let mut n = 0;
    for (i, c) in contacts.iter().enumerate() {
        let ai = col_of(i, false).expect("every contact has a normal column");
        for j in 0..dim {
            rows[n][j] = basis[j][ai];
        }
        kinds[n] = (i, Row::Squeeze);
        n += 1;
        if let ContactModel::Frictional { mu } = c.model {
            let di = col_of(i, true).expect("a frictional contact has a tangential column");
            for (sign, kind) in [(-1.0, Row::Upper), (1.0, Row::Lower)] {
                for j in 0..dim {
                    rows[n][j] = mu * basis[j][ai] + sign * basis[j][di];
                }
                kinds[n] = (i, kind);
                n += 1;
            }
        }
    }
    let rows = &rows[..n];
    let len = |g: &[f64; 3]| (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    let scale = rows.iter().map(len).fold(0.0, f64::max);
    let (direction, k) = best_margin(rows, dim);
    // The unit-row margin finds the best direction (and proves infeasibility); the witness is
    // judged by its depth against the largest row, which is small when some inequality is
    // nearly zero however it is scaled (with one parameter every unit row is just +-1).
    let depth = rows
        .iter()
        .map(|g| (g[0] * k[0] + g[1] * k[1] + g[2] * k[2]) / scale)
        .fold(f64::INFINITY, f64::min);
    let margin = if direction > 0.0 {
        direction.min(depth)
    } else {
        direction
    };
    report.margin = margin;
    // A constraint that vanishes on the whole family can never hold strictly.
    let dead = rows.iter().position(|g| len(g) <= 1e-12 * scale);
    report.dead = dead.is_some();
    report.verdict = if dead.is_some() {
        Verdict::Boundary
    } else if margin > PAPER_TOL {
        Verdict::Closure
    } else if margin < -PAPER_TOL {
        Verdict::NoClosure
    } else {
        Verdict::Boundary
    };
    if !explain {
        return report;
    }
    // The internal force at k, scaled so that the largest a_h is 1.
    let x = |col: usize| (0..dim).map(|j| basis[j][col] * k[j]).sum::<f64>();
    let a_max = (0..m)
        .filter_map(|i| col_of(i, false).map(x))
        .fold(f64::NEG_INFINITY, f64::max);
    let norm = if a_max > 0.0 { a_max } else { 1.0 };
    let force: Vec<(f64, f64)> = (0..m)
        .map(|i| {
            let a = x(col_of(i, false).expect("normal column")) / norm;
            let d = col_of(i, true).map_or(0.0, x) / norm;
            (a, d)
        })
        .collect();
    for (i, c) in contacts.iter().enumerate() {
        let (a, d) = force[i];
        report.inequalities.push(Inequality {
            text: format!("a_h{} > 0", i + 1),
            lhs: a,
            rhs: 0.0,
            holds: a > 0.0,
        });
        if let Some(mu) = c.model.mu() {
            report.inequalities.push(Inequality {
                text: format!("|d_h{0}| < mu_{0} a_h{0}", i + 1),
                lhs: d.abs(),
                rhs: mu * a,
                holds: d.abs() < mu * a,
            });
        }
    }
    report.reason = match (dead, report.verdict) {
        (Some(r), _) => Some(format!(
            "{} is zero on the whole null space, so it cannot hold strictly here",
            row_name(kinds[r].0, kinds[r].1)
        )),
        (None, Verdict::NoClosure) => Some(
            "no internal force meets eq. (2): the squeezing and friction inequalities are inconsistent on the null space"
                .to_string(),
        ),
        (None, Verdict::Boundary) => Some(format!(
            "the best internal force meets eq. (2) only to within {margin:.3e}: within the band of the test"
        )),
        _ => None,
    };
    // A witness wherever the float margin is positive: with closure decided exactly (a margin
    // within the band) the forces of the Lemma still follow from it.
    if margin > 0.0 && dead.is_none() {
        report.witness = Some(force);
    }
    report
}
