#!/usr/bin/env bash
# Fast mode against the faithful mode on golden case 1 (dam break, 5123
# particles): the first BENCH_TMAX seconds (default 0.05 s = 295 steps)
# without frames, release build, at 1 and 2 threads (BENCH_THREADS). Prints
# wall and user-CPU ms per step and ns per particle-step, best of
# BENCH_REPEAT runs (default 3), and checks that fast mode wrote the same
# EPART at every thread count.
#
# Kept apart from scripts/bench.sh, which the thread-count benchmarks use.
# On a shared machine the wall times follow the other jobs' load; the user
# CPU times are the steadier figure.
#
# Needs the golden data ($SPHYSICS_GOLDEN, default ../shared/golden).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
golden="${SPHYSICS_GOLDEN:-$here/../shared/golden}"
case1="$golden/case1"
[ -d "$case1/gen" ] || { echo "bench_fast: golden case1 not found at $case1 (set SPHYSICS_GOLDEN)" >&2; exit 1; }
tmax="${BENCH_TMAX:-0.05}"
repeat="${BENCH_REPEAT:-3}"
threads="${BENCH_THREADS:-1 2}"

# SPHYSICS_BIN: an already built sphysics2d instead (e.g. target/debug/,
# which the optimised test profile builds).
if [ -n "${SPHYSICS_BIN:-}" ]; then
  bin="$SPHYSICS_BIN"
else
  (cd "$here" && cargo build --release --bin sphysics2d >&2)
  bin="${CARGO_TARGET_DIR:-$here/target}/release/sphysics2d"
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/sphysics-bench-fast.XXXXXX")"
trap 'rm -rf "$work"' EXIT
for f in IPART gate wavemaker Tsunami_Landslide.txt Floating_Bodies.txt obstacle; do
  cp "$case1/gen/$f" "$work/"
done
# INDAT line 31 is tmax, line 32 out (out > tmax: no frames, only EPART).
sed "31s/.*/   $tmax/;32s/.*/   1000.0/" "$case1/steps/INDAT" > "$work/INDAT"
echo "4  single precision (kind_XZ)" > "$work/PRECISION"
np=$(sed -n 26p "$work/INDAT" | tr -d ' ')

run_one() { # args... -> prints "wall user steps"
  (cd "$work" && rm -f sph.out &&
   /usr/bin/time -f "%e %U" -o "$work/.time" "$bin" "$@" > /dev/null &&
   steps=$(grep "In poute_2D, itime" sph.out | tail -1 | awk '{print $NF}') &&
   echo "$(cat "$work/.time") $steps")
}

printf "%-9s %-3s %6s  %9s %9s  %11s %11s\n" mode thr steps "wall ms" "user ms" "wall ns/ps" "user ns/ps"
for t in $threads; do
  for mode in faithful fast; do
    flags=(--threads "$t"); [ "$mode" = fast ] && flags+=(--fast)
    bw=""; bu=""; steps=0
    for _ in $(seq "$repeat"); do
      read -r w u steps < <(run_one "${flags[@]}")
      if [ -z "$bw" ] || [ "$(echo "$w < $bw" | bc -l)" = 1 ]; then bw=$w; fi
      if [ -z "$bu" ] || [ "$(echo "$u < $bu" | bc -l)" = 1 ]; then bu=$u; fi
    done
    [ "$mode" = fast ] && cp "$work/EPART" "$work/.epart_fast_$t"
    printf "%-9s %-3s %6d  %9.2f %9.2f  %11.0f %11.0f\n" "$mode" "$t" "$steps" \
      "$(echo "1000 * $bw / $steps" | bc -l)" "$(echo "1000 * $bu / $steps" | bc -l)" \
      "$(echo "1000000000 * $bw / ($steps * $np)" | bc -l)" "$(echo "1000000000 * $bu / ($steps * $np)" | bc -l)"
  done
done
first=""
for f in "$work"/.epart_fast_*; do
  if [ -z "$first" ]; then first=$f; elif ! cmp -s "$first" "$f"; then
    echo "bench_fast: fast-mode EPART differs between thread counts ($first, $f)" >&2; exit 1; fi
done
echo "fast-mode EPART identical at threads: $threads"
