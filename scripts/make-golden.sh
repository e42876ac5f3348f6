#!/usr/bin/env bash
# Rebuilds the reference data of the golden folder (the original's outputs
# for the demonstration cases 1-4 and 6-8) from an SPHysics 2D source tree, the
# way the stored data were made, so anyone can reproduce their provenance:
#
#   scripts/make-golden.sh TREE OUT [CASE...]     (default cases: 1 2 3 4 6 7 8)
#
# TREE holds source/SPHYSICS2D, source/SPHYSICSgen2D and run_directory/CaseN
# (e.g. the unpacked v2.2.000 archive). For every case, in a fresh copy of
# TREE (the generator writes its precision include into the solver's sources):
#   - the repository's CaseN.txt with one change, the compiler choice set to 1
#     (gfortran), CRLF kept -> OUT/caseN/case.txt;
#   - the generator built with its own gfortran makefile (-O3), run in
#     run_directory/CaseN -> OUT/caseN/gen/ (every file it wrote but
#     SPHYSICS.mak, its screen output as gen.stdout, and routines.txt: the
#     routine list of the SPHYSICS.mak it wrote, one a line);
#   - the solver built with `make -f SPHYSICS.mak` (the generated makefile,
#     -O3) and run on the case with the `tmax and out` line set to the tmax of
#     30 steps and out = 0 (a frame after every step) -> OUT/caseN/steps/
#     (frames and EPART gzipped with gzip -9 -n, SHA256SUMS of the plain files);
#   - with RUNS=1 also the run to the case's tmax (case 7 bounded at 6 s), the
#     first ten frames and every tenth kept -> OUT/caseN/run/ (up to an hour a
#     case on a 2-core machine).
# Extra inputs (case 4's wedge table, case 7's paddle file) are copied beside.
#
# Check against the stored data (every file identical but the CPU-time lines):
#   sphysics-diff --stdout $SPHYSICS_GOLDEN/case1/gen OUT/case1/gen
#   sphysics-diff --stdout $SPHYSICS_GOLDEN/case1/steps OUT/case1/steps
# (the prose notes timing.txt and precision.txt are not rebuilt).
set -euo pipefail

if [ $# -lt 2 ]; then
    sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
tree=$(cd "$1" && pwd)
mkdir -p "$2"
out=$(cd "$2" && pwd)
shift 2
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(1 2 3 4 6 7 8)
for t in gfortran make gzip sha256sum; do
    command -v $t >/dev/null || { echo "make-golden: $t is missing (Debian: apt-get install gfortran make)" >&2; exit 2; }
done
[ -d "$tree/source/SPHYSICS2D" ] && [ -d "$tree/source/SPHYSICSgen2D" ] ||
    { echo "make-golden: $tree is not an SPHysics 2D source tree" >&2; exit 2; }

# the tmax of exactly 30 steps per case (the stored steps/ runs)
steps_tmax() {
    case $1 in 1) echo 0.005 ;; 2) echo 0.00235 ;; 3) echo 0.0033 ;; 4) echo 0.0022 ;;
        6) echo 0.0035 ;; 7) echo 0.0046 ;; 8) echo 0.0026 ;; *) echo "no steps tmax for case $1" >&2; exit 2 ;; esac
}

# set_line FILE PATTERN VALUE: the line holding PATTERN gets VALUE in place of
# its leading values (the rest of the line and its CR kept)
set_line() {
    local f=$1 pat=$2 val=$3
    grep -q "$pat" "$f" || { echo "make-golden: no line '$pat' in $f" >&2; exit 1; }
    sed -i "/$pat/s/^[-0-9.,eE+]*/$val/" "$f"
}

