//! `polygrasp serve`: the explorer's page and the HTTP API it calls, `POST /api/VERB` with the
//! scene JSON as the body and the verb's flags as the query (`/api/slide?finger=2`), answered
//! with the document `polygrasp VERB --json` prints (the same code prints it: each request runs
//! the command line's verb in this process, see [`super::served`]), or `{"error": LINE}` with
//! the command line's one line and status 400.
//!
//! Safety: it listens on 127.0.0.1 unless `--host` says otherwise (and then warns); requests
//! whose `Host` or `Origin` names the server other than by `localhost`, an IP address or the
//! `--host` given are refused (DNS rebinding: `names_this_server`); bodies over 16 MiB are
//! refused (413) before they are read; a served verb reads and writes no file;
//! work is bounded as on the command line, with a time limit and caps of its own
//! ([`SERVER_TIME_LIMIT`], [`MAX_SAMPLES`], [`MAX_ROWS`]), and at most [`WORKERS`] verbs run at
//! once (the others wait their turn). SIGINT and SIGTERM end it cleanly: the verbs under way are
//! asked to stop.

mod assets;

use super::fail::{fail, Fail};
use super::served;
use axum::extract::{DefaultBodyLimit, Path, Query, Request, State};
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::Router;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

/// Flags of `serve`.
#[derive(Args)]
pub struct ServeArgs {
    /// The object or scene file the page opens with (default: the shipped hexagon grasp). It is
    /// the only file the server reads.
    pub scene: Option<PathBuf>,
    /// The port to listen on (0: any free port; the URL printed says which).
    #[arg(long, default_value_t = 8000)]
    pub port: u16,
    /// The address to listen on. Other than 127.0.0.1 (or localhost, ::1), the explorer and its
    /// API are open to the network: a warning says so.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Open the page in the default browser (xdg-open, or open on macOS).
    #[arg(long)]
    pub open: bool,
}

/// The largest request body: the largest scene a file may be (as `batch::MAX_LINE`).
pub const MAX_BODY: usize = polygrasp::batch::MAX_LINE;

/// Verbs run at once; more requests wait for one to end.
pub const WORKERS: usize = 4;

/// The longest a served `best` or `regions` searches (seconds): a smaller `time-limit` in the
/// query is kept, a larger one lowered to this.
pub const SERVER_TIME_LIMIT: f64 = 20.0;

/// The longest a request may take, from its first byte to its answer.
pub const REQUEST_TIME_LIMIT: std::time::Duration = std::time::Duration::from_secs(60);

/// The most placements `sample` draws for one request.
pub const MAX_SAMPLES: u64 = 100_000;

/// The most rows of a served `map`.
pub const MAX_ROWS: u64 = 4_000;

/// Flags a request may not give: files, figures written to files, the output's form.
const REFUSED_FLAGS: [&str; 9] = [
    "o", "output", "dpi", "json", "task", "help", "h", "version", "V",
];

struct App {
    /// The scene the page opens with.
    scene: String,
    /// The port it listens on, and the `--host` it was given.
    port: u16,
    host: String,
    /// One permit per verb running.
    workers: tokio::sync::Semaphore,
}

/// Runs `serve` until SIGINT or SIGTERM.
pub fn run(a: ServeArgs) -> Result<ExitCode, Fail> {
    let scene = match &a.scene {
        Some(path) => {
            let text = super::scene_file::read_scene_file(path)?;
            super::scene_file::parse_scene(path, &text, &Default::default())?;
            text
        }
        None => assets::DEFAULT_SCENE.to_string(),
    };
    let loopback = matches!(a.host.as_str(), "127.0.0.1" | "localhost" | "::1");
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .max_blocking_threads(WORKERS + 4)
        .enable_all()
        .build()
        .map_err(|e| fail(format!("serve: cannot start: {e}")))?;
    runtime.block_on(async move {
        let address = if a.host.contains(':') && !a.host.starts_with('[') {
            format!("[{}]:{}", a.host, a.port)
        } else {
            format!("{}:{}", a.host, a.port)
        };
        let listener = tokio::net::TcpListener::bind(&address)
            .await
            .map_err(|e| fail(format!("--host {} --port {}: cannot listen: {e}", a.host, a.port)))?;
        let port = listener.local_addr().map_err(fail)?.port();
        if !loopback {
            eprintln!(
                "polygrasp: warning: --host {}: the explorer and its API are open to every machine that can reach this one",
                a.host
            );
        }
        let url = if loopback {
            format!("http://127.0.0.1:{port}/")
        } else {
            format!("http://{}/", address.replace(&format!(":{}", a.port), &format!(":{port}")))
        };
        // The URL on stdout, a line by itself (scripts and tests read it), at once.
        super::output::emit(&format!("polygrasp: serving {url} (Ctrl-C to stop)\n"))?;
        if a.open {
            open(&url);
        }
        let app = Arc::new(App {
            scene,
            port,
            host: a.host.clone(),
            workers: tokio::sync::Semaphore::new(WORKERS),
        });
        // Answers leave at once (TCP_NODELAY): a response is not held back for the client's ACK.
        use axum::serve::ListenerExt;
        let listener = listener.tap_io(|tcp| {
            let _ = tcp.set_nodelay(true);
        });
        axum::serve(listener, router(app))
            .with_graceful_shutdown(stopped())
            .await
            .map_err(|e| fail(format!("serve: {e}")))?;
        eprintln!("polygrasp: stopped");
        Ok(ExitCode::SUCCESS)
    })
}

