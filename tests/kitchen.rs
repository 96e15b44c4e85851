//! The kitchen's questions, judged by the oracle that shares no code with
//! the engine (`tests/oracle/`) and by brute force written here:
//!
//! * meals: on random small FOONs, every pair and a triple of objects as a
//!   meal; the exact searches' meal trees have the fewest units, the highest
//!   probability and the least cost of any set of units that makes every
//!   goal, and are at most the sum of the goals' own optima; every
//!   algorithm's meal tree runs (the oracle's simulation) and makes every
//!   goal; a meal that cannot be made names exactly the goals that cannot
//!   be made, and its additions make them possible;
//! * the shopping list: the fewest (and, with prices, the cheapest) objects
//!   a kitchen could stock that make every goal possible, by brute force
//!   over every set of them, and the tree's size is the least for that list;
//! * human steps: for budgets 0 to 3, the probability is the best over
//!   every executable set of units and every assignment of at most M of
//!   them to a person, with robot and human rates from a motion list and
//!   from FOON_API's pairs on the motion lines;
//! * on the shared data (`FOON_DATA`): the menu, a meal of macaroni and
//!   cheese with macaroni, the JSON of a meal, and FOON_API's forms.

mod common;
mod oracle;

use foon::HumanOutcome;
use foon::MealOutcome;
use foon::Shopping;
use foon::{Algorithm, Dataset, Goal, Input, Inputs, Mode, ObjectSpec, UnitId};
use foon::{Dish, Dishes};
use oracle::{Object, World, same_probability};
use proptest::prelude::*;
use std::collections::{HashMap, HashSet};

// ================================================================ inputs

const MOTIONS: [(&str, f64); 4] = [("chop", 0.1), ("pour", 0.9), ("mix", 0.6), ("heat", 0.3)];
const OBJECTS: usize = 7;

/// A random small FOON: units as (motion, inputs, outputs, note), the
/// kitchen, a user's cost per motion, a person's rate per motion and a
/// price per object label. A note is FOON_API's pair on the motion line:
/// (robot?, rate index).
#[derive(Clone, Debug)]
struct Small {
    units: Vec<SmallUnit>,
    kitchen: Vec<usize>,
    costs: Vec<u8>,
    human: Vec<usize>,
    prices: Vec<u8>,
}

/// (motion, inputs, outputs, FOON_API's pair on the motion line).
type SmallUnit = (usize, Vec<usize>, Vec<usize>, Option<(bool, usize)>);

const RATES: [f64; 5] = [0.05, 0.2, 0.5, 0.8, 1.0];

fn small(notes: bool) -> impl Strategy<Value = Small> {
    let note = if notes {
        proptest::option::of((any::<bool>(), 0..RATES.len())).boxed()
    } else {
        Just(None).boxed()
    };
    let unit = (
        0..MOTIONS.len(),
        proptest::collection::vec(0..OBJECTS, 1..=3),
        proptest::collection::vec(0..OBJECTS, 1..=2),
        note,
    );
    (
        proptest::collection::vec(unit, 1..=8),
        proptest::collection::vec(0..OBJECTS, 0..=3),
        proptest::collection::vec(0u8..4, MOTIONS.len()),
        proptest::collection::vec(0..RATES.len(), MOTIONS.len()),
        proptest::collection::vec(0u8..4, OBJECTS),
    )
        .prop_map(|(units, kitchen, costs, human, prices)| Small {
            units,
            kitchen,
            costs,
            human,
            prices,
        })
}

