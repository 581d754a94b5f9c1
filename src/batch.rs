//! `batch`: NDJSON scenes in, one result line per input line out, in input order.
//!
//! Lines are read in chunks and checked in parallel (rayon) while the next chunk is read and the
//! last one written, so memory stays bounded by a few chunks, whatever the input's length. Every input line
//! gives exactly one output line: a bad line (malformed JSON, invalid scene, empty, not UTF-8,
//! longer than [`MAX_LINE`]) gives `{"id": ..., "line": N, "error": "..."}` and the run goes on.

use crate::api::check::check_scene;
use crate::api::Method;
use crate::closure::CheckOptions;
use crate::scene::{Scene, SceneOverrides};
use rayon::prelude::*;
use serde::Serialize;
use std::io::{self, BufRead, Write};

/// The longest line read; the rest of a longer line is skipped and the line is an error record.
pub const MAX_LINE: usize = 16 << 20;

/// Lines per parallel chunk, at most.
pub const CHUNK_LINES: usize = 4096;

/// Bytes of input per chunk, at most (a chunk ends after the line that reaches it): with three
/// chunks in flight, memory stays about `3 (CHUNK_BYTES + MAX_LINE)` for the input, 100 MB,
/// whatever the lines' lengths.
pub const CHUNK_BYTES: usize = 16 << 20;

/// Input that can tell whether more of it is at hand without blocking, so that a batch answers
/// what it has read when its input pauses (a script writing one scene and waiting for its
/// answer), instead of waiting for a full chunk.
pub trait Input: BufRead {
    /// Whether bytes are buffered: reading them will not block.
    fn has_buffered(&self) -> bool;
}

impl<R: io::Read> Input for io::BufReader<R> {
    fn has_buffered(&self) -> bool {
        !self.buffer().is_empty()
    }
}

impl Input for &[u8] {
    fn has_buffered(&self) -> bool {
        !self.is_empty()
    }
}

/// Options of [`run`].
#[derive(Debug, Clone, Default)]
#[non_exhaustive]
pub struct BatchOptions {
    /// Laid over every line's scene (`--mu`).
    pub overrides: SceneOverrides,
    /// The check options (epsilon metric).
    pub check: CheckOptions,
    /// The closure test.
    pub method: Method,
    /// Add `critical_mu` to every line.
    pub critical_mu: bool,
    /// Add `metrics` to every line.
    pub metrics: bool,
    /// Only these fields, in this order, on each answer line (`--fields`); every field when
    /// `None`. Error lines are the same either way.
    pub fields: Option<Vec<Field>>,
}

/// A field of a batch answer line, as `--fields` names it (the JSON key).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// `id`, the line's own, when it has one.
    Id,
    /// `name`, the scene's, when it has one.
    Name,
    /// `status`.
    Status,
    /// `closure`.
    Closure,
    /// `boundary_reason`, at the boundary.
    BoundaryReason,
    /// `epsilon`.
    Epsilon,
    /// `epsilon_metric`.
    EpsilonMetric,
    /// `configuration`.
    Configuration,
    /// `focus`.
    Focus,
    /// `method`.
    Method,
    /// `center`.
    Center,
    /// `rho`.
    Rho,
    /// `contacts`.
    Contacts,
    /// `critical_mu` (computed when named).
    CriticalMu,
    /// `metrics` (computed when named).
    Metrics,
}

