//! MiniProf exports: `.ban` (rail) and `.whl` (wheel), in mm.
//!
//! Two header styles exist:
//! - "old" style: a first line `MINIPROF ...` or `#MINIWHEELPROF`, then a fixed block of text
//!   lines (file name, stock, car, axle, wheel id, and for wheels the flange measures, e.g.
//!   `32.58 37.11 14.71  (Sd/Sh/qR)` or `" 32.58 37.11 14.71` followed by `(Sd/Sh/qR)`) ending at
//!   the first blank line. Nothing in that block is a point, even when it starts with numbers.
//!   Without a blank line the block ends after the `(Sd/Sh/qR)` marker, or after the first line.
//! - `Key=Value` style: header lines `Key=Value`; `ColumnDef=X,Y,A,C` names the columns (X
//!   lateral, Y vertical; default X,Y). Lines starting with `"` are ignored in both styles.
//!
//! Point rows hold 2 to 4 (or as many as `ColumnDef` names) numbers, separated by whitespace or
//! commas; free text after the numbers is a comment (`avg_low2.ban` has one). A text line among
//! the points is an error.
//!
//! Axes (see the module documentation of `profile_io`): wheels have X measured from the flange
//! back face towards the field side and Y = F, the radial height, pointing down; rails have X
//! growing towards the gauge face and Y up.

use super::{
    leading_numbers, split_fields, IoError, IoReason, LengthUnit, Parsed, ReadOptions, Rules,
};
use crate::profile::ProfileKind;
use std::path::Path;

/// The marker of the flange measures line of old-style wheel headers.
const MEASURES_MARKER: &str = "(Sd/Sh/qR)";

/// Parses a MiniProf file into points (internal; see the module documentation).
pub(crate) fn parse(text: &str, path: &Path, opts: &ReadOptions) -> Result<Parsed, IoError> {
    let err = |line: usize, reason: IoReason| IoError::new(path, Some(line), reason);
    let all: Vec<&str> = text.lines().collect();
    let first = all
        .iter()
        .position(|l| !l.trim().trim_start_matches('\u{feff}').is_empty());
    let first_text = first
        .map(|i| {
            all[i]
                .trim()
                .trim_start_matches('\u{feff}')
                .to_ascii_lowercase()
        })
        .unwrap_or_default();
    let old_style = first_text.starts_with("miniprof") || first_text.starts_with("#miniwheelprof");
    let kind = first_text
        .starts_with("#miniwheelprof")
        .then_some(ProfileKind::Wheel);
    // End (exclusive line index) of the old-style header block.
    let header_end = match (old_style, first) {
        (true, Some(f)) => {
            let window = f + 1..all.len().min(f + 40);
            window
                .clone()
                .find(|&i| all[i].trim().is_empty())
                .or_else(|| {
                    window
                        .clone()
                        .find(|&i| all[i].contains(MEASURES_MARKER))
                        .map(|i| i + 1)
                })
                .unwrap_or(f + 1)
        }
        _ => 0,
    };
    let unit = opts.unit.unwrap_or(LengthUnit::Millimetre).metres();
    let (mut xcol, mut ycol, mut ncols) = (0usize, 1usize, None::<usize>);
    let mut pts = Vec::new();
    let mut lines = Vec::new();
    for (i, full) in all.iter().enumerate() {
        let ln = i + 1;
        let t = full.trim().trim_start_matches('\u{feff}');
        if t.is_empty() || i < header_end || t.starts_with(['"', '#', '%', '!']) {
            continue;
        }
        if let Some(eq) = t.find('=') {
            if !pts.is_empty() {
                return Err(err(
                    ln,
                    IoReason::Invalid("a Key=Value header line after the points".into()),
                ));
            }
            if t[..eq].trim().eq_ignore_ascii_case("columndef") {
                let cols: Vec<String> = t[eq + 1..]
                    .split(',')
                    .map(|c| c.trim().to_ascii_uppercase())
                    .collect();
                let x = cols.iter().position(|c| c == "X");
                let y = cols.iter().position(|c| c == "Y");
                match (x, y) {
                    (Some(x), Some(y)) => {
                        (xcol, ycol, ncols) = (x, y, Some(cols.len()));
                    }
                    _ => {
                        return Err(err(
                            ln,
                            IoReason::MissingKey("X and Y columns in ColumnDef".into()),
                        ))
                    }
                }
            }
            continue;
        }
        let fields = split_fields(t);
        let (vals, n_num) = leading_numbers(&fields);
        if n_num == 0 {
            if pts.is_empty() {
                continue; // header text of either style
            }
            return Err(err(
                ln,
                IoReason::BadNumber(fields.first().cloned().unwrap_or_else(|| t.to_string())),
            ));
        }
        let need = xcol.max(ycol) + 1;
        let max_cols = ncols.unwrap_or(4).max(need);
        if vals.len() < need.max(2) {
            return Err(match fields.get(n_num) {
                Some(f) => err(ln, IoReason::BadNumber(f.clone())),
                None => err(
                    ln,
                    IoReason::Invalid(format!(
                        "a point row needs at least {} numbers, found {}",
                        need.max(2),
                        vals.len()
                    )),
                ),
            });
        }
        if vals.len() > max_cols {
            return Err(err(
                ln,
                IoReason::Invalid(format!(
                    "a point row has at most {max_cols} numbers, found {}",
                    vals.len()
                )),
            ));
        }
        let (x, y) = (vals[xcol], vals[ycol]);
        if !x.is_finite() || !y.is_finite() {
            return Err(err(ln, IoReason::NotFinite));
        }
        pts.push([x * unit, y * unit]);
        lines.push(ln);
    }
    Ok(Parsed {
        pts,
        lines,
        breaks: Vec::new(),
        kind,
        rules: Rules::MiniProf,
    })
}

