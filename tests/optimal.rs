//! Optimality and soundness are tested, not assumed, against an oracle that
//! shares no code with the engine (`tests/oracle/`, written from
//! `../shared/docs/retrieval.md`): its own reader, utensil rule, notion of
//! what a unit makes, executability check, exploration and brute force.
//!
//! * On thousands of random small FOONs, written as FOON text and read by
//!   both, the exact searches (`optimal`, `max-success`, `min-cost`), the
//!   sound IDS depth and the strict fallback are compared with brute force
//!   over every set of units; every tree the engine returns is read back
//!   from its FOON text and checked by the oracle's simulation.
//! * On the shared data (`FOON_DATA`), the readers agree, every sound tree
//!   of the 25 goals runs, the optimum matches the oracle's exact search
//!   where that search finishes, and the paper's trees are executable exactly
//!   where docs/paper.md says.
//! * The oracle itself is checked by hand on tiny FOONs.

mod common;
mod oracle;

use oracle::{Object, World, same_probability};
use proptest::prelude::*;
use std::collections::{HashMap, HashSet};
use std::path::Path;

// ====================================================================
// The engine. Every call into the crate is in this module, through public
// paths, so that it is easy to re-point when the crate is reorganised.
// What leaves it is text: trees as FOON text, objects as JSON.
// ====================================================================

mod engine {
    use foon::MotionCosts;
    use foon::Reachability;
    use foon::heuristics::{AndOrSearch, CandidateOrder};
    use foon::{Algorithm, Mode, Retrieval};
    use foon::{ObjId, Problem, TaskTree, UnitId};
    use std::path::Path;

    pub struct Engine {
        p: Problem,
        reach: Reachability,
        costs: Option<MotionCosts>,
    }

    /// An object of the engine's, as a goal.
    #[derive(Clone, Copy, Debug)]
    pub struct Goal(ObjId);

    /// A tree the engine returned.
    #[derive(Debug)]
    pub struct Tree {
        /// Its units as FOON text, in the engine's order.
        pub text: String,
        /// The engine's own executability check of it.
        pub executable: bool,
        pub depth: Option<u32>,
        pub cost: Option<f64>,
    }

    #[derive(Debug)]
    pub enum Answer {
        Tree(Tree),
        /// "Cannot be made": the blocking objects and the kitchen additions
        /// as JSON, and whether the printed report names every blocker.
        CannotMake {
            blockers: Vec<String>,
            additions: Option<Vec<String>>,
            report_names_blockers: bool,
        },
    }

    impl Engine {
        /// The engine's readers on the four inputs as text.
        pub fn read(foon: &str, kitchen: &str, utensils: &str, motions: &str) -> Engine {
            use foon::formats::*;
            Engine::new(Problem::new(
                read_foon_str(foon, "random.txt").unwrap(),
                &read_objects_str(kitchen, "kitchen.json").unwrap(),
                &read_utensils_str(utensils, "utensils.txt").unwrap(),
                &read_motions_str(motions, "motion.txt").unwrap(),
            ))
        }

        /// The engine's reader on a FOON alone (empty kitchen, no utensils,
        /// no rates), or its error.
        pub fn try_read(foon: &str) -> Result<Engine, String> {
            let f =
                foon::formats::read_foon_str(foon, "subgraph.txt").map_err(|e| e.to_string())?;
            Ok(Engine::new(Problem::new(
                f,
                &[],
                &Default::default(),
                &Default::default(),
            )))
        }

        /// The standard files of a data directory, as the command loads them.
        pub fn load(dir: &Path) -> Engine {
            let d = foon::Dataset::load(&foon::Inputs::dir(dir)).expect("the shared data loads");
            Engine::new(d.problem)
        }

        fn new(p: Problem) -> Engine {
            let reach = Reachability::compute(&p);
            Engine {
                p,
                reach,
                costs: None,
            }
        }

        /// A user's costs file for `min-cost`.
        pub fn set_costs(&mut self, text: &str) {
            self.costs = Some(foon::formats::read_costs_str(text, "costs.txt").unwrap());
        }

        /// The engine's object equal to this one (a one-object JSON list's
        /// entry), if it has one.
        pub fn goal(&self, object_json: &str) -> Option<Goal> {
            let specs =
                foon::formats::read_objects_str(&format!("[{object_json}]"), "goal").unwrap();
            self.p.foon.find_spec(&specs[0]).map(Goal)
        }

        /// Every object, as JSON, in the order of the engine's ids.
        pub fn objects(&self) -> Vec<String> {
            let f = &self.p.foon;
            (0..f.objects().len() as u32)
                .map(|o| self.object_json(ObjId(o)))
                .collect()
        }

        /// Every unit, as FOON text, in the order of the engine's ids.
        pub fn units(&self) -> Vec<String> {
            self.p.foon.unit_ids().map(|u| self.text(&[u])).collect()
        }

        pub fn units_read(&self) -> usize {
            self.p.foon.units_read()
        }

        /// The goal's reachability level (`None`: cannot be made).
        pub fn level(&self, g: Goal) -> Option<u32> {
            self.reach
                .can_make(g.0)
                .then(|| self.reach.object_level(g.0))
        }

        /// `foon search --algorithm NAME` (`--paper` with `paper`).
        pub fn retrieve(&self, g: Goal, algorithm: &str, paper: bool) -> Answer {
            let alg: Algorithm = algorithm.parse().unwrap();
            let mode = if paper { Mode::Paper } else { Mode::Sound };
            match foon::retrieve(&self.p, &self.reach, g.0, alg, mode, self.costs.as_ref()) {
                Retrieval::Tree(f) => Answer::Tree(self.tree(g, f.tree.units, f.depth, f.cost)),
                Retrieval::CannotMake(why) => {
                    let report = foon::print::why_not::report(&self.p, &why);
                    Answer::CannotMake {
                        report_names_blockers: why
                            .blockers
                            .iter()
                            .all(|&b| report.contains(&self.p.foon.describe(b))),
                        blockers: why.blockers.iter().map(|&b| self.object_json(b)).collect(),
                        additions: why
                            .additions
                            .as_ref()
                            .map(|a| a.iter().map(|&o| self.object_json(o)).collect()),
                    }
                }
            }
        }

