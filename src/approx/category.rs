//! Food categories from WordNet 3.0, read by [`crate::similar::category`]
//! (re-exported here): which objects a cook would swap (the same category
//! and subcategory: cheddar for mozzarella, never cheese for potato), and
//! which dish is of which kind (a frittata is an omelet, a muffin a bread).

use crate::similar::category::forms;
pub use crate::similar::category::{Entry, of, table};
use std::sync::OnceLock;

/// Categories too wide to swap within: a flavorer may be salt, vanilla or
/// garlic, a dish anything.
const GENERIC: &[&str] = &["flavorer", "food", "foodstuff", "dish"];

/// Whether a food is the base a dish is made of (flour, water): a batter
/// without its flour or a whipped coffee without its water is a unit
/// claiming what its inputs cannot give, so a donor's base is kept even
/// when the recipe does not name it.
pub fn base(label: &str) -> bool {
    of(label).is_some_and(|e| matches!(e.category.as_str(), "flour" | "water"))
}

/// The part a food plays where a dish combines its ingredients, from its
/// category: pieces (fruit, vegetables, meat, fish, cheese, eggs),
/// liquids, fats, dry goods, or seasonings. An ingredient with no food of
/// its own category in the dish joins beside one of its part: wine where
/// the rice meets its water, beef where the garlic meets the oil, not
/// beside whatever food the word model puts nearest.
pub fn part(label: &str) -> Option<&'static str> {
    Some(match of(label)?.category.as_str() {
        "edible_fruit" | "vegetable" | "legume" | "meat" | "poultry" | "seafood" | "fish"
        | "edible_nut" | "cheese" | "egg" => "pieces",
        "milk" | "cream" | "water" | "juice" | "beverage" | "wine" | "alcohol" | "liquor"
        | "beer" | "soup" | "tea" | "coffee" | "soft_drink" | "yogurt" | "dairy_product" => {
            "liquid"
        }
        "vegetable_oil" | "butter" | "fat" => "fat",
        "flour" | "starch" | "grain" | "sweetening" | "leaven" | "chocolate" => "dry",
        "sauce" | "condiment" | "flavorer" | "herb" | "dressing" | "spice" | "salt" => "seasoning",
        _ => return None,
    })
}

/// Whether a food is milk, cream or another dairy product (not cheese).
pub fn dairy(label: &str) -> bool {
    of(label).is_some_and(|e| {
        matches!(e.category.as_str(), "milk" | "cream" | "yogurt")
            || (e.category != "cheese" && e.kinds.iter().any(|k| k == "dairy product"))
    })
}

/// Whether a food is one a cook cooks in the dish rather than stirs in
/// raw: meat, poultry, fish, seafood, an egg, a broth or wine (rice
/// cooked in the bouillon, not bouillon poured over cooked rice).
pub fn needs_cooking(label: &str) -> bool {
    of(label).is_some_and(|e| {
        matches!(
            e.category.as_str(),
            "meat" | "poultry" | "seafood" | "fish" | "egg" | "soup" | "wine"
        )
    })
}

/// Whether a food is one a cook never purées with a soup's vegetables: a
/// piece to bite (meat, poultry, fish, seafood, egg, noodles, pasta) or
/// whipped cream, whose point is its air. Such a food joins the pot after
/// the blender, not the blender jar.
pub fn kept_out_of_the_blender(label: &str) -> bool {
    label.starts_with("whipped ")
        || of(label).is_some_and(|e| {
            matches!(
                e.category.as_str(),
                "meat" | "poultry" | "seafood" | "fish" | "egg" | "noodle" | "pasta"
            )
        })
}

/// Whether a requested state is a cut a knife makes (`chopped`, `seeded`,
/// `diced`): said of produce, never of a ground seasoning.
pub fn cut_state(state: &str) -> bool {
    let s = state.trim().to_lowercase();
    [
        "chop", "dice", "slice", "seed", "core", "cube", "julienne", "strip", "halve", "quarter",
        "wedge", "ring", "cut",
    ]
    .iter()
    .any(|c| s.starts_with(c))
}

/// The category of a label as written in the answer: `category/sub`, or
/// `unknown`.
pub fn describe(label: &str) -> String {
    match of(label) {
        Some(e) if e.sub.is_empty() => e.category.replace('_', " "),
        Some(e) => format!("{}/{}", e.category.replace('_', " "), e.sub),
        None => "unknown".into(),
    }
}

