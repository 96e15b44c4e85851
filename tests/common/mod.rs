//! Shared helpers for the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The shared data directory named by `FOON_DATA`. Unset: the caller skips
/// (a notice is printed). Set but missing: the test fails, since CI would
/// otherwise pass without testing anything.
pub fn shared_data() -> Option<PathBuf> {
    let Some(dir) = std::env::var_os("FOON_DATA") else {
        // Written to the stream itself, not through `eprintln!`, which the
        // test harness captures: the notice is meant to be seen.
        static NOTICE: std::sync::Once = std::sync::Once::new();
        NOTICE.call_once(|| {
            use std::io::Write;
            let _ = writeln!(
                std::io::stderr(),
                "note: FOON_DATA is not set; skipping the tests on the shared data"
            );
        });
        return None;
    };
    let dir = PathBuf::from(dir);
    assert!(
        dir.join("FOON.txt").is_file(),
        "FOON_DATA={} does not hold FOON.txt",
        dir.display()
    );
    Some(dir)
}

/// Loads the shared dataset, or `None` when `FOON_DATA` is unset.
pub fn shared_dataset() -> Option<foon::Dataset> {
    let dir = shared_data()?;
    Some(foon::Dataset::load(&foon::Inputs::dir(dir)).expect("the shared data loads"))
}
