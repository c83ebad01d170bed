//! The FE track case of a session, read once: `track.fe_case` (relative to the session's
//! folder) or the built-in Paper B reference case, with the data files the case's tables name.
//! A [`FeCaseReader`] keeps the case it read and reads it again only when the case file or one
//! of its data files changed (their bytes, [`InputKey`]); a run applies `track.fe_sleepers` to
//! a copy of it, so an edit of a pad parses nothing.

use super::key::{Fnv, InputKey};
use crate::fsutil::resolve;
use crate::session::Session;
use crate::track::fe::{
    apply_sleeper_edits, load_case_with_files, reference_case, FeCase, FeError,
};
use std::hash::Hash;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Reads sessions' FE cases, keeping the last one read.
#[derive(Debug, Default)]
pub struct FeCaseReader {
    last: Option<CaseRead>,
    /// Cases read from their files (not found as the last one).
    pub reads: usize,
}

/// A case as read, with what it was read from.
#[derive(Debug)]
struct CaseRead {
    /// The case file (empty: the built-in case).
    file: PathBuf,
    /// The data files its tables were read from.
    tables: Vec<PathBuf>,
    /// The key of the case file's and the tables' bytes.
    key: InputKey,
    /// The case without the session's edits.
    case: Arc<FeCase>,
}

impl FeCaseReader {
    /// The session's case as its file gives it, without `track.fe_sleepers`; errors name the
    /// file (and say it is `track.fe_case`'s) and the field.
    pub fn unedited(&mut self, s: &Session, base: &Path) -> Result<Arc<FeCase>, FeError> {
        let file = if s.track.fe_case.is_empty() {
            PathBuf::new()
        } else {
            resolve(base, &s.track.fe_case)
        };
        if let Some(r) = self
            .last
            .as_ref()
            .filter(|r| r.file == file && files_key(&r.file, &r.tables) == r.key)
        {
            return Ok(r.case.clone());
        }
        let (case, tables) = if file.as_os_str().is_empty() {
            (reference_case()?, Vec::new())
        } else {
            load_case_with_files(&file).map_err(|e| match e {
                FeError::Io { path, message } => FeError::Io {
                    path,
                    message: format!("{message} (the file of track.fe_case)"),
                },
                e => e,
            })?
        };
        self.reads += 1;
        let key = files_key(&file, &tables);
        let case = Arc::new(case);
        self.last = Some(CaseRead {
            file,
            tables,
            key,
            case: case.clone(),
        });
        Ok(case)
    }

    /// The session's case with `track.fe_sleepers` applied (its own trajectory kept: no
    /// `track.fe_wheel_input`).
    pub fn edited(&mut self, s: &Session, base: &Path) -> Result<FeCase, FeError> {
        let mut case = (*self.unedited(s, base)?).clone();
        apply_sleeper_edits(&mut case.model, &s.track.fe_sleepers)?;
        Ok(case)
    }
}

/// The key of the bytes of a case file and its tables (the built-in case: of nothing).
fn files_key(file: &Path, tables: &[PathBuf]) -> InputKey {
    let mut h = Fnv::new();
    let files = std::iter::once(file)
        .filter(|f| !f.as_os_str().is_empty())
        .chain(tables.iter().map(PathBuf::as_path));
    for f in files {
        f.hash(&mut h);
        // Through the input primitive: a device or FIFO is refused, never waited on.
        match crate::fsutil::read::read_bytes(f, crate::fsutil::read::DATA_FILE) {
            Ok(bytes) => bytes.hash(&mut h),
            Err(e) => e.kind().to_string().hash(&mut h),
        }
    }
    h.key()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::SleeperEdit;

    /// A case file beside its trajectory and VDBWN tables, copied from the repository's
    /// Paper B case into a fresh folder.
    fn case_folder(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("fb-fe-case-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let tracks = Path::new(crate::REPO_ROOT).join("profiles/tracks");
        for f in [
            "fe_1in9_paper_b.toml",
            "vdbwn_1in9_engineering.csv",
            "wheel_1in9_bspline_kinematic.csv",
        ] {
            std::fs::copy(tracks.join(f), dir.join(f)).unwrap();
        }
        dir
    }

    #[test]
    fn a_case_is_read_once_across_sleeper_edits_and_again_when_a_table_changes() {
        let dir = case_folder("reread");
        let mut s = Session::default_session();
        s.track.fe_case = "fe_1in9_paper_b.toml".into();
        let mut reader = FeCaseReader::default();
        let first = reader.edited(&s, &dir).unwrap();
        s.track.fe_sleepers.push(SleeperEdit {
            sleeper: 2,
            pad_stiffness_mn_per_m: Some(123.0),
            usp_modulus_mn_per_m3: None,
        });
        let edited = reader.edited(&s, &dir).unwrap();
        assert_eq!(reader.reads, 1, "a sleeper edit reads no file");
        assert_ne!(first.model, edited.model, "the edit is applied to the copy");
        assert_eq!(
            *reader.unedited(&s, &dir).unwrap(),
            first,
            "the case kept is the unedited one"
        );

        // A changed trajectory table (not the case file itself) is read again.
        let table = dir.join("wheel_1in9_bspline_kinematic.csv");
        let mut text = std::fs::read_to_string(&table).unwrap();
        text.push('\n');
        std::fs::write(&table, text).unwrap();
        reader.edited(&s, &dir).unwrap();
        assert_eq!(reader.reads, 2);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_reader_gives_what_a_fresh_read_gives() {
        let dir = case_folder("fresh");
        let mut s = Session::default_session();
        s.track.fe_case = "fe_1in9_paper_b.toml".into();
        let mut reader = FeCaseReader::default();
        reader.edited(&s, &dir).unwrap();
        s.track.fe_sleepers.push(SleeperEdit {
            sleeper: 1,
            pad_stiffness_mn_per_m: None,
            usp_modulus_mn_per_m3: Some(50.0),
        });
        let fresh = FeCaseReader::default().edited(&s, &dir).unwrap();
        assert_eq!(reader.edited(&s, &dir).unwrap(), fresh);
        // The built-in case is the one compiled in.
        s.track.fe_case.clear();
        assert_eq!(
            *reader.unedited(&s, &dir).unwrap(),
            reference_case().unwrap()
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
