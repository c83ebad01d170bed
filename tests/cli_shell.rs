//! Shell conventions of the CLI: clap's whole message for a refused command line (exit 2,
//! the tool's prefix).

mod common;

use common::bad_usage;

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
