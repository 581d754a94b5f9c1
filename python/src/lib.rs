//! The native half of the Python package `polygrasp`: each verb takes a scene (a dict shaped like
//! the scene JSON, or its text) and returns the JSON the command line prints, which the Python
//! half turns into dicts; `check_batch` takes NumPy arrays and returns NumPy arrays, with the GIL
//! released while every core works. Errors are `polygrasp.InputError`, a `ValueError`, with the
//! command line's one-line message.

use numpy::{IntoPyArray, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use polygrasp::api::Method;
use polygrasp::api::VerbError;
use polygrasp::closure::part::{Cells, Columns, Part, Wanted};
use polygrasp::closure::EpsilonMetric;
use polygrasp::scene::{Scene, SceneOverrides};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

pyo3::create_exception!(
    polygrasp,
    InputError,
    PyValueError,
    "Bad input: a scene, an option or an array that cannot be used. The message is the command line's, one line naming the field, flag or cell at fault."
);

/// The most nested a scene given as Python values may be (a scene is three levels deep).
const MAX_DEPTH: usize = 32;

/// The most threads a call may ask for, as the command line's `--threads`.
const MAX_THREADS: usize = 256;

fn input_error(message: impl std::fmt::Display) -> PyErr {
    InputError::new_err(keywords(&message.to_string()))
}

/// A message of the command line's, in Python's words: each flag it names (`--finger-radius`)
/// as the keyword argument that stands for it (`finger_radius`; `--to` is `goal`, `--task-wrench`
/// and `--task` are `task`, `--contact` is `contacts`, a switch `--atlas` is `atlas=True`), and a
/// message about one flag's value,
/// `--flag VALUE: ...`, as `keyword=VALUE: ...`; `-o` and flags with no keyword are left.
fn keywords(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(at) = rest.find("--") {
        let before_ok = at == 0 || !rest[..at].ends_with(|c: char| c.is_alphanumeric() || c == '-');
        let name: String = rest[at + 2..]
            .chars()
            .take_while(|c| c.is_ascii_lowercase() || *c == '-')
            .collect();
        out.push_str(&rest[..at]);
        let keyword = match name.as_str() {
            "to" => Some("goal".to_string()),
            "task-wrench" | "task" => Some("task".to_string()),
            "contact" => Some("contacts".to_string()),
            "json" | "scenes" | "contacts-only" | "dpi" => None,
            // Switches: the keyword set.
            "atlas" | "explain" | "critical-mu" | "metrics" | "tolerance" if before_ok => {
                Some(format!("{}=True", name.replace('-', "_")))
            }
            n if !n.is_empty() && before_ok => Some(n.trim_end_matches('-').replace('-', "_")),
            _ => None,
        };
        match keyword {
            Some(k) => out.push_str(&k),
            None => {
                out.push_str("--");
                out.push_str(&name);
            }
        }
        rest = &rest[at + 2 + name.len()..];
    }
    out.push_str(rest);
    // A message about one keyword's value begins `keyword VALUE: ...`: as Python writes it,
    // `keyword=VALUE: ...`.
    if message.starts_with("--") {
        if let Some((head, tail)) = out.split_once(": ") {
            if let Some((keyword, value)) = head.split_once(' ') {
                if !value.contains(' ')
                    && keyword.chars().all(|c| c.is_ascii_lowercase() || c == '_')
                {
                    return format!("{keyword}={value}: {tail}");
                }
            }
        }
    }
    out
}

fn verb_error(e: VerbError) -> PyErr {
    input_error(e.message)
}

/// Writes a Python value as JSON text: dicts with string keys, lists and tuples, strings, numbers,
/// booleans and None; NumPy arrays and scalars through their `tolist()`. A number that is not
/// finite is written as one out of `f64`'s range, so that the scene's reader names its field
/// ("vertices[2]: number is not finite").
fn write_json(value: &Bound<'_, PyAny>, out: &mut String, depth: usize) -> PyResult<()> {
    if depth > MAX_DEPTH {
        return Err(input_error(format!(
            "the scene is nested more than {MAX_DEPTH} levels deep"
        )));
    }
    if value.is_none() {
        out.push_str("null");
    } else if let Ok(b) = value.cast::<PyBool>() {
        out.push_str(if b.is_true() { "true" } else { "false" });
    } else if let Ok(i) = value.cast::<PyInt>() {
        out.push_str(&i.str()?.to_string());
    } else if let Ok(f) = value.cast::<PyFloat>() {
        out.push_str(&json_number(f.value()));
    } else if let Ok(s) = value.cast::<PyString>() {
        out.push_str(&serde_json::to_string(&*s.to_cow()?).map_err(input_error)?);
    } else if let Ok(d) = value.cast::<PyDict>() {
        out.push('{');
        for (n, (k, v)) in d.iter().enumerate() {
            let key = k.cast::<PyString>().map_err(|_| {
                input_error(format!(
                    "a scene's keys are strings, found the key {}",
                    k.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            })?;
            if n > 0 {
                out.push(',');
            }
            out.push_str(&serde_json::to_string(&*key.to_cow()?).map_err(input_error)?);
            out.push(':');
            // An id is echoed verbatim: one that JSON cannot hold is refused, not rounded.
            if depth == 0 && &*key.to_cow()? == "id" {
                if let Ok(f) = v.cast::<PyFloat>() {
                    if !f.value().is_finite() {
                        return Err(input_error(format!(
                            "id: {} is not a JSON number (JSON has no NaN or infinity)",
                            f.value()
                        )));
                    }
                }
            }
            write_json(&v, out, depth + 1)?;
        }
        out.push('}');
    } else if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        out.push('[');
        for (n, item) in value.try_iter()?.enumerate() {
            if n > 0 {
                out.push(',');
            }
            write_json(&item?, out, depth + 1)?;
        }
        out.push(']');
    } else if value.hasattr("tolist")? {
        // NumPy arrays and scalars (an array's `tolist` gives lists, a scalar's a number).
        write_json(&value.call_method0("tolist")?, out, depth)?;
    } else {
        return Err(input_error(format!(
            "a scene holds dicts, lists, strings, numbers, booleans and None, found {}",
            value.get_type().name()?
        )));
    }
    Ok(())
}

/// A scene's JSON text: a string is taken as it is, anything else written as JSON.
fn scene_text(scene: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = scene.cast::<PyString>() {
        return Ok(s.to_cow()?.to_string());
    }
    let mut out = String::new();
    write_json(scene, &mut out, 0)?;
    Ok(out)
}

/// Reads and validates a scene, with the default mu `mu` laid over it.
fn load(scene: &Bound<'_, PyAny>, mu: Option<f64>) -> PyResult<Scene> {
    let text = scene_text(scene)?;
    Scene::from_json(&text, &SceneOverrides::new(Vec::new(), mu)).map_err(|f| input_error(f.error))
}

fn to_json<T: serde::Serialize>(record: &T) -> PyResult<String> {
    serde_json::to_string(record).map_err(|e| PyValueError::new_err(e.to_string()))
}

fn metric(name: &str) -> PyResult<EpsilonMetric> {
    match name {
        "l1" => Ok(EpsilonMetric::L1),
        "linf" => Ok(EpsilonMetric::LInf),
        other => Err(input_error(format!(
            "epsilon: expected 'l1' or 'linf', got '{other}'"
        ))),
    }
}

/// The scene's name for a figure's title.
fn title(scene: &Scene) -> String {
    scene.name.clone().unwrap_or_else(|| "object".to_string())
}

/// `check`: the JSON of `polygrasp check --json`.
#[pyfunction]
#[pyo3(signature = (scene, *, mu=None, method="hull", epsilon="l1", explain=false, critical_mu=false,
    tolerance=false, tolerance_epsilon=None, task=None, metrics=false, finger_radius=None,
    min_spacing=None, edge_margin=None))]
