#!/usr/bin/env bash
# Mutation check (issue 12): corrupt one value of golden case1's inputs at a
# time and see how the programs take it. Each mutant is classified as
#   clean    exit 1 with a message, no panic
#   panic    exit 101 or "panicked" on stderr
#   hang     still running after the timeout, silently
#   slow     still running after the timeout, but the solver said on stderr
#            that it needs more than 10^7 further steps (a legitimate run
#            the original would also grind through, e.g. tmax = 1e30)
#   accepted exit 0 with finite outputs (the original's physics ran on it)
#   wrong    exit 0 but NaN/Infinity in an output file (a silent NaN run)
#   abort    exit 134 (SIGABRT: e.g. an allocation the limit let through)
#   other    any other exit status
# and the counts are printed at the end, with the number of mutants that
# left a truncated file: a frame (PART_*, EPART) with another record count
# than IPART, or a temporary (.NAME.partial, .NAME.sphysics-tmp) left behind.
# An IPART mutant with a record deleted or added keeps its line count here
# (each mutant replaces one field), so the count is a fair check.
#
# Then the classes of issue 27, each mutant one input the tools must refuse
# (an exit 0 there counts as wrongly accepted): RESTART records, flume
# descriptions, the wave tools' options, the memory limit under `ulimit -v`
# and a cgroup-like limit (SPHYSICS_CGROUP_DIR), and every binary with its
# stdout on a closed pipe or /dev/full and its stderr on /dev/full (where
# only a panic, exit 101, is a failure). MUTATE_NEW_ONLY=1 runs only these.
#
# Usage: scripts/mutate.sh [GOLDEN_DIR]   (default ../shared/golden)
# Environment: MUTATE_TIMEOUT (seconds per run, default 60), MUTATE_LIMIT
# (stop after this many mutants), MUTATE_KEEP=1 keeps the work folder,
# MUTATE_SHOW_ACCEPTED=1 names every accepted mutant too.
# Binaries: MUTATE_BIN_DIR if set (e.g. target/debug after `cargo test`,
# whose test profile is optimised), else `cargo build --release`.
set -u
cd "$(dirname "$0")/.."
GOLDEN=${1:-${SPHYSICS_GOLDEN:-../shared/golden}}
TIMEOUT=${MUTATE_TIMEOUT:-60}
LIMIT=${MUTATE_LIMIT:-1000000}
case_dir="$GOLDEN/case1"
[ -d "$case_dir" ] || { echo "mutate.sh: no golden case1 under $GOLDEN" >&2; exit 2; }
if [ -n "${MUTATE_BIN_DIR:-}" ]; then
    bin=$(cd "$MUTATE_BIN_DIR" && pwd)
else
    cargo build --release --quiet || exit 2
    bin=$PWD/target/release
fi
SOLVER=$bin/sphysics2d
GEN=$bin/sphysicsgen2d
work=$(mktemp -d)
trap '[ "${MUTATE_KEEP:-0}" = 1 ] || rm -rf "$work"' EXIT
report() {
    echo "tried ${count[tried]}: clean error ${count[clean]}, panic ${count[panic]}, hang ${count[hang]}," \
        "slow (noted) ${count[slow]}, abort ${count[abort]}, truncated files ${count[truncated]}, accepted ${count[accepted]}," \
        "wrongly accepted (NaN output, or exit 0 on a must-refuse input) ${count[wrong]}, other ${count[other]}"
}
# Stopped early (timeout, Ctrl-C): still report what was tried.
trap 'report; exit 3' TERM INT

declare -A count=([truncated]=0 [tried]=0 [clean]=0 [panic]=0 [hang]=0 [slow]=0 [abort]=0 [accepted]=0 [wrong]=0 [other]=0)
n=0

