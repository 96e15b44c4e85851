//! The paper's reproduction on the shared data (`FOON_DATA`).

mod common;

use foon::Mode;
use foon::Outcome;
use foon::{Algorithm, Verdict};

fn paper_goals(dir: &std::path::Path) -> Vec<foon::ObjectSpec> {
    foon::formats::read_objects(&dir.join("paper_goals.json")).unwrap()
}

/// The rows of `algorithms` in the paper's mode for `goals`.
fn paper_rows(
    d: &foon::Dataset,
    goals: &[foon::ObjectSpec],
    algorithms: &[Algorithm],
) -> Vec<foon::Row> {
    d.experiment_on(goals, algorithms, Mode::Paper, |_, _| {}, &|| false)
        .unwrap()
        .rows
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_shared_foon_has_the_documented_size() {
    let d = common::shared_dataset();
    let f = &d.problem.foon;
    assert_eq!(f.units().len(), 2376);
    assert_eq!(f.units_read(), 2376);
    assert_eq!(d.goals.len(), 25);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn ids_and_heuristic_2_match_the_paper_for_all_seven_goals() {
    let dir = common::shared_data();
    let d = common::shared_dataset();
    let goals = paper_goals(&dir);
    assert_eq!(goals.len(), 7);
    let rows = paper_rows(&d, &goals, &[Algorithm::Ids, Algorithm::GbfsInputs]);
    for r in &rows {
        let paper = foon::paper_units(&r.goal.label, r.algorithm).unwrap();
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
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn whipped_cream_and_fried_rice_are_not_executable_and_say_why() {
    let d = common::shared_dataset();
    let p = &d.problem;
    let rows = paper_rows(&d, &d.goals, &Algorithm::PAPER);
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
            let why = foon::print::why_not::blocked(p, b);
            let unit = b.unit.expect("a unit blocks");
            assert!(why.contains(&format!("unit {}", unit.0)), "{why}");
            assert!(why.contains(&p.foon.describe(b.missing)), "{why}");
            assert!(why.contains("FOON.txt:"), "names the line: {why}");
        }
    }
}

/// The tie rules tried for heuristic 1 (docs/paper.md): none gives the paper's
/// column, and each gives the figures docs/paper.md quotes.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_simple_tie_rule_reproduces_heuristic_1() {
    use foon::{heuristics::CandidateScore, heuristics::Rate};
    use std::cmp::Reverse;
    let dir = common::shared_data();
    let d = common::shared_dataset();
    let p = &d.problem;
    let goals: Vec<foon::ObjId> = paper_goals(&dir)
        .iter()
        .map(|g| p.foon.find_spec(g).unwrap())
        .collect();
    let inputs = |u: foon::UnitId| foon::heuristics::FewestInputs.key(p, u);
    struct Rule<F>(F);
    impl<K: Ord, F: Fn(foon::UnitId) -> K> CandidateScore for Rule<F> {
        type Key = K;
        fn key(&self, _: &foon::Problem, u: foon::UnitId) -> K {
            (self.0)(u)
        }
    }
    fn column<S: CandidateScore>(p: &foon::Problem, goals: &[foon::ObjId], s: &S) -> Vec<usize> {
        goals
            .iter()
            .map(|&g| foon::heuristics::greedy(p, g, s).units.len())
            .collect()
    }
    let rate = |u: foon::UnitId| Reverse(Rate(p.success(u)));
    let columns = [
        (
            "ties to the earlier unit",
            column(p, &goals, &Rule(|u| (rate(u), u))),
        ),
        (
            "ties to the later unit",
            column(p, &goals, &Rule(|u| (rate(u), Reverse(u)))),
        ),
        (
            "ties to fewer inputs",
            column(p, &goals, &Rule(|u| (rate(u), inputs(u), u))),
        ),
        (
            "ties to more inputs",
            column(p, &goals, &Rule(|u| (rate(u), Reverse(inputs(u)), u))),
        ),
        (
            "lowest rate",
            column(p, &goals, &Rule(|u| (Rate(p.success(u)), u))),
        ),
    ];
    let paper: Vec<usize> = paper_goals(&dir)
        .iter()
        .map(|g| foon::paper_units(&g.label, Algorithm::GbfsSuccess).unwrap() as usize)
        .collect();
    for (name, col) in &columns {
        eprintln!("{name}: {col:?}");
        assert_ne!(col, &paper, "{name} reproduces the paper");
    }
    assert_eq!(columns[0].1, [10, 35, 7, 3, 1, 39, 45]);
    assert_eq!(columns[1].1, [15, 32, 7, 3, 1, 41, 19]);
}

/// The one walk of `paper::ids` against the paper's passes run one by one
/// (moved from the unit tests of `src/search/paper/ids.rs`).
mod one_walk {
    use foon::formats::{SuccessRates, Utensils, read_foon_str};
    use foon::paper::ids::retrieve;
    use foon::{ObjId, Problem, UnitId};
    use std::collections::{HashMap, HashSet};

    /// One depth-limited pass of the paper's search; `cut` says whether
    /// some object that needed a unit lay at the bound.
    fn bounded(p: &Problem, goal: ObjId, bound: u32) -> (Vec<UnitId>, bool) {
        // Shallowest depth at which each object was met: meeting it again
        // shallower re-opens it, since more lies within the bound from there.
        let mut depth: HashMap<ObjId, u32> = HashMap::new();
        let mut taken: HashSet<UnitId> = HashSet::new();
        let mut units = Vec::new();
        let mut cut = false;
        let mut stack = vec![(goal, 0u32)];
        while let Some((o, d)) = stack.pop() {
            match depth.get(&o) {
                Some(&seen) if seen <= d => continue,
                _ => {
                    depth.insert(o, d);
                }
            }
            if p.in_kitchen(o) {
                continue;
            }
            let Some(&u) = p.foon.producers(o).first() else {
                continue;
            };
            if d == bound {
                cut = true;
                continue;
            }
            if taken.insert(u) {
                units.push(u);
            }
            stack.extend(p.required(u).iter().rev().map(|&i| (i, d + 1)));
        }
        (units, cut)
    }

    /// The paper's search as written: bounds 0, 1, 2, ... in turn.
    fn one_by_one(p: &Problem, goal: ObjId) -> (Vec<UnitId>, u32) {
        let mut bound = 0;
        loop {
            let (units, cut) = bounded(p, goal, bound);
            if !cut {
                return (units, bound);
            }
            bound += 1;
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config::with_cases(1024))]
        /// On random small FOONs (cycles, shared objects, units that need
        /// their own outputs, objects met again shallower), the one walk
        /// returns what the paper's passes, run one by one, return: the same
        /// units in the same order, and the same bound, for every object as
        /// goal.
        #[test]
        fn one_walk_is_the_passes_one_by_one(
            units in proptest::collection::vec(
                (proptest::collection::vec(0u8..16, 1..4), proptest::collection::vec(0u8..16, 1..3)),
                1..40,
            ),
            kitchen in proptest::collection::vec(0u8..16, 0..4),
        ) {
            let mut text = String::new();
            for (ins, outs) in &units {
                for i in ins { text.push_str(&format!("O\to{i}\nS\ts\n")); }
                text.push_str("M\tm\n");
                for o in outs { text.push_str(&format!("O\to{o}\nS\ts\n")); }
                text.push_str("//\n");
            }
            let foon = read_foon_str(&text, "t.txt").unwrap();
            let kitchen: Vec<_> = kitchen
                .iter()
                .map(|k| foon::ObjectSpec { label: format!("o{k}"), states: vec!["s".into()], ..Default::default() })
                .collect();
            let p = Problem::new(foon, &kitchen, &Utensils::default(), &SuccessRates::default());
            for g in 0..p.foon.objects().len() as u32 {
                let (tree, bound) = retrieve(&p, ObjId(g));
                proptest::prop_assert_eq!((tree.units, bound), one_by_one(&p, ObjId(g)));
            }
        }
    }
}