        /// The strict search (the fallback when backtracking runs out of
        /// budget), candidates in file order, at depth bound `depth`.
        pub fn strict(&self, g: Goal, depth: u32) -> Option<Tree> {
            struct FileOrder;
            impl CandidateOrder for FileOrder {
                fn order(&self, _: &Problem, _: ObjId, _: &mut Vec<UnitId>) {}
            }
            let s = AndOrSearch::new(&self.p, &self.reach, &FileOrder, true)
                .solve(g.0, depth)
                .expect("no budget in strict mode")?;
            Some(self.tree(g, s.units, Some(s.depth), None))
        }

        fn tree(&self, g: Goal, units: Vec<UnitId>, depth: Option<u32>, cost: Option<f64>) -> Tree {
            let text = self.text(&units);
            let executable = TaskTree { goal: g.0, units }.check(&self.p).is_executable();
            Tree {
                text,
                executable,
                depth,
                cost,
            }
        }

        fn text(&self, units: &[UnitId]) -> String {
            let mut s = String::new();
            foon::formats::foon_text::write_units(&self.p.foon, units, &mut s);
            s
        }

        fn object_json(&self, o: ObjId) -> String {
            let spec = self.p.foon.object(o).to_spec(&self.p.foon.names);
            serde_json::to_string(&spec).unwrap()
        }
    }
}

use engine::{Answer, Engine};

// ====================================================================
// Judging an answer with the oracle
// ====================================================================

/// The oracle's reading of a tree the engine returned: its units as the
/// oracle's unit indices, each a unit of the FOON, none repeated, and the
/// set executable for `goal` by the oracle's simulation.
fn judged(w: &World, t: &engine::Tree, goal: usize, what: &str) -> Result<Vec<usize>, String> {
    let units = w
        .tree(&t.text)
        .map_err(|e| format!("{what}: {e}\n{}", t.text))?;
    let distinct: HashSet<usize> = units.iter().copied().collect();
    if distinct.len() != units.len() {
        return Err(format!("{what}: a unit taken twice\n{}", t.text));
    }
    if !w.executable(&units, goal) {
        return Err(format!("{what}: not executable per the oracle\n{}", t.text));
    }
    if !t.executable {
        return Err(format!(
            "{what}: the engine calls its own tree not executable"
        ));
    }
    Ok(units)
}

/// A "cannot be made" answer judged by the oracle: every blocker is an
/// object of the FOON that is not in the kitchen and cannot be made, and
/// adding the kitchen additions (if any) makes the goal possible.
fn judge_cannot_make(w: &World, answer: &Answer, goal: usize, what: &str) -> Result<(), String> {
    let Answer::CannotMake {
        blockers,
        additions,
        report_names_blockers,
    } = answer
    else {
        return Err(format!("{what}: a tree for a goal that cannot be made"));
    };
    let levels = w.explore().object_level;
    if blockers.is_empty() || !report_names_blockers {
        return Err(format!("{what}: no blockers, or not all in the report"));
    }
    for b in blockers {
        let o = one_object(w, b)?;
        if w.kitchen[o] || levels[o].is_some() {
            return Err(format!("{what}: blocker {b} can be had"));
        }
    }
    if let Some(add) = additions {
        let mut kitchen: Vec<Object> = (0..w.kitchen.len())
            .filter(|&o| w.kitchen[o])
            .map(|o| w.foon.objects[o].clone())
            .collect();
        for a in add {
            kitchen.push(w.foon.objects[one_object(w, a)?].clone());
        }
        let more = World::new(
            w.foon.clone(),
            &kitchen,
            w.utensils.clone(),
            w.rates.clone(),
        );
        if more.explore().object_level[goal].is_none() {
            return Err(format!(
                "{what}: the additions {add:?} do not make it possible"
            ));
        }
    }
    Ok(())
}

fn one_object(w: &World, json: &str) -> Result<usize, String> {
    let o = oracle::read_objects(&format!("[{json}]"))?;
    w.find(&o[0])
        .ok_or(format!("{json}: not an object of the FOON"))
}

// ====================================================================
// Random small FOONs
// ====================================================================

/// The objects random FOONs are made of. Each has several spellings that the
/// rules say are one object (case, trailing white space, the ID'd dialect's
/// flag, the order of states and ingredients, a space after a comma, a
/// second `{…}` adding to the ingredients, a second `[…]` replacing the
/// container), and a kitchen entry.
const POOL: [(&[&str], &str); 12] = [
    (
        &["O\tonion\nS\twhole\n", "O\tOnion \nS\tWhole\n"],
        r#"{"label":"onion","states":["whole"],"ingredients":[],"container":null}"#,
    ),
    (
        &["O\tonion\nS\tchopped\n", "O\tonion\t1\nS\tchopped \n"],
        r#"{"label":"Onion","states":["chopped"]}"#,
    ),
    // X in [a utensil] ...
    (
        &[
            "O\tonion\nS\tin\t[bowl]\n",
            "O\tonion\nS\tin\t[plate]\nS\tin\t[Bowl ]\n",
        ],
        r#"{"label":"onion","states":null,"container":"bowl"}"#,
    ),
    // ... and the utensil holding exactly X: not required next to it.
    (
        &[
            "O\tbowl\nS\tcontains\t{onion}\n",
            "O\tbowl\nS\tcontains\t{ onion}\n",
        ],
        r#"{"label":"bowl","ingredients":["onion"]}"#,
    ),
    // A utensil holding two: always required.
    (
        &[
            "O\tbowl\nS\tcontains\t{onion,salt}\n",
            "O\tbowl\nS\tcontains\t{salt, onion}\n",
            "O\tbowl\nS\tcontains\t{salt}\nS\tcontains\t{onion}\n",
        ],
        r#"{"label":"bowl","ingredients":["salt","onion"]}"#,
    ),
    (
        &["O\tsalt\nS\tin\t[bowl]\n"],
        r#"{"label":"salt","container":"bowl"}"#,
    ),
    // Not a utensil: always required.
    (
        &["O\tplate\nS\tcontains\t{onion}\n"],
        r#"{"label":"plate","ingredients":["onion"]}"#,
    ),
    (
        &["O\tonion\nS\tin\t[plate]\n"],
        r#"{"label":"onion","container":"plate"}"#,
    ),
    // A bare tool: handed back by a unit that lists it, never made.
    (
        &["O\tknife\n", "O\tKnife\t0\n"],
        r#"{"label":"knife","states":[],"ingredients":[],"container":null}"#,
    ),
    (
        &[
            "O\tsalad\nS\tmixed\nS\tcontains\t{onion,salt}\nS\tin\t[bowl]\n",
            "O\tsalad\nS\tin\t[bowl]\nS\tcontains\t{salt,onion}\nS\tmixed\n",
        ],
        r#"{"label":"salad","states":["mixed"],"ingredients":["onion","salt"],"container":"bowl"}"#,
    ),
    (
        &["O\tbowl\nS\tempty\n"],
        r#"{"label":"bowl","states":["empty"]}"#,
    ),
    // X in [the utensil] with a state as well.
    (
        &["O\tonion\nS\tchopped\nS\tin\t[bowl]\n"],
        r#"{"label":"onion","states":["chopped"],"container":"bowl"}"#,
    ),
];