classify() { # $1 status, $2 stderr file, $3 folder, $4 label
    local st=$1 err=$2 dir=$3 what=$4 kind
    if [ "$st" = 124 ] || [ "$st" = 137 ]; then
        if grep -q "more steps to reach" "$err"; then kind=slow; else kind=hang; fi
    elif [ "$st" = 101 ] || grep -q panicked "$err"; then kind=panic
    elif [ "$st" = 134 ]; then kind=abort
    elif [ "$st" = 1 ]; then kind=clean
    elif [ "$st" = 0 ]; then
        # The solver's outputs (its INDAT and IPART are the mutated
        # inputs); the generator's are INDAT and IPART.
        local outs=("$dir"/PART_* "$dir"/EPART)
        case "$(basename "$dir")" in g*) outs=("$dir"/INDAT "$dir"/IPART) ;; esac
        if grep -lqs -e NaN -e Infinity "${outs[@]}" 2>/dev/null; then
            kind=wrong
        else kind=accepted; fi
    else kind=other; fi
    local cut=0 f want
    if [ -f "$dir/IPART" ]; then
        want=$(wc -l <"$dir/IPART")
        for f in "$dir"/PART_* "$dir"/EPART; do
            [ -f "$f" ] || continue
            [ "$(wc -l <"$f")" = "$want" ] || cut=1
        done
    fi
    if ls -A "$dir" | grep -q -e '\.partial$' -e 'sphysics-tmp'; then cut=1; fi
    if [ $cut = 1 ]; then
        count[truncated]=$((count[truncated] + 1))
        echo "truncated: $what"
    fi
    count[tried]=$((count[tried] + 1))
    count[$kind]=$((count[$kind] + 1))
    [ "$kind" = clean ] || { [ "$kind" = accepted ] && [ "${MUTATE_SHOW_ACCEPTED:-0}" != 1 ]; } ||
        echo "$kind: $what (exit $st): $(head -c 200 "$err")"
}

base=$work/base
mkdir -p "$base"
for f in IPART obstacle wavemaker gate Tsunami_Landslide.txt Floating_Bodies.txt; do
    cp "$case_dir/gen/$f" "$base/"
done
cp "$case_dir/steps/INDAT" "$base/INDAT"
echo "4  single" >"$base/PRECISION"
# A short horizon: a few steps are enough to see NaN or a stall.
sed -i '31s/.*/   1.0E-03/' "$base/INDAT"

values=("0" "-1" "NaN" "Infinity" "1e30" "1e-30" "garbage" "")
# MUTATE_VALUES="0 NaN" replaces the list (no empty value then).
[ -n "${MUTATE_VALUES:-}" ] && read -r -a values <<<"$MUTATE_VALUES"

# Solver: every INDAT line, every value.
lines=$(wc -l <"$base/INDAT")
[ "${MUTATE_NEW_ONLY:-0}" = 1 ] && lines=0
for ((l = 1; l <= lines; l++)); do
    for v in "${values[@]}"; do
        [ $n -ge "$LIMIT" ] && break 2
        n=$((n + 1))
        d=$work/s$n
        cp -r "$base" "$d"
        sed -i "${l}s/.*/   $v/" "$d/INDAT"
        (cd "$d" && timeout "$TIMEOUT" "$SOLVER" -q --threads 1 >/dev/null 2>"$d/err")
        classify $? "$d/err" "$d" "INDAT line $l = '$v'"
        rm -rf "$d"
    done
done

# Solver: IPART records (a boundary and a fluid particle), each field.
recs="3 5000"
[ "${MUTATE_NEW_ONLY:-0}" = 1 ] && recs=""
for rec in $recs; do
    for field in 0 1 2 3 4 5 6; do
        for v in "NaN" "0" "1e30" "garbage" ""; do
            [ $n -ge "$LIMIT" ] && break 3
            n=$((n + 1))
            d=$work/s$n
            cp -r "$base" "$d"
            python3 - "$d/IPART" "$rec" "$field" "$v" <<'EOF'
import sys
p, rec, field, v = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
l = open(p).read().split('\n')
s = l[rec - 1]
l[rec - 1] = s[:16 * field] + '%16s' % v + s[16 * field + 16:]
open(p, 'w').write('\n'.join(l))
EOF
            (cd "$d" && timeout "$TIMEOUT" "$SOLVER" -q --threads 1 >/dev/null 2>"$d/err")
            classify $? "$d/err" "$d" "IPART record $rec field $field = '$v'"
            rm -rf "$d"
        done
    done
done