/// `[foon, kitchen, utensils, rates, costs, human rates, prices]` as text.
fn texts(s: &Small) -> [String; 7] {
    let mut foon = String::from("//\n");
    for (m, ins, outs, note) in &s.units {
        for &i in ins {
            foon.push_str(&format!("O\to{i}\nS\ts\n"));
        }
        foon.push_str(&format!("M\t{}", MOTIONS[*m].0));
        if let Some((robot, r)) = note {
            let who = if *robot { "Robot" } else { "Human" };
            foon.push_str(&format!("\t<Assumed>\t{who}\t{}", RATES[*r]));
        }
        foon.push('\n');
        for &o in outs {
            foon.push_str(&format!("O\to{o}\nS\ts\n"));
        }
        foon.push_str("//\n");
    }
    let kitchen: Vec<String> = s
        .kitchen
        .iter()
        .map(|k| format!(r#"{{"label":"o{k}","states":["s"]}}"#))
        .collect();
    let rates = MOTIONS.iter().map(|(m, r)| format!("{m}\t{r}\n")).collect();
    let costs = MOTIONS
        .iter()
        .zip(&s.costs)
        .map(|((m, _), c)| format!("{m}\t{c}\n"))
        .collect();
    let human = MOTIONS
        .iter()
        .zip(&s.human)
        .map(|((m, _), &r)| format!("{m}\t{}\n", RATES[r]))
        .collect();
    // Prices by label, in halves; `*` for the rest.
    let prices = (0..OBJECTS)
        .map(|o| format!("o{o}\t{}\n", 0.5 * (1 + s.prices[o]) as f64))
        .collect::<String>();
    [
        foon,
        format!("[{}]", kitchen.join(",")),
        String::new(),
        rates,
        costs,
        human,
        prices,
    ]
}

/// The engine's dataset of the texts.
fn dataset(t: &[String; 7]) -> Dataset {
    Dataset::load(&Inputs {
        foon: vec![Input::text("random.txt", t[0].clone())],
        kitchen: Some(Input::text("kitchen.json", t[1].clone())),
        goals: Some(Input::text("goals.json", "[]")),
        motions: Some(Input::text("motion.txt", t[3].clone())),
        utensils: Some(Input::text("utensils.txt", t[2].clone())),
        costs: Some(Input::text("costs.txt", t[4].clone())),
        ..Inputs::default()
    })
    .expect("the random FOON loads")
}

/// One random FOON's files, read by the oracle and loaded by the engine.
fn both_sides(s: &Small) -> Result<([String; 7], World, Dataset), String> {
    let t = texts(s);
    let w = World::read(&t[0], &t[1], &t[2], &t[3])?;
    let d = dataset(&t);
    Ok((t, w, d))
}

fn goal_of(o: &Object) -> Goal {
    Goal::Object(serde_json::from_str::<ObjectSpec>(&o.to_json()).unwrap())
}

/// An object of the engine's as the oracle reads it: through its JSON
/// form, the shape of `kitchen.json`.
fn oracle_object(d: &Dataset, o: foon::ObjId) -> Result<Object, String> {
    let spec = d.problem.foon.object(o).to_spec(&d.problem.foon.names);
    let mut read = oracle::read_objects(&format!("[{}]", serde_json::to_string(&spec).unwrap()))?;
    Ok(read.remove(0))
}

/// Its index among the oracle's objects.
fn oracle_index(w: &World, d: &Dataset, o: foon::ObjId) -> usize {
    w.find(&oracle_object(d, o).unwrap())
        .expect("the oracle has every object of the engine")
}

/// The oracle's world with the kitchen's objects and `more` (indices of
/// the oracle's objects), and `extra` objects besides.
fn with_kitchen(w: &World, more: &[usize], extra: Vec<Object>) -> World {
    let mut kitchen: Vec<Object> = (0..w.foon.objects.len())
        .filter(|&o| w.kitchen[o] || more.contains(&o))
        .map(|o| w.foon.objects[o].clone())
        .collect();
    kitchen.extend(extra);
    World::new(
        w.foon.clone(),
        &kitchen,
        w.utensils.clone(),
        w.rates.clone(),
    )
}

/// A tree of the engine's as FOON text, read back by the oracle: unit
/// indices of the oracle's, none twice.
fn oracle_units(w: &World, d: &Dataset, units: &[UnitId]) -> Result<Vec<usize>, String> {
    let mut text = String::new();
    foon::formats::foon_text::write_units(&d.problem.foon, units, &mut text);
    let u = w.tree(&text)?;
    let distinct: HashSet<usize> = u.iter().copied().collect();
    if distinct.len() != u.len() {
        return Err(format!("a unit taken twice\n{text}"));
    }
    Ok(u)
}

fn runs_for_all(w: &World, units: &[usize], goals: &[usize]) -> bool {
    goals.iter().all(|&g| w.executable(units, g))
}

/// Every set of the oracle's units (at most 8) that runs and makes every
/// goal.
fn executable_sets(w: &World, goals: &[usize]) -> Vec<Vec<usize>> {
    let n = w.foon.units.len();
    assert!(n <= 10);
    (0u32..1 << n)
        .map(|m| (0..n).filter(|&u| m & (1 << u) != 0).collect::<Vec<_>>())
        .filter(|units| runs_for_all(w, units, goals))
        .collect()
}

// ================================================================= meals

fn check_meals(s: &Small) -> Result<(), String> {
    let (t, w, d) = both_sides(s)?;
    let costs = oracle::read_costs(&t[4])?;
    let n = w.foon.objects.len();
    let mut meals: Vec<Vec<usize>> = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            meals.push(vec![a, b]);
        }
    }
    if n >= 3 {
        meals.push(vec![0, n / 2, n - 1]);
    }
    let levels = w.explore().object_level;
    for goals in meals {
        let what = |alg: &str| {
            let g: Vec<String> = goals
                .iter()
                .map(|&g| w.foon.objects[g].describe())
                .collect();
            format!("meal {} / {alg}", g.join(" + "))
        };
        let asked: Vec<Goal> = goals.iter().map(|&g| goal_of(&w.foon.objects[g])).collect();
        let sets = executable_sets(&w, &goals);
        for alg in Algorithm::all() {
            let row = d
                .meal(&asked, *alg, Mode::Sound)
                .map_err(|e| format!("{}: {e}", what(alg.name())))?;
            match &row.outcome {
                MealOutcome::CannotMake(c) => {
                    if !sets.is_empty() {
                        return Err(format!(
                            "{}: cannot be made, but a tree exists",
                            what(alg.name())
                        ));
                    }
                    let failing: HashSet<usize> = c
                        .failing
                        .iter()
                        .map(|f| oracle_index(&w, &d, f.goal))
                        .collect();
                    let expected: HashSet<usize> = goals
                        .iter()
                        .copied()
                        .filter(|&g| levels[g].is_none())
                        .collect();
                    if failing != expected {
                        return Err(format!(
                            "{}: failing {failing:?}, the oracle's {expected:?}",
                            what(alg.name())
                        ));
                    }
                    if let Some(add) = &c.additions {
                        let added = add
                            .iter()
                            .map(|&a| oracle_object(&d, a))
                            .collect::<Result<_, _>>()?;
                        let more = with_kitchen(&w, &[], added);
                        let x = more.explore().object_level;
                        if goals.iter().any(|&g| x[g].is_none()) {
                            return Err(format!(
                                "{}: the additions do not make the meal possible",
                                what(alg.name())
                            ));
                        }
                    }
                }
                MealOutcome::Tree { found, verdict } => {
                    if sets.is_empty() {
                        return Err(format!(
                            "{}: a tree, but brute force finds none",
                            what(alg.name())
                        ));
                    }
                    if !verdict.is_executable() {
                        return Err(format!(
                            "{}: the engine calls its meal tree not executable",
                            what(alg.name())
                        ));
                    }
                    let units = oracle_units(&w, &d, &found.units)?;
                    if !runs_for_all(&w, &units, &goals) {
                        return Err(format!(
                            "{}: the tree does not make every goal",
                            what(alg.name())
                        ));
                    }
                    let fewest = sets.iter().map(Vec::len).min().unwrap();
                    let likeliest = sets.iter().map(|u| w.probability(u)).fold(0.0, f64::max);
                    let cheapest = sets
                        .iter()
                        .map(|u| w.cost(&costs, u))
                        .fold(f64::INFINITY, f64::min);
                    let ok = match alg {
                        Algorithm::Optimal => {
                            units.len() == fewest && found.cost == Some(fewest as f64)
                        }
                        Algorithm::MaxSuccess => same_probability(w.probability(&units), likeliest),
                        Algorithm::MinCost => {
                            w.cost(&costs, &units) == cheapest && found.cost == Some(cheapest)
                        }
                        _ => units.len() >= fewest,
                    };
                    if !ok {
                        return Err(format!(
                            "{}: {} units, probability {}, cost {}; brute force {fewest}, {likeliest}, {cheapest}",
                            what(alg.name()),
                            units.len(),
                            w.probability(&units),
                            w.cost(&costs, &units)
                        ));
                    }
                    if *alg == Algorithm::Optimal {
                        let sum = row.separate_total().ok_or("a goal without its own tree")?;
                        if units.len() > sum
                            || row.saving() != Some(sum as i64 - units.len() as i64)
                        {
                            return Err(format!(
                                "{}: {} units, separate {sum}",
                                what(alg.name()),
                                units.len()
                            ));
                        }
                    }
                }
            }
        }
    }
    Ok(())
}

