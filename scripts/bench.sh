#!/usr/bin/env bash
# Benchmark of the faithful solver (and of fast mode, rows fast-tN, unless
# BENCH_FAST=0) on golden cases 1 (dam break, dynamic
# boundary, 5123 particles), 4 (wedge, repulsive-force walls, 6608) and 6
# (conservative Riemann solver, floating bodies, 5856): a fixed simulated
# time without frames (release build), at 1 and 2 threads, each run
# interleaved with the others (A B A B ...), best of BENCH_REPEAT rounds.
# Prints ms per step and ns per particle-step, and the speed-up of each
# thread count over the serial run.
#
#   scripts/bench.sh                  # cases 1, 4, 6
#   BENCH_CASES="1" scripts/bench.sh  # case 1 only
#   SPHYSICS_REF_BIN_1=/path/to/SPHYSICS_2D scripts/bench.sh
#       also times a reference binary built for that case (e.g. the
#       original, built in a scratch folder for case 1; this script never
#       builds one) in the same rounds and folder, and prints the ratio.
#       SPHYSICS_REF_BIN is taken as SPHYSICS_REF_BIN_1.
#
# Fast mode's issue measures case 1 over its first 0.2 s:
#   BENCH_CASES=1 BENCH_TMAX_1=0.2 SPHYSICS_REF_BIN_1=... scripts/bench.sh
# Knobs: BENCH_REPEAT (default 3), BENCH_THREADS (default "1 2"),
# BENCH_TMAX_<N> (simulated seconds; defaults about 300 steps per case).
# Needs the golden data ($SPHYSICS_GOLDEN, default ../shared/golden).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
golden="${SPHYSICS_GOLDEN:-$here/../shared/golden}"
[ -d "$golden/case1" ] || { echo "bench: golden data not found at $golden (set SPHYSICS_GOLDEN)" >&2; exit 1; }
repeat="${BENCH_REPEAT:-3}"
cases="${BENCH_CASES:-1 4 6}"
threads="${BENCH_THREADS:-1 2}"
: "${SPHYSICS_REF_BIN_1:=${SPHYSICS_REF_BIN:-}}"

(cd "$here" && cargo build --release --bin sphysics2d --bin sphysicsgen2d >&2)
target="${CARGO_TARGET_DIR:-$here/target}/release"

work="$(mktemp -d "${TMPDIR:-/tmp}/sphysics-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT

default_tmax() {
  case "$1" in 1) echo 0.05 ;; 4) echo 0.033 ;; 6) echo 0.06 ;; *) echo 0.05 ;; esac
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
  if [ -n "${!rv:-}" ]; then labels+=("reference"); cmds+=("${!rv}"); fi
  declare -A best=()
  steps=0
  for _ in $(seq "$repeat"); do
    for k in "${!labels[@]}"; do
      # shellcheck disable=SC2086
      r=$(run_one "$d" ${cmds[$k]}); s=${r% *}; steps=${r#* }
      b="${best[${labels[$k]}]:-}"
      if [ -z "$b" ] || [ "$(echo "$s < $b" | bc -l)" = 1 ]; then best[${labels[$k]}]=$s; fi
    done
  done
  echo "case$n: np = $np, $steps steps (tmax $tmax s), best of $repeat interleaved rounds"
  serial="${best[rust-t1]:-}"
  for l in "${labels[@]}"; do
    s=${best[$l]}
    ms=$(echo "1000 * $s / $steps" | bc -l)
    ns=$(echo "1000000000 * $s / ($steps * $np)" | bc -l)
    extra=""
    [ -n "$serial" ] && [ "$l" != rust-t1 ] && extra="  speed-up over rust-t1 $(echo "$serial / $s" | bc -l | cut -c1-5)"
    [ -n "${best[reference]:-}" ] && [ "$l" != reference ] &&
      extra="$extra  speed-up over reference $(echo "${best[reference]} / $s" | bc -l | cut -c1-5)"
    printf "  %-10s %8.3f s  %7.2f ms/step  %6.0f ns/particle-step%s\n" "$l" "$s" "$ms" "$ns" "$extra"
  done
  unset best
done