#[allow(clippy::too_many_arguments)]
fn check(
    scene: &Bound<'_, PyAny>,
    mu: Option<f64>,
    method: &str,
    epsilon: &str,
    explain: bool,
    critical_mu: bool,
    tolerance: bool,
    tolerance_epsilon: Option<f64>,
    task: Option<Vec<[f64; 3]>>,
    metrics: bool,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
) -> PyResult<String> {
    let scene = load(scene, mu)?;
    let method = match method {
        "hull" => Method::Hull,
        "paper" => Method::Paper,
        other => {
            return Err(input_error(format!(
                "method: expected 'hull' or 'paper', got '{other}'"
            )))
        }
    };
    if let Some(t) = &task {
        if t.is_empty() {
            return Err(input_error("task: the task set has no wrench"));
        }
        for (i, w) in t.iter().enumerate() {
            polygrasp::api::check_wrench(&format!("task[{i}]"), *w).map_err(verb_error)?;
        }
    }
    let request = polygrasp::api::check::CheckRequest {
        method,
        epsilon: metric(epsilon)?,
        explain,
        task: task.map(|t| (t, "task".to_string())),
        metrics,
        tolerance,
        tolerance_epsilon,
        critical_mu,
        finger_radius,
        min_spacing,
        edge_margin,
    };
    let (record, _) = polygrasp::api::check::check(&scene, &request).map_err(verb_error)?;
    to_json(&record)
}

