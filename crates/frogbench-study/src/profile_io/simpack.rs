//! SIMPACK profile files: `.prr` (rail) and `.prw` (wheel).
//!
//! Structure: `header.begin` ... `header.end` with `type = 0` (rail) or `1` (wheel), then
//! `spline.begin` ... `spline.end` holding `key = value` settings and the points between
//! `point.begin` and `point.end` (rows `y z [weight]`). `!` starts a comment (outside quotes), so
//! rows commented with `!` are skipped.
//!
//! SIMPACK's preprocessing of the listed points is applied in SIMPACK's order: `point.dist.min`
//! (drop points closer than that in y to the last kept one), `shift.y`/`shift.z`, `rotate`
//! (about the origin, in the unit of `units.ang.f`), `bound.y.min/max` (drop points outside, when
//! min < max), `bound.z.min/max` (clip, when min < max), `mirror.y`, `mirror.z`, `inversion`
//! (reverse the order), and `units.len.f`, the unit factor `l[user] / l[m]` (1000: mm). Without
//! `units.len.f` (or a `units.len = 'mm'` name) the unit must come from
//! [`super::ReadOptions::unit`]. SIMPACK's z axis points down; the reader negates it.

use super::{
    parse_number, split_fields, IoError, IoReason, LengthUnit, Parsed, ReadOptions, Rules,
};
use crate::profile::ProfileKind;
use std::path::Path;

#[derive(Debug, Default)]
struct Settings {
    dist_min: f64,
    shift: [f64; 2],
    rotate: f64,
    ang_f: Option<f64>,
    bound_y: [f64; 2],
    bound_z: [f64; 2],
    mirror_y: bool,
    mirror_z: bool,
    inversion: bool,
    len_f: Option<f64>,
}

#[derive(PartialEq)]
enum Section {
    None,
    Header,
    Spline,
    Point,
}