// ============================================================ shopping

/// Whether object `o` lies on a cycle of objects that cannot be made,
/// among the objects relevant to `goals` (through every unit, runnable or
/// not): the objects a kitchen could stock beside those no unit makes.
fn on_dead_cycle(w: &World, goals: &[usize]) -> Vec<bool> {
    let n = w.foon.objects.len();
    let dead: Vec<bool> = w
        .explore()
        .object_level
        .iter()
        .map(Option::is_none)
        .collect();
    let mut relevant = vec![false; n];
    let mut todo: Vec<usize> = goals.iter().copied().filter(|&g| !w.kitchen[g]).collect();
    for &g in &todo {
        relevant[g] = true;
    }
    let mut units = HashSet::new();
    while let Some(o) = todo.pop() {
        for u in w.candidates(o) {
            if units.insert(u) {
                for &i in &w.required[u] {
                    if !w.kitchen[i] && !relevant[i] {
                        relevant[i] = true;
                        todo.push(i);
                    }
                }
            }
        }
    }
    // Edges f -> g: a relevant unit makes dead f and needs dead g.
    let mut edges: HashMap<usize, HashSet<usize>> = HashMap::new();
    for &u in &units {
        for &f in &w.made[u] {
            if relevant[f] && dead[f] {
                for &g in &w.required[u] {
                    if !w.kitchen[g] && dead[g] {
                        edges.entry(f).or_default().insert(g);
                    }
                }
            }
        }
    }
    // f is on a cycle when f reaches itself.
    (0..n)
        .map(|f| {
            let mut seen = HashSet::new();
            let mut stack: Vec<usize> = edges.get(&f).into_iter().flatten().copied().collect();
            while let Some(g) = stack.pop() {
                if g == f {
                    return true;
                }
                if seen.insert(g) {
                    stack.extend(edges.get(&g).into_iter().flatten().copied());
                }
            }
            false
        })
        .collect()
}

