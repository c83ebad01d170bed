//! The input primitive through the engine's readers: the session reader refuses devices,
//! FIFOs, directories and files over the cap with the file named; a slice set's index with
//! more slices than the cap is refused from its count line, before anything is allocated for
//! the slices; a profile checksum of a device is a warning, not a read of the device.

use frogbench_models::memory::{MAX_INPUT_BYTES, MAX_SLICES};
use frogbench_study::profile_io::{read_slcs, ReadOptions};
use frogbench_study::session::Session;
use std::path::{Path, PathBuf};

fn temp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fb-inputs-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn session_error(p: &Path) -> String {
    match Session::load(p) {
        Ok(_) => panic!("{} accepted", p.display()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_session_reader_refuses_what_is_not_a_regular_file_or_over_the_cap() {
    let d = temp("session");
    let e = session_error(Path::new("/dev/zero"));
    assert!(e.starts_with("/dev/zero: it is a device"), "{e}");
    let e = session_error(&d);
    assert!(
        e.contains("it is a directory") && e.contains("fb-inputs-session"),
        "{e}"
    );
    let fifo = d.join("s.toml");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        // Nobody writes to it: a blocking open would never return.
        let e = session_error(&fifo);
        assert!(e.contains("s.toml: it is a FIFO"), "{e}");
    }
    let big = d.join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(MAX_INPUT_BYTES + 1).unwrap();
    let e = session_error(&big);
    assert!(
        e.contains("big.toml: larger than 64 MiB: not a session file"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_million_line_slice_index_is_refused_by_its_slice_count() {
    let d = temp("slcs");
    let n = 1_000_000;
    let mut text = format!("0 1\n{n}\n0 0 0\n1\n");
    for k in 0..n {
        text.push_str(&format!("{k} 's.txt'\n"));
    }
    let p = d.join("big.slcs");
    std::fs::write(&p, &text).unwrap();
    assert!((text.len() as u64) < MAX_INPUT_BYTES, "under the byte cap");
    let e = read_slcs(&p, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("line 2") && e.contains(&format!("at most {MAX_SLICES}")),
        "{e}"
    );
    // One slice more than the cap with a count that understates it: refused as a wrong count.
    let text = text.replacen(&format!("\n{n}\n"), "\n2\n", 1);
    std::fs::write(&p, &text).unwrap();
    let e = read_slcs(&p, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("wrong NSLC count"), "{e}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_checksummed_profile_that_is_a_device_is_a_warning_not_a_read() {
    let d = temp("checksum");
    let text = frogbench_study::session::DEFAULT_TOML.replacen(
        "wheel = { library = \"S1002\" }",
        "wheel = { path = \"/dev/zero\", checksum = \"fnv1a64:0000000000000000\" }",
        1,
    );
    assert_ne!(text, frogbench_study::session::DEFAULT_TOML);
    let p = d.join("s.toml");
    std::fs::write(&p, text).unwrap();
    let loaded = Session::load(&p).expect("the session itself reads");
    assert!(
        loaded
            .warnings
            .iter()
            .any(|w| w.contains("/dev/zero") && w.contains("a device")),
        "{:?}",
        loaded.warnings
    );
    let _ = std::fs::remove_dir_all(&d);
}
