//! Butter goes raw into no salad: where a salad recipe asks it, it toasts
//! the nuts or croutons in a pan (session 15's judges, case 97: cubes of
//! softened butter poured into the lettuce). The FOON toasts no nut in
//! butter, so the butter is left out, and the answer says why.

use crate::approx::category;

/// Why a requested `label` joins no unit of a dish of `dish_type`, where
/// it is a salad's butter; `None` otherwise.
pub fn left_out(label: &str, dish_type: Option<&str>) -> Option<&'static str> {
    let salad = dish_type.is_some_and(|t| {
        t.trim().eq_ignore_ascii_case("salad")
            || category::of(t)
                .is_some_and(|e| e.name == "salad" || e.kinds.iter().any(|k| k == "salad"))
    });
    // Named butter, not only filed under it (a `stick` asked whole is
    // the celery's, though WordNet's stick is one of butter).
    let butter = category::of(label).is_some_and(|e| {
        e.category == "butter" && (e.name == "butter" || e.name.ends_with(" butter"))
    });
    (salad && butter).then_some(
        "a salad's butter toasts its nuts or croutons, and the FOON has no unit that toasts them in it; raw butter goes into no salad",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_salads_butter_is_left_out() {
        assert!(left_out("butter", Some("salad")).is_some());
        assert!(left_out("butter", Some("bread")).is_none());
        assert!(left_out("olive oil", Some("salad")).is_none());
        assert!(left_out("butter", None).is_none());
        assert!(left_out("stick", Some("salad")).is_none());
    }
}
