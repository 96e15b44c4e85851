//! Optimality is tested, not assumed: on thousands of random small FOONs the
//! exact searches and the sound IDS depth are compared with brute force over
//! every set of units; on the shared data the optimum is compared with an
//! independent breadth-first search over sets of reached objects.

mod common;

use foon::answer::Outcome;
use foon::format::{read_foon_str, read_motions_str, read_objects_str, read_utensils_str};
use foon::search::exact::{cost, optimal};
use foon::search::reachability::Reachability;
use foon::search::{Algorithm, Mode, Retrieval};
use foon::{ObjId, Problem, TaskTree, UnitId};
use proptest::prelude::*;
use std::collections::HashSet;

/// A random FOON: `units` as (motion, inputs, outputs) over objects `o0..`,
/// each with state `s` (so none is a bare tool), a kitchen, and a user's
/// cost per motion (0 included).
#[derive(Debug, Clone)]
struct Small {
    units: Vec<(usize, Vec<usize>, Vec<usize>)>,
    kitchen: Vec<usize>,
    costs: Vec<u8>,
}

const MOTIONS: [(&str, f64); 4] = [("chop", 0.1), ("pour", 0.9), ("mix", 0.6), ("heat", 0.3)];

fn small() -> impl Strategy<Value = Small> {
    let objects = 7usize;
    let unit = (
        0..MOTIONS.len(),
        proptest::collection::vec(0..objects, 1..=3),
        proptest::collection::vec(0..objects, 1..=2),
    );
    (
        proptest::collection::vec(unit, 1..=8),
        proptest::collection::vec(0..objects, 0..=3),
        proptest::collection::vec(0u8..4, MOTIONS.len()),
    )
        .prop_map(|(units, kitchen, costs)| Small {
            units,
            kitchen,
            costs,
        })
}

