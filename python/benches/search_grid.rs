//! The Rust side of the Python benchmark (python/bench/compare.sh): every
//! goal of the shared data with the five default algorithms, through the
//! library's `Dataset::search` — the very call the Python package makes —
//! built in this crate's profile, as the extension is.

use criterion::{Criterion, criterion_group, criterion_main};
use foon::{Algorithm, Dataset, Goal, Inputs, Mode};
use std::hint::black_box;
use std::path::PathBuf;

fn benches(c: &mut Criterion) {
    let dir =
        PathBuf::from(std::env::var_os("FOON_DATA").unwrap_or_else(|| "../../shared/foon".into()));
    let data = Dataset::load(&Inputs::dir(dir)).expect("FOON_DATA: the shared data");
    let goals: Vec<Goal> = data.goals.iter().cloned().map(Goal::Object).collect();
    c.bench_function("search: goals x 5 algorithms (Rust)", |b| {
        b.iter(|| {
            for g in &goals {
                for &a in &Algorithm::DEFAULT {
                    black_box(data.search(g, a, Mode::Sound).expect("in the FOON"));
                }
            }
        })
    });
}

criterion_group!(search_grid, benches);
criterion_main!(search_grid);
