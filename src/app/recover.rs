//! The dialogs that keep work from being lost: restoring a recovery file (`y` restore, `n`
//! discard, `Esc` later), a session file held by another workbench (read-only), the session
//! file changed on disk while there are unsaved edits (keep / reload) and before a save
//! (overwrite / reload / save as).

use super::update::{changed, recovery_text, start, Action, Effect};
use super::{App, Level, Prompt};
use frogbench_study::session::Session;
use std::path::PathBuf;

/// What identifies the content of a session file on disk: its modification time and the
/// checksum of its bytes (the content decides; the time is reported).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileStamp {
    /// Modification time, ms since the Unix epoch (`None` where the platform has none).
    pub modified_ms: Option<u128>,
    /// `fnv1a64:` checksum of the bytes.
    pub checksum: String,
}

/// Unsaved work of a workbench that ended without saving, read from its recovery file.
#[derive(Debug, Clone, PartialEq)]
pub struct Recovered {
    /// The recovered session.
    pub session: Box<Session>,
    /// The session file it belonged to (`None`: the embedded default, never saved).
    pub path: Option<PathBuf>,
    /// The recovery file.
    pub file: PathBuf,
    /// Who wrote it: "pid N on HOST".
    pub owner: String,
}

/// Recovery files were found: offer the first.
pub(super) fn found(app: &mut App, mut list: Vec<Recovered>) -> Vec<Effect> {
    if list.is_empty() {
        return vec![];
    }
    let first = list.remove(0);
    app.prompt = Some(Prompt::Restore {
        found: Box::new(first),
        more: list,
    });
    vec![]
}

/// The session file is held by another workbench (`holder`): read-only, and ask.
pub(super) fn locked(app: &mut App, holder: String) {
    app.say(
        Level::Error,
        format!("read-only: {} is being edited by {holder}", app.file_name()),
    );
    app.read_only = Some(holder.clone());
    app.prompt = Some(Prompt::Locked { holder });
}

/// The save to `path` was not done: the file changed on disk (`why`).
pub(super) fn save_conflict(app: &mut App, path: PathBuf, why: String) {
    app.say(Level::Error, format!("not saved: {why}"));
    app.pending_open = None;
    app.prompt = Some(Prompt::SaveConflict { path, why });
}

/// The save of the session to `path`, expecting the file as it was last seen there; refused
/// while the session is read-only. `typed`: the name typed in the save-as prompt, given back
/// to it when `path` is another existing file (the user is asked first).
pub(super) fn save_effect(
    app: &App,
    path: PathBuf,
    typed: Option<String>,
) -> Result<Effect, String> {
    let own = app.path.as_ref() == Some(&path);
    if let (true, Some(holder)) = (own, &app.read_only) {
        return Err(format!(
            "read-only: {} is being edited by {holder}; S saves a copy under another name",
            app.file_name()
        ));
    }
    Ok(Effect::Save {
        expect: if own { app.disk.clone() } else { None },
        confirm: if own { None } else { typed },
        path,
        session: app.session.clone(),
    })
}

/// Takes the file's version `session` (stamp `stamp`) in place of the edits on screen (one
/// undo step: `u` brings them back); `keep_recovery`: the recovery file of the edits stays.
pub(super) fn reload(
    app: &mut App,
    session: Session,
    stamp: Option<FileStamp>,
    keep_recovery: bool,
) -> Vec<Effect> {
    app.mark_saved(&session);
    app.disk = stamp;
    let before = std::mem::replace(&mut app.session, std::sync::Arc::new(session));
    app.undo.push(before);
    app.redo.clear();
    app.say(
        Level::Info,
        format!("reloaded {} from disk (u undoes)", app.file_name()),
    );
    let mut fx = changed(app);
    if keep_recovery {
        fx.retain(|e| *e != Effect::DeleteRecovery);
    }
    fx.push(Effect::Watch(app.watched_files()));
    fx
}