impl Field {
    /// Every field with its name, in the full line's order.
    pub const ALL: [(&'static str, Field); 15] = [
        ("id", Field::Id),
        ("name", Field::Name),
        ("status", Field::Status),
        ("closure", Field::Closure),
        ("boundary_reason", Field::BoundaryReason),
        ("epsilon", Field::Epsilon),
        ("epsilon_metric", Field::EpsilonMetric),
        ("configuration", Field::Configuration),
        ("focus", Field::Focus),
        ("method", Field::Method),
        ("center", Field::Center),
        ("rho", Field::Rho),
        ("contacts", Field::Contacts),
        ("critical_mu", Field::CriticalMu),
        ("metrics", Field::Metrics),
    ];

    /// The fields of a comma-separated list, or the message saying which name is not one.
    ///
    /// ```
    /// use polygrasp::batch::Field;
    /// assert_eq!(Field::parse_list("id,status,epsilon").unwrap(), [Field::Id, Field::Status, Field::Epsilon]);
    /// assert!(Field::parse_list("id,colour").unwrap_err().contains("'colour' is not a field"));
    /// ```
    pub fn parse_list(text: &str) -> Result<Vec<Field>, String> {
        let names: Vec<&str> = Field::ALL.iter().map(|(n, _)| *n).collect();
        let mut out = Vec::new();
        for name in text.split(',').map(str::trim) {
            let Some(&(_, f)) = Field::ALL.iter().find(|(n, _)| *n == name) else {
                return Err(format!(
                    "'{name}' is not a field of an answer line: use {}",
                    names.join(", ")
                ));
            };
            if out.contains(&f) {
                return Err(format!("'{name}' is named twice"));
            }
            out.push(f);
        }
        Ok(out)
    }
}

/// A record written with only some of its fields, in their order (absent optional ones left out,
/// as the full line leaves them out).
struct Selected<'a>(&'a crate::api::check::CheckRecord, &'a [Field]);

impl Serialize for Selected<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let r = self.0;
        let mut m = serializer.serialize_map(None)?;
        for f in self.1 {
            match f {
                Field::Id => {
                    if let Some(id) = &r.id {
                        m.serialize_entry("id", id)?;
                    }
                }
                Field::Name => {
                    if let Some(name) = &r.name {
                        m.serialize_entry("name", name)?;
                    }
                }
                Field::Status => m.serialize_entry("status", r.status)?,
                Field::Closure => m.serialize_entry("closure", &r.closure)?,
                Field::BoundaryReason => {
                    if let Some(reason) = &r.boundary_reason {
                        m.serialize_entry("boundary_reason", reason)?;
                    }
                }
                Field::Epsilon => m.serialize_entry("epsilon", &r.epsilon)?,
                Field::EpsilonMetric => m.serialize_entry("epsilon_metric", r.epsilon_metric)?,
                Field::Configuration => m.serialize_entry("configuration", &r.configuration)?,
                Field::Focus => m.serialize_entry("focus", &r.focus)?,
                Field::Method => m.serialize_entry("method", r.method)?,
                Field::Center => m.serialize_entry("center", &r.center)?,
                Field::Rho => m.serialize_entry("rho", &r.rho)?,
                Field::Contacts => m.serialize_entry("contacts", &r.contacts)?,
                Field::CriticalMu => {
                    if let Some(c) = &r.critical_mu {
                        m.serialize_entry("critical_mu", c)?;
                    }
                }
                Field::Metrics => {
                    if let Some(x) = &r.metrics {
                        m.serialize_entry("metrics", x)?;
                    }
                }
            }
        }
        m.end()
    }
}

impl BatchOptions {
    /// Overrides for every line and the check options, with the default method.
    pub fn new(overrides: SceneOverrides, check: CheckOptions) -> BatchOptions {
        BatchOptions {
            overrides,
            check,
            method: Method::default(),
            critical_mu: false,
            metrics: false,
            fields: None,
        }
    }
}

/// What a batch run saw.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BatchStats {
    /// Lines read (and written).
    pub lines: u64,
    /// Lines that were error records.
    pub errors: u64,
}

/// One input line as read: its bytes in the chunk's buffer, or too long to keep (its first
/// [`KEPT_OF_LONG`] bytes kept, for the id it begins with).
#[derive(Clone)]
enum Line {
    Text(std::ops::Range<usize>),
    TooLong(Vec<u8>),
}

/// The bytes kept of a line too long to read, for the id it may begin with.
const KEPT_OF_LONG: usize = 4096;

/// A chunk of input lines, their bytes in one buffer (no allocation per line).
#[derive(Default)]
struct Chunk {
    data: Vec<u8>,
    lines: Vec<Line>,
}

