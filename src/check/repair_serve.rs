//! A serving pour whose glass holds the raw ingredients, which no input
//! brings, when an earlier unit turned them into one product in its
//! container (a blend: the blender with the milkshake): the pour takes that
//! container and the glass holds the product, as the FOON serves a drink.
//! Adding the raw ingredients as inputs instead would serve them unblended.

use crate::check::describe::brief as describe;
use crate::check::spelling::{object_key, phrase_key};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashSet;

/// Unit `k`'s output `output` holds `appearing`, which no input of `k`
/// holds: wire the product of the latest earlier unit that made them into
/// one product in a container, when there is one; `None` otherwise.
pub(crate) fn pour_the_product(
    t: &mut TreeFile,
    k: usize,
    output: usize,
    appearing: &[String],
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) -> Option<String> {
    let out = t.units.get(k)?.output_nodes.get(output)?.clone();
    let gone: FxHashSet<String> = appearing.iter().map(|s| phrase_key(s)).collect();
    // Only when none of the glass's contents comes in: a glass some of
    // whose contents an input brings is topped up, not served.
    if out.ingredients.is_empty()
        || out
            .ingredients
            .iter()
            .any(|i| !gone.contains(&phrase_key(i)))
    {
        return None;
    }
    let (j, made) = (0..k)
        .rev()
        .find_map(|j| product_of(t, j, &gone).map(|c| (j, c)))?;
    // The container must still hold the product when the pour runs.
    let key = object_key(&made);
    if t.units[j + 1..k]
        .iter()
        .any(|u| u.input_nodes.iter().any(|x| object_key(x) == key))
    {
        return None;
    }
    let served = ObjectSpec {
        ingredients: made.ingredients.clone(),
        ..out.clone()
    };
    let old = object_key(&out);
    for u in &mut t.units[k..] {
        for x in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            if object_key(x) == old {
                *x = served.clone();
            }
        }
    }
    // The raw ingredients the pour also wrote in the glass go with them.
    let glass = phrase_key(&out.label);
    let u = &mut t.units[k];
    u.output_nodes.retain(|o| {
        !(gone.contains(&phrase_key(&o.label))
            && o.container.as_deref().map(phrase_key) == Some(glass.clone()))
    });
    u.input_nodes.push(made.clone());
    renamed.push((out.clone(), served.clone()));
    Some(format!(
        "took {} from unit {} and wrote {} as {}: unit {} made these into {}, and the pour serves that",
        describe(&made),
        j + 1,
        describe(&out),
        describe(&served),
        j + 1,
        made.ingredients[0]
    ))
}

/// Unit `j`'s output container holding one product not among `gone`, where
/// an input container of the same label held all of `gone`.
fn product_of(t: &TreeFile, j: usize, gone: &FxHashSet<String>) -> Option<ObjectSpec> {
    let u = &t.units[j];
    u.output_nodes
        .iter()
        .find(|c| {
            c.ingredients.len() == 1
                && !gone.contains(&phrase_key(&c.ingredients[0]))
                && u.input_nodes.iter().any(|i| {
                    phrase_key(&i.label) == phrase_key(&c.label) && {
                        let held: FxHashSet<String> =
                            i.ingredients.iter().map(|s| phrase_key(s)).collect();
                        gone.iter().all(|g| held.contains(g))
                    }
                })
        })
        .cloned()
}