/// The routes, behind the check of `Host` and `Origin`.
fn router(app: Arc<App>) -> Router {
    Router::new()
        .route(
            "/",
            get(|| async { page("text/html; charset=utf-8", assets::INDEX) }),
        )
        .route(
            "/app.js",
            get(|| async { page("text/javascript; charset=utf-8", assets::APP) }),
        )
        .route(
            "/style.css",
            get(|| async { page("text/css; charset=utf-8", assets::STYLE) }),
        )
        .route(
            "/api/scene",
            get(|state: State<Arc<App>>| async move { json(StatusCode::OK, state.scene.clone()) }),
        )
        .route(
            "/api/assets",
            get(|| async { json(StatusCode::OK, assets::list()) }),
        )
        .route("/api/assets/{name}", get(asset))
        .route(
            "/api/openapi.json",
            get(|| async { json(StatusCode::OK, assets::openapi()) }),
        )
        .route("/api/view", post(view))
        .route("/api/{verb}", post(verb))
        .layer(DefaultBodyLimit::max(MAX_BODY))
        .layer(middleware::from_fn_with_state(app.clone(), own_host))
        .with_state(app)
}

fn page(kind: &'static str, body: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, kind),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        body,
    )
        .into_response()
}

fn json(status: StatusCode, body: String) -> Response {
    (status, [(header::CONTENT_TYPE, "application/json")], body).into_response()
}

/// `{"error": message}` with `status`.
fn error(status: StatusCode, message: &str) -> Response {
    json(status, serde_json::json!({ "error": message }).to_string())
}

/// Refuses a request whose `Host` is not this server's, or whose `Origin` is another site's: a
/// page elsewhere cannot reach the API through a name that resolves here.
async fn own_host(State(app): State<Arc<App>>, request: Request, next: Next) -> Response {
    let headers: &HeaderMap = request.headers();
    let host = headers
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .unwrap_or("");
    if !names_this_server(host, app.port, &app.host) {
        return error(
            StatusCode::FORBIDDEN,
            &format!(
                "Host {host:?}: not this server's name (requests through other names are refused)"
            ),
        );
    }
    if let Some(origin) = headers.get(header::ORIGIN) {
        let origin = origin.to_str().unwrap_or("");
        let own = origin
            .strip_prefix("http://")
            .is_some_and(|o| names_this_server(o, app.port, &app.host));
        if !own {
            return error(
                StatusCode::FORBIDDEN,
                &format!(
                    "Origin {origin:?}: not this server's page (cross-site requests are refused)"
                ),
            );
        }
    }
    // A body longer than the most a scene may be: refused by its length, before it is read.
    let length = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if length.is_some_and(|n| n > MAX_BODY as u64) {
        return error(
            StatusCode::PAYLOAD_TOO_LARGE,
            &format!(
                "the body is {} bytes: a scene may be at most {MAX_BODY} (16 MiB)",
                length.unwrap_or(0)
            ),
        );
    }
    // A client that sends its request too slowly, or work that outlasts every limit, is
    // answered 408 rather than holding a connection for ever.
    match tokio::time::timeout(REQUEST_TIME_LIMIT, next.run(request)).await {
        Ok(response) => response,
        Err(_) => error(
            StatusCode::REQUEST_TIMEOUT,
            &format!(
                "the request took longer than {} s",
                REQUEST_TIME_LIMIT.as_secs()
            ),
        ),
    }
}

