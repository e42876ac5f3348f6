#!/usr/bin/env bash
# Case 1 (dam break) surge front, fast mode against the faithful mode and
# against Koshizuka & Oka (1996). Not part of CI: it runs both modes for
# 0.76 s of simulated time (about 4,500 steps each).
#
# Surge front: the largest x of the fluid body still connected to the
# column along x (fluid particles sorted by x; the front is where the next
# particle is more than 2h further on, so detached drops do not count),
# minus the column's origin offset 0.03 m (the K&O tank starts at x = 0).
# Frames every 0.02 s; the K&O points up to 0.74 s (the last one, at 4.13 m,
# lies beyond the 4 m tank). Prints the front of both modes at each frame,
# the largest fast-vs-faithful difference in dx, and the mean and largest
# relative difference against K&O, with the front taken as the simulation's
# x (the convention in which the faithful mode's reference figures, mean
# 3.1 %, max 6.6 %, and fast mode's goal, <= 4 % and <= 8 %, are stated;
# docs/validation.md) and minus the column's origin offset.
#
# Needs the golden data ($SPHYSICS_GOLDEN) and the validation data
# ($SPHYSICS_VALIDATION, default ../shared/validation).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
golden="${SPHYSICS_GOLDEN:-$here/../shared/golden}"
valid="${SPHYSICS_VALIDATION:-$here/../shared/validation}"
case1="$golden/case1"
[ -d "$case1/gen" ] || { echo "validate_fast: golden case1 not found at $case1" >&2; exit 1; }
[ -f "$valid/koshizuka_oka_1996_dam_tip.tsv" ] || { echo "validate_fast: no K&O data in $valid" >&2; exit 1; }
threads="${THREADS:-2}"

# SPHYSICS_BIN: an already built sphysics2d instead.
if [ -n "${SPHYSICS_BIN:-}" ]; then
  bin="$SPHYSICS_BIN"
else
  (cd "$here" && cargo build --release --bin sphysics2d >&2)
  bin="${CARGO_TARGET_DIR:-$here/target}/release/sphysics2d"
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/sphysics-validate-fast.XXXXXX")"
trap 'rm -rf "$work"' EXIT
for mode in faithful fast; do
  mkdir -p "$work/$mode"
  cp "$case1/gen/"* "$work/$mode/"
  sed -i "31s/.*/   0.76/" "$work/$mode/INDAT"
  echo "4  single precision (kind_XZ)" > "$work/$mode/PRECISION"
  flags=(--threads "$threads" --quiet); [ "$mode" = fast ] && flags+=(--fast)
  (cd "$work/$mode" && "$bin" "${flags[@]}" > run.stdout)
done
python3 - "$work" "$valid/koshizuka_oka_1996_dam_tip.tsv" <<'PY'
import glob, os, sys
work, ko_path = sys.argv[1], sys.argv[2]
def indat(d):
    v = [l.split() for l in open(os.path.join(d, "INDAT"))]
    return v
ind = indat(os.path.join(work, "faithful"))
nb = int(ind[26][0]); h = float(ind[24][0]); dx = float(ind[21][0])
def front(path):
    xs = sorted(float(l.split()[0]) for k, l in enumerate(open(path)) if k >= nb)
    f = xs[0]
    for a, b in zip(xs, xs[1:]):
        if b - a > 2 * h:
            break
        f = b
    return f - 0.03
def fronts(mode):
    out = []
    for p in sorted(glob.glob(os.path.join(work, mode, "PART_*"))):
        k = int(p.rsplit("_", 1)[1])
        out.append((0.02 * k, front(p)))
    return out
fa, fs = fronts("faithful"), fronts("fast")
ko = [tuple(map(float, l.split())) for l in open(ko_path) if l[0].isdigit()]
ko = [(t, x) for t, x in ko if t <= 0.745]
def at(series, t):
    for (t0, x0), (t1, x1) in zip(series, series[1:]):
        if t0 <= t <= t1:
            return x0 + (x1 - x0) * (t - t0) / (t1 - t0)
    return None
print("   t      faithful   fast    (m, front - 0.03)")
worst = 0.0
for (t, a), (_, b) in zip(fa, fs):
    worst = max(worst, abs(a - b))
    print(f"{t:6.2f}  {a:8.4f}  {b:8.4f}")
print(f"fast vs faithful: largest front difference {worst / dx:.3f} dx up to {fa[-1][0]:.2f} s")
# Against K&O in both conventions: the front as the simulation's x (how the
# faithful mode's 3.1 % / 6.6 % and fast mode's 4 % / 8 % goal are stated),
# and minus the column's origin offset (the K&O column starts at x = 0).
for offset, what in ((0.0, "front as x"), (0.03, "front - 0.03 m")):
    for name, s in (("faithful", fa), ("fast", fs)):
        s = [(t, x + 0.03 - offset) for t, x in s]
        rel = [abs(at(s, t) - x) / x for t, x in ko if at(s, t) is not None]
        print(f"{name} vs Koshizuka & Oka ({what}): {len(rel)} points, "
              f"mean {100 * sum(rel) / len(rel):.1f} %, max {100 * max(rel):.1f} %")
PY
