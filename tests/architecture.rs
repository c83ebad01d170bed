//! The layout rules of docs/architecture.md, checked on the sources: each crate depends only
//! on the crates below it, each module of a crate uses only the layers below it (no cycles),
//! the models never see a session, and the models hold no file format and no file system code
//! (the study layer reads and writes the files). (That the library crates depend on no UI crate is
//! checked by `.ci/run` with `cargo tree`.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every `.rs` file below `dir`, with its path relative to `dir`.
fn sources(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p: PathBuf = e.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p
                    .strip_prefix(dir)
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                out.push((rel, std::fs::read_to_string(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

/// The code of a file without its comments and its trailing inline test module; `None` for
/// test-only files.
fn code(rel: &str, text: &str) -> Option<String> {
    let name = rel.rsplit('/').next().unwrap();
    if name.contains("tests") {
        return None;
    }
    let text = text.split("#[cfg(test)]\nmod tests {").next().unwrap();
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect();
    Some(lines.join("\n"))
}

/// The crate's top-level modules named after `crate::` in `code` (plain paths and the first
/// name of each item of a `use crate::{..}` group).
fn crate_refs(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let group = &group[..group.find('}').unwrap_or(group.len())];
            for item in group.split(',') {
                let name = ident(item.trim());
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        } else {
            out.insert(ident(rest));
        }
    }
    out
}

/// Module -> the modules it imports, for the crate whose sources are in `src`.
fn graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (rel, text) in sources(src) {
        let top = rel.split('/').next().unwrap().trim_end_matches(".rs");
        if matches!(top, "lib" | "main") {
            continue;
        }
        let Some(code) = code(&rel, &text) else {
            continue;
        };
        let deps = g.entry(top.to_string()).or_default();
        deps.extend(crate_refs(&code).into_iter().filter(|d| d != top));
    }
    g
}

/// The imports `a -> b` that lie on a cycle (`b` reaches `a` again).
fn cycles(g: &BTreeMap<String, BTreeSet<String>>) -> Vec<(String, String)> {
    let reach = |from: &str| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.to_string()];
        while let Some(m) = todo.pop() {
            for d in g.get(&m).into_iter().flatten() {
                if seen.insert(d.clone()) {
                    todo.push(d.clone());
                }
            }
        }
        seen
    };
    let mut out = Vec::new();
    for (a, deps) in g {
        for b in deps {
            if reach(b).contains(a) {
                out.push((a.clone(), b.clone()));
            }
        }
    }
    out
}

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_crate_references_are_read_from_paths_and_groups() {
    let refs = crate_refs("use crate::{app::App, ui};\nlet x = crate::run::inputs::prepare(s);");
    let want: BTreeSet<String> = ["app", "run", "ui"].iter().map(|s| s.to_string()).collect();
    assert_eq!(refs, want);
    let mut g = BTreeMap::new();
    g.insert("a".to_string(), BTreeSet::from(["b".to_string()]));
    g.insert("b".to_string(), BTreeSet::from(["c".to_string()]));
    g.insert("c".to_string(), BTreeSet::from(["a".to_string()]));
    assert_eq!(cycles(&g).len(), 3);
    g.get_mut("c").unwrap().clear();
    assert!(cycles(&g).is_empty());
}

/// The layers of each crate, lowest first: a module may use only modules of lower layers of
/// its crate (and whatever its crate depends on). Modules of one layer do not use each other.
const LAYERS: &[(&str, &[&[&str]])] = &[
    (
        "crates/frogbench-models/src",
        &[
            &["num", "linalg", "signal", "units"],
            &["check", "plot"],
            &["memory"],
            &["profile"],
            &["geometry"],
            &["contact", "vehicle", "track"],
            &["sim"],
            &["damage"],
        ],
    ),
    (
        "crates/frogbench-study/src",
        &[
            &["fsutil"],
            &["csvfile", "fileset"],
            &["profile_io"],
            &["ranges"],
            &["data", "design", "grinding"],
            &["session"],
            &["session_layout", "run"],
            &["export", "problems"],
            &["campaign"],
            &["model_tests"],
        ],
    ),
    (
        "crates/frogbench-jobs/src",
        &[
            &["slurm", "worker"],
            &["optimisation", "submission"],
            &["executor"],
        ],
    ),
    ("src", &[&["app"], &["ui"], &["tui"], &["cli"]]),
];

