//! Grasp synthesis for polygrasp: where should the fingers go?
//!
//! - [`hand`]: two to five fingers, each frictional or frictionless, in the paper's letters
//!   (`FNN`);
//! - [`reach`] (from `polygrasp-region`, where the planner uses it too): fingers with a size
//!   (discs clear of the object and of each other) and a smallest contact spacing, as exact sets
//!   of allowed edge parameters;
//! - [`problem`]: an object, a hand, each finger's domain (the boundary, or its own edge);
//! - [`sample`](mod@sample): feasible placements drawn *exactly* uniformly (arc length, fingers
//!   independent, conditioned on closure and the constraints) from the exact closure sets;
//! - [`best`](mod@best): the placement of largest L1 epsilon by branch and bound, with a
//!   certified upper bound over every placement;
//! - [`regions`]: certified independent regions ranked by quality: every grasp in them has
//!   epsilon at least a required value, seeded from the best grasp of their edges;
//! - [`region_search`]: the best regions of a part of any size, best-first over chains of
//!   edges;
//! - [`tolerance`]: how far each finger of a grasp may be misplaced before it can fail,
//!   certified;
//! - [`bound`]: the certified bounds of epsilon over a box of finger positions that both use.
//!
//! ```
//! use polygrasp_geometry::Polygon;
//! use polygrasp_synthesis::{best, sample, BestOptions, Hand, Problem, SampleOptions};
//!
//! let l = Polygon::from_coords(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]])?;
//! // Frictional, frictionless, frictional; discs of radius 0.1, contacts 0.2 apart.
//! let problem = Problem::new(l, None, Hand::parse("FNF", Some(0.3))?).with_reach(0.1, 0.2)?;
//! let mut placements = Vec::new();
//! let summary = sample(&problem, &SampleOptions::new(100, 42), |s| placements.push(s.clone()));
//! assert_eq!(summary.accepted, 100);
//! let found = best(&problem, &BestOptions::default())?;
//! assert!(found.upper_bound - found.epsilon <= 1e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod best;
pub mod bound;
pub mod chain;
pub mod chain_index;
mod error;
pub mod hand;
pub mod problem;
pub mod queue;
pub mod region_search;
pub mod regions;
pub mod sample;
pub mod tolerance;

pub use best::{best, Best, BestOptions};
pub use error::SynthesisError;
pub use hand::Hand;
pub use polygrasp_region::reach::{self, Reach, Reachability};
pub use polygrasp_region::set;
pub use problem::Problem;
pub use sample::{
    choose_regime, sample, sample_while, Regime, Sample, SampleOptions, SampleSummary, Sampler,
    Shortfall,
};

/// Contacts as the scene JSON writes them: `{"edge", "s", "model", "mu"}` (no `mu` for a
/// frictionless one, as a scene requires), for serializing.
#[cfg(feature = "serde")]
pub struct ContactsJson<'a>(pub &'a [polygrasp_closure::Contact]);

#[cfg(feature = "serde")]
impl serde::Serialize for ContactsJson<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{SerializeMap, SerializeSeq};
        let mut seq = serializer.serialize_seq(Some(self.0.len()))?;
        for c in self.0 {
            struct One<'b>(&'b polygrasp_closure::Contact);
            impl serde::Serialize for One<'_> {
                fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                    let c = self.0;
                    let mut m = s.serialize_map(None)?;
                    m.serialize_entry("edge", &c.edge)?;
                    m.serialize_entry("s", &c.s)?;
                    m.serialize_entry("model", c.model.name())?;
                    if let Some(mu) = c.model.mu() {
                        m.serialize_entry("mu", &mu)?;
                    }
                    m.end()
                }
            }
            seq.serialize_element(&One(c))?;
        }
        seq.end()
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Best {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = serializer.serialize_struct("Best", 7)?;
        st.serialize_field("contacts", &self.contacts.as_deref().map(ContactsJson))?;
        st.serialize_field("epsilon", &self.epsilon)?;
        st.serialize_field("upper_bound", &self.upper_bound)?;
        st.serialize_field("gap", &(self.upper_bound - self.epsilon))?;
        st.serialize_field("boxes", &self.boxes)?;
        st.serialize_field("assignments", &self.assignments)?;
        st.serialize_field("complete", &self.complete)?;
        st.end()
    }
}
