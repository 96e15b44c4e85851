//! The paper's reproduction on the shared data (`FOON_DATA`).

mod common;

use foon::experiment::{self, Outcome, Settings};
use foon::search::Mode;
use foon::{Algorithm, Dataset, Verdict};

fn paper_goals(dir: &std::path::Path) -> Vec<foon::ObjectSpec> {
    Dataset::read_goals(&dir.join("paper_goals.json")).unwrap()
}

fn paper_mode() -> Settings {
    Settings {
        mode: Mode::Paper,
        costs: None,
    }
}

#[test]
fn the_shared_foon_has_the_documented_size() {
    let Some(d) = common::shared_dataset() else {
        return;
    };
    let f = &d.problem.foon;
    assert_eq!(f.units().len(), 2376);
    assert_eq!(f.units_read(), 2376);
    assert_eq!(d.goals.len(), 25);
}

#[test]
fn ids_and_heuristic_2_match_the_paper_for_all_seven_goals() {
    let Some(dir) = common::shared_data() else {
        return;
    };
    let d = common::shared_dataset().unwrap();
    let goals = paper_goals(&dir);
    assert_eq!(goals.len(), 7);
    let rows = experiment::run(
        &d.problem,
        &goals,
        &[Algorithm::Ids, Algorithm::GbfsInputs],
        &paper_mode(),
    );
    for r in &rows {
        let paper = foon::paper::units(&r.goal.label, r.algorithm).unwrap();
        assert_eq!(
            r.units(),
            Some(paper as usize),
            "{} / {}",
            r.goal.label,
            r.algorithm
        );
    }
}

#[test]
fn whipped_cream_and_fried_rice_are_not_executable_and_say_why() {
    let Some(d) = common::shared_dataset() else {
        return;
    };
    let p = &d.problem;
    let rows = experiment::run(p, &d.goals, &Algorithm::PAPER, &paper_mode());
    assert_eq!(rows.len(), 25 * 3);
    for goal in ["whipped cream", "fried rice"] {
        for r in rows.iter().filter(|r| r.goal.label == goal) {
            let Outcome::Tree {
                verdict: Verdict::Blocked(b),
                reachable,
                ..
            } = &r.outcome
            else {
                panic!("{goal} / {} should not be executable", r.algorithm);
            };
            assert!(!reachable, "{goal} cannot be made from this kitchen");
            let why = b.explain(p);
            let unit = b.unit.expect("a unit blocks");
            assert!(why.contains(&format!("unit {}", unit.0)), "{why}");
            assert!(why.contains(&p.foon.describe(b.missing)), "{why}");
            assert!(why.contains("FOON.txt:"), "names the line: {why}");
        }
    }
}