/// The crates of the workspace, lowest first, with the workspace crates each may depend on.
const CRATES: &[(&str, &[&str])] = &[
    ("crates/frogbench-models", &[]),
    ("crates/frogbench-optim", &[]),
    (
        "crates/frogbench-study",
        &["frogbench-models", "frogbench-optim"],
    ),
    (
        "crates/frogbench-jobs",
        &["frogbench-models", "frogbench-optim", "frogbench-study"],
    ),
    (
        ".",
        &[
            "frogbench-models",
            "frogbench-optim",
            "frogbench-study",
            "frogbench-jobs",
        ],
    ),
];

/// The layer of each module of a crate's layer table.
fn ranks(layers: &[&[&str]]) -> BTreeMap<String, usize> {
    layers
        .iter()
        .enumerate()
        .flat_map(|(k, l)| l.iter().map(move |m| (m.to_string(), k)))
        .collect()
}

/// The imports of `g` that break the layer order `layers` (a module using one of its own or a
/// higher layer), and the modules the table does not place.
fn layer_violations(
    g: &BTreeMap<String, BTreeSet<String>>,
    layers: &[&[&str]],
) -> (Vec<(String, String)>, Vec<String>) {
    let rank = ranks(layers);
    let unplaced = g
        .keys()
        .filter(|m| !rank.contains_key(*m))
        .cloned()
        .collect();
    let mut bad = Vec::new();
    for (m, deps) in g {
        for d in deps {
            if let (Some(a), Some(b)) = (rank.get(m), rank.get(d)) {
                if b >= a {
                    bad.push((m.clone(), d.clone()));
                }
            }
        }
    }
    (bad, unplaced)
}

#[test]
fn every_module_uses_only_the_layers_below_it() {
    for (src, layers) in LAYERS {
        let g = graph(&root().join(src));
        let (bad, unplaced) = layer_violations(&g, layers);
        assert_eq!(
            unplaced,
            Vec::<String>::new(),
            "{src}: modules without a layer"
        );
        assert_eq!(bad, Vec::new(), "{src}: imports against the layer order");
    }
}

#[test]
fn the_layer_check_finds_an_import_upwards_and_within_a_layer() {
    let mut g = BTreeMap::new();
    g.insert("a".to_string(), BTreeSet::new());
    g.insert("b".to_string(), BTreeSet::from(["a".to_string()]));
    g.insert("c".to_string(), BTreeSet::from(["b".to_string()]));
    let layers: &[&[&str]] = &[&["a"], &["b", "c"]];
    let (bad, unplaced) = layer_violations(&g, layers);
    assert_eq!(bad, vec![("c".to_string(), "b".to_string())]);
    assert!(unplaced.is_empty());
    g.get_mut("a").unwrap().insert("c".to_string());
    assert_eq!(layer_violations(&g, layers).0.len(), 2);
    g.insert("d".to_string(), BTreeSet::new());
    assert_eq!(layer_violations(&g, layers).1, vec!["d".to_string()]);
}

/// The workspace crates named in the `[dependencies]` table of `manifest`.
fn workspace_dependencies(manifest: &str) -> BTreeSet<String> {
    let value: toml::Value = toml::from_str(manifest).unwrap();
    value
        .get("dependencies")
        .and_then(|d| d.as_table())
        .into_iter()
        .flat_map(|t| t.keys())
        .filter(|k| k.starts_with("frogbench"))
        .cloned()
        .collect()
}

#[test]
fn each_crate_depends_only_on_the_crates_below_it() {
    let members: BTreeSet<String> = CRATES.iter().map(|(d, _)| d.to_string()).collect();
    let top: toml::Value =
        toml::from_str(&std::fs::read_to_string(root().join("Cargo.toml")).unwrap()).unwrap();
    let listed: BTreeSet<String> = top["workspace"]["members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        listed, members,
        "the workspace's members and the table differ"
    );
    for (dir, allowed) in CRATES {
        let text = std::fs::read_to_string(root().join(dir).join("Cargo.toml")).unwrap();
        let deps = workspace_dependencies(&text);
        let extra: Vec<_> = deps
            .iter()
            .filter(|d| !allowed.contains(&d.as_str()))
            .collect();
        assert!(extra.is_empty(), "{dir} depends on {extra:?}");
    }
}

#[test]
fn the_modules_of_every_crate_import_each_other_without_cycles() {
    for (src, _) in LAYERS {
        let g = graph(&root().join(src));
        assert_eq!(cycles(&g), Vec::new(), "module cycles in {src}: {g:#?}");
    }
    let g = graph(&root().join("crates/frogbench-optim/src"));
    assert!(g.contains_key("mam") && g.contains_key("robust"), "{g:?}");
    assert_eq!(
        cycles(&g),
        Vec::new(),
        "module cycles in the optimiser: {g:#?}"
    );
}