fn check_shop(s: &Small) -> Result<(), String> {
    let (t, w, d) = both_sides(s)?;
    let prices = foon::read_prices(&Input::text("prices.txt", t[6].clone())).unwrap();
    let n = w.foon.objects.len();
    let label_price: Vec<f64> = (0..n)
        .map(|o| {
            let k: usize = w.foon.objects[o].label[1..].parse().unwrap();
            0.5 * (1 + s.prices[k]) as f64
        })
        .collect();
    let mut meals: Vec<Vec<usize>> = (0..n).map(|g| vec![g]).collect();
    if n >= 2 {
        meals.push(vec![0, n - 1]);
    }
    for goals in meals {
        let what = format!("shop {goals:?}");
        let cycle = on_dead_cycle(&w, &goals);
        let stockable: Vec<usize> = (0..n)
            .filter(|&o| !w.kitchen[o] && !goals.contains(&o))
            .filter(|&o| w.candidates(o).is_empty() || cycle[o])
            .collect();
        let asked: Vec<Goal> = goals.iter().map(|&g| goal_of(&w.foon.objects[g])).collect();
        for priced in [false, true] {
            let list = if priced {
                d.shop(&asked, &prices).unwrap()
            } else {
                d.shop(&asked, &Default::default()).unwrap()
            };
            let weight = |o: usize| if priced { label_price[o] } else { 1.0 };
            // Brute force over every set of stockable objects.
            let mut best: Option<f64> = None;
            for m in 0u32..1 << stockable.len() {
                let buy: Vec<usize> = (0..stockable.len())
                    .filter(|i| m & (1 << i) != 0)
                    .map(|i| stockable[i])
                    .collect();
                let more = with_kitchen(&w, &buy, Vec::new());
                let x = more.explore().object_level;
                if goals.iter().all(|&g| x[g].is_some()) {
                    let c: f64 = buy.iter().map(|&o| weight(o)).sum();
                    best = Some(best.map_or(c, |b: f64| b.min(c)));
                }
            }
            match (&list.shopping, best) {
                (Shopping::Impossible, None) => {}
                (Shopping::Buy(b), Some(c)) => {
                    let bought: Vec<usize> =
                        b.buy.iter().map(|&o| oracle_index(&w, &d, o)).collect();
                    let total: f64 = bought.iter().map(|&o| weight(o)).sum();
                    if (total - c).abs() > 1e-9
                        || (b.price as f64 / 1000.0 - if priced { c } else { bought.len() as f64 })
                            .abs()
                            > 1e-9
                    {
                        return Err(format!(
                            "{what} priced {priced}: buys {bought:?} for {total}, brute force {c}"
                        ));
                    }
                    let more = with_kitchen(&w, &bought, Vec::new());
                    let units = oracle_units(&more, &d, &b.units)?;
                    if !runs_for_all(&more, &units, &goals) {
                        return Err(format!("{what}: the tree does not run with the list"));
                    }
                    let fewest = executable_sets(&more, &goals)
                        .iter()
                        .map(Vec::len)
                        .min()
                        .unwrap();
                    if units.len() != fewest || !list.verdict.as_ref().unwrap().is_executable() {
                        return Err(format!(
                            "{what}: {} units, the fewest with the list {fewest}",
                            units.len()
                        ));
                    }
                }
                (other, best) => {
                    return Err(format!(
                        "{what} priced {priced}: {other:?}, brute force {best:?} (stockable {stockable:?})"
                    ));
                }
            }
        }
    }
    Ok(())
}

// ========================================================== human steps

/// Per oracle unit, the robot's and a person's rate: FOON_API's pair on
/// the unit's motion line first, then the motion lists (unlisted: 0.5 for
/// the robot, 1 for a person).
fn rates_of(s: &Small, w: &World) -> Vec<(f64, f64)> {
    // The motion line of each unit as written, by the line its unit starts on.
    let mut note_at: HashMap<usize, (bool, f64)> = HashMap::new();
    let mut line = 2; // after the first `//`
    for (_, ins, outs, note) in &s.units {
        if let Some((robot, r)) = note {
            note_at.insert(line, (*robot, RATES[*r]));
        }
        line += 2 * ins.len() + 1 + 2 * outs.len() + 1;
    }
    let human: HashMap<&str, f64> = MOTIONS
        .iter()
        .zip(&s.human)
        .map(|((m, _), &r)| (*m, RATES[r]))
        .collect();
    w.foon
        .units
        .iter()
        .enumerate()
        .map(|(u, unit)| {
            let note = note_at.get(&unit.line).copied();
            let robot = match note {
                Some((true, r)) => r,
                _ => w.rate(u),
            };
            let person = match note {
                Some((false, r)) => r,
                _ => human.get(unit.motion.as_str()).copied().unwrap_or(1.0),
            };
            (robot, person)
        })
        .collect()
}

