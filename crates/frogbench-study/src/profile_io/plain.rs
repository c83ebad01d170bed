//! Plain tables (`.csv`, `.txt`, `.dat`): one profile, columns y z and an optional third column
//! that is ignored; comma, whitespace or semicolon separated (with semicolons, a comma inside a
//! field is a decimal comma); `#`, `%` and `!` start comments.
//!
//! Before the data, a header may name the columns and their units: `y_mm z_mm`, `y [m] z [m]`,
//! `y(mm) z(mm)`, as a plain line or a comment (a line counts as a column header when its first
//! two names are column names: y, z, s, f or x). A unit in square brackets must be known; a
//! suffix `_unit` or `(unit)` counts only when it is a known unit (so `F(S)` is a name). Comment
//! lines may also carry `kind: wheel|rail`, `units: mm|cm|m|in` and `breaks: i j ...` (0-based
//! row indices of piece boundaries, as [`super::write_plain`] writes them). A second column
//! headed `F` (the radial height of a wheel, pointing down) is negated. Units: the reader's
//! [`super::ReadOptions::unit`], else the header, else mm.

use super::{
    leading_numbers, parse_number, split_fields, IoError, IoReason, LengthUnit, Parsed,
    ReadOptions, Rules,
};
use crate::profile::ProfileKind;
use std::path::Path;

/// Column names that make a line a column header.
const COLUMN_NAMES: [&str; 5] = ["y", "z", "s", "f", "x"];

/// What a header token says: its name (if any) and its unit (if any).
struct Token {
    name: Option<String>,
    unit: Option<LengthUnit>,
}

/// Parses a plain table into points (internal; see the module documentation).
pub(crate) fn parse(text: &str, path: &Path, opts: &ReadOptions) -> Result<Parsed, IoError> {
    let err = |line: usize, reason: IoReason| IoError::new(path, Some(line), reason);
    let mut units: [Option<LengthUnit>; 2] = [None, None];
    let mut kind: Option<ProfileKind> = None;
    let mut z_down = false;
    let mut file_breaks: Vec<(usize, usize)> = Vec::new(); // (row index, line)
    let mut raw: Vec<[f64; 2]> = Vec::new();
    let mut lines: Vec<usize> = Vec::new();
    let mut header_seen = false;
    for (i, full) in text.lines().enumerate() {
        let ln = i + 1;
        let t = full.trim().trim_start_matches('\u{feff}');
        if t.is_empty() {
            continue;
        }
        let cut = t.find(['#', '%', '!']).unwrap_or(t.len());
        let (content, comment) = (t[..cut].trim(), t.get(cut + 1..).unwrap_or("").trim());
        if content.is_empty() {
            if raw.is_empty() {
                if let Some((key, value)) = key_value(comment) {
                    match key.as_str() {
                        "kind" => {
                            kind = Some(match value.to_ascii_lowercase().as_str() {
                                "wheel" => ProfileKind::Wheel,
                                "rail" => ProfileKind::Rail,
                                _ => {
                                    return Err(err(
                                        ln,
                                        IoReason::Invalid("kind must be 'wheel' or 'rail'".into()),
                                    ))
                                }
                            })
                        }
                        "unit" | "units" => {
                            let u = LengthUnit::parse(&value)
                                .ok_or_else(|| err(ln, IoReason::UnknownUnit(value.clone())))?;
                            units = [Some(u), Some(u)];
                        }
                        "breaks" => {
                            for f in value.split(|c: char| c == ',' || c.is_whitespace()) {
                                if f.is_empty() {
                                    continue;
                                }
                                let b = f
                                    .parse::<usize>()
                                    .map_err(|_| err(ln, IoReason::BadNumber(f.to_string())))?;
                                file_breaks.push((b, ln));
                            }
                        }
                        _ => {}
                    }
                } else if !header_seen && column_header(comment, ln, path, &mut units, &mut z_down)?
                {
                    header_seen = true;
                }
            }
            continue;
        }
        let fields = split_fields(content);
        let (vals, n_num) = leading_numbers(&fields);
        if n_num == 0 {
            // A text line: a column header or a title, before the data only.
            if !raw.is_empty() {
                return Err(err(
                    ln,
                    IoReason::BadNumber(
                        fields
                            .first()
                            .cloned()
                            .unwrap_or_else(|| content.to_string()),
                    ),
                ));
            }
            if !header_seen && column_header(content, ln, path, &mut units, &mut z_down)? {
                header_seen = true;
            }
            continue;
        }
        if n_num < fields.len() {
            return Err(err(ln, IoReason::BadNumber(fields[n_num].clone())));
        }
        if !(2..=3).contains(&vals.len()) {
            return Err(err(
                ln,
                IoReason::Invalid(format!(
                    "expected 2 or 3 columns (y z [ignored]), found {}",
                    vals.len()
                )),
            ));
        }
        if !vals[0].is_finite() || !vals[1].is_finite() {
            return Err(err(ln, IoReason::NotFinite));
        }
        raw.push([vals[0], vals[1]]);
        lines.push(ln);
    }
    let (uy, uz) = match opts.unit {
        Some(u) => (u, u),
        None => match units {
            [Some(a), Some(b)] => (a, b),
            [Some(a), None] | [None, Some(a)] => (a, a),
            [None, None] => (LengthUnit::Millimetre, LengthUnit::Millimetre),
        },
    };
    let pts = raw
        .iter()
        .map(|p| [p[0] * uy.metres(), p[1] * uz.metres()])
        .collect();
    let mut breaks = Vec::with_capacity(file_breaks.len());
    for (b, ln) in file_breaks {
        if b >= raw.len() {
            return Err(err(
                ln,
                IoReason::Invalid(format!(
                    "break index {b} is outside the {} points",
                    raw.len()
                )),
            ));
        }
        breaks.push(b);
    }
    Ok(Parsed {
        pts,
        lines,
        breaks,
        kind,
        rules: Rules::Plain { z_down },
    })
}

