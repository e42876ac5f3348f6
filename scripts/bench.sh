#!/usr/bin/env bash
# Benchmark of the faithful solver (and of fast mode, rows fast-tN, unless
# BENCH_FAST=0) on golden cases 1 (dam break, dynamic boundary, 5123
# particles), 3 (beach with a piston paddle: repulsive-force walls, SPS,
# symplectic, Shepard filter, the seed flume's numerics; 4063), 4 (wedge,
# repulsive-force walls, 6608) and 6 (conservative Riemann solver, floating
# bodies, 5856): a fixed simulated time without frames (release build), at
# 1 and 2 threads, each run interleaved with the others (A B A B ...), the
# median of BENCH_REPEAT rounds, wall time of the whole process (start-up
# included). Prints ms per step and ns per particle-step, and the speed-up
# of each row over the serial run and over the original.
#
#   scripts/bench.sh                  # cases 1, 3, 4, 6
#   BENCH_CASES="1 3" scripts/bench.sh
#   BENCH_FORTRAN=/path/to/sphysics2d-tree scripts/bench.sh
#       also times the original, built from that source tree (the folder
#       holding source/SPHYSICS2D; SPHYSICS_FORTRAN_SRC is taken too) by
#       `sphysics xcheck` into its cache, outside the project, for each
#       case's options, in the same rounds and folder; the row "original"
#       names its binary.
#   SPHYSICS_REF_BIN_3=/path/to/SPHYSICS_2D scripts/bench.sh
#       the same with a binary built elsewhere for that case
#       (SPHYSICS_REF_BIN is taken as SPHYSICS_REF_BIN_1).
#
# Fast mode's issues measure case 1 over its first 0.2 s and case 3 over
# its first 0.3 s (the defaults here):
#   BENCH_CASES="1 3" BENCH_FORTRAN=... scripts/bench.sh
# Knobs: BENCH_REPEAT (default 3), BENCH_THREADS (default "1 2"),
# BENCH_TMAX_<N> (simulated seconds).
#
#   PYSPH=1 BENCH_CASES=1 scripts/bench.sh
#       also times PySPH 1.0b2 (installed on first use into PYSPH_VENV,
#       default target/pysph-venv, from PyPI) on its own example of the same
#       dam break as case 1 (dam_break_2d, Gomez-Gesteira et al. 2010):
#       `pysph run dam_break_2d --tf PYSPH_TF --openmp --disable-output`,
#       PYSPH_TF default 0.2 s, OMP_NUM_THREADS the largest of BENCH_THREADS,
#       after one untimed run that compiles its kernels; BENCH_REPEAT runs,
#       medians. Prints ns per particle-step of the whole process and of its
#       own "Run took" time, and microseconds per particle per simulated
#       second beside fast mode's on case 1 (the two take different time
#       steps).
# Needs the golden data ($SPHYSICS_GOLDEN, default ../shared/golden).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
golden="${SPHYSICS_GOLDEN:-$here/../shared/golden}"
[ -d "$golden/case1" ] || { echo "bench: golden data not found at $golden (set SPHYSICS_GOLDEN)" >&2; exit 1; }
repeat="${BENCH_REPEAT:-3}"
cases="${BENCH_CASES:-1 3 4 6}"
fortran="${BENCH_FORTRAN:-${SPHYSICS_FORTRAN_SRC:-}}"
threads="${BENCH_THREADS:-1 2}"
: "${SPHYSICS_REF_BIN_1:=${SPHYSICS_REF_BIN:-}}"

(cd "$here" && cargo build --release --bin sphysics2d --bin sphysicsgen2d --bin sphysics >&2)
target="${CARGO_TARGET_DIR:-$here/target}/release"

work="$(mktemp -d "${TMPDIR:-/tmp}/sphysics-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT

default_tmax() {
  case "$1" in 1) echo 0.2 ;; 3) echo 0.3 ;; 4) echo 0.033 ;; 6) echo 0.06 ;; *) echo 0.05 ;; esac
}

