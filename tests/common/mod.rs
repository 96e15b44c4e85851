//! Shared helpers for the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

pub mod tree_json;

/// The shared data directory named by `FOON_DATA`. The tests that call
/// this are marked `#[cfg_attr(not(foon_data), ignore = …)]` (see
/// `build.rs`), so without `FOON_DATA` they are reported as ignored; set to
/// a directory without the data, they fail.
pub fn shared_data() -> PathBuf {
    let dir = PathBuf::from(
        std::env::var_os("FOON_DATA").expect("a test on the shared data ran without FOON_DATA"),
    );
    assert!(
        dir.join("FOON.txt").is_file(),
        "FOON_DATA={} does not hold FOON.txt",
        dir.display()
    );
    dir
}

/// Loads the shared dataset.
pub fn shared_dataset() -> foon::Dataset {
    foon::Dataset::load(&foon::Inputs::dir(shared_data())).expect("the shared data loads")
}

/// The candidate trees a language model wrote, with the lab's lists
/// (`generated_trees`, beside the shared data).
pub fn generated_trees() -> PathBuf {
    shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees")
}

/// `foon check --tree TREE --repair --format json` against the shared data
/// and the lab's lists (`--costs motion_cost.json --transitions
/// generated_trees`): the report and the repaired tree. A usage or input
/// error (exit status 2) fails the test.
pub fn repaired_with_lab_lists(tree: &std::path::Path) -> (serde_json::Value, serde_json::Value) {
    repaired_with_lab_lists_for(tree, None)
}

/// As `repaired_with_lab_lists`, with `--recipe RECIPE` when given.
pub fn repaired_with_lab_lists_for(
    tree: &std::path::Path,
    recipe: Option<&std::path::Path>,
) -> (serde_json::Value, serde_json::Value) {
    let g = generated_trees();
    let dir = tempfile::tempdir().unwrap();
    let fixed = dir.path().join("fixed.json");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["check", "--tree"])
        .arg(tree)
        .arg("--data")
        .arg(shared_data())
        .arg("--costs")
        .arg(g.join("motion_cost.json"))
        .arg("--transitions")
        .arg(&g)
        .args(
            recipe
                .map(|r| [std::ffi::OsStr::new("--recipe"), r.as_os_str()])
                .into_iter()
                .flatten(),
        )
        .args(["--repair", "--format", "json", "-o"])
        .arg(&fixed)
        .output()
        .expect("the binary runs");
    assert_ne!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = serde_json::from_slice(&o.stdout).unwrap();
    let t = serde_json::from_str(&std::fs::read_to_string(&fixed).unwrap()).unwrap();
    (v, t)
}
