#!/usr/bin/env bash
# The wall-only flume's standing wave against linear theory (issue 24; not
# part of `cargo test`): a designed regular wave in a shortened flume that
# ends in a plain vertical wall (`[structure] kind = "wall"`), with the
# flume's default numerics. Prints the incident height Hi and the reflection
# coefficient Kr that `sphysics reflect` separates from three gauges in front
# of the wall, and for each wall transducer the dynamic pressure amplitude
# against linear standing-wave theory, rho g Hi cosh k(h+z) / cosh kh (the
# standing wave of height 2 Hi; z from the still surface, negative down).
#
# usage: scripts/standing_wave.sh [DX]          (default DX 0.02)
#   env: H (designed height, m, default 0.08), T (period, s, default 2.0),
#        DIST (paddle to wall, m, default 8.0), RAMP (s, default T),
#        WAVES (periods analysed, default 2), DEPTH (m, default 0.40),
#        NUMERICS (lines of the description's [numerics] table, e.g.
#        NUMERICS='wall_pressure = "extrapolated"'),
#        SPHYSICS_THREADS (solver workers), OUT (folder, default
#        target/standing_wave/dxDX), CARGO_TARGET_DIR (where the release
#        binaries are built).
# Leaves FLUME.toml, the case folder, reflect.txt and standing_wave.txt
# (what it prints) in OUT.
#
# The analysis window, from linear theory (the energy travels at the group
# velocity cg, as in scripts/flume_study.sh): the full-height wave leaves the
# paddle at RAMP, reaches the wall at RAMP + DIST/cg and, reflected, has
# passed the gauge farthest from the wall (x_far) at RAMP + (DIST + x_far)/cg;
# half a period of margin, then WAVES periods. The wall's wave, reflected
# again by the paddle (a piston that absorbs nothing), would come back to
# that gauge from (3 DIST - x_far)/cg on, counted from the start of the
# paddle's motion; the window must end before it. The gauges and the wall
# transducers are analysed over the same window.
#
# The measured amplitude is the first harmonic: the least-squares fit of a
# mean and a sinusoid of period T over the window (scripts/wave_h1.py's
# fit); half the peak-to-peak of p minus its mean is printed beside it, for
# information (it includes the second harmonic, which a standing wave of
# this height carries at every depth).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
DX="${1:-0.02}"
H="${H:-0.08}"
T="${T:-2.0}"
DIST="${DIST:-8.0}"
RAMP="${RAMP:-$T}"
WAVES="${WAVES:-2}"
DEPTH="${DEPTH:-0.40}"
OUT="${OUT:-$root/target/standing_wave/dx$DX}"
tgt="${CARGO_TARGET_DIR:-$root/target}"
case "$tgt" in /*) ;; *) tgt="$root/$tgt" ;; esac

cd "$root"
cargo build --release --quiet
bin="$tgt/release"
rm -rf "$OUT"
mkdir -p "$OUT"
cd "$OUT"

# the wavelength from the project's dispersion solver (Biesel's paddle
# design prints it), then k, cg, the gauges, the transducers and the window
L=$("$bin/sphysics" paddle regular --height "$H" --period "$T" --depth "$DEPTH" \
  --duration 0 -o /dev/null 2>&1 | sed -n 's/.*wavelength L = \([0-9.eE+-]*\) m.*/\1/p')
[ -n "$L" ] || { echo "standing_wave.sh: no wavelength from sphysics paddle" >&2; exit 1; }
read -r TMAX T0 T1 XS < <(python3 - "$L" "$T" "$DEPTH" "$DIST" "$RAMP" "$WAVES" <<'EOF'
import math, sys
L, T, h, dist, ramp, waves = map(float, sys.argv[1:])
k, w = 2 * math.pi / L, 2 * math.pi / T
cg = 0.5 * (1 + 2 * k * h / math.sinh(2 * k * h)) * w / k
# three gauges in front of the wall: the nearest 0.4 m from it, the others
# L/10 and L/4 farther (Mansard & Funke's advice: x12 = L/10, L/6 < x13 <
# L/3 and away from L/5 and 3L/10), so no spacing is near a multiple of L/2
xs = [0.40, 0.40 + L / 10, 0.40 + L / 4]
far = max(xs)
t0 = ramp + (dist + far) / cg + T / 2
t1 = t0 + waves * T
back = (3 * dist - far) / cg
assert t1 < back, f"the window {t0:.2f}-{t1:.2f} s reaches the paddle's re-reflection at {back:.2f} s: lengthen DIST"
# (0.3 s more in tmax: room for the flume's damped start, settle_time)
print(f"{math.ceil(t1 * 10) / 10 + 0.4:.1f} {t0:.3f} {t1:.3f} {','.join(f'{x:.3f}' for x in xs)}")
EOF
)
IFS=, read -r X1 X2 X3 <<<"$XS"
# wall transducers, z from the still surface (negative down); level above the bed
ZS="-0.05 -0.10 -0.15 -0.25 -0.35"

