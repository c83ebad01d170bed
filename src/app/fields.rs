//! The editable fields of the workbench as data: key, label, unit, steps, and how to read and
//! write them on a session. Views list their fields from here; the help and the status line
//! name them by their session key.

use frogbench_study::design::NoseSection;
use frogbench_study::session::Session;

/// Which view a field belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldGroup {
    /// The nose design vector (depends on the nose type).
    Nose,
    /// Other crossing parameters (fixed heights, wing raise, flangeway).
    Crossing,
    /// Moving-track and vehicle settings.
    Track,
}

/// One editable number of a session.
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// The session key (as in the TOML file, e.g. `crossing.nose.h_mm`).
    pub key: &'static str,
    /// Short label shown in the tables.
    pub label: &'static str,
    /// Unit shown.
    pub unit: &'static str,
    /// Fine step (`+`/`-` keys).
    pub fine: f64,
    /// Coarse step (shifted keys).
    pub coarse: f64,
    /// Which view shows it.
    pub group: FieldGroup,
    /// Reads the value; `None` when the field does not apply to this session (e.g. a
    /// semi-axis of a B-spline nose).
    pub get: fn(&Session) -> Option<f64>,
    /// Writes the value (only called where `get` is `Some`).
    pub set: fn(&mut Session, f64),
}

/// Default gamma of the B-spline nose, degrees: atan(1/25) (docs of [`NoseSection`]).
pub fn default_gamma_deg() -> f64 {
    (1.0f64 / 25.0).atan().to_degrees()
}

macro_rules! nose_field {
    ($key:literal, $label:literal, $unit:literal, $fine:expr, $coarse:expr, $variant:ident, $f:ident) => {
        Field {
            key: $key,
            label: $label,
            unit: $unit,
            fine: $fine,
            coarse: $coarse,
            group: FieldGroup::Nose,
            get: |s| match s.crossing.nose {
                NoseSection::$variant { $f, .. } => Some($f),
                _ => None,
            },
            set: |s, v| {
                if let NoseSection::$variant { $f, .. } = &mut s.crossing.nose {
                    *$f = v;
                }
            },
        }
    };
}

macro_rules! plain_field {
    ($group:ident, $key:literal, $label:literal, $unit:literal, $fine:expr, $coarse:expr, $($path:ident).+) => {
        Field {
            key: $key,
            label: $label,
            unit: $unit,
            fine: $fine,
            coarse: $coarse,
            group: FieldGroup::$group,
            get: |s| Some(s.$($path).+),
            set: |s, v| s.$($path).+ = v,
        }
    };
}

macro_rules! optional_field {
    ($key:literal, $label:literal, $default:expr, $($path:ident).+) => {
        Field {
            key: $key,
            label: $label,
            unit: "mm",
            fine: 0.1,
            coarse: 1.0,
            group: FieldGroup::Crossing,
            get: |s| Some(s.$($path).+.unwrap_or($default)),
            set: |s, v| s.$($path).+ = Some(v),
        }
    };
}