/// `slide`: the JSON of `polygrasp slide --json`.
#[pyfunction]
#[pyo3(signature = (scene, finger, *, model="frictionless", mu=None))]
fn slide(
    scene: &Bound<'_, PyAny>,
    finger: usize,
    model: &str,
    mu: Option<f64>,
) -> PyResult<String> {
    let scene = load(scene, mu)?;
    to_json(&polygrasp::api::slide::slide(&scene, finger, model).map_err(verb_error)?)
}

/// `forces`: the JSON of `polygrasp forces --json`, with `found: false` and the reason when no
/// forces apply the wrench.
#[pyfunction]
#[pyo3(signature = (scene, wrench, *, mu=None))]
fn forces(scene: &Bound<'_, PyAny>, wrench: [f64; 3], mu: Option<f64>) -> PyResult<String> {
    let scene = load(scene, mu)?;
    to_json(&polygrasp::api::forces::forces(&scene, wrench).map_err(verb_error)?)
}

/// `draw`: the SVG of `polygrasp draw`.
/// `import_part`: the object file of a part in an image, SVG, GeoJSON or WKT file, as JSON text;
/// messages name the keyword (`select=3: ...`) where the command line names its flag.
#[pyfunction]
#[pyo3(signature = (path, *, tolerance=None, scale=None, mu=None, name=None, select=None, threshold=None))]
#[allow(clippy::too_many_arguments)]
fn import_part(
    py: Python<'_>,
    path: std::path::PathBuf,
    tolerance: Option<f64>,
    scale: Option<f64>,
    mu: Option<f64>,
    name: Option<String>,
    select: Option<&Bound<'_, PyAny>>,
    threshold: Option<f64>,
) -> PyResult<String> {
    use polygrasp::import::{import_file, ImportOptions, Select};
    let select = match select {
        None => None,
        Some(s) => match s.extract::<usize>() {
            Ok(i) => Some(Select::Index(i)),
            Err(_) => Some(Select::Name(s.extract::<String>().map_err(|_| {
                input_error("select: must be an index from 0 or a feature's name")
            })?)),
        },
    };
    let options = ImportOptions {
        tolerance,
        scale,
        mu,
        name,
        select,
        threshold,
    };
    let file = path.display().to_string();
    let imported = py.detach(|| import_file(&path, &options)).map_err(|e| {
        let message = e.message.replacen("--", "", 1).replacen(' ', "=", 1);
        if e.of_file {
            input_error(format!("{file}: {}", e.message))
        } else {
            input_error(message)
        }
    })?;
    to_json(&imported.part)
}

#[pyfunction]
#[pyo3(signature = (scene, *, mu=None))]
fn draw(scene: &Bound<'_, PyAny>, mu: Option<f64>) -> PyResult<String> {
    let scene = load(scene, mu)?;
    polygrasp::api::require_contacts(&scene).map_err(verb_error)?;
    let doc = polygrasp::api::draw::grasp_figure(&scene.polygon, &scene.grasp, &title(&scene))
        .map_err(verb_error)?;
    Ok(doc.to_string())
}

/// `map`: the JSON of `polygrasp map --json` (or `--atlas`), and the figure when asked.
#[pyfunction]
#[pyo3(signature = (scene, *, fingers=None, edges=None, resolution=None, atlas=false,
    finger_radius=None, min_spacing=None, edge_margin=None, mu=None, svg=false, min_fraction=None, top=None,
    feature_angle=None))]
