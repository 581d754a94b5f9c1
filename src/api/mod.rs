//! The verbs as library calls, one module per verb: each takes a validated [`Scene`] and a
//! request (the verb's options, named as the command line names its flags) and returns its
//! record, the document the command line prints with `--json` (the contract's fields of DESIGN
//! §5). The request, the call and the record of a verb live together in its module. Results that
//! are one library value serialize themselves (maps and atlases, plans' moves and stops, regions'
//! segments and certificates, samples and best grasps); a record here is an answer composed of
//! several (the scene, the report, the options). The command line (`src/cli/`) and the Python
//! package are two thin faces over these; the text each prints is its own.
//!
//! Errors are one line, as the command line prints them: [`VerbError::message`], and whether it
//! is about the scene (the command line then names the file first).

pub mod best;
pub mod check;
pub mod draw;
pub mod forces;
pub mod hand;
pub mod map;
pub mod plan;
pub mod regions;
pub mod sample;
pub mod slide;

use crate::closure::ContactModel;
use crate::region::reach::Reach;
use crate::region::RegionError;
use crate::scene::Scene;
use std::fmt;

/// A request a verb cannot answer: one line, naming the flag or the scene's field at fault.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VerbError {
    /// What is wrong, beginning with the flag (`--edges 0,9: ...`) or the scene's field.
    pub message: String,
    /// Whether it is about the scene file (the command line writes the file's name before it).
    pub of_scene: bool,
}

impl VerbError {
    /// An error about a flag (or an option of the call).
    pub fn flag(message: impl fmt::Display) -> VerbError {
        VerbError {
            message: message.to_string(),
            of_scene: false,
        }
    }

    /// An error about the scene.
    pub fn scene(message: impl fmt::Display) -> VerbError {
        VerbError {
            message: message.to_string(),
            of_scene: true,
        }
    }

    /// The line the command line prints for a scene read from `file`.
    pub fn in_file(&self, file: &str) -> String {
        if self.of_scene {
            format!("{file}: {}", self.message)
        } else {
            self.message.clone()
        }
    }
}

impl fmt::Display for VerbError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for VerbError {}

/// Disc fingers of `radius`, contacts at least `spacing` apart and at least `margin` from every
/// vertex (`--edge-margin`; 0 for none), with the flags' errors.
pub fn reach(scene: &Scene, radius: f64, spacing: f64, margin: f64) -> Result<Reach, VerbError> {
    Reach::new(&scene.polygon, radius, spacing)
        .map_err(|e| reach_error(radius, spacing, &e))?
        .with_edge_margin(margin)
        .map_err(|e| {
            VerbError::flag(format!(
                "--edge-margin {}: {e}",
                crate::geometry::Short(margin)
            ))
        })
}

/// [`reach`] when any of them is given, else `None` (points, anywhere).
pub fn reach_if(
    scene: &Scene,
    radius: Option<f64>,
    spacing: Option<f64>,
    margin: Option<f64>,
) -> Result<Option<Reach>, VerbError> {
    (radius.is_some() || spacing.is_some() || margin.is_some())
        .then(|| {
            reach(
                scene,
                radius.unwrap_or(0.0),
                spacing.unwrap_or(0.0),
                margin.unwrap_or(0.0),
            )
        })
        .transpose()
}

/// The one-line error of `--finger-radius` or `--min-spacing`.
pub fn reach_error(radius: f64, spacing: f64, e: &RegionError) -> VerbError {
    match e {
        RegionError::Spacing { .. } => VerbError::flag(format!(
            "--min-spacing {}: {e}",
            crate::geometry::Short(spacing)
        )),
        e => VerbError::flag(format!(
            "--finger-radius {}: {e}",
            crate::geometry::Short(radius)
        )),
    }
}

/// The most fingers the sweeping verbs take (`slide`, `map`): a hand's.
pub const MAX_FINGERS: usize = 5;

