#!/usr/bin/env bash
# The structure figures the architecture issue asks for, measured from the
# source tree (not part of `cargo test`): the public struct with the most
# public fields, the functions longer than 80 lines, the files longer than
# 600 lines, the faithful solver modules that import fast mode, and the
# README's length. Functions are counted from their `fn` line to the line
# that closes them at the same indentation (rustfmt's layout).
#
# usage: scripts/structure_counts.sh [--list]   (--list names every function and file)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
python3 - "${1:-}" <<'EOF'
import os, re, sys
listing = sys.argv[1] == "--list"
files = []
for d, _, fs in os.walk("src"):
    files += [os.path.join(d, f) for f in fs if f.endswith(".rs")]
files.sort()

struct_fields = []   # (count, file, name)
long_fns = []        # (lines, file, name)
long_files = []      # (lines, file)
for p in files:
    lines = open(p, encoding="utf-8").read().split("\n")
    if len(lines) > 600:
        long_files.append((len(lines), p))
    i = 0
    while i < len(lines):
        l = lines[i]
        m = re.match(r"^(\s*)pub struct (\w+)[^;(]*\{\s*$", l)
        if m:
            ind, n, j = m.group(1), 0, i + 1
            while j < len(lines) and not lines[j].startswith(ind + "}"):
                if re.match(r"^\s*pub(\([^)]*\))? \w+\s*:", lines[j]):
                    n += 1
                j += 1
            struct_fields.append((n, p, m.group(2)))
        m = re.match(r"^(\s*)(pub(\([^)]*\))? )?(const )?(unsafe )?(extern \"C\" )?fn (\w+)", l)
        if m and not l.rstrip().endswith(";"):
            ind, j = m.group(1), i + 1
            while j < len(lines) and not (lines[j].startswith(ind + "}") and len(lines[j].rstrip()) == len(ind) + 1):
                j += 1
            if j - i + 1 > 80:
                long_fns.append((j - i + 1, p, m.group(7)))
        i += 1

faithful_fast = []
for p in files:
    # solver/mod.rs holds the state (fast mode's caches among it) and
    # solver/backend.rs is the seam that chooses between the two modes.
    if (p.startswith("src/solver/") and "/fast/" not in p
            and not p.endswith(("solver/mod.rs", "solver/backend.rs"))):
        for k, l in enumerate(open(p, encoding="utf-8")):
            if re.search(r"\bfast::|super::fast\b|solver::fast\b", l) and not l.strip().startswith("//"):
                faithful_fast.append(p)
                break

struct_fields.sort(reverse=True)
long_fns.sort(reverse=True)
long_files.sort(reverse=True)
readme = sum(1 for _ in open("README.md", encoding="utf-8"))
n, p, name = struct_fields[0]
print(f"largest public struct: {name} ({p}), {n} public fields")
print(f"public structs over 60 public fields: {sum(1 for s in struct_fields if s[0] > 60)}")
print(f"functions over 80 lines: {len(long_fns)}"
      + (f" (longest {long_fns[0][2]} in {long_fns[0][1]}, {long_fns[0][0]} lines)" if long_fns else ""))
print(f"files over 600 lines: {len(long_files)}"
      + (f" (longest {long_files[0][1]}, {long_files[0][0]} lines)" if long_files else ""))
print(f"faithful solver modules that name fast mode: {len(faithful_fast)}")
print(f"README lines: {readme}")
if listing:
    print("\nfunctions over 80 lines:")
    for n, p, name in long_fns:
        print(f"  {n:5}  {p}  {name}")
    print("\nfiles over 600 lines:")
    for n, p in long_files:
        print(f"  {n:5}  {p}")
    print("\nfaithful solver modules that name fast mode:")
    for p in faithful_fast:
        print(f"  {p}")
EOF
