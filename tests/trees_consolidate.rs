//! `foon consolidate`: min-cost is exact (a property test against a brute
//! force written here, over small random candidate sets), and on the shared
//! generated trees the consolidated tree never costs more than the best
//! executable candidate; repaired trees are checked again by the checker
//! and by the engine's simulation.

mod common;

use foon::Consolidation;
use foon::{Algorithm, Input, Inputs, TreeChecker};
use proptest::prelude::*;
use std::collections::{BTreeMap, BTreeSet};
use std::sync::OnceLock;

const MOTIONS: [&str; 3] = ["m0", "m1", "m2"];
const KITCHEN: [&str; 3] = ["k0", "k1", "k2"];

/// A checker whose kitchen is `k0`..`k2` and whose motion list is `m0`..`m2`.
fn checker() -> &'static TreeChecker {
    static C: OnceLock<TreeChecker> = OnceLock::new();
    C.get_or_init(|| {
        let kitchen: Vec<String> = KITCHEN
            .iter()
            .map(|k| format!(r#"{{"label": "{k}", "states": ["raw"]}}"#))
            .collect();
        let motions: String = MOTIONS.iter().map(|m| format!("{m}\t0.5\n")).collect();
        TreeChecker::load(&Inputs {
            kitchen: Some(Input::text("k.json", format!("[{}]", kitchen.join(",")))),
            motions: Some(Input::text("m.txt", motions)),
            utensils: Some(Input::text("u.txt", "")),
            ..Inputs::default()
        })
        .expect("the test data loads")
    })
}

/// A unit of the test: input labels, motion, output label.
type TestUnit = (Vec<String>, usize, String);

/// The objects, lowest first: the kitchen's, then `a0`.., then the goal.
fn objects(n: usize) -> Vec<String> {
    let mut v: Vec<String> = KITCHEN.iter().map(|s| s.to_string()).collect();
    v.extend((0..n).map(|i| format!("a{i}")));
    v.push("g".to_string());
    v
}

/// Per object above the kitchen, two ways to make it: inputs among the
/// objects below it, and a motion.
fn recipes(n: usize) -> impl Strategy<Value = Vec<[(Vec<usize>, usize); 2]>> {
    let per_object: Vec<_> = (0..=n)
        .map(|i| {
            let below = KITCHEN.len() + i;
            let way = (
                proptest::collection::btree_set(0..below, 1..=2),
                0..MOTIONS.len(),
            )
                .prop_map(|(ins, m)| (ins.into_iter().collect::<Vec<_>>(), m));
            [way.clone(), way].prop_map(|w| w)
        })
        .collect();
    per_object
}

/// A candidate: for each object it needs, one of its two ways (`choice`
/// bit), its units written inputs first.
fn candidate(n: usize, ways: &[[(Vec<usize>, usize); 2]], choice: u32) -> Vec<TestUnit> {
    let names = objects(n);
    let mut out = Vec::new();
    let mut done = BTreeSet::new();
    fn visit(
        o: usize,
        names: &[String],
        ways: &[[(Vec<usize>, usize); 2]],
        choice: u32,
        done: &mut BTreeSet<usize>,
        out: &mut Vec<TestUnit>,
    ) {
        if o < KITCHEN.len() || !done.insert(o) {
            return;
        }
        let i = o - KITCHEN.len();
        let (ins, m) = &ways[i][((choice >> i) & 1) as usize];
        for &x in ins {
            visit(x, names, ways, choice, done, out);
        }
        out.push((
            ins.iter().map(|&x| names[x].clone()).collect(),
            *m,
            names[o].clone(),
        ));
    }
    visit(names.len() - 1, &names, ways, choice, &mut done, &mut out);
    out
}

fn state(label: &str) -> &'static str {
    if label.starts_with('k') {
        "raw"
    } else {
        "done"
    }
}

