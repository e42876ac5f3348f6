#!/usr/bin/env bash
# The flume's wave-height study (issue 24; not part of `cargo test`): one
# designed regular wave in the default flume at spacing DX with the numerics
# given as `[numerics]` lines, run until three full-height periods have passed
# the gauge group nearest the structure, then the incident height at each of
# the three gauge groups (G1 1.3 m, G2 5.3 m, G3 13 m from the paddle),
# separated from the wall's reflection by `sphysics reflect`, against the
# designed height, with the run's time.
#
# usage: scripts/flume_study.sh DX NAME ['key = value' ...]
#   e.g. scripts/flume_study.sh 0.04 artificial 'viscosity = "artificial"' 'alpha = 0.01'
#   env: H (designed height, m, default 0.10), T (period, s, default 2.0),
#        RAMP (s, default T), WAVES (periods analysed per group, default 3),
#        SPHYSICS_THREADS (solver workers), OUT (folder, default
#        target/flume_study/dxDX_NAME), EDIT (a shell command run in the
#        built case folder before the run, for options the description has
#        no key for, e.g. EDIT="sed -i '15s/.*/0.0/' INDAT": XSPH off),
#        TOP (top-level description lines, e.g. TOP='h_coefficient = 1.2'),
#        CARGO_TARGET_DIR (where the release build goes; default target).
# Prints one table row (markdown) and leaves study.txt in the folder.
#
# Each group's window is computed from linear theory: the full-height wave
# leaves the paddle at RAMP, its energy travels at the group velocity cg, so
# it has passed the group's farthest gauge at RAMP + d/cg; one period of
# margin, then WAVES periods. The paddle's re-reflection of the wall's wave
# would come back to a group at (2 L + d)/cg (L: paddle to wall); the windows
# end well before it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
DX="${1:?usage: flume_study.sh DX NAME [numerics lines...]}"
NAME="${2:?usage: flume_study.sh DX NAME [numerics lines...]}"
shift 2
H="${H:-0.10}"
T="${T:-2.0}"
RAMP="${RAMP:-$T}"
WAVES="${WAVES:-3}"
OUT="${OUT:-$root/target/flume_study/dx${DX}_$NAME}"

cd "$root"
cargo build --release --quiet
bin="${CARGO_TARGET_DIR:-$root/target}/release"
rm -rf "$OUT"
mkdir -p "$OUT"
cd "$OUT"

"$bin/sphysics" flume init defaults.toml >/dev/null
# windows per group and the run length
read -r TMAX WIN < <(python3 - "$H" "$T" "$RAMP" "$WAVES" <<'EOF'
import math, sys, tomllib
H, T, ramp, waves = map(float, sys.argv[1:])
f = tomllib.load(open("defaults.toml", "rb"))
h, dist = f["depth"], f["paddle"]["distance"]
g, w = 9.81, 2 * math.pi / T
k = w * w / g
for _ in range(100):
    k -= (g * k * math.tanh(k * h) - w * w) / (g * math.tanh(k * h) + g * k * h / math.cosh(k * h) ** 2)
cg = 0.5 * (1 + 2 * k * h / math.sinh(2 * k * h)) * w / k
pos = {x["name"]: x["position"] for x in f["gauge"]}
wins = []
for grp in ("G1", "G2", "G3"):
    names = [n for n in sorted(pos) if n.startswith(grp)]
    d_far = dist - min(pos[n] for n in names)
    d_near = dist - max(pos[n] for n in names)
    t0 = ramp + d_far / cg + T
    t1 = t0 + waves * T
    assert t1 < (2 * dist + d_near) / cg, f"{grp}: window reaches the paddle's re-reflection"
    wins.append(f"{grp}:{','.join(names)}:{','.join(str(pos[n]) for n in names)}:{t0:.3f}:{t1:.3f}")
# 0.3 s more: room for the flume's damped start (settle_time), which the
# windows are moved by once the case is built
tmax = math.ceil(max(float(w.split(':')[4]) for w in wins) * 10) / 10 + 0.4
print(f"{tmax:.1f} {' '.join(wins)}")
EOF
)

{
  echo "# written by scripts/flume_study.sh"
  echo "dx = $DX"
  if [ -n "${TOP:-}" ]; then echo "$TOP"; fi
  echo "tmax = $TMAX"
  echo "out = 1.0"
  echo "[paddle]"
  echo "regular = { height = $H, period = $T, ramp = $RAMP }"
  echo "[numerics]"
  for line in "$@"; do echo "$line"; done
} >FLUME.toml
"$bin/sphysics" flume build FLUME.toml case >build.log
# the paddle starts after the flume's damped start (NUMERICS' settle_time):
# the windows move with it
START=$(sed -n 's/^settle_time = \([0-9.eE+-]*\).*/\1/p' case/NUMERICS)
cd case
if [ -n "${EDIT:-}" ]; then bash -c "$EDIT"; fi
TIMEFORMAT='%R %U %S'
times=$( { time "$bin/sphysics2d" -q >run.stdout 2>run.stderr; } 2>&1 )
read -r wall user sys <<<"$times"
cd ..
np=$(awk '$1 == "particles" {print $2 " particles"; exit}' build.log)

row="| $NAME | $DX |"
for w in $WIN; do
  IFS=: read -r grp names xs t0 t1 <<<"$w"
  read -r t0 t1 < <(python3 -c "print(f'{$t0 + ${START:-0}:.3f} {$t1 + ${START:-0}:.3f}')")
  hi=$("$bin/sphysics" reflect case/gauges.csv --gauges "$names" --x "$xs" \
    --depth "$(python3 -c "import tomllib; print(tomllib.load(open('defaults.toml','rb'))['depth'])")" \
    --period "$T" --start "$t0" --end "$t1" | tee "reflect_$grp.txt" |
    python3 -c "
import re, sys
t = sys.stdin.read()
m = re.search(r'^Hi = ([0-9.eE+-]+) m', t, re.M)
print(m.group(1) if m else 'nan')")
  row="$row $(python3 -c "h=float('$hi'); print(f'{h:.4f} ({100*(h/$H-1):+.0f} %)')") |"
done
row="$row $(python3 -c "print(f'{$user + $sys:.0f} s CPU, {$wall:.0f} s wall for $TMAX s')") |"
{
  echo "designed H = $H m, T = $T s; $np"
  echo "numerics: $*${TOP:+; $TOP}${EDIT:+; edited: $EDIT}"
  echo "$row"
} | tee study.txt
