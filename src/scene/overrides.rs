//! What the command line lays over a scene file: contacts added or in place of the file's, and
//! the default `mu`.

use super::ContactSpec;

/// Options that the command line lays over a scene file.
#[derive(Debug, Clone, Default, PartialEq)]
#[non_exhaustive]
pub struct SceneOverrides {
    /// Contacts added after the file's own (`--contact`).
    pub contacts: Vec<ContactSpec>,
    /// The default coefficient of friction (`--mu`), in place of the scene's.
    pub mu: Option<f64>,
    /// Whether `contacts` replace the file's own instead of following them (`--contacts-only`):
    /// the file's contacts are then not read at all.
    pub replace_contacts: bool,
}

impl SceneOverrides {
    /// Contacts to add and a default `mu`.
    pub fn new(contacts: Vec<ContactSpec>, mu: Option<f64>) -> SceneOverrides {
        SceneOverrides {
            contacts,
            mu,
            replace_contacts: false,
        }
    }

    /// Contacts in place of the file's own, and a default `mu`: one object file, many grasps.
    ///
    /// ```
    /// use polygrasp::scene::{ContactSpec, Scene, SceneOverrides};
    /// let text = r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5, "contacts": [{"edge": 1, "s": 0.5}]}"#;
    /// let only = SceneOverrides::replacing(vec![ContactSpec::parse_flag("0:0.5").unwrap()], None);
    /// let scene = Scene::from_json(text, &only).unwrap();
    /// assert_eq!((scene.contacts.len(), scene.contacts[0].edge), (1, 0));
    /// ```
    pub fn replacing(contacts: Vec<ContactSpec>, mu: Option<f64>) -> SceneOverrides {
        SceneOverrides {
            contacts,
            mu,
            replace_contacts: true,
        }
    }
}
