//! The kitchen's answers for people and programs: the menu (a table, a
//! report, JSON lines), a meal, a shopping list and the human steps (text
//! with the tree as FOON text, or one JSON object).

use crate::answer::GoalNames;
use crate::emit::json::{self, CannotMakeJson, StepJson, UnitJson};
use crate::emit::readable::{self, count, printable};
use crate::emit::table::{aligned, header};
use crate::emit::text::{self, numbered, verdict_line};
use crate::emit::why_not::{MAX_LISTED, MAX_SUMMARY, describe as name, names};
use crate::kitchen::human::{HumanOutcome, HumanPlan, performer};
use crate::kitchen::meal::{MealOutcome, MealRow};
use crate::kitchen::menu::{Dish, DishOutcome, Menu};
use crate::kitchen::shop::ShopList;
use crate::model::graph::UnitId;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::prices::show as show_price;
use crate::model::problem::Problem;
use crate::model::rates::Rates;
use crate::model::tree::Verdict;
use crate::search::meal::MealCannotMake;
use crate::search::shop::{Purchase, Shopping};
use serde::Serialize;
use std::fmt::Write;

fn specs(p: &Problem, v: &[ObjId]) -> Vec<ObjectSpec> {
    v.iter()
        .map(|&o| p.foon.object(o).to_spec(&p.foon.names))
        .collect()
}

fn objects(n: usize) -> String {
    count(n, "object")
}

// ------------------------------------------------------------------ menu

/// The menu as a table: the dishes that can be made (units of the optimal
/// tree, its success probability), then those that cannot (the fewest
/// additions).
pub fn menu_table(p: &Problem, menu: &Menu) -> String {
    let shown = GoalNames::new(menu.dishes.iter().map(|d| &d.goal));
    let total = menu.dishes.len();
    let can = menu.makeable().count();
    let mut out = format!(
        "{can} of {total} {} can be made from this kitchen\n\n",
        if total == 1 { "dish" } else { "dishes" }
    );
    // The figures first and the dish last, cut to the width of a terminal:
    // a dish of the whole FOON is described in full, often past 200 columns.
    let mut rows = vec![header(&["units", "probability", "dish"])];
    for d in menu.makeable() {
        rows.push(vec![
            d.units().unwrap_or(0).to_string(),
            readable::probability(d.probability().unwrap_or(0.0)),
            printable(shown.shown(&d.goal)).into_owned(),
        ]);
    }
    let (table, mut cut) = crate::emit::table::aligned_within(&rows, WIDTH, &[], WIDTH);
    out.push_str(&table);
    if can < total {
        let mut rows = vec![header(&[
            "additions",
            "cannot be made",
            "add to the kitchen",
        ])];
        for d in menu.not_makeable() {
            let (n, what) = match (&d.outcome, d.additions()) {
                (_, Some(a)) => (a.len().to_string(), names(p, a, MAX_SUMMARY)),
                (DishOutcome::NotInFoon(_), None) => ("-".into(), "not in the FOON".into()),
                (_, None) => ("-".into(), "no additions found".into()),
            };
            rows.push(vec![n, printable(shown.shown(&d.goal)).into_owned(), what]);
        }
        out.push('\n');
        let (table, c) = crate::emit::table::aligned_within(&rows, WIDTH, &[1], WIDTH / 2);
        cut |= c;
        out.push_str(&table);
    }
    if cut {
        let _ = writeln!(
            out,
            "(… cut to {WIDTH} columns: --format report or json has every dish in full)"
        );
    }
    out
}

/// The width the menu's table fits in.
const WIDTH: usize = 100;

/// The menu as a report: every dish in full; for those that can be made,
/// the optimal tree's steps; for the others, why not (the derivation) and
/// the fewest additions.
pub fn menu_report(p: &Problem, menu: &Menu) -> String {
    let total = menu.dishes.len();
    let can = menu.makeable().count();
    let mut out = format!("# The menu: {can} of {total} dishes can be made\n");
    let _ = writeln!(out, "\n## Can be made ({can})");
    for (i, d) in menu.makeable().enumerate() {
        let DishOutcome::Makeable {
            goal,
            units,
            probability,
        } = &d.outcome
        else {
            continue;
        };
        let _ = writeln!(
            out,
            "\n{}. {}: {}, probability {}",
            i + 1,
            name(p, *goal),
            count(units.len(), "unit"),
            readable::probability(*probability)
        );
        let order: Vec<UnitId> = units.iter().rev().copied().collect();
        out.push_str(&numbered(p, &order, "   ", |_| String::new()));
    }
    if can < total {
        let _ = writeln!(out, "\n## Cannot be made ({})", total - can);
        for (i, d) in menu.not_makeable().enumerate() {
            let _ = write!(out, "\n{}. ", i + 1);
            match &d.outcome {
                DishOutcome::CannotMake { why, .. } => {
                    out.push_str(&crate::emit::why_not::report(p, why));
                    if why.additions.is_none() {
                        out.push_str("  No additions were found that make it possible.\n");
                    }
                }
                DishOutcome::NotInFoon(e) => {
                    let _ = writeln!(out, "{}: {}", printable(&d.goal.label), e);
                }
                DishOutcome::Makeable { .. } => {}
            }
        }
    }
    out
}

