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
for t in "${tests[@]}"; do
  echo "=== $t"
  start=$(date +%s)
  log=$(mktemp)
  if cargo test --release --test solver_run -- --ignored --exact "$t" --nocapture 2>&1 | tee "$log"; then
    status=ok
  else
    status=FAILED
    failed=1
  fi
  grep -q "SKIPPED" "$log" && status="SKIPPED (not ported)"
  grep -q "running 0 tests" "$log" && { status="FAILED (no such test)"; failed=1; }
  rm -f "$log"
  secs=$(( $(date +%s) - start ))
  summary+=("$(printf '%-16s %6d s  %s' "$t" "$secs" "$status")")
  echo "=== $t: $status, ${secs} s wall"
done
echo
echo "golden-full summary (wall time per case):"
printf '%s\n' "${summary[@]}"
exit $failed