/// The flange measures `[Sd, Sh, qR]` (mm, as printed) of an old-style wheel header, if the
/// text has a `(Sd/Sh/qR)` line (the numbers on it or on the line before it).
pub fn header_measures(text: &str) -> Option<[f64; 3]> {
    let all: Vec<&str> = text.lines().take(60).collect();
    let at = all.iter().position(|l| l.contains(MEASURES_MARKER))?;
    let numbers = |s: &str| -> Vec<f64> {
        let fields = split_fields(s.trim().trim_start_matches('"'));
        leading_numbers(&fields).0
    };
    let before = all[at].split(MEASURES_MARKER).next().unwrap_or("");
    let mut v = numbers(before);
    if v.len() < 3 && at > 0 {
        v = numbers(all[at - 1]);
    }
    (v.len() >= 3 && v[..3].iter().all(|x| x.is_finite())).then(|| [v[0], v[1], v[2]])
}

#[cfg(test)]
mod tests {
    use super::super::tests::{assert_err, measured};
    use super::super::{parse_profile, Placement, ReadOptions};
    use super::*;

    fn as_in_file() -> ReadOptions {
        ReadOptions {
            placement: Placement::AsInFile,
            ..Default::default()
        }
    }

    /// Number of rows that start with a number after the old-style header block.
    fn data_rows(text: &str, header_lines: usize) -> usize {
        text.lines()
            .skip(header_lines)
            .filter(|l| {
                l.trim()
                    .starts_with(|c: char| c.is_ascii_digit() || c == '-')
            })
            .count()
    }

    #[test]
    fn old_style_headers_hold_no_points() {
        // avg_wheel.whl: "32.58 37.11 14.71  (Sd/Sh/qR)" on line 7, blank line 8.
        let text = std::fs::read_to_string(measured("avg_wheel.whl")).unwrap();
        let p = parse(&text, Path::new("avg_wheel.whl"), &ReadOptions::default()).unwrap();
        assert_eq!(p.pts.len(), data_rows(&text, 8));
        assert_eq!(p.lines[0], 9);
        assert!((p.pts[0][0] - 1.55e-3).abs() < 1e-12 && (p.pts[0][1] - 15.34e-3).abs() < 1e-12);
        // Car7216_0001r.whl: '" 32.58 37.11 14.71' then "(Sd/Sh/qR)", blank line 10.
        let text = std::fs::read_to_string(measured("Car7216_0001r.whl")).unwrap();
        let p = parse(
            &text,
            Path::new("Car7216_0001r.whl"),
            &ReadOptions::default(),
        )
        .unwrap();
        assert_eq!(p.pts.len(), data_rows(&text, 10));
        assert_eq!(p.lines[0], 11);
        assert_eq!(p.kind, Some(ProfileKind::Wheel));
        // The same headers without their blank line: the block ends after the marker.
        for (head, marker_line) in [
            (
                "MINIPROF 101\nx.prd\nStock..: \n32.58 37.11 14.71  (Sd/Sh/qR)\n",
                4,
            ),
            (
                "#MINIWHEELPROF\nx.whl\n\" 32.58 37.11 14.71\n(Sd/Sh/qR)\n",
                4,
            ),
        ] {
            let text = format!("{head}1.0 15.0\n2.0 17.0\n4.0 20.0\n");
            let p = parse(&text, Path::new("x.whl"), &ReadOptions::default()).unwrap();
            assert_eq!(p.pts.len(), 3, "{head}");
            assert_eq!(p.lines[0], marker_line + 1);
            assert_eq!(header_measures(&text), Some([32.58, 37.11, 14.71]));
        }
    }