/// Parses a SIMPACK file into points (internal; see the module documentation).
pub(crate) fn parse(text: &str, path: &Path, opts: &ReadOptions) -> Result<Parsed, IoError> {
    let err = |line: usize, reason: IoReason| IoError::new(path, Some(line), reason);
    let mut set = Settings::default();
    let mut kind = None;
    let mut section = Section::None;
    let mut seen_points = false;
    let mut last_line = 0;
    let mut raw: Vec<[f64; 2]> = Vec::new();
    let mut lines: Vec<usize> = Vec::new();
    for (i, full) in text.lines().enumerate() {
        let ln = i + 1;
        last_line = ln;
        let t = strip_comment(full.trim_start_matches('\u{feff}')).trim();
        if t.is_empty() {
            continue;
        }
        let lower = t.to_ascii_lowercase();
        match lower.as_str() {
            "header.begin" => {
                section = Section::Header;
                continue;
            }
            "spline.begin" => {
                section = Section::Spline;
                continue;
            }
            "point.begin" => {
                if seen_points {
                    return Err(err(
                        ln,
                        IoReason::Invalid("a second point.begin: one profile per file".into()),
                    ));
                }
                seen_points = true;
                section = Section::Point;
                continue;
            }
            "point.end" if section == Section::Point => {
                section = Section::Spline;
                continue;
            }
            "header.end" | "spline.end" | "point.end" => {
                if section == Section::Point {
                    return Err(err(ln, IoReason::MissingKey("point.end".into())));
                }
                section = Section::None;
                continue;
            }
            _ => {}
        }
        if section == Section::Point {
            let fields = split_fields(t);
            let vals: Vec<f64> = fields.iter().filter_map(|f| parse_number(f)).collect();
            if vals.len() != fields.len() {
                let bad = fields
                    .iter()
                    .find(|f| parse_number(f).is_none())
                    .cloned()
                    .unwrap_or_default();
                return Err(err(ln, IoReason::BadNumber(bad)));
            }
            if !(2..=3).contains(&vals.len()) {
                return Err(err(
                    ln,
                    IoReason::Invalid(format!(
                        "a point row holds y z [weight], found {} numbers",
                        vals.len()
                    )),
                ));
            }
            if !vals[0].is_finite() || !vals[1].is_finite() {
                return Err(err(ln, IoReason::NotFinite));
            }
            raw.push([vals[0], vals[1]]);
            lines.push(ln);
            continue;
        }
        let Some(eq) = t.find('=') else {
            return Err(err(
                ln,
                IoReason::Invalid(
                    "expected 'key = value' or a section marker (the line is not shown)".into(),
                ),
            ));
        };
        let key = t[..eq].trim().to_ascii_lowercase();
        let value = t[eq + 1..].trim().trim_matches('\'').trim();
        let num = || -> Result<f64, IoError> {
            parse_number(value)
                .filter(|v| v.is_finite())
                .ok_or_else(|| err(ln, IoReason::BadNumber(value.to_string())))
        };
        let flag = || -> Result<bool, IoError> {
            let v = num()?;
            if v == 0.0 || v == 1.0 {
                Ok(v == 1.0)
            } else {
                Err(err(
                    ln,
                    IoReason::Invalid(format!("{key} must be 0 or 1, not {value}")),
                ))
            }
        };
        match (&section, key.as_str()) {
            (Section::Header, "type") => {
                let v = num()?;
                kind = Some(if v == 0.0 {
                    ProfileKind::Rail
                } else if v == 1.0 {
                    ProfileKind::Wheel
                } else {
                    return Err(err(
                        ln,
                        IoReason::Invalid(format!(
                            "type must be 0 (rail) or 1 (wheel), not {value}"
                        )),
                    ));
                })
            }
            (Section::Spline, "point.dist.min") => set.dist_min = num()?,
            (Section::Spline, "shift.y") => set.shift[0] = num()?,
            (Section::Spline, "shift.z") => set.shift[1] = num()?,
            (Section::Spline, "rotate") => set.rotate = num()?,
            (Section::Spline, "units.ang.f") => set.ang_f = Some(num()?),
            (Section::Spline, "bound.y.min") => set.bound_y[0] = num()?,
            (Section::Spline, "bound.y.max") => set.bound_y[1] = num()?,
            (Section::Spline, "bound.z.min") => set.bound_z[0] = num()?,
            (Section::Spline, "bound.z.max") => set.bound_z[1] = num()?,
            (Section::Spline, "mirror.y") => set.mirror_y = flag()?,
            (Section::Spline, "mirror.z") => set.mirror_z = flag()?,
            (Section::Spline, "inversion") => set.inversion = flag()?,
            (Section::Spline, "units.len.f") => {
                let f = num()?;
                if f <= 0.0 {
                    return Err(err(
                        ln,
                        IoReason::Invalid(format!("units.len.f must be positive, not {value}")),
                    ));
                }
                set.len_f = Some(f);
            }
            (Section::Spline, "units.len") => {
                let u = LengthUnit::parse(value)
                    .ok_or_else(|| err(ln, IoReason::UnknownUnit(value.to_string())))?;
                set.len_f.get_or_insert(1.0 / u.metres());
            }
            _ => {} // other settings (version, comment, file, approx.smooth, ...) do not matter
        }
    }
    if !seen_points {
        return Err(IoError::new(
            path,
            None,
            IoReason::MissingKey("point.begin".into()),
        ));
    }
    if section == Section::Point {
        return Err(IoError::new(
            path,
            Some(last_line),
            IoReason::MissingKey("point.end (the file ends inside the point list)".into()),
        ));
    }
    let metres_per_unit = match (opts.unit, set.len_f) {
        (Some(u), _) => u.metres(),
        (None, Some(f)) => 1.0 / f,
        (None, None) => {
            return Err(IoError::new(
                path,
                None,
                IoReason::MissingKey(
                    "units.len.f (or give the unit: profile show --unit mm|m)".into(),
                ),
            ))
        }
    };
    let (pts, lines) = preprocess(&set, raw, lines, metres_per_unit);
    Ok(Parsed {
        pts,
        lines,
        breaks: Vec::new(),
        kind,
        rules: Rules::Simpack,
    })
}

/// Removes a `!` comment that is not inside single quotes.
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '!' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