/// One dish of `foon menu --format json`: a line each.
#[derive(Serialize, Debug)]
pub struct DishJson {
    /// The dish as an object, in the shape of `kitchen.json`.
    pub goal: ObjectSpec,
    /// Its label.
    pub label: String,
    /// Whether the kitchen can make it.
    pub makeable: bool,
    /// Units of its optimal tree; `null` when it cannot be made.
    pub units: Option<usize>,
    /// Success probability of that tree; `null` when it cannot be made.
    pub probability: Option<f64>,
    /// The fewest objects to add to the kitchen for it to become possible:
    /// empty when it can be made (or when none were found: see `why`).
    pub additions: Vec<ObjectSpec>,
    /// Why it cannot be made, in one line; absent when it can.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
    /// Time of its search, in milliseconds.
    pub time_ms: f64,
}

/// The JSON of one dish.
pub fn dish_json(p: &Problem, d: &Dish) -> DishJson {
    let why = match &d.outcome {
        DishOutcome::Makeable { .. } => None,
        DishOutcome::CannotMake { why, .. } => Some(crate::emit::why_not::summary(p, why)),
        DishOutcome::NotInFoon(e) => Some(e.to_string().lines().next().unwrap_or_default().into()),
    };
    DishJson {
        goal: d.goal.clone(),
        label: d.goal.label.clone(),
        makeable: d.makeable(),
        units: d.units(),
        probability: d.probability(),
        additions: d.additions().map(|a| specs(p, a)).unwrap_or_default(),
        why,
        time_ms: readable::json_ms(d.seconds),
    }
}

// ------------------------------------------------------------------ meal

fn goal_list(goals: &[ObjectSpec]) -> String {
    goals
        .iter()
        .map(|g| g.label.as_str())
        .collect::<Vec<_>>()
        .join(" + ")
}

/// A tree given by its units, after the summary: whether it runs, its
/// numbered steps (each with `tag`) when it does, then the tree as FOON
/// text.
fn tree_text(
    p: &Problem,
    units: &[UnitId],
    verdict: &Verdict,
    tag: impl Fn(UnitId) -> String,
) -> String {
    let mut out = verdict_line(p, verdict);
    let order = crate::emit::display_units(units, verdict);
    if verdict.is_executable() {
        out.push_str(&numbered(p, &order, "#  ", tag));
    }
    crate::format::foon_text::write_units(&p.foon, &order, &mut out);
    out
}

/// The `tree` and `steps` keys of an answer, as a single goal's answer has
/// them; both absent when there is no tree.
#[derive(Serialize, Debug, Default)]
pub struct TreeJson {
    /// The tree's units in display order.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tree: Option<Vec<UnitJson>>,
    /// The numbered steps, when the tree is executable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<Vec<StepJson>>,
}

/// A tree given by its units as JSON: its units in display order, and its
/// numbered steps when it runs.
fn tree_json(p: &Problem, units: &[UnitId], verdict: &Verdict) -> TreeJson {
    let order = crate::emit::display_units(units, verdict);
    TreeJson {
        tree: Some(order.iter().map(|&u| json::unit(p, u)).collect()),
        steps: match verdict {
            Verdict::Executable { order } => Some(json::steps(p, order)),
            Verdict::Blocked(_) => None,
        },
    }
}

/// The separate trees and the saving, in words: `separate trees: 19 + 5 =
/// 24 units; the meal saves 4`.
pub fn saving(row: &MealRow) -> String {
    let parts: Vec<String> = row
        .separate
        .iter()
        .map(|s| s.map_or("-".into(), |n| n.to_string()))
        .collect();
    let Some(total) = row.separate_total() else {
        return format!("separate trees: {}", parts.join(" + "));
    };
    let tail = match row.saving() {
        Some(s) if s > 0 => format!("; the meal saves {s}"),
        Some(s) if s < 0 => format!("; the meal is {} larger", -s),
        _ => "; no saving".to_string(),
    };
    format!(
        "separate trees: {} = {total} units{tail}",
        parts.join(" + ")
    )
}

