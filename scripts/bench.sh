#!/usr/bin/env bash
# Benchmark of the solver on golden case 1 (dam break, 5123 particles):
# a fixed number of steps (tmax = BENCH_TMAX, default 0.05 s = 295 steps)
# without frames, release build; prints ms per step and ns per
# particle-step (best of BENCH_REPEAT runs, default 3).
#
#   scripts/bench.sh                    # the Rust solver
#   SPHYSICS_REF_BIN=/path/to/SPHYSICS_2D scripts/bench.sh
#                                       # also time a reference binary on the
#                                       # same folder (e.g. the original built
#                                       # for case 1), for a ratio
#
# Needs the golden data ($SPHYSICS_GOLDEN, default ../shared/golden).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
golden="${SPHYSICS_GOLDEN:-$here/../shared/golden}"
case1="$golden/case1"
[ -d "$case1/gen" ] || { echo "bench: golden case1 not found at $case1 (set SPHYSICS_GOLDEN)" >&2; exit 1; }
tmax="${BENCH_TMAX:-0.05}"
repeat="${BENCH_REPEAT:-3}"

(cd "$here" && cargo build --release --bin sphysics2d >&2)
target="${CARGO_TARGET_DIR:-$here/target}"
bin="$target/release/sphysics2d"

work="$(mktemp -d "${TMPDIR:-/tmp}/sphysics-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
for f in IPART gate wavemaker Tsunami_Landslide.txt Floating_Bodies.txt obstacle; do
  cp "$case1/gen/$f" "$work/"
done
# INDAT line 31 is tmax, line 32 out (out > tmax: no frames, only EPART).
sed "31s/.*/   $tmax/;32s/.*/   1000.0/" "$case1/steps/INDAT" > "$work/INDAT"
echo "4  single precision (kind_XZ)" > "$work/PRECISION"
np=$(sed -n 26p "$work/INDAT" | tr -d ' ')

run_one() { # binary -> prints "seconds steps"
  local b="$1" t0 t1 steps
  (cd "$work" && rm -f sph.out && t0=$(date +%s.%N) && "$b" > /dev/null && t1=$(date +%s.%N) &&
   steps=$(grep "In poute_2D, itime" sph.out | tail -1 | awk '{print $NF}') &&
   echo "$(echo "$t1 - $t0" | bc -l) $steps")
}

bench() { # label binary
  local label="$1" b="$2" best="" steps=0 r s n
  for _ in $(seq "$repeat"); do
    r=$(run_one "$b"); s=${r% *}; n=${r#* }
    steps=$n
    if [ -z "$best" ] || [ "$(echo "$s < $best" | bc -l)" = 1 ]; then best=$s; fi
  done
  local ms ns
  ms=$(echo "1000 * $best / $steps" | bc -l)
  ns=$(echo "1000000000 * $best / ($steps * $np)" | bc -l)
  printf "%-10s %d steps, np = %d: best of %d = %.3f s  ->  %.2f ms/step, %.0f ns/particle-step\n" \
    "$label" "$steps" "$np" "$repeat" "$best" "$ms" "$ns"
  echo "$best" > "$work/.best_$label"
}

bench rust "$bin"
if [ -n "${SPHYSICS_REF_BIN:-}" ]; then
  bench reference "$SPHYSICS_REF_BIN"
  echo "ratio rust/reference: $(echo "$(cat "$work/.best_rust") / $(cat "$work/.best_reference")" | bc -l | cut -c1-5)"
fi