fn unit_list(units: &[TestUnit]) -> String {
    let obj = |l: &str| format!(r#"{{"label": "{l}", "states": ["{}"]}}"#, state(l));
    let us: Vec<String> = units
        .iter()
        .map(|(ins, m, out)| {
            let ins: Vec<String> = ins.iter().map(|l| obj(l)).collect();
            format!(
                r#"{{"input_nodes": [{}], "motion_node": "{}", "output_nodes": [{}]}}"#,
                ins.join(", "),
                MOTIONS[*m],
                obj(out)
            )
        })
        .collect();
    format!("[{}]", us.join(",\n"))
}

/// The cheapest set of the given units that makes `g` from the kitchen,
/// by trying every subset.
fn brute_force(units: &[TestUnit], cost: &[f64; 3]) -> Option<f64> {
    let mut best: Option<f64> = None;
    for mask in 0u32..(1 << units.len()) {
        let chosen: Vec<&TestUnit> = (0..units.len())
            .filter(|i| mask >> i & 1 == 1)
            .map(|i| &units[i])
            .collect();
        let mut have: BTreeSet<String> = KITCHEN.iter().map(|s| s.to_string()).collect();
        loop {
            let before = have.len();
            for (ins, _, out) in &chosen {
                if ins.iter().all(|i| have.contains(i)) {
                    have.insert(out.clone());
                }
            }
            if have.len() == before {
                break;
            }
        }
        if have.contains("g") {
            let c: f64 = chosen.iter().map(|(_, m, _)| cost[*m]).sum();
            if best.is_none_or(|b| c < b) {
                best = Some(c);
            }
        }
    }
    best
}

fn consolidate(cands: &[Vec<TestUnit>], cost: &[f64; 3]) -> Consolidation {
    let c = checker();
    let trees: Vec<_> = cands
        .iter()
        .enumerate()
        .map(|(i, u)| {
            c.read(&Input::text(format!("c{i}.json"), unit_list(u)))
                .unwrap()
        })
        .collect();
    let costs = foon::MotionCosts {
        per_motion: MOTIONS
            .iter()
            .zip(cost)
            .map(|(m, &c)| (m.to_string(), c))
            .collect(),
        default: 1.0,
    };
    c.consolidate(&trees, &costs, Algorithm::MinCost, false)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn min_cost_consolidation_is_exact(
        (n, ways, choices) in (1usize..=3).prop_flat_map(|n| (
            Just(n),
            recipes(n),
            proptest::collection::vec(any::<u32>(), 1..=4),
        )),
        cost in [0u32..=10, 0u32..=10, 0u32..=10],
    ) {
        let cost = cost.map(|c| f64::from(c) / 10.0);
        let cands: Vec<Vec<TestUnit>> = choices.iter().map(|&c| candidate(n, &ways, c)).collect();
        let got = consolidate(&cands, &cost);
        prop_assert!(got.candidates.iter().all(|c| c.executable), "{:?}", got.candidates);
        let mut all: BTreeMap<String, TestUnit> = BTreeMap::new();
        for u in cands.iter().flatten() {
            all.insert(format!("{u:?}"), u.clone());
        }
        let all: Vec<TestUnit> = all.into_values().collect();
        let want = brute_force(&all, &cost).expect("every candidate makes g");
        let tree = got.tree.as_ref().expect("a consolidated tree");
        prop_assert!((tree.cost - want).abs() < 1e-9, "consolidated {} brute force {want}", tree.cost);
        let (_, best) = got.best_candidate().unwrap();
        prop_assert!(tree.cost <= best + 1e-9);
        prop_assert_eq!(tree.from.len(), tree.order.len());
    }
}

fn generated() -> std::path::PathBuf {
    common::shared_data()
        .parent()
        .unwrap()
        .join("generated_trees")
}

fn shared_checker() -> (TreeChecker, foon::MotionCosts) {
    let mut c = TreeChecker::load(&Inputs::dir(common::shared_data())).unwrap();
    let costs = c
        .read_costs(&Input::Path(generated().join("motion_cost.json")))
        .unwrap();
    c.also_know(&costs);
    (c, costs)
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn consolidation_costs_no_more_than_the_best_executable_candidate() {
    let (checker, costs) = shared_checker();
    let groups = foon::trees_by_recipe(&generated()).unwrap();
    assert_eq!(groups.len(), 8);
    let mut consolidated = 0;
    for repair in [false, true] {
        for (recipe, inputs) in &groups {
            let trees: Vec<_> = inputs.iter().map(|i| checker.read(i).unwrap()).collect();
            let c = checker.consolidate(&trees, &costs, Algorithm::MinCost, repair);
            assert_eq!(c.candidates.len(), trees.len());
            let Some((_, best)) = c.best_candidate() else {
                assert!(c.tree.is_none(), "{recipe}");
                continue;
            };
            let tree = c
                .tree
                .as_ref()
                .unwrap_or_else(|| panic!("{recipe}: no tree"));
            assert!(tree.cost <= best + 1e-9, "{recipe}: {} > {best}", tree.cost);
            consolidated += 1;
        }
    }
    assert!(consolidated > 0);
}

/// An object as this test keys it: its words lower-cased and trimmed,
/// states and ingredients as sets.
fn object_key(o: &foon::ObjectSpec) -> String {
    let w = |s: &str| s.trim().to_lowercase();
    let set = |v: &[String]| v.iter().map(|s| w(s)).collect::<BTreeSet<_>>();
    format!(
        "{}|{:?}|{:?}|{}",
        w(&o.label),
        set(&o.states),
        set(&o.ingredients),
        o.container.as_deref().map(w).unwrap_or_default()
    )
}

/// The test's own walk of a tree in order: an object that a unit makes
/// (an output not among its inputs) is not taken, by a unit other than a
/// utensil's, before the first unit that makes it; the goal is made.
/// Returns what is wrong, if anything.
fn walk(
    units: &[foon::formats::ListedUnit],
    goal: &foon::ObjectSpec,
    utensils: &BTreeSet<String>,
) -> Option<String> {
    let makes = |u: &foon::formats::ListedUnit| -> BTreeSet<String> {
        let ins: BTreeSet<String> = u.input_nodes.iter().map(object_key).collect();
        u.output_nodes
            .iter()
            .map(object_key)
            .filter(|k| !ins.contains(k))
            .collect()
    };
    let made_by: Vec<BTreeSet<String>> = units.iter().map(makes).collect();
    let mut made: BTreeSet<String> = BTreeSet::new();
    for (i, u) in units.iter().enumerate() {
        for x in &u.input_nodes {
            let k = object_key(x);
            let later = made_by[i..].iter().any(|m| m.contains(&k));
            if later && !made.contains(&k) && !utensils.contains(&x.label.trim().to_lowercase()) {
                return Some(format!("unit {} takes {k} before it is made", i + 1));
            }
        }
        made.extend(made_by[i].iter().cloned());
    }
    let g = object_key(goal);
    (!made.contains(&g)
        && !units
            .iter()
            .any(|u| u.input_nodes.iter().any(|x| object_key(x) == g)))
    .then(|| format!("no unit makes the goal {g}"))
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn every_repaired_tree_is_executable_by_the_checker_and_the_engine() {
    let utensils: BTreeSet<String> =
        std::fs::read_to_string(common::shared_data().join("utensils.txt"))
            .unwrap()
            .lines()
            .map(|l| l.trim().to_lowercase())
            .filter(|l| !l.is_empty())
            .collect();
    // As `foon check --tree` checks (the FOON's and motion.txt's motions),
    // and as `consolidate` does (the cost list's motions known too).
    let plain = TreeChecker::load(&Inputs::dir(common::shared_data())).unwrap();
    let (with_costs, _) = shared_checker();
    let t = tempfile::tempdir().unwrap();
    for checker in [&plain, &with_costs] {
        let mut trees = 0;
        for (recipe, inputs) in foon::trees_by_recipe(&generated()).unwrap() {
            for (i, input) in inputs.iter().enumerate() {
                trees += 1;
                let tree = checker.read(input).unwrap();
                let r = checker.repair(&tree, None);
                // Without the cost list, a motion whose change the FOON
                // does not show is left as written, flagged (issue 28); any
                // other fault of form, flow or conservation is mended.
                let flagged_motion_only = r.check.faults.iter().all(|f| {
                    f.kind == foon::FaultKind::Transition
                        || matches!(f.detail, foon::Detail::UnknownMotion(_))
                });
                if !r.check.executable() {
                    assert!(
                        std::ptr::eq(checker, &plain) && flagged_motion_only,
                        "{recipe} {i}: {:?}",
                        r.check.why_not()
                    );
                    continue;
                }
                // Every fix says what it did and why.
                assert!(
                    r.fixes
                        .iter()
                        .all(|f| !f.fix.is_empty() && !f.reason.is_empty())
                );
                // Written in the input's form and read back: the same check.
                let path = t.path().join(format!("{recipe}-{i}.json"));
                checker.write_tree(&r.tree, &path).unwrap();
                let again = checker.read(&Input::Path(path)).unwrap();
                assert_eq!(again.units, r.tree.units);
                let c = checker.check(&again, None);
                assert!(c.executable(), "{recipe} {i} read back");
                assert_eq!(c.faults.len(), r.check.faults.len());
                // The engine's simulation of the same units.
                let goal = c.goal.as_ref().expect("a goal");
                let g = c.problem.foon.find_spec(goal).unwrap();
                let mut units: Vec<foon::UnitId> = c.ids.clone();
                units.dedup();
                let sim = foon::TaskTree { goal: g, units }.check(&c.problem);
                assert!(sim.is_executable(), "{recipe} {i}");
                // And this test's own walk of the written units.
                assert_eq!(walk(&again.units, goal, &utensils), None, "{recipe} {i}");
            }
        }
        assert_eq!(trees, 30);
    }
}