/// Why a meal cannot be made: each failing goal's report, then the fewest
/// additions for the whole meal (for one goal, its report alone).
pub fn meal_cannot_make(p: &Problem, c: &MealCannotMake) -> String {
    if let ([_], [why]) = (&c.goals[..], &c.failing[..]) {
        // One goal (human steps for a dish): its own report.
        return crate::emit::why_not::report(p, why);
    }
    let mut out = format!(
        "the meal ({}) cannot be made from this kitchen: {} of its {} goals cannot be made.\n",
        names(p, &c.goals, MAX_LISTED),
        c.failing.len(),
        c.goals.len()
    );
    for why in &c.failing {
        out.push_str(&crate::emit::why_not::report(p, why));
    }
    match &c.additions {
        Some(a) => {
            let _ = writeln!(
                out,
                "Adding {} to the kitchen would make the whole meal possible: {}",
                objects(a.len()),
                names(p, a, MAX_LISTED)
            );
        }
        None => out.push_str("No additions were found that make the whole meal possible.\n"),
    }
    out
}

/// The text answer of `foon search` for several goals: the summary and the
/// numbered steps as `#` comments, then the tree as FOON text.
pub fn meal_text(p: &Problem, row: &MealRow) -> String {
    let MealOutcome::Tree { found, verdict } = &row.outcome else {
        if let MealOutcome::CannotMake(c) = &row.outcome {
            return crate::emit::text::commented(&meal_cannot_make(p, c));
        }
        return String::new();
    };
    let mut out = String::new();
    for &g in &found.goals {
        let _ = writeln!(out, "# goal: {}", name(p, g));
    }
    let _ = writeln!(out, "# algorithm: {} (sound)", row.algorithm);
    let _ = writeln!(out, "# units: {} ({})", found.units.len(), saving(row));
    let probability: f64 = found.units.iter().map(|&u| p.success(u)).product();
    text::figures(&mut out, found.depth, found.cost, probability);
    out.push_str(&tree_text(p, &found.units, verdict, |_| String::new()));
    out
}

/// Why a meal cannot be made, as JSON.
#[derive(Serialize, Debug)]
pub struct MealCannotMakeJson {
    /// For each goal that cannot be made: the goal and why.
    pub goals: Vec<FailingGoalJson>,
    /// The fewest objects whose addition makes every goal possible
    /// together, where found.
    pub additions: Option<Vec<ObjectSpec>>,
}

/// One goal of a meal that cannot be made.
#[derive(Serialize, Debug)]
pub struct FailingGoalJson {
    /// The goal.
    pub goal: ObjectSpec,
    /// Why it cannot be made (as a single goal's `cannot_make`).
    pub cannot_make: CannotMakeJson,
}

/// The answer of `foon search --goal A --goal B --format json`: the keys of
/// a single goal's answer where they apply (`units`, `executable`,
/// `probability`, `cost`, `tree`, `steps`, …), `goal` being the labels
/// joined by ` + `, with the goals in full and the separate trees.
#[derive(Serialize, Debug)]
pub struct MealJson {
    /// The goals' labels joined by ` + `.
    pub goal: String,
    /// The goals in full.
    pub goals: Vec<ObjectSpec>,
    /// The algorithm's name.
    pub algorithm: &'static str,
    /// Always `"sound"`.
    pub mode: &'static str,
    /// Units of the meal's tree; `null` when it cannot be made.
    pub units: Option<usize>,
    /// Whether the tree runs and makes every goal.
    pub executable: bool,
    /// Whether every goal can be made.
    pub reachable: bool,
    /// Why not, in one line, when there is no executable tree.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
    /// For IDS, the least depth of a tree for every goal.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth: Option<u32>,
    /// Product of the success rates of the tree's motions.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub probability: Option<f64>,
    /// The optimum the exact searches proved over the goals' union.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost: Option<f64>,
    /// Per goal, the units of its own tree by the same algorithm.
    pub separate_units: Vec<Option<usize>>,
    /// Their sum, when every goal has a tree.
    pub separate_total: Option<usize>,
    /// `separate_total − units`: how many units the meal saves.
    pub saving: Option<i64>,
    /// Present (true) when the strict search answered.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub strict: bool,
    /// Why the meal cannot be made; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cannot_make: Option<MealCannotMakeJson>,
    /// Time of the meal's search and its check, in milliseconds.
    pub time_ms: f64,
    /// The tree: `tree` and `steps`.
    #[serde(flatten)]
    pub tree: TreeJson,
}

