//! The one table of the physical ranges of every numeric input: the session's keys, the FE
//! case file's keys and the command line's flags, each with its lowest and highest accepted
//! value (in the unit its name carries), whether the bounds themselves are accepted, and why.
//! Readers, the workbench's field bounds and the command line look their bounds up here; the
//! checks of combinations (a span `from < to`, a step dividing a period) stay with their
//! readers.
//!
//! The ranges are far wider than any real railway and narrow enough that no accepted value
//! asks for unbounded memory or time, overflows a conversion, or gives a result that is not a
//! number.

use crate::check::{show, RangeError, X_LIMIT_M};

/// Where a value comes from: the scope its key is named in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// A key of the study's input files (the session format: `run.speed_kmh`), also a
    /// workbench field.
    Study,
    /// An FE case file's key (`limits.ur_mm`; track values by their data name, the last part
    /// of the key without its index: `pad_stiffness_mn_per_m`).
    FeCase,
    /// A flag of the command named (`contact at`): the key is the flag (`--mu`).
    Flag(&'static str),
}

/// The accepted values of one quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Where the key is named.
    pub scope: Scope,
    /// The key or flag, its unit in its name (`run.speed_kmh`, `--load-kn`); a key ending in
    /// `.*` covers every key under it.
    pub key: &'static str,
    /// Lowest value, in the key's unit.
    pub lower: f64,
    /// Highest value, in the key's unit (`f64::INFINITY`: any finite number).
    pub upper: f64,
    /// The lower bound itself is refused.
    pub lower_open: bool,
    /// The display unit (the one the key's name carries; empty for a plain number).
    pub unit: &'static str,
}

const fn closed(
    scope: Scope,
    key: &'static str,
    lower: f64,
    upper: f64,
    unit: &'static str,
) -> Range {
    Range {
        scope,
        key,
        lower,
        upper,
        lower_open: false,
        unit,
    }
}

const fn open(
    scope: Scope,
    key: &'static str,
    lower: f64,
    upper: f64,
    unit: &'static str,
) -> Range {
    Range {
        scope,
        key,
        lower,
        upper,
        lower_open: true,
        unit,
    }
}

impl Range {
    /// Whether `v` is a finite number inside.
    pub fn contains(&self, v: f64) -> bool {
        let above = if self.lower_open {
            v > self.lower
        } else {
            v >= self.lower
        };
        v.is_finite() && above && v <= self.upper
    }

    /// What is expected, as the messages say it: `1..=600`, `a number in (0, 1]`, `a positive
    /// number`, `a number >= 0`.
    pub fn expected(&self) -> String {
        match (self.lower_open, self.upper == f64::INFINITY) {
            (true, true) if self.lower == 0.0 => "a positive number".to_string(),
            (false, true) if self.lower == 0.0 => "a number >= 0".to_string(),
            (true, true) => format!("a number > {}", show(self.lower)),
            (false, true) => format!("a number >= {}", show(self.lower)),
            (true, false) => format!("a number in ({}, {}]", show(self.lower), show(self.upper)),
            (false, false) => format!("{}..={}", show(self.lower), show(self.upper)),
        }
    }

    /// `Ok(v)` inside, else the error naming this range's key.
    pub fn check(&self, v: f64) -> Result<f64, RangeError> {
        self.check_as(self.key, v)
    }

    /// `Ok(v)` inside, else the error naming `key` (an indexed key of this quantity, e.g.
    /// `track.crossing.pad_stiffness_mn_per_m[3]`).
    pub fn check_as(&self, key: &str, v: f64) -> Result<f64, RangeError> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(RangeError {
                key: key.to_string(),
                value: v,
                expected: self.expected(),
            })
        }
    }
}

/// The range of `key` in `scope` (an exact key, else the longest `prefix.*` covering it).
pub fn find(scope: Scope, key: &str) -> Option<&'static Range> {
    let exact = RANGES.iter().find(|r| r.scope == scope && r.key == key);
    exact.or_else(|| {
        RANGES
            .iter()
            .filter(|r| r.scope == scope)
            .filter(|r| {
                r.key
                    .strip_suffix('*')
                    .is_some_and(|p| key.starts_with(p) && key.len() > p.len())
            })
            .max_by_key(|r| r.key.len())
    })
}