fn check_human(s: &Small) -> Result<(), String> {
    let (t, w, d) = both_sides(s)?;
    let human = foon::read_human_rates(&Input::text("human.txt", t[5].clone())).unwrap();
    let rates = d.rates(Some(&human));
    let per_unit = rates_of(s, &w);
    let n = w.foon.objects.len();
    let mut meals: Vec<Vec<usize>> = (0..n).map(|g| vec![g]).collect();
    if n >= 2 {
        meals.push(vec![0, n - 1]);
    }
    const M: usize = 3;
    for goals in meals {
        let what = format!("human steps {goals:?}");
        let asked: Vec<Goal> = goals.iter().map(|&g| goal_of(&w.foon.objects[g])).collect();
        let plan = d.human_steps(&asked, &rates, M).unwrap();
        let sets = executable_sets(&w, &goals);
        // Brute force: every executable set, every assignment of at most m.
        let best = |m: usize| -> f64 {
            let mut best = 0.0f64;
            for units in &sets {
                for h in 0u32..1 << units.len() {
                    if h.count_ones() as usize > m {
                        continue;
                    }
                    let p: f64 = units
                        .iter()
                        .enumerate()
                        .map(|(i, &u)| {
                            if h & (1 << i) != 0 {
                                per_unit[u].1
                            } else {
                                per_unit[u].0
                            }
                        })
                        .product();
                    best = best.max(p);
                }
            }
            best
        };
        match &plan.outcome {
            HumanOutcome::CannotMake(_) if sets.is_empty() => {}
            HumanOutcome::Sweep(all) if !sets.is_empty() => {
                for (m, (a, verdict)) in all.iter().enumerate() {
                    let units = oracle_units(&w, &d, &a.units)?;
                    if !runs_for_all(&w, &units, &goals) || !verdict.is_executable() {
                        return Err(format!("{what} M={m}: the tree does not run"));
                    }
                    let humans = oracle_units(&w, &d, &a.human)?;
                    if humans.len() > m || humans.iter().any(|h| !units.contains(h)) {
                        return Err(format!("{what} M={m}: {} human steps", humans.len()));
                    }
                    let p: f64 = units
                        .iter()
                        .map(|&u| {
                            if humans.contains(&u) {
                                per_unit[u].1
                            } else {
                                per_unit[u].0
                            }
                        })
                        .product();
                    let b = best(m);
                    if !same_probability(p, a.probability) || !same_probability(p, b) {
                        return Err(format!(
                            "{what} M={m}: probability {} ({p} by the oracle), brute force {b}",
                            a.probability
                        ));
                    }
                }
                // A sweep that ends early says every larger budget has its
                // last answer: the brute force must agree.
                let last = all.last().expect("budget 0 is answered").0.probability;
                for m in all.len()..=M {
                    if !same_probability(best(m), last) {
                        return Err(format!(
                            "{what} M={m}: the sweep ended at {} with {last}, brute force {}",
                            all.len() - 1,
                            best(m)
                        ));
                    }
                }
            }
            other => return Err(format!("{what}: {other:?}, {} executable sets", sets.len())),
        }
    }
    Ok(())
}

proptest! {
    // Shrinking is bounded: a failure is reported within a few minutes.
    #![proptest_config(ProptestConfig { cases: 300, max_shrink_time: 60_000, ..ProptestConfig::default() })]

    #[test]
    fn meals_match_brute_force(s in small(false)) {
        if let Err(e) = check_meals(&s) {
            prop_assert!(false, "{}\n--- FOON:\n{}--- kitchen: {}", e, texts(&s)[0], texts(&s)[1]);
        }
    }

    #[test]
    fn shopping_lists_match_brute_force(s in small(false)) {
        if let Err(e) = check_shop(&s) {
            prop_assert!(false, "{}\n--- FOON:\n{}--- kitchen: {}", e, texts(&s)[0], texts(&s)[1]);
        }
    }

    #[test]
    fn human_steps_match_brute_force_over_every_assignment(s in small(true)) {
        if let Err(e) = check_human(&s) {
            prop_assert!(false, "{}\n--- FOON:\n{}--- kitchen: {}", e, texts(&s)[0], texts(&s)[1]);
        }
    }
}

