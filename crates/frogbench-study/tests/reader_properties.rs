//! Property tests of every reader: arbitrary bytes and structured mutations
//! of the sample files never panic, and either load or give an error naming the file (and a
//! line inside it); writing then reading is the identity within the format's precision.
//!
//! Case counts are bounded for CI: [`CASES`] per property (override with `PROPTEST_CASES`);
//! the whole suite runs in well under a minute in release (see docs/reliability.md).

use frogbench_models::profile::{Profile, ProfileKind};
use frogbench_study::csvfile::{self, Table};
use frogbench_study::data::alignment::SERIES_TABLE;
use frogbench_study::data::fe_case::PADS;
use frogbench_study::profile_io::slcs::parse_slcs;
use frogbench_study::profile_io::write::plain_text;
use frogbench_study::profile_io::{
    parse_profile, read_slcs, write_slcs, Placement, ProfileFormat, ReadOptions,
};
use frogbench_study::session::{Session, DEFAULT_TOML};
use proptest::prelude::*;
use std::path::{Path, PathBuf};

/// Cases per property.
const CASES: u32 = 256;

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(CASES),
        // No persistence files in the source tree; failures print their input.
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(p)
}

fn sample(p: &str) -> String {
    String::from_utf8_lossy(&std::fs::read(repo(p)).unwrap()).into_owned()
}

/// A structured mutation of a text: (kind, position, payload).
#[derive(Debug, Clone)]
enum Mutation {
    DeleteLine(usize),
    DuplicateLine(usize, usize),
    SwapLines(usize, usize),
    ReplaceToken(usize, usize, String),
    Truncate(usize),
    Insert(usize, String),
}

fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("1e300".to_string()),
        Just("-1e300".to_string()),
        Just("NaN".to_string()),
        Just("inf".to_string()),
        Just("".to_string()),
        Just("0".to_string()),
        Just("'..'".to_string()),
        Just("\"/etc/passwd\"".to_string()),
        Just("[1, 2, 3]".to_string()),
        any::<f64>().prop_map(|v| v.to_string()),
        "[ -~]{0,12}",
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(Mutation::DeleteLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::DuplicateLine(a, b)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        (any::<usize>(), any::<usize>(), token())
            .prop_map(|(a, b, t)| Mutation::ReplaceToken(a, b, t)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), "[ -~]{0,40}").prop_map(|(a, t)| Mutation::Insert(a, t)),
    ]
}

fn apply(text: &str, ms: &[Mutation]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    for m in ms {
        let n = lines.len().max(1);
        match m {
            Mutation::DeleteLine(i) if !lines.is_empty() => {
                lines.remove(i % n);
            }
            Mutation::DuplicateLine(i, j) if !lines.is_empty() => {
                let l = lines[i % n].clone();
                lines.insert(j % n, l);
            }
            Mutation::SwapLines(i, j) if !lines.is_empty() => lines.swap(i % n, j % n),
            Mutation::ReplaceToken(i, k, t) if !lines.is_empty() => {
                let l = &lines[i % n];
                let mut toks: Vec<String> = l.split_whitespace().map(str::to_string).collect();
                if !toks.is_empty() {
                    let m = toks.len();
                    toks[k % m] = t.clone();
                    lines[i % n] = toks.join(" ");
                }
            }
            Mutation::Truncate(i) => {
                let s = lines.join("\n");
                let cut = i % (s.len() + 1);
                let cut = (0..=cut)
                    .rev()
                    .find(|&c| s.is_char_boundary(c))
                    .unwrap_or(0);
                lines = s[..cut].lines().map(str::to_string).collect();
            }
            Mutation::Insert(i, t) => lines.insert(i % n.max(1), t.clone()),
            _ => {}
        }
    }
    lines.join("\n") + "\n"
}

/// The error names `file`, and its line (if any) lies within the text (+1 for the end).
fn names_file_and_line(msg: &str, file: &str, text: &str) {
    assert!(msg.contains(file), "error does not name {file}: {msg}");
    if let Some(rest) = msg.split(", line ").nth(1) {
        let n: usize = rest
            .split(|c: char| !c.is_ascii_digit())
            .next()
            .and_then(|d| d.parse().ok())
            .unwrap_or(0);
        assert!(
            n >= 1 && n <= text.lines().count() + 1,
            "line {n} outside the text: {msg}"
        );
    }
}