/// Whether `authority` (`NAME:PORT` of a `Host` header or an origin) names this server: its port,
/// and as the name `localhost`, an IP address (no DNS name can be rebound to it) or the `--host`
/// given. A DNS name of an attacker's that resolves to this machine is none of them.
fn names_this_server(authority: &str, port: u16, host: &str) -> bool {
    let Some((name, their_port)) = authority.rsplit_once(':') else {
        return false;
    };
    if their_port.parse::<u16>() != Ok(port) {
        return false;
    }
    let bare = name.trim_start_matches('[').trim_end_matches(']');
    name.eq_ignore_ascii_case("localhost")
        || bare.parse::<std::net::IpAddr>().is_ok()
        || (!host.is_empty() && name.eq_ignore_ascii_case(host))
}

async fn asset(Path(name): Path<String>) -> Response {
    match assets::get(&name) {
        Some(text) => json(StatusCode::OK, text.to_string()),
        None => error(
            StatusCode::NOT_FOUND,
            &format!("{name}: no shipped asset of that name (GET /api/assets lists them)"),
        ),
    }
}

/// `POST /api/VERB?FLAG=VALUE&...` with the scene as the body.
async fn verb(
    State(app): State<Arc<App>>,
    Path(verb): Path<String>,
    Query(flags): Query<Vec<(String, String)>>,
    body: axum::body::Bytes,
) -> Response {
    // `draw?format=png` (or pdf): the figure as the command line's -o FILE.png writes it;
    // `import?format=png` (svg, geojson, wkt, ...): the body's format.
    let (format, flags): (Vec<_>, Vec<_>) = flags.into_iter().partition(|(k, _)| k == "format");
    let format = format.last().map(|(_, v)| v.clone());
    let part = match (verb.as_str(), format.as_deref()) {
        ("import", Some(ext)) if ext.bytes().all(|b| b.is_ascii_alphanumeric()) => {
            Some(format!("{}.{ext}", served::BODY))
        }
        ("import", _) => {
            return error(
                StatusCode::BAD_REQUEST,
                "format: import needs the body's format: format=png (or pgm, ppm, pbm, jpg, bmp, svg, geojson, json, wkt)",
            )
        }
        _ => None,
    };
    let format = match (verb.as_str(), format.as_deref()) {
        (_, None) | ("import", _) => None,
        ("draw", Some("svg")) => None,
        ("draw", Some("png")) => Some((polygrasp::figure::Format::Png, "image/png")),
        ("draw", Some("pdf")) => Some((polygrasp::figure::Format::Pdf, "application/pdf")),
        (_, Some(other)) => {
            return error(
                StatusCode::BAD_REQUEST,
                &format!(
                    "format={other}: draw gives svg, png or pdf (and only draw takes a format)"
                ),
            )
        }
    };
    let args = match arguments(&verb, &flags) {
        // The part's name tells import its format.
        Ok(mut args) => {
            if let Some(part) = part {
                args[1] = part;
            }
            args
        }
        Err((status, message)) => return error(status, &message),
    };
    let ran = match run_verbs(&app, body.to_vec(), vec![args]).await {
        Ok(mut ran) => ran.pop().expect("one verb run"),
        Err(response) => return response,
    };
    match ran {
        (Ok(_), out) if format.is_some() => {
            let (format, kind) = format.expect("a format");
            match polygrasp::figure::render(&out, format, polygrasp::figure::DEFAULT_DPI) {
                Ok(bytes) => {
                    (StatusCode::OK, [(header::CONTENT_TYPE, kind)], bytes).into_response()
                }
                Err(e) => error(StatusCode::INTERNAL_SERVER_ERROR, &format!("format: {e}")),
            }
        }
        (Ok(code), out) => {
            let exit = [0u8, 1, 3]
                .into_iter()
                .find(|&c| code == ExitCode::from(c))
                .unwrap_or(0);
            let kind = if verb == "draw" {
                "image/svg+xml"
            } else {
                "application/json"
            };
            let mut response =
                (StatusCode::OK, [(header::CONTENT_TYPE, kind)], out).into_response();
            response
                .headers_mut()
                .insert("x-polygrasp-exit", HeaderValue::from(u16::from(exit)));
            response
        }
        (Err(message), _) => error(StatusCode::BAD_REQUEST, &message),
    }
}

