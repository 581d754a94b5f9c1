//! `forces`: contact forces that apply a wrench, by the paper's Lemma, and the minimum-squeeze
//! ones.

use super::VerbError;
use crate::closure::forces::{contact_forces, ForcesError};
use crate::report::{forces_record, ForcesRecord};
use crate::scene::Scene;

/// The forces of the scene's grasp (two or three contacts) that apply `wrench` (moment about the
/// center): `Ok(Err(_))` when no forces the models allow apply it (the command line's exit 1).
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::verb::forces::forces;
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 2, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let record = forces(&scene, [0.0, 1.0, 0.0]).unwrap().unwrap();
/// assert_eq!(record.asked, [0.0, 1.0, 0.0]);
/// assert!(record.normal.iter().all(|&a| a > 0.0));
/// ```
pub fn forces(
    scene: &Scene,
    wrench: [f64; 3],
) -> Result<Result<ForcesRecord, ForcesError>, VerbError> {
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
    Ok(contact_forces(&scene.grasp, mirror(wrench))
        .map(|mut r| {
            r.wrench = mirror(r.wrench);
            forces_record(wrench, &r)
        })
        .map_err(|e| match e {
            ForcesError::NoClosure { fx, fy, mz } => {
                let [fx, fy, mz] = mirror([fx, fy, mz]);
                ForcesError::NoClosure { fx, fy, mz }
            }
            e => e,
        }))
}
