//! `frogbench completions <SHELL>` and `frogbench man`: the shell's completion script and the
//! manual page, both made from the command line's own definition so they cannot drift from
//! it (README.md, "Shell").

use super::{CliError, CmdResult};
use clap::{Args, CommandFactory};
use std::path::PathBuf;

/// Arguments of `completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell the completion script is for.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// Arguments of `man`.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// Folder to write one page per command into (frogbench.1, frogbench-export.1, ...;
    /// created if missing) instead of the main page on standard output.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Runs `completions`: the script on standard output.
pub fn completions(a: CompletionsArgs) -> CmdResult {
    let mut cmd = super::Cli::command();
    let mut buf = Vec::new();
    clap_complete::generate(a.shell, &mut cmd, "frogbench", &mut buf);
    String::from_utf8(buf).map_err(|e| CliError::Internal(format!("completion script: {e}")))
}

/// The command line as the man pages show it: built, so each subcommand carries its full
/// name (`frogbench-export`), and without clap's `help` pseudo-subcommand.
fn built_command() -> clap::Command {
    let mut cmd = super::Cli::command().disable_help_subcommand(true);
    cmd.build();
    cmd
}

/// The roff text of the page of `cmd`.
fn page(cmd: &clap::Command) -> Result<Vec<u8>, CliError> {
    let mut buf = Vec::new();
    clap_mangen::Man::new(cmd.clone())
        .source(concat!("frogbench ", env!("CARGO_PKG_VERSION")))
        .render(&mut buf)
        .map_err(|e| CliError::Internal(format!("man page: {e}")))?;
    Ok(buf)
}

/// `cmd` and its visible subcommands, depth first: (file name, page).
fn pages(cmd: &clap::Command, into: &mut Vec<(String, Vec<u8>)>) -> Result<(), CliError> {
    let name = cmd.get_display_name().unwrap_or_else(|| cmd.get_name());
    into.push((format!("{name}.1"), page(cmd)?));
    for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set()) {
        pages(sub, into)?;
    }
    Ok(())
}

/// Runs `man`: the main page on standard output, or every page written into `--out`.
pub fn man(a: ManArgs) -> CmdResult {
    let cmd = built_command();
    let Some(dir) = a.out else {
        return String::from_utf8(page(&cmd)?)
            .map_err(|e| CliError::Internal(format!("man page: {e}")));
    };
    let mut all = Vec::new();
    pages(&cmd, &mut all)?;
    std::fs::create_dir_all(&dir).map_err(|e| {
        CliError::Input(format!(
            "--out: cannot create the folder '{}': {e}",
            dir.display()
        ))
    })?;
    for (name, text) in &all {
        let path = dir.join(name);
        frogbench_study::fsutil::atomic_write(&path, text)
            .map_err(|e| CliError::Input(format!("--out: {}: {e}", path.display())))?;
    }
    Ok(format!(
        "Wrote {} man pages into {} (read one with: man {}/frogbench.1)\n",
        all.len(),
        dir.display(),
        dir.display()
    ))
}
