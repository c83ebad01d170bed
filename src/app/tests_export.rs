//! The workbench's `x` with a `.slcs` name: the crossing goes out as one file set (both rails
//! in one version folder, the manifest, the index files at the top), and the next export
//! switches it and removes the earlier version folder.

use super::tests::{app, key};
use super::*;
use frogbench_study::export::ExportFormat;
use frogbench_study::fileset::Manifest;
use frogbench_study::profile_io::{read_slcs, ReadOptions};
use std::path::{Path, PathBuf};

/// Presses `x`, answers the prompt with `out` and writes the export as the terminal does.
fn export_with_x(a: &mut App, out: &Path) -> Box<export::ExportDone> {
    key(a, Key::ch('x'));
    assert!(
        matches!(&a.prompt, Some(Prompt::Export { .. })),
        "x opens the export prompt"
    );
    a.prompt = Some(Prompt::Export {
        text: out.to_string_lossy().into_owned(),
    });
    let Some(Effect::Export(req)) = key(a, Key::plain(KeyCode::Enter)).pop() else {
        panic!("an export effect expected");
    };
    assert_eq!(req.format, ExportFormat::Slcs);
    crate::tui::files::export(*req).expect("exported")
}

/// The version folders `frog.set.vN` in `dir`.
fn versions(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("frog.set.v"))
        .collect();
    v.sort();
    v
}

#[test]
fn x_with_a_slcs_name_writes_both_rails_as_one_file_set_and_switches_it() {
    let dir = std::env::temp_dir().join(format!("fb-app-export-slcs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("frog.slcs");
    let mut a = app();
    for round in 1..=2u64 {
        let done = export_with_x(&mut a, &out);
        let m = Manifest::read(&dir.join("frog.set")).unwrap();
        assert_eq!(m.version, round);
        assert_eq!(m.members, ["frog_nose.slcs", "frog_wing.slcs"]);
        assert_eq!(
            versions(&dir),
            [format!("frog.set.v{round}")],
            "old set cleaned"
        );
        let folder = dir.join(&m.folder);
        assert!(folder.join(".frogbench-set").is_file());
        // Every slice written lies in the version folder, under its rail's folder.
        let files: Vec<PathBuf> = done
            .templates
            .report
            .files
            .iter()
            .map(|w| w.path.clone())
            .collect();
        for rail in ["frog_nose", "frog_wing"] {
            let slices = files
                .iter()
                .filter(|p| p.starts_with(folder.join(rail)))
                .count();
            assert!(slices > 10, "round {round}: {slices} slices of {rail}");
            let index = dir.join(format!("{rail}.slcs"));
            assert!(files.contains(&index), "{files:?}");
            let text = std::fs::read_to_string(&index).unwrap();
            assert!(
                text.contains(&format!("% frogbench file set 'frog' version {round}")),
                "{text}"
            );
            assert!(text.contains(&format!("'frog.set.v{round}/{rail}/slice_001.txt'")));
            let set = read_slcs(&index, &ReadOptions::default()).unwrap();
            assert_eq!(set.slices.len(), slices, "{rail} reads back whole");
        }
    }
}
