//! `best`: the grasp of largest epsilon with a certified bound, as `best --json` prints it. The
//! search is the synthesis crate's [`Problem::best`](crate::synthesis::Problem); the problem is
//! built by [`super::hand`].

/// What `best --json` prints: the object's name (when it has one), the hand's letters, the
/// search's result and the gap asked for.
#[derive(Debug, Clone, serde::Serialize)]
pub struct BestRecord<'a> {
    /// The object's name.
    pub name: Option<&'a str>,
    /// The hand, one letter per finger.
    pub models: String,
    /// The best grasp found and its certified bound.
    #[serde(flatten)]
    pub found: &'a crate::synthesis::Best,
    /// The gap asked for (`--gap`).
    pub requested_gap: f64,
}
