//! The event loop's session-file effects that need its state: opening and saving under the
//! session lock, the conflict check before a save, finding the recovery files to offer.

use super::{files, lock, Loop};
use crate::app::{Action, FileStamp, Level};
use frogbench_study::session::Session;
use std::path::{Path, PathBuf};

impl Loop {
    /// Takes the lock of the session file `p` (keeping it when it is the one held).
    pub(super) fn relock(&mut self, p: &Path) -> Result<(), String> {
        if self.lock.as_ref().is_some_and(|l| l.is_of(p)) {
            return Ok(());
        }
        let l = lock::SessionLock::acquire(p)?;
        self.lock = Some(l);
        Ok(())
    }

    /// Opens the session file `p`: read it, and take its lock (or say who holds it).
    pub(super) fn open(&mut self, p: &Path) -> Action {
        let mut l = files::load(p);
        if l.result.is_ok() {
            if let Err(holder) = self.relock(p) {
                self.lock = None;
                l.held_by = Some(holder);
            }
        }
        Action::Opened(l)
    }

    /// Saves to `path` when no other workbench holds it and (with `expect`) it is still the
    /// file last seen; its comments and layout come from the session's own file.
    pub(super) fn save(
        &mut self,
        path: PathBuf,
        session: Session,
        expect: Option<FileStamp>,
    ) -> Action {
        let own = self.lock.as_ref().is_some_and(|l| l.is_of(&path));
        let new_lock = if own {
            None
        } else {
            match lock::SessionLock::acquire(&path) {
                Ok(l) => Some(l),
                Err(holder) => {
                    return Action::Saved {
                        result: Err(format!(
                            "it is being edited by another workbench ({holder}); save under \
                             another name (S)"
                        )),
                        path,
                        stamp: None,
                    }
                }
            }
        };
        if let Some(then) = &expect {
            if let Some(why) = files::changed_since(then, files::stamp(&path).as_ref()) {
                return Action::SaveConflict { path, why };
            }
        }
        let original = match &self.app.path {
            Some(p) => {
                frogbench_study::fsutil::read::read_text(p, frogbench_study::fsutil::read::SESSION)
                    .ok()
            }
            None => Some(frogbench_study::session::DEFAULT_TOML.to_string()),
        };
        let saved = files::save(path, session, original.as_deref());
        if matches!(saved, Action::Saved { result: Ok(_), .. }) && new_lock.is_some() {
            self.lock = new_lock;
        }
        saved
    }

    /// The recovery files of the session open now that no running workbench owns (none
    /// while the session is read-only: it is not ours).
    pub(super) fn find_recovery(&mut self) -> Option<Action> {
        if self.app.read_only.is_some() {
            return None;
        }
        let (found, skipped) = self.recovery.find(self.app.path.as_deref());
        if let Some(why) = skipped.first() {
            self.app.say(Level::Error, why.clone());
        }
        (!found.is_empty()).then_some(Action::RecoveryFound(found))
    }
}
