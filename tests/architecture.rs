//! The layout rules of docs/architecture.md, checked on the sources: the top-level modules of
//! each crate import each other without cycles, and only the adapter (`run`) and the layers
//! above it (the optimisation problems, the session export) read a `Session`. (The engine's
//! dependencies are checked by `.ci/run` with `cargo tree`.)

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

#[test]
fn the_engine_modules_import_each_other_without_cycles() {
    let g = graph(&root().join("crates/frogbench-engine/src"));
    assert!(g.contains_key("run") && g.contains_key("sim"), "{g:?}");
    assert_eq!(
        cycles(&g),
        Vec::new(),
        "module cycles in the engine: {g:#?}"
    );
}

#[test]
fn the_workbench_and_cli_modules_import_each_other_without_cycles() {
    let g = graph(&root().join("src"));
    assert!(g.contains_key("app") && g.contains_key("tui"), "{g:?}");
    assert_eq!(cycles(&g), Vec::new(), "module cycles in frogbench: {g:#?}");
    // `app` is pure state and actions; `ui` draws it: neither reaches up to the terminal.
    for m in ["app", "ui"] {
        let bad: Vec<_> = g[m]
            .iter()
            .filter(|d| ["tui", "cli"].contains(&d.as_str()))
            .collect();
        assert!(bad.is_empty(), "{m} imports {bad:?}");
    }
}

#[test]
fn only_the_adapter_and_the_layers_above_it_read_sessions() {
    // run/ turns a session into model inputs; the optimisation problems and the session export
    // use it, and so do campaigns (sessions per run, above run/). Models (profile, geometry, contact, vehicle, track, sim, damage) never see one.
    let allowed = [
        "session",
        "run/",
        "optim/problems/",
        "campaign/",
        "export/session.rs",
    ];
    let src = root().join("crates/frogbench-engine/src");
    let mut offenders = Vec::new();
    for (rel, text) in sources(&src) {
        if allowed.iter().any(|a| rel.starts_with(a)) {
            continue;
        }
        if let Some(code) = code(&rel, &text) {
            if crate_refs(&code).contains("session") {
                offenders.push(rel);
            }
        }
    }
    assert_eq!(offenders, Vec::<String>::new(), "these read sessions");
}