#[allow(clippy::too_many_arguments)]
fn feasibility_map<'py>(
    py: Python<'py>,
    scene: &Bound<'_, PyAny>,
    fingers: Option<(usize, usize)>,
    edges: Option<Vec<usize>>,
    resolution: Option<usize>,
    atlas: bool,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
    mu: Option<f64>,
    svg: bool,
    min_fraction: Option<f64>,
    top: Option<usize>,
    feature_angle: Option<f64>,
) -> PyResult<(String, Option<String>, Bound<'py, PyDict>)> {
    let view = polygrasp::api::map::atlas_view(atlas, min_fraction, top).map_err(verb_error)?;
    if feature_angle.is_some() && !atlas {
        return Err(input_error(
            "feature_angle: cuts an atlas's features: give atlas=True",
        ));
    }
    let scene = load(scene, mu)?;
    let name = title(&scene);
    if atlas {
        if edge_margin.is_some() {
            return Err(input_error(
                "atlas: an edge margin is not drawn in an atlas; map one triple with edges",
            ));
        }
        if finger_radius.is_some() || min_spacing.is_some() {
            return Err(input_error(
                "atlas: fingers with a size are not drawn in an atlas; map one triple with edges",
            ));
        }
        if edges.is_some() || fingers.is_some() {
            return Err(input_error(
                "edges, fingers: an atlas covers fingers 1 and 2 of every triple of edges; leave them out",
            ));
        }
        let atlas = interruptible(py, || {
            polygrasp::api::map::atlas(&scene, resolution, feature_angle, &|_| {})
        })?
        .map_err(verb_error)?;
        let figure =
            svg.then(|| polygrasp::region::svg::atlas_figure(&atlas, &name, &view).to_string());
        // What a figure needs beyond the JSON: every panel's cells, (panels, t2 rows, t1).
        let drawing = PyDict::new(py);
        let cells: Vec<f64> = atlas
            .panels
            .iter()
            .flat_map(|p| p.cells.iter().copied())
            .collect();
        let shape = [atlas.panels.len(), atlas.grid, atlas.grid];
        drawing.set_item("cells", cells.into_pyarray(py).reshape(shape)?)?;
        return Ok((to_json(&atlas)?, figure, drawing));
    }
    let edges = match edges.as_deref() {
        None => None,
        Some(&[j, k]) => Some((j, k)),
        Some(other) => {
            return Err(input_error(format!(
                "edges: expected two edge numbers (the mapped fingers'), got {}",
                other.len()
            )))
        }
    };
    let request = polygrasp::api::map::MapRequest {
        fingers,
        edges,
        resolution,
        finger_radius,
        min_spacing,
        edge_margin,
    };
    let map = interruptible(py, || {
        polygrasp::api::map::feasibility_map(&scene, &request, &|_| {})
    })?
    .map_err(verb_error)?;
    let figure = svg.then(|| polygrasp::region::svg::map_figure(&map, &name).to_string());
    // What a figure needs beyond the JSON: the mapped fingers (from 1), every finger's place,
    // the scene's own grasp on the map, and each row's epsilon samples and blocked pieces.
    let drawing = PyDict::new(py);
    drawing.set_item("fingers", (map.fingers.0 + 1, map.fingers.1 + 1))?;
    drawing.set_item("s", map.s.clone())?;
    drawing.set_item("own", map.own)?;
    let epsilon: Vec<&Vec<Vec<f64>>> = map.rows.iter().map(|r| &r.epsilon).collect();
    drawing.set_item("epsilon", epsilon)?;
    let blocked: Vec<Vec<(f64, f64)>> = map
        .rows
        .iter()
        .map(|r| r.blocked.iter().map(|i| (i.lo, i.hi)).collect())
        .collect();
    drawing.set_item("blocked", blocked)?;
    Ok((to_json(&map)?, figure, drawing))
}

/// `regions`: the JSON of `polygrasp regions --json`, and the best region's figure when asked.
#[pyfunction]
#[pyo3(signature = (scene, *, models=None, edges=None, min_epsilon=None, top=None,
    finger_radius=None, min_spacing=None, edge_margin=None, mu=None, svg=false, time_limit=None, gap=None))]
#[allow(clippy::too_many_arguments)]
fn regions(
    py: Python<'_>,
    scene: &Bound<'_, PyAny>,
    models: Option<String>,
    edges: Option<Vec<usize>>,
    min_epsilon: Option<f64>,
    top: Option<usize>,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
    mu: Option<f64>,
    svg: bool,
    time_limit: Option<f64>,
    gap: Option<f64>,
) -> PyResult<(String, Option<String>)> {
    use polygrasp::synthesis::best::BestOptions;
    let time_limit = time_limit
        .map(|s| BestOptions::time_limit_of(s).map_err(|e| input_error(format!("time_limit: {e}"))))
        .transpose()?;
    let scene = load(scene, mu)?;
    let request = polygrasp::api::regions::RegionsRequest {
        models,
        edges,
        min_epsilon,
        top,
        time_limit,
        gap,
        finger_radius,
        min_spacing,
        edge_margin,
        figure: svg.then(|| title(&scene)),
    };
    let (record, figure) = interruptible(py, || {
        polygrasp::api::regions::regions(&scene, &request, &|_| {})
            .map(|(r, f)| (r, f.map(|d| d.to_string())))
    })?
    .map_err(verb_error)?;
    Ok((to_json(&record)?, figure))
}

