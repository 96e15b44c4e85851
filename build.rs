//! Marks whether the shared data is there for the tests: with `FOON_DATA`
//! set, the tests on the shared data run; without it they are compiled as
//! ignored, so `cargo test` reports them as ignored, never as passed.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(foon_data)");
    println!("cargo::rerun-if-env-changed=FOON_DATA");
    if std::env::var_os("FOON_DATA").is_some() {
        println!("cargo::rustc-cfg=foon_data");
    }
}
