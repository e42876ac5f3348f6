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
#   other    any other exit status
# and the counts are printed at the end, with the number of mutants that
# left a truncated file: a frame (PART_*, EPART) with another record count
# than IPART, or a temporary (.NAME.partial, .NAME.sphysics-tmp) left behind.
# An IPART mutant with a record deleted or added keeps its line count here
# (each mutant replaces one field), so the count is a fair check.
#
# Usage: scripts/mutate.sh [GOLDEN_DIR]   (default ../shared/golden)
# Environment: MUTATE_TIMEOUT (seconds per run, default 60), MUTATE_LIMIT
# (stop after this many mutants), MUTATE_KEEP=1 keeps the work folder.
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
        "slow (noted) ${count[slow]}, truncated files ${count[truncated]}, accepted ${count[accepted]}, wrongly accepted (NaN output) ${count[wrong]}, other ${count[other]}"
}
# Stopped early (timeout, Ctrl-C): still report what was tried.
trap 'report; exit 3' TERM INT

declare -A count=([truncated]=0 [tried]=0 [clean]=0 [panic]=0 [hang]=0 [slow]=0 [accepted]=0 [wrong]=0 [other]=0)
n=0

classify() { # $1 status, $2 stderr file, $3 folder, $4 label
    local st=$1 err=$2 dir=$3 what=$4 kind
    if [ "$st" = 124 ] || [ "$st" = 137 ]; then
        if grep -q "more steps to reach" "$err"; then kind=slow; else kind=hang; fi
    elif [ "$st" = 101 ] || grep -q panicked "$err"; then kind=panic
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
    [ "$kind" = clean ] || [ "$kind" = accepted ] || echo "$kind: $what (exit $st): $(head -c 200 "$err")"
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
for rec in 3 5000; do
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
if [ -f "$case_txt" ]; then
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

report
[ "${count[panic]}" = 0 ] && [ "${count[hang]}" = 0 ] && [ "${count[wrong]}" = 0 ] &&
    [ "${count[truncated]}" = 0 ]