/// `plan`: the JSON of `polygrasp plan --json`, and its storyboard when asked.
#[pyfunction]
#[pyo3(signature = (scene, goal, *, wrench=None, max_moves=polygrasp::region::plan::DEFAULT_MAX_MOVES,
    finger_radius=None, min_spacing=None, edge_margin=None, mu=None, svg=false,
    max_nodes=polygrasp::region::plan::MAX_EXPANSIONS, max_sweeps=polygrasp::region::plan::MAX_SWEEPS))]
#[allow(clippy::too_many_arguments)]
fn plan(
    py: Python<'_>,
    scene: &Bound<'_, PyAny>,
    goal: &str,
    wrench: Option<[f64; 3]>,
    max_moves: usize,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
    mu: Option<f64>,
    svg: bool,
    max_nodes: usize,
    max_sweeps: usize,
) -> PyResult<(String, Option<String>)> {
    use polygrasp::region::plan::{EXPANSIONS_CEILING, SWEEPS_CEILING};
    if max_nodes == 0 || max_nodes > EXPANSIONS_CEILING {
        return Err(input_error(format!(
            "max_nodes: must be from 1 to {EXPANSIONS_CEILING}, got {max_nodes}"
        )));
    }
    if max_sweeps == 0 || max_sweeps > SWEEPS_CEILING {
        return Err(input_error(format!(
            "max_sweeps: must be from 1 to {SWEEPS_CEILING}, got {max_sweeps}"
        )));
    }
    let scene = load(scene, mu)?;
    let stops = polygrasp::api::plan::parse_goal(goal).map_err(verb_error)?;
    let request = polygrasp::api::plan::PlanRequest {
        goal: (stops, goal.to_string()),
        wrench,
        max_moves,
        finger_radius,
        min_spacing,
        edge_margin,
        budget: polygrasp::region::plan::Budget {
            expansions: max_nodes,
            sweeps: max_sweeps,
        },
        figure: Some(title(&scene)),
    };
    let (record, figure) = interruptible(py, || {
        polygrasp::api::plan::plan(&scene, &request).map(|(r, f)| (r, f.to_string()))
    })?
    .map_err(verb_error)?;
    Ok((to_json(&record)?, svg.then_some(figure)))
}

/// Runs `work` on a thread of its own while this one, the interpreter's, waits with the GIL
/// released and looks for signals every 20 ms: on Ctrl-C (or any signal whose handler raises)
/// the work is asked to stop ([`polygrasp::region::interrupt`]), waited for, and the handler's
/// exception (KeyboardInterrupt) raised, promptly and with no thread left running.
fn interruptible<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    use polygrasp::region::interrupt;
    std::thread::scope(|scope| {
        let handle = scope.spawn(work);
        loop {
            py.detach(|| {
                for _ in 0..10 {
                    if handle.is_finished() {
                        break;
                    }
                    std::thread::sleep(std::time::Duration::from_millis(2));
                }
            });
            if handle.is_finished() {
                return handle.join().map_err(|_| {
                    pyo3::exceptions::PyRuntimeError::new_err("polygrasp: the work panicked")
                });
            }
            if let Err(e) = py.check_signals() {
                interrupt::request_stop();
                let _ = handle.join();
                interrupt::clear_stop();
                return Err(e);
            }
        }
    })
}

/// The hand of `sample` and `best`.
fn hand(
    models: &str,
    edges: Option<Vec<usize>>,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
) -> polygrasp::api::hand::HandRequest {
    polygrasp::api::hand::HandRequest {
        models: models.to_string(),
        edges,
        finger_radius,
        min_spacing,
        edge_margin,
    }
}

/// `sample`: the JSON of `polygrasp sample --json`, and its figure when asked.
#[pyfunction]
#[pyo3(signature = (scene, n, *, models="FFF", edges=None, seed=0, min_epsilon=None,
    finger_radius=None, min_spacing=None, edge_margin=None, max_tries=polygrasp::synthesis::sample::DEFAULT_MAX_TRIES,
    mu=None, svg=false, arrays=false))]
