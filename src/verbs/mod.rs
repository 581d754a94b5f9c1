//! The verbs of the command line, a module each: its flags (a clap `Args`), its `run`, and
//! what it prints. Adding a verb is a new module here and one line in `main`'s `Verb`. The
//! shared modules: `scene_file` (the scene file and its flags), `object` (the object file and the
//! hand of the synthesis verbs), `output` (stdout, figures, progress) and `fail` (errors).

pub mod batch;
pub mod best;
pub mod check;
pub mod completions;
pub mod draw;
pub mod fail;
pub mod forces;
pub mod manpages;
pub mod map;
pub mod object;
pub mod output;
pub mod plan;
pub mod regions;
pub mod sample;
pub mod scene_file;
pub mod slide;