{
  echo "# written by scripts/standing_wave.sh"
  echo "dx = $DX"
  echo "depth = $DEPTH"
  echo "tmax = $TMAX"
  echo "out = 1.0"
  echo "[paddle]"
  echo "distance = $DIST"
  echo "regular = { height = $H, period = $T, ramp = $RAMP }"
  echo "[structure]"
  echo "kind = \"wall\""
  echo "platform_level = 0.70   # the wall's top: far above the standing wave's crests"
  n=0
  for x in "$X1" "$X2" "$X3"; do
    n=$((n + 1))
    printf '[[gauge]]\nname = "G%d"\nposition = %s\n' "$n" "$x"
  done
  for z in $ZS; do
    printf '[[transducer]]\nname = "W%s"\non = "wall"\nlevel = %s\ndiameter = 0.019\n' \
      "${z#-}" "$(python3 -c "print(round($DEPTH + $z, 6))")"
  done
  if [ -n "${NUMERICS:-}" ]; then
    printf '[numerics]\n%s\n' "$NUMERICS"
  fi
} >FLUME.toml
"$bin/sphysics" flume build FLUME.toml case >build.log
# the paddle starts after the flume's damped start (NUMERICS' settle_time):
# the windows move with it
START=$(sed -n 's/^settle_time = \([0-9.eE+-]*\).*/\1/p' case/NUMERICS)
read -r T0 T1 < <(python3 -c "print(f'{$T0 + ${START:-0}:.3f} {$T1 + ${START:-0}:.3f}')")
np=$(awk '$1 == "particles" {print $2; exit}' build.log)
cd case
TIMEFORMAT='%R %U %S'
times=$( { time "$bin/sphysics2d" -q >run.stdout 2>run.stderr; } 2>&1 )
read -r wall user sys <<<"$times"
cd ..

"$bin/sphysics" reflect case/gauges.csv --gauges G1,G2,G3 --x "$X1,$X2,$X3" \
  --depth "$DEPTH" --period "$T" --start "$T0" --end "$T1" >reflect.txt 2>reflect.stderr
python3 - "$root/scripts" "$L" "$T" "$DEPTH" "$T0" "$T1" "$H" "$DX" "$np" "$wall" "$user" "$sys" <<'EOF' | tee standing_wave.txt
import csv, math, re, sys
sys.path.insert(0, sys.argv[1])
from wave_h1 import h1  # 2 x the first-harmonic amplitude of a least-squares fit
L, T, h, t0, t1, H, dx = map(float, sys.argv[2:9])
np_, wall, user, sys_ = sys.argv[9], float(sys.argv[10]), float(sys.argv[11]), float(sys.argv[12])
text = open("reflect.txt").read()
def val(key):
    m = re.search(rf"^{key} = ([0-9.eE+-]+)", text, re.M)
    return float(m.group(1)) if m else float("nan")
hi, hr, kr = val("Hi"), val("Hr"), val("Kr")
k, w = 2 * math.pi / L, 2 * math.pi / T
rho, g = 1000.0, 9.81
rows = list(csv.reader(open("case/pressure.csv")))
names = rows[0][1:]
data = [[float(v) for v in r] for r in rows[1:] if t0 <= float(r[0]) <= t1]
print(f"designed H = {H} m, T = {T} s, depth {h} m, dx = {dx} m; L = {L:.4f} m, kh = {k * h:.4f}")
print(f"{np_} particles; run {wall:.0f} s wall, {user + sys_:.0f} s CPU")
print(f"window {t0:.2f} - {t1:.2f} s")
print(f"sphysics reflect: Hi = {hi:.4f} m, Hr = {hr:.4f} m, Kr = {kr:.3f}  (bound: Kr >= 0.9)")
# linear_Pa is the issue's theory, full reflection (a standing wave of
# height 2 Hi); linear_partial_Pa the same for the reflection measured,
# a wall amplitude of (Hi + Hr) / 2, for information.
print("transducer,z_m,mean_Pa,first_harmonic_Pa,half_peak_to_peak_Pa,linear_Pa,ratio,"
      "linear_partial_Pa,ratio_partial")
for j, n in enumerate(names):
    z = -float(n[1:])
    series = [(r[0], r[j + 1]) for r in data]
    p = [v for _, v in series]
    mean = sum(p) / len(p)
    a1 = 0.5 * h1(series, w)
    hpp = 0.5 * (max(p) - min(p))
    depth_factor = math.cosh(k * (h + z)) / math.cosh(k * h)
    lin = rho * g * hi * depth_factor
    part = rho * g * 0.5 * (hi + hr) * depth_factor
    note = "  (emerges in troughs: linear theory does not hold)" if lin > rho * g * -z else ""
    print(f"{n},{z:.2f},{mean:.1f},{a1:.1f},{hpp:.1f},{lin:.1f},{a1 / lin:.3f},"
          f"{part:.1f},{a1 / part:.3f}{note}")
EOF
