//! How much of the lab's three hand-built transition lists the transition
//! model learned from a FOON covers (docs/generated-trees.md):
//!
//! ```text
//! cargo run --release --example transition_coverage -- FOON LISTS_DIR
//! ```
//!
//! FOON is a file or a folder of subgraphs (FOON-111); LISTS_DIR holds
//! `motion_transitions.json`, `physical_state_transitions.json` and
//! `location_transitions.json`.

use foon::ListCoverage;
use foon::{Input, Inputs, TreeChecker};
use std::path::PathBuf;

fn row(name: &str, c: ListCoverage) {
    let pct = |a: usize, b: usize| {
        if b == 0 {
            0.0
        } else {
            100.0 * a as f64 / b as f64
        }
    };
    println!(
        "{name:<10} sequences {:>3}/{:<3} ({:5.1} %)  steps {:>4}/{:<4} ({:5.1} %)",
        c.sequences_covered,
        c.sequences,
        pct(c.sequences_covered, c.sequences),
        c.steps_covered,
        c.steps,
        pct(c.steps_covered, c.steps)
    );
}

fn main() -> Result<(), foon::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [foon, lists] = &args[..] else {
        eprintln!("usage: transition_coverage FOON LISTS_DIR");
        std::process::exit(2);
    };
    let checker = TreeChecker::load(&Inputs {
        foon: vec![Input::from_arg(PathBuf::from(foon))],
        // FOON-111 has a unit without a motion line: left out, as
        // `--skip-bad-units` does.
        read: foon::ReadOptions {
            on_bad_unit: foon::formats::OnBadUnit::Skip,
            ..Default::default()
        },
        ..Inputs::default()
    })?;
    let lists = foon::read_lab_lists(&PathBuf::from(lists))?;
    let c = checker.coverage(&lists);
    println!("model learned from {foon}");
    row("motion", c.motion);
    row("state", c.state);
    row("location", c.location);
    Ok(())
}