    #[test]
    fn key_value_headers_and_column_defs() {
        // avg_low2.ban: "ColumnDef=X,Y,A,C", 4 columns, and a last row with a trailing comment.
        let text = std::fs::read_to_string(measured("avg_low2.ban")).unwrap();
        let p = parse(&text, Path::new("avg_low2.ban"), &ReadOptions::default()).unwrap();
        assert_eq!(p.pts.len(), 525 + 1);
        let last = p.pts[p.pts.len() - 1];
        assert!((last[0] - 25.591e-3).abs() < 1e-12 && (last[1] + 33.80e-3).abs() < 1e-12);
        // Columns in another order.
        let text = "ColumnDef=A,Y,X\n\n0.1 -1.0 -20\n0.1 0.0 0\n0.1 -1.0 20\n";
        let p = parse(text, Path::new("c.ban"), &ReadOptions::default()).unwrap();
        assert_eq!(p.pts[0], [-0.020, -0.001]);
    }

    #[test]
    fn rails_are_mirrored_and_wheels_flipped() {
        // Rails: y = -X, z = Y. Wheels: y = X (then the tape-circle shift), z = -Y.
        let p = parse_profile(
            "ColumnDef=X,Y\n-20 -6\n-10 -1.5\n0 0\n10 -1.5\n30 -16\n",
            "r.ban",
            None,
            &as_in_file(),
        )
        .unwrap();
        assert_eq!(p.points_mm()[0], [-30.0, -16.0]);
        let w = parse_profile(
            "#MINIWHEELPROF\nw.whl\n\n0 0\n10 25\n20 20\n40 5\n70 0\n100 -1\n",
            "w.whl",
            None,
            &as_in_file(),
        )
        .unwrap();
        assert_eq!(w.points_mm()[1], [10.0, -25.0]);
    }

    #[test]
    fn nan_row() {
        let text = "ColumnDef=X,Y,A\n\n-20 -6 0\n-10 NaN 0\n0 0 0\n";
        let e = parse_profile(text, "n.ban", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "n.ban", Some(4), "not a finite number");
    }

    #[test]
    fn text_among_the_points() {
        let text = "MINIPROF 1\nx\n\n-20 -6\n-10 -1.5\nStock: 7\n0 0\n";
        let e = parse_profile(text, "t.ban", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "t.ban", Some(6), "unreadable number");
        let text = "ColumnDef=X,Y\n-20 -6\n-10 -1.5x\n0 0\n";
        let e = parse_profile(text, "t.ban", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "t.ban", Some(3), "unreadable number");
        let text = "ColumnDef=X,Y\n-20 -6\nXOffset=0\n0 0\n";
        let e = parse_profile(text, "t.ban", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "t.ban", Some(3), "header line after the points");
    }

    #[test]
    fn column_def_without_x() {
        let text = "ColumnDef=A,Y\n-20 -6\n";
        let e = parse_profile(text, "c.ban", None, &ReadOptions::default()).unwrap_err();
        assert_err(
            &e,
            "c.ban",
            Some(1),
            "missing header key 'X and Y columns in ColumnDef'",
        );
    }

    #[test]
    fn too_few_points() {
        let text = "MINIPROF 1\nx\n32.58 37.11 14.71  (Sd/Sh/qR)\n\n1.0 15.0\n2.0 17.0\n";
        let e = parse_profile(text, "few.whl", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "few.whl", None, "at least 3 distinct points, found 2");
    }

    #[test]
    fn self_intersection() {
        let text = "ColumnDef=X,Y\n0 0\n10 10\n10 0\n0 10\n20 20\n";
        let e = parse_profile(text, "bow.ban", None, &as_in_file()).unwrap_err();
        assert_err(&e, "bow.ban", Some(5), "intersects itself");
    }

    #[test]
    fn wheel_folded_over_the_tread() {
        // X runs back from 40 to 30 mm on the tread.
        let text = "#MINIWHEELPROF\nw.whl\n\n0 0\n10 25\n20 20\n40 5\n30 4\n70 0\n100 -1\n";
        let e = parse_profile(text, "fold.whl", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "fold.whl", Some(8), "not single-valued over the tread");
    }
}
