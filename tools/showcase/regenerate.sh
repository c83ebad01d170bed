#!/bin/sh
# Regenerates the README's showcase session, docs/screenshots/optimised_session.toml, with the
# real optimiser: problem II (B-spline nose) by MAM from the reference design of
# sessions/default.toml, saved with its history, then the weight sweep of problem I (3 pairs)
# appended as a second history. Fixed settings (one start, seed 1, the method's default caps),
# so the same binary writes the same file; a few minutes at most on a loaded 2-core machine.
#
# Usage: tools/showcase/regenerate.sh            (builds target/release/frogbench first)
#        FROGBENCH=/path/to/frogbench tools/showcase/regenerate.sh
# `cargo test --release --test showcase_session` then checks that the stored objective is the
# one `frogbench evaluate` computes.
set -eu
cd "$(dirname "$0")/../.."
if [ -z "${FROGBENCH:-}" ]; then
    cargo build --release --quiet --bin frogbench
    FROGBENCH=target/release/frogbench
fi
out=docs/screenshots/optimised_session.toml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
"$FROGBENCH" optimise sessions/default.toml --problem bspline --weights 1,0 \
    --method mam --starts 1 --seed 1 --save "$tmp/optimised.toml"
"$FROGBENCH" pareto "$tmp/optimised.toml" --steps 3 --method mam --starts 1 --seed 1 \
    --save "$tmp/swept.toml"
# The history's session file is the showcase itself, not the temporary copy.
cp "$tmp/swept.toml" "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
