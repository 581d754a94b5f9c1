//! `polygrasp manpages DIR`: the manual pages, `polygrasp.1` and one per verb
//! (`polygrasp-check.1`, ...), written into DIR: clap_mangen's sections, with an EXIT STATUS
//! section of our own (the one exit rule of every verb).

use super::fail::{fail, Fail};
use clap::{Args, CommandFactory};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Flags of `manpages`.
#[derive(Args)]
pub struct ManpagesArgs {
    /// The directory to write the pages into (made if missing), e.g. ~/.local/share/man/man1.
    pub dir: PathBuf,
}

/// The EXIT STATUS section, in roff: the answering verbs' four codes, or the two of the verbs
/// that only write (completions, manpages).
fn exit_status(answers: bool) -> &'static str {
    if answers {
        ".SH \"EXIT STATUS\"\n.TP\n0\nThe answer is yes: closure holds, something was found.\n\
         .TP\n1\nThe answer is a valid no (no closure, nothing found); the document is printed.\n\
         .TP\n2\nBad input or any error, with one line on stderr naming the file, field or flag.\n\
         .TP\n3\nThe work stopped at a budget or a time limit (best, regions, plan, sample \\-\\-max\\-tries) before the answer was complete; the answer so far is printed.\n"
    } else {
        ".SH \"EXIT STATUS\"\n.TP\n0\nWritten.\n.TP\n2\nBad input or any error, with one line on stderr.\n"
    }
}

/// One page: clap_mangen's sections in its order, EXIT STATUS before VERSION; its file name.
fn page(cmd: clap::Command, answers: bool) -> std::io::Result<(String, Vec<u8>)> {
    let man = clap_mangen::Man::new(cmd.clone());
    let mut out = Vec::new();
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
    Ok((man.get_filename(), out))
}

/// Writes the pages and names them on stderr: every page or none (a page that cannot be written
/// is named, and the directory is left as it was).
pub fn run(a: ManpagesArgs) -> Result<ExitCode, Fail> {
    let dir = a.dir.display();
    std::fs::create_dir_all(&a.dir).map_err(|e| fail(format!("{dir}: cannot create: {e}")))?;
    let mut cli = crate::Cli::command().disable_help_subcommand(true);
    cli.build();
    let mut pages = Vec::new();
    for verb in cli.get_subcommands().filter(|s| !s.is_hide_set()) {
        let answers = !matches!(verb.get_name(), "completions" | "manpages");
        pages.push(page(verb.clone(), answers).map_err(fail)?);
    }
    pages.push(page(cli.clone(), true).map_err(fail)?);
    // Each page to a temporary name first, then all renamed: a page that cannot be written
    // leaves the directory as it was.
    let mut staged: Vec<(PathBuf, PathBuf)> = Vec::new();
    for (name, bytes) in &pages {
        let path = a.dir.join(name);
        let temp = a.dir.join(format!(".{name}.partial"));
        if let Err(e) = std::fs::write(&temp, bytes) {
            let _ = std::fs::remove_file(&temp);
            for (t, _) in &staged {
                let _ = std::fs::remove_file(t);
            }
            return Err(fail(format!("{}: cannot write: {e}", path.display())));
        }
        staged.push((temp, path));
    }
    for (i, (temp, path)) in staged.iter().enumerate() {
        if let Err(e) = std::fs::rename(temp, path) {
            for (t, _) in &staged[i..] {
                let _ = std::fs::remove_file(t);
            }
            return Err(fail(format!("{}: cannot write: {e}", path.display())));
        }
    }
    eprintln!("polygrasp: wrote the manual pages into {dir}");
    Ok(ExitCode::SUCCESS)
}
