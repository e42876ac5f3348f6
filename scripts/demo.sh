#!/usr/bin/env bash
# Build the release binaries and run a demonstration case end to end in a
# fresh folder: the generator on the case file, then the solver.
# usage: scripts/demo.sh [CASE_FILE] [RUN_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
case_file="${1:-$root/golden/dambreak/case.txt}"
run_dir="${2:-$root/run/$(basename "$(dirname "$case_file")")}"
cargo build --release --manifest-path "$root/Cargo.toml" --bins
bin="$root/target/release"
rm -rf "$run_dir"
mkdir -p "$run_dir"
# extra input files (paddle series, wedge motion) travel with the case file
for f in "$(dirname "$case_file")"/*; do
  case "$(basename "$f")" in case.txt|expected*) ;; *) [ -f "$f" ] && cp "$f" "$run_dir/";; esac
done
cd "$run_dir"
"$bin/sphysicsgen2d" < "$case_file" > gen.stdout
echo "generator: $(head -1 INDAT >/dev/null && wc -l < IPART) particles written to $run_dir"
if [ -x "$bin/sphysics2d" ]; then
  "$bin/sphysics2d" > run.stdout
  echo "solver: $(ls PART_* 2>/dev/null | wc -l) frames, final state in $run_dir/EPART"
fi