/// The random FOONs exercise what the tests are about: meals whose optimum
/// shares units, shopping lists of two objects or more, and human steps that
/// change the tree (a budget under which another tree is best).
#[test]
fn the_random_foons_exercise_sharing_lists_and_human_steps() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let (plain, notes) = (small(false), small(true));
    let (mut shared, mut long_lists, mut tree_changes) = (0, 0, 0);
    for _ in 0..300 {
        let s = plain.new_tree(&mut runner).unwrap().current();
        let t = texts(&s);
        let d = dataset(&t);
        let w = World::read(&t[0], &t[1], &t[2], &t[3]).unwrap();
        let n = w.foon.objects.len();
        let goals: Vec<Goal> = (0..n.min(2)).map(|g| goal_of(&w.foon.objects[g])).collect();
        if goals.len() == 2 {
            let row = d.meal(&goals, Algorithm::Optimal, Mode::Sound).unwrap();
            if row.saving().is_some_and(|s| s > 0) {
                shared += 1;
            }
            if let Shopping::Buy(b) = d.shop(&goals, &Default::default()).unwrap().shopping
                && b.buy.len() >= 2
            {
                long_lists += 1;
            }
        }
        let s = notes.new_tree(&mut runner).unwrap().current();
        let t = texts(&s);
        let d = dataset(&t);
        let human = foon::read_human_rates(&Input::text("h.txt", t[5].clone())).unwrap();
        let rates = d.rates(Some(&human));
        for g in 0..World::read(&t[0], &t[1], &t[2], &t[3])
            .unwrap()
            .foon
            .objects
            .len()
        {
            let w = World::read(&t[0], &t[1], &t[2], &t[3]).unwrap();
            let plan = d
                .human_steps(&[goal_of(&w.foon.objects[g])], &rates, 2)
                .unwrap();
            if let HumanOutcome::Sweep(all) = &plan.outcome {
                let mut a: Vec<UnitId> = all[0].0.units.clone();
                // The answer for 2 (the sweep may end sooner: see
                // `HumanOutcome::Sweep`).
                let mut b: Vec<UnitId> = all.last().unwrap().0.units.clone();
                a.sort();
                b.sort();
                if a != b {
                    tree_changes += 1;
                }
            }
        }
    }
    assert!(shared >= 10, "meals that share units: {shared}");
    assert!(long_lists >= 5, "lists of two or more: {long_lists}");
    assert!(
        tree_changes >= 5,
        "budgets that change the tree: {tree_changes}"
    );
}

