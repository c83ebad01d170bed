//! The prompts: typed values, cross-section distances, save-as names, the open list and the
//! yes/no questions.

use super::line::Edit;
use super::update::{edit, Action, Effect};
use super::{fe, fields, App, Level, Prompt, Target};
use std::path::PathBuf;

/// Applies a prompt action (typing, accept, cancel, list moves).
pub(super) fn handle(app: &mut App, action: Action) -> Vec<Effect> {
    let Some(prompt) = app.prompt.take() else {
        return vec![];
    };
    match (prompt, action) {
        (p, Action::PromptCancel) => cancel(app, p),
        (p, Action::PromptAccept) => accept(app, p),
        (Prompt::Open { files, selected }, Action::PromptMove(d)) => {
            let n = files.len().max(1) as i32;
            let selected = (selected as i32 + d).rem_euclid(n) as usize;
            app.prompt = Some(Prompt::Open { files, selected });
            vec![]
        }
        (mut p, a) => {
            let line = &mut app.line;
            if let Some(text) = text_mut(&mut p) {
                match a {
                    Action::PromptChar(c) => line.insert(text, &c.to_string()),
                    Action::PromptPaste(s) => line.insert(text, &s),
                    Action::PromptBackspace => line.edit(text, Edit::Backspace),
                    Action::PromptEdit(e) => line.edit(text, e),
                    _ => {}
                }
            }
            if let Prompt::Value { fresh, .. } = &mut p {
                *fresh = line.selected;
            }
            app.prompt = Some(p);
            vec![]
        }
    }
}

/// When a text prompt opened (or changed kind) since `before` (the prompt's kind then), its
/// cursor goes to the end and its text is selected.
pub(super) fn fresh_line_if_opened(app: &mut App, before: Option<std::mem::Discriminant<Prompt>>) {
    if app.prompt.as_ref().map(std::mem::discriminant) != before {
        if let Some(text) = app.prompt.as_mut().and_then(text_mut) {
            app.line = super::line::LineEdit::fresh(text);
        }
    }
}

/// The text of a text prompt (`None` for the list and question prompts).
fn text_mut(p: &mut Prompt) -> Option<&mut String> {
    match p {
        Prompt::Value { text, .. }
        | Prompt::Sections { text }
        | Prompt::HistoryFile { text }
        | Prompt::Export { text }
        | Prompt::SaveAs { text } => Some(text),
        _ => None,
    }
}

fn cancel(app: &mut App, p: Prompt) -> Vec<Effect> {
    match p {
        Prompt::ConfirmOverwrite { text, .. } => {
            app.say(Level::Info, "not saved: choose another name".into());
            app.prompt = Some(Prompt::SaveAs { text });
            vec![]
        }
        p @ (Prompt::Restore { .. }
        | Prompt::Locked { .. }
        | Prompt::ExternalConflict { .. }
        | Prompt::SaveConflict { .. }
        | Prompt::ConfirmOpen { .. }) => super::recover::later(app, p),
        Prompt::SaveAs { .. } => {
            // A save-then-open that was not saved opens nothing.
            app.pending_open = None;
            vec![]
        }
        _ => vec![],
    }
}

fn accept(app: &mut App, p: Prompt) -> Vec<Effect> {
    match p {
        Prompt::Value { target, text, .. } => {
            let parsed = match text.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("'{}' is not a number", text.trim())),
            };
            let done = parsed.and_then(|v| match target {
                Target::Field(key) => match fields::by_key(key) {
                    Some(f) => {
                        let v = super::bounds::typed(f, v)?;
                        Ok(edit(app, |s| (f.set)(s, v)))
                    }
                    None => Ok(vec![]),
                },
                Target::Sleeper(c) => {
                    let v = fe::check_typed(c.column, v)?;
                    match app.fe.panel.clone() {
                        Ok(panel) => Ok(edit(app, |s| fe::set_cell(s, &panel, c, v))),
                        Err(why) => Err(format!("the FE case cannot be read: {why}")),
                    }
                }
            });
            match done {
                Ok(fx) => fx,
                Err(why) => {
                    app.say(Level::Error, format!("{}: {why}", target.name()));
                    app.prompt = Some(Prompt::Value {
                        target,
                        text,
                        fresh: false,
                    });
                    vec![]
                }
            }
        }
        Prompt::Export { text } => super::export::accept(app, text),
        Prompt::HistoryFile { text } => {
            let t = text.trim();
            if t.is_empty() {
                app.say(Level::Error, "history file: give a path".into());
                app.prompt = Some(Prompt::HistoryFile { text });
                return vec![];
            }
            vec![Effect::ReadHistory(PathBuf::from(t))]
        }
        Prompt::Sections { text } => {
            let xs: Result<Vec<f64>, _> = text.split_whitespace().map(str::parse::<f64>).collect();
            match xs {
                Ok(xs)
                    if xs.len() == 4
                        && xs
                            .iter()
                            .all(|x| x.is_finite() && (0.0..=5000.0).contains(x)) =>
                {
                    app.sections_mm.copy_from_slice(&xs);
                    super::grind::replan(app);
                    vec![]
                }
                _ => {
                    app.say(
                        Level::Error,
                        "cross-sections: give 4 distances from TP in mm, 0..5000".into(),
                    );
                    app.prompt = Some(Prompt::Sections { text });
                    vec![]
                }
            }
        }
        Prompt::SaveAs { text } => match save_as_path(&app.sessions_dir, &text)
            .and_then(|path| super::recover::save_effect(app, path, Some(text.clone())))
        {
            Ok(e) => vec![e],
            Err(why) => {
                app.say(Level::Error, why);
                app.prompt = Some(Prompt::SaveAs { text });
                vec![]
            }
        },
        Prompt::Open { files, selected } => match files.get(selected) {
            Some(p) if app.dirty => {
                app.prompt = Some(Prompt::ConfirmOpen { path: p.clone() });
                vec![]
            }
            Some(p) => vec![Effect::Open(p.clone())],
            None => vec![],
        },
        p @ (Prompt::Restore { .. }
        | Prompt::Locked { .. }
        | Prompt::ExternalConflict { .. }
        | Prompt::SaveConflict { .. }
        | Prompt::ConfirmOpen { .. }) => {
            // Answered by letters (PromptChoose), not by Enter.
            app.prompt = Some(p);
            vec![]
        }
        Prompt::ConfirmOverwrite { path, .. } => vec![Effect::Save {
            path,
            session: app.session.clone(),
            expect: None,
            confirm: None,
        }],
        Prompt::ConfirmQuit => {
            app.quit = true;
            vec![Effect::DeleteRecovery, Effect::Quit]
        }
    }
}

/// The path for a save-as name: a plain file name in the sessions folder, `.toml` added.
pub fn save_as_path(dir: &std::path::Path, name: &str) -> Result<PathBuf, String> {
    let name = name.trim();
    if name.is_empty() || name.starts_with('.') || name.contains(['/', '\\']) {
        return Err(format!(
            "'{name}': give a plain file name (saved in {})",
            dir.display()
        ));
    }
    let file = if name.ends_with(".toml") {
        name.to_string()
    } else {
        format!("{name}.toml")
    };
    Ok(dir.join(file))
}
