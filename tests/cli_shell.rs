//! Shell conventions of the CLI: clap's whole message for a refused command line (exit 2,
//! the tool's prefix).

mod common;

use common::{bad_usage, frogbench};

#[test]
fn a_missing_argument_is_named_with_the_usage_line() {
    bad_usage(
        &["optimise"],
        &[
            "required arguments were not provided",
            "--problem <PROBLEM>",
            "Usage: frogbench optimise --problem <PROBLEM>",
        ],
    );
}

#[test]
fn a_bad_value_lists_the_possible_values() {
    bad_usage(
        &["export", "--format", "pdf", "--out", "x.pdf"],
        &[
            "invalid value 'pdf' for '--format <FORMAT>'",
            "[possible values: csv, dxf, svg, slcs]",
        ],
    );
}

#[test]
fn a_misspelt_subcommand_gets_a_suggestion() {
    bad_usage(
        &["exprot"],
        &[
            "unrecognized subcommand 'exprot'",
            "tip: a similar subcommand exists: 'export'",
            "Usage: frogbench [OPTIONS] [COMMAND]",
        ],
    );
}

/// The subcommands a user types after `frogbench`.
const SUBCOMMANDS: [&str; 15] = [
    "profile",
    "geometry",
    "contact",
    "track",
    "simulate",
    "bench",
    "optimise",
    "evaluate",
    "pareto",
    "doe",
    "campaign",
    "export",
    "grind",
    "completions",
    "man",
];

#[test]
fn completions_for_every_shell_name_the_subcommands() {
    let (code, bash, err) = frogbench(&["completions", "bash"]);
    assert_eq!(code, 0, "{err}");
    assert!(bash.contains("_frogbench()"), "{bash}");
    assert!(bash.contains("complete -F _frogbench"), "{bash}");
    for sub in SUBCOMMANDS {
        assert!(
            bash.contains(&format!("frogbench,{sub})")),
            "{sub} not in the bash script"
        );
    }
    // The export formats are offered as values of --format.
    assert!(bash.contains("csv dxf svg slcs"), "{bash}");
    for shell in ["zsh", "fish", "elvish", "powershell"] {
        let (code, text, err) = frogbench(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        for sub in SUBCOMMANDS {
            assert!(text.contains(sub), "{sub} not in the {shell} script");
        }
    }
    bad_usage(
        &["completions", "tcsh"],
        &[
            "'tcsh'",
            "[possible values: bash, elvish, fish, powershell, zsh]",
        ],
    );
}

#[test]
fn the_man_page_is_roff_naming_the_subcommands() {
    let (code, page, err) = frogbench(&["man"]);
    assert_eq!(code, 0, "{err}");
    assert!(page.contains(".TH frogbench 1"), "{page}");
    assert!(page.contains(".SH SUBCOMMANDS"), "{page}");
    for sub in SUBCOMMANDS {
        assert!(
            page.contains(&format!("frogbench\\-{sub}(1)")),
            "{sub} not in the man page"
        );
    }
    assert!(!page.contains("frogbench\\-help"), "{page}");
}

#[test]
fn man_out_writes_one_page_per_command() {
    let d = common::temp_dir("man-out").join("new/man1");
    let (code, out, err) = frogbench(&["man", "--out", d.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("man pages"), "{out}");
    let main = std::fs::read_to_string(d.join("frogbench.1")).unwrap();
    assert!(main.contains(".TH frogbench 1"));
    for sub in SUBCOMMANDS {
        let p = std::fs::read_to_string(d.join(format!("frogbench-{sub}.1"))).unwrap();
        assert!(p.contains(&format!(".TH frogbench-{sub} 1")), "{sub}: {p}");
    }
    // Nested commands get their own page, and clap's help pseudo-command none.
    let export = std::fs::read_to_string(d.join("frogbench-export.1")).unwrap();
    assert!(export.contains("\\-\\-format"), "{export}");
    assert!(d.join("frogbench-campaign-run.1").is_file());
    assert!(!d.join("frogbench-help.1").exists());
}
