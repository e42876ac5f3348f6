#!/usr/bin/env bash
# Validation of the AAU flume's wave generation (not part of `cargo test`):
# builds the flume at spacing DX with a regular wave designed by Biesel's
# transfer function, runs sphysics2d long enough for a few full-height wave
# periods to pass the gauge group nearest the paddle (G1A..G1C) before the
# wave reflected by the wall comes back, and prints the wave height and
# period measured there against the designed ones.
#
# usage: scripts/validate_flume.sh [DX] [OUTDIR]
#   env: H (designed height, m, default 0.06), T (period, s, default 1.0),
#        RAMP (s, default T), WAVES (full periods to analyse, default 4),
#        SPHYSICS_THREADS (solver workers).
# DX defaults to 0.02. Measured on the shared 2-core development machine
# (H = 0.10, T = 2, 11.1 s run, 2 threads): dx = 0.04 28 s CPU (16 s wall)
# per simulated second; dx = 0.02 (four times the particles, half the time
# step) 658 s CPU (577 s wall), so the 0.02 run takes about two hours.
#
# The analysis window is computed, not guessed: the full-height wave leaves
# the paddle at t = RAMP and its energy travels at the group velocity cg of
# linear theory, so it has passed the farthest gauge of the group at
# RAMP + d_far/cg; one period of margin is added. The first reflection
# reaches the group at (paddle-to-wall + wall-to-gauge)/cg, which bounds the
# window from above. Heights are measured two ways: zero up-crossing (mean
# crest-to-trough height of the whole waves in the window, each gauge) and
# `sphysics reflect` (incident height at the wave frequency from the three
# gauges, which also removes anything reflected).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
DX="${1:-0.02}"
OUT="${2:-$root/target/validate_flume_dx$DX}"
H="${H:-0.06}"
T="${T:-1.0}"
RAMP="${RAMP:-$T}"
WAVES="${WAVES:-4}"
DEPTH=0.43 # the description's default still-water depth

cd "$root"
cargo build --release --quiet
bin="${CARGO_TARGET_DIR:-$root/target}/release"

rm -rf "$OUT"
mkdir -p "$OUT"
cd "$OUT"

# The geometry the window needs, read from a description with the defaults:
# paddle rest x, wall x (paddle x + distance), and the G1 gauges' positions
# measured from the wall (Table C.3), as the built PROBES will hold them.
"$bin/sphysics" flume init defaults.toml >/dev/null
read -r XP DIST < <(python3 - <<'EOF'
import tomllib
f = tomllib.load(open("defaults.toml", "rb"))
p = f.get("paddle", {})
print(p.get("x"), p.get("distance"))
EOF
)

# Linear dispersion and group velocity; the analysis window.
read -r L CG T0 T1 TREF TMAX < <(python3 - "$H" "$T" "$RAMP" "$WAVES" "$DEPTH" "$DIST" <<'EOF'
import math, sys, tomllib
H, T, ramp, waves, h, dist = map(float, sys.argv[1:])
g = 9.81
w = 2 * math.pi / T
k = w * w / g
for _ in range(100):  # Newton on w^2 = g k tanh(kh)
    f = g * k * math.tanh(k * h) - w * w
    df = g * math.tanh(k * h) + g * k * h / math.cosh(k * h) ** 2
    k -= f / df
n = 0.5 * (1 + 2 * k * h / math.sinh(2 * k * h))
cg = n * w / k
gauges = {g["name"]: g["position"] for g in tomllib.load(open("defaults.toml", "rb"))["gauge"]}
near = [dist - gauges[n] for n in ("G1A", "G1B", "G1C")]  # distance from the paddle
t0 = ramp + max(near) / cg + T
t1 = t0 + waves * T
tref = (dist + min(gauges[n] for n in ("G1A", "G1B", "G1C"))) / cg
# 0.3 s more: room for the flume's damped start (settle_time)
tmax = math.ceil(t1 * 10) / 10 + 0.4
print(f"{2 * math.pi / k:.4f} {cg:.4f} {t0:.3f} {t1:.3f} {tref:.2f} {tmax:.1f}")
EOF
)
echo "designed: H = $H m, T = $T s, depth $DEPTH m: L = $L m, cg = $CG m/s"
echo "window at G1A..G1C: $T0 .. $T1 s (first reflection back at $TREF s); tmax = $TMAX s"
if python3 -c "import sys; sys.exit(0 if float('$T1') < float('$TREF') else 1)"; then :; else
  echo "validate_flume: the window reaches the reflected wave; shorten WAVES" >&2
  exit 1
