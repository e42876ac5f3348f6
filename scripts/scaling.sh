#!/usr/bin/env bash
# How the solver's cost grows with the particle count: golden case 1 (the
# dam break) generated at smaller spacings (about 5k, 75k, 300k and 1M
# particles by default), each run in the faithful and the fast mode for a
# short stretch without frames. Prints ns per particle-step (user CPU and
# wall) and the peak resident memory in bytes per particle.
#
# The start-up (reading IPART, the first neighbour lists) is taken out by
# running each case twice, for STEPS_A and STEPS_B steps' worth of simulated
# time, and dividing the difference of the times by the difference of the
# step counts. Peak memory is the longer run's maximum resident set
# (/usr/bin/time), divided by the particle count, so it includes the
# executable and the fixed tables (it overstates small cases).
#
# usage: scripts/scaling.sh [OUTDIR]
#   env: SCALING_DX   spacings (m), default "0.03 0.0078 0.0039 0.002"
#        SCALING_MODES default "faithful fast"
#        SCALING_THREADS (default 2), STEPS_A (default 10), STEPS_B (default 30)
#        SPHYSICS_GOLDEN (default ../shared/golden): where case1/case.txt is.
# The spacings replace the case's 0.03 m in its spacing line and in the
# water column's lower-left corner (which is one spacing from the walls).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
golden="${SPHYSICS_GOLDEN:-$root/../shared/golden}"
case_txt="$golden/case1/case.txt"
[ -f "$case_txt" ] || { echo "scaling: $case_txt not found (set SPHYSICS_GOLDEN)" >&2; exit 1; }
OUT="${1:-$root/target/scaling}"
DXS="${SCALING_DX:-0.03 0.0078 0.0039 0.002}"
MODES="${SCALING_MODES:-faithful fast}"
THREADS="${SCALING_THREADS:-2}"
STEPS_A="${STEPS_A:-10}"
STEPS_B="${STEPS_B:-30}"

(cd "$root" && cargo build --release --quiet --bin sphysicsgen2d --bin sphysics2d)
bin="${CARGO_TARGET_DIR:-$root/target}/release"
mkdir -p "$OUT"

# One run: $1 case dir, $2 mode, $3 tmax -> "wall user maxrss_kB steps"
run_one() {
  local dir=$1 mode=$2 tmax=$3 flags=(--threads "$THREADS")
  [ "$mode" = fast ] && flags+=(--fast)
  # INDAT line 31 is tmax, line 32 the frame interval (beyond tmax: no frames).
  sed -i "31s/.*/   $tmax/;32s/.*/   1000.0/" "$dir/INDAT"
  rm -f "$dir/sph.out"
  (cd "$dir" && /usr/bin/time -f "%e %U %M" -o .time "$bin/sphysics2d" "${flags[@]}" >/dev/null)
  local steps
  steps=$(grep "In poute_2D, itime" "$dir/sph.out" | tail -1 | awk '{print $NF}')
  echo "$(cat "$dir/.time") $steps"
}

printf "%-8s %8s %-9s %7s %12s %12s %10s\n" dx particles mode steps "user ns/ps" "wall ns/ps" "B/particle"
for dx in $DXS; do
  dir="$OUT/dx$dx"
  rm -rf "$dir"
  mkdir -p "$dir"
  # Lines 18 (spacing) and 28-29 (the water column's corner) carry 0.03.
  sed -e "18s/^0\.03,0\.03/$dx,$dx/" -e "28s/^0\.03,/$dx,/" -e "29s/^0\.03,/$dx,/" \
    "$case_txt" >"$dir/case.txt"
  (cd "$dir" && "$bin/sphysicsgen2d" <case.txt >gen.stdout)
  np=$(sed -n 26p "$dir/INDAT" | tr -d ' ')
  # The first time step of the variable-dt scheme is about CFL h / c0; a
  # tmax of k such steps gives roughly k steps (the count is read back).
  dt=$(python3 -c "import math; h = 0.92 * math.sqrt(2) * $dx; print(0.2 * h / (10 * math.sqrt(9.81 * 2)))")
  for mode in $MODES; do
    read -r wa ua _ sa < <(run_one "$dir" "$mode" "$(python3 -c "print($STEPS_A * $dt)")")
    read -r wb ub rss sb < <(run_one "$dir" "$mode" "$(python3 -c "print($STEPS_B * $dt)")")
    python3 - "$dx" "$np" "$mode" "$wa" "$ua" "$sa" "$wb" "$ub" "$sb" "$rss" <<'EOF'
import sys
dx, np_, mode = sys.argv[1], int(sys.argv[2]), sys.argv[3]
wa, ua, sa, wb, ub, sb, rss = map(float, sys.argv[4:])
ds = sb - sa
if ds <= 0:
    sys.exit(f"scaling: no extra steps between the two runs at dx = {dx}")
print(f"{dx:<8} {np_:>8} {mode:<9} {int(ds):>7} {1e9 * (ub - ua) / (ds * np_):>12.0f} "
      f"{1e9 * (wb - wa) / (ds * np_):>12.0f} {1024 * rss / np_:>10.0f}")
EOF
  done
done
