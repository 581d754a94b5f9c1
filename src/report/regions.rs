//! The record of `regions`: the certified regions with their details and certificates.

use serde::Serialize;

/// One certified region as reported.
#[derive(Debug, Clone, Serialize)]
pub struct RegionSegment {
    /// The edge.
    pub edge: usize,
    /// `[s_lo, s_hi]`.
    pub s: [f64; 2],
}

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
    pub certificate: Vec<CertificateRecord>,
}

/// The witnesses of one pair.
#[derive(Debug, Clone, Serialize)]
pub struct CertificateRecord {
    /// The pair of primitive wrenches.
    pub pair: [usize; 2],
    /// `[l, min over corners of det]`, positive.
    pub positive: (usize, f64),
    /// `[l', max over corners of det]`, negative.
    pub negative: (usize, f64),
}

/// The result of `regions`.
#[derive(Debug, Clone, Serialize)]
pub struct RegionsRecord {
    /// Each region: one `{"edge", "s": [lo, hi]}` per finger, best first: by the certified lower
    /// bound of epsilon over the region, then by the shortest segment.
    pub regions: Vec<Vec<RegionSegment>>,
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
            .map(|(q, _)| {
                let r = &q.region;
                r.segments
                    .iter()
                    .map(|s| RegionSegment {
                        edge: s.edge,
                        s: [s.lo, s.hi],
                    })
                    .collect()
            })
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
                certificate: r
                    .certificate
                    .iter()
                    .map(|w| CertificateRecord {
                        pair: [w.pair.0, w.pair.1],
                        positive: w.positive,
                        negative: w.negative,
                    })
                    .collect(),
            })
            .collect(),
    }
}