/// Every editable field, in display order.
pub const FIELDS: &[Field] = &[
    nose_field!(
        "crossing.nose.h_mm",
        "h, height at III",
        "mm",
        0.1,
        1.0,
        BSpline,
        h_mm
    ),
    nose_field!(
        "crossing.nose.t_mm",
        "t, V minus III",
        "mm",
        0.1,
        1.0,
        BSpline,
        t_mm
    ),
    nose_field!(
        "crossing.nose.lambda",
        "lambda, P3 on PM",
        "",
        0.01,
        0.1,
        BSpline,
        lambda
    ),
    Field {
        key: "crossing.nose.gamma_deg",
        label: "gamma, P0-P2",
        unit: "deg",
        fine: 0.1,
        coarse: 1.0,
        group: FieldGroup::Nose,
        get: |s| match s.crossing.nose {
            NoseSection::BSpline { gamma_deg, .. } => {
                Some(gamma_deg.unwrap_or_else(default_gamma_deg))
            }
            _ => None,
        },
        set: |s, v| {
            if let NoseSection::BSpline { gamma_deg, .. } = &mut s.crossing.nose {
                *gamma_deg = Some(v);
            }
        },
    },
    nose_field!(
        "crossing.nose.a1_mm",
        "a1, lateral II",
        "mm",
        0.1,
        1.0,
        SemiEllipse,
        a1_mm
    ),
    nose_field!(
        "crossing.nose.b1_mm",
        "b1, vertical II",
        "mm",
        0.1,
        1.0,
        SemiEllipse,
        b1_mm
    ),
    nose_field!(
        "crossing.nose.a2_mm",
        "a2, lateral III",
        "mm",
        0.1,
        1.0,
        SemiEllipse,
        a2_mm
    ),
    nose_field!(
        "crossing.nose.b2_mm",
        "b2, vertical III",
        "mm",
        0.1,
        1.0,
        SemiEllipse,
        b2_mm
    ),
    optional_field!(
        "crossing.nose_height_mm.i",
        "nose height I",
        -14.0,
        crossing.nose_height_mm.i
    ),
    Field {
        key: "crossing.nose_height_mm.ii",
        label: "nose height II",
        unit: "mm",
        fine: 0.1,
        coarse: 1.0,
        group: FieldGroup::Crossing,
        // Set by b1 for a semi-elliptic nose.
        get: |s| match s.crossing.nose {
            NoseSection::BSpline { .. } => Some(s.crossing.nose_height_mm.ii.unwrap_or(4.0)),
            _ => None,
        },
        set: |s, v| s.crossing.nose_height_mm.ii = Some(v),
    },
    plain_field!(
        Crossing,
        "crossing.flangeway_mm",
        "flangeway",
        "mm",
        0.5,
        2.0,
        crossing.flangeway_mm
    ),
    optional_field!(
        "crossing.wing_raise_mm.i",
        "wing raise I",
        0.0,
        crossing.wing_raise_mm.i
    ),
    optional_field!(
        "crossing.wing_raise_mm.ii",
        "wing raise II",
        0.0,
        crossing.wing_raise_mm.ii
    ),
    optional_field!(
        "crossing.wing_raise_mm.iii",
        "wing raise III",
        0.0,
        crossing.wing_raise_mm.iii
    ),
    optional_field!(
        "crossing.wing_raise_mm.v",
        "wing raise V",
        0.0,
        crossing.wing_raise_mm.v
    ),
    optional_field!(
        "crossing.wing_raise_mm.iv",
        "wing raise IV",
        0.0,
        crossing.wing_raise_mm.iv
    ),
    plain_field!(
        Track,
        "track.rail_pad_stiffness_mn_per_m",
        "pad stiffness",
        "MN/m",
        10.0,
        50.0,
        track.rail_pad_stiffness_mn_per_m
    ),
    plain_field!(
        Track,
        "track.rail_pad_damping_kns_per_m",
        "pad damping",
        "kNs/m",
        1.0,
        10.0,
        track.rail_pad_damping_kns_per_m
    ),
    plain_field!(
        Track,
        "track.ballast_stiffness_mn_per_m",
        "ballast stiffness",
        "MN/m",
        5.0,
        20.0,
        track.ballast_stiffness_mn_per_m
    ),
    plain_field!(
        Track,
        "track.ballast_damping_kns_per_m",
        "ballast damping",
        "kNs/m",
        1.0,
        10.0,
        track.ballast_damping_kns_per_m
    ),
    plain_field!(
        Track,
        "vehicle.static_wheel_load_kn",
        "static wheel load",
        "kN",
        1.0,
        10.0,
        vehicle.static_wheel_load_kn
    ),
];

/// The fields of `groups` that apply to `session`, in display order.
pub fn applicable(session: &Session, groups: &[FieldGroup]) -> Vec<&'static Field> {
    FIELDS
        .iter()
        .filter(|f| groups.contains(&f.group) && (f.get)(session).is_some())
        .collect()
}

/// The field with session key `key`.
pub fn by_key(key: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.key == key)
}

/// Formats a value for its field: more digits for dimensionless values.
pub fn format_value(f: &Field, v: f64) -> String {
    if f.unit.is_empty() {
        format!("{v:.3}")
    } else {
        format!("{v:.2}")
    }
}

/// The field an optimisation variable named `name` stands for: the session key itself
/// (`crossing.nose.h_mm`), or for the nose design vector the thesis' short name, which is the
/// key's last part without its unit (`h`, `t`, `lambda`, `gamma`, `a1`, `b1`, `a2`, `b2`) or
/// with it (`h_mm`, `gamma_deg`).
pub fn by_variable_name(name: &str) -> Option<&'static Field> {
    by_key(name).or_else(|| {
        FIELDS
            .iter()
            .filter(|f| f.group == FieldGroup::Nose)
            .find(|f| {
                let last = f.key.rsplit('.').next().unwrap_or(f.key);
                let short = last
                    .strip_suffix("_mm")
                    .or_else(|| last.strip_suffix("_deg"))
                    .unwrap_or(last);
                name == last || name == short
            })
    })
}