/// `key: value` or `key = value` with a known key (kind, unit, units, breaks).
fn key_value(comment: &str) -> Option<(String, String)> {
    let at = comment.find([':', '='])?;
    let key = comment[..at].trim().to_ascii_lowercase();
    matches!(key.as_str(), "kind" | "unit" | "units" | "breaks")
        .then(|| (key, comment[at + 1..].trim().to_string()))
}

/// Interprets `line` as a column header if its first two names are column names; records the
/// units of the first two columns and whether the second is `F`. Returns whether it was one.
fn column_header(
    line: &str,
    ln: usize,
    path: &Path,
    units: &mut [Option<LengthUnit>; 2],
    z_down: &mut bool,
) -> Result<bool, IoError> {
    let fields: Vec<&str> = line
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|f| !f.is_empty())
        .collect();
    let names: Vec<String> = fields
        .iter()
        .filter(|f| !f.starts_with(['[', '(']) && parse_number(f).is_none())
        .map(|f| name_part(f))
        .collect();
    if names.len() < 2 || !names[..2].iter().all(|n| is_column_name(n)) {
        return Ok(false);
    }
    let mut col: isize = -1;
    for f in &fields {
        let t = token(f).map_err(|u| IoError::new(path, Some(ln), IoReason::UnknownUnit(u)))?;
        if t.name.is_some() {
            col += 1;
        }
        if let (Some(u), Ok(c @ 0..=1)) = (t.unit, usize::try_from(col)) {
            units[c] = Some(u);
        }
    }
    *z_down = names[1] == "F";
    Ok(true)
}

fn is_column_name(name: &str) -> bool {
    let base = name_part(name).to_ascii_lowercase();
    COLUMN_NAMES.contains(&base.as_str())
}

/// The name of a header token without unit decorations (`y_mm` -> `y`, `F(S)` -> `F`).
fn name_part(tok: &str) -> String {
    let end = tok.find(['_', '[', '(']).unwrap_or(tok.len());
    tok[..end].to_string()
}

/// Reads one header token; `Err(unit)` for a bracketed unit that is not known.
fn token(tok: &str) -> Result<Token, String> {
    if let Some(open) = tok.find('[') {
        let close = tok[open..].find(']').map_or(tok.len(), |c| open + c);
        let inner = &tok[open + 1..close];
        let unit = LengthUnit::parse(inner).ok_or_else(|| inner.to_string())?;
        let name = tok[..open].trim_end_matches('_');
        return Ok(Token {
            name: (!name.is_empty()).then(|| name.to_string()),
            unit: Some(unit),
        });
    }
    if let Some(open) = tok.find('(') {
        let close = tok[open..].find(')').map_or(tok.len(), |c| open + c);
        if let Some(unit) = LengthUnit::parse(&tok[open + 1..close]) {
            let name = &tok[..open];
            return Ok(Token {
                name: (!name.is_empty()).then(|| name.to_string()),
                unit: Some(unit),
            });
        }
        return Ok(Token {
            name: Some(tok.to_string()),
            unit: None,
        });
    }
    if let Some(us) = tok.rfind('_') {
        if let Some(unit) = LengthUnit::parse(&tok[us + 1..]) {
            return Ok(Token {
                name: Some(tok[..us].to_string()),
                unit: Some(unit),
            });
        }
    }
    if parse_number(tok).is_some() {
        return Ok(Token {
            name: None,
            unit: None,
        });
    }
    Ok(Token {
        name: Some(tok.to_string()),
        unit: None,
    })
}

#[cfg(test)]
mod tests {
    use super::super::tests::assert_err;
    use super::super::{parse_profile, Placement, ProfileFormat, ReadOptions};
    use crate::profile::ProfileKind;