fn problem(s: &Small) -> Problem {
    let mut text = String::new();
    for (m, ins, outs) in &s.units {
        for i in ins {
            text.push_str(&format!("O\to{i}\nS\ts\n"));
        }
        text.push_str(&format!("M\t{}\n", MOTIONS[*m].0));
        for o in outs {
            text.push_str(&format!("O\to{o}\nS\ts\n"));
        }
        text.push_str("//\n");
    }
    let kitchen: Vec<String> = s
        .kitchen
        .iter()
        .map(|k| format!(r#"{{"label":"o{k}","states":["s"]}}"#))
        .collect();
    let motions: String = MOTIONS.iter().map(|(m, r)| format!("{m}\t{r}\n")).collect();
    Problem::new(
        read_foon_str(&text, "random.txt").unwrap(),
        &read_objects_str(&format!("[{}]", kitchen.join(",")), "k.json").unwrap(),
        &read_utensils_str("", "u.txt").unwrap(),
        &read_motions_str(&motions, "m.txt").unwrap(),
    )
}

/// Brute force over every set of units: the fewest units, the best
/// probability, the least depth and the least user cost of any executable
/// tree for `goal`.
fn brute(p: &Problem, goal: ObjId, costs: &cost::MotionCosts) -> Option<(usize, f64, u32, f64)> {
    let n = p.foon.units().len();
    let mut best: Option<(usize, f64, u32, f64)> = None;
    for mask in 0u32..(1 << n) {
        let units: Vec<UnitId> = (0..n as u32)
            .filter(|i| mask & (1 << i) != 0)
            .map(UnitId)
            .collect();
        let tree = TaskTree {
            goal,
            units: units.clone(),
        };
        if !tree.check(p).is_executable() {
            continue;
        }
        let prob = tree.probability(p);
        let depth = depth_with(p, &units, goal);
        let spent: f64 = units.iter().map(|&u| costs.of(p, u)).sum();
        best = Some(match best {
            None => (units.len(), prob, depth, spent),
            Some((c, pr, d, m)) => (c.min(units.len()), pr.max(prob), d.min(depth), m.min(spent)),
        });
    }
    best
}

/// Least number of rounds in which `units` make `goal` from the kitchen
/// (each round runs every unit whose inputs are available): the least depth
/// of a tree over these units.
fn depth_with(p: &Problem, units: &[UnitId], goal: ObjId) -> u32 {
    let mut have: HashSet<ObjId> = (0..p.foon.objects().len() as u32)
        .map(ObjId)
        .filter(|&o| p.in_kitchen(o))
        .collect();
    let mut round = 0;
    while !have.contains(&goal) {
        round += 1;
        let fire: Vec<UnitId> = units
            .iter()
            .copied()
            .filter(|&u| p.required(u).iter().all(|i| have.contains(i)))
            .collect();
        let before = have.len();
        for u in fire {
            have.extend(p.foon.outputs(u).iter().copied());
        }
        assert!(have.len() > before, "an executable set makes its goal");
    }
    round
}

struct NoOrder;

impl foon::test_door::CandidateOrder for NoOrder {
    fn order(&self, _: &Problem, _: ObjId, _: &mut Vec<UnitId>) {}
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn exact_searches_and_ids_depth_match_brute_force(s in small()) {
        let p = problem(&s);
        let reach = Reachability::compute(&p);
        let text: String = MOTIONS.iter().zip(&s.costs).map(|((m, _), c)| format!("{m}\t{c}\n")).collect();
        let costs = foon::format::read_costs_str(&text, "costs.txt").unwrap();
        for g in 0..p.foon.objects().len() as u32 {
            let goal = ObjId(g);
            let truth = brute(&p, goal, &costs);
            let opt = optimal::solve(&p, &reach, goal, &cost::UnitCount);
            let max = optimal::solve(&p, &reach, goal, &cost::NegLogSuccess);
            prop_assert_eq!(truth.is_some(), reach.can_make(goal));
            let Some((fewest, likeliest, shallowest, cheapest)) = truth else {
                prop_assert!(opt.is_none() && max.is_none());
                let r = foon::search::retrieve(&p, &reach, goal, Algorithm::Ids, Mode::Sound, None);
                prop_assert!(matches!(r, Retrieval::CannotMake(_)));
                continue;
            };
            let (opt, max) = (opt.unwrap(), max.unwrap());
            prop_assert!(opt.tree.check(&p).is_executable());
            prop_assert!(max.tree.check(&p).is_executable());
            prop_assert_eq!(opt.tree.units.len(), fewest);
            let mine = optimal::solve(&p, &reach, goal, &costs).unwrap();
            prop_assert!(mine.tree.check(&p).is_executable());
            let spent: f64 = mine.tree.units.iter().map(|&u| costs.of(&p, u)).sum();
            prop_assert_eq!(spent, cheapest);
            let prob = max.tree.probability(&p);
            prop_assert!((prob - likeliest).abs() <= 1e-9 * likeliest, "{} vs {}", prob, likeliest);
            // The strict search, the fallback when backtracking runs out of
            // budget, still finds a tree of least depth.
            let strict = foon::test_door::Search::new(&p, &reach, &NoOrder, true)
                .solve(goal, shallowest)
                .expect("no budget in strict mode")
                .expect("a tree at the least depth");
            let strict_tree = TaskTree { goal, units: strict.units };
            prop_assert!(strict_tree.check(&p).is_executable());
            prop_assert_eq!(strict.depth, shallowest);
            for alg in [Algorithm::Ids, Algorithm::GbfsSuccess, Algorithm::GbfsInputs] {
                let Retrieval::Tree(found) = foon::search::retrieve(&p, &reach, goal, alg, Mode::Sound, None) else {
                    panic!("{alg}: the goal can be made");
                };
                prop_assert!(found.tree.check(&p).is_executable(), "{}", alg);
                prop_assert!(found.tree.units.len() >= fewest);
                if alg == Algorithm::Ids {
                    prop_assert_eq!(found.depth, Some(shallowest));
                    prop_assert!(depth_with(&p, &found.tree.units, goal) <= shallowest);
                }
            }
        }
    }
}

/// Breadth-first search over sets of reached objects, one unit per step, on
/// the relevant units of a goal: the fewest units, found by a method that
/// shares nothing with the hitting sets. `None` when it gives up.
fn fewest_by_bfs(p: &Problem, reach: &Reachability, goal: ObjId, limit: usize) -> Option<usize> {
    let task = foon::search::relaxed::RelaxedTask::build(
        p,
        goal,
        |u| reach.unit_can_run(u),
        &cost::UnitCount,
    )?;
    let words = task.n_facts().div_ceil(64);
    let start = vec![0u64; words];
    let has = |s: &[u64], f: u32| s[f as usize / 64] & (1 << (f % 64)) != 0;
    let mut seen: HashSet<Vec<u64>> = HashSet::from([start.clone()]);
    let mut level = vec![start];
    let mut steps = 0;
    loop {
        if level.iter().any(|s| has(s, task.goal)) {
            return Some(steps);
        }
        steps += 1;
        let mut next = Vec::new();
        for s in &level {
            for a in 0..task.n_actions() {
                if !task.pre.row(a).iter().all(|&f| has(s, f))
                    || task.add.row(a).iter().all(|&f| has(s, f))
                {
                    continue;
                }
                let mut t = s.clone();
                for &f in task.add.row(a) {
                    t[f as usize / 64] |= 1 << (f % 64);
                }
                if seen.insert(t.clone()) {
                    next.push(t);
                }
            }
        }
        if seen.len() > limit || next.is_empty() {
            return None;
        }
        level = next;
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_optimum_on_the_shared_data_matches_an_independent_search() {
    let d = common::shared_dataset();
    let p = &d.problem;
    let reach = Reachability::compute(p);
    let mut checked = Vec::new();
    for g in &d.goals {
        let goal = p.foon.find_spec(g).unwrap();
        let Some(opt) = optimal::solve(p, &reach, goal, &cost::UnitCount) else {
            continue;
        };
        if let Some(bfs) = fewest_by_bfs(p, &reach, goal, 20_000) {
            assert_eq!(opt.tree.units.len(), bfs, "{}", g.label);
            checked.push(g.label.clone());
        }
    }
    eprintln!(
        "optimum confirmed by breadth-first search for: {}",
        checked.join(", ")
    );
    assert!(
        checked.len() >= 8,
        "only {} goals checked: {checked:?}",
        checked.len()
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn in_sound_mode_every_tree_runs_and_the_optimum_is_never_beaten() {
    let d = common::shared_dataset();
    let p = &d.problem;
    let rows = foon::experiment::run(p, &d.goals, &Algorithm::DEFAULT, &Default::default());
    for g in &d.goals {
        let mine: Vec<_> = rows.iter().filter(|r| r.goal.label == g.label).collect();
        let get = |a: Algorithm| mine.iter().find(|r| r.algorithm == a).unwrap();
        if ["whipped cream", "fried rice"].contains(&g.label.as_str()) {
            for r in &mine {
                let Outcome::CannotMake { why, .. } = &r.outcome else {
                    panic!("{} / {}: cannot be made", g.label, r.algorithm)
                };
                assert!(!why.blockers.is_empty());
                let report = foon::emit::why_not::report(p, why);
                for &b in &why.blockers {
                    assert!(report.contains(&p.foon.describe(b)), "{report}");
                }
            }
            continue;
        }
        for r in &mine {
            assert!(
                r.executable(),
                "{} / {}: {:?}",
                g.label,
                r.algorithm,
                foon::emit::why_not::why(p, r)
            );
        }
        let fewest = get(Algorithm::Optimal).units().unwrap();
        let likeliest = get(Algorithm::MaxSuccess).probability(p).unwrap();
        for r in &mine {
            assert!(
                r.units().unwrap() >= fewest,
                "{} / {}",
                g.label,
                r.algorithm
            );
            assert!(
                r.probability(p).unwrap() <= likeliest * (1.0 + 1e-9),
                "{} / {}",
                g.label,
                r.algorithm
            );
        }
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn sound_greedy_keeps_the_papers_tree_where_that_tree_runs() {
    let d = common::shared_dataset();
    let p = &d.problem;
    let reach = Reachability::compute(p);
    let mut kept = 0;
    for g in &d.goals {
        let goal = p.foon.find_spec(g).unwrap();
        for alg in [Algorithm::GbfsSuccess, Algorithm::GbfsInputs] {
            let paper = foon::search::paper(p, goal, alg).tree;
            if !paper.check(p).is_executable() {
                continue;
            }
            let Retrieval::Tree(sound) =
                foon::search::retrieve(p, &reach, goal, alg, Mode::Sound, None)
            else {
                panic!()
            };
            assert_eq!(sound.tree.units, paper.units, "{} / {alg}", g.label);
            kept += 1;
        }
    }
    assert!(kept > 20);
}
