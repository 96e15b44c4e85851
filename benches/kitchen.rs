//! The kitchen's questions on the shared data (`FOON_DATA`, default
//! `../shared/foon`), each beside a baseline in the same run:
//!
//! * the menu of every finished dish of the FOON, against the same dishes
//!   searched one by one through `Dataset::search` (`optimal`; "cannot be
//!   made" with its additions where it cannot);
//! * the menu of the 25 goals;
//! * a meal (macaroni and cheese with macaroni, `optimal`), against its two
//!   goals searched one by one;
//! * a shopping list (whipped cream and fried rice);
//! * human steps: greek salad, every budget from 0 to 4, against the
//!   max-success search alone (the budget 0).

use criterion::{Criterion, criterion_group, criterion_main};
use foon::{Algorithm, Dataset, Goal, Mode};
use foon::{Dishes, finished_dishes};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

fn data_dir() -> Option<PathBuf> {
    let dir =
        PathBuf::from(std::env::var_os("FOON_DATA").unwrap_or_else(|| "../shared/foon".into()));
    dir.join("FOON.txt").is_file().then_some(dir)
}

fn benches(c: &mut Criterion) {
    let Some(dir) = data_dir() else {
        eprintln!("note: no shared data (FOON_DATA); nothing to benchmark");
        return;
    };
    let data = Dataset::load(&foon::Inputs::dir(dir)).unwrap();
    let p = &data.problem;
    let dishes: Vec<Goal> = finished_dishes(p, &data.lists.utensils)
        .into_iter()
        .map(|o| Goal::Object(p.foon.object(o).to_spec(&p.foon.names)))
        .collect();
    let mut g = c.benchmark_group("kitchen");
    g.sample_size(20).measurement_time(Duration::from_secs(10));
    g.bench_function(
        format!("menu: every finished dish ({})", dishes.len()),
        |b| b.iter(|| black_box(data.menu(Dishes::Finished))),
    );
    g.bench_function(
        format!(
            "baseline: the {} dishes one by one (Dataset::search)",
            dishes.len()
        ),
        |b| {
            b.iter(|| {
                for d in &dishes {
                    black_box(data.search(d, Algorithm::Optimal, Mode::Sound).unwrap());
                }
            })
        },
    );
    g.bench_function("menu: the 25 goals", |b| {
        b.iter(|| black_box(data.menu(Dishes::Goals)))
    });
    let meal = [Goal::from("macaroni and cheese"), Goal::from("macaroni")];
    g.bench_function("meal: macaroni and cheese + macaroni (optimal)", |b| {
        b.iter(|| black_box(data.meal(&meal, Algorithm::Optimal, Mode::Sound).unwrap()))
    });
    g.bench_function("baseline: its two goals one by one (optimal)", |b| {
        b.iter(|| {
            for goal in &meal {
                black_box(data.search(goal, Algorithm::Optimal, Mode::Sound).unwrap());
            }
        })
    });
    let shop = [Goal::from("whipped cream"), Goal::from("fried rice")];
    g.bench_function("shop: whipped cream + fried rice", |b| {
        b.iter(|| black_box(data.shop(&shop, &Default::default()).unwrap()))
    });
    let rates = data.rates(None);
    let salad = [Goal::from("greek salad")];
    g.bench_function("human steps: greek salad, budgets 0 to 4", |b| {
        b.iter(|| black_box(data.human_steps(&salad, &rates, 4).unwrap()))
    });
    g.bench_function("baseline: greek salad, max-success", |b| {
        b.iter(|| {
            black_box(
                data.search(&salad[0], Algorithm::MaxSuccess, Mode::Sound)
                    .unwrap(),
            )
        })
    });
    g.finish();
    schedules(&data, c);
}

/// The schedule of each of the 25 goals on two arms, the default budget:
/// one timed run each, printed as a table (docs/benchmarks.md), then the
/// goals proven in it as a criterion case.
fn schedules(data: &Dataset, c: &mut Criterion) {
    use foon::{Agent, DEFAULT_NODES, ScheduleOutcome, ScheduleRequest, TreeChoice};
    let rates = data.rates(None);
    let req = ScheduleRequest {
        agents: vec![Agent::named("left-arm"), Agent::named("right-arm")],
        tree: TreeChoice::Best,
        human: None,
        nodes: DEFAULT_NODES,
    };
    let goals: Vec<Goal> = data.goals.iter().map(|g| Goal::Object(g.clone())).collect();
    println!("| goal | units | makespan (s) | lower bound (s) | proven | trees | nodes | ms |");
    println!("|---|---:|---:|---:|---|---:|---:|---:|");
    // The goals proven within the budget, for the criterion case.
    let mut proven: Vec<Goal> = Vec::new();
    for g in &goals {
        let t = std::time::Instant::now();
        let a = data
            .schedule(std::slice::from_ref(g), &rates, &req)
            .unwrap();
        let ms = t.elapsed().as_secs_f64() * 1000.0;
        let label = &a.goals[0].label;
        match &a.outcome {
            ScheduleOutcome::Scheduled(pl) => {
                if pl.proven {
                    proven.push(g.clone());
                }
                println!(
                    "| {label} | {} | {} | {} | {} | {} | {} | {ms:.1} |",
                    pl.schedule.slots.len(),
                    pl.schedule.makespan as f64 / 1000.0,
                    pl.lower_bound as f64 / 1000.0,
                    if pl.proven { "yes" } else { "no" },
                    pl.trees,
                    pl.nodes
                )
            }
            _ => println!("| {label} | – | cannot be made | | | | | {ms:.1} |"),
        }
    }
    let mut g = c.benchmark_group("schedule");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function("schedule: the goals proven above, on two arms", |b| {
        b.iter(|| {
            for goal in &proven {
                black_box(
                    data.schedule(std::slice::from_ref(goal), &rates, &req)
                        .unwrap(),
                );
            }
        })
    });
    g.finish();
}

criterion_group!(kitchen, benches);
criterion_main!(kitchen);
