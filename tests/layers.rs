//! No module imports a higher layer. The layer order is read from
//! `docs/architecture.md` (the numbered list between the `layers` markers),
//! so the document and the check cannot drift apart; every `crate::…` path
//! outside test code is checked against it. A crate-root name
//! (`crate::Error`) counts as the module it is re-exported from, read from
//! the `pub use` lines of `src/lib.rs`, not from a list kept by hand.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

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

/// The crate root's re-exports: each name (`Error`, `Dataset`,
/// `interrupt`) and the top module it comes from (`error`, `load`,
/// `util`), read from the `pub use …;` items of `src/lib.rs`.
fn root_reexports() -> BTreeMap<String, String> {
    let lib = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/lib.rs"))
        .expect("src/lib.rs");
    let mut out = BTreeMap::new();
    let mut rest = lib.as_str();
    while let Some(i) = rest.find("\npub use ") {
        rest = &rest[i + "\npub use ".len()..];
        let item = &rest[..rest.find(';').expect("a use item ends")];
        let (module, _) = item.split_once("::").expect("a path");
        let names = match (item.find('{'), item.rfind('}')) {
            (Some(a), Some(b)) => item[a + 1..b].split(',').collect::<Vec<_>>(),
            _ => vec![item.rsplit("::").next().unwrap()],
        };
        for n in names {
            let n = n.trim().rsplit("::").next().unwrap().trim();
            if !n.is_empty() && n != "*" && n != "self" {
                out.insert(n.to_string(), module.trim().to_string());
            }
        }
    }
    assert!(
        out.len() >= 10,
        "re-exports of src/lib.rs not found: {out:?}"
    );
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top module a file of `src/` belongs to (`src/search/sound/ids.rs`
/// is `search`; `src/api.rs` is `api`).
fn module_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel
        .components()
        .next()
        .unwrap()
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

/// The code of a file without its test modules and comments.
fn non_test_code(text: &str) -> String {
    let code = match text.find("#[cfg(test)]") {
        Some(i) => &text[..i],
        None => text,
    };
    code.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Top modules named by `crate::X` paths, including those inside
/// `use crate::{a::…, b}` groups.
fn referenced(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for item in group[..end].split(',') {
                let name: String = item
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() {
                    out.push(name);
                }
            }
            continue;
        }
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        out.push(name);
    }
    out
}

#[test]
fn no_module_imports_a_higher_layer() {
    let layers = layers();
    let reexports = root_reexports();
    let src = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/src"));
    let mut files = Vec::new();
    rust_files(src, &mut files);
    files.sort();
    let mut violations = Vec::new();
    let mut checked = 0;
    for f in &files {
        let module = module_of(src, f);
        if module == "main" || module == "cli" {
            // The binary: it sees only the library's public API.
            let text = std::fs::read_to_string(f).unwrap();
            assert!(
                !non_test_code(&text).contains("crate::"),
                "{}: the CLI reaches the library only as `foon::`",
                f.display()
            );
            continue;
        }
        let Some(&own) = layers.get(&module) else {
            panic!(
                "{}: module `{module}` has no layer in docs/architecture.md",
                f.display()
            );
        };
        let text = std::fs::read_to_string(f).unwrap();
        for r in referenced(&non_test_code(&text)) {
            // Crate-root items (`crate::Error`, `crate::Dataset`) are
            // re-exports; they count as the layer that defines them.
            let target = reexports.get(&r).map_or(r.as_str(), String::as_str);
            let Some(&theirs) = layers.get(target) else {
                panic!("{}: `crate::{r}` is not a known module", f.display());
            };
            checked += 1;
            if theirs > own {
                violations.push(format!(
                    "{} (layer {own}, {module}) uses crate::{r} (layer {theirs})",
                    f.strip_prefix(src).unwrap().display()
                ));
            }
        }
    }
    assert!(checked > 100, "only {checked} paths checked");
    assert!(
        violations.is_empty(),
        "imports of a higher layer:\n{}",
        violations.join("\n")
    );
}

#[test]
fn root_names_count_as_the_module_they_come_from() {
    let r = root_reexports();
    assert_eq!(r["Error"], "error");
    assert_eq!(r["Dataset"], "load");
    assert_eq!(r["Verdict"], "model");
    assert_eq!(r["interrupt"], "util");
}

#[test]
fn the_reference_scanner_sees_groups_and_paths() {
    let code = "use crate::{model::graph, format};\nlet x = crate::search::retrieve();";
    assert_eq!(referenced(code), ["model", "format", "search"]);
    assert_eq!(non_test_code("a // crate::x\n#[cfg(test)]\ncrate::y"), "a ");
}
