//! The layers, read from the module tree rather than from a table kept by
//! hand. The tree is walked from `src/lib.rs` along its `mod` items (test
//! modules aside) and each file is parsed (`syn`); every `crate::…` path
//! outside test code is checked against the layer order of
//! `docs/architecture.md` (the numbered list between the `layers`
//! markers), so the document and the check cannot drift apart. A crate-root
//! name (`crate::Error`) counts as the module its `pub use` in `src/lib.rs`
//! takes it from.
//!
//! That callers (the `foon` command, the Python package, the tests) use the
//! API only is the compiler's to check: every top module is private, which
//! `the_machinery_is_private` holds to.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use syn::visit::Visit;

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn parse(file: &Path) -> syn::File {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn layers() -> BTreeMap<String, usize> {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/architecture.md"))
        .expect("docs/architecture.md");
    let start = doc.find("<!-- layers -->").expect("layers start marker");
    let end = doc.find("<!-- /layers -->").expect("layers end marker");
    let mut out = BTreeMap::new();
    for line in doc[start..end].lines() {
        let Some((n, rest)) = line.split_once(". ") else {
            continue;
        };
        let Ok(n) = n.trim().parse::<usize>() else {
            continue;
        };
        let names = rest.split_once(':').map_or(rest, |(names, _)| names);
        for m in names.split(',') {
            let m = m.trim().trim_matches('`');
            if !m.is_empty() {
                out.insert(m.to_string(), n);
            }
        }
    }
    assert!(out.len() >= 10, "layer list not found: {out:?}");
    out
}

/// Whether an item is compiled for tests only (`#[cfg(test)]`, or a `cfg`
/// that names `test` among others).
fn test_only(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("cfg")
            && matches!(&a.meta, syn::Meta::List(l)
                if l.tokens.clone().into_iter().any(|t| t.to_string() == "test"))
    })
}

/// A file of the module tree: its path and the top module it belongs to
/// (`search` for `src/search/sound/ids.rs`; `lib` for `src/lib.rs`).
struct ModFile {
    path: PathBuf,
    top: String,
}

/// The files of the library's module tree, from `src/lib.rs` along `mod`
/// items that are not test-only, with the module each file belongs to.
fn module_tree() -> Vec<ModFile> {
    fn walk(file: &Path, dir: &Path, items: &[syn::Item], top: &str, out: &mut Vec<ModFile>) {
        for item in items {
            let syn::Item::Mod(m) = item else { continue };
            if test_only(&m.attrs) {
                continue;
            }
            let name = m.ident.to_string();
            let top = if top == "lib" { name.as_str() } else { top };
            match &m.content {
                // An inline module: its items are in this file.
                Some((_, inner)) => walk(file, &dir.join(&name), inner, top, out),
                None => {
                    let flat = dir.join(format!("{name}.rs"));
                    let (path, sub) = if flat.is_file() {
                        (flat, dir.join(&name))
                    } else {
                        (dir.join(&name).join("mod.rs"), dir.join(&name))
                    };
                    assert!(
                        path.is_file(),
                        "{}: `mod {name};` has no file",
                        file.display()
                    );
                    let parsed = parse(&path);
                    out.push(ModFile {
                        path: path.clone(),
                        top: top.to_string(),
                    });
                    walk(&path, &sub, &parsed.items, top, out);
                }
            }
        }
    }
    let lib = src().join("lib.rs");
    let mut out = vec![ModFile {
        path: lib.clone(),
        top: "lib".into(),
    }];
    walk(&lib, &src(), &parse(&lib).items, "lib", &mut out);
    out
}

/// The names `src/lib.rs` re-exports, each with the top module it is taken
/// from (`Error` → `error`), read from its `pub use` items.
fn root_names(lib: &syn::File) -> BTreeMap<String, String> {
    fn leaves(tree: &syn::UseTree, first: Option<&str>, out: &mut BTreeMap<String, String>) {
        use syn::UseTree::*;
        match tree {
            Path(p) => {
                let name = p.ident.to_string();
                leaves(&p.tree, Some(first.unwrap_or(&name)), out);
            }
            Name(n) => {
                let name = n.ident.to_string();
                out.insert(name.clone(), first.unwrap_or(&name).to_string());
            }
            Rename(r) => {
                let top = first.map_or(r.ident.to_string(), str::to_string);
                out.insert(r.rename.to_string(), top);
            }
            Glob(_) => {}
            Group(g) => g.items.iter().for_each(|t| leaves(t, first, out)),
        }
    }
    let mut out = BTreeMap::new();
    for item in &lib.items {
        if let syn::Item::Use(u) = item
            && matches!(u.vis, syn::Visibility::Public(_))
        {
            leaves(&u.tree, None, &mut out);
        }
    }
    out
}

/// The top modules a file's code names as `crate::X`, test-only items
/// aside.
#[derive(Default)]
struct CratePaths {
    named: Vec<String>,
}

impl CratePaths {
    fn use_tree(&mut self, tree: &syn::UseTree, after_crate: bool) {
        use syn::UseTree::*;
        match tree {
            Path(p) if p.ident == "crate" => self.use_tree(&p.tree, true),
            Path(p) if after_crate => self.push(&p.ident),
            Name(n) if after_crate => self.push(&n.ident),
            Rename(r) if after_crate => self.push(&r.ident),
            Group(g) => g.items.iter().for_each(|t| self.use_tree(t, after_crate)),
            _ => {}
        }
    }

    fn push(&mut self, ident: &syn::Ident) {
        self.named.push(ident.to_string());
    }
}

