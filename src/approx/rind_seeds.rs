//! A pumpkin or a winter squash has a hard rind and a hollow of seeds: a
//! cook peels and seeds it before the knife cuts it up, never chops it raw
//! with both into a bread or a pudding. The FOON has no pumpkin, so the
//! recipe's is taken as given and cut by the FOON's cut of the vegetable
//! most like it (`cut_first`); before that cut it is peeled and cored by
//! the FOON's own peel and core of the vegetables most like it.

use crate::approx::adapt::{UnitSpec, write_out};
use crate::approx::category;
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;

/// Whether a vegetable has a rind and seeds a cook throws away: a pumpkin,
/// or what WordNet files under winter squash (butternut, acorn squash).
pub fn rind_and_seeds(label: &str) -> bool {
    category::of(label)
        .is_some_and(|e| e.name == "pumpkin" || e.kinds.iter().any(|k| k == "winter squash"))
}

/// The units that bring `whole` (the recipe's vegetable `label` on the
/// board) to `cut` by `cut_unit`: the FOON's peel and core of the
/// vegetables most like it first where it has a rind and seeds, else the
/// cut alone. `tool` says which labels are utensils.
pub fn prepare(
    p: &Problem,
    label: &str,
    whole: &ObjectSpec,
    cut_unit: UnitSpec,
    like: impl Fn(&str, &str) -> f32,
    tool: impl Fn(&str) -> bool,
) -> Vec<UnitSpec> {
    if !rind_and_seeds(label) {
        return vec![cut_unit];
    }
    let (Some(peel), Some(core)) = (
        step(p, "peel", "peeled", label, &like, &tool),
        step(p, "core", "cored", label, &like, &tool),
    ) else {
        return vec![cut_unit];
    };
    let mut peeled = whole.clone();
    peeled.states.retain(|s| s != "whole" && s != "whole veg");
    peeled.states.push("peeled".into());
    let mut cored = peeled.clone();
    cored.states.push("cored".into());
    let mut cut_unit = cut_unit;
    for i in cut_unit.inputs.iter_mut().filter(|i| *i == whole) {
        *i = cored.clone();
    }
    vec![
        peel.with(whole, &peeled),
        core.with(&peeled, &cored),
        cut_unit,
    ]
}

/// A FOON unit of one motion on a bare vegetable: its motion and tools.
struct Step {
    motion: String,
    tools_in: Vec<ObjectSpec>,
    tools_out: Vec<ObjectSpec>,
}

impl Step {
    /// The step applied to `from`, giving `to`.
    fn with(&self, from: &ObjectSpec, to: &ObjectSpec) -> UnitSpec {
        UnitSpec {
            motion: self.motion.clone(),
            inputs: std::iter::once(from.clone())
                .chain(self.tools_in.iter().cloned())
                .collect(),
            outputs: std::iter::once(to.clone())
                .chain(self.tools_out.iter().cloned())
                .collect(),
        }
    }
}

/// The FOON's unit of `motion` that takes one bare vegetable and its tools
/// and gives it `state`, of the vegetable most like `label`.
fn step(
    p: &Problem,
    motion: &str,
    state: &str,
    label: &str,
    like: impl Fn(&str, &str) -> f32,
    tool: impl Fn(&str) -> bool,
) -> Option<Step> {
    let f = &p.foon;
    let ids: Vec<_> = f
        .unit_ids()
        .filter(|&u| f.motion_written(u).trim_end_matches('*').trim() == motion)
        .collect();
    write_out(p, &ids)
        .into_iter()
        .filter_map(|u| {
            let (foods, tools): (Vec<_>, Vec<_>) = u.inputs.iter().partition(|o| !tool(&o.label));
            let [food] = foods.as_slice() else {
                return None;
            };
            let vegetable = category::of(&food.label).is_some_and(|e| e.category == "vegetable");
            let gives = u
                .outputs
                .iter()
                .any(|o| o.label == food.label && o.states.iter().any(|s| s == state));
            (vegetable && gives && food.ingredients.is_empty()).then(|| {
                let s = like(&food.label, label);
                let step = Step {
                    motion: u.motion.clone(),
                    tools_in: tools.into_iter().cloned().collect(),
                    tools_out: u
                        .outputs
                        .iter()
                        .filter(|o| tool(&o.label))
                        .cloned()
                        .collect(),
                };
                (s, step)
            })
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, s)| s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pumpkin_and_a_butternut_have_rind_and_seeds_a_zucchini_not() {
        assert!(rind_and_seeds("pumpkin"));
        assert!(rind_and_seeds("butternut squash"));
        assert!(!rind_and_seeds("zucchini"));
        assert!(!rind_and_seeds("potato"));
    }
}
