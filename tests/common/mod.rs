//! Shared helpers for the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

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
