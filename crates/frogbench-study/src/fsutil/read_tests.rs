use super::*;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fb-read-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn refusal(path: &Path) -> String {
    read_text(path, SESSION).unwrap_err().to_string()
}

#[test]
fn devices_directories_and_fifos_are_refused_by_type() {
    let dir = temp("types");
    assert!(refusal(Path::new("/dev/zero")).contains("it is a device"));
    assert!(refusal(&dir).contains("it is a directory"));
    let fifo = dir.join("pipe");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        // No writer: a blocking open would hang here.
        assert!(refusal(&fifo).contains("it is a FIFO"));
        assert!(open_regular(&fifo).is_err());
    }
    // A symbolic link is followed to what it names.
    #[cfg(unix)]
    {
        let link = dir.join("link");
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        assert!(refusal(&link).contains("it is a device"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_file_over_the_cap_is_refused_one_at_the_cap_is_read() {
    let dir = temp("cap");
    let p = dir.join("f.toml");
    let kind = InputKind {
        what: "a test file",
        max_bytes: 10,
    };
    std::fs::write(&p, b"0123456789").unwrap();
    assert_eq!(read_bytes(&p, kind).unwrap().len(), 10);
    std::fs::write(&p, b"0123456789A").unwrap();
    let e = read_bytes(&p, kind).unwrap_err().to_string();
    assert_eq!(
        e,
        "larger than 10 bytes: not a test file (the cap of the kind)"
    );
    // The common cap, on a sparse file (no disk used).
    let big = dir.join("big.toml");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(MAX_INPUT_BYTES + 1)
        .unwrap();
    assert!(refusal(&big).contains("larger than 64 MiB: not a session file"));
    assert!(checksum_file(&big)
        .unwrap_err()
        .to_string()
        .contains("64 MiB"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn text_must_be_utf8_and_the_checksum_streams_the_same_hash() {
    let dir = temp("text");
    let p = dir.join("t.txt");
    std::fs::write(&p, b"ab\xffcd").unwrap();
    let e = read_text(&p, TABLE).unwrap_err();
    assert_eq!(e.kind(), std::io::ErrorKind::InvalidData);
    assert!(e.to_string().contains("offset 2"), "{e}");
    let content: Vec<u8> = (0..200_000u32)
        .map(|i| u8::try_from(i % 251).unwrap())
        .collect();
    std::fs::write(&p, &content).unwrap();
    assert_eq!(checksum_file(&p).unwrap(), super::super::checksum(&content));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn streamed_lines_are_capped_each() {
    let dir = temp("lines");
    let p = dir.join("s.jsonl");
    std::fs::write(&p, "one\r\ntwo\n\nfour").unwrap();
    let lines: Vec<String> = lines_capped(&p, 4).unwrap().map(Result::unwrap).collect();
    assert_eq!(lines, ["one", "two", "", "four"]);
    std::fs::write(&p, "one\nfive5\nsix\n").unwrap();
    let got: Vec<_> = lines_capped(&p, 4).unwrap().collect();
    assert_eq!(got.len(), 2);
    let e = got[1].as_ref().unwrap_err().to_string();
    assert_eq!(e, "line 2 is longer than 4 bytes (the cap of a line)");
    assert!(lines_capped(Path::new("/dev/zero"), 4).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}