#[test]
fn only_the_study_layer_reads_sessions() {
    // The models never see a session: no model module names one. (The study layer's own
    // modules all may; the crate boundary keeps the models from reaching it.)
    let src = root().join("crates/frogbench-models/src");
    let mut offenders = Vec::new();
    for (rel, text) in sources(&src) {
        let Some(text) = code(&rel, &text) else {
            continue;
        };
        if text.contains("Session")
            || text.contains("session::")
            || text.contains("frogbench_study")
        {
            offenders.push(rel);
        }
    }
    assert_eq!(
        offenders,
        Vec::<String>::new(),
        "these models name a session"
    );
}

/// What names file access or a file format in the models' code: the standard library's file
/// system and I/O, the C library (the non-blocking open of the study's bounded reads), and the
/// format crates (TOML, CSV, JSON).
const FILE_ACCESS: &[&str] = &[
    "std::fs",
    "std::io",
    "fs::",
    "File::",
    "OpenOptions",
    "libc::",
    "toml::",
    "csv::",
    "serde_json::",
];

/// The modules of file access and file formats, which live in the study layer.
const FILE_MODULES: &[&str] = &["fsutil", "fileset", "csvfile", "profile_io", "io"];

/// The dependencies that only file access and file formats need.
const FILE_CRATES: &[&str] = &["toml", "toml_edit", "csv", "serde_json", "libc"];

/// What in the source file `rel` (its text `text`) is file access: the file is a file module,
/// or its code, tests included and comments left out, names one of [`FILE_ACCESS`].
fn file_access(rel: &str, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let module = rel.trim_end_matches(".rs").trim_end_matches("/mod");
    if module.split('/').any(|m| FILE_MODULES.contains(&m)) {
        out.push(format!("{rel}: a file module"));
    }
    let code: Vec<&str> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect();
    let code = code.join("\n");
    for name in FILE_ACCESS {
        if code.contains(name) {
            out.push(format!("{rel}: {name}"));
        }
    }
    out
}

#[test]
fn the_file_access_check_finds_file_modules_and_file_calls() {
    assert_eq!(file_access("profile/io/mod.rs", "").len(), 1);
    assert_eq!(file_access("fsutil.rs", "").len(), 1);
    let reads = "fn f() { let t = std::fs::read_to_string(p); }";
    assert_eq!(file_access("geometry/measured.rs", reads).len(), 2);
    // A test that writes a file counts; a comment that names one does not.
    let tested = "fn f() {}\n#[cfg(test)]\nmod tests {\n    std::fs::write(p, s);\n}";
    assert_eq!(file_access("geometry/plot.rs", tested).len(), 2);
    assert!(file_access("geometry/plot.rs", "// std::fs::write\nfn f() {}").is_empty());
    assert!(file_access("profile/rail.rs", "include_str!(\"a.txt\")").is_empty());
}

#[test]
fn the_models_hold_no_file_access_and_no_file_format() {
    // Their code, tests included, names no file system, I/O or format crate; no module of
    // theirs is one of the study layer's file modules; their manifest lists none of the format
    // crates. (Tests of the models that read or write the repository's files live in the study
    // layer, `frogbench-study/src/model_tests/`; data tables compiled in with `include_str!`,
    // such as the rail arcs and Kalker's coefficients, are part of the models.)
    let src = root().join("crates/frogbench-models/src");
    let offenders: Vec<String> = sources(&src)
        .iter()
        .flat_map(|(rel, text)| file_access(rel, text))
        .collect();
    assert_eq!(offenders, Vec::<String>::new(), "file access in the models");
    let manifest: toml::Value = toml::from_str(
        &std::fs::read_to_string(root().join("crates/frogbench-models/Cargo.toml")).unwrap(),
    )
    .unwrap();
    let mut deps: Vec<String> = Vec::new();
    let mut tables = vec![
        manifest.get("dependencies"),
        manifest.get("dev-dependencies"),
    ];
    if let Some(targets) = manifest.get("target").and_then(|t| t.as_table()) {
        for t in targets.values() {
            tables.push(t.get("dependencies"));
            tables.push(t.get("dev-dependencies"));
        }
    }
    for t in tables.into_iter().flatten().filter_map(|t| t.as_table()) {
        deps.extend(
            t.keys()
                .filter(|k| FILE_CRATES.contains(&k.as_str()))
                .cloned(),
        );
    }
    assert_eq!(
        deps,
        Vec::<String>::new(),
        "format crates in the models' manifest"
    );
}
