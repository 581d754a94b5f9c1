//! `forces`: contact forces that apply a wrench, by the paper's Lemma, and the minimum-squeeze
//! ones.

use super::VerbError;
use crate::closure::forces::{contact_forces, ForcesError};
use crate::scene::Scene;
use serde::Serialize;

/// The forces of the scene's grasp (two or three contacts) that apply `wrench` (moment about the
/// center), or why there are none ([`ForcesRecord::None`]: no closure, or the boundary; the
/// command line's exit 1).
///
/// ```
/// use polygrasp::api::forces::ForcesRecord;
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::api::forces::forces;
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 2, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let ForcesRecord::Found(found) = forces(&scene, [0.0, 1.0, 0.0]).unwrap() else { panic!() };
/// assert_eq!(found.asked, [0.0, 1.0, 0.0]);
/// assert!(found.normal_forces.iter().all(|&a| a > 0.0));
/// ```
pub fn forces(scene: &Scene, wrench: [f64; 3]) -> Result<ForcesRecord, VerbError> {
    super::check_wrench_flag(wrench)?;
    if !(2..=3).contains(&scene.contacts.len()) {
        return Err(VerbError::scene(format!(
            "contacts: forces covers grasps of two or three contacts, the scene has {}",
            scene.contacts.len()
        )));
    }
    // In the frame computed on (a clockwise file's mirror) and back.
    let mirror = |w| scene.polygon.given_wrench(w);
    let result = contact_forces(&scene.grasp, mirror(wrench))
        .map(|mut r| {
            r.wrench = mirror(r.wrench);
            r
        })
        .map_err(|e| match e {
            ForcesError::NoClosure { fx, fy, mz } => {
                let [fx, fy, mz] = mirror([fx, fy, mz]);
                ForcesError::NoClosure { fx, fy, mz }
            }
            e => e,
        });
    Ok(forces_record(wrench, &result))
}

/// The result of `forces`: the forces found, or why there are none.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum ForcesRecord {
    /// Forces that apply the wrench.
    Found(ForcesFound),
    /// No forces apply it (no closure) or they would be unbounded (the boundary).
    None(ForcesNone),
}

/// Contact forces that apply the wrench asked for.
#[derive(Debug, Clone, Serialize)]
pub struct ForcesFound {
    /// `true`.
    pub found: bool,
    /// The wrench asked for, `(F_x, F_y, M_z)` about the center.
    pub asked: [f64; 3],
    /// `a_i`, the normal forces, finger 1 first.
    pub normal_forces: Vec<f64>,
    /// `d_i`, the tangential forces, along the edge toward increasing `s` (0 at frictionless
    /// fingers).
    pub tangential_forces: Vec<f64>,
    /// The `k` chosen (eq. 4).
    pub k: f64,
    /// The Lemma's bound on `k`: any larger `k` works.
    pub k_min: f64,
    /// The wrench the forces apply.
    pub applied: [f64; 3],
    /// The particular solution `(a_pi, d_pi)`.
    pub particular: ForcesPair,
    /// The internal force `(a_hi, d_hi)` (the homogeneous solution of eq. 4).
    pub internal: ForcesPair,
    /// The forces with the smallest largest normal force (cones closed), for comparison.
    pub min_squeeze: ForcesPair,
}

/// Why no contact forces apply the wrench.
#[derive(Debug, Clone, Serialize)]
pub struct ForcesNone {
    /// `false`.
    pub found: bool,
    /// The wrench asked for.
    pub asked: [f64; 3],
    /// `no-closure` or `boundary`, as `check` says.
    pub status: &'static str,
    /// The reason, in words.
    pub reason: String,
    /// Without closure: a wrench that no contact forces can apply, nor any positive multiple
    /// of it (`null` at the boundary).
    pub unreachable: Option<[f64; 3]>,
}

/// Normal and tangential forces.
#[derive(Debug, Clone, Serialize)]
pub struct ForcesPair {
    /// Normal forces.
    pub normal_forces: Vec<f64>,
    /// Tangential forces.
    pub tangential_forces: Vec<f64>,
}

fn pair(f: &polygrasp_closure::forces::ContactForces) -> ForcesPair {
    ForcesPair {
        normal_forces: f.normal.clone(),
        tangential_forces: f.tangential.clone(),
    }
}

/// Makes the record of a forces query: the forces, or why there are none.
pub fn forces_record(
    asked: [f64; 3],
    r: &Result<polygrasp_closure::forces::ForcesReport, polygrasp_closure::forces::ForcesError>,
) -> ForcesRecord {
    use polygrasp_closure::forces::ForcesError;
    match r {
        Ok(r) => ForcesRecord::Found(ForcesFound {
            found: true,
            asked,
            normal_forces: r.forces.normal.clone(),
            tangential_forces: r.forces.tangential.clone(),
            k: r.k,
            k_min: r.k_min,
            applied: r.wrench,
            particular: pair(&r.particular),
            internal: pair(&r.homogeneous),
            min_squeeze: pair(&r.min_squeeze),
        }),
        Err(e) => ForcesRecord::None(ForcesNone {
            found: false,
            asked,
            status: match e {
                ForcesError::Boundary => "boundary",
                ForcesError::BelowRounding => "closure",
                _ => "no-closure",
            },
            reason: e.to_string(),
            unreachable: match e {
                ForcesError::NoClosure { fx, fy, mz } => Some([*fx, *fy, *mz]),
                _ => None,
            },
        }),
    }
}

impl ForcesRecord {
    /// Whether forces were found.
    pub fn found(&self) -> bool {
        matches!(self, ForcesRecord::Found(_))
    }
}
