//! The file side of the effects: sessions (open, save, list, stamps), reading a changed
//! session file. Everything is reported back as an [`Action`].

use crate::app::export::{grind_paths, ExportDone, ExportRequest};
use crate::app::{Action, FileStamp, Loaded};
use frogbench_models::units::from_mm;
use frogbench_study::export::{export_session, ExportFormat, ExportOptions, ReferenceChoice};
use frogbench_study::fsutil::{atomic_write, checksum};
use frogbench_study::run::grind::{plan_csv, plan_svg_text};
use frogbench_study::session::Session;
use frogbench_study::session_layout::save_keeping_layout;
use std::path::{Path, PathBuf};

/// The sessions folder: `$FROGBENCH_SESSIONS_DIR`, else `sessions/` in the current folder.
pub fn sessions_dir() -> PathBuf {
    std::env::var_os("FROGBENCH_SESSIONS_DIR")
        .map_or_else(|| PathBuf::from("sessions"), PathBuf::from)
}

/// The stamp of the file `path` now (`None`: it cannot be read).
pub fn stamp(path: &Path) -> Option<FileStamp> {
    let bytes =
        frogbench_study::fsutil::read::read_bytes(path, frogbench_study::fsutil::read::SESSION)
            .ok()?;
    let modified_ms = std::fs::metadata(path)
        .and_then(|m| m.modified())
        .ok()
        .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
        .map(|d| d.as_millis());
    Some(FileStamp {
        modified_ms,
        checksum: checksum(&bytes),
    })
}

/// Why the file at `path` (now `now`) is not the one last seen (`then`), or `None` when its
/// content is the same.
pub fn changed_since(then: &FileStamp, now: Option<&FileStamp>) -> Option<String> {
    let now_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis());
    match now {
        None => Some("removed or unreadable since it was loaded".into()),
        Some(n) if n.checksum == then.checksum => None,
        Some(n) => Some(match n.modified_ms {
            Some(ms) if Some(ms) != then.modified_ms => format!(
                "changed on disk {} s ago, after it was loaded",
                now_ms.saturating_sub(ms) / 1000
            ),
            _ => "its content differs from what was loaded".into(),
        }),
    }
}

/// Reads a session file.
pub fn load(path: &Path) -> Loaded {
    Loaded {
        path: path.to_path_buf(),
        result: Session::load(path)
            .map(|l| (l.session, l.warnings))
            .map_err(|e| e.to_string()),
        stamp: stamp(path),
        held_by: None,
    }
}

/// Writes the export `req` (creating the output folder): the templates, then the grinding
/// plan's CSV and SVG beside them (computed before anything is written); every file is written
/// atomically.
pub fn export(req: ExportRequest) -> Result<Box<ExportDone>, String> {
    if let Some(d) = req.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    let plan: Vec<(PathBuf, String)> = req.grind.as_ref().map_or_else(Vec::new, |g| {
        let (csv, svg) = grind_paths(&req.out);
        vec![
            (csv, plan_csv(&g.plan)),
            (svg, plan_svg_text(&g.plan, &g.design)),
        ]
    });
    let mut opts = ExportOptions::new(req.format, req.out);
    opts.wing = true;
    opts.design_name = Some(req.design_name);
    opts.session_file = req.session_file.map(|p| p.display().to_string());
    if req.format != ExportFormat::Slcs {
        opts.sections = req.sections_mm.iter().map(|&x| from_mm(x)).collect();
    }
    let templates = export_session(&req.session, &req.base, &ReferenceChoice::Session, &opts)
        .map_err(|e| e.to_string())?;
    let mut plan_files = Vec::new();
    for (path, text) in plan {
        atomic_write(&path, text.as_bytes()).map_err(|e| format!("{}: {e}", path.display()))?;
        plan_files.push(path);
    }
    Ok(Box::new(ExportDone {
        templates,
        plan_files,
    }))
}

/// Saves `session` atomically to `path` (creating the folder), laid out as `original` (the
/// text of the file it came from: comments and layout kept), refused when the loader would
/// refuse it.
pub fn save(path: PathBuf, mut session: Session, original: Option<&str>) -> Action {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        let _ = std::fs::create_dir_all(d);
    }
    let result = save_keeping_layout(&mut session, &path, original)
        .map(|_| Box::new(session))
        .map_err(|e| e.to_string());
    let stamp = stamp(&path);
    Action::Saved {
        path,
        result,
        stamp,
    }
}

/// Whether `path` names an existing file (or link) that is not `own` (the session's own
/// file, compared by their canonical paths): a save-as there asks first.
pub fn exists_besides(path: &Path, own: Option<&Path>) -> bool {
    if std::fs::symlink_metadata(path).is_err() {
        return false;
    }
    let canonical = |p: &Path| std::fs::canonicalize(p).ok();
    match (canonical(path), own.and_then(canonical)) {
        (Some(a), Some(b)) => a != b,
        _ => true,
    }
}

/// The session files (`*.toml`, not hidden) of `dir`, sorted.
pub fn list_sessions(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.extension().is_some_and(|e| e == "toml")
                && !p
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .collect();
    v.sort();
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(format: ExportFormat, out: PathBuf) -> ExportRequest {
        ExportRequest {
            session: Session::default_session().into(),
            base: PathBuf::from("."),
            format,
            out,
            sections_mm: vec![150.0, 300.0, 600.0, 900.0],
            design_name: "my design".into(),
            session_file: Some(PathBuf::from("sessions/mine.toml")),
            grind: None,
        }
    }

    #[test]
    fn a_save_as_asks_only_for_another_existing_file() {
        let dir = std::env::temp_dir().join(format!("fb-tui-exists-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let (own, other) = (dir.join("own.toml"), dir.join("other.toml"));
        std::fs::write(&own, "x").unwrap();
        assert!(!exists_besides(&other, Some(&own)), "a new file");
        std::fs::write(&other, "y").unwrap();
        assert!(exists_besides(&other, Some(&own)));
        assert!(
            exists_besides(&other, None),
            "the embedded default has no file"
        );
        // The own file under another spelling of its path is still the own file.
        assert!(!exists_besides(&dir.join(".").join("own.toml"), Some(&own)));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn export_writes_the_templates_into_a_new_folder_and_reports_them() {
        let dir = std::env::temp_dir().join(format!("fb-tui-export-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = dir.join("new/templates.dxf");
        let done = export(request(ExportFormat::Dxf, out.clone())).expect("exported");
        assert!(done.plan_files.is_empty());
        let e = &done.templates;
        assert_eq!(e.report.files.len(), 1);
        assert_eq!(e.report.files[0].path, out);
        // Nose and wing rail at each of the four sections.
        assert_eq!(e.report.templates.len(), 8);
        let dxf = std::fs::read_to_string(&out).unwrap();
        assert!(dxf.contains("SECTION") && dxf.contains("EOF"));
        // The title block names the session file the workbench exported from.
        assert!(dxf.contains("session file: sessions/mine.toml"), "{dxf}");
        // A folder that cannot be made is an error naming it.
        let blocker = dir.join("file");
        std::fs::write(&blocker, "x").unwrap();
        let why = export(request(ExportFormat::Svg, blocker.join("t.svg"))).unwrap_err();
        assert!(why.contains("cannot create"), "{why}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
