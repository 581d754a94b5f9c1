//! `polygrasp manpages DIR`: the manual pages, `polygrasp.1` and one per verb
//! (`polygrasp-check.1`, ...), written into DIR: clap_mangen's sections, with an EXIT STATUS
//! section of our own (the one exit rule of every verb).

use super::fail::{fail, Fail};
use clap::{Args, CommandFactory};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Flags of `manpages`.
#[derive(Args)]
pub struct ManpagesArgs {
    /// The directory to write the pages into (made if missing), e.g. ~/.local/share/man/man1.
    pub dir: PathBuf,
}

/// The EXIT STATUS section, in roff: the answering verbs' three codes, or the two of the verbs
/// that only write (completions, manpages).
fn exit_status(answers: bool) -> &'static str {
    if answers {
        ".SH \"EXIT STATUS\"\n.TP\n0\nThe answer is yes: closure holds, something was found.\n\
         .TP\n1\nThe answer is a valid no (no closure, nothing found); the document is printed.\n\
         .TP\n2\nBad input or any error, with one line on stderr naming the file, field or flag.\n"
    } else {
        ".SH \"EXIT STATUS\"\n.TP\n0\nWritten.\n.TP\n2\nBad input or any error, with one line on stderr.\n"
    }
}

/// Writes one page: clap_mangen's sections in its order, EXIT STATUS before VERSION.
fn page(cmd: clap::Command, dir: &Path, answers: bool) -> std::io::Result<()> {
    let man = clap_mangen::Man::new(cmd.clone());
    let mut out = std::io::BufWriter::new(std::fs::File::create(dir.join(man.get_filename()))?);
    man.render_title(&mut out)?;
    man.render_name_section(&mut out)?;
    man.render_synopsis_section(&mut out)?;
    man.render_description_section(&mut out)?;
    if cmd.get_arguments().any(|a| !a.is_hide_set()) {
        man.render_options_section(&mut out)?;
    }
    if cmd.has_subcommands() {
        man.render_subcommands_section(&mut out)?;
    }
    out.write_all(exit_status(answers).as_bytes())?;
    if cmd.get_version().is_some() {
        man.render_version_section(&mut out)?;
    }
    out.flush()
}

/// Writes the pages and names them on stderr.
pub fn run(a: ManpagesArgs) -> Result<ExitCode, Fail> {
    let dir = a.dir.display();
    std::fs::create_dir_all(&a.dir).map_err(|e| fail(format!("{dir}: cannot create: {e}")))?;
    let mut cli = crate::Cli::command().disable_help_subcommand(true);
    cli.build();
    let write = || -> std::io::Result<()> {
        for verb in cli.get_subcommands().filter(|s| !s.is_hide_set()) {
            let answers = !matches!(verb.get_name(), "completions" | "manpages");
            page(verb.clone(), &a.dir, answers)?;
        }
        page(cli.clone(), &a.dir, true)
    };
    write().map_err(|e| fail(format!("{dir}: cannot write: {e}")))?;
    eprintln!("polygrasp: wrote the manual pages into {dir}");
    Ok(ExitCode::SUCCESS)
}