// ========================================================= shared data

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_menu_lists_the_23_goals_that_can_be_made_with_their_optima() {
    let d = common::shared_dataset();
    let menu = d.menu(Dishes::Goals);
    assert_eq!(menu.dishes.len(), 25);
    let can: Vec<_> = menu.makeable().collect();
    assert_eq!(can.len(), 23);
    same_as_search(&d, can.iter().copied());
    let sizes: Vec<usize> = can.iter().map(|d| d.units().unwrap()).collect();
    assert!(sizes.windows(2).all(|w| w[0] <= w[1]), "sorted: {sizes:?}");
    let cannot: Vec<(String, usize)> = menu
        .not_makeable()
        .map(|d| (d.goal.label.clone(), d.additions().unwrap().len()))
        .collect();
    assert_eq!(
        cannot,
        [
            ("whipped cream".to_string(), 1),
            ("fried rice".to_string(), 2)
        ]
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_menu_of_every_finished_dish_agrees_with_search() {
    let d = common::shared_dataset();
    let menu = d.menu(Dishes::Finished);
    assert!(menu.dishes.len() > 300, "{}", menu.dishes.len());
    // Dishes only (issue 25): no label an object is in, and no utensil.
    let f = &d.problem.foon;
    let containers: std::collections::HashSet<&str> = f
        .objects()
        .iter()
        .filter_map(|o| o.container())
        .map(|c| f.names.resolve(c))
        .collect();
    for x in &menu.dishes {
        assert!(
            !containers.contains(x.goal.label.as_str()),
            "{}",
            x.goal.label
        );
        assert!(
            !d.lists.utensils.labels.contains(&x.goal.label),
            "{}",
            x.goal.label
        );
    }
    // A sample: every 25th dish, searched alone.
    same_as_search(&d, menu.dishes.iter().step_by(25));
}

/// Each dish's size on the menu is its optimal tree's, searched alone.
fn same_as_search<'a>(d: &Dataset, dishes: impl Iterator<Item = &'a Dish>) {
    for dish in dishes {
        let goal = Goal::Object(dish.goal.clone());
        let row = d.search(&goal, Algorithm::Optimal, Mode::Sound).unwrap();
        assert_eq!(dish.units(), row.units(), "{}", dish.goal.label);
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_meal_of_macaroni_and_cheese_with_macaroni_saves_units() {
    let d = common::shared_dataset();
    let goals = [Goal::from("macaroni and cheese"), Goal::from("macaroni")];
    let row = d.meal(&goals, Algorithm::Optimal, Mode::Sound).unwrap();
    assert_eq!(row.separate, [Some(19), Some(5)]);
    let units = row.units().unwrap();
    assert!(units < 24, "{units}");
    assert_eq!(row.saving(), Some(24 - units as i64));
    let meal = ["--goal", "macaroni and cheese", "--goal", "macaroni"];
    let out = on_shared_data(&[&meal[..], &["--algorithm", "optimal"]].concat());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains(&format!(
            "# units: {units} (separate trees: 19 + 5 = 24 units; the meal saves {})",
            24 - units
        )),
        "{text}"
    );
    let json = ["--algorithm", "optimal", "--format", "json"];
    let out = on_shared_data(&[&meal[..], &json].concat());
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(j["units"], units);
    assert_eq!(j["algorithm"], "optimal");
    assert_eq!(j["saving"], 24 - units as i64);
    assert_eq!(j["steps"].as_array().unwrap().len(), units);
    // A single goal's JSON has the same key.
    let out = on_shared_data(&[&["--goal", "macaroni"][..], &json].concat());
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(j["units"], 5);
}

/// `foon search --data <the shared data>` with `args`.
fn on_shared_data(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["search", "--data"])
        .arg(common::shared_data())
        .args(args)
        .output()
        .unwrap()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_meal_that_cannot_be_made_names_the_goal_that_fails() {
    let d = common::shared_dataset();
    let goals = [Goal::from("macaroni"), Goal::from("fried rice")];
    let row = d.meal(&goals, Algorithm::Optimal, Mode::Sound).unwrap();
    let MealOutcome::CannotMake(c) = &row.outcome else {
        panic!("fried rice cannot be made")
    };
    assert_eq!(c.failing.len(), 1);
    assert!(
        d.problem
            .foon
            .describe(c.failing[0].goal)
            .starts_with("fried rice")
    );
    assert_eq!(c.additions.as_ref().map(Vec::len), Some(2));
    let list = d.shop(&goals, &Default::default()).unwrap();
    let Shopping::Buy(b) = &list.shopping else {
        panic!("two objects make it possible")
    };
    assert_eq!(b.buy.len(), 2);
    assert!(list.verdict.as_ref().unwrap().is_executable());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn human_steps_on_the_shared_data_only_get_more_likely() {
    let d = common::shared_dataset();
    let rates = d.rates(None);
    let plan = d
        .human_steps(&[Goal::from("greek salad")], &rates, 4)
        .unwrap();
    let HumanOutcome::Sweep(all) = &plan.outcome else {
        panic!("greek salad can be made")
    };
    let max = d
        .search(
            &Goal::from("greek salad"),
            Algorithm::MaxSuccess,
            Mode::Sound,
        )
        .unwrap();
    assert!(same_probability(
        all[0].0.probability,
        max.probability(&d.problem).unwrap()
    ));
    for w in all.windows(2) {
        assert!(w[1].0.probability >= w[0].0.probability);
    }
    for (m, (a, v)) in all.iter().enumerate() {
        assert!(a.human.len() <= m && v.is_executable());
    }
}

// ========================================================== FOON_API

/// FOON_API's text and JSON forms of one unit, with a person's rate on the
/// motion: both read the same, and the rate is a person's.
#[test]
fn foon_api_forms_carry_the_performer_and_its_rate() {
    let text = "//\nO1\tonion\t1\nS2\twhole\nM3\tchop\t<Assumed>\tHuman\t0.7\nO1\tonion\t1\nS4\tchopped\n//\n";
    let json = r#"{
       "functional_units": [
              {
                     "input_nodes": [{"object_id": 1, "object_label": "onion", "object_states": [{"state_id": 2, "state_label": "whole"}], "ingredients": [], "object_in_motion": 1}],
                     "motion_node": {"motion_id": 3, "motion_label": "chop", "start_time": "Assumed", "end_time": "Assumed", "robot_type": "Human", "weight_success": 0.7},
                     "output_nodes": [{"object_id": 1, "object_label": "onion", "object_states": [{"state_id": 4, "state_label": "chopped"}], "ingredients": [], "object_in_motion": 1}]
              }
       ]
}"#;
    let kitchen = r#"[{"label": "onion", "states": ["whole"]}]"#;
    for (name, foon) in [("api.txt", text), ("api.json", json)] {
        let d = Dataset::load(&Inputs {
            foon: vec![Input::text(name, foon)],
            kitchen: Some(Input::text("kitchen.json", kitchen)),
            goals: Some(Input::text("goals.json", "[]")),
            motions: Some(Input::text("motion.txt", "chop\t0.1\n")),
            utensils: Some(Input::text("utensils.txt", "")),
            ..Inputs::default()
        })
        .unwrap();
        let rates = d.rates(None);
        assert_eq!(rates.robot(UnitId(0)), 0.1, "{name}");
        assert_eq!(rates.human(UnitId(0)), 0.7, "{name}");
        let goal = Goal::Object(ObjectSpec {
            label: "onion".into(),
            states: vec!["chopped".into()],
            ..ObjectSpec::default()
        });
        let plan = d.human_steps(&[goal], &rates, 1).unwrap();
        let HumanOutcome::Sweep(all) = &plan.outcome else {
            panic!("{name}: the onion can be chopped")
        };
        assert_eq!(
            (all[0].0.probability, all[1].0.probability),
            (0.1, 0.7),
            "{name}"
        );
        assert_eq!(all[1].0.human, [UnitId(0)], "{name}");
    }
}

// ================================================================ errors

/// The kitchen's rows of docs/errors.md: each input, the exact message on
/// stderr and the exit status, through the binary, on the embedded example.
#[test]
fn kitchen_errors() {
    // (files in the directory, arguments, stderr)
    type Case<'a> = (&'a [(&'a str, &'a str)], &'a [&'a str], &'a str);
    let cases: [Case; 12] = [
        (
            &[],
            &[
                "search", "--goal", "lemonade", "--goal", "pancake", "--paper",
            ],
            "error: the paper's algorithms take one goal; a meal is searched in sound mode\n",
        ),
        (
            &[],
            &[
                "search",
                "--goal",
                "lemonade",
                "--goal",
                "pancake",
                "--substitute",
            ],
            "error: --substitute takes one goal and no --human-steps\n",
        ),
        (
            &[],
            &[
                "search",
                "--goal",
                "pancake",
                "--human-steps",
                "1",
                "--substitute",
            ],
            "error: --substitute takes one goal and no --human-steps\n",
        ),
        (
            &[],
            &[
                "search",
                "--goal",
                "lemonade",
                "--human-steps",
                "1",
                "-a",
                "ids",
            ],
            "error: --human-steps searches for the most likely tree (max-success), not ids\n",
        ),
        (
            &[],
            &[
                "search",
                "--goal",
                "lemonade",
                "--human-steps",
                "1",
                "--paper",
            ],
            "error: --human-steps is an exact search: it has no paper mode\n",
        ),
        (
            &[],
            &[
                "search",
                "--goal",
                "lemonade",
                "--human-steps",
                "1",
                "--format",
                "svg",
            ],
            "error: --human-steps prints text, foon or json\n",
        ),
        (
            &[],
            &["search", "--goal", "lemonade", "--human-sweep"],
            "error: the following required arguments were not provided:\n  --human-steps <M>\n\nUsage: foon search --human-steps <M> --goal <GOAL> --human-sweep\n\nFor more information, try '--help'.\n",
        ),
        (
            &[("p.txt", "bottle 2\n")],
            &["shop", "--goal", "lemonade", "--prices", "p.txt"],
            "error: p.txt:1: expected WHAT<TAB>price\n",
        ),
        (
            &[("p.txt", "bottle\t0.0001\n")],
            &["shop", "--goal", "lemonade", "--prices", "p.txt"],
            "error: p.txt:1: price `0.0001` is not a number from 0 to 1000000 with at most three decimals\n",
        ),
        (
            &[("h.txt", "chop 0.1\n")],
            &[
                "search",
                "--goal",
                "lemonade",
                "--human-steps",
                "1",
                "--human-rates",
                "h.txt",
            ],
            "error: h.txt:1: expected motion<TAB>success rate\n",
        ),
        (
            &[(
                "api.json",
                r#"{"functional_units": [{"input_nodes": [], "motion_node": {"motion_label": " "}, "output_nodes": []}]}"#,
            )],
            &["search", "--foon", "api.json", "--goal", "x"],
            "error: api.json:1: functional unit 1: the motion has no \"motion_label\"\n",
        ),
        (
            &[(
                "api.json",
                r#"{"functional_units": [{"input_nodes": [], "motion_node": {"motion_label": "chop", "robot_type": "Hu\tman", "weight_success": 1}, "output_nodes": []}]}"#,
            )],
            &["search", "--foon", "api.json", "--goal", "x"],
            "error: api.json:1: functional unit 1: a time, performer or rate holds a tab or line break, which a motion line cannot carry\n",
        ),
    ];
    for (files, args, stderr) in cases {
        let t = tempfile::tempdir().unwrap();
        for (name, text) in files {
            std::fs::write(t.path().join(name), text).unwrap();
        }
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
            .args(args)
            .current_dir(t.path())
            .output()
            .unwrap();
        assert_eq!(String::from_utf8_lossy(&out.stderr), stderr, "{args:?}");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
}

/// The exit policy of the new commands: a menu is an answer (0); a meal or
/// a list that cannot be had is a "no" (1).
#[test]
fn menus_meals_and_lists_follow_the_exit_policy() {
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
            .args(args)
            .output()
            .unwrap()
    };
    let menu = run(&["menu", "--format", "json"]);
    assert_eq!(menu.status.code(), Some(0));
    let lines: Vec<serde_json::Value> = String::from_utf8(menu.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    for l in &lines {
        for key in [
            "goal",
            "label",
            "makeable",
            "units",
            "probability",
            "additions",
        ] {
            assert!(l.get(key).is_some(), "{key} in {l}");
        }
    }
    let pancake = lines.iter().find(|l| l["label"] == "pancake").unwrap();
    assert_eq!(pancake["makeable"], false);
    assert!(pancake["units"].is_null());
    assert_eq!(pancake["additions"].as_array().unwrap().len(), 1);
    assert_eq!(
        run(&["search", "--goal", "lemonade", "--goal", "tomato salad"])
            .status
            .code(),
        Some(0)
    );
    assert_eq!(
        run(&["search", "--goal", "lemonade", "--goal", "pancake"])
            .status
            .code(),
        Some(1)
    );
    assert_eq!(run(&["shop", "--goal", "pancake"]).status.code(), Some(0));
    assert_eq!(
        run(&["search", "--goal", "lemonade", "--human-steps", "2"])
            .status
            .code(),
        Some(0)
    );
    // One goal given once: the output of before.
    let once = run(&["search", "--goal", "lemonade", "--format", "json"]);
    let j: serde_json::Value = serde_json::from_slice(&once.stdout).unwrap();
    assert_eq!(
        (j["goal"].as_str(), j["units"].as_u64()),
        (Some("lemonade"), Some(4))
    );
    assert!(j.get("goals").is_none() && j.get("saving").is_none());
}
