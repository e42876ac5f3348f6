#!/usr/bin/env bash
# The demonstration: build, then a dam break (scripts/demo_case.txt: a 0.95 m
# by 1.95 m water column in a 4 m tank, about 1700 particles) simulated for
# 1 s with a frame every 0.05 s, turned into ParaView files and two PNGs.
#
# It builds with the `test` profile, the one `cargo test` uses (optimised,
# see Cargo.toml), and builds the tests too, so the README's two commands
# share one build.
#
# usage: scripts/demo.sh [CASE_FILE] [RUN_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
case_file="$(cd "$(dirname "${1:-$root/scripts/demo_case.txt}")" && pwd)/$(basename "${1:-$root/scripts/demo_case.txt}")"
run_dir="${2:-$root/run/demo}"
# `cargo test --no-run` builds everything `cargo test` needs (the bins
# included) in one go: the test harnesses and their dependencies compile
# beside the library on the second core, and the README's second command
# then only runs the tests.
cargo test --no-run --manifest-path "$root/Cargo.toml"
target="${CARGO_TARGET_DIR:-$root/target}"
bin="$target/debug/sphysics"
rm -rf "$run_dir"
mkdir -p "$run_dir"
# extra input files (paddle series, wedge motion) travel with the case file
for f in "$(dirname "$case_file")"/*; do
  case "$(basename "$f")" in
    *.txt|*.sh|expected*) ;;
    *) [ -f "$f" ] && cp "$f" "$run_dir/" ;;
  esac
done
start=$(date +%s)
"$bin" gen --dir "$run_dir" "$case_file" > "$run_dir/gen.stdout"
echo "generator: $(wc -l < "$run_dir/IPART") particles in $run_dir"
# The solver's screen lines go to run.stdout as they are written (tail -f it);
# the progress line shows on the terminal (stderr).
"$bin" run "$run_dir" > "$run_dir/run.stdout"
echo "solver: $(ls "$run_dir"/PART_* | wc -l) frames in $(( $(date +%s) - start )) s, final state in $run_dir/EPART"
"$bin" vtu "$run_dir"
"$bin" plot "$run_dir" --color speed --out "$run_dir/plots" > /dev/null
"$bin" plot "$run_dir" --frame 10 --out "$run_dir/plots" > /dev/null
echo
echo "open:"
echo "  paraview $run_dir/vtu/frames.pvd      (colour by p, rho or velocity; type 0 = walls)"
echo "  $run_dir/plots/energy.png"
for p in "$run_dir"/plots/particles_*.png; do echo "  $p"; done
