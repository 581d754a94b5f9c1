//! The record of `regions`: the certified regions with their details and certificates.

use polygrasp_region::certify::{Segment, Witness};
use serde::Serialize;

/// The details of one certified region.
#[derive(Debug, Clone, Serialize)]
pub struct RegionDetail {
    /// Arc lengths of the segments, finger 1 first.
    pub lengths: Vec<f64>,
    /// The shortest of them (what is maximised).
    pub shortest: f64,
    /// L1 epsilon at the box's worst corner.
    pub epsilon_worst_corner: f64,
    /// The seed grasp's edge parameters.
    pub seed: Vec<f64>,
    /// `grasp` (the scene's contacts) or `best grasp` (the best grasp of the edges).
    pub seeded_from: &'static str,
    /// A certified lower bound of L1 epsilon over every grasp of the region: the ranking's key.
    pub epsilon_lower_bound: f64,
    /// The seed grasp's L1 epsilon.
    pub seed_epsilon: f64,
    /// For each pair of primitive wrenches `[j, k]`, the witnesses `[l, smallest unit
    /// determinant]` positive and `[l', largest]` negative on the whole box.
    pub certificate: Vec<Witness>,
}

/// The result of `regions`.
#[derive(Debug, Clone, Serialize)]
pub struct RegionsRecord {
    /// Each region: one `{"edge", "s": [lo, hi]}` per finger, best first: by the certified lower
    /// bound of epsilon over the region, then by the shortest segment.
    pub regions: Vec<Vec<Segment>>,
    /// The same regions' lengths, epsilon bounds and certificates.
    pub details: Vec<RegionDetail>,
    /// How many regions were found (more than listed with `--top`).
    pub found: usize,
    /// The epsilon every grasp of every region has at least (`--min-epsilon`, 0 for closure).
    pub min_epsilon: f64,
}

/// Makes the record of certified regions, each with where its seed came from.
pub fn regions_record<const K: usize>(
    polygon: &polygrasp_geometry::Polygon,
    regions: &[(polygrasp_synthesis::regions::QualityRegion<K>, &'static str)],
) -> RegionsRecord {
    RegionsRecord {
        found: regions.len(),
        min_epsilon: 0.0,
        regions: regions
            .iter()
            .map(|(q, _)| q.region.segments.to_vec())
            .collect(),
        details: regions
            .iter()
            .map(|(q, from)| (&q.region, q, from))
            .map(|(r, q, from)| RegionDetail {
                epsilon_lower_bound: q.epsilon_lower_bound,
                seed_epsilon: q.seed_epsilon,
                lengths: r.lengths(polygon).to_vec(),
                shortest: polygrasp_region::certify::shortest(r, polygon),
                epsilon_worst_corner: r.epsilon_worst_corner,
                seed: r.seed.to_vec(),
                seeded_from: from,
                certificate: r.certificate.clone(),
            })
            .collect(),
    }
}
