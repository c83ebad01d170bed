//! Tests of the file-set writer on a small set of two members, each naming one data file:
//! killed or failing at every step, locked, and beside folders it did not write.

use super::*;

/// A fresh, empty folder for test `tag`.
fn fresh(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("frogbench-fileset-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A set `s` in `dir` whose members `a.idx` and `b.idx` name the data files `a/data.txt` and
/// `b/data.txt`, both holding `content`.
fn set<'a>(dir: &Path, content: &'a str) -> FileSet<'a> {
    let member = |m: &str| Member {
        name: format!("{m}.idx"),
        text: Box::new({
            let m = m.to_string();
            move |prefix: &str, mark: &str| format!("# {mark}\n{prefix}{m}/data.txt\n")
        }),
    };
    FileSet {
        dir: dir.to_path_buf(),
        name: "s".into(),
        members: vec![member("a"), member("b")],
        files: ["a", "b"]
            .iter()
            .map(|m| SetFile {
                path: format!("{m}/data.txt"),
                bytes: content.as_bytes().to_vec(),
            })
            .collect(),
    }
}

/// What a reader going through [`member_to_read`] finds for member `m`: its data file's
/// content.
fn read(dir: &Path, m: &str) -> String {
    let idx = member_to_read(&dir.join(format!("{m}.idx")));
    let text = std::fs::read_to_string(&idx).unwrap();
    let data = text.lines().nth(1).unwrap();
    std::fs::read_to_string(idx.parent().unwrap().join(data)).unwrap()
}

fn ok(_: &Path) -> Result<(), String> {
    Ok(())
}

/// The names in `dir`, sorted (the file sets' tests and the exports' share it).
pub(crate) fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// The lock of a writer that is gone (no process has this id: above Linux's pid_max).
fn plant_dead_lock(dir: &Path) {
    std::fs::write(dir.join("s.set.lock"), "pid 999999999 start 1\n").unwrap();
}

