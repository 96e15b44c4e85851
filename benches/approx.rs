//! Approximate retrieval of the 120 shared recipes with the model and the
//! approximator made once (as `foon approx --recipes` does), beside the
//! baseline of the same run: the exact optimal search of each recipe's chosen
//! dish, checked, with nothing adapted. Reads the shared data from
//! `FOON_DATA` (default `../shared/foon`) and the recipes beside it; without
//! them, benchmarks hand-written requests on the embedded example.

use criterion::{Criterion, criterion_group, criterion_main};
use foon::ApproxRequest;
use foon::Reachability;
use foon::{Algorithm, Dataset, Inputs, Mode};
use std::hint::black_box;
use std::path::PathBuf;

fn data_dir() -> Option<PathBuf> {
    let dir =
        PathBuf::from(std::env::var_os("FOON_DATA").unwrap_or_else(|| "../shared/foon".into()));
    (dir.join("FOON.txt").is_file() && dir.parent()?.join("recipes").is_dir()).then_some(dir)
}

fn benches(c: &mut Criterion) {
    let (inputs, data, requests) = match data_dir() {
        Some(d) => {
            let inputs = Inputs::dir(d.clone());
            let data = Dataset::load(&inputs).unwrap();
            let recipes = foon::read_recipes(&d.parent().unwrap().join("recipes")).unwrap();
            (inputs, data, recipes)
        }
        None => {
            eprintln!("note: no shared data (FOON_DATA); benchmarking the embedded example");
            let r = [
                "salad: tomato (chopped), cucumber",
                "drinks: lemon, water, sugar",
            ];
            let requests = r
                .iter()
                .map(|l| ApproxRequest::from_line(l).unwrap())
                .collect();
            (Inputs::default(), Dataset::example(), requests)
        }
    };
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    let n = requests.len();
    let mut g = c.benchmark_group(format!("{n} recipes"));
    g.sample_size(10);
    g.bench_function("approx: choose, adapt, check (all recipes)", |b| {
        b.iter(|| {
            for r in &requests {
                black_box(approx.approximate(r));
            }
        })
    });
    // The baseline: the exact search and check of each chosen dish.
    let p = &data.problem;
    let reach = Reachability::compute(p);
    let dishes: Vec<foon::ObjId> = requests
        .iter()
        .filter_map(|r| approx.approximate(r).best().map(|b| b.dish.clone()))
        .filter_map(|d| p.foon.find_spec(&d))
        .collect();
    g.bench_function("baseline: optimal search of the chosen dishes", |b| {
        b.iter(|| {
            for &d in &dishes {
                let r = foon::retrieve(p, &reach, d, Algorithm::Optimal, Mode::Sound, None);
                if let foon::Retrieval::Tree(f) = r {
                    black_box(f.tree.check(p));
                }
            }
        })
    });
    g.finish();
}

criterion_group!(approx_benches, benches);
criterion_main!(approx_benches);