fn meal_cannot_make_json(p: &Problem, c: &MealCannotMake) -> MealCannotMakeJson {
    MealCannotMakeJson {
        goals: c
            .failing
            .iter()
            .map(|why| FailingGoalJson {
                goal: p.foon.object(why.goal).to_spec(&p.foon.names),
                cannot_make: json::cannot_make(p, why),
            })
            .collect(),
        additions: c.additions.as_deref().map(|a| specs(p, a)),
    }
}

/// The JSON of a meal.
pub fn meal_json(p: &Problem, row: &MealRow) -> MealJson {
    let mut j = MealJson {
        goal: goal_list(&row.goals),
        goals: row.goals.clone(),
        algorithm: row.algorithm.name(),
        mode: "sound",
        units: row.units(),
        executable: false,
        reachable: false,
        why: None,
        depth: None,
        probability: None,
        cost: None,
        separate_units: row.separate.clone(),
        separate_total: row.separate_total(),
        saving: row.saving(),
        strict: false,
        cannot_make: None,
        time_ms: readable::json_ms(row.seconds),
        tree: TreeJson::default(),
    };
    match &row.outcome {
        MealOutcome::Tree { found, verdict } => {
            j.executable = verdict.is_executable();
            j.reachable = true;
            if let Verdict::Blocked(b) = verdict {
                j.why = Some(crate::emit::why_not::blocked(p, b));
            }
            j.depth = found.depth;
            j.cost = found.cost;
            j.strict = found.strict;
            j.probability = Some(found.units.iter().map(|&u| p.success(u)).product());
            j.tree = tree_json(p, &found.units, verdict);
        }
        MealOutcome::CannotMake(c) => {
            let failing: Vec<ObjId> = c.failing.iter().map(|w| w.goal).collect();
            j.why = Some(format!(
                "cannot be made: {}",
                names(p, &failing, MAX_SUMMARY)
            ));
            j.cannot_make = Some(meal_cannot_make_json(p, c));
        }
    }
    j
}

// ------------------------------------------------------------------ shop

/// The text answer of `foon shop`: what to buy, then the tree that uses it
/// (numbered steps as `#` comments, then FOON text).
pub fn shop_text(p: &Problem, list: &ShopList) -> String {
    let mut out = String::new();
    for (g, _) in &list.goals {
        let _ = writeln!(out, "# goal: {}", name(p, *g));
    }
    match bought(&list.shopping) {
        Err(why) => {
            let _ = writeln!(out, "# {why}");
        }
        Ok(b) => {
            if b.buy.is_empty() {
                out.push_str("# buy nothing: the kitchen can make every goal already\n");
            } else {
                let price = if list.uniform {
                    String::new()
                } else {
                    format!(", price {}", show_price(b.price))
                };
                let best = if list.uniform { "fewest" } else { "cheapest" };
                let how = if b.proven {
                    format!("the {best} that make every goal possible, proven")
                } else {
                    format!(
                        "they make every goal possible; the {best} found, not proven: the search stopped after its budget of work"
                    )
                };
                let _ = writeln!(out, "# buy {}{price} ({how}):", objects(b.buy.len()));
                for (&o, &each) in b.buy.iter().zip(&b.prices) {
                    if list.uniform {
                        let _ = writeln!(out, "#   {}", name(p, o));
                    } else {
                        let _ = writeln!(out, "#   {} ({})", name(p, o), show_price(each));
                    }
                }
            }
            let verdict = list.verdict.as_ref().expect("a list has its tree checked");
            let _ = writeln!(
                out,
                "# then the tree: {} (the fewest for this list)",
                count(b.units.len(), "unit")
            );
            out.push_str(&tree_text(p, &b.units, verdict, |_| String::new()));
        }
    }
    out
}

/// The list, or why there is none (for the text and the JSON alike).
fn bought(shopping: &Shopping) -> Result<&Purchase, String> {
    match shopping {
        Shopping::Buy(b) => Ok(b),
        Shopping::Impossible => {
            Err("no objects a kitchen could stock make every goal possible".into())
        }
        Shopping::TooLarge => Err(format!(
            "more than {} units are relevant to the goals: no list sought",
            crate::search::cannot_make::ADDITIONS_LIMIT
        )),
    }
}

