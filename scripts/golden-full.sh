#!/usr/bin/env bash
# The full standard runs of the golden cases (tests/solver_run.rs, the
# `caseN_run_full` tests, #[ignore]d in `cargo test`): each case's whole run
# against $SPHYSICS_GOLDEN/caseN/run/ (kept frames, EPART, DT, ENERGY,
# RESTART, ... and SHA256SUMS of every frame). One case at a time, with its
# wall time; cases not ported yet print SKIPPED and pass.
# usage: scripts/golden-full.sh [N ...]   (default: every caseN_run_full test)
# Takes minutes per case (case1 about 6, case7 about an hour).
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
if [ -z "${SPHYSICS_GOLDEN:-}" ] && [ ! -d "$root/../shared/golden" ]; then
  echo "golden-full: set SPHYSICS_GOLDEN to the golden data folder" >&2
  exit 2
fi
export SPHYSICS_GOLDEN_REQUIRED=1
cargo test --release --test solver_run --no-run || exit 2
if [ $# -gt 0 ]; then
  tests=()
  for n in "$@"; do tests+=("case${n}_run_full"); done
else
  mapfile -t tests < <(cargo test --release --test solver_run -- --ignored --list 2>/dev/null |
    sed -n 's/^\(case[0-9]*_run_full\): test$/\1/p')
fi
summary=()
failed=0
TIMEFORMAT='%R %U'
exec 3>&1
for t in "${tests[@]}"; do
  echo "=== $t"
  log=$(mktemp)
  # `time` reports wall and user CPU seconds (the test process and the
  # generator and solver it waits for); the test's output goes to the
  # terminal through fd 3 and to $log.
  times=$( { time (cargo test --release --test solver_run -- --ignored --exact "$t" --nocapture 2>&1 |
    tee "$log" >&3; exit "${PIPESTATUS[0]}"); } 2>&1 )
  rc=$?
  wall=${times%% *}
  user=${times##* }
  if [ $rc -eq 0 ]; then status=ok; else status=FAILED; failed=1; fi
  grep -q "SKIPPED" "$log" && status="SKIPPED (not ported yet)"
  grep -q "running 0 tests" "$log" && { status="FAILED (no such test)"; failed=1; }
  rm -f "$log"
  summary+=("$(printf '%-16s %8s s wall %8s s user  %s' "$t" "$wall" "$user" "$status")")
  echo "=== $t: $status, ${wall} s wall, ${user} s user CPU"
done
echo
echo "golden-full summary (per case):"
printf '%s\n' "${summary[@]}"
exit $failed
