//! Writing profiles: plain tables, and the atomic file write every writer of the crate uses.

use super::{IoError, IoReason};
use crate::profile::{Profile, ProfileKind};
use crate::units::to_mm;
use std::fmt::Write as _;
use std::path::Path;

/// Writes `bytes` to `path` atomically ([`crate::fsutil::atomic_write`]), with the error
/// naming the file.
pub fn atomic_write(path: impl AsRef<Path>, bytes: &[u8]) -> Result<(), IoError> {
    let path = path.as_ref();
    crate::fsutil::atomic_write(path, bytes).map_err(|e| IoError::new(path, None, IoReason::Io(e)))
}

/// The text [`write_plain`] writes: header comments (name, kind, conventions, break indices),
/// the column header `# y_mm z_mm`, and one row per point in mm with 6 decimals (1 nm).
pub fn plain_text(profile: &Profile) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "# frogbench profile '{}'", profile.name());
    match profile.kind() {
        ProfileKind::Rail => {
            let _ = writeln!(t, "# kind: rail");
            let _ = writeln!(t, "# rail: z up, lateral y positive to the field side (mm)");
        }
        ProfileKind::Wheel => {
            let _ = writeln!(t, "# kind: wheel");
            let _ = writeln!(
                t,
                "# wheel: tape-circle convention, y = S (flange at y < 0), z = -F(S) (mm)"
            );
        }
    }
    if !profile.breaks().is_empty() {
        let b: Vec<String> = profile.breaks().iter().map(usize::to_string).collect();
        let _ = writeln!(t, "# breaks: {}", b.join(" "));
    }
    let _ = writeln!(t, "# y_mm z_mm");
    for p in profile.points() {
        let _ = writeln!(t, "{:.6} {:.6}", to_mm(p[0]), to_mm(p[1]));
    }
    t
}

/// Writes `profile` as a plain table (columns `y_mm z_mm`, see [`plain_text`]) to `path`,
/// atomically ([`atomic_write`]).
pub fn write_plain(profile: &Profile, path: impl AsRef<Path>) -> Result<(), IoError> {
    atomic_write(path, plain_text(profile).as_bytes())
}

#[cfg(test)]
mod tests {
    use super::super::tests::{assert_err, temp_dir};
    use super::super::{read_profile, ReadOptions};
    use super::*;
    use crate::profile::{rail, s1002};

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn atomic_write_creates_and_replaces_without_leftovers() {
        let dir = temp_dir("atomic");
        let path = dir.join("a.txt");
        atomic_write(&path, b"first").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"first");
        atomic_write(&path, b"second, longer").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"second, longer");
        atomic_write(&path, b"").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"");
        assert_eq!(entries(&dir), ["a.txt"]);
        // Into a missing folder: an error naming the file, nothing written.
        let e = atomic_write(dir.join("no/such/b.txt"), b"x").unwrap_err();
        assert_err(&e, "b.txt", None, "I/O error");
        // Over a folder: the rename fails and the temporary file is removed.
        std::fs::create_dir(dir.join("sub")).unwrap();
        std::fs::write(dir.join("sub/keep"), b"k").unwrap();
        assert!(atomic_write(dir.join("sub"), b"x").is_err());
        assert_eq!(entries(&dir), ["a.txt", "sub"]);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn plain_tables_read_back() {
        let dir = temp_dir("plain-rt");
        let head = rail::head("54E1")
            .unwrap()
            .track_profile(rail::inclination_one_in(40.0), rail::DEFAULT_STEP)
            .unwrap();
        let wheel = s1002::profile(0.2e-3).unwrap();
        for (p, file) in [(&head, "head.csv"), (&wheel, "s1002.txt")] {
            let path = dir.join(file);
            write_plain(p, &path).unwrap();
            let text = std::fs::read_to_string(&path).unwrap();
            assert!(text.contains("# y_mm z_mm\n"));
            let back = read_profile(&path, &ReadOptions::default()).unwrap();
            assert_eq!(back.kind(), p.kind());
            assert_eq!(back.breaks(), p.breaks(), "{file}");
            assert_eq!(back.points().len(), p.points().len());
            for (a, b) in back.points().iter().zip(p.points()) {
                assert!(
                    (a[0] - b[0]).abs() < 2e-9 && (a[1] - b[1]).abs() < 2e-9,
                    "{file}"
                );
            }
        }
        assert_eq!(entries(&dir), ["head.csv", "s1002.txt"]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
