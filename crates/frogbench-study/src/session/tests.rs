use super::*;

fn with(replace: &str, by: &str) -> String {
    assert!(
        DEFAULT_TOML.contains(replace),
        "test setup: '{replace}' not in default"
    );
    DEFAULT_TOML.replacen(replace, by, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn embedded_default_is_valid_and_round_trips() {
    let s = Session::default_session();
    assert_eq!(s.schema, SCHEMA);
    assert_eq!(s.profiles.wheel.library.as_deref(), Some("S1002"));
    let again = Session::parse(&s.to_toml().unwrap(), "round trip").unwrap();
    assert_eq!(s, again);
}

#[test]
fn unknown_key_is_reported_with_path_and_line() {
    let text = with("speed_kmh = 140.0", "speeed_kmh = 140.0");
    let e = Session::parse(&text, "s.toml").unwrap_err();
    match &e {
        SessionError::Parse { key, line, why, .. } => {
            assert_eq!(key, "run.speeed_kmh");
            assert!(why.contains("speeed_kmh"), "{why}");
            assert_eq!(*line, line_of(&text, "speeed_kmh"));
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().starts_with("s.toml:"), "{e}");
}

#[test]
fn wrong_type_is_reported_with_path_and_line() {
    let text = with("friction = 0.4", "friction = \"high\"");
    let e = Session::parse(&text, "s.toml").unwrap_err();
    match &e {
        SessionError::Parse { key, line, .. } => {
            assert_eq!(key, "run.friction");
            assert_eq!(*line, line_of(&text, "friction = \"high\""));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn nested_unknown_key_in_the_crossing() {
    let text = with("h_mm = 9.0", "hh_mm = 9.0");
    let e = Session::parse(&text, "s.toml").unwrap_err().to_string();
    assert!(e.contains("crossing.nose") && e.contains("hh_mm"), "{e}");
}

#[test]
fn out_of_range_values_name_the_key() {
    let e = Session::parse(&with("speed_kmh = 140.0", "speed_kmh = -5.0"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("run.speed_kmh") && e.contains("-5"), "{e}");
    // Range errors carry the key's line (`file:line: key: why`), values printed short.
    let line = |key: &str| {
        1 + DEFAULT_TOML[..DEFAULT_TOML.find(key).unwrap()]
            .matches('\n')
            .count()
    };
    for (key, from, to, why) in [
        (
            "run.speed_kmh",
            "speed_kmh = 140.0",
            "0.0",
            "1..=600, found 0",
        ),
        (
            "run.numerics.table_step_mm",
            "table_step_mm = 5.0",
            "1e300",
            "0.5..=50, found 1e300",
        ),
    ] {
        let (name, _) = from.split_once(" = ").unwrap();
        let e = Session::parse(&with(from, &format!("{name} = {to}")), "s.toml").unwrap_err();
        let want = format!(
            "s.toml:{}: {key}: expected {why}",
            line(&format!("{name} ="))
        );
        assert_eq!(e.to_string(), want);
    }
    let e = Session::parse(&with("x_end_m = 30.0", "x_end_m = -20.0"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("run.x_end_m"), "{e}");
    let e = Session::parse(&with("lowpass_hz = 500.0", "lowpass_hz = 3000.0"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("run.lowpass_hz"), "{e}");
    let e = Session::parse(&with("model = \"wheelset\"", "model = \"tram\""), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("vehicle.model") && e.contains("tram"), "{e}");
    // The enums' serde errors list the allowed values, with the key and its line.
    let start = format!("s.toml:{}: vehicle.model: ", line("model = \"wheelset\""));
    assert!(e.starts_with(&start), "{e}");
    assert!(
        e.contains("expected one of `wheelset`, `bogie`, `vehicle`"),
        "{e}"
    );
    let text = with("# direction = \"vertical\"", "direction = \"up\"");
    let text = text.replacen(
        "# kind = \"dip\"",
        "[[run.irregularities]]\nkind = \"dip\"\nrail = \"both\"",
        1,
    );
    let e = Session::parse(&text, "s.toml").unwrap_err().to_string();
    assert!(
        e.contains("run.irregularities[0].direction")
            && e.contains("expected `lateral` or `vertical`"),
        "{e}"
    );
}

#[test]
fn crossing_design_out_of_bounds_names_the_variable() {
    let e = Session::parse(&with("h_mm = 9.0", "h_mm = 30.0"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("crossing") && e.contains("h_mm") && e.contains("30"),
        "{e}"
    );
}

#[test]
fn schema_and_profile_ref_checks() {
    let e = Session::parse(&with("schema = 1", "schema = 7"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("schema") && e.contains('7'), "{e}");
    let text = with(
        "wheel = { library = \"S1002\" }",
        "wheel = { library = \"S1002\", path = \"w.whl\" }",
    );
    let e = Session::parse(&text, "s.toml").unwrap_err().to_string();
    assert!(e.contains("profiles.wheel"), "{e}");
}

#[test]
fn toml_syntax_error_has_a_line() {
    let text = with("friction = 0.4", "friction = = 0.4");
    match Session::parse(&text, "s.toml").unwrap_err() {
        SessionError::Parse { line, .. } => assert_eq!(line, line_of(&text, "friction = =")),
        other => panic!("{other:?}"),
    }
}

#[test]
fn save_is_atomic_and_checksums_detect_changes() {
    let dir = std::env::temp_dir().join(format!("frogbench-session-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let wheel = dir.join("w.txt");
    std::fs::write(&wheel, "# kind: wheel\n-70 -9\n0 0\n50 2\n").unwrap();
    let mut s = Session::default_session();
    s.profiles.wheel = ProfileRef {
        library: None,
        path: Some("w.txt".into()),
        checksum: None,
        body: None,
        ..Default::default()
    };
    let path = dir.join("s.toml");
    s.save(&path).unwrap();
    let loaded = Session::load(&path).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    assert!(loaded.session.profiles.wheel.checksum.is_some());
    std::fs::write(&wheel, "# kind: wheel\n-70 -9\n0 0\n50 3\n").unwrap();
    let loaded = Session::load(&path).unwrap();
    assert_eq!(loaded.warnings.len(), 1);
    assert!(
        loaded.warnings[0].contains("changed"),
        "{:?}",
        loaded.warnings
    );
    // Only the session file remains: no temporary files left behind.
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn missing_file_is_an_io_error_naming_it() {
    let e = Session::load(Path::new("/no/such/session.toml")).unwrap_err();
    assert!(e.to_string().contains("/no/such/session.toml"));
}

#[test]
fn simulation_settings_are_checked_by_key() {
    for (from, to, key) in [
        ("frame = \"fixed\"", "frame = \"floating\"", "vehicle.frame"),
        (
            "fine_step_us = 50.0",
            "fine_step_us = 30.0",
            "run.numerics.fine_step_us",
        ),
        (
            "far_step_us = 200.0",
            "far_step_us = 0.0",
            "run.numerics.far_step_us",
        ),
        (
            "table_step_mm = 5.0",
            "table_step_mm = 100.0",
            "run.numerics.table_step_mm",
        ),
        (
            "fastsim_grid = 20",
            "fastsim_grid = 2",
            "run.numerics.fastsim_grid",
        ),
        (
            "fine_zone_m = [-1.0, 1.5]",
            "fine_zone_m = [1.5, -1.0]",
            "run.numerics.fine_zone_m",
        ),
        (
            "objective_weights = [0.5, 0.5]",
            "objective_weights = [0.0, 0.0]",
            "run.objective_weights",
        ),
        (
            "impact_zone_mm = [250.0, 650.0]",
            "impact_zone_mm = [650.0, 250.0]",
            "run.impact_zone_mm",
        ),
    ] {
        let e = Session::parse(&with(from, to), "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains(key), "{to}: {e}");
    }
    let e = Session::parse(&with("fastsim_grid = 20", "fastsim_grd = 20"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.numerics") && e.contains("fastsim_grd"),
        "{e}"
    );
}

#[test]
fn irregularities_round_trip() {
    let text = with(
        "[run.numerics]",
        "[[run.irregularities]]\nkind = \"sine\"\nrail = \"opposite\"\ndirection = \"lateral\"\n\
         start_m = -16.0\nend_m = -4.0\namplitude_mm = 5.0\nwavelength_m = 12.0\n\n[run.numerics]",
    );
    let s = Session::parse(&text, "s.toml").unwrap();
    assert_eq!(s.run.irregularities.len(), 1);
    assert_eq!(s.run.irregularities[0].rail, RailSide::Opposite);
    let again = Session::parse(&s.to_toml().unwrap(), "round trip").unwrap();
    assert_eq!(s, again);
}

#[test]
fn fe_sleeper_edits_round_trip_and_reject_unknown_keys() {
    let mut s = Session::default_session();
    s.track.fe_sleepers = vec![
        SleeperEdit {
            sleeper: 5,
            pad_stiffness_mn_per_m: Some(65.0),
            usp_modulus_mn_per_m3: None,
        },
        SleeperEdit {
            sleeper: 6,
            pad_stiffness_mn_per_m: None,
            usp_modulus_mn_per_m3: Some(150.0),
        },
    ];
    let text = s.to_toml().unwrap();
    assert!(text.contains("[[track.fe_sleepers]]"), "{text}");
    assert_eq!(Session::parse(&text, "round trip").unwrap(), s);
    let bad = text.replacen("sleeper = 5", "sleeper = 5\nstiffness = 1.0", 1);
    let e = Session::parse(&bad, "s.toml").unwrap_err();
    assert!(e.to_string().contains("stiffness"), "{e}");
}

#[test]
fn measured_crossing_keys_are_checked() {
    let rail = "rail = { library = \"54E1\" }";
    let m = |entry: &str| with(rail, &format!("{rail}\nmeasured_crossing = [{entry}]"));
    // Accepted, round trip included.
    let ok = m("{ path = \"x.slcs\", unit = \"m\", z_axis = \"down\", datum = \"offset\", datum_offset_mm = -36.0 }");
    let s = Session::parse(&ok, "s.toml").unwrap();
    let r = &s.profiles.measured_crossing[0];
    assert_eq!(r.unit.as_deref(), Some("m"));
    assert_eq!(r.z_axis, Some(VerticalAxis::Down));
    assert_eq!(
        (r.datum, r.datum_offset_mm),
        (Some(DatumKind::Offset), Some(-36.0))
    );
    assert_eq!(Session::parse(&s.to_toml().unwrap(), "rt").unwrap(), s);
    for (entry, needle) in [
        (
            "{ path = \"x.slcs\", unit = \"furlong\" }",
            "measured_crossing[0].unit",
        ),
        (
            "{ path = \"x.slcs\", datum = \"offset\" }",
            "measured_crossing[0].datum_offset_mm",
        ),
        (
            "{ path = \"x.slcs\", datum_offset_mm = 3.0 }",
            "measured_crossing[0].datum_offset_mm",
        ),
        ("{ unit = \"mm\" }", "exactly one of `library` or `path`"),
    ] {
        let e = Session::parse(&m(entry), "s.toml").unwrap_err().to_string();
        assert!(e.contains(needle), "{entry}: {e}");
    }
    let e = Session::parse(&m("{ path = \"x.slcs\", z_axis = \"sideways\" }"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("z_axis") || e.contains("sideways"), "{e}");
    // Only measured crossings take these keys.
    let e = Session::parse(
        &with(rail, "rail = { library = \"54E1\", unit = \"m\" }"),
        "s.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("profiles.rail.unit") && e.contains("only a measured crossing"),
        "{e}"
    );
}
