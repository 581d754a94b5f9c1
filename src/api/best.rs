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
    /// Fingers (from 1) within [`AT_VERTEX`] of an edge's length of a vertex: the supremum of
    /// epsilon often sits at a corner, where no real finger can stand (`--edge-margin D` keeps
    /// every contact D from the vertices).
    pub at_vertex: Vec<usize>,
}

/// How close to a vertex, as a share of the edge's length, a contact of `best` is flagged.
pub const AT_VERTEX: f64 = 0.01;

/// The fingers (from 1) of `contacts` within [`AT_VERTEX`] of a vertex along their edges.
///
/// ```
/// use polygrasp::closure::Contact;
/// let c = [Contact::frictional(0, 0.5, 0.4), Contact::frictional(1, 0.998, 0.4)];
/// assert_eq!(polygrasp::api::best::at_vertex(&c), [2]);
/// ```
pub fn at_vertex(contacts: &[crate::closure::Contact]) -> Vec<usize> {
    contacts
        .iter()
        .enumerate()
        .filter(|(_, c)| c.s.min(1.0 - c.s) < AT_VERTEX)
        .map(|(i, _)| i + 1)
        .collect()
}
