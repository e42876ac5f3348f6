#!/usr/bin/env bash
# The AAU flume in fast mode, timed (not part of `cargo test`): builds the
# flume with the default description at spacing DX (default 0.01, the
# seed's flume: about 75,000 particles) and the default paddle signal, runs
# `sphysics2d --fast` for TMAX simulated seconds (default 1.0), and prints
# the wall and CPU time, the steps, the cost per step and per particle-step,
# the projected time of a 30 s run (the cost per simulated second times
# 30: the time step stays near its start value while the waves are small),
# and the peak resident memory in bytes per particle (/usr/bin/time's
# maximum resident set, executable included).
#
# usage: scripts/flume_fast.sh [DX] [OUTDIR]
#   env: TMAX (simulated seconds, default 1.0), SPHYSICS_THREADS (workers),
#        FAITHFUL=1 (run the faithful mode instead, for comparison),
#        NUMERICS (lines of the description's [numerics] table, e.g.
#        NUMERICS=$'boundary = "dynamic"\nviscosity = "artificial"\nalpha = 0.01'),
#        TOP (top-level description lines, e.g. TOP='h_coefficient = 1.2').
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
DX="${1:-0.01}"
OUT="${2:-$root/target/flume_fast_dx$DX}"
TMAX="${TMAX:-1.0}"
mode="--fast"
[ "${FAITHFUL:-0}" = 1 ] && mode=""

cd "$root"
cargo build --release --quiet
bin="${CARGO_TARGET_DIR:-$root/target}/release"

rm -rf "$OUT"
mkdir -p "$OUT"
cd "$OUT"
cat >FLUME.toml <<EOF
# written by scripts/flume_fast.sh: the defaults except the spacing and the
# run length
dx = $DX
tmax = $TMAX
out = $TMAX
${TOP:-}
[numerics]
${NUMERICS:-}
EOF
"$bin/sphysics" flume build FLUME.toml case | tee build.log
cd case
np=$(sed -n 26p INDAT | tr -d ' ')
TIMEFORMAT='%R %U %S'
# shellcheck disable=SC2086 # $mode is empty or one flag
times=$( { time /usr/bin/time -f %M -o maxrss.txt "$bin/sphysics2d" $mode >run.stdout 2>run.stderr; } 2>&1 )
read -r wall user sys <<<"$times"
rss=$(tail -1 maxrss.txt)
steps=$(grep "In poute_2D, itime" sph.out | tail -1 | awk '{print $NF}')
cd ..
python3 - "$wall" "$user" "$sys" "$steps" "$np" "$TMAX" "${mode:-faithful}" "$rss" <<'EOF' | tee run_time.txt
import sys
wall, user, sys_, steps, np, tmax = map(float, sys.argv[1:7])
mode = sys.argv[7].lstrip("-")
rss_kb = float(sys.argv[8])
cpu = user + sys_
print(f"flume ({mode} mode): {int(np)} particles, {tmax} s simulated in {int(steps)} steps: "
      f"{wall:.0f} s wall, {cpu:.0f} s CPU")
print(f"per step: {1000 * wall / steps:.1f} ms wall, {1000 * cpu / steps:.1f} ms CPU; "
      f"per particle-step: {1e9 * wall / steps / np:.0f} ns wall, {1e9 * cpu / steps / np:.0f} ns CPU")
print(f"projected 30 s run: {30 * wall / tmax / 3600:.1f} h wall, {30 * cpu / tmax / 3600:.1f} h CPU")
print(f"peak memory: {rss_kb:.0f} kB, {1024 * rss_kb / np:.0f} B/particle")
EOF