# solve KIND TMAXOUT: the case run in run_directory/KIND (the generator on
# OUT/caseN/KIND/case.txt, whose tmax-and-out line gets TMAXOUT unless it is
# empty, then the solver); its outputs into OUT/caseN/KIND/, the frames
# gzipped (steps: all of them; run: the first ten and every tenth)
solve() {
    local kind=$1 tmaxout=$2 r="$t/run_directory/$1" f k
    mkdir -p "$r" "$dest/$kind"
    for e in $extras; do cp "$src/$e" "$r/"; done
    cp "$dest/case.txt" "$dest/$kind/case.txt"
    [ -z "$tmaxout" ] || set_line "$dest/$kind/case.txt" "Input the tmax and out" "$tmaxout"
    (cd "$r" && "$gen" < "$dest/$kind/case.txt" > /dev/null && "$solver" > run.stdout)
    (cd "$r" && sha256sum PART_* EPART DT ENERGY RESTART Floating_Bodies.RESTART MovingBodyHistory.out \
        2>/dev/null > "$dest/$kind/SHA256SUMS")
    for f in INDAT matlabin DT ENERGY RESTART Floating_Bodies.RESTART MovingBodyHistory.out sph.out run.stdout; do
        [ -f "$r/$f" ] && cp "$r/$f" "$dest/$kind/"
    done
    for f in "$r"/PART_*; do
        k=$((10#${f##*_}))
        if [ "$kind" = steps ] || [ $k -le 10 ] || [ $((k % 10)) = 0 ]; then
            gzip -9 -n -c "$f" > "$dest/$kind/$(basename "$f").gz"
        fi
    done
    gzip -9 -n -c "$r/EPART" > "$dest/$kind/EPART.gz"
}

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

for n in "${cases[@]}"; do
    echo "== case $n"
    t="$scratch/tree$n"
    cp -r "$tree" "$t"
    src="$t/run_directory/Case$n"
    dest="$out/case$n"
    rm -rf "$dest"
    mkdir -p "$dest/gen"
    cp "$src/Case$n.txt" "$dest/case.txt"
    set_line "$dest/case.txt" "Which compiler is desired" 1
    extras=$(cd "$src" && ls | grep -v -E "^Case$n(\.txt|_.*\.bat)$" || true)
    for e in $extras; do cp "$src/$e" "$dest/"; done

    (cd "$t/source/SPHYSICSgen2D" && make -s -f SPHYSICSgen_gfortran.mak >/dev/null)
    gen="$t/execs/SPHYSICSgen_2D"

    # gen/: what the generator writes for the case file
    g="$t/run_directory/gen"
    mkdir -p "$g"
    for e in $extras; do cp "$src/$e" "$g/"; done
    (cd "$g" && "$gen" < "$dest/case.txt" > gen.stdout)
    (cd "$g" && for f in *; do
        case " $extras SPHYSICS.mak " in *" $f "*) ;; *) cp "$f" "$dest/gen/" ;; esac
    done)
    awk '/^objects/{on=1}
         on {cont = ($0 ~ /\\[ \t\r]*$/); line = $0; gsub(/\\/, " ", line); sub(/^objects=/, "", line)
             n = split(line, a, /[ \t\r]+/)
             for (i = 1; i <= n; i++) if (a[i] ~ /\.o$/) { sub(/\.o$/, "", a[i]); print a[i] }
             if (!cont) on = 0}' \
        "$g/SPHYSICS.mak" > "$dest/gen/routines.txt"
    cp "$g/SPHYSICS.mak" "$t/source/SPHYSICS2D/"
    (cd "$t/source/SPHYSICS2D" && make -s -f SPHYSICS.mak >/dev/null)
    solver="$t/execs/SPHYSICS_2D"

    # steps/: 30 steps, a frame after each; run/ (RUNS=1): the whole run
    solve steps "$(steps_tmax "$n"),0"
    if [ "${RUNS:-0}" = 1 ]; then
        if [ "$n" = 7 ]; then solve run "6.0,0.040"; else solve run ""; fi
    fi
    rm -rf "$t"
done
echo "make-golden: written to $out"
