#!/usr/bin/env bash
# Runs the fault cases of cases.txt against a frogbench binary, each in its own empty
# temporary folder under `timeout` and a `ulimit -v` cap, and prints per-class counts
# (passed / failed / skipped). Exit status 1 when any case failed, 2 on bad usage.
#
#   tools/fault-cases/run.sh [--quick] [--bin PATH] [--class CLASS] [--case ID] [--list]
#
# --quick runs the cases marked `quick: yes` (the bounded form CI runs, tests/fault_cases.rs).
# The binary defaults to target/release/frogbench of the repository. Case format: cases.txt.
set -u

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$here/../.." && pwd)
FB=$REPO/target/release/frogbench
quick=0 only_class="" only_case="" list=0
while [ $# -gt 0 ]; do
    case $1 in
    --quick) quick=1 ;;
    --bin) FB=$2; shift ;;
    --class) only_class=$2; shift ;;
    --case) only_case=$2; shift ;;
    --list) list=1 ;;
    *) echo "usage: $0 [--quick] [--bin PATH] [--class CLASS] [--case ID] [--list]" >&2; exit 2 ;;
    esac
    shift
done
case $FB in /*) ;; *) FB=$PWD/$FB ;; esac
[ -x "$FB" ] || { echo "fault-cases: no frogbench binary at $FB (build it, or give --bin)" >&2; exit 2; }
export FB REPO
LIB=$here/lib.sh
VMEM_KB=${FAULT_VMEM_KB:-4194304}    # 4 GiB of address space per case
root=0; [ "$(id -u)" = 0 ] && root=1

declare -A passed failed skipped
classes=()
failures=()
after_merge=()

count() { # count KIND CLASS
    local -n tab=$1
    [ -n "${passed[$2]+x}${failed[$2]+x}${skipped[$2]+x}" ] || classes+=("$2")
    passed[$2]=${passed[$2]:-0}; failed[$2]=${failed[$2]:-0}; skipped[$2]=${skipped[$2]:-0}
    tab[$2]=$((tab[$2] + 1))
}

# Unmounts whatever a case mounted inside its folder, then removes the folder.
remove_case_dir() {
    local d=$1 m
    for m in $(awk -v d="$d" 'index($2, d) == 1 { print $2 }' /proc/mounts 2>/dev/null | sort -r); do
        umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null
    done
    rm -rf -- "$d"
}

run_case() {
    local id=$c_id class=$c_class
    [ -n "$only_class" ] && [ "$class" != "$only_class" ] && return
    [ -n "$only_case" ] && [ "$id" != "$only_case" ] && return
    [ $quick = 1 ] && [ "$c_quick" != yes ] && return
    if [ $list = 1 ]; then printf '%-28s %-10s quick=%s\n' "$id" "$class" "${c_quick:-no}"; return; fi
    local why=""
    case " $c_needs " in
    *" root "*) [ $root = 1 ] || why="needs root (device nodes or a tmpfs inside its folder)" ;;
    esac
    case " $c_needs " in
    *" tmux "*) command -v tmux >/dev/null || why="needs tmux" ;;
    esac
    if [ -n "$why" ]; then
        count skipped "$class"
        echo "skip $id: $why"
        return
    fi
    local dir
    dir=$(mktemp -d "${TMPDIR:-/tmp}/fb-fault-$id.XXXXXX")
    local problems=() rc
    if [ -n "$c_setup" ]; then
        (cd "$dir" && timeout -k 5 60 bash -c "source '$LIB'; $c_setup" >setup.out 2>&1) ||
            problems+=("setup failed: $(head -c 300 "$dir/setup.out" 2>/dev/null)")
    fi
    if [ ${#problems[@]} = 0 ]; then
        (cd "$dir" && timeout -k 5 "${c_timeout:-30}" bash -c \
            "source '$LIB'; ulimit -v $VMEM_KB; $c_run" >"$dir/out" 2>"$dir/err" </dev/null)
        rc=$?
        [ $rc = 124 ] || [ $rc = 137 ] && problems+=("timed out after ${c_timeout:-30} s")
        case $c_exit in
        "" | any) ;;
        nonzero) [ $rc != 0 ] || problems+=("exit 0, expected non-zero") ;;
        *) [ "$rc" = "$c_exit" ] || problems+=("exit $rc, expected $c_exit") ;;
        esac
        local p
        for p in "${c_says[@]}"; do
            cat "$dir/out" "$dir/err" | grep -qF -- "$p" || problems+=("output lacks \"$p\"")
        done
        for p in "${c_hides[@]}"; do
            cat "$dir/out" "$dir/err" | grep -qF -- "$p" && problems+=("output shows \"$p\"")
        done
        for p in "${c_checks[@]}"; do
            local said
            said=$(cd "$dir" && timeout -k 5 60 bash -c "source '$LIB'; $p" 2>&1) ||
                problems+=("check failed: $p${said:+ ($said)}")
        done
    fi
    [ -n "$c_cleanup" ] && (cd "$dir" && bash -c "source '$LIB'; $c_cleanup" >/dev/null 2>&1)
    if [ ${#problems[@]} = 0 ]; then
        count passed "$class"
        echo "ok   $id"
    else
        count failed "$class"
        local tag=""
        [ -n "$c_after" ] && { tag=" [expected to pass after the merge of: $c_after]"; after_merge+=("$id"); }
        echo "FAIL $id$tag"
        printf '       %s\n' "${problems[@]}"
        [ -s "$dir/err" ] && echo "       stderr: $(head -c 300 "$dir/err" | tr '\n' ' ')"
        failures+=("$id")
    fi
    remove_case_dir "$dir"
}

reset_case() {
    c_id="" c_class="" c_quick="" c_needs="" c_setup="" c_run="" c_exit="" c_after=""
    c_timeout="" c_cleanup=""
    c_says=() c_hides=() c_checks=()
}

reset_case
start=$(date +%s)
while IFS= read -r line || [ -n "$line" ]; do
    case $line in
    "#"*) continue ;;
    "")
        [ -n "$c_id" ] && run_case
        reset_case
        continue ;;
    esac
    key=${line%%:*}
    val=${line#*: }
    case $key in
    id) c_id=$val ;;
    class) c_class=$val ;;
    quick) c_quick=$val ;;
    needs) c_needs=$val ;;
    setup) c_setup=${c_setup:+$c_setup; }$val ;;
    run) c_run=${c_run:+$c_run; }$val ;;
    exit) c_exit=$val ;;
    says) c_says+=("$val") ;;
    hides) c_hides+=("$val") ;;
    check) c_checks+=("$val") ;;
    after) c_after=$val ;;
    timeout) c_timeout=$val ;;
    cleanup) c_cleanup=$val ;;
    *) echo "cases.txt: unknown field '$key' in: $line" >&2; exit 2 ;;
    esac
done <"$here/cases.txt"
[ -n "$c_id" ] && run_case
[ $list = 1 ] && exit 0

echo
printf '%-12s %7s %7s %8s\n' class passed failed skipped
tp=0 tf=0 ts=0
for c in "${classes[@]}"; do
    printf '%-12s %7d %7d %8d\n' "$c" "${passed[$c]}" "${failed[$c]}" "${skipped[$c]}"
    tp=$((tp + passed[$c])) tf=$((tf + failed[$c])) ts=$((ts + skipped[$c]))
done
printf '%-12s %7d %7d %8d   (%d s)\n' total $tp $tf $ts $(($(date +%s) - start))
[ ${#after_merge[@]} -gt 0 ] && echo "failed, expected to pass after a merge: ${after_merge[*]}"
[ $tf = 0 ]