/// Inputs that come in pairs: the utensil rule's case, and its near misses.
const PAIRS: [(usize, usize); 4] = [(3, 2), (3, 11), (4, 2), (6, 7)];

/// `motion.txt` of the random FOONs; `stir` is used but not listed (its
/// rate is the documented default).
const MOTIONS: [(&str, f64); 5] = [
    ("chop", 0.1),
    ("pour", 0.9),
    ("mix", 0.6),
    ("heat", 0.3),
    ("rinse", 1.0),
];
const USED_MOTIONS: [&str; 6] = ["chop", "pour", "mix", "heat", "rinse", "stir"];

/// A random FOON: units as (motion, input picks, output picks) where a pick
/// is an object and a spelling, a kitchen, and a user's cost for each listed
/// motion (0 included; `stir` costs the default). `rich` FOONs are made of
/// [`POOL`] (and [`PAIRS`]); the others, as before the oracle, of seven
/// objects `o0`..`o6`, each with state `s`.
#[derive(Debug, Clone)]
struct Small {
    rich: bool,
    units: Vec<SmallUnit>,
    kitchen: Vec<usize>,
    costs: Vec<u8>,
}

/// (motion, input picks, output picks); a pick is (object, spelling).
type SmallUnit = (usize, Vec<(usize, usize)>, Vec<(usize, usize)>);

const PLAIN: usize = 7;

/// Plain FOONs, as before the oracle: 1-3 inputs and 1-2 outputs of seven
/// objects, 0-3 of them in the kitchen, the first four motions.
fn plain() -> impl Strategy<Value = Small> {
    let unit = (
        0..4usize,
        proptest::collection::vec((0..PLAIN, Just(0usize)), 1..=3),
        proptest::collection::vec((0..PLAIN, Just(0usize)), 1..=2),
    );
    small(false, unit, 0..PLAIN, 0..=3)
}

/// Rich FOONs: 1-2 input picks (below `POOL.len()` one object, above it a
/// pair) and 1-2 outputs of [`POOL`], 0-6 in the kitchen, all six motions.
fn rich() -> impl Strategy<Value = Small> {
    let unit = (
        0..USED_MOTIONS.len(),
        proptest::collection::vec((0..POOL.len() + PAIRS.len(), 0..3usize), 1..=2),
        proptest::collection::vec((0..POOL.len(), 0..3usize), 1..=2),
    );
    small(true, unit, 0..POOL.len(), 0..=6)
}

fn small(
    rich: bool,
    unit: impl Strategy<Value = SmallUnit>,
    object: std::ops::Range<usize>,
    stocked: std::ops::RangeInclusive<usize>,
) -> impl Strategy<Value = Small> {
    (
        proptest::collection::vec(unit, 1..=8),
        proptest::collection::vec(object, stocked),
        proptest::collection::vec(0u8..4, MOTIONS.len()),
    )
        .prop_map(move |(units, kitchen, costs)| Small {
            rich,
            units,
            kitchen,
            costs,
        })
}

