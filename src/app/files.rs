//! Session files arriving in the workbench: a session opened from the sessions folder, and the
//! session file changed on disk (an external edit).

use super::update::{start, Effect, Loaded};
use super::{App, Level, Prompt};

pub(super) fn opened(app: &mut App, l: Loaded) -> Vec<Effect> {
    match l.result {
        Err(why) => {
            app.say(Level::Error, format!("cannot open: {why}"));
            vec![]
        }
        Ok((session, warnings)) => {
            let (view, model) = (app.view, app.model);
            let new = App::new(session, Some(l.path.clone()), app.sessions_dir.clone());
            super::log::renew(app, new);
            app.view = view;
            app.model = model;
            app.disk = l.stamp;
            let text = match warnings.first() {
                Some(w) => (
                    Level::Error,
                    format!("opened {} (warning: {w})", l.path.display()),
                ),
                None => (Level::Info, format!("opened {}", l.path.display())),
            };
            app.say(text.0, text.1);
            let mut fx = start(app, true);
            match l.held_by {
                Some(holder) => super::recover::locked(app, holder),
                None => fx.push(Effect::FindRecovery),
            }
            fx
        }
    }
}

/// The session file changed on disk: without unsaved edits its new version is taken; with
/// them the user is asked (keep mine / reload), and the recovery file stays either way.
pub(super) fn external_edit(app: &mut App, l: Loaded) -> Vec<Effect> {
    let sum = |a: &Option<super::FileStamp>| a.as_ref().map(|s| s.checksum.clone());
    if l.stamp.is_some() && sum(&l.stamp) == sum(&app.disk) {
        return vec![]; // our own save, or only the time changed
    }
    match l.result {
        Err(why) => {
            app.say(
                Level::Error,
                format!("external edit rejected, keeping the last good version: {why}"),
            );
            vec![]
        }
        Ok((session, _)) if session == *app.session => {
            let was_dirty = app.dirty;
            app.mark_saved(&session);
            app.disk = l.stamp;
            app.dirty = false;
            if was_dirty {
                vec![Effect::DeleteRecovery]
            } else {
                vec![]
            }
        }
        Ok((session, _)) if app.dirty => {
            if app.prompt.is_none() {
                app.prompt = Some(Prompt::ExternalConflict {
                    session: Box::new(session),
                    stamp: l.stamp,
                });
            }
            app.say(
                Level::Error,
                format!(
                    "{} changed on disk while you have unsaved edits",
                    l.path.display()
                ),
            );
            vec![]
        }
        Ok((session, _)) => super::recover::reload(app, session, l.stamp, false),
    }
}

/// A save finished: the file's new stamp and version (edits made while it was in flight stay
/// unsaved), or why it failed (the edits kept).
pub(super) fn saved(
    app: &mut App,
    path: std::path::PathBuf,
    result: Result<Box<frogbench_study::session::Session>, String>,
    stamp: Option<super::FileStamp>,
) -> Vec<Effect> {
    match result {
        Ok(saved) => {
            app.disk = stamp;
            app.read_only = None;
            // Keep edits made while the save was in flight; take the checksums the save
            // wrote, so that "unsaved" compares with the session as saved.
            take_checksums(
                &mut std::sync::Arc::make_mut(&mut app.session).profiles,
                &saved.profiles,
            );
            let same = *saved == *app.session;
            app.mark_saved(&saved);
            app.path = Some(path.clone());
            app.say(Level::Info, format!("saved {}", path.display()));
            let mut fx = vec![Effect::Watch(app.watched_files())];
            if same {
                fx.push(Effect::DeleteRecovery);
            }
            if let Some(next) = app.pending_open.take() {
                if same {
                    fx.push(Effect::Open(next));
                } else {
                    app.say(
                        Level::Error,
                        format!(
                            "edits made during the save are unsaved: {} not opened",
                            next.display()
                        ),
                    );
                }
            }
            fx
        }
        Err(why) => {
            let not_opened = app
                .pending_open
                .take()
                .map_or(String::new(), |p| format!("; {} not opened", p.display()));
            app.say(
                Level::Error,
                format!("could not save {}: {why}{not_opened}", path.display()),
            );
            vec![]
        }
    }
}

/// Takes the checksums of `saved` for each profile reference of `to` that names the same file
/// (the references a save refreshed; others, edited since, keep theirs).
fn take_checksums(
    to: &mut frogbench_study::session::ProfileRefs,
    saved: &frogbench_study::session::ProfileRefs,
) {
    let pairs = [(&mut to.wheel, &saved.wheel), (&mut to.rail, &saved.rail)]
        .into_iter()
        .chain(
            to.measured_crossing
                .iter_mut()
                .zip(&saved.measured_crossing),
        )
        .chain(to.grind_from.iter_mut().zip(&saved.grind_from));
    for (r, s) in pairs {
        if r.path == s.path {
            r.checksum = s.checksum.clone();
        }
    }
}
