//! Contact models: what forces a point contact can transmit (the paper's §2).

/// The smallest coefficient of friction accepted. Below it the two cone edges `n ± mu t` agree
/// to within rounding, and a frictionless contact says what is meant.
pub const MU_MIN: f64 = 1e-6;

/// The largest coefficient of friction accepted. Beyond it the normal part of `n ± mu t` is lost
/// to rounding (the fuzzer found the two exact tests parting ways at `mu = 4e97`); no material
/// comes near it.
pub const MU_MAX: f64 = 1e6;

/// Checks a coefficient of friction: a finite number from [`MU_MIN`] to [`MU_MAX`]. The error
/// says what was given, in the words every message about `mu` uses.
pub fn check_mu(mu: f64) -> Result<(), String> {
    if mu.is_finite() && (MU_MIN..=MU_MAX).contains(&mu) {
        Ok(())
    } else {
        Err(format!(
            "must be a finite number from {MU_MIN:e} to {MU_MAX:e}, got {}",
            polygrasp_geometry::Short(mu)
        ))
    }
}

/// The model of one point contact.
///
/// A frictional contact transmits `a n + d t` with `a > 0` and `|d| < mu a` (Coulomb, eq. 2): in
/// the plane its friction cone is exactly the two rays `n ± mu t`. A frictionless contact
/// transmits only `a n`, `a > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactModel {
    /// Coulomb friction with coefficient `mu > 0`.
    Frictional {
        /// The coefficient of friction.
        mu: f64,
    },
    /// Normal force only.
    Frictionless,
}

impl ContactModel {
    /// The coefficient of friction, `None` when frictionless.
    pub fn mu(&self) -> Option<f64> {
        match self {
            ContactModel::Frictional { mu } => Some(*mu),
            ContactModel::Frictionless => None,
        }
    }

    /// Whether the contact has friction.
    pub fn is_frictional(&self) -> bool {
        matches!(self, ContactModel::Frictional { .. })
    }

    /// `"frictional"` or `"frictionless"`, as the scene JSON spells them.
    pub fn name(&self) -> &'static str {
        match self {
            ContactModel::Frictional { .. } => "frictional",
            ContactModel::Frictionless => "frictionless",
        }
    }

    /// The number of primitive wrenches: 2 edges of the friction cone, or the one normal.
    pub fn num_primitives(&self) -> usize {
        match self {
            ContactModel::Frictional { .. } => 2,
            ContactModel::Frictionless => 1,
        }
    }
}