# A case folder for golden case N: our generator on its steps/ case file
# with tmax changed and out beyond it (no frames, only EPART).
setup() {
  local n="$1" tmax="$2" d="$work/case$1"
  mkdir -p "$d"
  for f in "$golden/case$n"/*; do
    [ -f "$f" ] || continue
    case "$(basename "$f")" in case.txt|timing.txt|README*) ;; *) cp "$f" "$d/" ;; esac
  done
  sed -E "s/^[^[:space:]]+([[:space:]]+.*Input the tmax and out)/$tmax,1000\1/" \
    "$golden/case$n/steps/case.txt" > "$d/case.txt"
  (cd "$d" && "$target/sphysicsgen2d" < case.txt > gen.stdout)
  echo "$d"
}

# One run: prints "seconds steps".
run_one() {
  local d="$1"; shift
  (cd "$d" && rm -f sph.out && t0=$(date +%s.%N) && "$@" > /dev/null &&
   t1=$(date +%s.%N) &&
   steps=$(grep "In poute_2D, itime" sph.out | tail -1 | awk '{print $NF}') &&
   echo "$(echo "$t1 - $t0" | bc -l) $steps")
}

for n in $cases; do
  tv="BENCH_TMAX_$n"; tmax="${!tv:-$(default_tmax "$n")}"
  d=$(setup "$n" "$tmax")
  np=$(sed -n 26p "$d/INDAT" | tr -d ' ')
  labels=(); cmds=()
  for t in $threads; do labels+=("rust-t$t"); cmds+=("$target/sphysics2d --threads $t"); done
  # Fast mode (sphysics2d --fast) in the same rounds, unless BENCH_FAST=0.
  if [ "${BENCH_FAST:-1}" != 0 ]; then
    for t in $threads; do labels+=("fast-t$t"); cmds+=("$target/sphysics2d --fast --threads $t"); done
  fi
  rv="SPHYSICS_REF_BIN_$n"
  ref="${!rv:-}"
  if [ -z "$ref" ] && [ -n "$fortran" ]; then
    # the original for this case's options, linked by the cross-check
    # harness (one step compared; the binary stays in its cache)
    ref=$("$target/sphysics" xcheck --fortran "$fortran" --steps 1 \
      "$golden/case$n/steps/case.txt" 2>&1 | sed -n 's/^solver: .* linked ([^)]*): //p' | head -1)
    [ -x "$ref" ] || { echo "bench: no original built for case $n from $fortran" >&2; exit 1; }
  fi
  if [ -n "$ref" ]; then labels+=("original"); cmds+=("$ref"); fi
  declare -A all=()
  steps=0
  for _ in $(seq "$repeat"); do
    for k in "${!labels[@]}"; do
      # shellcheck disable=SC2086
      r=$(run_one "$d" ${cmds[$k]}); s=${r% *}; steps=${r#* }
      all[${labels[$k]}]="${all[${labels[$k]}]:-} $s"
    done
  done
  declare -A best=()
  for l in "${labels[@]}"; do
    # the median (the lower middle one of an even count)
    best[$l]=$(printf '%s\n' ${all[$l]} | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}')
  done
  if [ "$n" = 1 ]; then
    # for the PySPH comparison below: fast mode at the most threads
    maxt=$(printf '%s\n' $threads | sort -n | tail -1)
    case1_fast="${best[fast-t$maxt]:-}"
    case1_np=$np case1_steps=$steps case1_tmax=$tmax
  fi
  echo "case$n: np = $np, $steps steps (tmax $tmax s), median of $repeat interleaved rounds"
  [ -n "$ref" ] && echo "  original: $ref"
  serial="${best[rust-t1]:-}"
  for l in "${labels[@]}"; do
    s=${best[$l]}
    ms=$(echo "1000 * $s / $steps" | bc -l)
    ns=$(echo "1000000000 * $s / ($steps * $np)" | bc -l)
    extra=""
    [ -n "$serial" ] && [ "$l" != rust-t1 ] && extra="  speed-up over rust-t1 $(echo "$serial / $s" | bc -l | cut -c1-5)"
    [ -n "${best[original]:-}" ] && [ "$l" != original ] &&
      extra="$extra  speed-up over the original $(echo "${best[original]} / $s" | bc -l | cut -c1-5)"
    printf "  %-10s %8.3f s  %7.2f ms/step  %6.0f ns/particle-step%s\n" "$l" "$s" "$ms" "$ns" "$extra"
  done
  unset best all
done

median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

if [ "${PYSPH:-0}" = 1 ]; then
  venv="${PYSPH_VENV:-$here/target/pysph-venv}"
  if [ ! -x "$venv/bin/pysph" ]; then
    echo "bench: installing PySPH 1.0b2 into $venv" >&2
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "pysph==1.0b2" >&2
  fi
  tf="${PYSPH_TF:-0.2}"
  omp=$(printf '%s\n' $threads | sort -n | tail -1)
  pysph() { OMP_NUM_THREADS=$omp "$venv/bin/pysph" run dam_break_2d --openmp --disable-output "$@"; }
  # compiles its kernels into PySPH's cache: not timed
  pysph --tf 0.001 -d "$work/pysph0" > "$work/pysph0.log" 2>&1 ||
    { cat "$work/pysph0.log" >&2; echo "bench: PySPH did not run" >&2; exit 1; }
  walls=(); owns=()
  for _ in $(seq "$repeat"); do
    out="$work/pysph"
    rm -rf "$out"
    t0=$(date +%s.%N)
    pysph --tf "$tf" -d "$out" > "$work/pysph.log" 2>&1
    t1=$(date +%s.%N)
    walls+=("$(echo "$t1 - $t0" | bc -l)")
    owns+=("$(sed -n 's/.*Run took: \([0-9.]*\) secs.*/\1/p' "$work/pysph.log" | tail -1)")
  done
  pnp=$(sed -n 's/^ *Total: \([0-9]*\).*/\1/p' "$work/pysph.log" | head -1)
  # one acceleration evaluation per step
  psteps=$(awk -F, '$3 == "acceleration_eval_0" {print $4}' "$out/profile_info.csv")
  [ -n "$pnp" ] && [ -n "$psteps" ] || { echo "bench: no particle or step count in PySPH's output" >&2; exit 1; }
  w=$(median "${walls[@]}")
  o=$(median "${owns[@]}")
  echo "pysph dam_break_2d (PySPH 1.0b2, $omp OpenMP threads): np = $pnp, $psteps steps (tf $tf s), median of $repeat runs"
  printf "  %-10s %8.3f s  %6.0f ns/particle-step  %7.2f us per particle per simulated second\n" \
    "whole" "$w" "$(echo "1000000000 * $w / ($psteps * $pnp)" | bc -l)" "$(echo "1000000 * $w / ($tf * $pnp)" | bc -l)"
  printf "  %-10s %8.3f s  %6.0f ns/particle-step  %7.2f us per particle per simulated second\n" \
    "its run" "$o" "$(echo "1000000000 * $o / ($psteps * $pnp)" | bc -l)" "$(echo "1000000 * $o / ($tf * $pnp)" | bc -l)"
  if [ -n "${case1_fast:-}" ]; then
    printf "  %-10s %8.3f s  %6.0f ns/particle-step  %7.2f us per particle per simulated second (case 1, whole process)\n" \
      "fast-t$omp" "$case1_fast" "$(echo "1000000000 * $case1_fast / ($case1_steps * $case1_np)" | bc -l)" \
      "$(echo "1000000 * $case1_fast / ($case1_tmax * $case1_np)" | bc -l)"
  fi
fi
