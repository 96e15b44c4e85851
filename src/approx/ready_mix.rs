//! A recipe that lists its own dish in a dry state (`cake: ground` in a
//! cake) asks for the packaged mix of it, the cake mix, not for the dish.
//! Read as the dish, it named the dish itself and joined no unit, plain
//! flour standing in (session 15's judges, cases 17 and 26); read as the
//! mix, it joins the batter as the FOON's or the recipe's cake mix.

/// States in which a dish's own name is its dry packaged mix.
const DRY: &[&str] = &["ground", "powder", "powdered", "dry", "mix"];

/// The mix a requested `object` in `state` means: `<object> mix`, where
/// the object is the requested dish type itself, the state is dry and
/// `known` holds that mix as a food; `None` otherwise.
pub fn mix_named(
    object: &str,
    state: &str,
    dish_type: Option<&str>,
    known: impl Fn(&str) -> bool,
) -> Option<String> {
    let o = object.trim().to_lowercase();
    let names_dish = dish_type.is_some_and(|t| t.trim().eq_ignore_ascii_case(&o));
    let dry = DRY.contains(&state.trim().to_lowercase().as_str());
    let mix = format!("{o} mix");
    (names_dish && dry && known(&mix)).then_some(mix)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_dish_itself_in_a_dry_state_is_its_mix() {
        let known = |l: &str| l == "cake mix";
        assert_eq!(
            mix_named("cake", "ground", Some("cake"), known),
            Some("cake mix".to_string())
        );
        assert_eq!(mix_named("cake", "sliced", Some("cake"), known), None);
        assert_eq!(mix_named("cake", "ground", Some("bread"), known), None);
        assert_eq!(mix_named("bread", "ground", Some("bread"), known), None);
    }
}