/// Runs the command lines `runs` on the request's `body`, one after another on a blocking
/// thread once one of the [`WORKERS`] permits is free: each one's exit code (or its error's
/// line) and what it printed; or the response when the server is stopping or a verb panicked.
async fn run_verbs(
    app: &App,
    body: Vec<u8>,
    runs: Vec<Vec<String>>,
) -> Result<Vec<(Result<ExitCode, String>, String)>, Response> {
    let Ok(_permit) = app.workers.acquire().await else {
        return Err(error(
            StatusCode::SERVICE_UNAVAILABLE,
            "the server is stopping",
        ));
    };
    tokio::task::spawn_blocking(move || {
        runs.iter()
            .map(|args| served::run(body.clone(), || crate::invoke(args)))
            .collect()
    })
    .await
    .map_err(|e| {
        error(
            StatusCode::INTERNAL_SERVER_ERROR,
            &format!("the verb failed ({e}); please report it with the request"),
        )
    })
}

/// `POST /api/view?wrench=FX,FY,MZ` with a scene of 2 to 5 contacts: what the page shows of a
/// grasp in one round trip, `{"check", "slides", "forces"}`, each the document its verb prints
/// (`check --critical-mu`, with `--explain` for three fingers; `slide --finger I --model` the
/// finger's own model, for each finger; `forces --wrench` when a wrench is given), or
/// `{"error": LINE}` in its place.
async fn view(
    State(app): State<Arc<App>>,
    Query(flags): Query<Vec<(String, String)>>,
    body: String,
) -> Response {
    let scene: serde_json::Value = match serde_json::from_str(&body) {
        Ok(v) => v,
        Err(e) => return error(StatusCode::BAD_REQUEST, &format!("{}: {e}", served::BODY)),
    };
    let contacts = scene["contacts"].as_array().cloned().unwrap_or_default();
    // The command lines, as `arguments` makes them from a query.
    let pairs = |list: &[(&str, &str)]| -> Vec<(String, String)> {
        list.iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    };
    let mut check = vec![("critical-mu", "")];
    if contacts.len() == 3 {
        check.push(("explain", ""));
    }
    let mut asked = vec![("check", pairs(&check))];
    for (i, c) in contacts.iter().enumerate() {
        let model = c["model"].as_str().unwrap_or("frictional");
        let finger = (i + 1).to_string();
        asked.push(("slide", pairs(&[("finger", &finger), ("model", model)])));
    }
    let wrench = flags
        .iter()
        .rev()
        .find(|(k, _)| k == "wrench")
        .map(|(_, v)| v.clone());
    if let Some(w) = &wrench {
        asked.push(("forces", pairs(&[("wrench", w)])));
    }
    let mut runs = Vec::new();
    for (verb, flags) in &asked {
        match arguments(verb, flags) {
            Ok(args) => runs.push(args),
            Err((status, message)) => return error(status, &message),
        }
    }
    let answers = match run_verbs(&app, body.into_bytes(), runs).await {
        Ok(ran) => ran,
        Err(response) => return response,
    };
    let mut answers: Vec<serde_json::Value> = answers
        .into_iter()
        .map(|(code, out)| match code {
            Ok(_) => serde_json::from_str(&out)
                .unwrap_or_else(|e| serde_json::json!({ "error": e.to_string() })),
            Err(message) => serde_json::json!({ "error": message }),
        })
        .collect();
    let forces = wrench.is_some().then(|| answers.pop()).flatten();
    let check = answers.remove(0);
    json(
        StatusCode::OK,
        serde_json::json!({ "check": check, "slides": answers, "forces": forces }).to_string(),
    )
}

/// The command line of a request: `VERB request --json --FLAG VALUE ...`, or the status and
/// message of its refusal.
fn arguments(verb: &str, flags: &[(String, String)]) -> Result<Vec<String>, (StatusCode, String)> {
    if !crate::SERVED_VERBS.contains(&verb) {
        return Err((
            StatusCode::NOT_FOUND,
            format!(
                "{verb}: not a verb the server runs (it runs {})",
                crate::SERVED_VERBS.join(", ")
            ),
        ));
    }
    let bad = |m: String| (StatusCode::BAD_REQUEST, m);
    let too_much = |m: String| (StatusCode::UNPROCESSABLE_ENTITY, m);
    let mut args = vec![verb.to_string(), served::BODY.to_string()];
    if !matches!(verb, "draw" | "import") {
        args.push("--json".to_string());
    }
    let mut time_limit = false;
    for (key, value) in flags {
        if key.is_empty() || !key.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'-') {
            return Err(bad(format!("{key:?}: not a flag name")));
        }
        if REFUSED_FLAGS.contains(&key.as_str()) {
            return Err(bad(format!(
                "{key}: not given to a served verb (it reads and writes no file; the answer is the JSON document)"
            )));
        }
        let number = || value.parse::<f64>().ok();
        match (verb, key.as_str()) {
            ("sample", "n") if number().is_some_and(|n| n > MAX_SAMPLES as f64) => {
                return Err(too_much(format!("n={value}: the server draws at most {MAX_SAMPLES} placements a request (the command line draws more)")));
            }
            ("map", "resolution") if number().is_some_and(|n| n > MAX_ROWS as f64) => {
                return Err(too_much(format!("resolution={value}: the server maps at most {MAX_ROWS} rows a request (the command line maps more)")));
            }
            _ => {}
        }
        // One letter is a short flag (`n=20` is `-n 20`), more a long one.
        args.push(if key.len() == 1 {
            format!("-{key}")
        } else {
            format!("--{key}")
        });
        if key == "time-limit" {
            time_limit = true;
            let limit = number().map_or(value.clone(), |t| t.min(SERVER_TIME_LIMIT).to_string());
            args.push(limit);
        } else if !value.is_empty() && value != "true" {
            args.push(value.clone());
        }
    }
    if matches!(verb, "best" | "regions") && !time_limit {
        args.extend(["--time-limit".to_string(), SERVER_TIME_LIMIT.to_string()]);
    }
    Ok(args)
}

