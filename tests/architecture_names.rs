//! Every Rust item ARCHITECTURE.md names resolves in the source tree.
//!
//! The map from Fortran routines to Rust items is only useful while its
//! names are real, and a rename or a removal does not touch the doc. This
//! test takes every backticked path of the form `a::b` (and the macros
//! named `name!`) out of ARCHITECTURE.md and looks for each one's
//! definition under src/: the leading segments that name a module must be
//! a file (`a/b.rs` or `a/b/mod.rs`, from the crate root or, for the doc's
//! shortened paths, anywhere below it), the last segment must be defined
//! in that module (a `fn`, type, trait, const, module, field or variant),
//! and a type between them (`Sph` in `dalrymple::Sph::ac_fast_dalrymple`)
//! must be defined somewhere. A path with no module prefix is looked for
//! in the whole tree.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The source files, each with its path relative to src/ (as `/`-joined
/// module segments: `solver/fast/verlet.rs`) and its text.
struct Tree {
    files: Vec<(String, String)>,
}

impl Tree {
    fn load(root: &Path) -> Tree {
        fn walk(dir: &Path, root: &Path, out: &mut Vec<(String, String)>) {
            let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
                .unwrap()
                .map(|e| e.unwrap().path())
                .collect();
            entries.sort();
            for p in entries {
                if p.is_dir() {
                    walk(&p, root, out);
                } else if p.extension().is_some_and(|e| e == "rs") {
                    let rel = p.strip_prefix(root).unwrap().to_string_lossy();
                    out.push((rel.replace('\\', "/"), std::fs::read_to_string(&p).unwrap()));
                }
            }
        }
        let mut files = Vec::new();
        walk(root, root, &mut files);
        Tree { files }
    }

    /// The files that a module path names (relative paths may start at any
    /// depth); for a `mod.rs` module, its whole folder, since its items may
    /// live in submodules it re-exports.
    fn module_files(&self, segs: &[&str]) -> Vec<&str> {
        let joined = segs.join("/");
        let as_file = format!("{}.rs", joined);
        let as_dir = format!("{}/mod.rs", joined);
        let ends = |f: &str, tail: &str| f == tail || f.ends_with(&format!("/{}", tail));
        let mut out = Vec::new();
        for (f, text) in &self.files {
            if ends(f, &as_file) {
                out.push(text.as_str());
            } else if ends(f, &as_dir) {
                let dir = &f[..f.len() - "mod.rs".len()];
                for (g, t) in &self.files {
                    if g.starts_with(dir) {
                        out.push(t.as_str());
                    }
                }
            }
        }
        // The crate's top-level modules `lib.rs` declares (`solver`, `gen`,
        // `memory`, ...) are the files above; `crate::` is the root itself.
        out
    }

    fn all(&self) -> Vec<&str> {
        self.files.iter().map(|(_, t)| t.as_str()).collect()
    }
}