# Generator: every value token of case1's case file.
case_txt="$case_dir/case.txt"
if [ -f "$case_txt" ] && [ "${MUTATE_NEW_ONLY:-0}" != 1 ]; then
    clines=$(wc -l <"$case_txt")
    for ((l = 1; l <= clines; l++)); do
        for v in "0" "-1" "NaN" "1e30" "garbage"; do
            [ $n -ge "$LIMIT" ] && break 2
            n=$((n + 1))
            d=$work/g$n
            mkdir -p "$d"
            awk -v L="$l" -v V="$v" 'NR == L { $1 = V } { print }' "$case_txt" >"$d/case.txt"
            (cd "$d" && timeout "$TIMEOUT" "$GEN" <case.txt >/dev/null 2>"$d/err")
            classify $? "$d/err" "$d" "case.txt line $l = '$v'"
            rm -rf "$d"
        done
    done
fi

# --- the classes of issue 27 ---------------------------------------------
SPH=$bin/sphysics
DIFF=$bin/sphysics-diff
# must_refuse LABEL CMD...: run in $d; exit 0 is wrongly accepted.
must_refuse() {
    local what=$1 st
    shift
    [ $n -ge "$LIMIT" ] && return
    n=$((n + 1))
    (cd "$d" && timeout "$TIMEOUT" "$@" >/dev/null 2>"$d/err")
    st=$?
    classify_tool "$st" "$d/err" "$what"
}
classify_tool() { # $1 status, $2 stderr file, $3 label
    local st=$1 err=$2 what=$3 kind
    if [ "$st" = 124 ] || [ "$st" = 137 ]; then kind=hang
    elif [ "$st" = 101 ] || grep -qs panicked "$err"; then kind=panic
    elif [ "$st" = 134 ]; then kind=abort
    elif [ "$st" = 0 ]; then kind=wrong
    elif [ "$st" = 1 ] || [ "$st" = 2 ]; then kind=clean
    else kind=other; fi
    count[tried]=$((count[tried] + 1))
    count[$kind]=$((count[$kind] + 1))
    [ "$kind" = clean ] || echo "$kind: $what (exit $st): $(head -c 200 "$err" 2>/dev/null)"
}

# RESTART records a restart (i_restartRun = 1) reads.
for rec in "       7             NaN       2  9.99999975E-05" \
    "       7        Infinity       2  9.99999975E-05" \
    "       7  7.00000010E-04       2             NaN" \
    "       0             NaN       0  9.99999975E-05" \
    "garbage"; do
    d=$work/r$n
    cp -r "$base" "$d"
    sed -i '37s/.*/           1/' "$d/INDAT"
    echo "$rec" >"$d/RESTART"
    must_refuse "RESTART '$rec'" "$SOLVER" -q --threads 1
    rm -rf "$d"
done

# Runs that end silently wrong: CFL 100, a fixed dt of 1 s (tmax 1e-3 here,
# a frame every 5e-4 s).
for edit in '38s/.*/   100.0/' '29s/.*/           0/;30s/.*/   1.0/'; do
    d=$work/t$n
    cp -r "$base" "$d"
    sed -i "32s/.*/   5.00000024E-04/;$edit" "$d/INDAT"
    must_refuse "INDAT sed '$edit'" "$SOLVER" -q --threads 1
    rm -rf "$d"
done

# Memory: particle 5000 at x = 1e5 (a 3.5 GB cell grid) under ulimit -v
# 400 MiB and under a 1 GB cgroup-like limit.
d=$work/m$n
cp -r "$base" "$d"
python3 - "$d/IPART" <<'EOF2'
import sys
p = sys.argv[1]
l = open(p).read().split('\n')
l[4999] = '%16s' % '1.00000000E+05' + l[4999][16:]
open(p, 'w').write('\n'.join(l))
EOF2
must_refuse "IPART x = 1e5 under ulimit -v 409600" sh -c 'ulimit -v 409600 && exec "$0" -q --threads 1' "$SOLVER"
mkdir -p "$d/cg" && echo 1000000000 >"$d/cg/memory.max" && echo 0 >"$d/cg/memory.current"
must_refuse "IPART x = 1e5 under a 1 GB cgroup" env SPHYSICS_CGROUP_DIR="$d/cg" "$SOLVER" -q --threads 1
rm -rf "$d"

