//! A bare `bean` (or `pod`) in a recipe that also asks for vanilla is the
//! vanilla bean, not a green bean: a cook reading "1 bean" under vanilla
//! in a sweet drink splits a vanilla pod. It is read as the recipe's
//! vanilla, the one flavour, which the FOON gives as its extract.

/// The words a recipe writes a vanilla pod with.
const PODS: [&str; 4] = ["bean", "beans", "pod", "pods"];

/// The recipe's vanilla ingredient (its own label, `vanilla` or `vanilla
/// extract`) for a bare bean or pod, where `others` (the recipe's
/// ingredient labels) hold one; `None` otherwise.
pub fn vanilla_of<'a>(label: &str, others: impl IntoIterator<Item = &'a str>) -> Option<String> {
    if !PODS.contains(&label.trim()) {
        return None;
    }
    others
        .into_iter()
        .map(str::trim)
        .find(|o| *o == "vanilla" || o.starts_with("vanilla "))
        .map(str::to_string)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bean_beside_vanilla_is_the_vanilla() {
        assert_eq!(
            vanilla_of("bean", ["milk", "vanilla", "bean"]).as_deref(),
            Some("vanilla")
        );
        assert_eq!(
            vanilla_of("pod", ["vanilla extract"]).as_deref(),
            Some("vanilla extract")
        );
        assert_eq!(vanilla_of("bean", ["noodle", "bean"]), None);
        assert_eq!(vanilla_of("green bean", ["vanilla"]), None);
    }
}
