//! `polygrasp manpages DIR`: the manual pages, `polygrasp.1` and one per verb
//! (`polygrasp-check.1`, ...), written into DIR (clap_mangen).

use super::fail::{fail, Fail};
use clap::{Args, CommandFactory};
use std::path::PathBuf;
use std::process::ExitCode;

/// Flags of `manpages`.
#[derive(Args)]
pub struct ManpagesArgs {
    /// The directory to write the pages into (made if missing), e.g. ~/.local/share/man/man1.
    pub dir: PathBuf,
}

/// Writes the pages and names them on stderr.
pub fn run(a: ManpagesArgs) -> Result<ExitCode, Fail> {
    let dir = a.dir.display();
    std::fs::create_dir_all(&a.dir).map_err(|e| fail(format!("{dir}: cannot create: {e}")))?;
    clap_mangen::generate_to(crate::Cli::command(), &a.dir)
        .map_err(|e| fail(format!("{dir}: cannot write: {e}")))?;
    eprintln!("polygrasp: wrote the manual pages into {dir}");
    Ok(ExitCode::SUCCESS)
}