const PROFILE_SAMPLES: [(&str, &str); 6] = [
    ("profiles/measured/MBench_UIC60_v3.prr", "s.prr"),
    ("profiles/measured/MBench_S1002_v3.prw", "s.prw"),
    ("profiles/measured/avg_low2.ban", "s.ban"),
    ("profiles/measured/avg_wheel.whl", "s.whl"),
    ("profiles/measured/Car7216_0001r.whl", "c.whl"),
    ("profiles/measured/cross_nose/nose_1.prr", "n.prr"),
];

fn check_profile(text: &str, name: &str, format: Option<ProfileFormat>) {
    for placement in [Placement::Normalise, Placement::AsInFile] {
        let opts = ReadOptions {
            placement,
            ..ReadOptions::default()
        };
        if let Err(e) = parse_profile(text, name, format, &opts) {
            names_file_and_line(&e.to_string(), name, text);
        }
    }
}

/// A pads file (`track simulate --pads`) and a measured series along the track (alignment
/// and irregularity files), in the layouts their readers use.
const TABLE_SAMPLES: [&str; 2] = [
    "# soft pads under the nose\nx_m,pad_stiffness_mn_per_m,usp_modulus_mn_per_m3\n\
     -2.1,65,\n-1.5,65,120\n0.3, 3032 # stiff\n",
    "# x_m value_mm\n-10.0 0\n-5\t0.4\n0;1.2\n5, -0.3\n\n10 0\n",
];

