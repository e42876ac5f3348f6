#!/usr/bin/env bash
# How the solver's cost grows with the particle count: golden case 1 (the
# dam break) generated at smaller spacings (about 5k, 75k, 300k and 1M
# particles by default), or the AAU flume built at smaller spacings
# (SCALING_CASE=flume), each run in the chosen modes for a short stretch
# without frames. Prints ns per particle-step (user CPU and wall) and the
# peak resident memory in bytes per particle.
#
# The start-up (reading IPART, the first neighbour lists) is taken out by
# running each case twice, for STEPS_A and STEPS_B steps' worth of simulated
# time, and dividing the difference of the times by the difference of the
# step counts. Peak memory is the longer run's maximum resident set
# (/usr/bin/time), divided by the particle count, so it includes the
# executable and the fixed tables (it overstates small cases).
#
# usage: scripts/scaling.sh [OUTDIR]
#   env: SCALING_CASE  "case1" (default) or "flume"
#        SCALING_DX    spacings (m); case 1: default "0.03 0.0078 0.0039 0.002";
#                      the flume: default "0.04 0.01 0.005 0.0025" (about 5k,
#                      75k, 300k and 1.2M particles with the seed's walls)
#        SCALING_MODES case 1: "faithful" and "fast" (default both);
#                      the flume: "seed-faithful" (the seed's numerics:
#                      repulsive-force walls, laminar + SPS, in the faithful
#                      mode), "seed-fast" (the same numerics in fast mode) and
#                      "default-fast" (the flume's defaults: the dynamic
#                      boundary with density diffusion); default
#                      "seed-fast default-fast"
#        SCALING_THREADS (default 2), STEPS_A (default 10), STEPS_B (default 30)
#        SPHYSICS_GOLDEN (default ../shared/golden): where case1/case.txt is.
# Case 1: the spacings replace the case's 0.03 m in its spacing line and in
# the water column's lower-left corner (which is one spacing from the walls).
# The flume: `sphysics flume build` of the default description with dx and
# the numerics of the mode; each mode is its own case folder, as the
# numerics change the particles (the dynamic boundary's rows).
set -euo pipefail
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
CASE="${SCALING_CASE:-case1}"
OUT="${1:-$root/target/scaling}"
THREADS="${SCALING_THREADS:-2}"
STEPS_A="${STEPS_A:-10}"
STEPS_B="${STEPS_B:-30}"
case "$CASE" in
  case1)
    golden="${SPHYSICS_GOLDEN:-$root/../shared/golden}"
    case_txt="$golden/case1/case.txt"
    [ -f "$case_txt" ] || { echo "scaling: $case_txt not found (set SPHYSICS_GOLDEN)" >&2; exit 1; }
    DXS="${SCALING_DX:-0.03 0.0078 0.0039 0.002}"
    MODES="${SCALING_MODES:-faithful fast}"
    ;;
  flume)
    DXS="${SCALING_DX:-0.04 0.01 0.005 0.0025}"
    MODES="${SCALING_MODES:-seed-fast default-fast}"
    ;;
  *) echo "scaling: SCALING_CASE must be case1 or flume, not '$CASE'" >&2; exit 1 ;;
esac
for mode in $MODES; do
  case "$CASE:$mode" in
    case1:faithful | case1:fast | flume:seed-faithful | flume:seed-fast | flume:default-fast) ;;
    *) echo "scaling: no mode '$mode' for $CASE (see the usage at the top of $0)" >&2; exit 1 ;;
  esac
done

(cd "$root" && cargo build --release --quiet --bin sphysicsgen2d --bin sphysics2d --bin sphysics)
bin="${CARGO_TARGET_DIR:-$root/target}/release"
mkdir -p "$OUT"

# One run: $1 case dir, $2 mode, $3 tmax -> "wall user maxrss_kB steps".
# A flume folder's NUMERICS names its mode, so only case 1 takes a flag.
run_one() {
  local dir=$1 mode=$2 tmax=$3 flags=(--threads "$THREADS")
  [ "$mode" = fast ] && flags+=(--fast)
  # INDAT line 31 is tmax, line 32 the frame interval (beyond tmax: no frames).
  sed -i "31s/.*/   $tmax/;32s/.*/   1000.0/" "$dir/INDAT"
  rm -f "$dir/sph.out"
  (cd "$dir" && /usr/bin/time -f "%e %U %M" -o .time "$bin/sphysics2d" "${flags[@]}" >/dev/null 2>.stderr)
  local steps
  steps=$(grep "In poute_2D, itime" "$dir/sph.out" | tail -1 | awk '{print $NF}')
  echo "$(cat "$dir/.time") $steps"
}

