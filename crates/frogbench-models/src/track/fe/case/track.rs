//! Building the track model from its case-file form: plain sleepers, the crossing's
//! per-sleeper values, rail sections by sleeper, values checked under their data names.

use super::super::model::{Kelvin, RailSection, RailZone, Support, TrackModel, MAX_ELEMENTS};
use super::super::FeError;
use super::spec::{SupportSpec, TrackSpec};

/// Physical ranges of the case file's track values by data name (the last part of the key,
/// without an index), in the name's unit. Far wider than any track (the reference case of
/// Paper B sits well inside): rail steel E = 200-210 GPa, G = 80 GPa, 7 850 kg/m^3; rail
/// sections of 50-80 cm^2 and 1 000-4 000 cm^4, crossing noses up to some 400 cm^2 and
/// 1e4 cm^4 (Paper B Figure B-5: 383 cm^2, 9 227 cm^4); Timoshenko shear coefficients
/// 0.3-0.5; sleepers 0.5-0.75 m apart of 100-300 kg per rail seat on 0.3-0.6 m^2; pads of
/// 20-3 000 MN/m (Table 6.2: 3 032) and 0-200 kN s/m; ballast and under-sleeper pad moduli of
/// 10-500 MN/m^3 (Esveld, Modern Railway Track, 2001, ch. 6; docs/parameters.md). A value
/// outside would not be a track, and can overflow the model.
const TRACK_RANGES: [(&str, f64, f64); 17] = [
    ("youngs_modulus_gpa", 50.0, 400.0),
    ("shear_modulus_gpa", 20.0, 200.0),
    ("density_kg_per_m3", 1000.0, 20_000.0),
    ("area_cm2", 1.0, 2000.0),
    ("rail_area_cm2", 1.0, 2000.0),
    ("inertia_cm4", 10.0, 1e5),
    ("rail_inertia_cm4", 10.0, 1e5),
    ("shear_coefficient", 0.05, 1.0),
    ("spacing_m", 0.2, 2.0),
    ("pad_stiffness_mn_per_m", 0.1, 1e5),
    ("pad_damping_kns_per_m", 0.0, 1e5),
    ("sleeper_mass_kg", 10.0, 5000.0),
    ("support_area_m2", 0.01, 10.0),
    ("ballast_modulus_mn_per_m3", 0.1, 1e5),
    ("ballast_damping_kns_per_m3", 0.0, 1e6),
    ("ballast_mass_kg", 0.0, 1e4),
    ("usp_modulus_mn_per_m3", 0.0, 1e5),
];

/// The most crossing sleepers of a case (a whole turnout has some 100 bearers; Paper B's
/// crossing 11).
pub(super) const MAX_CROSSING_SLEEPERS: usize = 1000;

/// `v` when it lies in the physical range of its data name ([`TRACK_RANGES`]; the name of
/// `field` without the tables and index), else an error naming `field`. Names without a
/// range (under-sleeper pad damping) must be finite and positive, or >= 0 with `allow_zero`.
pub fn check(field: &str, v: f64, allow_zero: bool) -> Result<f64, FeError> {
    let name = field.rsplit('.').next().unwrap_or(field);
    let name = name.split('[').next().unwrap_or(name);
    let range = TRACK_RANGES.iter().find(|(n, _, _)| *n == name);
    Ok(match range {
        Some(&(_, lo, hi)) => crate::check::in_range(field, v, lo, hi).map(|()| v)?,
        None if allow_zero => crate::check::non_negative(field, v).map(|()| v)?,
        None => crate::check::positive(field, v).map(|()| v)?,
    })
}

/// A support at `x` from per-support values in data units: `get(name)` gives a per-sleeper
/// override and its field name, else the plain value is used.
type Lookup<'a> = &'a dyn Fn(&str) -> Option<(String, f64)>;

fn support(get: Lookup<'_>, base: &SupportSpec, x: f64) -> Result<Support, FeError> {
    let val = |name: &str, plain: f64, zero: bool| -> Result<f64, FeError> {
        let (f, v) = get(name).unwrap_or((format!("track.plain_support.{name}"), plain));
        check(&f, v, zero)
    };
    let area = val("support_area_m2", base.support_area_m2, false)?;
    let usp_mod = val("usp_modulus_mn_per_m3", base.usp_modulus_mn_per_m3, true)?;
    let usp_damp = val("usp_damping_kns_per_m3", base.usp_damping_kns_per_m3, true)?;
    Ok(Support {
        x,
        pad: Kelvin {
            stiffness: val("pad_stiffness_mn_per_m", base.pad_stiffness_mn_per_m, false)? * 1e6,
            damping: val("pad_damping_kns_per_m", base.pad_damping_kns_per_m, true)? * 1e3,
        },
        sleeper_mass: val("sleeper_mass_kg", base.sleeper_mass_kg, false)?,
        usp: (usp_mod > 0.0).then_some(Kelvin {
            stiffness: usp_mod * 1e6 * area,
            damping: usp_damp * 1e3 * area,
        }),
        ballast: Kelvin {
            stiffness: val(
                "ballast_modulus_mn_per_m3",
                base.ballast_modulus_mn_per_m3,
                false,
            )? * 1e6
                * area,
            damping: val(
                "ballast_damping_kns_per_m3",
                base.ballast_damping_kns_per_m3,
                true,
            )? * 1e3
                * area,
        },
        ballast_mass: val("ballast_mass_kg", base.ballast_mass_kg, true)?,
        area,
    })
}

