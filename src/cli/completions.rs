//! `polygrasp completions SHELL`: the shell's completion script on stdout (clap_complete).

use super::fail::Fail;
use super::output::emit;
use clap::{Args, CommandFactory};
use std::process::ExitCode;

/// Flags of `completions`.
#[derive(Args)]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, elvish or powershell.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// Prints the completion script (for bash: `polygrasp completions bash >
/// ~/.local/share/bash-completion/completions/polygrasp`).
pub fn run(a: CompletionsArgs) -> Result<ExitCode, Fail> {
    let mut script = Vec::new();
    clap_complete::generate(
        a.shell,
        &mut crate::Cli::command(),
        "polygrasp",
        &mut script,
    );
    emit(&String::from_utf8_lossy(&script))?;
    Ok(ExitCode::SUCCESS)
}