/// Whether a cook would use `a` in place of `b` (or the other way): the same
/// category and subcategory, and not a generic one. Why not, otherwise.
pub fn swappable(a: &str, b: &str) -> Result<(), String> {
    // A FOON label WordNet does not know as a whole that starts with the
    // other's word is a form of it (`egg white and yolk` for `egg`).
    let whole = |l: &str| {
        let l = l.trim().to_lowercase();
        forms(&l).iter().any(|f| table().contains_key(f))
    };
    let first = |l: &str| l.split_whitespace().next().map(str::to_lowercase);
    for (x, y) in [(a, b), (b, a)] {
        if !whole(y)
            && y.split_whitespace().count() > 1
            && first(y).as_deref() == Some(&x.trim().to_lowercase())
        {
            return Ok(());
        }
    }
    let (Some(x), Some(y)) = (of(a), of(b)) else {
        return Err(format!(
            "WordNet gives no food category for '{}'",
            if of(a).is_none() { a } else { b }
        ));
    };
    if x.name == y.name {
        return Ok(());
    }
    if GENERIC.contains(&x.category.as_str()) {
        return Err(format!("'{a}' is a {} with no narrower kind", x.category));
    }
    // Brown sugar for sugar: one is filed right under the other.
    let nested = x.sub == y.name || y.sub == x.name;
    if x.category != y.category || (x.sub != y.sub && !nested) {
        return Err(format!(
            "'{a}' is {}, '{b}' is {}",
            describe(a),
            describe(b)
        ));
    }
    // A root is boiled, mashed or roasted, a fruit-vegetable eaten raw or
    // stewed: a tomato boiled for a potato salad is no potato, though
    // WordNet files both as solanaceous vegetables.
    let root = |e: &Entry| e.kinds.iter().any(|k| k == "root vegetable");
    if x.category == "vegetable" && root(x) != root(y) {
        let (r, other) = if root(x) { (a, b) } else { (b, a) };
        return Err(format!("'{r}' is a root vegetable, '{other}' is not"));
    }
    if crate::approx::own_grain::different_grains(x, y) {
        return Err(format!("'{a}' and '{b}' are different grains"));
    }
    Ok(())
}

/// Whether a dish label is of a dish type by WordNet: the type's name is
/// the dish's (or its head noun's) own or one of its kinds.
pub fn of_kind(dish: &str, dish_type: &str) -> bool {
    let Some(t) = of(dish_type) else {
        return false;
    };
    let hit = |e: &Entry| e.name == t.name || e.kinds.contains(&t.name);
    // The label's own entry when WordNet has one (a spring roll is no
    // bread roll), else its head noun's.
    of(dish).is_some_and(hit)
}

/// The kind a dish's name says it is when that is a kind of the type other
/// than the type itself, with kinds of its own filed under it: the
/// chocolate chip cookie is a cookie (a kind of cake in WordNet, as the
/// pancake is), where an apple cake is a cake and a brownie goes by its
/// own name. A cook asking for a cake does not take a cookie.
pub fn other_kind(dish: &str, dish_type: &str) -> Option<&'static str> {
    let t = of(dish_type)?;
    let head = dish.split_whitespace().last()?;
    let h = of(head)?;
    let has_kinds = kind_names().contains(h.name.as_str());
    (h.name != t.name && h.kinds.contains(&t.name) && has_kinds).then_some(h.name.as_str())
}

/// Every name some entry of the table is filed under.
fn kind_names() -> &'static rustc_hash::FxHashSet<&'static str> {
    static K: OnceLock<rustc_hash::FxHashSet<&'static str>> = OnceLock::new();
    K.get_or_init(|| {
        table()
            .values()
            .flat_map(|e| e.kinds.iter().map(String::as_str))
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cook_swaps_within_a_kind_only() {
        assert!(swappable("cheddar cheese", "mozzarella").is_ok());
        assert!(swappable("brown sugar", "sugar").is_ok());
        assert!(swappable("cheese", "potato").is_err());
        assert!(swappable("vanilla", "lemon").is_err());
        assert!(swappable("salt", "sugar").is_err());
        assert!(swappable("baking powder", "onion powder").is_err());
        assert!(swappable("pepper", "sweet pepper").is_err());
        assert!(swappable("tomatoes", "tomato").is_ok());
        assert!(swappable("tomato", "potato").is_err());
        assert!(swappable("carrot", "sweet potato").is_ok());
    }

    #[test]
    fn a_frittata_is_an_omelette_and_toast_a_bread() {
        assert!(of_kind("frittata", "omelette"));
        assert!(of_kind("bread toast", "bread"));
        assert!(of_kind("dalgona coffee", "drinks"));
        assert!(!of_kind("potato salad", "omelette"));
        assert!(!of_kind("apple cake", "soup"));
    }

    #[test]
    fn a_cookie_is_another_kind_of_cake_and_a_brownie_is_not() {
        assert_eq!(other_kind("chocolate chip cookie", "cake"), Some("cookie"));
        assert_eq!(
            other_kind("cranberry-walnut pancake", "cake"),
            Some("pancake")
        );
        assert_eq!(other_kind("apple cake", "cake"), None);
        assert_eq!(other_kind("brownie", "cake"), None);
        assert_eq!(other_kind("potato soup", "soup"), None);
    }

    #[test]
    fn noodles_seafood_and_whipped_cream_stay_out_of_the_blender() {
        assert!(kept_out_of_the_blender("noodle"));
        assert!(kept_out_of_the_blender("clam"));
        assert!(kept_out_of_the_blender("rib"));
        assert!(kept_out_of_the_blender("whipped cream"));
        assert!(!kept_out_of_the_blender("leek"));
        assert!(!kept_out_of_the_blender("cream"));
        assert!(!kept_out_of_the_blender("broth"));
    }
}
