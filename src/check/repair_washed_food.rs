//! A wash of nothing: a rinse taking a faucet, an empty bowl and water
//! that gives washed blueberries and blackberries (the judges of
//! `a895b4f`, cases 08 and 20). A cook cannot rinse berries that are not
//! there; the berries go into their own wash, as the cook has them before
//! it (the output without its washed state and without the vessel the wash
//! leaves them in), from the shopping list.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// What a wash runs with: a unit taking one of these washes.
const WATER_SOURCES: [&str; 2] = ["water", "faucet"];

/// States a wash gives, which the food does not have before it.
const WASHED: [&str; 3] = ["washed", "rinsed", "clean"];

/// The state a food with no other is bought in.
const WHOLE: &str = "whole";

/// In each unit taking water or a faucet, by a motion that does not make
/// products, gives each output food that holds nothing, is no vessel of
/// the tree's and is named by no input (as itself or as a content) an
/// input: that food as it is before the wash. Each only when the tree
/// checked after has no more faults, stays executable when it was and
/// keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn wash_the_food(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let vessels: Vec<String> = t
        .units
        .iter()
        .flat_map(|u| u.input_nodes.iter().chain(&u.output_nodes))
        .filter_map(|o| o.container.as_deref().map(phrase_key))
        .collect();
    for k in 0..t.units.len() {
        let m = motion_of(&t.units[k]);
        if rc.cx.model.makes_products(&m) {
            continue;
        }
        let ins = &t.units[k].input_nodes;
        let washes = ins
            .iter()
            .any(|i| WATER_SOURCES.contains(&phrase_key(&i.label).as_str()));
        if !washes {
            continue;
        }
        let named: Vec<String> = ins
            .iter()
            .flat_map(|i| std::iter::once(&i.label).chain(&i.ingredients))
            .map(|l| phrase_key(l))
            .collect();
        let from_nothing: Vec<ObjectSpec> = t.units[k]
            .output_nodes
            .iter()
            .filter(|o| o.ingredients.is_empty())
            .filter(|o| {
                let l = phrase_key(&o.label);
                !named.contains(&l) && !vessels.contains(&l)
            })
            .cloned()
            .collect();
        for made in from_nothing {
            let food = before_the_wash(&made);
            if object_key(&food) == object_key(&made) {
                continue;
            }
            let mut with = t.clone();
            with.units[k].input_nodes.push(food.clone());
            let d = check(&with, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Flow,
                fix: format!(
                    "unit {} ({}) takes {}, the food it washes",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&food)
                ),
                reason: format!(
                    "unit {} ({}) gives {} and takes no {}",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&made),
                    made.label
                ),
            });
            *t = with;
            *c = d;
        }
    }
}

/// `made` as the cook has it before the wash: not washed, in no vessel,
/// and whole when nothing else is said of it.
fn before_the_wash(made: &ObjectSpec) -> ObjectSpec {
    let mut states: Vec<String> = made
        .states
        .iter()
        .filter(|s| !WASHED.contains(&phrase_key(s).as_str()))
        .cloned()
        .collect();
    if states.is_empty() {
        states.push(WHOLE.to_string());
    }
    ObjectSpec {
        label: made.label.clone(),
        states,
        ingredients: Vec::new(),
        container: None,
    }
}
