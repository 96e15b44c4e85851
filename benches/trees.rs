//! 100 candidate trees checked and consolidated, the whole process: load
//! the FOON and learn the transition model, read the trees, check each,
//! merge each recipe's five and retrieve its min-cost tree. Beside it, the
//! baseline every command pays: loading the same data. The trees are the
//! 30 shared generated trees (`FOON_DATA`'s sibling `generated_trees/`),
//! read in turn until there are 100, in 20 recipes of five candidates.
//! Without the shared data, nothing is measured.

use criterion::{Criterion, criterion_group, criterion_main};
use foon::{Algorithm, Dataset, Input, Inputs, TreeChecker};
use std::hint::black_box;
use std::path::PathBuf;

fn data_dir() -> Option<PathBuf> {
    let dir =
        PathBuf::from(std::env::var_os("FOON_DATA").unwrap_or_else(|| "../shared/foon".into()));
    dir.join("FOON.txt").is_file().then_some(dir)
}

/// The whole process: what `foon consolidate` does for 100 trees.
fn check_and_consolidate(dir: &std::path::Path, trees: &[Input], costs: &Input) -> usize {
    let mut checker = TreeChecker::load(&Inputs::dir(dir)).unwrap();
    let costs = checker.read_costs(costs).unwrap();
    checker.also_know(&costs);
    let read: Vec<_> = trees.iter().map(|t| checker.read(t).unwrap()).collect();
    let mut consolidated = 0;
    for recipe in read.chunks(5) {
        let c = checker.consolidate(recipe, &costs, Algorithm::MinCost, false);
        consolidated += usize::from(c.tree.is_some());
    }
    consolidated
}

fn benches(c: &mut Criterion) {
    let Some(dir) = data_dir() else {
        eprintln!("note: no shared data (FOON_DATA): nothing to measure");
        return;
    };
    let generated = dir.parent().unwrap().join("generated_trees");
    let mut files: Vec<PathBuf> = Vec::new();
    for set in 1..=5 {
        let mut v: Vec<PathBuf> = std::fs::read_dir(generated.join(set.to_string()))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        v.sort();
        files.extend(v);
    }
    let trees: Vec<Input> = files
        .iter()
        .cycle()
        .take(100)
        .cloned()
        .map(Input::Path)
        .collect();
    let costs = Input::Path(generated.join("motion_cost.json"));
    let mut g = c.benchmark_group("trees");
    g.sample_size(20);
    g.bench_function("baseline: load the shared data", |b| {
        b.iter(|| black_box(Dataset::load_dir(dir.clone()).unwrap()))
    });
    g.bench_function("100 trees: load, check, consolidate", |b| {
        b.iter(|| black_box(check_and_consolidate(&dir, &trees, &costs)))
    });
    let mut checker = TreeChecker::load(&Inputs::dir(dir.clone())).unwrap();
    let motion_costs = checker.read_costs(&costs).unwrap();
    checker.also_know(&motion_costs);
    let read: Vec<_> = trees.iter().map(|t| checker.read(t).unwrap()).collect();
    g.bench_function("100 trees: check and consolidate (data loaded)", |b| {
        b.iter(|| {
            for recipe in read.chunks(5) {
                black_box(checker.consolidate(recipe, &motion_costs, Algorithm::MinCost, false));
            }
        })
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
