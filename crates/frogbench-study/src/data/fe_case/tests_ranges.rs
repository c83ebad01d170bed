//! The FE case's trajectory values are checked against the range table, naming their key.

use super::parse_case;

fn with_irregularity(irregularity: &str) -> Result<super::FeCase, String> {
    let path = std::path::Path::new(crate::REPO_ROOT).join("profiles/tracks/fe_1in9_paper_b.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let from = "smoothing_length_mm = 15.0";
    assert!(text.contains(from), "test setup");
    let to = format!("{from}\nirregularities = [{irregularity}]");
    parse_case(&text.replacen(from, &to, 1), &path).map_err(|e| e.to_string())
}

#[test]
fn trajectory_irregularities_out_of_range_are_refused_by_their_key() {
    // EN 13848-5: a fault of 50 mm derails; 1e300 mm derailed with exit 0.
    let sine = |amp: &str, wl: &str| {
        format!(
            "{{ sine = {{ start_x_m = 0.0, end_x_m = 2.0, wavelength_m = {wl}, amplitude_mm = {amp} }} }}"
        )
    };
    with_irregularity(&sine("1.0", "1.0")).unwrap();
    let e = with_irregularity(&sine("1e300", "1.0")).unwrap_err();
    assert!(
        e.contains("trajectory.irregularities[0].sine.amplitude_mm")
            && e.contains("expected -50..=50, found 1e300"),
        "{e}"
    );
    let e = with_irregularity(&sine("1.0", "1e-300")).unwrap_err();
    assert!(
        e.contains("sine.wavelength_m") && e.contains("0.01..=1000"),
        "{e}"
    );
    let dip = |depth: &str, length: &str| {
        format!("{{ dip = {{ centre_x_m = 0.5, length_m = {length}, depth_mm = {depth} }} }}")
    };
    with_irregularity(&dip("2.0", "1.0")).unwrap();
    let e = with_irregularity(&dip("nan", "1.0")).unwrap_err();
    assert!(e.contains("dip.depth_mm") && e.contains("found NaN"), "{e}");
    let e = with_irregularity(&dip("2.0", "1e300")).unwrap_err();
    assert!(
        e.contains("dip.length_m") && e.contains("found 1e300"),
        "{e}"
    );
}
