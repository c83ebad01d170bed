//! Two-column CSV tables of case files (VDBWN, tabulated trajectories).

use super::FeCaseError;
use crate::csvfile::{self, Row, Table};
use crate::units::from_mm;
use std::path::Path;

/// The layout of a pads file (`track simulate --pads`): per-sleeper pad stiffness (MN/m) and
/// optionally the under-sleeper pad modulus (MN/m^3) by sleeper position (m), at least one row.
pub const PADS: Table<'static> = Table::with_header(
    &["x_m", "pad_stiffness_mn_per_m", "usp_modulus_mn_per_m3"],
    2,
    1,
);

/// Reads a two-column CSV table with the header `names` (e.g. `x_mm,vdbwn_mm`), `#` comments
/// and blank lines allowed; values are returned in metres (both columns in mm in the file).
pub fn read_mm_table(path: &Path, names: [&str; 2]) -> Result<(Vec<f64>, Vec<f64>), FeCaseError> {
    let text = crate::fsutil::read::read_text(path, crate::fsutil::read::TABLE).map_err(|e| {
        FeCaseError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    })?;
    parse_mm_table(&text, path, names)
}

/// As [`read_mm_table`], on text already read; `path` names it in errors.
pub fn parse_mm_table(
    text: &str,
    path: &Path,
    names: [&str; 2],
) -> Result<(Vec<f64>, Vec<f64>), FeCaseError> {
    let table = Table::with_header(&names, 2, 2);
    let rows: Vec<Row<(f64, f64)>> = csvfile::parse(text, &path.display().to_string(), &table)
        .map_err(|e| FeCaseError::Csv {
            path: path.to_path_buf(),
            line: e.line,
            message: e.why,
        })?;
    for r in &rows {
        let (x, v) = r.value;
        let fe = crate::ranges::Scope::FeCase;
        crate::ranges::check(fe, names[0], x)
            .and_then(|_| crate::ranges::check(fe, names[1], v))
            .map_err(|e| FeCaseError::Csv {
                path: path.to_path_buf(),
                line: r.line,
                message: e.to_string(),
            })?;
    }
    Ok(rows
        .iter()
        .map(|r| (from_mm(r.value.0), from_mm(r.value.1)))
        .unzip())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_reader_checks_header_and_numbers() {
        let dir = std::env::temp_dir().join(format!("frogbench-traj-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("v.csv");
        std::fs::write(&p, "# measured\nx_mm,vdbwn_mm\n0,23\n120, 10\n").unwrap();
        let (x, v) = read_mm_table(&p, ["x_mm", "vdbwn_mm"]).unwrap();
        assert_eq!(x, vec![0.0, 0.12]);
        assert!((v[1] - 0.01).abs() < 1e-15);
        std::fs::write(&p, "x_mm,vdbwn_mm\n0,23\n120,abc\n").unwrap();
        let e = read_mm_table(&p, ["x_mm", "vdbwn_mm"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("v.csv"), "{e}");
        // A row beyond the physical limits is refused by its file and line.
        std::fs::write(&p, "x_mm,z_mm\n0,0\n120,1e300\n").unwrap();
        let e = read_mm_table(&p, ["x_mm", "z_mm"]).unwrap_err().to_string();
        assert!(
            e.contains("v.csv")
                && e.contains("line 3")
                && e.contains("z_mm: expected -100..=100, found 1e300"),
            "{e}"
        );
        std::fs::write(&p, "x_mm,z_mm\n0,0\n2e6,1\n").unwrap();
        let e = read_mm_table(&p, ["x_mm", "z_mm"]).unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("x_mm"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
