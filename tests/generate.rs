//! `foon generate`: deterministic, exact in size, and shaped like the real
//! FOON.

mod common;

use foon::Dataset;
use foon::FoonStats;
use foon::{GenerateOptions, generate};
use std::path::Path;

const FILES: [&str; 5] = [
    "FOON.txt",
    "kitchen.json",
    "goal_nodes.json",
    "motion.txt",
    "utensils.txt",
];

fn write(units: usize, seed: u64, dir: &Path) {
    generate(GenerateOptions { units, seed }, &|| false)
        .expect("not stopped")
        .write_dir(dir)
        .unwrap();
}

fn load(dir: &Path) -> Dataset {
    Dataset::load(&foon::Inputs::dir(dir.to_path_buf())).unwrap()
}

#[test]
fn the_same_seed_gives_the_same_bytes() {
    let t = tempfile::tempdir().unwrap();
    let (a, b, c) = (t.path().join("a"), t.path().join("b"), t.path().join("c"));
    write(3000, 42, &a);
    write(3000, 42, &b);
    write(3000, 43, &c);
    for f in FILES {
        let x = std::fs::read(a.join(f)).unwrap();
        assert_eq!(x, std::fs::read(b.join(f)).unwrap(), "{f} differs");
    }
    assert_ne!(
        std::fs::read(a.join("FOON.txt")).unwrap(),
        std::fs::read(c.join("FOON.txt")).unwrap()
    );
}

#[test]
fn the_generated_foon_reads_back_with_exactly_the_requested_units() {
    let t = tempfile::tempdir().unwrap();
    for units in [1, 7, 500, 5000] {
        let dir = t.path().join(units.to_string());
        write(units, 1, &dir);
        let d = load(&dir);
        let f = &d.problem.foon;
        assert_eq!(f.units().len(), units);
        assert_eq!(f.units_read(), units, "no unit is written twice");
        assert!(d.problem.unknown_motions().is_empty());
        if units >= 500 {
            let want = if units >= 5000 {
                foon::GENERATED_GOALS
            } else {
                1
            };
            assert!(d.goals.len() >= want && d.goals.len() <= foon::GENERATED_GOALS);
            for g in &d.goals {
                assert!(f.find_spec(g).is_some(), "goal {g:?} is in the FOON");
            }
        }
    }
}

#[test]
fn the_experiment_runs_on_a_generated_dataset() {
    let t = tempfile::tempdir().unwrap();
    write(3000, 5, t.path());
    let d = load(t.path());
    let rows = d
        .experiment(
            &foon::Algorithm::PAPER,
            foon::Mode::Paper,
            |_, _| {},
            &|| false,
        )
        .unwrap()
        .rows;
    assert_eq!(rows.len(), d.goals.len() * foon::Algorithm::PAPER.len());
    assert!(rows.iter().all(|r| r.units().is_some()));
    assert!(
        rows.iter().any(|r| r.executable()),
        "some goals can be made"
    );
    assert!(rows.iter().any(|r| !r.reachable()), "some goals cannot");
}

/// The figures of a generated FOON of the real one's size against the real
/// one's: means within 30 % of the real value, shares within 0.1 (the
/// measured figures of both are in docs/generate.md).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_generated_foon_has_the_shape_of_the_real_one() {
    let real = common::shared_dataset();
    let r = FoonStats::measure(&real.problem);
    let t = tempfile::tempdir().unwrap();
    write(r.units, 1, t.path());
    let g = FoonStats::measure(&load(t.path()).problem);
    assert_eq!(g.units, r.units);
    let per_unit = |s: &FoonStats| s.objects as f64 / s.units as f64;
    let means = [
        ("objects per unit", per_unit(&g), per_unit(&r)),
        ("labels", g.labels as f64, r.labels as f64),
        ("motions", g.motions as f64, r.motions as f64),
        ("inputs per unit", g.inputs_per_unit, r.inputs_per_unit),
        ("outputs per unit", g.outputs_per_unit, r.outputs_per_unit),
        (
            "states per object",
            g.states_per_object,
            r.states_per_object,
        ),
        (
            "ingredients per list",
            g.ingredients_per_list,
            r.ingredients_per_list,
        ),
    ];
    for (name, gv, rv) in means {
        assert!(
            (gv - rv).abs() <= 0.3 * rv,
            "{name}: generated {gv:.3}, real {rv:.3}"
        );
    }
    let shares = [
        ("with ingredients", g.with_ingredients, r.with_ingredients),
        ("with container", g.with_container, r.with_container),
        ("bare", g.bare, r.bare),
        ("shared", g.shared, r.shared),
        ("multi producer", g.multi_producer, r.multi_producer),
        ("own output", g.own_output, r.own_output),
        ("on a cycle", g.on_cycle, r.on_cycle),
    ];
    for (name, gv, rv) in shares {
        assert!(
            (gv - rv).abs() <= 0.1,
            "{name}: generated {gv:.3}, real {rv:.3}"
        );
    }
    // Not just close on average: the features the searches trip over exist.
    assert!(g.own_output > 0.0 && g.on_cycle > 0.0 && g.multi_producer > 0.0);
}
