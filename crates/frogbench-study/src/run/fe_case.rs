//! The FE track case of a session, read once: `track.fe_case` (relative to the session's
//! folder) or the built-in Paper B reference case, with the data files the case's tables name.
//! A [`FeCaseReader`] keeps the case it read and reads it again only when the case file or one
//! of its data files changed (the key of their bytes); a run applies `track.fe_sleepers` to
//! a copy of it, so an edit of a pad parses nothing.
//!
//! Whether a file changed is asked of its metadata first, its bytes only when a stamp changed
//! (module `files`).

use super::fe_sleepers::apply_sleeper_edits;
use super::files::{files_key, stamps, Keyed};
use crate::data::fe_case::{load_case_with_files, reference_case, FeCase, FeCaseError};
use crate::fsutil::read::DATA_FILE;
use crate::fsutil::resolve;
use crate::session::Session;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Reads sessions' FE cases, keeping the last one read.
#[derive(Debug, Default)]
pub struct FeCaseReader {
    last: Option<CaseRead>,
    /// Cases read from their files (not found as the last one).
    pub reads: usize,
    /// Times the bytes of a case's files were read to key them (on a read, and on a check
    /// whose stamps changed or had not settled).
    pub key_reads: usize,
}

/// A case as read, with what it was read from.
#[derive(Debug)]
struct CaseRead {
    /// The case file (empty: the built-in case).
    file: PathBuf,
    /// The case file and the data files its tables were read from ([`files`]), keyed.
    keyed: Keyed,
    /// The case without the session's edits.
    case: Arc<FeCase>,
}

impl FeCaseReader {
    /// The session's case as its file gives it, without `track.fe_sleepers`; errors name the
    /// file (and say it is `track.fe_case`'s) and the field.
    pub fn unedited(&mut self, s: &Session, base: &Path) -> Result<Arc<FeCase>, FeCaseError> {
        let file = if s.track.fe_case.is_empty() {
            PathBuf::new()
        } else {
            resolve(base, &s.track.fe_case)
        };
        if let Some(case) = self.kept(&file) {
            return Ok(case);
        }
        let (case, tables) = if file.as_os_str().is_empty() {
            (reference_case()?, Vec::new())
        } else {
            load_case_with_files(&file).map_err(|e| match e {
                FeCaseError::Io { path, message } => FeCaseError::Io {
                    path,
                    message: format!("{message} (the file of track.fe_case)"),
                },
                e => e,
            })?
        };
        self.reads += 1;
        let files: Vec<PathBuf> = files(&file, &tables).map(Path::to_path_buf).collect();
        // The stamps before the bytes: a write between them changes the stamp.
        let stamped = stamps(files.iter().map(PathBuf::as_path));
        if !files.is_empty() {
            self.key_reads += 1;
        }
        let key = files_key(files.iter().map(PathBuf::as_path), DATA_FILE);
        let case = Arc::new(case);
        self.last = Some(CaseRead {
            file,
            keyed: Keyed::new(files, key, stamped),
            case: case.clone(),
        });
        Ok(case)
    }

    /// The case kept when it was read from `file` and its files' content is unchanged: by
    /// their stamps, or by their bytes' key when a stamp changed or had not settled.
    fn kept(&mut self, file: &Path) -> Option<Arc<FeCase>> {
        let r = self.last.as_mut().filter(|r| r.file == file)?;
        r.keyed
            .unchanged(DATA_FILE, &mut self.key_reads)
            .then(|| r.case.clone())
    }

    /// The session's case with `track.fe_sleepers` applied (its own trajectory kept: no
    /// `track.fe_wheel_input`).
    pub fn edited(&mut self, s: &Session, base: &Path) -> Result<FeCase, FeCaseError> {
        let mut case = (*self.unedited(s, base)?).clone();
        apply_sleeper_edits(&mut case.model, &s.track.fe_sleepers)?;
        Ok(case)
    }
}

/// The files of a case: its case file (none for the built-in case) and its tables.
fn files<'a>(file: &'a Path, tables: &'a [PathBuf]) -> impl Iterator<Item = &'a Path> {
    std::iter::once(file)
        .filter(|f| !f.as_os_str().is_empty())
        .chain(tables.iter().map(PathBuf::as_path))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::SleeperEdit;
    use std::time::{Duration, SystemTime};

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

    /// Sets the modification time of every file in `dir` to `t` (their bytes unchanged).
    fn set_times(dir: &Path, t: SystemTime) {
        for e in std::fs::read_dir(dir).unwrap() {
            let f = std::fs::File::options()
                .write(true)
                .open(e.unwrap().path())
                .unwrap();
            f.set_modified(t).unwrap();
        }
    }

    #[test]
    fn an_unchanged_stamp_reads_no_bytes_and_a_touched_file_keeps_its_case() {
        let dir = case_folder("stamp");
        let mut s = Session::default_session();
        s.track.fe_case = "fe_1in9_paper_b.toml".into();
        let mut reader = FeCaseReader::default();
        let first = reader.edited(&s, &dir).unwrap();
        assert_eq!((reader.reads, reader.key_reads), (1, 1));
        // Touched (settled an hour ago), their content unchanged: the stamps changed, the
        // bytes are keyed once and the case is kept.
        set_times(&dir, SystemTime::now() - Duration::from_secs(3600));
        reader.edited(&s, &dir).unwrap();
        assert_eq!((reader.reads, reader.key_reads), (1, 2));
        // Then nothing changes: no byte is read, and the case is the one read.
        for _ in 0..3 {
            assert_eq!(reader.edited(&s, &dir).unwrap(), first);
        }
        assert_eq!(
            (reader.reads, reader.key_reads),
            (1, 2),
            "an unchanged, settled stamp reads no bytes"
        );
        // The case file written again (its size changed) is read again.
        let case = dir.join("fe_1in9_paper_b.toml");
        let mut text = std::fs::read_to_string(&case).unwrap();
        text.push('\n');
        std::fs::write(&case, text).unwrap();
        reader.edited(&s, &dir).unwrap();
        assert_eq!((reader.reads, reader.key_reads), (2, 4));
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