/// The answer of `foon shop --format json`.
#[derive(Serialize, Debug)]
pub struct ShopJson {
    /// The goals in full.
    pub goals: Vec<ObjectSpec>,
    /// Whether some list makes every goal possible (false also when the
    /// goals were too large to search).
    pub possible: bool,
    /// The objects to add to the kitchen (empty when none are needed).
    pub buy: Vec<ObjectSpec>,
    /// Their total price (their number, without a prices file).
    pub price: Option<f64>,
    /// Whether the list is proven the cheapest (false when the search
    /// stopped after its budget of work and gives the cheapest it found;
    /// `null` without a list).
    pub proven: Option<bool>,
    /// Units of the tree that then makes every goal.
    pub units: Option<usize>,
    /// Whether that tree runs with the purchases in the kitchen.
    pub executable: bool,
    /// Why there is no list, when there is none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
    /// Time of the search and its check, in milliseconds.
    pub time_ms: f64,
    /// The tree: `tree` and `steps`.
    #[serde(flatten)]
    pub tree: TreeJson,
}

/// The JSON of a shopping list.
pub fn shop_json(p: &Problem, list: &ShopList) -> ShopJson {
    let mut j = ShopJson {
        goals: list.goals.iter().map(|(_, s)| s.clone()).collect(),
        possible: false,
        buy: Vec::new(),
        price: None,
        proven: None,
        units: None,
        executable: false,
        why: bought(&list.shopping).err(),
        time_ms: readable::json_ms(list.seconds),
        tree: TreeJson::default(),
    };
    if let Ok(b) = bought(&list.shopping) {
        let verdict = list.verdict.as_ref().expect("a list has its tree checked");
        j.possible = true;
        j.buy = specs(p, &b.buy);
        j.price = Some(b.price as f64 / crate::model::prices::SCALE as f64);
        j.proven = Some(b.proven);
        j.units = Some(b.units.len());
        j.executable = verdict.is_executable();
        j.tree = tree_json(p, &b.units, verdict);
    }
    j
}

// ------------------------------------------------------------ human steps

/// The text answer of `foon search --human-steps M`: the tree for M with
/// each step's performer, the curve of probability against M with
/// `curve`, then the tree as FOON text.
pub fn human_text(p: &Problem, rates: &Rates, plan: &HumanPlan, curve: bool) -> String {
    let all = match &plan.outcome {
        HumanOutcome::Sweep(all) => all,
        HumanOutcome::CannotMake(c) => {
            return crate::emit::text::commented(&meal_cannot_make(p, c));
        }
    };
    let (a, verdict) = all.last().expect("one answer per budget");
    let mut out = String::new();
    for g in &plan.goals {
        let _ = writeln!(out, "# goal: {}", describe_spec(p, g));
    }
    let m = plan.max_human;
    let _ = writeln!(
        out,
        "# human steps: at most {m}; the best tree has {} units, {} of them by a person (proven best over every tree and assignment)",
        a.units.len(),
        a.human.len()
    );
    let robot_alone = all[0].0.probability;
    let _ = writeln!(
        out,
        "# probability: {} (the robot alone: {})",
        readable::probability(a.probability),
        readable::probability(robot_alone)
    );
    if curve {
        out.push_str("# probability against M:\n");
        let mut rows = vec![header(&["M", "probability", "units", "by a person"])];
        for (k, (b, _)) in all.iter().enumerate() {
            rows.push(vec![
                k.to_string(),
                readable::probability(b.probability),
                b.units.len().to_string(),
                b.human.len().to_string(),
            ]);
        }
        for line in aligned(&rows).lines() {
            let _ = writeln!(out, "#   {line}");
        }
        let last = all.len() - 1;
        if last < m {
            let _ = writeln!(
                out,
                "#   (M from {} to {m}: as for {last}, since no tree here has more than {last} units to hand a person)",
                last + 1
            );
        }
    }
    out.push_str(&tree_text(p, &a.units, verdict, |u| {
        let who = performer(a, u);
        let rate = readable::probability(rates.of_performer(u, who));
        let default = if who == crate::model::rates::Performer::Human && rates.human_is_default(u) {
            " (default)"
        } else {
            ""
        };
        format!("[{}, rate {rate}{default}] ", who.name())
    }));
    out
}

