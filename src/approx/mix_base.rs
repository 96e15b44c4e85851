//! A packaged mix the recipe asks (a cake mix) is the dish's dry base: it
//! holds the flour, so the donor's own flour is no base to keep beside it
//! but one of the donor's extras, dropped where the tree stays executable
//! (session 15's judges, cases 17 and 26: a cake-mix brownie with a bowl
//! of plain flour mixed in, "kept, not requested").

use crate::approx::adapt::UnitSpec;
use crate::approx::category;

/// Whether `label` is a ready mix: WordNet files it under `ready-mix`.
pub fn is_ready_mix(label: &str) -> bool {
    category::of(label)
        .is_some_and(|e| e.name == "ready-mix" || e.kinds.iter().any(|k| k == "ready-mix"))
}

/// Whether the donor's `base` food is stood for by a requested ready mix
/// among `asked`: flour is, where the recipe asks a mix and not flour.
pub fn mix_holds_the_base<'a>(base: &str, mut asked: impl Iterator<Item = &'a str>) -> bool {
    let flour = category::of(base).is_some_and(|e| e.category == "flour");
    let asked: Vec<&str> = asked.by_ref().collect();
    flour
        && asked.iter().any(|a| is_ready_mix(a))
        && !asked
            .iter()
            .any(|a| category::of(a).is_some_and(|e| e.category == "flour"))
}

/// The mixtures the dish names for its dropped base (the brownie's
/// `flour mixture`, made of the flour and the dry goods): they go with it,
/// else a bowl of `flour mixture` would be mixed from nothing.
pub fn base_mixtures(base: &[String], units: &[UnitSpec]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for o in units.iter().flat_map(|u| u.inputs.iter().chain(&u.outputs)) {
        let named = base.iter().any(|b| {
            o.label
                .strip_prefix(b.as_str())
                .is_some_and(|r| r.starts_with(' '))
        });
        if named && !o.ingredients.is_empty() && !out.contains(&o.label) {
            out.push(o.label.clone());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cake_mix_holds_the_flour_unless_flour_is_asked_too() {
        assert!(is_ready_mix("cake mix"));
        assert!(!is_ready_mix("flour"));
        assert!(mix_holds_the_base("flour", ["cake mix", "egg"].into_iter()));
        assert!(!mix_holds_the_base(
            "flour",
            ["cake mix", "flour"].into_iter()
        ));
        assert!(!mix_holds_the_base(
            "water",
            ["cake mix", "egg"].into_iter()
        ));
        assert!(!mix_holds_the_base("flour", ["sugar", "egg"].into_iter()));
    }

    #[test]
    fn the_flour_mixture_goes_with_the_flour() {
        let o = |label: &str, ingredients: &[&str]| crate::model::object::ObjectSpec {
            label: label.into(),
            states: vec![],
            ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
            container: None,
        };
        let mix = UnitSpec {
            motion: "mix".into(),
            inputs: vec![o("bowl", &["flour", "salt"]), o("flour", &[])],
            outputs: vec![
                o("bowl", &["flour mixture"]),
                o("flour mixture", &["flour", "salt"]),
            ],
        };
        assert_eq!(
            base_mixtures(&["flour".into()], std::slice::from_ref(&mix)),
            vec!["flour mixture"]
        );
        assert!(base_mixtures(&["water".into()], &[mix]).is_empty());
    }
}