    fn rail() -> ReadOptions {
        ReadOptions {
            kind: Some(ProfileKind::Rail),
            placement: Placement::AsInFile,
            ..Default::default()
        }
    }

    fn wheel() -> ReadOptions {
        ReadOptions {
            kind: Some(ProfileKind::Wheel),
            placement: Placement::AsInFile,
            ..Default::default()
        }
    }

    fn pts_mm(text: &str, name: &str, opts: &ReadOptions) -> Vec<[f64; 2]> {
        parse_profile(text, name, Some(ProfileFormat::Plain), opts)
            .unwrap_or_else(|e| panic!("{e}"))
            .points_mm()
    }

    #[track_caller]
    fn close(a: &[[f64; 2]], b: &[[f64; 2]]) {
        assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
        for (p, q) in a.iter().zip(b) {
            assert!(
                (p[0] - q[0]).abs() < 1e-9 && (p[1] - q[1]).abs() < 1e-9,
                "{a:?} vs {b:?}"
            );
        }
    }

    const ARC: [[f64; 2]; 5] = [
        [-20.0, -6.0],
        [-10.0, -1.5],
        [0.0, 0.0],
        [10.0, -1.5],
        [20.0, -6.0],
    ];

    #[test]
    fn separators_comments_and_a_third_column() {
        let opts = rail();
        let whitespace = "# a comment\n% another\n! and another\n-20 -6\n-10\t-1.5\n0 0 7\n\n10 -1.5 # note\n20 -6\n";
        close(&pts_mm(whitespace, "a.txt", &opts), &ARC);
        let csv = "y,z\n-20,-6\n-10,-1.5,1\n0,0\n10,-1.5\n20,-6\n";
        close(&pts_mm(csv, "a.csv", &opts), &ARC);
        let semicolons = "-20;-6\n-10;-1,5;1\n0;0\n10;-1,5\n20;-6\n";
        close(&pts_mm(semicolons, "a.dat", &opts), &ARC);
        // Reversed order is reordered.
        let reversed = "20 -6\n10 -1.5\n0 0\n-10 -1.5\n-20 -6\n";
        close(&pts_mm(reversed, "a.txt", &opts), &ARC);
    }

    #[test]
    fn header_units_and_overrides() {
        let metres = "y_m z_m\n-0.020 -0.006\n-0.010 -0.0015\n0 0\n0.010 -0.0015\n0.020 -0.006\n";
        close(&pts_mm(metres, "m.csv", &rail()), &ARC);
        let brackets = "# y [cm]   z [cm]\n-2 -0.6\n-1 -0.15\n0 0\n1 -0.15\n2 -0.6\n";
        close(&pts_mm(brackets, "cm.txt", &rail()), &ARC);
        let parens = "y(mm), z(mm)\n-20,-6\n-10,-1.5\n0,0\n10,-1.5\n20,-6\n";
        close(&pts_mm(parens, "p.csv", &rail()), &ARC);
        let key = "# units: m\n-0.020 -0.006\n-0.010 -0.0015\n0 0\n0.010 -0.0015\n0.020 -0.006\n";
        close(&pts_mm(key, "k.csv", &rail()), &ARC);
        // The reader's unit overrides the header.
        let opts = ReadOptions {
            unit: Some(super::LengthUnit::Metre),
            ..rail()
        };
        let mm_header =
            "y_mm z_mm\n-0.020 -0.006\n-0.010 -0.0015\n0 0\n0.010 -0.0015\n0.020 -0.006\n";
        close(&pts_mm(mm_header, "o.csv", &opts), &ARC);
    }

    #[test]
    fn kind_breaks_and_an_f_column() {
        let text = "# kind: rail\n# breaks: 2\n-20 -6\n-10 -1.5\n0 0\n10 -1.5\n20 -6\n";
        let opts = ReadOptions {
            placement: Placement::AsInFile,
            ..Default::default()
        };
        let p = parse_profile(text, "k.txt", None, &opts).unwrap();
        assert_eq!(p.kind(), ProfileKind::Rail);
        assert_eq!(p.breaks(), &[2]);
        // S, F(S) columns (docs/reference/s1002_samples.txt style): F points down and is negated.
        let sf = "# S [mm]   F(S) [mm]   dF/dS\n-60 26.9 0.4\n-55 28 0\n-50 26.9 -0.4\n-30 3.9 -1\n0 0 0\n30 -0.6 0\n";
        let p = parse_profile(sf, "s.txt", None, &wheel()).unwrap();
        assert!((p.points_mm()[1][1] + 28.0).abs() < 1e-9);
    }