/// SIMPACK's preprocessing of the listed points, then conversion to metres.
fn preprocess(
    set: &Settings,
    raw: Vec<[f64; 2]>,
    lines: Vec<usize>,
    metres_per_unit: f64,
) -> (Vec<[f64; 2]>, Vec<usize>) {
    let mut pts: Vec<([f64; 2], usize)> = Vec::with_capacity(raw.len());
    for (p, l) in raw.into_iter().zip(lines) {
        if set.dist_min > 0.0 {
            if let Some((q, _)) = pts.last() {
                if (p[0] - q[0]).abs() <= set.dist_min {
                    continue;
                }
            }
        }
        pts.push((p, l));
    }
    let angle = set.rotate / set.ang_f.unwrap_or(1.0);
    let (s, c) = if angle.is_finite() {
        angle.sin_cos()
    } else {
        (0.0, 1.0)
    };
    for (p, _) in &mut pts {
        let (y, z) = (p[0] + set.shift[0], p[1] + set.shift[1]);
        *p = [c * y - s * z, s * y + c * z];
    }
    if set.bound_y[0] < set.bound_y[1] {
        pts.retain(|(p, _)| p[0] >= set.bound_y[0] && p[0] <= set.bound_y[1]);
    }
    if set.bound_z[0] < set.bound_z[1] {
        for (p, _) in &mut pts {
            p[1] = p[1].clamp(set.bound_z[0], set.bound_z[1]);
        }
    }
    for (p, _) in &mut pts {
        if set.mirror_y {
            p[0] = -p[0];
        }
        if set.mirror_z {
            p[1] = -p[1];
        }
        p[0] *= metres_per_unit;
        p[1] *= metres_per_unit;
    }
    if set.inversion {
        pts.reverse();
    }
    pts.into_iter().unzip()
}

#[cfg(test)]
mod tests {
    use super::super::tests::assert_err;
    use super::super::{parse_profile, Placement, ReadOptions};
    use super::*;

    /// A small SIMPACK rail file with the given spline settings and point rows.
    fn prr(settings: &str, rows: &str) -> String {
        format!(
            "! test\nheader.begin\n  version = 1\n  type = 0\nheader.end\nspline.begin\n{settings}\n  point.begin\n{rows}  point.end\nspline.end\n"
        )
    }

    const ROWS: &str = "  -20 6\n  -10 1.5\n ! -5 1.0 commented out\n  0 0\n  10 1.5\n  20 6\n";

    fn as_in_file() -> ReadOptions {
        ReadOptions {
            placement: Placement::AsInFile,
            ..Default::default()
        }
    }

    #[test]
    fn points_units_and_z_down() {
        let text = prr("  units.len.f = 1000.", ROWS);
        let p = parse(&text, Path::new("a.prr"), &ReadOptions::default()).unwrap();
        assert_eq!(p.kind, Some(ProfileKind::Rail));
        assert_eq!(p.pts.len(), 5);
        assert_eq!(p.lines, vec![9, 10, 12, 13, 14]);
        assert_eq!(p.pts[0], [-0.020, 0.006]);
        let prof = parse_profile(&text, "a.prr", None, &as_in_file()).unwrap();
        assert_eq!(prof.points_mm()[0], [-20.0, -6.0]); // z negated: up
                                                        // units.len.f = 1 (metres), or the unit by name.
        let m = prr(
            "  units.len.f = 1",
            &ROWS
                .replace("20", "0.020")
                .replace("10", "0.010")
                .replace("1.5", "0.0015")
                .replace(" 6", " 0.006"),
        );
        let q = parse_profile(&m, "m.prr", None, &as_in_file()).unwrap();
        for (a, b) in q.points().iter().zip(prof.points()) {
            assert!((a[0] - b[0]).abs() < 1e-15 && (a[1] - b[1]).abs() < 1e-15);
        }
        let named = prr("  units.len = 'mm'", ROWS);
        assert_eq!(
            parse_profile(&named, "n.prr", None, &as_in_file())
                .unwrap()
                .points(),
            prof.points()
        );
    }

