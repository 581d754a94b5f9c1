//! The command line's one kind of failure: one line on stderr, exit 2.

/// A user-facing failure: one line, exit 2.
pub struct Fail(pub String);

/// A failure with this message.
pub fn fail(msg: impl std::fmt::Display) -> Fail {
    Fail(msg.to_string())
}

/// A verb's error as the command line prints it for the scene `file`.
pub fn in_file(e: &polygrasp::api::VerbError, file: &str) -> Fail {
    fail(e.in_file(file))
}
