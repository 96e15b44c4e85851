//! `check --tree --format feedback`: a scripted "model", written here and
//! sharing no code with the product, reads each instruction of the
//! feedback on every shared candidate as a language model would, applies
//! only what it says to the tree's JSON, and the fault it addressed is gone.

mod common;

use foon::{Input, Inputs, TreeChecker};
use serde_json::{Value, json};
use std::path::PathBuf;

fn generated() -> PathBuf {
    common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees")
}

/// `label (s1, s2; contains {a, b}; in [c])` as a JSON object.
fn parse_object(s: &str) -> Value {
    let s = s.trim();
    let (label, rest) = match s.find(" (") {
        Some(i) if s.ends_with(')') => (&s[..i], &s[i + 2..s.len() - 1]),
        _ => (s, ""),
    };
    let (mut states, mut ingredients, mut container) = (vec![], vec![], Value::Null);
    for part in rest.split("; ").filter(|p| !p.is_empty()) {
        if let Some(x) = part.strip_prefix("contains {") {
            ingredients = x
                .trim_end_matches('}')
                .split(", ")
                .map(String::from)
                .collect();
        } else if let Some(x) = part.strip_prefix("in [") {
            container = json!(x.trim_end_matches(']'));
        } else {
            states = part.split(", ").map(String::from).collect();
        }
    }
    json!({"label": label, "states": states, "ingredients": ingredients, "container": container})
}

/// The same object, the JSON as written and as parsed.
fn same(a: &Value, b: &Value) -> bool {
    let words = |v: &Value, k: &str| -> Vec<String> {
        v.get(k)
            .and_then(Value::as_array)
            .map(|x| {
                x.iter()
                    .filter_map(|w| w.as_str())
                    .map(String::from)
                    .collect()
            })
            .unwrap_or_default()
    };
    let text = |v: &Value, k: &str| v.get(k).and_then(Value::as_str).map(String::from);
    text(a, "label") == text(b, "label")
        && words(a, "states") == words(b, "states")
        && words(a, "ingredients") == words(b, "ingredients")
        && text(a, "container") == text(b, "container")
}

/// An instruction: its unit (from 0), what is wrong, what to do.
fn split(line: &str) -> (usize, String, String) {
    let rest = line.strip_prefix("unit ").unwrap();
    let (n, rest) = rest.split_once(' ').unwrap();
    let rest = &rest[rest.find("): ").unwrap() + 3..];
    let verbs = [
        "; add ",
        "; move unit ",
        "; remove the unit",
        "; write ",
        "; give each object",
        "; no motion",
        "; the FOON shows",
    ];
    let at = verbs.iter().filter_map(|v| rest.rfind(v)).max().unwrap();
    let mut todo = rest[at + 2..].to_string();
    if let Some(i) = todo.rfind(", as ")
        && todo.ends_with(" does")
    {
        todo.truncate(i);
    }
    (
        n.parse::<usize>().unwrap() - 1,
        rest[..at].to_string(),
        todo,
    )
}