/// Checks `value` of session or case key `key` in `scope`; a key without a range is a
/// programming error reported as a refusal naming it.
pub fn check(scope: Scope, key: &str, value: f64) -> Result<f64, RangeError> {
    match find(scope, key) {
        Some(r) => r.check_as(key, value),
        None => Err(RangeError {
            key: key.to_string(),
            value,
            expected: "a key of the range table".to_string(),
        }),
    }
}

/// Checks the value of flag `flag` of `command` (`contact at`, `--mu`), naming the flag.
pub fn check_flag(command: &'static str, flag: &str, value: f64) -> Result<f64, RangeError> {
    let r = RANGES
        .iter()
        .find(|r| matches!(r.scope, Scope::Flag(c) if c == command) && r.key == flag);
    match r {
        Some(r) => r.check(value),
        None => check(Scope::Flag(command), flag, value),
    }
}

/// The range of crossing design key `key` as the design file names it (`nose.h_mm`,
/// `nose_height_mm.i`; the table's key is `crossing.` and `key`).
pub fn crossing(key: &str) -> Option<&'static Range> {
    find(Scope::Study, &format!("crossing.{key}"))
}

/// The bounds `(lower, upper)` of crossing design key `key` ([`crossing`]); a key without a
/// row accepts nothing (`NaN` bounds refuse every value).
pub fn crossing_bounds(key: &str) -> (f64, f64) {
    crossing(key).map_or((f64::NAN, f64::NAN), |r| (r.lower, r.upper))
}

/// Checks count `value` of integer flag `flag` of `command` (`campaign run`, `--jobs`),
/// naming the flag and its range; the count is compared exactly (every bound of a count is
/// a whole number well below 2^53).
pub fn check_count(command: &'static str, flag: &str, value: u64) -> Result<u64, RangeError> {
    check_flag(command, flag, value as f64).map(|_| value)
}

/// The most array tasks of one Slurm submission (Slurm's default `MaxArraySize` is 1001).
pub const SLURM_MAX_TASKS: usize = 1000;

/// The largest |x| of a table row of an FE case (VDBWN, a wheel's height), mm: [`X_LIMIT_M`].
const X_LIMIT_MM: f64 = X_LIMIT_M * 1e3;

use Scope::{FeCase as Fe, Flag, Study as Ses};

