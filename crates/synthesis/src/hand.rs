//! A hand: how many fingers, and each one's contact model, in the paper's letters.

use crate::SynthesisError;
use polygrasp_closure::model::check_mu;
use polygrasp_closure::ContactModel;

/// The fewest fingers a hand may have: two frictional fingers can hold a planar object.
pub const MIN_FINGERS: usize = 2;
/// The most fingers a hand may have.
pub const MAX_FINGERS: usize = 5;

/// The fingers' contact models, finger 1 first.
///
/// The paper names a three-fingered hand by one letter per finger, `F` frictional and `N`
/// frictionless: `FNN` is its Fig. 2.b. [`Hand::parse`] reads that notation, for two to five
/// fingers, with one coefficient `mu` shared by the frictional fingers.
///
/// ```
/// use polygrasp_synthesis::Hand;
/// let hand = Hand::parse("FNN", Some(0.5)).unwrap();
/// assert_eq!(hand.fingers(), 3);
/// assert_eq!(hand.letters(), "FNN");
/// assert!(Hand::parse("FXN", Some(0.5)).is_err());
/// assert!(Hand::parse("FF", None).is_err()); // frictional fingers need a mu
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Hand {
    models: Vec<ContactModel>,
}

impl Hand {
    /// A hand from the paper's letters (`F` frictional, `N` frictionless; case-insensitive), with
    /// `mu` the coefficient of the frictional fingers.
    pub fn parse(letters: &str, mu: Option<f64>) -> Result<Hand, SynthesisError> {
        let mut models = Vec::with_capacity(letters.len());
        for (i, c) in letters.chars().enumerate() {
            models.push(match c.to_ascii_uppercase() {
                'F' => {
                    let mu = mu.ok_or(SynthesisError::NoMu)?;
                    check_mu(mu).map_err(|m| SynthesisError::Mu { message: m })?;
                    ContactModel::Frictional { mu }
                }
                'N' => ContactModel::Frictionless,
                _ => {
                    return Err(SynthesisError::Letter {
                        letter: c,
                        finger: i,
                    })
                }
            });
        }
        Hand::new(models)
    }

    /// A hand of the given models.
    pub fn new(models: Vec<ContactModel>) -> Result<Hand, SynthesisError> {
        if !(MIN_FINGERS..=MAX_FINGERS).contains(&models.len()) {
            return Err(SynthesisError::Fingers {
                found: models.len(),
            });
        }
        for m in &models {
            if let Some(mu) = m.mu() {
                check_mu(mu).map_err(|m| SynthesisError::Mu { message: m })?;
            }
        }
        Ok(Hand { models })
    }

    /// The models, finger 1 first.
    pub fn models(&self) -> &[ContactModel] {
        &self.models
    }

    /// How many fingers.
    pub fn fingers(&self) -> usize {
        self.models.len()
    }

    /// Whether any placement of this hand can have closure at all: it needs at least four
    /// primitive wrenches (two per frictional finger, one per frictionless), as fewer vectors
    /// never positively span R^3. Three frictionless fingers, or one of each model, cannot.
    ///
    /// ```
    /// use polygrasp_synthesis::Hand;
    /// assert!(!Hand::parse("NNN", None).unwrap().can_hold());
    /// assert!(Hand::parse("FF", Some(0.3)).unwrap().can_hold());
    /// ```
    pub fn can_hold(&self) -> bool {
        self.models
            .iter()
            .map(|m| m.num_primitives())
            .sum::<usize>()
            >= 4
    }

    /// The paper's letters: `F` frictional, `N` frictionless.
    pub fn letters(&self) -> String {
        self.models
            .iter()
            .map(|m| if m.is_frictional() { 'F' } else { 'N' })
            .collect()
    }
}
