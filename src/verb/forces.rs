//! `forces`: contact forces that apply a wrench, by the paper's Lemma, and the minimum-squeeze
//! ones.

use super::VerbError;
use crate::closure::forces::{contact_forces, ForcesError};
use crate::report::{forces_record, ForcesRecord};
use crate::scene::Scene;

/// The forces of the scene's grasp (two or three contacts) that apply `wrench` (moment about the
/// center), or why there are none ([`ForcesRecord::None`]: no closure, or the boundary; the
/// command line's exit 1).
///
/// ```
/// use polygrasp::report::ForcesRecord;
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::verb::forces::forces;
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 2, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let ForcesRecord::Found(found) = forces(&scene, [0.0, 1.0, 0.0]).unwrap() else { panic!() };
/// assert_eq!(found.asked, [0.0, 1.0, 0.0]);
/// assert!(found.normal_forces.iter().all(|&a| a > 0.0));
/// ```
pub fn forces(scene: &Scene, wrench: [f64; 3]) -> Result<ForcesRecord, VerbError> {
    super::check_wrench(
        &format!("--wrench {},{},{}", wrench[0], wrench[1], wrench[2]),
        wrench,
    )?;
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
