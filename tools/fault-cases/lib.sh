# Helpers of the fault cases (sourced by run.sh before each case's setup, run and checks).
# Every helper works in the current folder: the case's own empty temporary folder.
# $FB is the frogbench binary under test, $REPO the repository.

# A copy of the default session as FILE (default s.toml), passage shortened to -3..3 m.
session() {
    local f=${1:-s.toml}
    sed -e 's/^x_start_m = -15.0/x_start_m = -3.0/' -e 's/^x_end_m = 30.0/x_end_m = 3.0/' \
        "$REPO/sessions/default.toml" >"$f"
}

# set_key FILE SECTION KEY VALUE: KEY = VALUE in [SECTION] of the TOML file FILE (the line
# replaced, or added after the section's header).
set_key() {
    local f=$1 sec=$2 key=$3 val=$4
    awk -v sec="[$sec]" -v key="$key" -v val="$val" '
        BEGIN { inside = 0; done = 0 }
        /^\[/ {
            if (inside && !done) { print key " = " val; done = 1 }
            h = $0; sub(/[ \t]*#.*/, "", h); inside = (h == sec)
        }
        inside && !done && index($0, key " =") == 1 { print key " = " val; done = 1; next }
        { print }
        END { if (inside && !done) print key " = " val }
    ' "$f" >"$f.new" && mv "$f.new" "$f"
}

# A file that looks like /etc/shadow: its first line holds the secret SECRETHASH.
secret_file() {
    printf 'root:$6$SECRETHASH$abcdefgh:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n' >"$1"
}

# The Paper A FE case and its trajectory table copied here (case.toml, traj.csv).
fe_case() {
    sed 's/^file = "wheel_1in9_bspline_kinematic.csv"/file = "traj.csv"/' \
        "$REPO/profiles/tracks/fe_1in9_paper_a_20ms.toml" >case.toml
    cp "$REPO/profiles/tracks/wheel_1in9_bspline_kinematic.csv" traj.csv
}

# A campaign c.toml of one passage on s.toml (written too).
campaign() {
    session s.toml
    printf 'base_session = "s.toml"\nresults = "res"\n[axes]\nwheels = ["S1002"]\n' >"${1:-c.toml}"
}

# A fake sbatch in ./bin that records that it ran (./SBATCH_RAN) and the job script it was
# given (./SBATCH_SCRIPT), and answers a job id as `sbatch --parsable` does.
fake_sbatch() {
    mkdir -p bin
    printf '#!/bin/sh\ntouch "%s/SBATCH_RAN"\nfor a; do [ -f "$a" ] && cp "$a" "%s/SBATCH_SCRIPT"; done\necho 42\n' \
        "$PWD" "$PWD" >bin/sbatch
    chmod +x bin/sbatch
}

is_device() { [ -c "$1" ] || [ -b "$1" ]; }
is_fifo() { [ -p "$1" ]; }

# No temporary file or folder of a writer anywhere below here.
no_temps() { [ -z "$(find . -name '*.tmp' -print -quit)" ]; }

# No lock of a file set left.
no_locks() { [ -z "$(find . -name '*.set.lock' -print -quit)" ]; }

# The number of version folders of set NAME here.
versions() { find . -maxdepth 1 -type d -name "$1.set.v*" | wc -l; }

# The slice files an index names, one a line (quotes removed).
named_slices() { grep -o "'[^']*slice_[0-9]*\.txt'" "$1" | tr -d "'"; }

# set_whole NAME: the file set NAME here reads as one whole write, as frogbench's readers
# take it: the manifest names a version folder carrying the marker; each member at the top
# carrying the manifest's version names slice files that all exist, else the version folder's
# copy of the member names slice files that all exist inside it.
set_whole() {
    local name=$1 m=$1.set v folder member base idx f
    [ -f "$m" ] || { echo "no manifest $m"; return 1; }
    v=$(sed -n 's/^version = \([0-9]*\)$/\1/p' "$m")
    folder=$(sed -n 's/^folder = "\(.*\)"$/\1/p' "$m")
    [ -n "$v" ] && [ -d "$folder" ] || { echo "manifest without its folder"; return 1; }
    grep -qx "frogbench file set '$name' version $v" "$folder/.frogbench-set" ||
        { echo "$folder lacks its marker"; return 1; }
    for member in $(sed -n 's/^members = \[\(.*\)\]$/\1/p' "$m" | tr -d '",'); do
        if grep -q "frogbench file set '$name' version $v\$" "$member" 2>/dev/null; then
            idx=$member base=.
        else
            idx=$folder/$member base=$folder
        fi
        [ -f "$idx" ] || { echo "no $idx"; return 1; }
        [ -n "$(named_slices "$idx")" ] || { echo "$idx names no slices"; return 1; }
        for f in $(named_slices "$idx"); do
            [ -f "$base/$f" ] || { echo "$idx names $f, missing"; return 1; }
        done
    done
}

# loads_crossing STEM: a session whose measured crossing is STEM_nose.slcs and STEM_wing.slcs
# loads (frogbench's own reader, through the manifest).
loads_crossing() {
    session m.toml
    set_key m.toml profiles measured_crossing \
        "[{ path = \"$1_nose.slcs\", body = \"nose_rail\" }, { path = \"$1_wing.slcs\", body = \"wing_rail\" }]"
    "$FB" geometry m.toml --at 300 >/dev/null 2>loads.err || { cat loads.err; return 1; }
}

# A `.slcs` index of N slices (positions 0, 1, 2, ... mm) naming one slice file.
big_index() {
    {
        printf '  0.0 1.0 U_OFFSET U_SCALE\n  %s NSLC\n  0 0 0 NFEAT NKINK NACCEL\n  1 U_INTPOL\n' "$2"
        awk -v n="$2" 'BEGIN { for (i = 0; i < n; i++) printf "  %d.0 '"'"'s.txt'"'"'\n", i }'
    } >"$1"
    printf -- '-20 -6\n-10 -1.5\n0 0\n10 -1.5\n20 -6\n' >s.txt
}

# kill_during SECONDS SIGNAL COMMAND...: starts COMMAND, sends SIGNAL after SECONDS, and returns
# COMMAND's exit status.
kill_during() {
    local t=$1 sig=$2
    shift 2
    "$@" &
    local p=$!
    sleep "$t"
    kill -s "$sig" "$p" 2>/dev/null
    wait "$p"
}

# The length of the longest line of the case's output (stdout and stderr).
longest_line() { awk '{ if (length($0) > n) n = length($0) } END { print n + 0 }' out err; }