#[allow(clippy::too_many_arguments)]
fn sample<'py>(
    py: Python<'py>,
    scene: &Bound<'_, PyAny>,
    n: usize,
    models: &str,
    edges: Option<Vec<usize>>,
    seed: u64,
    min_epsilon: Option<f64>,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
    max_tries: u64,
    mu: Option<f64>,
    svg: bool,
    arrays: bool,
) -> PyResult<(String, Option<String>, Option<Bound<'py, PyDict>>)> {
    use polygrasp::api::sample::{FIGURE_SAMPLES, MAX_SAMPLES};
    use polygrasp::synthesis::sample::{sample_while, SampleOptions};
    if !(1..=MAX_SAMPLES).contains(&n) {
        return Err(input_error(format!(
            "n: must be from 1 to {MAX_SAMPLES}, got {n}"
        )));
    }
    if max_tries == 0 {
        return Err(input_error("max_tries: must be at least 1"));
    }
    let scene = load(scene, mu)?;
    let mut problem = polygrasp::api::hand::problem(
        &scene,
        &hand(models, edges, finger_radius, min_spacing, edge_margin),
    )
    .map_err(verb_error)?;
    if let Some(e) = min_epsilon {
        problem = problem
            .with_min_epsilon(e)
            .map_err(|err| input_error(format!("min_epsilon {e}: {err}")))?;
    }
    let mut options = SampleOptions::new(n, seed);
    options.max_tries = max_tries;
    // The placements kept as dicts (or, with arrays, only those the figure draws), and with
    // arrays the columns, reserved up front: a failed allocation is a MemoryError, not an abort.
    let k = problem.hand().fingers();
    let mut columns: (Vec<i64>, Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new(), Vec::new());
    let kept = if arrays {
        if svg {
            FIGURE_SAMPLES
        } else {
            0
        }
    } else {
        n
    };
    let mut samples: Vec<polygrasp::synthesis::sample::Sample> = Vec::new();
    let reserved = samples.try_reserve(kept.min(n)).is_ok()
        && (!arrays
            || (columns.0.try_reserve_exact(n * k).is_ok()
                && columns.1.try_reserve_exact(n * k).is_ok()
                && columns.2.try_reserve_exact(n).is_ok()));
    if !reserved {
        return Err(pyo3::exceptions::PyMemoryError::new_err(format!(
            "sample: no memory for {n} placements of {k} fingers"
        )));
    }
    let summary = interruptible(py, || {
        sample_while(&problem, &options, |s| {
            if arrays {
                columns.0.extend(s.contacts.iter().map(|c| c.edge as i64));
                columns.1.extend(s.contacts.iter().map(|c| c.s));
                columns.2.push(s.epsilon);
            }
            if samples.len() < kept {
                samples.push(s.clone());
            }
            true
        })
    })?;
    #[derive(serde::Serialize)]
    struct Doc<'a> {
        name: Option<&'a str>,
        models: String,
        seed: u64,
        samples: &'a [polygrasp::synthesis::sample::Sample],
        tried: u64,
        accepted: u64,
        acceptance: f64,
        complete: bool,
        shortfall: Option<polygrasp::synthesis::sample::Shortfall>,
        regime: polygrasp::synthesis::Regime,
    }
    let doc = Doc {
        name: scene.name.as_deref(),
        models: problem.hand().letters(),
        seed,
        // With arrays, the placements go as NumPy arrays, not JSON.
        samples: if arrays { &[] } else { &samples },
        tried: summary.tried,
        accepted: summary.accepted,
        acceptance: summary.acceptance,
        complete: summary.shortfall.is_none(),
        shortfall: summary.shortfall,
        regime: summary.regime,
    };
    let figure = svg.then(|| {
        let placements: Vec<_> = samples
            .iter()
            .take(FIGURE_SAMPLES)
            .map(|s| {
                let points = s
                    .contacts
                    .iter()
                    .map(|c| problem.polygon().edges()[c.edge].point_at(c.s))
                    .collect();
                (points, s.epsilon)
            })
            .collect();
        polygrasp::api::sample::samples_figure(&problem, &placements, &title(&scene), seed)
            .to_string()
    });
    let columns = if arrays {
        let (edges, s, epsilon) = columns;
        let rows = epsilon.len();
        let out = PyDict::new(py);
        out.set_item("edges", edges.into_pyarray(py).reshape([rows, k])?)?;
        out.set_item("s", s.into_pyarray(py).reshape([rows, k])?)?;
        out.set_item("epsilon", epsilon.into_pyarray(py))?;
        Some(out)
    } else {
        None
    };
    Ok((to_json(&doc)?, figure, columns))
}

/// `best`: the JSON of `polygrasp best --json`, and the best grasp's figure when asked.
#[pyfunction]
#[pyo3(signature = (scene, *, models="FFF", edges=None, gap=polygrasp::synthesis::best::DEFAULT_GAP,
    max_boxes=polygrasp::synthesis::best::DEFAULT_MAX_BOXES, finger_radius=None, min_spacing=None, edge_margin=None,
    mu=None, svg=false, time_limit=None))]
