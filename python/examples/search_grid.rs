//! The benchmark's work without criterion's harness, for counting
//! instructions (python/bench/compare.sh runs it under callgrind twice, with
//! 1 and with 3 grids, beside the Python script likewise): every goal of
//! the data directory with the five default algorithms through
//! `Dataset::search`, `N` times.
//!
//! Usage: search_grid DATA_DIR N

use foon::{Algorithm, Dataset, Goal, Inputs, Mode};
use std::hint::black_box;

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = args.next().expect("usage: search_grid DATA_DIR N");
    let n: usize = args
        .next()
        .and_then(|n| n.parse().ok())
        .expect("usage: search_grid DATA_DIR N");
    let data = Dataset::load(&Inputs::dir(dir)).expect("a data directory");
    let goals: Vec<Goal> = data.goals.iter().cloned().map(Goal::Object).collect();
    for _ in 0..n {
        for g in &goals {
            for &a in &Algorithm::DEFAULT {
                black_box(data.search(g, a, Mode::Sound).expect("in the FOON"));
            }
        }
    }
}
