//! The text of the dialogs that keep work from being lost (restore, read-only, conflicts):
//! each states its choices and what each one does.

use crate::app::{App, Prompt};
use ratatui::text::Line;

/// Title and lines of the dialog `p` (one of restore, locked, external-edit and save
/// conflicts; other prompts give an empty box).
pub fn lines(p: &Prompt, app: &App) -> (String, Vec<Line<'static>>) {
    match p {
        Prompt::Restore { found, more } => {
            let of = found
                .path
                .as_ref()
                .map_or("The embedded default session".into(), |_| app.file_name());
            let file = found
                .file
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            let mut v = vec![
                Line::from(format!(
                    "{of} has unsaved changes of a workbench that ended"
                )),
                Line::from(format!("({}), kept in {file}.", found.owner)),
                Line::from("y = restore them   n = discard them (deletes the file)"),
                Line::from("Esc = decide later (keeps the file, offered at the next start)"),
            ];
            if !more.is_empty() {
                v.push(Line::from(format!(
                    "{} more recovery file(s) after this one",
                    more.len()
                )));
            }
            ("Unsaved work found".into(), v)
        }
        Prompt::Locked { holder } => (
            "Session in use".into(),
            vec![
                Line::from(format!(
                    "{} is being edited by another workbench: {holder}.",
                    app.file_name()
                )),
                Line::from("y = open it read-only (no saves to it; S saves a copy)"),
                Line::from("q = quit"),
            ],
        ),
        Prompt::ExternalConflict { .. } => (
            "Session file changed on disk".into(),
            vec![
                Line::from(format!(
                    "{} was changed by another program; you have unsaved edits.",
                    app.file_name()
                )),
                Line::from("k = keep my edits (a save overwrites the file's new version)"),
                Line::from("r = reload the file's version (u undoes; recovery file kept)"),
                Line::from("Esc = keep my edits for now (saving will ask)"),
            ],
        ),
        Prompt::SaveConflict { path, why } => (
            "Not saved: the file changed".into(),
            vec![
                Line::from(format!(
                    "{}: {why}",
                    path.file_name().map_or_else(
                        || path.display().to_string(),
                        |n| n.to_string_lossy().into()
                    )
                )),
                Line::from("o = overwrite it with my version"),
                Line::from("r = reload the file's version (u undoes)"),
                Line::from("a = save as another file   Esc = cancel"),
            ],
        ),
        _ => (String::new(), Vec::new()),
    }
}