fn describe_spec(p: &Problem, g: &ObjectSpec) -> String {
    match p.foon.find_spec(g) {
        Some(o) => name(p, o),
        None => printable(&g.label).into_owned(),
    }
}

/// One step of a human-steps answer.
#[derive(Serialize, Debug)]
pub struct HumanStepJson {
    /// Position in the execution order, from 1.
    pub step: usize,
    /// The unit's id in the FOON.
    pub unit: u32,
    /// The motion's name.
    pub motion: String,
    /// `robot` or `human`.
    pub performer: &'static str,
    /// The performer's success rate of this unit.
    pub rate: f64,
    /// The input objects, described.
    pub inputs: Vec<String>,
    /// The output objects, described.
    pub outputs: Vec<String>,
}

/// One budget of the curve.
#[derive(Serialize, Debug)]
pub struct BudgetJson {
    /// The budget M.
    pub m: usize,
    /// The best probability with at most M human steps.
    pub probability: f64,
    /// Units of that tree.
    pub units: usize,
    /// How many of them a person does.
    pub human: usize,
}

/// The answer of `foon search --human-steps M --format json`.
#[derive(Serialize, Debug)]
pub struct HumanJson {
    /// The goals' labels joined by ` + `.
    pub goal: String,
    /// The goals in full.
    pub goals: Vec<ObjectSpec>,
    /// The budget M.
    pub human_steps: usize,
    /// Units of the best tree; `null` when the goals cannot be made.
    pub units: Option<usize>,
    /// Its probability with the assignment.
    pub probability: Option<f64>,
    /// The robot alone's best probability (M = 0).
    pub robot_alone: Option<f64>,
    /// The steps (numbers of `steps`) a person does.
    pub human: Vec<usize>,
    /// Whether the tree runs and makes every goal.
    pub executable: bool,
    /// Why there is no tree, when there is none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cannot_make: Option<MealCannotMakeJson>,
    /// The curve of probability against M (with `--human-sweep`), from 0
    /// to M, or to the budget past which nothing can change when that is
    /// smaller (the units of the goal's relaxed task: every larger budget
    /// has the last entry's answer).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sweep: Option<Vec<BudgetJson>>,
    /// Time of the whole sweep, in milliseconds.
    pub time_ms: f64,
    /// The tree's units in display order.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tree: Option<Vec<UnitJson>>,
    /// The steps in execution order, with their performers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<Vec<HumanStepJson>>,
}

/// The JSON of a human-steps answer; `curve` adds the sweep.
pub fn human_json(p: &Problem, rates: &Rates, plan: &HumanPlan, curve: bool) -> HumanJson {
    let mut j = HumanJson {
        goal: goal_list(&plan.goals),
        goals: plan.goals.clone(),
        human_steps: plan.max_human,
        units: None,
        probability: None,
        robot_alone: None,
        human: Vec::new(),
        executable: false,
        cannot_make: None,
        sweep: None,
        time_ms: readable::json_ms(plan.seconds),
        tree: None,
        steps: None,
    };
    match &plan.outcome {
        HumanOutcome::CannotMake(c) => j.cannot_make = Some(meal_cannot_make_json(p, c)),
        HumanOutcome::Sweep(all) => {
            let (a, verdict) = all.last().expect("one answer per budget");
            j.units = Some(a.units.len());
            j.probability = Some(a.probability);
            j.robot_alone = Some(all[0].0.probability);
            j.executable = verdict.is_executable();
            let TreeJson { tree, steps } = tree_json(p, &a.units, verdict);
            j.tree = tree;
            if let Some(steps) = steps {
                let steps: Vec<HumanStepJson> = steps
                    .into_iter()
                    .map(|s| {
                        let who = performer(a, UnitId(s.unit));
                        HumanStepJson {
                            step: s.step,
                            unit: s.unit,
                            motion: s.motion,
                            performer: who.name(),
                            rate: rates.of_performer(UnitId(s.unit), who),
                            inputs: s.inputs,
                            outputs: s.outputs,
                        }
                    })
                    .collect();
                j.human = steps
                    .iter()
                    .filter(|s| s.performer == "human")
                    .map(|s| s.step)
                    .collect();
                j.steps = Some(steps);
            }
            if curve {
                j.sweep = Some(
                    all.iter()
                        .enumerate()
                        .map(|(m, (b, _))| BudgetJson {
                            m,
                            probability: b.probability,
                            units: b.units.len(),
                            human: b.human.len(),
                        })
                        .collect(),
                );
            }
        }
    }
    j
}
