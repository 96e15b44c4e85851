//! Loading the universal FOON, reachability, and the 25 goals with the
//! paper's algorithms, their sound versions and the exact searches, each
//! with its executability check. Reads the shared data from `FOON_DATA`
//! (default `../shared/foon`); without it, benchmarks the embedded example.

use criterion::{Criterion, criterion_group, criterion_main};
use foon::Reachability;
use foon::{Algorithm, Dataset, FoonBuilder, ObjId};
use foon::{Settings, run_one};
use std::hint::black_box;
use std::path::PathBuf;

fn data_dir() -> Option<PathBuf> {
    let dir =
        PathBuf::from(std::env::var_os("FOON_DATA").unwrap_or_else(|| "../shared/foon".into()));
    dir.join("FOON.txt").is_file().then_some(dir)
}

fn benches(c: &mut Criterion) {
    let dir = data_dir();
    let data = match &dir {
        Some(d) => Dataset::load(&foon::Inputs::dir(d.clone())).unwrap(),
        None => {
            eprintln!("note: no shared data (FOON_DATA); benchmarking the embedded example");
            Dataset::example()
        }
    };
    if let Some(d) = &dir {
        let text = std::fs::read(d.join("FOON.txt")).unwrap();
        // Loading is what is timed; freeing the graph afterwards is not.
        c.bench_function("load FOON.txt (read + index)", |b| {
            b.iter_with_large_drop(|| {
                // As `Dataset::load` does for a file: tables sized from its length.
                let mut builder = FoonBuilder::default();
                builder.reserve_for_text(text.len() as u64);
                foon::formats::read_foon(black_box(&text[..]), "FOON.txt", &mut builder).unwrap();
                black_box(builder.finish())
            })
        });
    }
    let p = &data.problem;
    let goals: Vec<ObjId> = data
        .goals
        .iter()
        .filter_map(|g| p.foon.find_spec(g))
        .collect();
    c.bench_function("reachability from the kitchen", |b| {
        b.iter(|| black_box(Reachability::compute(p)))
    });
    let reach = Reachability::compute(p);
    let mut all = |name: &str, algorithms: &[Algorithm], settings: &Settings| {
        c.bench_function(name, |b| {
            b.iter(|| {
                for &g in &goals {
                    for &a in algorithms {
                        black_box(run_one(p, &reach, g, a, settings));
                    }
                }
            })
        });
    };
    let paper = Settings::paper();
    let sound = Settings::default();
    all(
        "25 goals x 3 paper algorithms + checks",
        &Algorithm::PAPER,
        &paper,
    );
    all(
        "25 goals x 3 sound algorithms + checks",
        &Algorithm::PAPER,
        &sound,
    );
    all(
        "25 goals: optimal + max-success + checks",
        &[Algorithm::Optimal, Algorithm::MaxSuccess],
        &sound,
    );
}

criterion_group!(retrieval, benches);
criterion_main!(retrieval);