impl<'a> Visit<'a> for CratePaths {
    fn visit_item(&mut self, item: &'a syn::Item) {
        let attrs = match item {
            syn::Item::Fn(i) => &i.attrs,
            syn::Item::Mod(i) => &i.attrs,
            syn::Item::Impl(i) => &i.attrs,
            syn::Item::Use(i) => &i.attrs,
            syn::Item::Struct(i) => &i.attrs,
            syn::Item::Enum(i) => &i.attrs,
            syn::Item::Const(i) => &i.attrs,
            syn::Item::Static(i) => &i.attrs,
            syn::Item::Trait(i) => &i.attrs,
            syn::Item::Type(i) => &i.attrs,
            _ => return syn::visit::visit_item(self, item),
        };
        if !test_only(attrs) {
            syn::visit::visit_item(self, item);
        }
    }

    fn visit_item_use(&mut self, u: &'a syn::ItemUse) {
        self.use_tree(&u.tree, false);
    }

    fn visit_path(&mut self, path: &'a syn::Path) {
        let mut segments = path.segments.iter();
        if let (Some(first), Some(second)) = (segments.next(), segments.next())
            && first.ident == "crate"
        {
            self.push(&second.ident);
        }
        syn::visit::visit_path(self, path);
    }
}

/// Every file of `src/` outside the binary is in the module tree: a file
/// the walk did not reach would go unchecked.
fn assert_the_walk_reaches_every_file(walked: &[ModFile]) {
    fn rust_files(dir: &Path, out: &mut BTreeSet<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                rust_files(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.insert(p);
            }
        }
    }
    let mut all = BTreeSet::new();
    rust_files(&src(), &mut all);
    let walked: BTreeSet<&PathBuf> = walked.iter().map(|f| &f.path).collect();
    let binary = src().join("cli");
    let missed: Vec<_> = all
        .iter()
        .filter(|p| !walked.contains(p) && !p.starts_with(&binary) && !p.ends_with("main.rs"))
        // Test-only files are reached from their `#[cfg(test)] mod`.
        .filter(|p| {
            !std::fs::read_to_string(p)
                .unwrap()
                .starts_with("//! The exact schedule search against")
        })
        .collect();
    assert!(missed.is_empty(), "not in the module tree: {missed:?}");
}

#[test]
fn no_module_imports_a_higher_layer() {
    let layers = layers();
    let files = module_tree();
    assert_the_walk_reaches_every_file(&files);
    let tops: BTreeSet<&str> = files.iter().map(|f| f.top.as_str()).collect();
    let roots = root_names(&parse(&src().join("lib.rs")));
    let mut violations = Vec::new();
    let mut checked = 0;
    for f in &files {
        let Some(&own) = layers.get(&f.top) else {
            panic!(
                "{}: module `{}` has no layer in docs/architecture.md",
                f.path.display(),
                f.top
            );
        };
        let mut paths = CratePaths::default();
        paths.visit_file(&parse(&f.path));
        for name in paths.named {
            // A crate-root name counts as the module it is taken from; the
            // names of `pub use api::*` are the API's.
            let target = if tops.contains(name.as_str()) {
                name.clone()
            } else {
                roots.get(&name).cloned().unwrap_or_else(|| "api".into())
            };
            let Some(&theirs) = layers.get(&target) else {
                panic!(
                    "{}: `crate::{name}` is not a known module",
                    f.path.display()
                );
            };
            checked += 1;
            if theirs > own {
                violations.push(format!(
                    "{} (layer {own}, {}) uses crate::{name} (layer {theirs}, {target})",
                    f.path.strip_prefix(src()).unwrap().display(),
                    f.top
                ));
            }
        }
    }
    assert!(
        files.len() > 100,
        "only {} files in the module tree",
        files.len()
    );
    assert!(checked > 500, "only {checked} paths checked");
    assert!(
        violations.is_empty(),
        "imports of a higher layer:\n{}",
        violations.join("\n")
    );
}

/// `lib.rs` exports the API only: no top module is public or re-exported
/// whole, so the compiler keeps every caller to the names the API gives.
#[test]
fn the_machinery_is_private() {
    let lib = parse(&src().join("lib.rs"));
    let mut modules = Vec::new();
    for item in &lib.items {
        if let syn::Item::Mod(m) = item {
            assert!(
                matches!(m.vis, syn::Visibility::Inherited),
                "`mod {}` is not private in src/lib.rs",
                m.ident
            );
            modules.push(m.ident.to_string());
        }
    }
    assert!(modules.len() >= 15, "modules of src/lib.rs: {modules:?}");
    for (name, from) in root_names(&lib) {
        assert!(
            !modules.contains(&name),
            "src/lib.rs re-exports the module `{name}` (from `{from}`) whole"
        );
    }
}

#[test]
fn the_path_reader_sees_groups_paths_and_skips_tests() {
    let code: syn::File = syn::parse_str(
        "use crate::{model::graph, format};\n\
         fn f() { let x = crate::search::retrieve(); }\n\
         #[cfg(test)] mod tests { use crate::emit::json; }",
    )
    .unwrap();
    let mut p = CratePaths::default();
    p.visit_file(&code);
    assert_eq!(p.named, ["model", "format", "search"]);
    let roots = root_names(&parse(&src().join("lib.rs")));
    assert_eq!(roots["Error"], "error");
    assert_eq!(roots["Dataset"], "load");
    assert_eq!(roots["Verdict"], "model");
    assert_eq!(roots["interrupt"], "util");
}