/// Parses `text` as table `which` of [`TABLE_SAMPLES`]: no panic, and an error names the file
/// and a line inside the text.
fn check_table(which: usize, text: &str) -> Result<(), TestCaseError> {
    let (name, e) = match which {
        0 => (
            "pads.csv",
            csvfile::parse::<(f64, f64, Option<f64>)>(text, "pads.csv", &PADS).err(),
        ),
        _ => (
            "x.txt",
            csvfile::parse::<(f64, f64)>(text, "x.txt", &SERIES_TABLE).err(),
        ),
    };
    if let Some(e) = e {
        prop_assert!(
            e.to_string().starts_with(&format!("{name}:{}: ", e.line)),
            "{e}"
        );
        prop_assert!(e.line >= 1 && e.line <= text.lines().count() + 1, "{e}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn profiles_from_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..2000),
                                     ext in 0usize..6) {
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let name = ["p.txt", "p.csv", "p.ban", "p.whl", "p.prr", "p.prw"][ext];
        check_profile(&text, name, None);
    }

    #[test]
    fn profiles_from_mutated_samples(which in 0usize..PROFILE_SAMPLES.len(),
                                     ms in proptest::collection::vec(mutation(), 1..6)) {
        let (file, name) = PROFILE_SAMPLES[which];
        let text = apply(&sample(file), &ms);
        check_profile(&text, name, None);
    }

    #[test]
    fn plain_tables_with_arbitrary_numbers(rows in proptest::collection::vec((any::<f64>(), any::<f64>()), 0..60)) {
        let mut text = String::from("# kind: rail\n");
        for (y, z) in &rows {
            text.push_str(&format!("{y} {z}\n"));
        }
        check_profile(&text, "r.txt", Some(ProfileFormat::Plain));
    }

    #[test]
    fn slice_sets_from_mutated_samples(which in 0usize..3,
                                       ms in proptest::collection::vec(mutation(), 1..5)) {
        let file = ["profiles/measured/cross_nose.slcs", "profiles/measured/wing_rail.slcs",
                    "profiles/measured/cross+wing.slcs"][which];
        let text = apply(&sample(file), &ms);
        // Named at the sample's place, so that its slice files resolve.
        if let Err(e) = parse_slcs(&text, &repo(file), &ReadOptions::default()) {
            let name = Path::new(file).file_name().unwrap().to_string_lossy().into_owned();
            names_file_and_line(&e.to_string(), &name, &text);
        }
    }

    #[test]
    fn slice_sets_from_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..1500)) {
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let path = repo("profiles/measured/fuzz.slcs");
        if let Err(e) = parse_slcs(&text, &path, &ReadOptions::default()) {
            names_file_and_line(&e.to_string(), "fuzz.slcs", &text);
        }
    }

    #[test]
    fn sessions_from_mutated_default(ms in proptest::collection::vec(mutation(), 1..5)) {
        let text = apply(DEFAULT_TOML, &ms);
        if let Err(e) = Session::parse(&text, "m.toml") {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("m.toml"), "{}", msg);
            names_file_and_line(&msg.replacen("m.toml:", "m.toml, line ", 1), "m.toml", &text);
        }
    }

    #[test]
    fn sessions_from_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..1500)) {
        let text = String::from_utf8_lossy(&bytes).into_owned();
        if let Err(e) = Session::parse(&text, "b.toml") {
            prop_assert!(e.to_string().starts_with("b.toml"));
        }
    }

    #[test]
    fn csv_tables_from_mutated_samples(which in 0usize..2,
                                       ms in proptest::collection::vec(mutation(), 1..5)) {
        let (file, cols) = [
            ("profiles/tracks/vdbwn_1in9_engineering.csv", ["x_mm", "vdbwn_mm"]),
            ("profiles/tracks/wheel_1in9_bspline_kinematic.csv", ["x_mm", "z_mm"]),
        ][which];
        let text = apply(&sample(file), &ms);
        let table = Table::with_header(&cols, 2, 2);
        if let Err(e) = csvfile::parse::<(f64, f64)>(&text, "t.csv", &table) {
            prop_assert!(e.line <= text.lines().count() + 1, "{:?}", e);
            prop_assert!(e.to_string().contains("t.csv"));
        }
    }

    #[test]
    fn pads_and_series_tables_from_arbitrary_bytes(
        which in 0usize..2,
        bytes in proptest::collection::vec(any::<u8>(), 0..1500),
    ) {
        let text = String::from_utf8_lossy(&bytes).into_owned();
        check_table(which, &text)?;
    }

    #[test]
    fn pads_and_series_tables_from_mutated_samples(
        which in 0usize..2,
        ms in proptest::collection::vec(mutation(), 1..5),
    ) {
        let text = apply(TABLE_SAMPLES[which], &ms);
        check_table(which, &text)?;
    }

    #[test]
    fn plain_write_read_is_identity_to_a_micrometre(
        widths in proptest::collection::vec(0.2f64..3.0, 10..80),
        bump in -5.0f64..5.0,
    ) {
        // A rail-like crown: y increasing in steps of 0.2-3 mm, z a smooth arch (mm).
        let mut y = -0.5 * widths.iter().sum::<f64>();
        let mut pts = Vec::new();
        for w in &widths {
            pts.push([y * 1e-3, (-0.01 * y * y + bump * (y / 20.0).sin()) * 1e-3]);
            y += w;
        }
        let p = Profile::new("rt", ProfileKind::Rail, pts, &[]).unwrap();
        let text = plain_text(&p);
        let opts = ReadOptions { placement: Placement::AsInFile, ..ReadOptions::default() };
        let back = parse_profile(&text, "rt.txt", None, &opts).unwrap();
        prop_assert_eq!(back.points().len(), p.points().len());
        for (a, b) in back.points().iter().zip(p.points()) {
            // The table keeps 1e-6 mm.
            prop_assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9);
        }
    }
}

