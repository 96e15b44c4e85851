//! Speed at three sizes: the real FOON (from `FOON_DATA`), and generated
//! FOONs of 100k and 1M units (written once to `target/scale-bench/`, reused
//! by later runs). What is measured: loading a dataset directory (read the
//! five files, index, build the problem), reachability, and each paper
//! algorithm with its executability check over the dataset's goals.
//!
//! ```text
//! FOON_DATA=../shared/foon cargo bench --bench scale
//! FOON_BENCH_SIZES=100k cargo bench --bench scale -- paper   # a subset
//! ```
//! Results and the machine they were measured on: docs/benchmarks.md.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use foon::Reachability;
use foon::{Algorithm, Dataset};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

/// The sizes to run: `FOON_BENCH_SIZES` (comma-separated among real, 100k,
/// 1m), all three by default. `real` needs `FOON_DATA`.
fn sizes() -> Vec<(&'static str, PathBuf)> {
    let wanted = std::env::var("FOON_BENCH_SIZES").unwrap_or_else(|_| "real,100k,1m".into());
    let mut out = Vec::new();
    for name in wanted.split(',').map(str::trim) {
        match name {
            "real" => match std::env::var_os("FOON_DATA") {
                Some(d) => out.push(("real", PathBuf::from(d))),
                None => eprintln!("note: FOON_DATA is not set; skipping the real FOON"),
            },
            "100k" => out.push(("100k", generated(100_000))),
            "1m" => out.push(("1m", generated(1_000_000))),
            other => panic!("FOON_BENCH_SIZES: unknown size `{other}` (real, 100k, 1m)"),
        }
    }
    out
}

/// A generated dataset of `units` units, seed 1, written on first use.
fn generated(units: usize) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/scale-bench")
        .join(format!("{units}-seed1"));
    if !dir.join("utensils.txt").is_file() {
        eprintln!("generating {units} units into {}", dir.display());
        foon::generate(foon::GenerateOptions { units, seed: 1 }, &|| false)
            .expect("not stopped")
            .write_dir(&dir)
            .expect("the generated dataset is written");
    }
    dir
}

fn load(dir: &std::path::Path) -> Dataset {
    Dataset::load(&foon::Inputs::dir(dir.to_path_buf())).expect("the dataset loads")
}

fn benches(c: &mut Criterion) {
    for (size, dir) in sizes() {
        let big = size != "real";
        let mut g = c.benchmark_group("load");
        if big {
            g.sample_size(10).measurement_time(Duration::from_secs(30));
        }
        g.bench_function(BenchmarkId::from_parameter(size), |b| {
            b.iter_with_large_drop(|| load(&dir))
        });
        g.finish();

        let data = load(&dir);
        let p = &data.problem;
        let mut g = c.benchmark_group("reachability");
        if big {
            g.sample_size(20);
        }
        g.bench_function(BenchmarkId::from_parameter(size), |b| {
            b.iter_with_large_drop(|| Reachability::compute(black_box(p)))
        });
        g.finish();

        let goals: Vec<_> = data
            .goals
            .iter()
            .filter_map(|g| p.foon.find_spec(g))
            .collect();
        let mut g = c.benchmark_group("paper");
        // One iteration runs every goal; criterion's throughput line then
        // reads as goals per second.
        g.throughput(Throughput::Elements(goals.len() as u64));
        for &alg in Algorithm::PAPER.iter() {
            g.bench_function(BenchmarkId::new(alg.name(), size), |b| {
                b.iter(|| {
                    for &goal in &goals {
                        let found = foon::paper(p, goal, alg);
                        black_box(found.tree.check(p));
                    }
                })
            });
        }
        g.finish();
    }
}

criterion_group!(scale, benches);
criterion_main!(scale);
