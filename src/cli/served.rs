//! A verb run for `serve`, in the server's process: its scene is the request's body (named
//! [`BODY`] where the command line names a file), what it prints is kept as the response, and
//! it reads and writes no file. The verbs do not know they are served: the scene file, the
//! standard output and the figure file are the three places that ask.

use std::cell::RefCell;
use std::path::Path;

/// The scene path a served verb is given: its messages name the request (`request: vertices:
/// ...`), as the command line's name the file.
pub const BODY: &str = "request";

struct Request {
    body: Vec<u8>,
    /// What the verb printed, as bytes (a writer may split a character across two writes),
    /// read as UTF-8 once the verb is done.
    out: Vec<u8>,
}

thread_local! {
    static REQUEST: RefCell<Option<Request>> = const { RefCell::new(None) };
}

/// Runs `work` (a verb) as served on this thread: its scene is `body`; returns what it returned
/// and what it printed.
pub fn run<T>(body: Vec<u8>, work: impl FnOnce() -> T) -> (T, String) {
    REQUEST.with(|r| {
        *r.borrow_mut() = Some(Request {
            body,
            out: Vec::new(),
        })
    });
    // Taken back even if the verb panics: the thread serves the next request clean.
    struct Clear;
    impl Drop for Clear {
        fn drop(&mut self) {
            REQUEST.with(|r| r.borrow_mut().take());
        }
    }
    let clear = Clear;
    let value = work();
    let out = REQUEST.with(|r| r.borrow_mut().as_mut().map(|q| std::mem::take(&mut q.out)));
    drop(clear);
    let out = out.unwrap_or_default();
    let text = String::from_utf8(out)
        .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned());
    (value, text)
}

/// Whether a verb is being served on this thread.
pub fn serving() -> bool {
    REQUEST.with(|r| r.borrow().is_some())
}

/// While serving: the body for the path [`BODY`], and an error for any other path (a served
/// verb reads no file). `None` when not serving.
pub fn read(path: &Path) -> Option<Result<String, String>> {
    REQUEST.with(|r| {
        r.borrow().as_ref().map(|q| {
            if path == Path::new(BODY) {
                String::from_utf8(q.body.clone())
                    .map_err(|e| format!("{BODY}: cannot read: not UTF-8 ({e})"))
            } else {
                Err(format!(
                    "{}: the server reads no file: give the scene as the request's body",
                    path.display()
                ))
            }
        })
    })
}

/// While serving: the body's bytes for a path named [`BODY`] with any extension (`request.png`:
/// the extension tells `import` the format), and an error for any other path. `None` when not
/// serving.
pub fn read_bytes(path: &Path) -> Option<Result<Vec<u8>, String>> {
    REQUEST.with(|r| {
        r.borrow().as_ref().map(|q| {
            if path.file_stem() == Some(std::ffi::OsStr::new(BODY))
                && path.parent() == Some(Path::new(""))
            {
                Ok(q.body.clone())
            } else {
                Err(format!(
                    "{}: the server reads no file: give the part as the request's body",
                    path.display()
                ))
            }
        })
    })
}

/// While serving, keeps `text` as the verb's output and returns true; false when not serving.
pub fn print(text: &str) -> bool {
    print_bytes(text.as_bytes())
}

/// [`print`] of bytes as a writer gives them: a character may end in the next ones.
pub fn print_bytes(bytes: &[u8]) -> bool {
    REQUEST.with(|r| match r.borrow_mut().as_mut() {
        Some(q) => {
            q.out.extend_from_slice(bytes);
            true
        }
        None => false,
    })
}

#[cfg(test)]
mod tests {
    use std::io::Write;

    #[test]
    fn a_character_split_across_two_writes_is_kept_whole() {
        let text = "sample \u{e9}\u{2192} \u{1f9ea}\n";
        let bytes = text.as_bytes();
        for cut in 0..=bytes.len() {
            let ((), out) = super::run(Vec::new(), || {
                let mut w = crate::output::stdout_writer();
                w.write_all(&bytes[..cut]).unwrap();
                w.write_all(&bytes[cut..]).unwrap();
                w.flush().unwrap();
            });
            assert_eq!(out, text, "cut at byte {cut}");
        }
    }
}
