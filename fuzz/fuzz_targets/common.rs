//! What the targets that sweep share: arbitrary bytes taken as a scene with exactly three
//! contacts.

use polygrasp::scene::{Scene, SceneOverrides};

/// The input as text (for messages) and the scene it is, when it is a valid scene with three
/// contacts.
pub fn three_contact_scene(data: &[u8]) -> Option<(String, Scene)> {
    let text = String::from_utf8_lossy(data).into_owned();
    let scene = Scene::from_json(&text, &SceneOverrides::default()).ok()?;
    (scene.contacts.len() == 3).then_some((text, scene))
}