fi

cat >FLUME.toml <<EOF
# written by scripts/validate_flume.sh: defaults except the spacing, the run
# length and the designed regular wave
dx = $DX
tmax = $TMAX
out = 1.0

[paddle]
regular = { height = $H, period = $T, ramp = $RAMP }
EOF
"$bin/sphysics" flume build FLUME.toml case | tee build.log
# the paddle starts after the flume's damped start (NUMERICS' settle_time):
# the windows move with it
START=$(sed -n 's/^settle_time = \([0-9.eE+-]*\).*/\1/p' case/NUMERICS)
read -r T0 T1 < <(python3 -c "print(f'{$T0 + ${START:-0}:.3f} {$T1 + ${START:-0}:.3f}')")
cd case
TIMEFORMAT='%R %U %S'
times=$( { time "$bin/sphysics2d" >run.stdout 2>run.stderr; } 2>&1 )
read -r wall user sys <<<"$times"
cd ..
echo "run: $wall s wall, $user s user CPU for $TMAX s simulated" |
  tee run_time.txt
python3 -c "print('per simulated second: %.1f s wall, %.1f s CPU' % ($wall / $TMAX, ($user + $sys) / $TMAX))" |
  tee -a run_time.txt

# Zero up-crossing heights and periods in the window.
python3 - "$T0" "$T1" "$H" "$T" <<'EOF' | tee measured.txt
import csv, sys
t0, t1, H, T = map(float, sys.argv[1:])
rows = list(csv.reader(open("case/gauges.csv")))
names = rows[0][1:]
data = [[float(v) for v in r] for r in rows[1:]]
hs, ts = [], []
for j, name in enumerate(names, 1):
    if not name.startswith("G1"):
        continue
    win = [(r[0], r[j]) for r in data if t0 <= r[0] <= t1]
    mean = sum(v for _, v in win) / len(win)
    up = []  # up-crossing times of the mean level, linearly interpolated
    for (ta, a), (tb, b) in zip(win, win[1:]):
        if a - mean < 0 <= b - mean:
            up.append(ta + (mean - a) / (b - a) * (tb - ta))
    wh = []
    for a, b in zip(up, up[1:]):
        seg = [v for t, v in win if a <= t <= b]
        wh.append(max(seg) - min(seg))
    per = [(b - a) for a, b in zip(up, up[1:])]
    if not wh:
        print(f"{name}: no whole wave in the window")
        continue
    h, p = sum(wh) / len(wh), sum(per) / len(per)
    hs.append(h); ts.append(p)
    print(f"{name}: {len(wh)} waves, H = {h:.4f} m, T = {p:.3f} s")
h, p = sum(hs) / len(hs), sum(ts) / len(ts)
print(f"zero up-crossing, G1 mean: H = {h:.4f} m ({100 * (h / H - 1):+.1f} % of {H}), "
      f"T = {p:.3f} s ({100 * (p / T - 1):+.1f} % of {T})")
EOF

# Incident/reflected separation over the same window.
read -r XA XB XC < <(python3 - <<'EOF'
import tomllib
g = {x["name"]: x["position"] for x in tomllib.load(open("defaults.toml", "rb"))["gauge"]}
print(g["G1A"], g["G1B"], g["G1C"])
EOF
)
"$bin/sphysics" reflect case/gauges.csv --gauges G1A,G1B,G1C --x "$XA,$XB,$XC" \
  --depth "$DEPTH" --period "$T" --start "$T0" --end "$T1" | tee -a measured.txt

"$bin/sphysics" plot case --out plots
echo "figures in $OUT/plots"
