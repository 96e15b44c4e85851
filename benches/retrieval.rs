//! Loading the universal FOON and the paper's 25 goals × 3 algorithms with
//! their executability checks. Reads the shared data from `FOON_DATA`
//! (default `../shared/foon`); without it, benchmarks the embedded example.

use criterion::{Criterion, criterion_group, criterion_main};
use foon::experiment;
use foon::search::reachability::Reachability;
use foon::{Algorithm, DataPaths, Dataset, FoonBuilder};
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
        Some(d) => Dataset::load(&DataPaths {
            dir: Some(d.clone()),
            ..Default::default()
        })
        .unwrap(),
        None => {
            eprintln!("note: no shared data (FOON_DATA); benchmarking the embedded example");
            Dataset::example()
        }
    };
    if let Some(d) = &dir {
        let text = std::fs::read(d.join("FOON.txt")).unwrap();
        c.bench_function("load FOON.txt (read + index)", |b| {
            b.iter(|| {
                let mut builder = FoonBuilder::default();
                foon::parse::read_foon(black_box(&text[..]), "FOON.txt", &mut builder).unwrap();
                black_box(builder.finish())
            })
        });
    }
    let p = &data.problem;
    let goals: Vec<_> = data
        .goals
        .iter()
        .filter_map(|g| p.foon.find_spec(g))
        .collect();
    let paper = experiment::Settings::paper();
    c.bench_function("reachability from the kitchen", |b| {
        b.iter(|| black_box(Reachability::compute(p)))
    });
    let reach = Reachability::compute(p);
    c.bench_function("25 goals x 3 paper algorithms + checks", |b| {
        b.iter(|| {
            for &g in &goals {
                for &a in &Algorithm::PAPER {
                    black_box(experiment::run_one(p, &reach, g, a, &paper));
                }
            }
        })
    });
}

fn exact(c: &mut Criterion) {
    let Some(dir) = data_dir() else { return };
    let data = Dataset::load(&DataPaths {
        dir: Some(dir),
        ..Default::default()
    })
    .unwrap();
    let p = &data.problem;
    let goals: Vec<_> = data
        .goals
        .iter()
        .filter_map(|g| p.foon.find_spec(g))
        .collect();
    let sound = experiment::Settings::default();
    let reach = Reachability::compute(p);
    c.bench_function("25 goals: optimal + max-success", |b| {
        b.iter(|| {
            for &g in &goals {
                for a in [Algorithm::Optimal, Algorithm::MaxSuccess] {
                    black_box(experiment::run_one(p, &reach, g, a, &sound));
                }
            }
        })
    });
    c.bench_function("25 goals x 3 sound algorithms + checks", |b| {
        b.iter(|| {
            for &g in &goals {
                for &a in &Algorithm::PAPER {
                    black_box(experiment::run_one(p, &reach, g, a, &sound));
                }
            }
        })
    });
}

criterion_group!(retrieval, benches, exact);
criterion_main!(retrieval);