#[allow(clippy::too_many_arguments)]
fn best(
    py: Python<'_>,
    scene: &Bound<'_, PyAny>,
    models: &str,
    edges: Option<Vec<usize>>,
    gap: f64,
    max_boxes: u64,
    finger_radius: Option<f64>,
    min_spacing: Option<f64>,
    edge_margin: Option<f64>,
    mu: Option<f64>,
    svg: bool,
    time_limit: Option<f64>,
) -> PyResult<(String, Option<String>)> {
    use polygrasp::synthesis::best::{BestOptions, MAX_BOXES};
    let time_limit = time_limit
        .map(|s| BestOptions::time_limit_of(s).map_err(|e| input_error(format!("time_limit: {e}"))))
        .transpose()?;
    if !(gap.is_finite() && gap > 0.0) {
        return Err(input_error(format!(
            "gap: must be a finite number > 0, got {gap}"
        )));
    }
    if max_boxes == 0 || max_boxes > MAX_BOXES {
        return Err(input_error(format!(
            "max_boxes: must be from 1 to {MAX_BOXES}, got {max_boxes}"
        )));
    }
    let scene = load(scene, mu)?;
    let problem = polygrasp::api::hand::problem(
        &scene,
        &hand(models, edges, finger_radius, min_spacing, edge_margin),
    )
    .map_err(verb_error)?;
    let mut options = BestOptions::new(gap, max_boxes);
    options.time_limit = time_limit;
    let found = interruptible(py, || polygrasp::synthesis::best::best(&problem, &options))?
        .map_err(|e| input_error(format!("best: {e}")))?;
    let doc = polygrasp::api::best::BestRecord {
        name: scene.name.as_deref(),
        models: problem.hand().letters(),
        found: &found,
        requested_gap: gap,
        at_vertex: found
            .contacts
            .as_deref()
            .map(polygrasp::api::best::at_vertex)
            .unwrap_or_default(),
    };
    let figure = match (&found.contacts, svg) {
        (Some(contacts), true) => {
            let g =
                polygrasp::closure::Grasp::new(problem.polygon(), Some(problem.center()), contacts)
                    .map_err(input_error)?;
            let words = polygrasp::api::hand::hand_words(&problem);
            let title = format!("{}: the best grasp of {words}", title(&scene));
            Some(
                polygrasp::api::draw::grasp_figure_of_discs(
                    problem.polygon(),
                    &g,
                    &title,
                    problem.reach().radius(),
                )
                .map_err(verb_error)?
                .to_string(),
            )
        }
        _ => None,
    };
    Ok((to_json(&doc)?, figure))
}

/// Runs `work` on a pool of `threads` threads (1 to 256), or on the global pool.
fn on_threads<T: Send>(threads: Option<usize>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    match threads {
        None => Ok(work()),
        Some(n) if (1..=MAX_THREADS).contains(&n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| input_error(format!("threads: {e}")))?;
            Ok(pool.install(work))
        }
        Some(n) => Err(input_error(format!(
            "threads: must be from 1 to {MAX_THREADS}, got {n}"
        ))),
    }
}

/// `check_many`: the NDJSON `polygrasp batch` writes for these scenes, one line each, in order
/// (a bad scene is a line with its error, as in a batch).
#[pyfunction]
#[pyo3(signature = (scenes, *, mu=None, epsilon="l1", critical_mu=false, metrics=false, threads=None))]
fn check_many(
    py: Python<'_>,
    scenes: &Bound<'_, PyAny>,
    mu: Option<f64>,
    epsilon: &str,
    critical_mu: bool,
    metrics: bool,
    threads: Option<usize>,
) -> PyResult<String> {
    use polygrasp::batch::{run, BatchOptions};
    if let Some(mu) = mu {
        polygrasp::closure::model::check_mu(mu).map_err(|e| input_error(format!("mu: {e}")))?;
    }
    let mut input = String::new();
    for (i, scene) in scenes.try_iter()?.enumerate() {
        let text = scene_text(&scene?).map_err(|e| input_error(format!("scenes[{i}]: {e}")))?;
        if text.contains('\n') {
            // One scene per line: a scene's own newlines are white space between its tokens
            // (a newline inside a JSON string is refused by JSON itself).
            input.push_str(&text.replace(['\n', '\r'], " "));
        } else {
            input.push_str(&text);
        }
        input.push('\n');
    }
    let mut options = BatchOptions::new(
        SceneOverrides::new(Vec::new(), mu),
        polygrasp::closure::CheckOptions::with_metric(metric(epsilon)?),
    );
    options.critical_mu = critical_mu;
    options.metrics = metrics;
    let out = interruptible(py, || {
        on_threads(threads, || {
            let mut out = Vec::with_capacity(input.len());
            run(input.as_bytes(), &mut out, &options, |_| {}).map(|_| out)
        })
    })??;
    let out = out.map_err(|e| input_error(format!("check_many: {e}")))?;
    String::from_utf8(out).map_err(input_error)
}