proptest! {
    // File-writing round trips: fewer cases (each writes a set of files).
    #![proptest_config(ProptestConfig { cases: config().cases / 4, ..config() })]

    #[test]
    fn slice_set_write_read_is_identity(steps in proptest::collection::vec(1.0f64..200.0, 1..8),
                                        first in -500.0f64..500.0) {
        let mut set = read_slcs(repo("profiles/measured/cross_nose.slcs"), &ReadOptions::default()).unwrap();
        set.slices.truncate(steps.len() + 1);
        let mut x = first * 1e-3;
        for (s, h) in set.slices.iter_mut().zip(std::iter::once(&0.0).chain(&steps)) {
            x += h * 1e-3;
            s.x = x;
        }
        let dir = std::env::temp_dir().join(format!("frogbench-prop-slcs-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.slcs");
        write_slcs(&set, &path).unwrap();
        let back = read_slcs(&path, &ReadOptions::default()).unwrap();
        prop_assert_eq!(back.slices.len(), set.slices.len());
        for (a, b) in back.slices.iter().zip(&set.slices) {
            // Positions to 1e-6 mm, points to 1e-6 mm.
            prop_assert!((a.x - b.x).abs() < 1e-9);
            for (p, q) in a.profile.points().iter().zip(b.profile.points()) {
                prop_assert!((p[0] - q[0]).abs() < 1e-9 && (p[1] - q[1]).abs() < 1e-9);
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// The failing inputs of the bad-input table (docs/reliability.md) kept as a regression
/// corpus: each is refused with a message naming its key (sessions) or file and line
/// (profiles); none panics.
#[test]
fn regression_corpus_of_issue_16() {
    let sessions = [
        ("gauge_mm = 1435.0", "gauge_mm = 1e300", "track.gauge_mm"),
        ("x_end_m = 30.0", "x_end_m = 1e300", "run.x_end_m"),
        ("x_end_m = 30.0", "x_end_m = inf", "run.x_end_m"),
        (
            "output_rate_hz = 5000.0",
            "output_rate_hz = 1e300",
            "run.output_rate_hz",
        ),
        (
            "output_rate_hz = 5000.0",
            "output_rate_hz = inf",
            "run.output_rate_hz",
        ),
        ("speed_kmh = 140.0", "speed_kmh = 1e6", "run.speed_kmh"),
        (
            "objective_weights = [0.5, 0.5]",
            "objective_weights = [0.5, 0.5, 0.5]",
            "run.objective_weights",
        ),
        (
            "objective_weights = [0.5, 0.5]",
            "objective_weights = [0.5, 0.6]",
            "run.objective_weights",
        ),
    ];
    for (from, to, key) in sessions {
        let e = Session::parse(&DEFAULT_TOML.replacen(from, to, 1), "c.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("c.toml:") && e.contains(key) && e.len() < 300,
            "{to}: {e}"
        );
    }
    // A point repeated 40 rows later in a rail table (a fold-back on the crown).
    let mut rows: Vec<String> = (0..60)
        .map(|k| {
            let y = -30.0 + f64::from(k);
            format!("{y} {}", -0.002 * y * y)
        })
        .collect();
    rows.insert(50, rows[10].clone());
    let text = format!("# kind: rail\n{}\n", rows.join("\n"));
    let e = parse_profile(&text, "fold.txt", None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("fold.txt, line 52") && e.contains("folds back"),
        "{e}"
    );
    // Rows out of order (rows 20 and 21 swapped: the curve goes back 1 mm and forth again;
    // found as a self-intersection) and a 10 mm spike in z on points 1 mm apart (a local
    // reversal): refused naming the line.
    let mut swapped: Vec<String> = (0..60)
        .map(|k| {
            let y = -30.0 + f64::from(k);
            format!("{y} {}", -0.002 * y * y)
        })
        .collect();
    // A crown without a gauge face: the message names the flag, not the API
    // ("(ReadOptions::mirror_y) ... (Placement::AsInFile)" before).
    let text = format!("# kind: rail\n{}\n", swapped.join("\n"));
    let e = parse_profile(&text, "crown.txt", None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no gauge point") && e.contains("profile show --mirror-y") && !e.contains("::"),
        "{e}"
    );
    let mut spiked = swapped.clone();
    spiked[30] = "0 10".to_string();
    swapped.swap(20, 21);
    let cases = [
        (&swapped, "line 23: the curve intersects itself"),
        (&spiked, "line 32: the curve turns back on itself"),
    ];
    for (rows, what) in cases {
        let text = format!("# kind: rail\n{}\n", rows.join("\n"));
        let e = parse_profile(&text, "back.txt", None, &ReadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains(&format!("back.txt, {what}")), "{e}");
    }
    // --kind wheel on a rail .prr.
    let text = sample("profiles/measured/MBench_UIC60_v3.prr");
    let opts = ReadOptions {
        kind: Some(ProfileKind::Wheel),
        ..ReadOptions::default()
    };
    let e = parse_profile(&text, "r.prr", None, &opts)
        .unwrap_err()
        .to_string();
    assert!(e.contains("r.prr") && e.contains("says rail"), "{e}");
}

#[test]
fn the_table_samples_load() {
    // The mutations start from tables that load (three pads rows, five series points).
    let pads = csvfile::parse::<(f64, f64, Option<f64>)>(TABLE_SAMPLES[0], "p", &PADS).unwrap();
    assert_eq!(pads.len(), 3);
    assert_eq!(pads[1].value, (-1.5, 65.0, Some(120.0)));
    let series = csvfile::parse::<(f64, f64)>(TABLE_SAMPLES[1], "s", &SERIES_TABLE).unwrap();
    assert_eq!(series.len(), 5);
}
