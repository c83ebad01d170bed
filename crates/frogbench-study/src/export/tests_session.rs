//! Tests of a session's export: the design named by its own name with its parameters, the
//! reference by its name, the reference geometry on its own DXF layers, the default sections.

use super::dxf::read_dxf;
use super::*;
use std::path::Path;

#[test]
fn a_session_export_names_the_design_and_the_reference_apart_with_their_parameters() {
    let mut s = crate::session::Session::default_session();
    // Edited from the reference: the crossing keeps the reference's name.
    if let crate::design::NoseSection::BSpline { h_mm, t_mm, .. } = &mut s.crossing.nose {
        (*h_mm, *t_mm) = (8.5, 1.5);
    }
    let dir = std::env::temp_dir().join(format!("frogbench-export-named-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut opts = ExportOptions::new(ExportFormat::Dxf, dir.join("t.dxf"));
    opts.design_name = Some("my_frog".into());
    let e = export_session(&s, Path::new("."), &ReferenceChoice::Session, &opts).unwrap();
    assert_eq!(e.design, "my_frog");
    assert_eq!(e.reference.as_deref(), Some("ref_1in15_bspline"));
    let text = std::fs::read_to_string(dir.join("t.dxf")).unwrap();
    let d = read_dxf(&text).unwrap();
    let info: Vec<&str> = d.texts.iter().map(|(_, t)| t.as_str()).collect();
    let all = info.join("\n");
    assert!(all.contains("grinding templates: my_frog"), "{all}");
    assert!(
        all.contains("design parameters: B-spline h 8.5 mm, t 1.5 mm"),
        "{all}"
    );
    assert!(
        all.contains("reference parameters: B-spline h 9 mm, t 2 mm"),
        "{all}"
    );
    // The reference geometry on its own layers, one per design template.
    let own = d
        .polylines
        .iter()
        .filter(|p| !p.0.starts_with("REF_"))
        .count();
    let refs: Vec<&str> = d
        .polylines
        .iter()
        .filter(|p| p.0.starts_with("REF_"))
        .map(|p| p.0.as_str())
        .collect();
    assert_eq!(refs.len(), own);
    assert!(refs.contains(&"REF_NOSE_X300"), "{refs:?}");
    assert!(d.layers.iter().any(|l| l == "REF_NOSE_X300"));
    // Without a name: the session's, never the crossing's (the reference's) name.
    opts.design_name = None;
    opts.format = ExportFormat::Csv;
    opts.out = dir.join("c.csv");
    let e = export_session(&s, Path::new("."), &ReferenceChoice::Session, &opts).unwrap();
    assert_eq!(e.design, "default");
    let csv = std::fs::read_to_string(&e.report.files[0].path).unwrap();
    assert!(csv.contains("# design: default\n"), "{csv}");
    assert!(csv.contains("# design_parameters: B-spline h 8.5 mm, t 1.5 mm, lambda 0.3333"));
    assert!(csv.contains("# reference_design: ref_1in15_bspline\n"));
    assert!(csv.contains("# reference_parameters: B-spline h 9 mm"));
    // The default sections: 300, 600, 900 mm and the control sections after TP.
    let mm: Vec<f64> = e.report.sections.iter().map(|x| round_mm(*x)).collect();
    assert_eq!(mm, [150.0, 300.0, 600.0, 900.0, 1050.0]);
    let _ = std::fs::remove_dir_all(&dir);
}