/// Resolves on SIGINT or SIGTERM, and asks the verbs under way to stop.
async fn stopped() {
    let interrupt = tokio::signal::ctrl_c();
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        _ = interrupt => {}
        _ = terminate => {}
    }
    polygrasp::region::interrupt::request_stop();
}

/// Opens `url` in the default browser, or says how.
fn open(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else {
        "xdg-open"
    };
    if std::process::Command::new(opener)
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .is_err()
    {
        eprintln!("polygrasp: --open: cannot run {opener}: open {url} yourself");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    #[test]
    fn a_query_becomes_the_command_line_of_the_verb() {
        assert_eq!(
            arguments("slide", &pairs(&[("finger", "2"), ("model", "frictional")])).unwrap(),
            [
                "slide",
                "request",
                "--json",
                "--finger",
                "2",
                "--model",
                "frictional"
            ]
        );
        assert_eq!(
            arguments("check", &pairs(&[("explain", ""), ("critical-mu", "true")])).unwrap(),
            ["check", "request", "--json", "--explain", "--critical-mu"]
        );
        assert_eq!(arguments("draw", &[]).unwrap(), ["draw", "request"]);
        assert_eq!(
            arguments("sample", &pairs(&[("n", "20")])).unwrap(),
            ["sample", "request", "--json", "-n", "20"]
        );
        // best and regions search for at most SERVER_TIME_LIMIT seconds.
        assert_eq!(
            arguments("best", &pairs(&[("time-limit", "1000")])).unwrap(),
            ["best", "request", "--json", "--time-limit", "20"]
        );
        assert_eq!(
            arguments("regions", &[]).unwrap(),
            ["regions", "request", "--json", "--time-limit", "20"]
        );
    }

    #[test]
    fn only_names_that_cannot_be_rebound_are_this_servers() {
        for (authority, ours) in [
            ("127.0.0.1:8000", true),
            ("localhost:8000", true),
            ("LOCALHOST:8000", true),
            ("[::1]:8000", true),
            ("192.168.1.5:8000", true),
            ("127.0.0.1:8001", false),
            ("attacker.example:8000", false),
            ("localhost.attacker.example:8000", false),
            ("127.0.0.1", false),
            ("", false),
        ] {
            assert_eq!(
                names_this_server(authority, 8000, "127.0.0.1"),
                ours,
                "{authority}"
            );
        }
        // A name given as --host is the server's own.
        assert!(names_this_server("grasp.lab:8000", 8000, "grasp.lab"));
    }

    #[test]
    fn files_figures_and_too_much_work_are_refused() {
        for (verb, key, value, status) in [
            ("draw", "o", "/tmp/x.svg", StatusCode::BAD_REQUEST),
            ("check", "task", "/etc/passwd", StatusCode::BAD_REQUEST),
            ("check", "json", "", StatusCode::BAD_REQUEST),
            ("check", "a b", "", StatusCode::BAD_REQUEST),
            ("sample", "n", "100001", StatusCode::UNPROCESSABLE_ENTITY),
            (
                "map",
                "resolution",
                "5000",
                StatusCode::UNPROCESSABLE_ENTITY,
            ),
            ("batch", "x", "", StatusCode::NOT_FOUND),
            ("manpages", "x", "", StatusCode::NOT_FOUND),
        ] {
            let got = arguments(verb, &pairs(&[(key, value)])).unwrap_err();
            assert_eq!(got.0, status, "{verb} {key}: {}", got.1);
        }
    }
}