/// Every range. Sources and reasons in the comments of each group.
pub const RANGES: &[Range] = &[
    // --- Study keys: vehicle, track and run. Gauges 600-1676 mm, wheel loads up to ~170 kN,
    // speeds up to ~400 km/h; pads 20-3 000 MN/m (thesis Table 6.2).
    closed(Ses, "vehicle.static_wheel_load_kn", 1.0, 500.0, "kN"),
    closed(Ses, "vehicle.wheel_radius_mm", 100.0, 1000.0, "mm"),
    closed(Ses, "vehicle.flange_back_distance_mm", 400.0, 2000.0, "mm"),
    closed(Ses, "track.rail_pad_stiffness_mn_per_m", 0.1, 1e5, "MN/m"),
    closed(Ses, "track.ballast_stiffness_mn_per_m", 0.1, 1e5, "MN/m"),
    closed(Ses, "track.rail_pad_damping_kns_per_m", 0.0, 1e5, "kN s/m"),
    closed(Ses, "track.ballast_damping_kns_per_m", 0.0, 1e5, "kN s/m"),
    closed(Ses, "track.gauge_mm", 500.0, 2000.0, "mm"),
    closed(Ses, "run.speed_kmh", 1.0, 600.0, "km/h"),
    closed(Ses, "run.x_start_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    closed(Ses, "run.x_end_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    closed(Ses, "run.output_rate_hz", 10.0, 1e6, "Hz"),
    closed(Ses, "run.lowpass_hz", 0.1, 5e5, "Hz"),
    closed(Ses, "run.friction", 0.0, 1.0, ""),
    // User irregularities: EN 13848-5's immediate-action limits of the longitudinal level and
    // alignment (D1, 3-25 m) are some 20-35 mm; beyond 50 mm a wheel leaves the rail. The
    // wavelength bands of EN 13848-1 reach from D1 (3-25 m) to D3 (70-200 m); 0.01 m covers
    // corrugation, 1000 m is the longest passage.
    closed(Ses, "run.irregularities.amplitude_mm", -50.0, 50.0, "mm"),
    closed(Ses, "run.irregularities.wavelength_m", 0.01, 1000.0, "m"),
    // Numerics: a contact table finer than 0.5 mm costs memory for no accuracy, coarser than
    // 50 mm misses the nose; FASTSIM grids below 4 are not a distribution, above 100 cost
    // minutes.
    closed(Ses, "run.numerics.table_step_mm", 0.5, 50.0, "mm"),
    closed(Ses, "run.numerics.fastsim_grid", 4.0, 100.0, ""),
    // The crossing's fields in the workbench: the nose design vector's side limits (thesis
    // Table 4.1 / Paper E Table 2 for h, t, lambda; Paper C for the semi-ellipse's axes), the
    // flangeway of real crossings (35-45 mm, within 20-80 mm), the nose height and wing raise
    // corrections a grinding or welding repair can make.
    closed(Ses, "crossing.nose.h_mm", 5.0, 14.0, "mm"),
    closed(Ses, "crossing.nose.t_mm", 0.0, 6.0, "mm"),
    closed(Ses, "crossing.nose.lambda", -0.2, 1.0, ""),
    closed(Ses, "crossing.nose.gamma_deg", 0.0, 10.0, "deg"),
    closed(Ses, "crossing.nose.a1_mm", 2.0, 13.0, "mm"),
    closed(Ses, "crossing.nose.a2_mm", 2.0, 18.0, "mm"),
    closed(Ses, "crossing.nose.b1_mm", 2.0, 14.0, "mm"),
    closed(Ses, "crossing.nose.b2_mm", 2.0, 14.0, "mm"),
    closed(Ses, "crossing.nose_height_mm.i", -20.0, 0.0, "mm"),
    // Section IV is where the nose reaches the rail's full height: 14 mm above the gauge line
    // (thesis Figure 4.3), a fixed value.
    closed(Ses, "crossing.nose_height_mm.iv", 14.0, 14.0, "mm"),
    closed(Ses, "crossing.nose_height_mm.*", -20.0, 20.0, "mm"),
    closed(Ses, "crossing.wing_raise_mm.*", -5.0, 5.0, "mm"),
    closed(Ses, "crossing.flangeway_mm", 20.0, 80.0, "mm"),
    // The crossing's construction: angles 1:5 to 1:30 (the common 1:9 to 1:15 and the
    // high-speed 1:18 to 1:29), rail inclinations 1:10 to 1:100 (0 = upright, unchecked),
    // a knuckle 0.1-5 m before TP, control sections 1 mm-5 m after it, profiles every
    // 5-100 mm (Paper D Table D-1: 15 mm). A B-spline's inclination of P0-P2 beyond 45 deg
    // is no nose at all: the bound of a buildable design, wider than the side limit above.
    closed(Ses, "crossing.alpha", 5.0, 30.0, ""),
    closed(Ses, "crossing.inclination_one_in", 10.0, 100.0, "1:n"),
    closed(Ses, "crossing.knuckle_mm", -5000.0, -100.0, "mm"),
    closed(Ses, "crossing.control_x_mm.*", 1.0, 5000.0, "mm"),
    closed(Ses, "crossing.profile_spacing_mm", 5.0, 100.0, "mm"),
    closed(Ses, "crossing.buildable.nose.gamma_deg", -45.0, 45.0, "deg"),
    // --- FE case file, track values by data name. Rail steel E = 200-210 GPa, G = 80 GPa,
    // 7 850 kg/m^3; rail sections of 50-80 cm^2 and 1 000-4 000 cm^4, crossing noses up to
    // some 400 cm^2 and 1e4 cm^4 (Paper B Figure B-5: 383 cm^2, 9 227 cm^4); Timoshenko shear
    // coefficients 0.3-0.5; sleepers 0.5-0.75 m apart of 100-300 kg per rail seat on
    // 0.3-0.6 m^2; pads of 20-3 000 MN/m (Table 6.2: 3 032) and 0-200 kN s/m; ballast and
    // under-sleeper pad moduli of 10-500 MN/m^3 (Esveld, Modern Railway Track, 2001, ch. 6;
    // docs/parameters.md). A value outside would not be a track, and can overflow the model.
    closed(Fe, "youngs_modulus_gpa", 50.0, 400.0, "GPa"),
    closed(Fe, "shear_modulus_gpa", 20.0, 200.0, "GPa"),
    closed(Fe, "density_kg_per_m3", 1000.0, 20_000.0, "kg/m3"),
    closed(Fe, "area_cm2", 1.0, 2000.0, "cm2"),
    closed(Fe, "rail_area_cm2", 1.0, 2000.0, "cm2"),
    closed(Fe, "inertia_cm4", 10.0, 1e5, "cm4"),
    closed(Fe, "rail_inertia_cm4", 10.0, 1e5, "cm4"),
    closed(Fe, "shear_coefficient", 0.05, 1.0, ""),
    closed(Fe, "spacing_m", 0.2, 2.0, "m"),
    closed(Fe, "sleeper_spacing_m", 0.2, 2.0, "m"),
    closed(Fe, "pad_stiffness_mn_per_m", 0.1, 1e5, "MN/m"),
    closed(Fe, "pad_damping_kns_per_m", 0.0, 1e5, "kN s/m"),
    closed(Fe, "sleeper_mass_kg", 10.0, 5000.0, "kg"),
    closed(Fe, "support_area_m2", 0.01, 10.0, "m2"),
    closed(Fe, "ballast_modulus_mn_per_m3", 0.1, 1e5, "MN/m3"),
    closed(Fe, "ballast_damping_kns_per_m3", 0.0, 1e6, "kN s/m3"),
    closed(Fe, "ballast_mass_kg", 0.0, 1e4, "kg"),
    closed(Fe, "usp_modulus_mn_per_m3", 0.0, 1e5, "MN/m3"),
    // Under-sleeper pad damping: as the ballast's (some 50 kN s/m^3 for a USP).
    closed(Fe, "usp_damping_kns_per_m3", 0.0, 1e6, "kN s/m3"),
    // The rail's ends: a turnout is some 50 m long.
    closed(Fe, "track.x_start_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    closed(Fe, "track.x_end_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    // Response limits of `[limits]`. The reference case's (Paper B Table B-5 as inferred
    // there: Ur 2.0 mm, Usl 2.0 mm, Dp 1.4 mm, Mr 70 kN m, Shr 300 kN) sit a decade inside;
    // beyond the upper bounds a limit constrains nothing a track can do (a rail deflecting
    // 50 mm has left its fastenings; a rail's plastic moment is some 150 kN m for 54E1, a few
    // hundred for a nose block; its web shears off near 1 500 kN), below the lower ones no
    // track is feasible.
    closed(Fe, "limits.ur_mm", 0.01, 50.0, "mm"),
    closed(Fe, "limits.usl_mm", 0.01, 50.0, "mm"),
    closed(Fe, "limits.dp_mm", 0.01, 20.0, "mm"),
    closed(Fe, "limits.mr_knm", 0.1, 5000.0, "kN m"),
    closed(Fe, "limits.shr_kn", 1.0, 1e4, "kN"),
    // Speeds as a session's run.speed_kmh.
    closed(Fe, "run.speed_km_per_h", 1.0, 600.0, "km/h"),
    // The objective's weights: Paper B eq. 5 weighs the normalised forces by 0.80, 0.15 and
    // 0.05, summing to 1; a weight of 0 makes the objective blind to a force.
    open(Fe, "objective.*", 0.0, 1.0, ""),
    // The FE vehicle, as the vehicle data files: wheelsets of 0.1-10 t, bogies up to 50 t,
    // car bodies up to 500 t; suspensions up to 1e4 MN/m and 1e4 kN s/m; geometry of metres.
    // A Hertz constant is 9.3e10 N/m^1.5 for a 0.46 m wheel on a 0.3 m crown
    // (docs/parameters.md); wheels of 0.3-0.6 m on crowns of 0.01-1 m stay within a decade.
    closed(Fe, "vehicle.full.car_body_mass_kg", 1e3, 5e5, "kg"),
    closed(
        Fe,
        "vehicle.full.car_body_pitch_inertia_kg_m2",
        1e2,
        1e9,
        "kg m2",
    ),
    closed(Fe, "vehicle.full.bogie_mass_kg", 1e2, 5e4, "kg"),
    closed(
        Fe,
        "vehicle.full.bogie_pitch_inertia_kg_m2",
        1.0,
        1e6,
        "kg m2",
    ),
    closed(Fe, "vehicle.full.wheelset_mass_kg", 1e2, 1e4, "kg"),
    closed(Fe, "vehicle.full.bogie_half_distance_m", 1.0, 15.0, "m"),
    closed(Fe, "vehicle.full.half_wheelbase_m", 0.5, 2.5, "m"),
    closed(
        Fe,
        "vehicle.full.primary_stiffness_mn_per_m",
        0.01,
        1e4,
        "MN/m",
    ),
    closed(
        Fe,
        "vehicle.full.primary_damping_kns_per_m",
        0.0,
        1e4,
        "kN s/m",
    ),
    closed(
        Fe,
        "vehicle.full.secondary_stiffness_mn_per_m",
        0.01,
        1e4,
        "MN/m",
    ),
    closed(
        Fe,
        "vehicle.full.secondary_damping_kns_per_m",
        0.0,
        1e4,
        "kN s/m",
    ),
    closed(
        Fe,
        "vehicle.full.hertz_constant_n_per_m1p5",
        1e9,
        1e13,
        "N/m^1.5",
    ),
    closed(Fe, "vehicle.one_wheel.unsprung_mass_kg", 10.0, 1e4, "kg"),
    closed(Fe, "vehicle.one_wheel.static_load_kn", 1.0, 500.0, "kN"),
    closed(
        Fe,
        "vehicle.one_wheel.hertz_constant_n_per_m1p5",
        1e9,
        1e13,
        "N/m^1.5",
    ),
    // The trajectory tables' rows: x within the track's extent; a VDBWN or a wheel's height
    // over a crossing stays within the flange height (some 30 mm; the reference tables reach
    // 20 mm VDBWN and -2.9 mm of wheel height), so 100 mm is no crossing and would give forces
    // of thousands of kN.
    closed(Fe, "x_mm", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    closed(Fe, "vdbwn_mm", -100.0, 100.0, "mm"),
    closed(Fe, "z_mm", -100.0, 100.0, "mm"),
    // The trajectory's positions lie on the track; the wing rail's drop after the nose takes
    // over is a slope of some 1:100 (1:10 would be a step).
    closed(
        Fe,
        "trajectory.wing_drop_start_x_m",
        -X_LIMIT_M,
        X_LIMIT_M,
        "m",
    ),
    closed(Fe, "trajectory.wing_drop_slope", -0.1, 0.1, ""),
    // The moving average over a wheel's contact length (some 10-20 mm, Paper B); 0 is none,
    // and 1 m (the models' bound) would average fifty contact lengths.
    closed(Fe, "trajectory.smoothing_length_mm", 0.0, 1000.0, "mm"),
    closed(
        Fe,
        "trajectory.transition_start_x_m",
        -X_LIMIT_M,
        X_LIMIT_M,
        "m",
    ),
    closed(
        Fe,
        "trajectory.transition_end_x_m",
        -X_LIMIT_M,
        X_LIMIT_M,
        "m",
    ),
    // The trajectory's irregularities, as the session's: depths and amplitudes within 50 mm
    // (EN 13848-5, see above); a dip of 1 mm to 1000 m, a sine's wavelength of 0.01-1000 m.
    closed(Fe, "dip.centre_x_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    closed(Fe, "dip.length_m", 1e-3, X_LIMIT_M, "m"),
    closed(Fe, "dip.depth_mm", -50.0, 50.0, "mm"),
    closed(Fe, "sine.start_x_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    closed(Fe, "sine.end_x_m", -X_LIMIT_M, X_LIMIT_M, "m"),
    closed(Fe, "sine.wavelength_m", 0.01, 1000.0, "m"),
    closed(Fe, "sine.amplitude_mm", -50.0, 50.0, "mm"),
    // --- Command-line flags, each in its flag's unit.
    // `contact hertz`: radii' magnitudes of 1 mm (a sharp flange root) to 100 m (a straight
    // rail is `inf`); loads up to 10 MN; steels' E of 200-210 GPa within 1 GPa-10 TPa; a
    // Poisson ratio of 0-0.5 (the range of Kalker's tables).
    closed(Flag("contact hertz"), "radius_mm", 1.0, 1e5, "mm"),
    closed(Flag("contact hertz"), "--load-kn", 1e-3, 1e4, "kN"),
    closed(Flag("contact hertz"), "--young-gpa", 1.0, 1e4, "GPa"),
    closed(Flag("contact hertz"), "--poisson", 0.0, 0.5, ""),
    // `contact fastsim`: patches of 1 um-1 m; creepages of at most 1 (full slip); friction up
    // to 2 (sanded rails ~0.6).
    closed(Flag("contact fastsim"), "--a-mm", 1e-3, 1e3, "mm"),
    closed(Flag("contact fastsim"), "--b-mm", 1e-3, 1e3, "mm"),
    closed(Flag("contact fastsim"), "--load-kn", 1e-3, 1e4, "kN"),
    closed(Flag("contact fastsim"), "--xi", -1.0, 1.0, ""),
    closed(Flag("contact fastsim"), "--eta", -1.0, 1.0, ""),
    closed(Flag("contact fastsim"), "--phi-per-mm", -1.0, 1.0, "1/mm"),
    closed(Flag("contact fastsim"), "--mu", 0.0, 2.0, ""),
    closed(Flag("contact fastsim"), "--shear-gpa", 1.0, 1e4, "GPa"),
    closed(Flag("contact fastsim"), "--poisson", 0.0, 0.5, ""),
    closed(Flag("contact fastsim"), "--grid", 1.0, 200.0, ""),
    // `contact at`: x on the track; a lateral shift within the flangeway (50 mm); loads up to
    // 2 MN (some ten times a wheel's); approaches of at most 2 mm (a 50 kN Hertz contact
    // approaches some 0.1 mm); creepages and friction as `contact fastsim`'s, friction as
    // the session's run.friction it replaces.
    closed(Flag("contact at"), "--x-mm", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    closed(Flag("contact at"), "--lateral-mm", -50.0, 50.0, "mm"),
    open(Flag("contact at"), "--load-kn", 0.0, 2000.0, "kN"),
    open(Flag("contact at"), "--approach-mm", 0.0, 2.0, "mm"),
    closed(Flag("contact at"), "--xi", -1.0, 1.0, ""),
    closed(Flag("contact at"), "--eta", -1.0, 1.0, ""),
    closed(Flag("contact at"), "--phi-per-mm", -1.0, 1.0, "1/mm"),
    closed(Flag("contact at"), "--mu", 0.0, 1.0, ""),
    // `contact sweep`: positions on the track, shifts within the flangeway, an equivalent
    // conicity's amplitude of some 3 mm (EN 15302) within 0.01-50 mm.
    closed(Flag("contact sweep"), "--at", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    closed(Flag("contact sweep"), "--amplitude-mm", 0.01, 50.0, "mm"),
    closed(Flag("contact sweep"), "--fixed-shift-mm", -50.0, 50.0, "mm"),
    closed(Flag("contact sweep"), "--shift", -50.0, 50.0, "mm"),
    closed(
        Flag("contact sweep"),
        "--x-sweep",
        -X_LIMIT_MM,
        X_LIMIT_MM,
        "mm",
    ),
    // `track static`: a wheel load of a railway vehicle, at most 1000 kN (eight times a 25 t
    // axle's wheel), acting on the rail.
    open(Flag("track static"), "--load-kn", 0.0, 1000.0, "kN"),
    closed(Flag("track static"), "--x-m", -X_LIMIT_M, X_LIMIT_M, "m"),
    // `profile show`: a rail's inclination 1:20 or 1:40 (0 = vertical); 1:5 to 1:1000.
    closed(Flag("profile show"), "--inclination", 5.0, 1000.0, "1:n"),
    // `geometry`: positions on the track.
    closed(Flag("geometry"), "--at", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    closed(Flag("geometry"), "--sweep", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    // `grind`: positions on the track; a section step within a crossing's length (1 m), a
    // lateral grid finer than the rail head's radii (2 mm; the slices' point spacing is some
    // 0.1-1 mm), a compared depth and a tolerance of a grinding job (200 mm, 5 mm); beyond
    // them the volumes are nonsense (a 1e300 mm grid "finds" 2.5e299 mm3). The slices' x of
    // the theoretical point within 10 m of the files' x = 0; a datum offset within a rail's
    // head (200 mm).
    closed(Flag("grind"), "--from-mm", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    closed(Flag("grind"), "--to-mm", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
    closed(Flag("grind"), "--x-tp-mm", -1e4, 1e4, "mm"),
    closed(Flag("grind"), "--datum-offset-mm", -200.0, 200.0, "mm"),
    open(Flag("grind"), "--step-mm", 0.0, 1000.0, "mm"),
    open(Flag("grind"), "--dy-mm", 0.0, 2.0, "mm"),
    open(Flag("grind"), "--window-mm", 0.0, 200.0, "mm"),
    closed(Flag("grind"), "--tolerance-mm", 0.0, 5.0, "mm"),
    // Counts of work, each bounded so that no accepted count asks for unbounded time,
    // threads or memory. `optimise` (and `pareto`, which shares the search flags): up to 100
    // start points of up to 100 000 evaluations each (a passage takes about a second);
    // `pareto`: 2 to 101 weight pairs (0.01 apart); `campaign run`: 1 to 1 024 threads (the
    // most cores of one node; each thread costs a stack before any work); `campaign plan`:
    // up to 100 calibration runs; `bench`: 1 to 1 000 timed passages per configuration.
    closed(Flag("optimise"), "--starts", 1.0, 100.0, ""),
    closed(Flag("optimise"), "--max-evaluations", 2.0, 1e5, ""),
    closed(Flag("pareto"), "--steps", 2.0, 101.0, ""),
    closed(Flag("campaign run"), "--jobs", 1.0, 1024.0, ""),
    closed(Flag("campaign plan"), "--calibrate", 0.0, 100.0, ""),
    closed(Flag("bench"), "--runs", 1.0, 1000.0, ""),
    // Slurm job arrays (`campaign submit`, `optimise --executor slurm`): at most
    // [`SLURM_MAX_TASKS`] array tasks (Slurm's default `MaxArraySize` is 1001) of 1 to 1 024
    // CPUs each (the most cores of one node).
    closed(Flag("slurm"), "--tasks", 1.0, SLURM_MAX_TASKS as f64, ""),
    closed(Flag("slurm"), "--cpus-per-task", 1.0, 1024.0, ""),
    // `export`: template sections on the crossing; a slcs slice step of 1-20 mm (a reader of
    // the set refuses gaps wider than its slices can bridge).
    closed(Flag("export"), "--sections", -X_LIMIT_MM, X_LIMIT_MM, "mm"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_checks_its_bounds_and_names_the_key() {
        let r = find(Ses, "run.speed_kmh").unwrap();
        assert!(r.contains(1.0) && r.contains(600.0) && !r.contains(600.1));
        assert!(!r.contains(f64::NAN) && !r.contains(0.5));
        let e = r.check(1e300).unwrap_err();
        assert_eq!(
            e.to_string(),
            "run.speed_kmh: expected 1..=600, found 1e300"
        );
        let w = find(Fe, "objective.p1").unwrap();
        assert!(!w.contains(0.0) && w.contains(1.0));
        assert_eq!(w.expected(), "a number in (0, 1]");
        let e = check_flag("contact at", "--load-kn", -1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "--load-kn: expected a number in (0, 2000], found -1"
        );
        let e = check_count("campaign run", "--jobs", 100_000).unwrap_err();
        assert_eq!(e.to_string(), "--jobs: expected 1..=1024, found 100000");
        assert_eq!(check_count("campaign run", "--jobs", 1024), Ok(1024));
        assert!(check_count("campaign plan", "--calibrate", 0).is_ok());
        // `prefix.*` covers the keys under it; an exact key wins.
        assert_eq!(find(Ses, "crossing.nose_height_mm.i").unwrap().upper, 0.0);
        assert_eq!(find(Ses, "crossing.nose_height_mm.ii").unwrap().upper, 20.0);
        assert!(find(Ses, "crossing.nose_height_mm.").is_none());
        assert!(check(Ses, "no.such.key", 1.0).is_err());
    }

    #[test]
    fn every_range_is_a_non_empty_interval_with_a_unique_key() {
        for (i, r) in RANGES.iter().enumerate() {
            // A fixed value (a closed range of one point) is the only empty-width row.
            let fixed = r.lower == r.upper && !r.lower_open;
            assert!((r.lower < r.upper || fixed) && r.lower.is_finite(), "{r:?}");
            let twin = RANGES[..i]
                .iter()
                .any(|q| q.scope == r.scope && q.key == r.key);
            assert!(!twin, "{} twice", r.key);
        }
    }
}
