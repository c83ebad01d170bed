//! The file side of the effects: sessions (open, save, list), the recovery file, reading a
//! changed session file. Everything is reported back as an [`Action`].

use crate::app::export::ExportRequest;
use crate::app::{Action, Loaded, RECOVERY_HEADER};
use frogbench_engine::export::{
    export_session, ExportFormat, ExportOptions, ReferenceChoice, SessionExport,
};
use frogbench_engine::fsutil::atomic_write;
use frogbench_engine::session::Session;
use std::path::{Path, PathBuf};

/// Name of the recovery file in the sessions folder.
pub const RECOVERY_FILE: &str = ".recovery.toml";

/// The sessions folder: `$FROGBENCH_SESSIONS_DIR`, else `sessions/` in the current folder.
pub fn sessions_dir() -> PathBuf {
    std::env::var_os("FROGBENCH_SESSIONS_DIR")
        .map_or_else(|| PathBuf::from("sessions"), PathBuf::from)
}

/// The recovery file of a sessions folder.
pub fn recovery_path(dir: &Path) -> PathBuf {
    dir.join(RECOVERY_FILE)
}

/// Reads a session file.
pub fn load(path: &Path) -> Loaded {
    Loaded {
        path: path.to_path_buf(),
        result: Session::load(path)
            .map(|l| (l.session, l.warnings))
            .map_err(|e| e.to_string()),
    }
}

/// Writes the export `req` (creating the output folder); every file is written atomically.
pub fn export(req: ExportRequest) -> Result<Box<SessionExport>, String> {
    if let Some(d) = req.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    let mut opts = ExportOptions::new(req.format, req.out);
    opts.wing = true;
    opts.design_name = Some(req.design_name);
    if req.format != ExportFormat::Slcs {
        opts.sections = req.sections_mm.iter().map(|x| x * 1e-3).collect();
    }
    export_session(&req.session, &req.base, &ReferenceChoice::Session, &opts)
        .map(Box::new)
        .map_err(|e| e.to_string())
}

/// Saves `session` atomically to `path` (creating the folder).
pub fn save(path: PathBuf, mut session: Session) -> Action {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        let _ = std::fs::create_dir_all(d);
    }
    let result = session
        .save(&path)
        .map(|_| Box::new(session))
        .map_err(|e| e.to_string());
    Action::Saved { path, result }
}

/// Writes the recovery file atomically.
pub fn write_recovery(dir: &Path, text: &str) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    atomic_write(&recovery_path(dir), text.as_bytes())
}

/// Removes the recovery file (a missing file is fine).
pub fn delete_recovery(dir: &Path) {
    let _ = std::fs::remove_file(recovery_path(dir));
}

/// The recovery file's session and the session file it belonged to; `Err` when the file
/// exists but cannot be used, `Ok(None)` when there is none.
pub fn read_recovery(dir: &Path) -> Result<Option<Action>, String> {
    let p = recovery_path(dir);
    let Ok(text) = std::fs::read_to_string(&p) else {
        return Ok(None);
    };
    let (first, rest) = text.split_once('\n').unwrap_or((&text, ""));
    let Some(of) = first.strip_prefix(RECOVERY_HEADER) else {
        return Err(format!("{}: not a frogbench recovery file", p.display()));
    };
    let session = Session::parse(rest, &p.display().to_string()).map_err(|e| e.to_string())?;
    let path = (!of.trim().is_empty()).then(|| PathBuf::from(of.trim()));
    Ok(Some(Action::RecoveryFound {
        session: Box::new(session),
        path,
    }))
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
            session: Session::default_session(),
            base: PathBuf::from("."),
            format,
            out,
            sections_mm: vec![150.0, 300.0, 600.0, 900.0],
            design_name: "my design".into(),
        }
    }

    #[test]
    fn export_writes_the_templates_into_a_new_folder_and_reports_them() {
        let dir = std::env::temp_dir().join(format!("fb-tui-export-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = dir.join("new/templates.dxf");
        let e = export(request(ExportFormat::Dxf, out.clone())).expect("exported");
        assert_eq!(e.report.files.len(), 1);
        assert_eq!(e.report.files[0].path, out);
        // Nose and wing rail at each of the four sections.
        assert_eq!(e.report.templates.len(), 8);
        let dxf = std::fs::read_to_string(&out).unwrap();
        assert!(dxf.contains("SECTION") && dxf.contains("EOF"));
        // A folder that cannot be made is an error naming it.
        let blocker = dir.join("file");
        std::fs::write(&blocker, "x").unwrap();
        let why = export(request(ExportFormat::Svg, blocker.join("t.svg"))).unwrap_err();
        assert!(why.contains("cannot create"), "{why}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