# Flume descriptions: one bad value each.
d=$work/flume
mkdir -p "$d"
flume_bad=(
    'cfl = 100.0'
    'depth = 0.5'
    'dx = -0.01'
    'dx = nan'
    'probe_rate = 0.0'
    $'[[gauge]]\nname = "G"\nposition = 50.0'
    $'[[gauge]]\nname = "G"\nposition = -1.0'
    $'[[gauge]]\nname = "G"\nposition = nan'
    $'[[gauge]]\nname = "G"\nposition = 4.0\n[[gauge]]\nname = "G"\nposition = 5.0'
    $'[[gauge]]\nname = "time"\nposition = 4.0'
    $'[[transducer]]\nname = "P"\non = "wall"\nlevel = 5.0\ndiameter = 0.01'
    $'[[transducer]]\nname = "P"\non = "wall"\nlevel = 0.2\ndiameter = -0.01'
    $'[[transducer]]\nname = "P"\non = "platform"\ndistance = 3.0\ndiameter = 0.01'
    $'[[transducer]]\nname = "P"\non = "roof"\ndiameter = 0.01'
    $'[paddle]\nregular = { height = -0.1, period = 2.0, ramp = 2.0 }'
    $'[structure]\nplatform_level = 0.3'
)
for t in "${flume_bad[@]}"; do
    printf '%s\n' "$t" >"$d/F.toml"
    rm -rf "$d/case"
    must_refuse "flume build: $(echo "$t" | tr '\n' ' ')" "$SPH" flume build F.toml case
done

# Wave tools: paddle regular and reflect options.
awk 'BEGIN { print "time,A,B,C"; for (i = 0; i < 4000; i++) { t = i / 100;
    printf "%g,%g,%g,%g\n", t, sin(3*t), sin(3*t - 0.3), sin(3*t - 0.8) } }' >"$d/g.csv"
for a in "--height -0.1 --period 2 --depth 0.5" "--height 0 --period 2 --depth 0.5" \
    "--height nan --period 2 --depth 0.5" "--height 0.1 --period -2 --depth 0.5" \
    "--height 0.1 --period 2 --depth -0.5" "--height 0.1 --period 2 --depth 0.5 --rate 0" \
    "--height 0.1 --period 2 --depth 0.5 --duration -1"; do
    # shellcheck disable=SC2086
    must_refuse "paddle regular $a" "$SPH" paddle regular $a
done
for x in "1,NaN,3" "1,1,3" "1,2,inf" "1,2"; do
    must_refuse "reflect --x $x" "$SPH" reflect g.csv --gauges A,B,C --x "$x" --depth 0.5
done
must_refuse "reflect --gauges A,A,C" "$SPH" reflect g.csv --gauges A,A,C --x 1,2,3 --depth 0.5

# Closed pipes and full streams: only a panic (101) fails here.
cp -r "$base" "$d/A"
cp -r "$base" "$d/B"
sed -i '38s/.*/   0.3/' "$d/B/INDAT"
printers=("$DIFF A B" "$SPH diff A B" "$SPH --help" "$SOLVER --version" "$GEN --help"
    "$SPH paddle regular --height 0.1 --period 2 --depth 0.5" "$SPH reflect g.csv --gauges A,B,C --x 1,2,3 --depth 0.5")
for c in "${printers[@]}"; do
    for how in pipe full errfull; do
        [ $n -ge "$LIMIT" ] && break 2
        n=$((n + 1))
        # shellcheck disable=SC2086
        case $how in
        pipe) (cd "$d" && set -o pipefail && timeout "$TIMEOUT" $c 2>"$d/err" | head -c 0) ;;
        full) (cd "$d" && timeout "$TIMEOUT" $c >/dev/full 2>"$d/err") ;;
        errfull) (cd "$d" && timeout "$TIMEOUT" $c --no-such-option >/dev/null 2>/dev/full) ;;
        esac
        st=$?
        [ "$how" = errfull ] && : >"$d/err"
        # 0 (all written before the pipe closed, or help), 141 (a closed
        # pipe), 1 and 2 are all clean here
        [ "$st" = 0 ] || [ "$st" = 141 ] && st=1
        classify_tool "$st" "$d/err" "$how: $c"
    done
done

report
[ "${count[panic]}" = 0 ] && [ "${count[hang]}" = 0 ] && [ "${count[wrong]}" = 0 ] &&
    [ "${count[truncated]}" = 0 ] && [ "${count[abort]}" = 0 ]
