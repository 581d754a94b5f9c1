//! `slide`: where one finger may slide, the others fixed, with closure kept (the paper's §3).

use super::VerbError;
use crate::closure::ContactModel;
use crate::report::{slide_record, SlideRecord};
use crate::scene::{parse_model, Scene};

/// The slide intervals of finger `finger` (from 1) of the scene's grasp of two to five contacts,
/// the others held, the finger `model` (a unique prefix of `frictional` or `frictionless`) while
/// it slides. Exact for any number of fingers: every determinant is affine in the moving
/// finger's `s`. The paper's segments and one-internal-force regions are given for three.
///
/// ```
/// use polygrasp::scene::{Scene, SceneOverrides};
/// use polygrasp::verb::slide::slide;
///
/// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5,
///                "contacts": [{"edge": 0, "s": 0.5}, {"edge": 1, "s": 0.5}, {"edge": 3, "s": 0.5}]}"#;
/// let scene = Scene::from_json(text, &SceneOverrides::default()).unwrap();
/// let record = slide(&scene, 1, "frictional").unwrap();
/// assert_eq!(record.finger, 1);
/// ```
pub fn slide(scene: &Scene, finger: usize, model: &str) -> Result<SlideRecord, VerbError> {
    let frictional =
        parse_model(model, true).map_err(|e| VerbError::flag(format!("--model: {e}")))?;
    super::require_fingers(scene, "slide")?;
    let k = scene.contacts.len();
    if !(1..=k).contains(&finger) {
        return Err(VerbError::flag(format!(
            "--finger: must be from 1 to {k} (the scene's fingers), got {finger}"
        )));
    }
    let index = finger - 1;
    let model = if frictional {
        let mu = scene.contacts[index]
            .model
            .mu()
            .or(scene.default_mu)
            .ok_or_else(|| {
                VerbError::flag(format!(
                    "--model frictional: finger {finger} has no mu: give --mu or the scene's mu"
                ))
            })?;
        ContactModel::Frictional { mu }
    } else {
        ContactModel::Frictionless
    };
    let r = crate::region::slide(&scene.grasp, index, model).map_err(VerbError::flag)?;
    Ok(slide_record(scene, &r))
}