    #[test]
    fn mirror_inversion_shift_rotate_bounds() {
        let base = parse_profile(
            &prr("  units.len.f = 1000.", ROWS),
            "a.prr",
            None,
            &as_in_file(),
        )
        .unwrap()
        .points_mm();
        let mirrored = prr(
            "  units.len.f = 1000.\n  mirror.y = 1\n  inversion = 1",
            ROWS,
        );
        let p = parse_profile(&mirrored, "b.prr", None, &as_in_file())
            .unwrap()
            .points_mm();
        // The curve is symmetric: mirroring and inverting give the same points.
        assert_eq!(p, base);
        let mz = prr("  units.len.f = 1000.\n  mirror.z = 1", ROWS);
        let p = parse_profile(&mz, "c.prr", None, &as_in_file())
            .unwrap()
            .points_mm();
        assert_eq!(p[0], [-20.0, 6.0]);
        let shifted = prr("  units.len.f = 1000.\n  shift.y = 5\n  shift.z = -1", ROWS);
        let p = parse_profile(&shifted, "d.prr", None, &as_in_file())
            .unwrap()
            .points_mm();
        assert_eq!(p[0], [-15.0, -5.0]);
        let rotated = prr(
            "  units.len.f = 1000.\n  rotate = 90\n  units.ang.f = 57.29577951308232",
            ROWS,
        );
        let p = parse_profile(&rotated, "e.prr", None, &as_in_file())
            .unwrap()
            .points_mm();
        // (y, z) = (-20, 6) turned by 90 degrees: (-6, -20), then z negated.
        assert!(
            (p.iter().find(|q| q[1] > 19.0).unwrap()[0] + 6.0).abs() < 1e-9,
            "{p:?}"
        );
        let bounded = prr(
            "  units.len.f = 1000.\n  bound.y.min = -15\n  bound.y.max = 15",
            ROWS,
        );
        let p = parse_profile(&bounded, "f.prr", None, &as_in_file())
            .unwrap()
            .points_mm();
        assert_eq!(p.len(), 3);
    }

    #[test]
    fn without_point_begin() {
        let text =
            "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000.\nspline.end\n";
        let e = parse_profile(text, "np.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "np.prr", None, "missing header key 'point.begin'");
    }

    #[test]
    fn truncated_inside_the_points() {
        let text = prr("  units.len.f = 1000.", ROWS);
        let cut = &text[..text.find("  point.end").unwrap()];
        let e = parse_profile(cut, "t.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "t.prr", Some(14), "missing header key 'point.end");
    }

    #[test]
    fn nan_row_and_unreadable_numbers() {
        let text = prr(
            "  units.len.f = 1000.",
            &ROWS.replace("10 1.5\n ", "10 NaN\n "),
        );
        let e = parse_profile(&text, "n.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "n.prr", Some(10), "not a finite number");
        let text = prr(
            "  units.len.f = 1000.",
            &ROWS.replace("10 1.5\n ", "10 1.5.5\n "),
        );
        let e = parse_profile(&text, "b.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "b.prr", Some(10), "unreadable number");
        let text = prr("  units.len.f = mm", ROWS);
        let e = parse_profile(&text, "u.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "u.prr", Some(7), "unreadable number");
    }

    #[test]
    fn units_type_and_flags_are_checked() {
        let text = prr("  approx.smooth = 0", ROWS);
        let e = parse_profile(&text, "nu.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "nu.prr", None, "missing header key 'units.len.f");
        let text = prr("  units.len = 'furlong'", ROWS);
        let e = parse_profile(&text, "uu.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "uu.prr", Some(7), "unknown unit");
        let text = prr("  units.len.f = 1000.", ROWS).replace("type = 0", "type = 7");
        let e = parse_profile(&text, "ty.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "ty.prr", Some(4), "type must be 0 (rail) or 1 (wheel)");
        let text = prr("  units.len.f = 1000.\n  mirror.y = 2", ROWS);
        let e = parse_profile(&text, "my.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "my.prr", Some(8), "mirror.y must be 0 or 1");
    }

    #[test]
    fn too_few_points_and_self_intersection() {
        let text = prr("  units.len.f = 1000.", "  0 0\n  10 1\n");
        let e = parse_profile(&text, "few.prr", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "few.prr", None, "at least 3 distinct points, found 2");
        let bow = "  0 0\n  10 10\n  10 0\n  0 10\n  20 20\n";
        let e = parse_profile(
            &prr("  units.len.f = 1000.", bow),
            "bow.prr",
            None,
            &as_in_file(),
        )
        .unwrap_err();
        assert_err(&e, "bow.prr", Some(11), "intersects itself");
    }

    #[test]
    fn wheel_folded_over_the_tread() {
        let rows = "  -70 -10\n  -55 28\n  -40 16\n  -20 1\n  -30 0.5\n  0 0\n  40 -1\n";
        let text = prr("  units.len.f = 1000.", rows).replace("type = 0", "type = 1");
        let e = parse_profile(&text, "fold.prw", None, &ReadOptions::default()).unwrap_err();
        assert_err(&e, "fold.prw", Some(13), "not single-valued over the tread");
    }
}
