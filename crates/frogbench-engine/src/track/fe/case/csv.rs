//! Two-column CSV tables of case files (VDBWN, tabulated trajectories).

use super::super::FeError;
use std::path::Path;

/// Reads a two-column CSV table with the header `names` (e.g. `x_mm,vdbwn_mm`), `#` comments
/// and blank lines allowed; values are returned in metres (both columns in mm in the file).
pub fn read_mm_table(path: &Path, names: [&str; 2]) -> Result<(Vec<f64>, Vec<f64>), FeError> {
    let text = std::fs::read_to_string(path).map_err(|e| FeError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    parse_mm_table(&text, path, names)
}

/// As [`read_mm_table`], on text already read; `path` names it in errors.
pub fn parse_mm_table(
    text: &str,
    path: &Path,
    names: [&str; 2],
) -> Result<(Vec<f64>, Vec<f64>), FeError> {
    let csv = |line: usize, message: String| FeError::Csv {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut header = false;
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cols: Vec<&str> = line.split(',').map(str::trim).collect();
        if !header {
            if cols != names {
                return Err(csv(
                    i + 1,
                    format!("expected the header `{}`", names.join(",")),
                ));
            }
            header = true;
            continue;
        }
        if cols.len() != 2 {
            return Err(csv(
                i + 1,
                format!("expected 2 columns, found {}", cols.len()),
            ));
        }
        let mut v = [0.0; 2];
        for k in 0..2 {
            v[k] = cols[k]
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    csv(
                        i + 1,
                        format!("`{}` is not a number ({})", cols[k], names[k]),
                    )
                })?;
        }
        a.push(v[0] * 1e-3);
        b.push(v[1] * 1e-3);
    }
    if a.len() < 2 {
        return Err(csv(text.lines().count(), "fewer than 2 data rows".into()));
    }
    Ok((a, b))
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
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