/// The FOON text, kitchen, utensils, motion rates and costs of `s`.
fn texts(s: &Small) -> [String; 5] {
    let spell = |(o, v): (usize, usize)| match s.rich {
        true => POOL[o].0[v % POOL[o].0.len()].to_string(),
        false => format!("O\to{o}\nS\ts\n"),
    };
    let mut foon = String::from("# a random FOON\n//\n");
    for (m, ins, outs) in &s.units {
        for &(i, v) in ins {
            if !s.rich || i < POOL.len() {
                foon.push_str(&spell((i, v)));
            } else {
                let (a, b) = PAIRS[i - POOL.len()];
                foon.push_str(&spell((a, v)));
                foon.push_str(&spell((b, v)));
            }
        }
        foon.push_str(&format!("M\t{}\n", USED_MOTIONS[*m]));
        for &o in outs {
            foon.push_str(&spell(o));
        }
        foon.push_str("//\n");
    }
    let kitchen: Vec<String> = s
        .kitchen
        .iter()
        .map(|&k| match s.rich {
            true => POOL[k].1.to_string(),
            false => format!(r#"{{"label":"o{k}","states":["s"]}}"#),
        })
        .collect();
    let kitchen = format!("[{}]", kitchen.join(",\n"));
    let utensils = "bowl\nknife\ncup\n".to_string();
    let rates = MOTIONS.iter().map(|(m, r)| format!("{m}\t{r}\n")).collect();
    let costs = MOTIONS
        .iter()
        .zip(&s.costs)
        .map(|((m, _), c)| format!("{m}\t{c}\n"))
        .collect();
    [foon, kitchen, utensils, rates, costs]
}

/// Checks one random FOON, every object as the goal. `Err` says what
/// disagrees.
fn check_small(s: &Small) -> Result<(), String> {
    let [foon, kitchen, utensils, rates, costs_text] = texts(s);
    let w = World::read(&foon, &kitchen, &utensils, &rates)?;
    let costs = oracle::read_costs(&costs_text)?;
    let mut e = Engine::read(&foon, &kitchen, &utensils, &rates);
    e.set_costs(&costs_text);
    let best = w.brute_force(&costs);
    let levels = w.explore().object_level;
    let ctx = |g: usize, what: &str| format!("goal {}: {what}", w.foon.objects[g].describe());
    if e.objects().len() != w.foon.objects.len() {
        return Err(format!(
            "{} objects, the oracle reads {}",
            e.objects().len(),
            w.foon.objects.len()
        ));
    }
    for g in 0..w.foon.objects.len() {
        let goal = e
            .goal(&w.foon.objects[g].to_json())
            .ok_or(ctx(g, "the engine does not have it"))?;
        // The oracle against itself: brute force, exploration and its
        // search over sets of objects agree.
        if best[g].is_some() != levels[g].is_some() {
            return Err(ctx(g, "oracle: brute force and exploration disagree"));
        }
        if e.level(goal) != levels[g] {
            return Err(ctx(
                g,
                &format!(
                    "reachability level {:?}, the oracle's {:?}",
                    e.level(goal),
                    levels[g]
                ),
            ));
        }
        let Some(b) = best[g] else {
            // Every algorithm answers through the same check; two suffice.
            for alg in ["ids", "optimal"] {
                judge_cannot_make(&w, &e.retrieve(goal, alg, false), g, &ctx(g, alg))?;
            }
            continue;
        };
        if Some(b.shallowest) != levels[g] {
            return Err(ctx(g, "oracle: least depth and exploration disagree"));
        }
        let plan = |c: &dyn Fn(usize) -> f64| w.cheapest_plan(g, c, usize::MAX).unwrap();
        if plan(&|_| 1.0).0 != b.fewest as f64
            || !same_probability((-plan(&|u| -w.rate(u).ln()).0).exp(), b.likeliest)
            || plan(&|u| oracle::unit_cost(&w, &costs, u)).0 != b.cheapest
        {
            return Err(ctx(g, "oracle: its search and brute force disagree"));
        }

        for alg in [
            "ids",
            "gbfs-success",
            "gbfs-inputs",
            "optimal",
            "max-success",
            "min-cost",
        ] {
            let what = ctx(g, alg);
            let Answer::Tree(t) = e.retrieve(goal, alg, false) else {
                return Err(format!(
                    "{what}: cannot be made, but {} units do it",
                    b.fewest
                ));
            };
            let units = judged(&w, &t, g, &what)?;
            let (n, prob, cost) = (units.len(), w.probability(&units), w.cost(&costs, &units));
            let depth = w.depth(&units, g).unwrap();
            if n < b.fewest || prob > b.likeliest * (1.0 + 1e-9) || cost < b.cheapest {
                return Err(format!(
                    "{what}: beats brute force ({n} units, {prob}, cost {cost})"
                ));
            }
            let fail = |why: String| Err(format!("{what}: {why}; brute force: {b:?}\n{}", t.text));
            // `optimal`'s tie-break towards the more reliable tree is not
            // asserted here: it weighs rates in steps of about 0.7 %, so
            // trees whose probabilities are that close may come out either
            // way (docs/decisions.md; the settled ties below).
            match alg {
                "ids" if t.depth != Some(b.shallowest) || depth != b.shallowest => {
                    return fail(format!("depth {:?}, the tree's {depth}", t.depth));
                }
                "optimal" if n != b.fewest || t.cost != Some(b.fewest as f64) => {
                    return fail(format!("{n} units, cost {:?}", t.cost));
                }
                "max-success"
                    if !same_probability(prob, b.likeliest)
                        || !t.cost.is_some_and(|c| (c + b.likeliest.ln()).abs() <= 1e-9) =>
                {
                    return fail(format!("probability {prob}, cost {:?}", t.cost));
                }
                "min-cost" if cost != b.cheapest || t.cost != Some(b.cheapest) => {
                    return fail(format!("cost {cost}, reported {:?}", t.cost));
                }
                _ => {}
            }
        }
        // The strict search, the fallback when backtracking runs out of
        // budget, still finds a tree of least depth.
        let what = ctx(g, "strict");
        let t = e.strict(goal, b.shallowest).ok_or(format!(
            "{what}: no tree at the least depth {}",
            b.shallowest
        ))?;
        let units = judged(&w, &t, g, &what)?;
        if t.depth != Some(b.shallowest) || w.depth(&units, g) != Some(b.shallowest) {
            return Err(format!(
                "{what}: depth {:?}, least {}",
                t.depth, b.shallowest
            ));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn exact_searches_and_ids_depth_match_brute_force(s in plain()) {
        if let Err(e) = check_small(&s) {
            let [foon, kitchen, ..] = texts(&s);
            prop_assert!(false, "{}\n--- FOON:\n{}--- kitchen: {}", e, foon, kitchen);
        }
    }

    /// The same on FOONs with utensils, bare tools and spellings.
    #[test]
    fn the_same_with_utensils_tools_and_spellings(s in rich()) {
        if let Err(e) = check_small(&s) {
            let [foon, kitchen, ..] = texts(&s);
            prop_assert!(false, "{}\n--- FOON:\n{}--- kitchen: {}", e, foon, kitchen);
        }
    }
}

/// The random FOONs do exercise the rules: sampled deterministically, many
/// have a unit the utensil rule relieves on the way to a goal, a bare
/// output, a self-requiring unit, a goal that needs three units or more, and
/// a goal that cannot be made.
#[test]
fn the_random_foons_exercise_the_rules() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let (plain, rich) = (plain(), rich());
    let mut seen = [0usize; 5];
    for i in 0..1000 {
        let s = match i % 2 {
            0 => plain.new_tree(&mut runner).unwrap().current(),
            _ => rich.new_tree(&mut runner).unwrap().current(),
        };
        let [foon, kitchen, utensils, rates, _] = texts(&s);
        let w = World::read(&foon, &kitchen, &utensils, &rates).unwrap();
        let x = w.explore();
        let best = w.brute_force(&HashMap::new());
        let units = 0..w.foon.units.len();
        let relieved = units.clone().any(|u| {
            x.unit_level[u].is_some()
                && w.required[u].len() < w.foon.units[u].inputs.len()
                && w.made[u]
                    .iter()
                    .any(|&o| best[o].is_some_and(|b| b.fewest > 0))
        });
        let bare = units
            .clone()
            .any(|u| w.made[u].len() < w.foon.units[u].outputs.len());
        let selfish = units
            .clone()
            .any(|u| w.made[u].iter().any(|o| w.required[u].contains(o)));
        let deep = best.iter().any(|b| b.is_some_and(|b| b.fewest >= 3));
        let unmade = best.iter().any(Option::is_none);
        for (k, hit) in [relieved, bare, selfish, deep, unmade]
            .into_iter()
            .enumerate()
        {
            seen[k] += hit as usize;
        }
    }
    let [relieved, bare, selfish, deep, unmade] = seen;
    // Observed: [42, 213, 659, 19, 971].
    assert!(
        relieved >= 20 && bare >= 100 && selfish >= 300 && deep >= 8 && unmade >= 500,
        "{seen:?}"
    );
}

// ====================================================================
// The oracle, checked by hand
// ====================================================================

fn world(foon: &str, kitchen: &str, utensils: &str) -> World {
    World::read(foon, kitchen, utensils, "chop\t0.5\nmix\t0.8\n").unwrap()
}

fn obj(w: &World, json: &str) -> usize {
    one_object(w, json).unwrap()
}

#[test]
fn oracle_reads_identity_dedupe_and_both_dialects() {
    let plain = "# c\n//\nO\tOnion \nS\twhole\nS\tFresh\nO\tknife\nM\tChop\t0:05\t0:08\n\
                 O\tonion\nS\tchopped\nS\tin\t[bowl]\nO\tknife\n//\n\
                 O\tonion\nS\tfresh\nS\twhole\nO\tknife\nO\tknife\nM\tchop\n\
                 O\tonion\nS\tin\t[plate]\nS\tin\t[bowl]\nS\tchopped\nO\tKnife\t1\n//\n\
                 O\tbowl\nS\tcontains\t{b, a}\nS\tcontains\t{c}\nM\tmix\nO\tx\nS\tcontains\t{}\n";
    let f = oracle::Foon::read(plain).unwrap();
    assert_eq!(
        (f.units_read, f.units.len()),
        (3, 2),
        "the second unit repeats the first"
    );
    let names: Vec<String> = f.objects.iter().map(Object::describe).collect();
    assert_eq!(
        names,
        [
            "onion (fresh, whole)",
            "knife",
            "onion (chopped; in [bowl])",
            "bowl (contains {a, b, c})",
            "x",
        ]
    );
    assert_eq!(f.units[0].motion, "chop");
    let ided = "# Source:\thttp://x\r\n//\r\nO278\tonion\t1\r\nS41\twhole\r\nS2\tfresh\r\nO3\tknife\t0\r\n\
                M54\tchop\tAssumed\r\nO278\tonion\t0\r\nS7\tchopped\r\nS0\tin\t[bowl]\r\nO3\tknife\t0\r\n//\r\n";
    let g = oracle::Foon::read(ided).unwrap();
    assert_eq!(g.objects, f.objects[..3]);
    assert_eq!(
        (g.units[0].inputs.clone(), g.units[0].outputs.clone()),
        (vec![0, 1], vec![2, 1])
    );
    assert!(oracle::Foon::read("O\ta\nM\tm\nO\tb\nS\tx\nS\ty\t{a}\n").is_ok());
    assert!(oracle::Foon::read("O\ta\nM\tm\nS\tx\n").is_err());
    assert!(oracle::Foon::read("S\tx\n").is_err());
    assert!(oracle::Foon::read("O\ta\nO\tb\n//\n").is_err());
}

#[test]
fn oracle_applies_the_utensil_rule_only_where_it_says() {
    let unit = |utensil: &str, x: &str| {
        format!(
            "//\nO\t{utensil}\nS\tcontains\t{{{x}}}\nO\tonion\nS\tin\t[{utensil}]\nM\tmix\nO\tsalad\nS\tmixed\n//\n"
        )
    };
    let kitchen = r#"[{"label":"onion","container":"bowl"},{"label":"onion","container":"plate"}]"#;
    let salad = r#"{"label":"salad","states":["mixed"]}"#;
    // bowl contains {onion} next to onion in [bowl]: only the onion.
    let w = world(&unit("bowl", "onion"), kitchen, "bowl\n");
    let s = obj(&w, salad);
    assert_eq!(
        w.required[0],
        [obj(&w, r#"{"label":"onion","container":"bowl"}"#)]
    );
    assert!(w.executable(&[0], s));
    // Not a utensil, two ingredients, or another ingredient: both needed.
    for (foon, utensils) in [
        (unit("plate", "onion"), "bowl\n"),
        (unit("bowl", "onion, salt"), "bowl\n"),
        (unit("bowl", "salt"), "bowl\n"),
        (unit("bowl", "onion"), "plate\n"),
    ] {
        let w = world(&foon, kitchen, utensils);
        assert_eq!(w.required[0].len(), 2, "{foon}");
        assert!(!w.executable(&[0], obj(&w, salad)), "{foon}");
        assert_eq!(w.brute_force(&HashMap::new())[obj(&w, salad)], None);
    }
}

#[test]
fn oracle_never_makes_a_bare_output() {
    // `take` lists a bare knife as an output: a tool handed back, not made.
    let foon = "//\nO\tdrawer\nS\topen\nM\ttake\nO\tknife\nO\tdrawer\nS\topen\n//\n\
                O\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\nO\tknife\n//\n";
    let kitchen = r#"[{"label":"drawer","states":["open"]},{"label":"onion","states":["whole"]}]"#;
    let w = world(foon, kitchen, "knife\n");
    let (knife, chopped) = (
        obj(&w, r#"{"label":"knife"}"#),
        obj(&w, r#"{"label":"onion","states":["chopped"]}"#),
    );
    assert_eq!(
        w.made[0],
        [obj(&w, r#"{"label":"drawer","states":["open"]}"#)]
    );
    assert!(w.candidates(knife).is_empty());
    assert!(!w.executable(&[0, 1], chopped));
    assert!(!w.executable(&[0], knife));
    let best = w.brute_force(&HashMap::new());
    assert_eq!((best[knife], best[chopped]), (None, None));
    assert_eq!(w.explore().object_level[chopped], None);
    // With a knife in the kitchen, one unit does it.
    let kitchen = r#"[{"label":"knife"},{"label":"onion","states":["whole"]}]"#;
    let w = world(foon, kitchen, "knife\n");
    let best = w.brute_force(&HashMap::new())[chopped].unwrap();
    assert_eq!((best.fewest, best.shallowest, best.likeliest), (1, 1, 0.5));
}

#[test]
fn oracle_finds_no_tree_through_a_cycle() {
    // p makes q, q makes p: from an empty kitchen neither; with p, q at depth 1.
    let foon = "//\nO\tp\nS\ts\nM\tchop\nO\tq\nS\ts\n//\nO\tq\nS\ts\nM\tmix\nO\tp\nS\ts\n//\n\
                O\tq\nS\ts\nM\tchop\nO\tr\nS\ts\n//\n";
    let (p, q, r) = (
        r#"{"label":"p","states":["s"]}"#,
        r#"{"label":"q","states":["s"]}"#,
        r#"{"label":"r","states":["s"]}"#,
    );
    let w = world(foon, "[]", "");
    assert!(w.brute_force(&HashMap::new()).iter().all(Option::is_none));
    assert!(!w.executable(&[0, 1, 2], obj(&w, r)));
    assert_eq!(w.cheapest_plan(obj(&w, r), |_| 1.0, 1000), None);
    let w = world(foon, &format!("[{p}]"), "");
    let levels = w.explore().object_level;
    assert_eq!(
        [levels[obj(&w, p)], levels[obj(&w, q)], levels[obj(&w, r)]],
        [Some(0), Some(1), Some(2)]
    );
    let best = w.brute_force(&HashMap::new());
    assert_eq!(best[obj(&w, r)].unwrap().fewest, 2);
    assert_eq!(
        best[obj(&w, p)].unwrap().fewest,
        0,
        "in the kitchen: the empty tree"
    );
    assert!(w.executable(&[], obj(&w, p)));
    assert!(!w.executable(&[], obj(&w, q)));
    assert!(
        w.executable(&[0, 1], obj(&w, q)),
        "a unit that makes a kitchen object is harmless"
    );
    assert_eq!(w.cheapest_plan(obj(&w, r), |_| 1.0, 1000), Some((2.0, 2)));
}

#[test]
fn oracle_runs_a_self_requiring_unit_only_after_another_makes_its_input() {
    // `blend` needs the mixed bowl it makes (FOON.txt's unit 332 is such).
    let foon = "//\nO\tbowl\nS\tcontains\t{a, b}\nS\tin\t[mixer]\nO\tb\nM\tchop\n\
                O\tbowl\nS\tcontains\t{a, b}\nS\tin\t[mixer]\nO\tcream\nS\twhipped\n//\n\
                O\ta\nO\tb\nM\tmix\nO\tbowl\nS\tcontains\t{a, b}\nS\tin\t[mixer]\n//\n";
    let cream = r#"{"label":"cream","states":["whipped"]}"#;
    let w = world(foon, "[]", "");
    assert!(w.required[0].contains(&w.made[0][0]), "self-requiring");
    assert!(!w.executable(&[0], obj(&w, cream)));
    assert_eq!(w.brute_force(&HashMap::new())[obj(&w, cream)], None);
    let w = world(foon, r#"[{"label":"a"},{"label":"b"}]"#, "");
    assert!(!w.executable(&[0], obj(&w, cream)));
    assert!(w.executable(&[0, 1], obj(&w, cream)));
    let best = w.brute_force(&HashMap::new())[obj(&w, cream)].unwrap();
    assert_eq!((best.fewest, best.shallowest), (2, 2));
    assert!((best.likeliest - 0.4).abs() < 1e-12);
}

#[test]
fn oracle_reads_the_other_inputs() {
    let objects = oracle::read_objects(
        r#"[{"label":"Bowl ","states":null,"ingredients":["b","A"],"container":null},{"label":"x","container":"Cup"}]"#,
    )
    .unwrap();
    assert_eq!(objects[0].describe(), "bowl (contains {a, b})");
    assert_eq!(objects[1].describe(), "x (in [cup])");
    assert_eq!(
        oracle::read_objects(&format!("[{}]", objects[0].to_json())).unwrap()[0],
        objects[0]
    );
    let rates = oracle::read_rates("# rates\nchop\t0.10\r\n\nTurn On\t1\n").unwrap();
    assert_eq!((rates["chop"], rates["turn on"]), (0.1, 1.0));
    assert_eq!(
        oracle::read_utensils("Bowl\n\n# no\ncup \n"),
        HashSet::from(["bowl".into(), "cup".into()])
    );
    let w = World::read(
        "//\nO\ta\nM\tfly\nO\tb\nS\ts\n//\n",
        r#"[{"label":"a"}]"#,
        "",
        "",
    )
    .unwrap();
    assert_eq!(w.rate(0), oracle::UNKNOWN_RATE);
    assert_eq!(
        oracle::unit_cost(&w, &HashMap::new(), 0),
        oracle::UNLISTED_COST
    );
}

// ====================================================================
// Ties the oracle found (once ignored as disagreements, now settled)
// ====================================================================

/// docs/decisions.md: "`optimal` breaks ties between trees of equal size
/// towards the more reliable one". With its unit cost a float weight
/// (1 + 1e-7 · (−ln rate) / 30) and sums compared within 1e-9, the engine
/// lost tie-breaks between probabilities less than 1.35× apart; the unit
/// cost is now a whole number (2^32 a unit plus −ln rate in 2^12 steps),
/// compared exactly. Here `pour, heat` (0.9 × 0.3 = 0.27) and `mix, mix`
/// (0.6 × 0.6 = 0.36) both make o3 in two units; the engine returned the
/// 0.27 one. Found by the property test above (shrunk).
#[test]
fn optimal_breaks_ties_towards_the_more_reliable_tree() {
    let foon = "//\nO\to0\nS\ts\nM\theat\nO\to3\nS\ts\n//\n\
                O\to1\nS\ts\nO\to0\nS\ts\nM\tmix\nO\to3\nS\ts\n//\n\
                O\to2\nS\ts\nM\tpour\nO\to0\nS\ts\n//\n\
                O\to2\nS\ts\nM\tmix\nO\to1\nS\ts\nO\to0\nS\ts\n//\n";
    let kitchen = r#"[{"label":"o2","states":["s"]}]"#;
    let rates = "chop\t0.1\npour\t0.9\nmix\t0.6\nheat\t0.3\nrinse\t1.0\n";
    let w = World::read(foon, kitchen, "", rates).unwrap();
    let e = Engine::read(foon, kitchen, "", rates);
    let o3 = obj(&w, r#"{"label":"o3","states":["s"]}"#);
    let b = w.brute_force(&HashMap::new())[o3].unwrap();
    assert_eq!(b.fewest, 2);
    assert!(same_probability(b.likeliest_of_fewest, 0.36));
    let goal = e.goal(&w.foon.objects[o3].to_json()).unwrap();
    let Answer::Tree(t) = e.retrieve(goal, "optimal", false) else {
        panic!("o3 can be made")
    };
    let units = judged(&w, &t, o3, "optimal").unwrap();
    assert_eq!(units.len(), 2);
    let p = w.probability(&units);
    assert!(
        same_probability(p, 0.36),
        "{p}: the tie goes to the more reliable tree:\n{}",
        t.text
    );
}

/// docs/decisions.md: `max-success` has no tie-break towards fewer units
/// (probabilities are summed as −ln(rate) in floating point, where equal
/// products need not be equal sums, and a tie-break could outweigh a real
/// difference). Here `stir` (unlisted: 0.5) after `mix` (0.6) gives
/// 0.5 × 0.6 = 0.3, the same f64 as `heat` (0.3) alone: either tree is a
/// likeliest one, and the engine may return either. (This test was ignored
/// as a disagreement with a wording that promised fewer units.)
#[test]
fn max_success_on_an_exact_tie_returns_a_likeliest_tree_of_either_size() {
    let foon = "//\nO\tsalt\nS\tin\t[bowl]\nM\tstir\nO\tonion\nS\tchopped\n//\n\
                O\tplate\nS\tcontains\t{onion}\nM\tmix\nO\tsalt\nS\tin\t[bowl]\n//\n\
                O\tplate\nS\tcontains\t{onion}\nM\theat\nO\tonion\nS\tchopped\n//\n";
    let kitchen = r#"[{"label":"plate","ingredients":["onion"]}]"#;
    let rates = "chop\t0.1\npour\t0.9\nmix\t0.6\nheat\t0.3\nrinse\t1.0\n";
    let w = World::read(foon, kitchen, "bowl\n", rates).unwrap();
    let e = Engine::read(foon, kitchen, "bowl\n", rates);
    let chopped = obj(&w, r#"{"label":"onion","states":["chopped"]}"#);
    let b = w.brute_force(&HashMap::new())[chopped].unwrap();
    assert_eq!((b.likeliest, b.fewest_of_likeliest), (0.3, 1));
    assert_eq!(0.5 * 0.6, 0.3, "an exact tie");
    let goal = e.goal(&w.foon.objects[chopped].to_json()).unwrap();
    let Answer::Tree(t) = e.retrieve(goal, "max-success", false) else {
        panic!("onion (chopped) can be made")
    };
    let units = judged(&w, &t, chopped, "max-success").unwrap();
    assert_eq!(w.probability(&units), 0.3);
    assert!(matches!(units.len(), 1 | 2), "{}", t.text);
}

// ====================================================================
// The shared data
// ====================================================================

fn shared() -> (std::path::PathBuf, World, Engine) {
    let dir = common::shared_data();
    let w = World::load(&dir);
    let e = Engine::load(&dir);
    (dir, w, e)
}

/// The goals of a goal file, each as the oracle's object index and the
/// engine's goal.
fn goals(dir: &Path, file: &str, w: &World, e: &Engine) -> Vec<(String, usize, engine::Goal)> {
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    oracle::read_objects(&text)
        .unwrap()
        .into_iter()
        .map(|g| {
            let o = w
                .find(&g)
                .unwrap_or_else(|| panic!("{}: not in the FOON", g.describe()));
            let eg = e
                .goal(&g.to_json())
                .unwrap_or_else(|| panic!("{}: the engine lacks it", g.label));
            (g.label, o, eg)
        })
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_readers_agree_on_the_shared_files() {
    let (dir, w, e) = shared();
    // 2,377 `//` lines, the first before any unit, and no duplicates
    // (docs/decisions.md, "Unit count").
    assert_eq!((w.foon.units_read, w.foon.units.len()), (2376, 2376));
    assert_eq!(e.units_read(), w.foon.units_read);
    let same = |w: &World, e: &Engine, name: &str| {
        let objects = e.objects();
        assert_eq!(objects.len(), w.foon.objects.len(), "{name}");
        for (i, json) in objects.iter().enumerate() {
            assert_eq!(one_object(w, json), Ok(i), "{name}: object {i} {json}");
        }
        let units = e.units();
        assert_eq!(units.len(), w.foon.units.len(), "{name}");
        for (i, text) in units.iter().enumerate() {
            assert_eq!(w.tree(text), Ok(vec![i]), "{name}: unit {i}\n{text}");
        }
    };
    same(&w, &e, "FOON.txt");
    // The ID'd dialect, CRLF line ends.
    let sub = dir.join("subgraphs/FOON-111");
    let mut files: Vec<_> = std::fs::read_dir(&sub)
        .unwrap()
        .map(|f| f.unwrap().path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 111);
    let mut refused = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        // Some subgraphs have a malformed unit (`foon merge --skip-bad-units`
        // is for them): both readers must refuse those.
        match (World::read(&text, "[]", "", ""), Engine::try_read(&text)) {
            (Ok(w), Ok(e)) => same(&w, &e, &name),
            (Err(o), Err(_)) => refused.push(format!("{name}: {o}")),
            (o, e) => panic!(
                "{name}: the oracle says {:?}, the engine {:?}",
                o.err(),
                e.err()
            ),
        }
    }
    eprintln!("refused by both readers: {refused:?}");
    assert!(refused.len() < 10, "{refused:?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_optimum_on_the_shared_data_matches_an_independent_search() {
    let (dir, w, e) = shared();
    let levels = w.explore().object_level;
    let (mut fewest, mut likeliest) = (Vec::new(), Vec::new());
    for (label, g, goal) in goals(&dir, "goal_nodes.json", &w, &e) {
        assert_eq!(e.level(goal), levels[g], "{label}: reachability level");
        let (Answer::Tree(opt), Answer::Tree(max), Answer::Tree(ids)) = (
            e.retrieve(goal, "optimal", false),
            e.retrieve(goal, "max-success", false),
            e.retrieve(goal, "ids", false),
        ) else {
            assert_eq!(levels[g], None, "{label}");
            continue;
        };
        assert_eq!(
            ids.depth, levels[g],
            "{label}: the sound IDS depth is the least"
        );
        let opt = judged(&w, &opt, g, &label).unwrap();
        let max = judged(&w, &max, g, &label).unwrap();
        if let Some((n, _)) = w.cheapest_plan(g, |_| 1.0, 20_000) {
            assert_eq!(opt.len() as f64, n, "{label}: fewest units");
            fewest.push(label.clone());
        }
        if let Some((c, _)) = w.cheapest_plan(g, |u| -w.rate(u).ln(), 20_000) {
            assert!(
                same_probability(w.probability(&max), (-c).exp()),
                "{label}: likeliest"
            );
            likeliest.push(label.clone());
        }
    }
    eprintln!(
        "fewest units confirmed by the oracle's search for: {}",
        fewest.join(", ")
    );
    eprintln!("best probability confirmed for: {}", likeliest.join(", "));
    assert!(
        fewest.len() >= 8,
        "only {} goals checked: {fewest:?}",
        fewest.len()
    );
    assert!(
        likeliest.len() >= 8,
        "only {} goals checked: {likeliest:?}",
        likeliest.len()
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn in_sound_mode_every_tree_runs_and_the_optimum_is_never_beaten() {
    let (dir, w, e) = shared();
    let levels = w.explore().object_level;
    let mut cannot = Vec::new();
    for (label, g, goal) in goals(&dir, "goal_nodes.json", &w, &e) {
        let answers: Vec<(&str, Answer)> = [
            "ids",
            "gbfs-success",
            "gbfs-inputs",
            "optimal",
            "max-success",
        ]
        .into_iter()
        .map(|a| (a, e.retrieve(goal, a, false)))
        .collect();
        if levels[g].is_none() {
            for (alg, a) in &answers {
                judge_cannot_make(&w, a, g, &format!("{label} / {alg}")).unwrap();
            }
            cannot.push(label);
            continue;
        }
        let mut trees = HashMap::new();
        for (alg, a) in &answers {
            let Answer::Tree(t) = a else {
                panic!("{label} / {alg}: cannot be made, the oracle can make it");
            };
            let units = judged(&w, t, g, &format!("{label} / {alg}")).unwrap();
            trees.insert(*alg, (units.len(), w.probability(&units)));
        }
        let (fewest, likeliest) = (trees["optimal"].0, trees["max-success"].1);
        for (alg, (n, p)) in &trees {
            assert!(*n >= fewest, "{label} / {alg}: {n} units, optimum {fewest}");
            assert!(
                *p <= likeliest * (1.0 + 1e-9),
                "{label} / {alg}: {p} > {likeliest}"
            );
        }
    }
    assert_eq!(cannot, ["whipped cream", "fried rice"]);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_papers_trees_are_executable_where_the_readme_says() {
    let (dir, w, e) = shared();
    // docs/paper.md, "Not executable, and why": whipped cream and fried rice (all
    // three), macaroni (heuristic 1); every other tree of the paper's goals
    // runs.
    let not = [
        ("whipped cream", "ids"),
        ("whipped cream", "gbfs-success"),
        ("whipped cream", "gbfs-inputs"),
        ("fried rice", "ids"),
        ("fried rice", "gbfs-success"),
        ("fried rice", "gbfs-inputs"),
        ("macaroni", "gbfs-success"),
    ];
    let mut blocked = Vec::new();
    for (label, g, goal) in goals(&dir, "paper_goals.json", &w, &e) {
        for alg in ["ids", "gbfs-success", "gbfs-inputs"] {
            let Answer::Tree(t) = e.retrieve(goal, alg, true) else {
                panic!("{label} / {alg}: the paper's algorithms always give a tree")
            };
            let units = w.tree(&t.text).unwrap();
            let runs = w.executable(&units, g);
            assert_eq!(
                runs, t.executable,
                "{label} / {alg}: the engine's check disagrees"
            );
            if !runs {
                blocked.push((label.clone(), alg));
            }
        }
    }
    let mut blocked: Vec<(&str, &str)> = blocked.iter().map(|(l, a)| (l.as_str(), *a)).collect();
    blocked.sort();
    let mut not = not.to_vec();
    not.sort();
    assert_eq!(blocked, not);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn sound_greedy_keeps_the_papers_tree_where_that_tree_runs() {
    let (dir, w, e) = shared();
    let mut kept = 0;
    for (label, g, goal) in goals(&dir, "goal_nodes.json", &w, &e) {
        for alg in ["gbfs-success", "gbfs-inputs"] {
            let Answer::Tree(paper) = e.retrieve(goal, alg, true) else {
                panic!()
            };
            if !w.executable(&w.tree(&paper.text).unwrap(), g) {
                continue;
            }
            let Answer::Tree(sound) = e.retrieve(goal, alg, false) else {
                panic!("{label} / {alg}: the paper's tree runs")
            };
            assert_eq!(sound.text, paper.text, "{label} / {alg}");
            kept += 1;
        }
    }
    assert!(kept > 20);
}
