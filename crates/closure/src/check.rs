//! One call that answers "does this grasp hold?": verdict, epsilon and configuration class.

use crate::configuration::Configuration;
use crate::epsilon::{epsilon_l1, epsilon_linf};
use crate::hull::{self, Verdict, HULL_TOL};
use crate::{ClosureError, Grasp};

/// Which Ferrari–Canny epsilon to report.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EpsilonMetric {
    /// Sum of normal forces bounded by 1 (the hull of the primitive wrenches).
    #[default]
    L1,
    /// Each normal force bounded by 1 (the hull of the Minkowski sum).
    LInf,
}

impl EpsilonMetric {
    /// `"l1"` or `"linf"`.
    pub fn name(&self) -> &'static str {
        match self {
            EpsilonMetric::L1 => "l1",
            EpsilonMetric::LInf => "linf",
        }
    }
}

/// Options of [`check`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct CheckOptions {
    /// The epsilon to report.
    pub metric: EpsilonMetric,
    /// The hull test's band of undecided determinants ([`HULL_TOL`] by default).
    pub tolerance: f64,
}

impl Default for CheckOptions {
    fn default() -> Self {
        CheckOptions {
            metric: EpsilonMetric::L1,
            tolerance: HULL_TOL,
        }
    }
}

impl CheckOptions {
    /// The defaults with another epsilon metric.
    pub fn with_metric(metric: EpsilonMetric) -> CheckOptions {
        CheckOptions {
            metric,
            ..CheckOptions::default()
        }
    }
}

/// What [`check`] finds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckReport {
    /// The three-valued verdict of the hull test.
    pub verdict: Verdict,
    /// Ferrari–Canny epsilon in the chosen metric; 0 without closure.
    pub epsilon: f64,
    /// The metric of `epsilon`.
    pub metric: EpsilonMetric,
    /// The configuration class, for three contacts.
    pub configuration: Option<Configuration>,
}

/// Checks a grasp by the hull test and measures it. Refuses L-inf epsilon for more than
/// [`LINF_MAX_CONTACTS`](crate::epsilon::LINF_MAX_CONTACTS) contacts, whatever the verdict.
pub fn check(grasp: &Grasp, options: &CheckOptions) -> Result<CheckReport, ClosureError> {
    // L-inf's contact limit, on every grasp (not only those with closure, whose epsilon it
    // would enumerate): the answer to a request must not depend on the verdict.
    let count = grasp.contacts().len();
    if options.metric == EpsilonMetric::LInf && count > crate::epsilon::LINF_MAX_CONTACTS {
        return Err(ClosureError::TooManyContactsForLinf {
            max: crate::epsilon::LINF_MAX_CONTACTS,
            found: count,
        });
    }
    let verdict = hull::verdict(grasp, options.tolerance);
    // Epsilon's wrenches are about the center (the verdict's were in the local frame). Without
    // closure it is 0; with closure it is positive, the smallest positive float where the true
    // value is below the rounding of the unit normals and tangents it is computed from (so that
    // closure iff epsilon > 0 holds on every input).
    let epsilon = match (verdict, options.metric) {
        (Verdict::NoClosure | Verdict::Boundary, _) => 0.0,
        (Verdict::Closure, EpsilonMetric::L1) => epsilon_l1(grasp).max(f64::MIN_POSITIVE),
        (Verdict::Closure, EpsilonMetric::LInf) => epsilon_linf(grasp)?.max(f64::MIN_POSITIVE),
    };
    Ok(CheckReport {
        verdict,
        epsilon,
        metric: options.metric,
        configuration: Configuration::classify(grasp.contacts(), grasp.rho()),
    })
}
