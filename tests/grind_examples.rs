//! Every `frogbench` command in docs/grind.md's shell examples runs as written (from a folder
//! where `sessions/` and `profiles/` are the repository's), exits 0 and writes what it names.

mod common;

/// The command lines of the ```sh blocks of `doc`, comments stripped.
fn sh_examples(doc: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in doc.lines() {
        match line.trim() {
            "```sh" => inside = true,
            "```" => inside = false,
            l if inside && l.starts_with("frogbench ") => {
                let cmd = l.split('#').next().unwrap_or_default();
                out.push(cmd.split_whitespace().skip(1).map(String::from).collect());
            }
            _ => {}
        }
    }
    out
}

#[test]
fn every_grind_example_runs_as_written() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("docs/grind.md")).unwrap();
    let examples = sh_examples(&doc);
    assert!(examples.len() >= 5, "{examples:?}");
    let dir = common::temp_dir("grind-examples");
    for sub in ["sessions", "profiles"] {
        std::os::unix::fs::symlink(root.join(sub), dir.join(sub)).unwrap();
    }
    for args in &examples {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = common::frogbench_in(&dir, &a);
        assert_eq!(code, 0, "frogbench {}: {err}\n{out}", args.join(" "));
        assert!(
            out.contains("removed"),
            "frogbench {}: {out}",
            args.join(" ")
        );
        // Files the example names are written.
        for w in a.windows(2) {
            if matches!(w[0], "--csv" | "--svg" | "--save") {
                assert!(
                    dir.join(w[1]).is_file(),
                    "{}: {} not written",
                    args.join(" "),
                    w[1]
                );
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
