//! The physical ranges of the vehicle, track and FE case data files: a value outside
//! is refused naming the file, the line and the key, the number printed short.

use crate::track::moving::{TrackData, DEFAULT_TRACK_NAME, DEFAULT_TRACK_TOML};
use crate::vehicle::{VehicleData, BUILTIN_VEHICLES};

fn vehicle_error(from: &str, to: &str) -> String {
    let text = BUILTIN_VEHICLES[0].1.replacen(from, to, 1);
    assert_ne!(text, BUILTIN_VEHICLES[0].1, "{from} not in the file");
    VehicleData::parse(&text, "v.toml").unwrap_err().to_string()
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
        VehicleData::parse(text, name).unwrap();
    }
}

#[test]
fn track_files_refuse_sleeper_spacing_and_rail_values_out_of_range() {
    let err = |from: &str, to: &str| {
        let text = DEFAULT_TRACK_TOML.replacen(from, to, 1);
        assert_ne!(text, DEFAULT_TRACK_TOML, "{from} not in the file");
        TrackData::parse(&text, "t.toml").unwrap_err().to_string()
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
    TrackData::parse(DEFAULT_TRACK_TOML, DEFAULT_TRACK_NAME).unwrap();
}
