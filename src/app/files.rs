//! Session files arriving in the workbench: a session opened from the sessions folder, and the
//! session file changed on disk (an external edit).

use super::update::{changed, start, Effect, Loaded};
use super::{App, Level};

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
            let text = match warnings.first() {
                Some(w) => (
                    Level::Error,
                    format!("opened {} (warning: {w})", l.path.display()),
                ),
                None => (Level::Info, format!("opened {}", l.path.display())),
            };
            app.say(text.0, text.1);
            start(app, true)
        }
    }
}

pub(super) fn external_edit(app: &mut App, l: Loaded) -> Vec<Effect> {
    match l.result {
        Err(why) => {
            app.say(
                Level::Error,
                format!("external edit rejected, keeping the last good version: {why}"),
            );
            vec![]
        }
        Ok((session, _)) if session == app.session => vec![],
        Ok((session, _)) => {
            app.pristine = Some(session.clone());
            let before = std::mem::replace(&mut app.session, session);
            app.undo.push(before);
            app.redo.clear();
            app.say(
                Level::Info,
                format!(
                    "reloaded {} after an external edit (u undoes)",
                    l.path.display()
                ),
            );
            let mut fx = changed(app);
            fx.push(Effect::Watch(app.watched_files()));
            fx
        }
    }
}