    #[test]
    fn a_round_head_is_placed_by_its_gauge_point() {
        // An arc of radius 50 mm about (10, -60) mm: top at (10, -10), 14 mm below the top
        // the half width is sqrt(50^2 - 36^2) = 34.699 mm.
        let mut text = String::from("# kind: rail\n# y_mm z_mm\n");
        for k in 20..=160 {
            let a = (k as f64).to_radians();
            text.push_str(&format!(
                "{} {}\n",
                10.0 - 50.0 * a.cos(),
                -60.0 + 50.0 * a.sin()
            ));
        }
        let p = parse_profile(&text, "head.csv", None, &ReadOptions::default()).unwrap();
        let c = p.crossings_at_height(-0.014);
        let half = (50.0f64.powi(2) - 36.0f64.powi(2)).sqrt() * 1e-3;
        assert!(c[0].abs() < 1e-12, "{c:?}");
        assert!((c[1] - 2.0 * half).abs() < 1e-6, "{c:?}");
        assert!(p.bbox().z_max.abs() < 1e-12);
    }

    #[test]
    fn nan_row() {
        let e = parse_profile("0 0\n1 nan\n2 0\n3 1\n", "n.csv", None, &rail()).unwrap_err();
        assert_err(&e, "n.csv", Some(2), "not a finite number");
        let e = parse_profile("0 0\n1 2\ninf 0\n", "n.csv", None, &rail()).unwrap_err();
        assert_err(&e, "n.csv", Some(3), "not a finite number");
    }

    #[test]
    fn too_few_points() {
        let e =
            parse_profile("# y_mm z_mm\n0 0\n10 1\n10 1\n", "few.csv", None, &rail()).unwrap_err();
        assert_err(&e, "few.csv", None, "at least 3 distinct points, found 2");
    }

    #[test]
    fn self_intersection() {
        let bow = "0 0\n10 10\n10 0\n0 10\n20 20\n";
        let e = parse_profile(bow, "bow.txt", None, &rail()).unwrap_err();
        assert_err(&e, "bow.txt", Some(3), "intersects itself");
        assert!(e.to_string().contains("segment from line 1"), "{e}");
    }

    #[test]
    fn wheel_folded_over_the_tread() {
        let fold = "0 0\n10 0\n20 1\n15 2\n30 3\n40 4\n";
        let e = parse_profile(fold, "fold.csv", None, &wheel()).unwrap_err();
        assert_err(&e, "fold.csv", Some(4), "not single-valued over the tread");
    }

    #[test]
    fn unknown_unit_in_a_header() {
        let text = "y [furlong]  z [furlong]\n0 0\n1 1\n2 0\n";
        let e = parse_profile(text, "u.csv", None, &rail()).unwrap_err();
        assert_err(&e, "u.csv", Some(1), "unknown unit");
        let e = parse_profile(
            "# kind: rail\n# units: parsec\n0 0\n",
            "u.txt",
            None,
            &rail(),
        )
        .unwrap_err();
        assert_err(&e, "u.txt", Some(2), "unknown unit");
        // Prose in brackets is no unit: "[site B]" does not follow column names.
        let prose = "# measured at [site B]\n-20 -6\n-10 -1.5\n0 0\n10 -1.5\n20 -6\n";
        close(&pts_mm(prose, "ok.txt", &rail()), &ARC);
    }

    #[test]
    fn unreadable_numbers_and_columns() {
        let e = parse_profile("0 0\n1 x1\n2 0\n", "b.csv", None, &rail()).unwrap_err();
        assert_err(&e, "b.csv", Some(2), "unreadable number");
        let e = parse_profile("0 0\n1 1\ny z\n2 0\n", "b.csv", None, &rail()).unwrap_err();
        assert_err(&e, "b.csv", Some(3), "unreadable number");
        let e = parse_profile("0 0\n1 1 1 1\n2 0\n", "b.csv", None, &rail()).unwrap_err();
        assert_err(&e, "b.csv", Some(2), "expected 2 or 3 columns");
        let e = parse_profile("0\n1 1\n2 0\n", "b.csv", None, &rail()).unwrap_err();
        assert_err(&e, "b.csv", Some(1), "expected 2 or 3 columns");
        let e =
            parse_profile("# breaks: 7\n0 0\n10 1\n20 0\n", "b.csv", None, &rail()).unwrap_err();
        assert_err(
            &e,
            "b.csv",
            Some(1),
            "break index 7 is outside the 3 points",
        );
    }

    #[test]
    fn wrong_unit_gives_an_implausible_size() {
        // A 70 mm head given in metres but read as mm is 0.07 mm wide.
        let text = "-0.020 -0.006\n-0.010 -0.0015\n0 0\n0.010 -0.0015\n0.020 -0.006\n";
        let e = parse_profile(text, "m.csv", None, &rail()).unwrap_err();
        assert_err(&e, "m.csv", None, "wrong length unit");
    }
}