# A case folder for spacing $1 and mode $2 in folder $3.
make_case() {
  local dx=$1 mode=$2 dir=$3 numerics
  rm -rf "$dir"
  mkdir -p "$dir"
  if [ "$CASE" = case1 ]; then
    # Lines 18 (spacing) and 28-29 (the water column's corner) carry 0.03.
    sed -e "18s/^0\.03,0\.03/$dx,$dx/" -e "28s/^0\.03,/$dx,/" -e "29s/^0\.03,/$dx,/" \
      "$case_txt" >"$dir/case.txt"
    (cd "$dir" && "$bin/sphysicsgen2d" <case.txt >gen.stdout)
    return
  fi
  case "$mode" in
    seed-faithful) numerics=$'mode = "faithful"\nboundary = "repulsive"\nviscosity = "laminar_sps"' ;;
    seed-fast) numerics=$'mode = "fast"\nboundary = "repulsive"\nviscosity = "laminar_sps"' ;;
    *) numerics='' ;;
  esac
  printf 'dx = %s\ntmax = 0.01\nout = 1000.0\n[numerics]\n%s\n' "$dx" "$numerics" >"$dir/FLUME.toml"
  "$bin/sphysics" flume build "$dir/FLUME.toml" "$dir/case" >"$dir/build.log"
}

# The steps' length at the start: case 1's is about CFL h / c0; the
# flume's sound speed and h follow its numerics, so it is read from a run
# of a few steps (its first step is about 0.0135 dx s at the defaults).
first_dt() {
  local dir=$1 mode=$2 dx=$3 probe
  if [ "$CASE" = case1 ]; then
    python3 -c "import math; h = 0.92 * math.sqrt(2) * $dx; print(0.2 * h / (10 * math.sqrt(9.81 * 2)))"
  else
    local t
    t=$(python3 -c "print(0.04 * $dx)")
    probe=$(run_one "$dir" "$mode" "$t")
    python3 -c "print($t / max(int('$probe'.split()[3]), 1))"
  fi
}

printf "%-8s %8s %-13s %7s %12s %12s %10s\n" dx particles mode steps "user ns/ps" "wall ns/ps" "B/particle"
first_mode=${MODES%% *}
for dx in $DXS; do
  for mode in $MODES; do
    if [ "$CASE" = case1 ]; then
      dir="$OUT/dx$dx"
      [ "$mode" = "$first_mode" ] && make_case "$dx" "$mode" "$dir"
    else
      make_case "$dx" "$mode" "$OUT/flume-dx$dx-$mode"
      dir="$OUT/flume-dx$dx-$mode/case"
    fi
    np=$(sed -n 26p "$dir/INDAT" | tr -d ' ')
    dt=$(first_dt "$dir" "$mode" "$dx")
    read -r wa ua _ sa < <(run_one "$dir" "$mode" "$(python3 -c "print($STEPS_A * $dt)")")
    read -r wb ub rss sb < <(run_one "$dir" "$mode" "$(python3 -c "print($STEPS_B * $dt)")")
    python3 - "$dx" "$np" "$mode" "$wa" "$ua" "$sa" "$wb" "$ub" "$sb" "$rss" <<'EOF'
import sys
dx, np_, mode = sys.argv[1], int(sys.argv[2]), sys.argv[3]
wa, ua, sa, wb, ub, sb, rss = map(float, sys.argv[4:])
ds = sb - sa
if ds <= 0:
    sys.exit(f"scaling: no extra steps between the two runs at dx = {dx}")
print(f"{dx:<8} {np_:>8} {mode:<13} {int(ds):>7} {1e9 * (ub - ua) / (ds * np_):>12.0f} "
      f"{1e9 * (wb - wa) / (ds * np_):>12.0f} {1024 * rss / np_:>10.0f}")
EOF
  done
done
