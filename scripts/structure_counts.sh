#!/usr/bin/env bash
# The structure figures the architecture issue asks for, measured from the
# source tree (not part of `cargo test`): the public struct with the most
# public fields, the functions longer than 80 lines, the files longer than
# 600 lines, the faithful solver modules that import fast mode, the solver
# methods that take the whole state (`&mut self` in an `impl Sph`), the
# free functions that take it whole (`&mut Common`), and the README's length. Functions are counted from their `fn` line to the line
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

# Methods of the solver (`impl ... Sph<X>` blocks) that take `&mut self`,
# i.e. the whole state, and free functions that take `&mut Common<X>` whole
# (the pair sweeps' take/restore/finish hooks left out: they hand the state
# to the sweep by design).
sph_mut = []         # (file, name)
common_mut = []      # (file, name)
for p in files:
    lines = open(p, encoding="utf-8").read().split("\n")
    depth, in_sph = 0, False
    for l in lines:
        if not in_sph and re.match(r"^impl(<[^>]*>)?\s+(crate::solver::)?Sph<", l):
            in_sph, depth = True, 0
        if in_sph:
            m = re.search(r"fn (\w+)\s*(<[^>]*>)?\(\s*&mut self", l)
            if m and depth == 1:
                sph_mut.append((p, m.group(1)))
            depth += l.count("{") - l.count("}")
            if depth <= 0 and "}" in l:
                in_sph = False
    if not p.startswith("src/solver/common/"):
        text = open(p, encoding="utf-8").read()
        for m in re.finditer(r"fn (\w+)\s*(<[^(]*?>)?\(([^)]*)\)", text):
            if m.group(1) not in ("take", "restore", "finish") and "&mut Common<" in m.group(3):
                common_mut.append((p, m.group(1)))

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

# Import circles between modules: an edge from a file's module to every
# module its paths name (crate::a::b, super::x, and plain child paths),
# resolved to the longest module that has a file. An edge from a module to
# one of its ancestors is left out (a child naming its parent's types is
# how a Rust module tree is built), so a circle is one between modules
# neither of which contains the other, e.g. probes <-> solver.
def module_of(path):
    parts = path[len("src/"):-len(".rs")].split("/")
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return tuple(parts)
mods = {module_of(p): p for p in files if not p.startswith("src/bin/")}
def resolve(segs):
    for k in range(len(segs), 0, -1):
        if tuple(segs[:k]) in mods:
            return tuple(segs[:k])
    return None
edges = {m: set() for m in mods}
for m, p in mods.items():
    text = open(p, encoding="utf-8").read()
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"#\[cfg\(test\)\]\s*mod tests\s*\{.*", "", text, flags=re.S)
    for path in re.findall(r"\b((?:crate|super|self)(?:::\w+)+)", text):
        segs = path.split("::")
        if segs[0] == "crate":
            base = []
        else:
            base = list(m) if p.endswith(("mod.rs", "lib.rs")) else list(m)
            # a file's own module is `m`; `super` from it is its parent
            if segs[0] == "super":
                base = base[:-1]
            segs_rest = segs[1:]
            while segs_rest and segs_rest[0] == "super":
                base = base[:-1]
                segs_rest = segs_rest[1:]
            segs = ["crate"] + segs_rest
        t = resolve(base + segs[1:])
        if t is None or t == m or m[:len(t)] == t:
            continue
        edges[m].add(t)
# strongly connected components (Tarjan)
index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]
sys.setrecursionlimit(10000)
def strong(v):
    index[v] = low[v] = counter[0]; counter[0] += 1
    stack.append(v); on.add(v)
    for w in edges[v]:
        if w not in index:
            strong(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v:
                break
        if len(comp) > 1:
            sccs.append(sorted("::".join(c) or "crate" for c in comp))
for v in sorted(edges):
    if v not in index:
        strong(v)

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
print(f"import circles (groups of modules that import each other): {len(sccs)}")
print(f"solver methods taking the whole state (&mut self on Sph): {len(sph_mut)}"
      f" in {len(set(p for p, _ in sph_mut))} files;"
      f" free functions taking &mut Common: {len(common_mut)}")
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
    print("\nsolver methods taking the whole state:")
    for p, n in sph_mut:
        print(f"  {p}  {n}")
    print("\nfree functions taking &mut Common:")
    for p, n in common_mut:
        print(f"  {p}  {n}")
    print("\nimport circles:")
    for c in sccs:
        print("  " + " <-> ".join(c))
EOF
