//! The SVG pages of a template export as one file set: switched by the manifest, stale pages
//! of a longer earlier export removed when frogbench wrote them, other files left.

use super::*;
use crate::design::reference_design;
use crate::fileset::tests::names;
use std::path::Path;

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("frogbench-pages-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn header() -> Header {
    Header {
        design: "test design".into(),
        crossing_type: "fixed common crossing 1:15".into(),
        parameters: "B-spline h 8.5 mm".into(),
        reference: None,
        reference_parameters: None,
        date: "2024-02-29".into(),
        source: "parametric [crossing] named 'ref_1in15_bspline'".into(),
        session_file: None,
    }
}

/// The pages of the nose and wing rail at `xs` (m), written to `out`.
fn pages_at(out: &Path, xs: &[f64]) -> Vec<PathBuf> {
    let c = reference_design("ref_1in15_bspline")
        .unwrap()
        .crossing()
        .unwrap();
    let t = templates(&c, xs, true).unwrap();
    svg::write_pages(out, &t, &[], &header())
        .unwrap()
        .into_iter()
        .map(|w| w.path)
        .collect()
}

#[test]
fn a_shorter_export_switches_the_pages_as_one_set_and_removes_only_its_own_stale_pages() {
    let dir = scratch("stale");
    let out = dir.join("frog.svg");
    let many = pages_at(&out, &[0.2, 0.3, 0.45, 0.6, 0.75, 0.9]);
    assert!(many.len() >= 3, "{many:?}");
    let m = crate::fileset::Manifest::read(&dir.join("frog.svg.set")).unwrap();
    assert_eq!(m.members.len(), many.len());
    assert_eq!(m.folder, "frog.svg.set.v1");
    // Every page at the top is the version folder's copy and carries the set's marker.
    for p in &many {
        let text = std::fs::read_to_string(p).unwrap();
        assert!(text.starts_with("<svg"), "{}", p.display());
        assert!(text.contains("<!-- frogbench file set 'frog.svg' version 1 -->"));
        let copy = dir.join("frog.svg.set.v1").join(p.file_name().unwrap());
        assert_eq!(std::fs::read_to_string(copy).unwrap(), text);
    }
    // A page the user made under a page name: never removed.
    std::fs::write(dir.join("frog_page9.svg"), "<svg>the user's</svg>").unwrap();
    let one = pages_at(&out, &[0.3]);
    assert_eq!(one, vec![out.clone()]);
    assert_eq!(
        names(&dir),
        [
            "frog.svg",
            "frog.svg.set",
            "frog.svg.set.v2",
            "frog_page9.svg"
        ],
        "the earlier pages 2.. and version folder removed"
    );
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("version 2 -->"));
    assert_eq!(
        std::fs::read_to_string(dir.join("frog_page9.svg")).unwrap(),
        "<svg>the user's</svg>"
    );
}

#[test]
fn a_page_that_cannot_be_replaced_is_refused_before_any_page_is_written() {
    let dir = scratch("blocked");
    let out = dir.join("frog.svg");
    let first = pages_at(&out, &[0.3]);
    let before = std::fs::read_to_string(&first[0]).unwrap();
    // A folder where page 2 of the next, longer export goes.
    std::fs::create_dir(dir.join("frog_page2.svg")).unwrap();
    let c = reference_design("ref_1in15_bspline")
        .unwrap()
        .crossing()
        .unwrap();
    let t = templates(&c, &[0.2, 0.3, 0.45, 0.6, 0.75, 0.9], true).unwrap();
    let e = svg::write_pages(&out, &t, &[], &header())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("frog_page2.svg") && e.contains("a directory"),
        "{e}"
    );
    assert_eq!(std::fs::read_to_string(&out).unwrap(), before);
    assert_eq!(
        names(&dir),
        [
            "frog.svg",
            "frog.svg.set",
            "frog.svg.set.v1",
            "frog_page2.svg"
        ]
    );
}