fn is_ident_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Whether `text` defines `name`: an item (fn, struct, enum, trait, type,
/// const, static, mod, union, macro_rules), a struct field (`name:` at the
/// start of a line) or an enum variant (`Name,` `Name(` `Name {` `Name =`
/// at the start of a line), or an item a macro makes (`powc!(powc32, f32)`);
/// comment lines do not count.
fn defines(text: &str, name: &str) -> bool {
    const KEYWORDS: &[&str] = &[
        "fn ",
        "struct ",
        "enum ",
        "trait ",
        "type ",
        "const ",
        "static ",
        "mod ",
        "union ",
        "macro_rules! ",
    ];
    let upper = name.starts_with(|c: char| c.is_ascii_uppercase());
    for line in text.lines() {
        let l = line.trim_start();
        if l.starts_with("//") {
            continue;
        }
        // Items, after any visibility and qualifiers.
        for kw in KEYWORDS {
            let mut from = 0;
            while let Some(k) = l[from..].find(kw) {
                let at = from + k;
                from = at + kw.len();
                let before_ok = at == 0 || !is_ident_char(l[..at].chars().last().unwrap());
                let rest = &l[at + kw.len()..];
                if before_ok
                    && rest.starts_with(name)
                    && !rest[name.len()..].starts_with(is_ident_char)
                {
                    return true;
                }
            }
        }
        // Items a macro makes, named as its first argument
        // (`powc!(powc32, f32);`).
        if let Some(k) = l.find(&format!("!({}", name)) {
            let after = &l[k + 2 + name.len()..];
            if k > 0
                && is_ident_char(l[..k].chars().last().unwrap())
                && after.starts_with([',', ')'])
            {
                return true;
            }
        }
        // Fields and variants.
        let l = l
            .strip_prefix("pub(crate) ")
            .or_else(|| l.strip_prefix("pub(super) "))
            .or_else(|| l.strip_prefix("pub "))
            .unwrap_or(l);
        if let Some(rest) = l.strip_prefix(name) {
            let rest = rest.trim_start();
            let field = rest.starts_with(':') && !rest.starts_with("::");
            let variant = upper && rest.starts_with([',', '(', '{', '=']);
            if field || variant {
                return true;
            }
        }
    }
    false
}

/// The names a doc gives in backticks: each leading `a::b::c` path (with
/// `a::b::c/d` as the sibling `a::b::d`), and each `name!` macro.
fn names(doc: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (k, span) in doc.split('`').enumerate() {
        if k % 2 == 0 {
            continue;
        }
        let span = span.trim();
        let path: String = span
            .chars()
            .take_while(|&c| is_ident_char(c) || c == ':')
            .collect();
        let path = path.trim_end_matches(':');
        let segs: Vec<&str> = path.split("::").collect();
        let ok = segs.len() >= 2
            && segs.iter().all(|s| {
                !s.is_empty() && s.chars().all(is_ident_char) && !s.starts_with(char::is_numeric)
            });
        if ok {
            out.insert(path.to_string());
            // `fortran::intrinsics::powc32/powc64`: the siblings.
            let mut rest = &span[path.len()..];
            while let Some(r) = rest.strip_prefix('/') {
                let sib: String = r.chars().take_while(|&c| is_ident_char(c)).collect();
                if sib.is_empty() {
                    break;
                }
                let parent = &path[..path.len() - segs.last().unwrap().len()];
                out.insert(format!("{}{}", parent, sib));
                rest = &r[sib.len()..];
            }
        } else if let Some(m) = span.strip_suffix('!') {
            if !m.is_empty() && m.chars().all(is_ident_char) {
                out.insert(span.to_string());
            }
        }
    }
    out
}

/// Why `name` does not resolve in `tree`, or None if it does.
fn unresolved(tree: &Tree, name: &str) -> Option<String> {
    if let Some(m) = name.strip_suffix('!') {
        let def = format!("macro_rules! {}", m);
        let found = tree.all().iter().any(|t| t.contains(&def));
        return (!found).then(|| format!("no {}", def));
    }
    let segs: Vec<&str> = name.split("::").collect();
    let segs: &[&str] = if segs[0] == "crate" {
        &segs[1..]
    } else {
        &segs
    };
    // The longest prefix that names a module.
    let (module, files) = (1..=segs.len())
        .rev()
        .map(|k| (k, tree.module_files(&segs[..k])))
        .find(|(_, f)| !f.is_empty())
        .unwrap_or((0, tree.all()));
    let items = &segs[module..];
    let Some((last, types)) = items.split_last() else {
        return None; // the whole path is a module
    };
    for t in types {
        if !tree.all().iter().any(|f| defines(f, t)) {
            return Some(format!("the type {} is defined nowhere", t));
        }
    }
    if files.iter().any(|f| defines(f, last)) {
        None
    } else if module == 0 {
        Some(format!("{} is defined nowhere", last))
    } else {
        Some(format!(
            "{} is not defined in the module {}",
            last,
            segs[..module].join("::")
        ))
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn every_name_in_architecture_md_resolves() {
    let doc = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    let tree = Tree::load(&root().join("src"));
    let all = names(&doc);
    assert!(all.len() > 100, "only {} names found", all.len());
    let bad: Vec<String> = all
        .iter()
        .filter_map(|n| unresolved(&tree, n).map(|why| format!("`{}`: {}", n, why)))
        .collect();
    assert!(
        bad.is_empty(),
        "ARCHITECTURE.md names {} item(s) the source does not define:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// The check catches a wrong name: one removed from the code, a misspelt
/// module, a method on the wrong module, a missing macro.
#[test]
fn a_wrong_name_is_caught() {
    let tree = Tree::load(&root().join("src"));
    for wrong in [
        "marching::Sph::fast_walk_only",
        "solver::sweeps::terms",
        "solver::marching::step_symplectic",
        "solver::NoSuchType::main_program",
        "no_such_macro!",
    ] {
        assert!(
            unresolved(&tree, wrong).is_some(),
            "{} was taken as resolved",
            wrong
        );
    }
    for right in [
        "solver::sweep::terms",
        "solver::marching_symplectic::step_symplectic",
        "fortran::intrinsics::powc32",
        "solver::common::Common",
        "solver::checkpoint",
    ] {
        assert_eq!(unresolved(&tree, right), None, "{}", right);
    }
    let found = names("`a::b/c` and `Eos::of(c, eos).eval`, `par_slices!`, `i_kernel`");
    let want: BTreeSet<String> = ["a::b", "a::c", "Eos::of", "par_slices!"]
        .map(String::from)
        .into();
    assert_eq!(found, want);
}