#[test]
fn killed_after_any_step_the_set_reads_whole_old_or_whole_new() {
    let dir = fresh("kill");
    write_set(&set(&dir, "A"), &ok).unwrap();
    // The number of steps of a whole write over an existing set.
    let mut plan = Plan::default();
    write_set_planned(&set(&dir, "A"), &ok, &mut plan).unwrap();
    let n = plan.steps;
    assert!(n >= 10, "{n} steps");
    let (mut old, mut new) = (0, 0);
    for k in 1..=n {
        write_set(&set(&dir, "A"), &ok).unwrap();
        let mut plan = Plan {
            stop_after: Some(k),
            ..Plan::default()
        };
        let r = write_set_planned(&set(&dir, "B"), &ok, &mut plan);
        assert!(matches!(r, Err(SetError::Stopped(s)) if s == k), "{r:?}");
        let (a, b) = (read(&dir, "a"), read(&dir, "b"));
        assert_eq!(a, b, "killed after step {k} of {n}: a mix");
        if a == "A" {
            old += 1;
        } else {
            new += 1;
        }
        // The killed writer's lock is taken over by the next write, which cleans up.
        plant_dead_lock(&dir);
        write_set(&set(&dir, "C"), &ok).unwrap();
        assert_eq!((read(&dir, "a"), read(&dir, "b")), ("C".into(), "C".into()));
        let v = names(&dir);
        assert_eq!(v.len(), 4, "after step {k}: {v:?}");
    }
    // Before the manifest's rename the old set, after it the new one.
    assert!(old > 0 && new > 0, "{old} old, {new} new");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_failure_at_any_step_before_the_switch_leaves_the_old_set_and_no_temporary_folder() {
    let dir = fresh("fail");
    write_set(&set(&dir, "A"), &ok).unwrap();
    let before = names(&dir);
    for k in 1..=6 {
        let mut plan = Plan {
            fail_after: Some(k),
            ..Plan::default()
        };
        let e = write_set_planned(&set(&dir, "B"), &ok, &mut plan).unwrap_err();
        assert!(e.to_string().contains("no space left"), "{e}");
        assert!(e.to_string().contains("nothing changed"), "{e}");
        assert_eq!(names(&dir), before, "after a failure at step {k}");
        assert_eq!((read(&dir, "a"), read(&dir, "b")), ("A".into(), "A".into()));
    }
    // A refusal of the check of the filled folder, likewise.
    let refuse = |_: &Path| Err("too coarse".to_string());
    let e = write_set(&set(&dir, "B"), &refuse).unwrap_err();
    assert_eq!(e.to_string(), "too coarse");
    assert_eq!(names(&dir), before);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_live_lock_is_refused_naming_it_and_a_dead_one_is_taken_over() {
    let dir = fresh("lock");
    let lock = dir.join("s.set.lock");
    let me = format!("pid {} start {}\n", std::process::id(), start_of("self"));
    std::fs::write(&lock, &me).unwrap();
    let e = write_set(&set(&dir, "A"), &ok).unwrap_err();
    assert!(matches!(e, SetError::Locked { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("s.set.lock") && msg.contains("another export"),
        "{msg}"
    );
    assert!(
        msg.contains(&format!("pid {}", std::process::id())),
        "{msg}"
    );
    assert_eq!(names(&dir), ["s.set.lock"]);
    // The holder gone: taken over, written, released.
    plant_dead_lock(&dir);
    write_set(&set(&dir, "A"), &ok).unwrap();
    assert!(!lock.exists());
    assert_eq!(read(&dir, "a"), "A");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn two_writers_at_once_leave_one_whole_set() {
    let dir = fresh("race");
    for round in 0..4 {
        let results: Vec<_> = std::thread::scope(|s| {
            let h: Vec<_> = ["X", "Y"]
                .iter()
                .map(|c| {
                    let dir = dir.clone();
                    s.spawn(move || write_set(&set(&dir, c), &ok).map(|_| *c))
                })
                .collect();
            h.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let done: Vec<&str> = results
            .iter()
            .filter_map(|r| r.as_ref().ok().copied())
            .collect();
        assert!(!done.is_empty(), "round {round}: {results:?}");
        let (a, b) = (read(&dir, "a"), read(&dir, "b"));
        assert_eq!(a, b, "round {round}: a mix");
        assert!(done.contains(&a.as_str()), "round {round}: {a} not written");
        // One version folder, the manifest, two members: nothing of the other write left.
        assert_eq!(names(&dir).len(), 4, "round {round}: {:?}", names(&dir));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn folders_it_did_not_write_are_never_touched() {
    let dir = fresh("user");
    // A user's folder of slices under the old layout's name, and a version folder's name
    // without the marker.
    for f in ["a", "s.set.v7"] {
        std::fs::create_dir_all(dir.join(f)).unwrap();
        std::fs::write(dir.join(f).join("slice_001.txt"), "mine").unwrap();
    }
    std::fs::write(dir.join("a/data.txt"), "mine").unwrap();
    write_set(&set(&dir, "A"), &ok).unwrap();
    write_set(&set(&dir, "B"), &ok).unwrap();
    for f in ["a/slice_001.txt", "a/data.txt", "s.set.v7/slice_001.txt"] {
        assert_eq!(std::fs::read_to_string(dir.join(f)).unwrap(), "mine", "{f}");
    }
    // The new version is numbered past the foreign folder.
    assert!(dir.join("s.set.v9").is_dir(), "{:?}", names(&dir));
    assert_eq!(read(&dir, "b"), "B");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_manifest_that_is_not_one_is_refused_and_kept() {
    let dir = fresh("foreign");
    std::fs::write(dir.join("s.set"), "my own notes\n").unwrap();
    let e = write_set(&set(&dir, "A"), &ok).unwrap_err();
    assert!(
        e.to_string().contains("not a frogbench file-set manifest"),
        "{e}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("s.set")).unwrap(),
        "my own notes\n"
    );
    assert_eq!(names(&dir), ["s.set"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_member_that_a_rename_cannot_replace_is_refused_before_anything_is_written() {
    let dir = fresh("unreplaceable");
    // A folder where member a.idx goes.
    std::fs::create_dir(dir.join("a.idx")).unwrap();
    let e = write_set(&set(&dir, "A"), &ok).unwrap_err();
    assert!(matches!(e, SetError::Refused(_)), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("a.idx") && msg.contains("a directory"),
        "{msg}"
    );
    assert_eq!(
        names(&dir),
        ["a.idx"],
        "no manifest, version, temporary or lock"
    );
    // A member with a second name (hard link).
    std::fs::remove_dir(dir.join("a.idx")).unwrap();
    std::fs::write(dir.join("b.idx"), "mine").unwrap();
    std::fs::hard_link(dir.join("b.idx"), dir.join("other")).unwrap();
    let e = write_set(&set(&dir, "A"), &ok).unwrap_err().to_string();
    assert!(e.contains("b.idx") && e.contains("hard links"), "{e}");
    assert_eq!(names(&dir), ["b.idx", "other"]);
    assert_eq!(std::fs::read_to_string(dir.join("other")).unwrap(), "mine");
}
