//! Building the track model from its case-file form: plain sleepers, the crossing's
//! per-sleeper values, rail sections by sleeper, values checked under their data names.

use super::spec::{SupportSpec, TrackSpec};
use crate::track::fe::model::MAX_ELEMENTS;
use crate::track::fe::{FeError, Kelvin, RailSection, RailZone, Support, TrackModel};
use crate::units::{from_gpa, from_kn_s_per_m3, from_mn_per_m3};

/// The most crossing sleepers of a case (a whole turnout has some 100 bearers; Paper B's
/// crossing 11).
pub(super) const MAX_CROSSING_SLEEPERS: usize = 1000;

/// `v` when it lies in the physical range of its data name (the range table's FE case
/// ranges, [`crate::ranges`]; the name of `field` without the tables and index),
/// else an error naming `field`. Names without a range must be finite and positive, or >= 0
/// with `allow_zero`.
pub fn check(field: &str, v: f64, allow_zero: bool) -> Result<f64, FeError> {
    let name = field.rsplit('.').next().unwrap_or(field);
    let name = name.split('[').next().unwrap_or(name);
    Ok(
        match crate::ranges::find(crate::ranges::Scope::FeCase, name) {
            Some(r) => r.check_as(field, v)?,
            None if allow_zero => crate::check::non_negative(field, v).map(|()| v)?,
            None => crate::check::positive(field, v).map(|()| v)?,
        },
    )
}

/// `v` of the case file's key `key` checked against its range in the range table.
pub(super) fn ranged(key: &str, v: f64) -> Result<f64, FeError> {
    Ok(crate::ranges::check(crate::ranges::Scope::FeCase, key, v)?)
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
        pad: Kelvin::from_mn_per_m(
            val("pad_stiffness_mn_per_m", base.pad_stiffness_mn_per_m, false)?,
            val("pad_damping_kns_per_m", base.pad_damping_kns_per_m, true)?,
        ),
        sleeper_mass: val("sleeper_mass_kg", base.sleeper_mass_kg, false)?,
        usp: (usp_mod > 0.0).then_some(Kelvin {
            stiffness: from_mn_per_m3(usp_mod) * area,
            damping: from_kn_s_per_m3(usp_damp) * area,
        }),
        ballast: Kelvin {
            stiffness: from_mn_per_m3(val(
                "ballast_modulus_mn_per_m3",
                base.ballast_modulus_mn_per_m3,
                false,
            )?) * area,
            damping: from_kn_s_per_m3(val(
                "ballast_damping_kns_per_m3",
                base.ballast_damping_kns_per_m3,
                true,
            )?) * area,
        },
        ballast_mass: val("ballast_mass_kg", base.ballast_mass_kg, true)?,
        area,
    })
}

pub(super) fn build_track(t: &TrackSpec) -> Result<TrackModel, FeError> {
    let r = &t.rail;
    let rail = RailSection {
        youngs_modulus: from_gpa(check(
            "track.rail.youngs_modulus_gpa",
            r.youngs_modulus_gpa,
            false,
        )?),
        shear_modulus: from_gpa(check(
            "track.rail.shear_modulus_gpa",
            r.shear_modulus_gpa,
            false,
        )?),
        density: check("track.rail.density_kg_per_m3", r.density_kg_per_m3, false)?,
        area: check("track.rail.area_cm2", r.area_cm2, false)? * 1e-4,
        inertia: check("track.rail.inertia_cm4", r.inertia_cm4, false)? * 1e-8,
        shear_coefficient: check("track.rail.shear_coefficient", r.shear_coefficient, false)?,
    };
    let ps = &t.plain_support;
    let a = check("track.plain_support.spacing_m", ps.spacing_m, false)?;
    ranged("track.x_start_m", t.x_start_m)?;
    ranged("track.x_end_m", t.x_end_m)?;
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