/// `check_batch`'s native half: the arrays are validated and laid out by the Python half (2-D,
/// C-contiguous, the models and coefficients flattened with whether each has a value per row and
/// per contact).
#[pyfunction]
#[pyo3(signature = (vertices, center, edges, s, frictional, frictional_per, mu, mu_per, epsilon,
    critical_mu, threads))]
#[allow(clippy::too_many_arguments)]
fn check_batch<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    center: Option<[f64; 2]>,
    edges: PyReadonlyArray2<'py, i64>,
    s: PyReadonlyArray2<'py, f64>,
    frictional: PyReadonlyArray1<'py, bool>,
    frictional_per: (bool, bool),
    mu: PyReadonlyArray1<'py, f64>,
    mu_per: (bool, bool),
    epsilon: bool,
    critical_mu: bool,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let contiguous = |name: &str| input_error(format!("{name}: the array must be C-contiguous"));
    let v = vertices.as_slice().map_err(|_| contiguous("vertices"))?;
    // The polygon through the scene's reader: its checks and its messages.
    let points: Vec<String> = v
        .chunks_exact(2)
        .map(|p| format!("[{},{}]", json_number(p[0]), json_number(p[1])))
        .collect();
    let mut text = format!("{{\"vertices\":[{}]", points.join(","));
    if let Some([x, y]) = center {
        text.push_str(&format!(
            ",\"center\":[{},{}]",
            json_number(x),
            json_number(y)
        ));
    }
    text.push('}');
    let scene =
        Scene::from_json(&text, &SceneOverrides::default()).map_err(|f| input_error(f.error))?;
    let k = edges.as_array().ncols();
    let edges = edges.as_slice().map_err(|_| contiguous("edges"))?;
    let s = s.as_slice().map_err(|_| contiguous("s"))?;
    let frictional = frictional
        .as_slice()
        .map_err(|_| contiguous("frictional"))?;
    let mu = mu.as_slice().map_err(|_| contiguous("mu"))?;
    let center = scene.center_given.then(|| scene.grasp.center());
    let part = Part::new(&scene.polygon, center).map_err(input_error)?;
    let columns = Columns {
        contacts: k,
        edges,
        s,
        frictional: Cells {
            data: frictional,
            per_row: frictional_per.0,
            per_contact: frictional_per.1,
        },
        mu: Cells {
            data: mu,
            per_row: mu_per.0,
            per_contact: mu_per.1,
        },
    };
    let wanted = Wanted {
        epsilon,
        critical_mu,
    };
    let answers = interruptible(py, || {
        on_threads(threads, || {
            polygrasp::arrays::check_arrays_until(
                &part,
                &columns,
                wanted,
                polygrasp::region::interrupt::stop_flag(),
            )
        })
    })??;
    let answers = answers.map_err(|e| match e {
        polygrasp::arrays::ArrayError::Memory { .. } => {
            pyo3::exceptions::PyMemoryError::new_err(format!("check_batch: {e}"))
        }
        e => input_error(e),
    })?;
    let out = PyDict::new(py);
    out.set_item("status", answers.status.into_pyarray(py))?;
    if let Some(e) = answers.epsilon {
        out.set_item("epsilon", e.into_pyarray(py))?;
    }
    if let Some(c) = answers.critical_mu {
        out.set_item("critical_mu", c.into_pyarray(py))?;
    }
    Ok(out)
}

/// A number as JSON: the shortest text that reads back to the same `f64`; one out of `f64`'s
/// range when it is not finite, so that the scene's reader names its field ("vertices[2]: number
/// is not finite").
fn json_number(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else if x < 0.0 {
        "-1e999".to_string()
    } else {
        "1e999".to_string()
    }
}

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("InputError", m.py().get_type::<InputError>())?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(slide, m)?)?;
    m.add_function(wrap_pyfunction!(forces, m)?)?;
    m.add_function(wrap_pyfunction!(draw, m)?)?;
    m.add_function(wrap_pyfunction!(import_part, m)?)?;
    m.add_function(wrap_pyfunction!(feasibility_map, m)?)?;
    m.add_function(wrap_pyfunction!(regions, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(sample, m)?)?;
    m.add_function(wrap_pyfunction!(best, m)?)?;
    m.add_function(wrap_pyfunction!(check_many, m)?)?;
    m.add_function(wrap_pyfunction!(check_batch, m)?)?;
    Ok(())
}