impl Chunk {
    /// A line's bytes, or (too long) the first of them.
    fn bytes<'a>(&'a self, line: &'a Line) -> Result<&'a [u8], &'a [u8]> {
        match line {
            Line::Text(r) => Ok(&self.data[r.clone()]),
            Line::TooLong(kept) => Err(kept),
        }
    }
}

#[derive(Serialize)]
struct ErrorRecord<'a> {
    /// As on a good line: present when the input line had one (and could be read so far).
    #[serde(skip_serializing_if = "Option::is_none")]
    id: Option<Box<serde_json::value::RawValue>>,
    line: u64,
    error: &'a str,
}

/// Reads one line of at most [`MAX_LINE`] bytes (without its `\n` or `\r\n`, which do not
/// count) onto the end of `data`, or `None` at the end.
fn read_line(input: &mut impl BufRead, data: &mut Vec<u8>) -> io::Result<Option<Line>> {
    let start = data.len();
    let mut too_long: Option<Vec<u8>> = None;
    let mut any = false;
    loop {
        let available = match input.fill_buf() {
            Ok(b) => b,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if available.is_empty() {
            break;
        }
        any = true;
        let (take, done) = match memchr::memchr(b'\n', available) {
            Some(i) => (i + 1, true),
            None => (available.len(), false),
        };
        if too_long.is_none() {
            // Room for the line, a `\r` and the `\n`; a longer one is cut below.
            let room = (MAX_LINE + 1).saturating_sub(data.len() - start);
            if take > room + usize::from(done) {
                let mut kept = data[start..].to_vec();
                kept.extend_from_slice(&available[..take.min(KEPT_OF_LONG)]);
                kept.truncate(KEPT_OF_LONG);
                too_long = Some(kept);
                data.truncate(start);
            } else {
                data.extend_from_slice(&available[..take]);
            }
        }
        input.consume(take);
        if done {
            break;
        }
    }
    if !any {
        return Ok(None);
    }
    if let Some(kept) = too_long {
        return Ok(Some(Line::TooLong(kept)));
    }
    if data.len() > start && data.last() == Some(&b'\n') {
        data.pop();
        if data.len() > start && data.last() == Some(&b'\r') {
            data.pop();
        }
    }
    if data.len() - start > MAX_LINE {
        let kept = data[start..start + KEPT_OF_LONG].to_vec();
        data.truncate(start);
        return Ok(Some(Line::TooLong(kept)));
    }
    Ok(Some(Line::Text(start..data.len())))
}

/// The id a line begins with (`{"id": VALUE, ...`), read from its first bytes alone.
fn leading_id(kept: &[u8]) -> Option<Box<serde_json::value::RawValue>> {
    let text = match std::str::from_utf8(kept) {
        Ok(t) => t,
        // A cut inside a character: the whole ones before it.
        Err(e) => std::str::from_utf8(&kept[..e.valid_up_to()]).ok()?,
    };
    let rest = text.trim_start().strip_prefix('{')?.trim_start();
    let rest = rest
        .strip_prefix("\"id\"")?
        .trim_start()
        .strip_prefix(':')?;
    let mut values =
        serde_json::Deserializer::from_str(rest).into_iter::<&serde_json::value::RawValue>();
    let value = values.next()?.ok()?;
    serde_json::value::RawValue::from_string(value.get().to_string()).ok()
}

/// Appends the output line (with its newline) for input line `number` to `out`; returns whether
/// it is an error record.
fn process(
    line: Result<&[u8], &[u8]>,
    number: u64,
    options: &BatchOptions,
    out: &mut Vec<u8>,
) -> bool {
    let mut error = |id: Option<Box<serde_json::value::RawValue>>, msg: &str| {
        let rec = ErrorRecord {
            id,
            line: number,
            error: msg,
        };
        serde_json::to_writer(&mut *out, &rec).expect("error records serialise");
        out.push(b'\n');
        true
    };
    let bytes = match line {
        Ok(bytes) => bytes,
        Err(kept) => {
            return error(
                leading_id(kept),
                &format!("line is longer than {MAX_LINE} bytes"),
            )
        }
    };
    let Ok(text) = std::str::from_utf8(bytes) else {
        return error(None, "line is not valid UTF-8");
    };
    if text.trim().is_empty() {
        return error(None, "empty line: expected a scene");
    }
    let scene = match Scene::from_json(text, &options.overrides) {
        Ok(s) => s,
        Err(f) => return error(f.id, &f.error.to_string()),
    };
    if scene.contacts.is_empty() {
        return error(scene.id, "contacts: the scene has no contacts");
    }
    match check_scene(&scene, options.method, &options.check, false) {
        Ok((mut record, _)) => {
            let named = |f: Field| options.fields.as_ref().is_some_and(|x| x.contains(&f));
            if options.metrics || named(Field::Metrics) {
                record.metrics = Some(crate::closure::metrics::metrics(&scene.grasp));
            }
            if options.critical_mu || named(Field::CriticalMu) {
                record.critical_mu = Some(
                    crate::closure::critical::critical_mu(&scene.polygon, &scene.grasp).value(),
                );
            }
            match &options.fields {
                Some(fields) => serde_json::to_writer(&mut *out, &Selected(&record, fields)),
                None => serde_json::to_writer(&mut *out, &record),
            }
            .expect("records serialise");
            out.push(b'\n');
            false
        }
        Err(e) => error(scene.id, &e.to_string()),
    }
}

/// Lines per parallel task: each writes its lines into one buffer.
const TASK_LINES: usize = 256;

/// Runs a batch from `input` to `output`, calling `progress` with the running line count after
/// each chunk. Returns when the input ends; an output error (a closed pipe) is returned as is.
///
/// Three stages overlap: a thread reads chunks of up to [`CHUNK_LINES`] lines and
/// [`CHUNK_BYTES`] bytes (fewer when the input pauses: what has arrived is answered at once), the calling thread
/// checks each chunk in parallel (rayon), and a thread writes the results, each stage handing
/// the next at most one chunk ahead (bounded channels), so memory stays a few chunks whatever
/// the input's length, and reading and writing no longer leave the cores idle. Input and output
/// buffers go round (a fresh buffer of a megabyte per chunk costs a page fault per page).
pub fn run<R, W>(
    input: R,
    output: W,
    options: &BatchOptions,
    mut progress: impl FnMut(u64),
) -> io::Result<BatchStats>
where
    R: Input + Send,
    W: Write + Send,
{
    use std::sync::mpsc::sync_channel;
    let (to_check, chunks) = sync_channel::<io::Result<Chunk>>(0);
    let (to_write, results) = sync_channel::<Vec<Vec<u8>>>(0);
    // Checked chunks go back to the reader, whose buffers they reuse: fresh multi-megabyte
    // buffers for every chunk would cost a page fault per page.
    let (recycle, recycled) = sync_channel::<Chunk>(2);
    // Written output buffers go back to the checker likewise.
    let (give_back, given_back) = sync_channel::<Vec<Vec<u8>>>(2);
    std::thread::scope(|scope| {
        let reader = scope.spawn(move || {
            let mut input = input;
            loop {
                let mut chunk = recycled.try_recv().unwrap_or_default();
                chunk.data.clear();
                chunk.lines.clear();
                let mut failed = None;
                let mut ended = false;
                while chunk.lines.len() < CHUNK_LINES && chunk.data.len() < CHUNK_BYTES {
                    match read_line(&mut input, &mut chunk.data) {
                        Ok(Some(l)) => chunk.lines.push(l),
                        Ok(None) => {
                            ended = true;
                            break;
                        }
                        Err(e) => {
                            failed = Some(e);
                            break;
                        }
                    }
                    // The input paused: answer what is here before waiting for more.
                    if !input.has_buffered() {
                        break;
                    }
                }
                let last = ended || failed.is_some();
                if !chunk.lines.is_empty() && to_check.send(Ok(chunk)).is_err() {
                    return;
                }
                if let Some(e) = failed {
                    let _ = to_check.send(Err(e));
                    return;
                }
                if last {
                    return;
                }
            }
        });
        let writer = scope.spawn(move || -> io::Result<()> {
            let mut output = output;
            for mut bufs in results {
                for buf in &mut bufs {
                    output.write_all(buf)?;
                    buf.clear();
                }
                let _ = give_back.try_send(bufs);
            }
            output.flush()
        });
        let mut stats = BatchStats::default();
        let mut read_error = None;
        for chunk in chunks {
            let chunk = match chunk {
                Ok(c) => c,
                Err(e) => {
                    read_error = Some(e);
                    break;
                }
            };
            let first = stats.lines + 1;
            let tasks = chunk.lines.len().div_ceil(TASK_LINES);
            let mut bufs = given_back.try_recv().unwrap_or_default();
            bufs.resize_with(tasks, || Vec::with_capacity(TASK_LINES * 1024));
            let errors: u64 = chunk
                .lines
                .par_chunks(TASK_LINES)
                .zip(bufs.par_iter_mut())
                .enumerate()
                .map(|(t, (lines, buf))| {
                    let mut errors = 0;
                    for (i, l) in lines.iter().enumerate() {
                        let number = first + (t * TASK_LINES + i) as u64;
                        errors += u64::from(process(chunk.bytes(l), number, options, buf));
                    }
                    errors
                })
                .sum();
            stats.errors += errors;
            stats.lines += chunk.lines.len() as u64;
            let _ = recycle.try_send(chunk);
            // The writer is gone only after an output error, which its join reports.
            if to_write.send(bufs).is_err() {
                break;
            }
            progress(stats.lines);
        }
        drop(to_write);
        // The reader stops at the end of the input or when this side stops listening.
        let written = writer
            .join()
            .unwrap_or_else(|_| Err(io::Error::other("the batch writer thread panicked")));
        let _ = reader.join();
        written?;
        match read_error {
            Some(e) => Err(e),
            None => Ok(stats),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(input: &[u8]) -> Vec<String> {
        let mut out = Vec::new();
        run(input, &mut out, &BatchOptions::default(), |_| {}).unwrap();
        String::from_utf8(out)
            .unwrap()
            .lines()
            .map(String::from)
            .collect()
    }

    #[test]
    fn every_line_gives_one_line_in_order() {
        let good = r#"{"id": 7, "vertices": [[0,0],[1,0],[1,1],[0,1]], "mu": 0.5, "contacts": [{"edge": 0, "s": 0.5}, {"edge": 2, "s": 0.5}]}"#;
        let input = format!("{good}\n\n{{\"id\": \"x\", \"vertices\": 3}}\nnot json\r\n{good}");
        let out = lines(input.as_bytes());
        assert_eq!(out.len(), 5);
        assert!(
            out[0].starts_with(r#"{"id":7,"status":"closure""#),
            "{}",
            out[0]
        );
        assert_eq!(
            out[1],
            r#"{"line":2,"error":"empty line: expected a scene"}"#
        );
        assert!(out[2].starts_with(r#"{"id":"x","line":3,"error":"vertices: invalid type"#));
        assert!(out[3].starts_with(r#"{"line":4,"error":"malformed JSON"#));
        assert!(out[4].starts_with(r#"{"id":7,"status":"closure""#));
    }

    #[test]
    fn invalid_utf8_and_overlong_lines_are_records() {
        let mut input = b"\xff\xfe\n".to_vec();
        input.extend(std::iter::repeat_n(b'x', MAX_LINE + 10));
        input.extend_from_slice(b"\n{\"vertices\": []}\n");
        let out = lines(&input);
        assert_eq!(out.len(), 3);
        assert!(out[0].contains("not valid UTF-8"));
        assert!(out[1].contains("longer than"));
        assert!(out[2].contains(r#""line":3"#));
    }
}
