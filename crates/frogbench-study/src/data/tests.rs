//! The data files: the built-in files read to the models' SI values; the physical ranges of
//! the vehicle, track and FE case files, where a value outside is refused naming the file,
//! the line and the key, the number printed short.

use super::file::DataFileError;
use super::track::{self, TrackError, DEFAULT_TRACK_NAME, DEFAULT_TRACK_TOML};
use super::vehicle::{self, VehicleError, BUILTIN_VEHICLES};
use crate::track::moving::ballasted_54e1;
use std::path::Path;

#[test]
fn builtin_vehicles_parse_with_their_static_loads() {
    // Manchester benchmark: about 54.5 kN (docs/parameters.md, computed); the VIRM-like
    // coach is loaded to the thesis' 89 kN (Papers D, E). Tolerance 0.1 kN.
    let m = vehicle::builtin("manchester").unwrap();
    assert!(
        (m.static_wheel_load() - 54.5e3).abs() < 100.0,
        "{}",
        m.static_wheel_load()
    );
    let v = vehicle::load("", Path::new(".")).unwrap();
    assert_eq!(v.name, "virm");
    assert!(
        (v.static_wheel_load() - 89e3).abs() < 100.0,
        "{}",
        v.static_wheel_load()
    );
}

#[test]
fn vehicle_files_convert_each_value_once_into_si() {
    // profiles/vehicles/virm.toml: primary vertical 2.106 MN/m and lateral damping 37.6 kN s/m
    // of the secondary stage; the masses and lengths are SI in the file already.
    let v = vehicle::builtin("virm").unwrap();
    assert_eq!(v.primary.stiffness[2], 2.106e6);
    assert_eq!(v.secondary.damping[1], 37.6e3);
    assert_eq!(v.wheelset.mass, 1813.0);
    assert_eq!(v.car_body.semi_bogie_distance, 9.5);
}

#[test]
fn bad_vehicle_values_and_files_name_the_key() {
    let (_, text) = BUILTIN_VEHICLES[0];
    let bad = text.replacen("mass_kg = 1813.0", "mass_kg = 0.0", 1);
    let e = vehicle::parse(&bad, "v.toml").unwrap_err().to_string();
    assert!(e.contains("wheelset.mass_kg"), "{e}");
    let typo = text.replacen("mass_kg = 1813.0", "mass = 1813.0", 1);
    assert!(vehicle::parse(&typo, "v.toml").is_err());
    assert!(matches!(
        vehicle::load("no/such.toml", Path::new(".")),
        Err(VehicleError::Data(DataFileError::Io { .. }))
    ));
}

#[test]
fn the_builtin_track_reads_to_the_models_si_track_bit_for_bit() {
    // The models' own tests run on `ballasted_54e1()`; it must be this file's reading.
    assert_eq!(track::builtin(), ballasted_54e1());
    assert_eq!(track::builtin().name, DEFAULT_TRACK_NAME);
}

#[test]
fn bad_track_values_and_files_name_the_key() {
    let bad = DEFAULT_TRACK_TOML.replacen("spacing_m = 0.6", "spacing_m = -0.6", 1);
    let e = track::parse(&bad, "t.toml").unwrap_err().to_string();
    assert!(e.contains("sleeper.spacing_m"), "{e}");
    let unknown = DEFAULT_TRACK_TOML.replacen("spacing_m = 0.6", "spacing = 0.6", 1);
    let e = track::parse(&unknown, "t.toml").unwrap_err().to_string();
    assert!(e.contains("spacing"), "{e}");
    let missing = track::load("no/such/track.toml", Path::new("."));
    assert!(matches!(missing, Err(TrackError::Io { .. })));
    let reversed = DEFAULT_TRACK_TOML.replacen("end_m = 2.0", "end_m = -4.0", 1);
    let e = track::parse(&reversed, "t.toml").unwrap_err().to_string();
    assert!(
        e.contains("check_rail.end_m") && e.contains("beyond start_m"),
        "{e}"
    );
}

fn vehicle_error(from: &str, to: &str) -> String {
    let text = BUILTIN_VEHICLES[0].1.replacen(from, to, 1);
    assert_ne!(text, BUILTIN_VEHICLES[0].1, "{from} not in the file");
    vehicle::parse(&text, "v.toml").unwrap_err().to_string()
}

#[test]
fn vehicle_files_refuse_masses_inertias_stiffnesses_dampings_and_lengths_out_of_range() {
    // Mass (a wheelset of 1000 t), with the line of the key.
    assert_eq!(
        vehicle_error("mass_kg = 1813.0", "mass_kg = 1.813e6"),
        "v.toml:13: wheelset.mass_kg = 1813000: expected 100..=10000"
    );
    // Inertia, stiffness, damping, length: each class names its key and line.
    let e = vehicle_error(
        "pitch_inertia_kg_m2 = 3.6997e6",
        "pitch_inertia_kg_m2 = 1e300",
    );
    assert!(e.contains("car_body.pitch_inertia_kg_m2 = 1e300"), "{e}");
    assert!(
        e.starts_with("v.toml:") && !e.starts_with("v.toml: "),
        "{e}"
    );
    let e = vehicle_error(
        "vertical_stiffness_mn_per_m = 2.106",
        "vertical_stiffness_mn_per_m = 2106000",
    );
    assert!(
        e.contains("primary.vertical_stiffness_mn_per_m = 2106000"),
        "{e}"
    );
    let e = vehicle_error(
        "lateral_damping_kns_per_m = 37.6",
        "lateral_damping_kns_per_m = -1",
    );
    assert!(
        e.contains("secondary.lateral_damping_kns_per_m = -1"),
        "{e}"
    );
    let e = vehicle_error("semi_bogie_distance_m = 9.5", "semi_bogie_distance_m = 950");
    assert!(
        e.contains("car_body.semi_bogie_distance_m = 950: expected 1..=15"),
        "{e}"
    );
    // Both built-in vehicles are inside.
    for (name, text) in BUILTIN_VEHICLES {
        vehicle::parse(text, name).unwrap();
    }
}

#[test]
fn track_files_refuse_sleeper_spacing_and_rail_values_out_of_range() {
    let err = |from: &str, to: &str| {
        let text = DEFAULT_TRACK_TOML.replacen(from, to, 1);
        assert_ne!(text, DEFAULT_TRACK_TOML, "{from} not in the file");
        track::parse(&text, "t.toml").unwrap_err().to_string()
    };
    assert_eq!(
        err("spacing_m = 0.6", "spacing_m = 0.006"),
        "t.toml:26: sleeper.spacing_m = 0.006: expected 0.2..=2"
    );
    let e = err("flangeway_mm = 41.0", "flangeway_mm = 4100");
    assert!(
        e.starts_with("t.toml:46: check_rail.flangeway_mm = 4100"),
        "{e}"
    );
    let e = err("mass_kg_per_m = 54.77", "mass_kg_per_m = 5e9");
    assert!(
        e.contains("t.toml:17: rail.mass_kg_per_m = 5000000000: expected 10..=500"),
        "{e}"
    );
    track::parse(DEFAULT_TRACK_TOML, DEFAULT_TRACK_NAME).unwrap();
}