/// The scene's grasp, which must have from two to [`MAX_FINGERS`] contacts (`verb` names the
/// verb in the error).
pub fn require_fingers(scene: &Scene, verb: &str) -> Result<(), VerbError> {
    let k = scene.contacts.len();
    if !(2..=MAX_FINGERS).contains(&k) {
        return Err(VerbError::scene(format!(
            "contacts: {verb} takes grasps of 2 to {MAX_FINGERS} contacts, the scene has {k}"
        )));
    }
    Ok(())
}

/// The scene's grasp, which must have contacts.
pub fn require_contacts(scene: &Scene) -> Result<(), VerbError> {
    if scene.contacts.is_empty() {
        return Err(VerbError::scene(
            "contacts: the scene has no contacts: give them in the file or with --contact",
        ));
    }
    Ok(())
}

/// The models of three fingers: the scene's three contacts', else all frictional with the
/// default mu (`flag` names the verb or flag in the error).
pub fn three_models(scene: &Scene, flag: &str) -> Result<[ContactModel; 3], VerbError> {
    if scene.contacts.len() == 3 {
        return Ok([
            scene.contacts[0].model,
            scene.contacts[1].model,
            scene.contacts[2].model,
        ]);
    }
    let mu = scene.default_mu.ok_or_else(|| {
        VerbError::scene(format!(
            "{flag}: the scene has no three contacts to take models from and no mu: give --mu"
        ))
    })?;
    Ok([ContactModel::Frictional { mu }; 3])
}

/// The three comma-separated fields of a flag's value, or `None`.
fn three_fields(text: &str) -> Option<[&str; 3]> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [a, b, c] => Some([a, b, c]),
        _ => None,
    }
}

/// Parses a wrench `FX,FY,MZ` given to `flag`: three finite numbers within 1e100.
pub fn parse_wrench(flag: &str, text: &str) -> Result<[f64; 3], VerbError> {
    let bad = || {
        VerbError::flag(format!(
            "{flag} {text}: expected FX,FY,MZ, three numbers, e.g. 0,-1,0.2"
        ))
    };
    let parts = three_fields(text).ok_or_else(bad)?;
    let mut w = [0.0; 3];
    for (x, p) in w.iter_mut().zip(parts) {
        *x = p.parse::<f64>().map_err(|_| bad())?;
    }
    check_wrench(&format!("{flag} {text}"), w)?;
    Ok(w)
}

/// A wrench's components must be finite and within 1e100; `what` names it in the error (a flag
/// and its value, `--wrench 0,1,2`, or a place, `task[3]`).
pub fn check_wrench(what: &str, w: [f64; 3]) -> Result<(), VerbError> {
    if w.iter()
        .any(|x| !(x.is_finite() && x.abs() <= crate::geometry::COORD_MAX))
    {
        return Err(VerbError::flag(format!(
            "{what}: components must be finite, at most 1e100 in magnitude"
        )));
    }
    Ok(())
}

/// [`check_wrench`] of `--wrench FX,FY,MZ`, the wrench echoed as given.
pub fn check_wrench_flag(w: [f64; 3]) -> Result<(), VerbError> {
    let [x, y, z] = w.map(crate::geometry::Short);
    check_wrench(&format!("--wrench {x},{y},{z}"), w)
}

/// Which closure test decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The exact positive-spanning test on the primitive wrenches (DESIGN §3).
    #[default]
    Hull,
    /// The paper's test: rank 3 and an internal force meeting eq. (2), from Appendix A.
    Paper,
}

impl Method {
    /// `"hull"` or `"paper"`.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Hull => "hull",
            Method::Paper => "paper",
        }
    }
}

/// Checks an edge pair given to `--edges` (its text for the message) against the polygon.
pub fn check_edges(scene: &Scene, text: &str, edges: &[usize]) -> Result<(), VerbError> {
    for &e in edges {
        scene
            .polygon
            .edge(e)
            .map_err(|err| VerbError::flag(format!("--edges {text}: {err}")))?;
    }
    Ok(())
}