/// A letter typed in one of the dialogs.
pub(super) fn choose(app: &mut App, c: char) -> Vec<Effect> {
    let Some(p) = app.prompt.take() else {
        return vec![];
    };
    match (p, c) {
        (Prompt::Restore { found, more }, 'y') => {
            let fx = restore(app, *found);
            offer_next(app, more);
            fx
        }
        (Prompt::Restore { found, more }, 'n') => {
            app.say(
                Level::Info,
                format!("discarded the unsaved work of {}", found.owner),
            );
            offer_next(app, more);
            vec![Effect::DeleteRecoveryFile(found.file)]
        }
        (Prompt::Locked { .. }, 'y' | 'r') => vec![],
        (Prompt::Locked { .. }, 'q' | 'n') => {
            app.quit = true;
            vec![Effect::Quit]
        }
        (Prompt::ExternalConflict { session, stamp }, 'r') => reload(app, *session, stamp, true),
        (Prompt::ExternalConflict { session, stamp }, 'k') => {
            // The file's version is now what "unsaved" compares with; saving overwrites it.
            app.mark_saved(&session);
            app.disk = stamp;
            app.say(
                Level::Info,
                "kept your edits (s overwrites the file)".into(),
            );
            changed(app)
        }
        (Prompt::SaveConflict { path, .. }, 'o') => vec![Effect::Save {
            path,
            session: app.session.clone(),
            expect: None,
            confirm: None,
        }],
        (Prompt::SaveConflict { path, .. }, 'r') => vec![Effect::Reload(path)],
        (Prompt::SaveConflict { .. }, 'a') => super::update::update(app, Action::StartSaveAs),
        (Prompt::ConfirmOpen { path }, 's') => save_then_open(app, path),
        (Prompt::ConfirmOpen { path }, 'd') => {
            app.say(
                Level::Info,
                format!("discarded the unsaved edits; opening {}", path.display()),
            );
            vec![Effect::DeleteRecovery, Effect::Open(path)]
        }
        (p, _) => {
            app.prompt = Some(p);
            vec![]
        }
    }
}

/// Saves the session to its file and opens `path` once the save succeeded (the save-as
/// prompt first for a session without a file); a save that cannot start opens nothing.
fn save_then_open(app: &mut App, path: PathBuf) -> Vec<Effect> {
    let Some(own) = app.path.clone() else {
        app.pending_open = Some(path);
        return super::update::update(app, Action::StartSaveAs);
    };
    match save_effect(app, own, None) {
        Ok(e) => {
            app.pending_open = Some(path);
            vec![e]
        }
        Err(why) => {
            app.say(Level::Error, format!("{why}; nothing opened"));
            vec![]
        }
    }
}

/// Esc in one of the dialogs: nothing is decided (the recovery file stays, the edits stay).
pub(super) fn later(app: &mut App, p: Prompt) -> Vec<Effect> {
    match p {
        Prompt::Restore { found, more } => {
            let name = found
                .file
                .file_name()
                .map(|n| n.to_string_lossy().into_owned());
            app.say(
                Level::Info,
                format!(
                    "recovery file kept, offered again at the next start: {}",
                    name.unwrap_or_default()
                ),
            );
            offer_next(app, more);
        }
        Prompt::ExternalConflict { .. } => {
            app.say(Level::Info, "kept your edits; saving will ask".into())
        }
        Prompt::SaveConflict { .. } => app.say(Level::Info, "not saved".into()),
        Prompt::ConfirmOpen { path } => app.say(
            Level::Info,
            format!("not opened {}: your edits stay", path.display()),
        ),
        _ => {}
    }
    vec![]
}

fn offer_next(app: &mut App, more: Vec<Recovered>) {
    if app.prompt.is_none() && !more.is_empty() {
        found(app, more);
    }
}

/// Restores recovered work onto the session file open now (whose version on disk stays what
/// "unsaved" compares with).
fn restore(app: &mut App, r: Recovered) -> Vec<Effect> {
    let (view, dir, model, path) = (
        app.view,
        app.sessions_dir.clone(),
        app.model,
        app.path.clone(),
    );
    let (saved_key, disk, read_only) =
        (app.saved_key.take(), app.disk.take(), app.read_only.take());
    // The session before the restore is one undo step back (with the steps before it).
    let mut undo = std::mem::take(&mut app.undo);
    undo.push(app.session.clone());
    // The time and the message log carry over (the restore message shows on the status line).
    super::log::renew(app, App::new(*r.session, path, dir));
    app.undo = undo;
    app.view = view;
    app.model = model;
    app.saved_key = saved_key;
    app.disk = disk;
    app.read_only = read_only;
    app.refresh_dirty();
    app.say(
        Level::Info,
        format!("restored the unsaved work of {} (u undoes)", r.owner),
    );
    let mut fx = start(app, true);
    if app.dirty {
        fx.extend(recovery_text(app).map(Effect::WriteRecovery));
    }
    fx.push(Effect::DeleteRecoveryFile(r.file));
    fx
}