/// Applies one instruction to the units; where each old unit went, or
/// `None` when the model does not know how.
fn apply(units: &mut Vec<Value>, k: usize, todo: &str) -> Option<Vec<Option<usize>>> {
    let n = units.len();
    let same_place: Vec<Option<usize>> = (0..n).map(Some).collect();
    if let Some(rest) = todo.strip_prefix("add ") {
        if let Some((ing, out)) = rest.split_once(" to the ingredients of output ") {
            let i: usize = out.split(' ').next()?.parse().ok()?;
            let o = &mut units[k]["output_nodes"][i - 1];
            if !o["ingredients"].is_array() {
                o["ingredients"] = json!([]);
            }
            o["ingredients"].as_array_mut()?.push(json!(ing));
        } else if let Some(obj) = rest.strip_suffix(" as an input") {
            if !units[k]["input_nodes"].is_array() {
                units[k]["input_nodes"] = json!([]);
            }
            units[k]["input_nodes"]
                .as_array_mut()?
                .push(parse_object(obj));
        } else if let Some(obj) = rest.strip_suffix(" as an output") {
            units[k]["output_nodes"]
                .as_array_mut()?
                .push(parse_object(obj));
        } else {
            return None;
        }
        return Some(same_place);
    }
    if let Some(rest) = todo.strip_prefix("move unit ") {
        let (m, before) = rest.split_once(" before unit ")?;
        let (m, before): (usize, usize) = (m.parse().ok()?, before.parse().ok()?);
        let u = units.remove(m - 1);
        units.insert(before - 1, u);
        return Some(
            (0..n)
                .map(|i| match i {
                    _ if i == m - 1 => Some(before - 1),
                    _ if i >= before - 1 && i < m - 1 => Some(i + 1),
                    _ => Some(i),
                })
                .collect(),
        );
    }
    if todo == "remove the unit" {
        units.remove(k);
        return Some(
            (0..n)
                .map(|i| match i.cmp(&k) {
                    std::cmp::Ordering::Less => Some(i),
                    std::cmp::Ordering::Equal => None,
                    std::cmp::Ordering::Greater => Some(i - 1),
                })
                .collect(),
        );
    }
    if let Some(m) = todo.strip_prefix("write the motion as `") {
        units[k]["motion_node"] = json!(m.trim_end_matches('`'));
        return Some(same_place);
    }
    if let Some(rest) = todo.strip_prefix("write input ") {
        let (i, obj) = rest.split_once(" as ")?;
        let i: usize = i.parse().ok()?;
        units[k]["input_nodes"][i - 1] = parse_object(obj);
        return Some(same_place);
    }
    if todo.starts_with("give each object of the unit only the keys") {
        for side in ["input_nodes", "output_nodes"] {
            for o in units[k][side].as_array_mut().into_iter().flatten() {
                if let Some(map) = o.as_object_mut() {
                    map.retain(|key, _| {
                        ["label", "states", "ingredients", "container"].contains(&key.as_str())
                    });
                }
            }
        }
        return Some(same_place);
    }
    if let Some(rest) = todo.strip_prefix("write ") {
        let (from, to) = rest.split_once(" as ")?;
        let (from, to) = (parse_object(from), parse_object(to));
        let mut done = false;
        for side in ["input_nodes", "output_nodes"] {
            for o in units[k][side].as_array_mut().into_iter().flatten() {
                if same(o, &from) {
                    *o = to.clone();
                    done = true;
                }
            }
        }
        return done.then_some(same_place);
    }
    None
}

/// What is wrong, with the motion's name left out (a new motion is named
/// in the same fault's words).
fn wrong_key(wrong: &str) -> String {
    match wrong.find(", which `") {
        Some(i) => wrong[..i].to_string(),
        None => wrong.to_string(),
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_scripted_model_acting_on_the_feedback_removes_the_faults_it_addresses() {
    let mut checker = TreeChecker::load(&Inputs::dir(common::shared_data())).unwrap();
    let costs = checker
        .read_costs(&Input::Path(generated().join("motion_cost.json")))
        .unwrap();
    checker.also_know(&costs);
    checker.know_lab(&foon::read_lab_lists(&generated()).unwrap());
    let feedback = |text: &str| -> Vec<String> {
        let t = checker
            .read(&Input::text("t.json", text.to_string()))
            .unwrap();
        let c = checker.check(&t, None);
        let a = checker.advise(&t, &c);
        foon::print::feedback::text(&t.units, &c, &a)
            .lines()
            .filter(|l| l.starts_with("unit "))
            .map(String::from)
            .collect()
    };
    let (mut applied, mut trees) = (0, 0);
    let mut vinegar = false;
    for (recipe, inputs) in foon::trees_by_recipe(&generated()).unwrap() {
        for (i, input) in inputs.iter().enumerate() {
            trees += 1;
            let Input::Path(p) = input else {
                unreachable!()
            };
            let text = std::fs::read_to_string(p).unwrap();
            let tree: Vec<Value> = serde_json::from_str(&text).unwrap();
            for line in feedback(&text) {
                if recipe == "00cd17969f"
                    && i == 0
                    && line.starts_with("unit 9 (pour): vinegar appears")
                {
                    vinegar = line.contains("FOON.txt:") && line.contains("add vinegar (");
                }
                let (k, wrong, todo) = split(&line);
                let mut units = tree.clone();
                let Some(moved) = apply(&mut units, k, &todo) else {
                    continue;
                };
                applied += 1;
                let Some(at) = moved[k] else { continue };
                let after = feedback(&serde_json::to_string(&units).unwrap());
                let still = after.iter().find(|l| {
                    let (k2, w2, _) = split(l);
                    k2 == at && wrong_key(&w2) == wrong_key(&wrong)
                });
                assert!(
                    still.is_none(),
                    "{recipe} {i}: after `{todo}` for `{line}`, still: {still:?}"
                );
            }
        }
    }
    assert_eq!(trees, 30);
    assert!(
        vinegar,
        "the vinegar at unit 9 of 1/00cd17969f.json, with the FOON's line"
    );
    eprintln!("{applied} instructions applied");
    assert!(applied >= 100, "{applied} instructions applied");
}
