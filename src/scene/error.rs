//! What can be wrong with a scene: the field it is about and what is wrong with it.

use serde_json::value::RawValue;
use std::fmt;
use thiserror::Error;

/// An error in a scene: the field (or flag) it is about and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{}{message}", if field.is_empty() { String::new() } else { format!("{field}: ") })]
pub struct SceneError {
    /// The field path (`contacts[1].s`), the flag (`--contact 0:2`), or empty for the document.
    pub field: String,
    /// What is wrong, in lowercase.
    pub message: String,
}

impl SceneError {
    pub(crate) fn new(field: impl Into<String>, message: impl fmt::Display) -> SceneError {
        SceneError {
            field: field.into(),
            message: message.to_string(),
        }
    }
}

/// What can go wrong reading a scene before its fields are known: the `id` if it could be read,
/// for batch records, and the error.
#[derive(Debug, Clone)]
pub struct SceneFailure {
    /// The document's `id`, when the document was JSON enough to have one, as written.
    pub id: Option<Box<RawValue>>,
    /// What is wrong.
    pub error: SceneError,
}
