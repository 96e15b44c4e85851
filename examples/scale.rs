//! Loads a dataset directory and runs every paper algorithm on every goal,
//! printing how long each phase took and the peak resident memory (VmHWM).
//! A quick look at scale between criterion runs:
//!
//! ```text
//! cargo run --release --example scale -- target/scale/1m
//! ```

use foon::Reachability;
use foon::{Algorithm, Dataset};
use foon::{Mode, Retrieval, retrieve};
use std::time::Instant;

fn main() -> Result<(), foon::Error> {
    let dir = std::env::args().nth(1).expect("usage: scale DATA_DIR");
    let t = Instant::now();
    let data = Dataset::load(&foon::Inputs::dir(dir))?;
    let p = &data.problem;
    println!(
        "load: {:.3} s ({} units, {} objects)",
        t.elapsed().as_secs_f64(),
        p.foon.units().len(),
        p.foon.objects().len()
    );
    let t = Instant::now();
    let reach = Reachability::compute(p);
    println!("reachability: {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    let goals: Vec<_> = data
        .goals
        .iter()
        .filter_map(|g| p.foon.find_spec(g))
        .collect();
    for mode in [Mode::Paper, Mode::Sound] {
        for &alg in &Algorithm::DEFAULT {
            if mode == Mode::Paper && !alg.is_paper() {
                continue;
            }
            let (mut worst, mut total, mut units) = (0f64, 0f64, 0usize);
            for &g in &goals {
                let t = Instant::now();
                if let Retrieval::Tree(found) = retrieve(p, &reach, g, alg, mode, None) {
                    let _ = found.tree.check(p);
                    units += found.tree.units.len();
                }
                let s = t.elapsed().as_secs_f64();
                worst = worst.max(s);
                total += s;
            }
            println!(
                "{alg} ({mode:?}): {} goals, mean {:.3} ms, max {:.3} ms, {units} units in all",
                goals.len(),
                total * 1e3 / goals.len().max(1) as f64,
                worst * 1e3
            );
        }
    }
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    if let Some(l) = status.lines().find(|l| l.starts_with("VmHWM")) {
        println!("peak memory: {}", l.trim_start_matches("VmHWM:").trim());
    }
    Ok(())
}