pub(super) fn build_track(t: &TrackSpec) -> Result<TrackModel, FeError> {
    let r = &t.rail;
    let rail = RailSection {
        youngs_modulus: check("track.rail.youngs_modulus_gpa", r.youngs_modulus_gpa, false)? * 1e9,
        shear_modulus: check("track.rail.shear_modulus_gpa", r.shear_modulus_gpa, false)? * 1e9,
        density: check("track.rail.density_kg_per_m3", r.density_kg_per_m3, false)?,
        area: check("track.rail.area_cm2", r.area_cm2, false)? * 1e-4,
        inertia: check("track.rail.inertia_cm4", r.inertia_cm4, false)? * 1e-8,
        shear_coefficient: check("track.rail.shear_coefficient", r.shear_coefficient, false)?,
    };
    let ps = &t.plain_support;
    let a = check("track.plain_support.spacing_m", ps.spacing_m, false)?;
    let x_limit = crate::check::X_LIMIT_M;
    crate::check::in_range("track.x_start_m", t.x_start_m, -x_limit, x_limit)?;
    crate::check::in_range("track.x_end_m", t.x_end_m, -x_limit, x_limit)?;
    let length = t.x_end_m - t.x_start_m;
    if !(length.is_finite() && length > 0.0) {
        return Err(FeError::invalid(
            "track.x_end_m",
            "must be larger than x_start_m",
        ));
    }
    if length / a > MAX_ELEMENTS as f64 {
        return Err(FeError::invalid(
            "track.plain_support.spacing_m",
            "too many sleepers",
        ));
    }
    let none = |_: &str| None;
    let mut supports = Vec::new();
    let mut zones = Vec::new();
    let mut crossing_zone = None;
    if let Some(c) = &t.crossing {
        let cs = check(
            "track.crossing.sleeper_spacing_m",
            c.sleeper_spacing_m,
            false,
        )?;
        let n = c.sleepers;
        if n > MAX_CROSSING_SLEEPERS {
            return Err(FeError::invalid(
                "track.crossing.sleepers",
                format!("expected at most {MAX_CROSSING_SLEEPERS}, found {n}"),
            ));
        }
        let last = c.first_sleeper_x_m + n.saturating_sub(1) as f64 * cs;
        if n == 0 || !(c.first_sleeper_x_m >= t.x_start_m && last <= t.x_end_m) {
            return Err(FeError::invalid(
                "track.crossing.sleepers",
                "at least 1, and all crossing sleepers on the rail",
            ));
        }
        let arrays: [(&str, &Option<Vec<f64>>); 11] = [
            ("rail_area_cm2", &c.rail_area_cm2),
            ("rail_inertia_cm4", &c.rail_inertia_cm4),
            ("pad_stiffness_mn_per_m", &c.pad_stiffness_mn_per_m),
            ("pad_damping_kns_per_m", &c.pad_damping_kns_per_m),
            ("sleeper_mass_kg", &c.sleeper_mass_kg),
            ("support_area_m2", &c.support_area_m2),
            ("ballast_modulus_mn_per_m3", &c.ballast_modulus_mn_per_m3),
            ("ballast_damping_kns_per_m3", &c.ballast_damping_kns_per_m3),
            ("ballast_mass_kg", &c.ballast_mass_kg),
            ("usp_modulus_mn_per_m3", &c.usp_modulus_mn_per_m3),
            ("usp_damping_kns_per_m3", &c.usp_damping_kns_per_m3),
        ];
        for (name, arr) in &arrays {
            if let Some(v) = arr {
                if v.len() != n {
                    return Err(FeError::invalid(
                        format!("track.crossing.{name}"),
                        format!("has {} values but the crossing has {n} sleepers", v.len()),
                    ));
                }
            }
        }
        let x0 = c.first_sleeper_x_m;
        for k in 0..n {
            let x = x0 + k as f64 * cs;
            let get = |name: &str| {
                arrays
                    .iter()
                    .find(|(nm, _)| *nm == name)
                    .and_then(|(_, a)| a.as_ref())
                    .map(|a| (format!("track.crossing.{name}[{k}]"), a[k]))
            };
            supports.push(support(&get, ps, x)?);
            let mut sec = rail;
            if let Some(v) = &c.rail_area_cm2 {
                sec.area =
                    check(&format!("track.crossing.rail_area_cm2[{k}]"), v[k], false)? * 1e-4;
            }
            if let Some(v) = &c.rail_inertia_cm4 {
                sec.inertia = check(
                    &format!("track.crossing.rail_inertia_cm4[{k}]"),
                    v[k],
                    false,
                )? * 1e-8;
            }
            if sec != rail {
                zones.push(RailZone {
                    x_from: x - 0.5 * cs,
                    x_to: x + 0.5 * cs,
                    section: sec,
                });
            }
        }
        let last = x0 + (n - 1) as f64 * cs;
        crossing_zone = Some((x0 - 0.5 * cs, last + 0.5 * cs));
        // Plain sleepers outward from the crossing.
        let mut x = x0 - a;
        let mut before = Vec::new();
        while x >= t.x_start_m + 0.5 * a - 1e-9 {
            before.push(support(&none, ps, x)?);
            x -= a;
        }
        before.reverse();
        supports.splice(0..0, before);
        let mut x = last + a;
        while x <= t.x_end_m - 0.5 * a + 1e-9 {
            supports.push(support(&none, ps, x)?);
            x += a;
        }
    } else {
        let mut x = t.x_start_m + 0.5 * a;
        while x <= t.x_end_m - 0.5 * a + 1e-9 {
            supports.push(support(&none, ps, x)?);
            x += a;
        }
    }
    let model = TrackModel {
        x_start: t.x_start_m,
        x_end: t.x_end_m,
        element_length: t.element_length_m,
        far_element_length: t.far_element_length_m,
        beam: t.beam_theory,
        rail,
        rail_zones: zones,
        supports,
        crossing_zone,
    };
    model.validate()?;
    Ok(model)
}
