//! The reference plots of the crossing geometry in `docs/plots/` (docs/geometry.md section 12),
//! written from the models' SVG plots of the 54E1 1:15 reference designs.

use crate::geometry::plot::{half_sections_svg, height_svg, sections_svg};
use crate::geometry::test_designs::{reference_design, with_bspline};
use crate::geometry::Crossing;

/// The B-spline and the semi-ellipse 54E1 1:15 reference crossings.
fn refs() -> (Crossing, Crossing) {
    let b = Crossing::new(&reference_design("ref_1in15_bspline").unwrap()).unwrap();
    let e = Crossing::new(&reference_design("ref_1in15_semi_ellipse").unwrap()).unwrap();
    (b, e)
}

/// Writes the reference plots into `docs/plots/` (run with `--ignored`).
#[test]
#[ignore]
fn write_reference_plots() {
    let (b, e) = refs();
    let dir = std::path::Path::new(crate::REPO_ROOT).join("docs/plots");
    std::fs::create_dir_all(&dir).unwrap();
    let series = [
        ("B-spline reference [9, 2, 1/3] (Paper E)", &b),
        ("semi-ellipse reference [4, 4, 9, 9] (Paper C)", &e),
    ];
    let s = sections_svg(
        "54E1 1:15 reference crossings: nose and wing rail at 150, 300, 600, 900 mm",
        &series,
        &[0.15, 0.3, 0.6, 0.9],
    );
    std::fs::write(dir.join("ref_1in15_sections.svg"), s).unwrap();
    let d = with_bspline(
        reference_design("ref_1in15_bspline").unwrap(),
        7.030,
        3.186,
        0.155,
    );
    let opt = Crossing::new(&d).unwrap();
    let s = half_sections_svg(
        "Nose half-sections at 300, 600, 900 mm from TP (cf. thesis Figure 5.12)",
        &[
            series[0],
            series[1],
            ("B-spline optimum [7.030, 3.186, 0.155] (Paper E)", &opt),
        ],
        &[0.3, 0.6, 0.9],
    );
    std::fs::write(dir.join("ref_1in15_half_sections.svg"), s).unwrap();
    let s = height_svg(
        "54E1 1:15 references: nose and wing top above the gauge line, VDBWN",
        &series,
        (-0.7, 1.2),
    );
    std::fs::write(dir.join("ref_1in15_height.svg"), s).unwrap();
}
