//! The drink a tree ends in, blended: a tree whose last unit is a blend or
//! a pulse that gives the blender back as it took it, holding the drink's
//! ingredients side by side, never makes the drink (cases 09, 15 and 21
//! judged at `d5319c8`). That unit is written as the FOON writes its
//! blends, `blender {banana, milk}` → `blender {smoothie}` with the
//! smoothie in it, made of the contents; the goal is now that blender, and
//! the repair records the goal so rewritten and says so. The product is
//! named by the FOON: the one product of its blends that WordNet's food
//! categories call a beverage (`smoothie`), never a name the repair makes
//! up; the word vectors, asked instead, pick `protein shake` or `egg
//! mixture`. Only blenders: a bowl's mix is a salad or a batter.

use crate::check::repair::{Fix, RepairContext};
use crate::check::repair_noop::changes_nothing;
use crate::check::spelling::object_key;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use crate::similar::category;
use crate::util::intern::normalize;

/// WordNet's category of a drink.
const BEVERAGE: &str = "beverage";

/// The word of a vessel the drink is blended in: the FOON writes its
/// drinks' blends in a `blender cup` or `blender jar`; a bowl's mix is a
/// salad or a batter, not a drink, and is left alone.
const BLENDER: &str = "blender";

/// Whether a label names a blender (`blender`, `blender cup`).
pub(crate) fn is_blender(label: &str) -> bool {
    normalize(label).split(' ').any(|w| w == BLENDER)
}

/// Whether the FOON's units of `motion` make products (a blend), or the
/// FOON has none (a `pulse`: the lab's word for a short blend, which the
/// FOON never writes), so that nothing says what it does to the blender.
pub(crate) fn blends(motion: &str, rc: RepairContext) -> bool {
    let f = rc.foon;
    rc.cx.model.makes_products(motion)
        || !f
            .unit_ids()
            .any(|u| normalize(f.motion_name(u)) == normalize(motion))
}

/// A product of the FOON's blends: made of at least two contents, held by
/// a blender of the same unit that holds it alone.
fn foon_products(rc: RepairContext) -> Vec<ObjectSpec> {
    let f = rc.foon;
    let mut out: Vec<ObjectSpec> = Vec::new();
    for u in f.unit_ids() {
        if !rc.cx.model.makes_products(f.motion_name(u)) {
            continue;
        }
        let outs: Vec<ObjectSpec> = f
            .outputs(u)
            .iter()
            .map(|&o| f.object(o).to_spec(&f.names))
            .collect();
        for p in &outs {
            let held_alone = outs.iter().any(|v| {
                is_blender(&v.label)
                    && v.ingredients.len() == 1
                    && normalize(&v.ingredients[0]) == normalize(&p.label)
            });
            if p.ingredients.len() >= 2 && held_alone && !out.iter().any(|q| q.label == p.label) {
                out.push(p.clone());
            }
        }
    }
    out
}

/// Whether WordNet files a label among the beverages.
fn is_beverage(label: &str) -> bool {
    category::of(label)
        .is_some_and(|e| e.category == BEVERAGE || e.kinds.iter().any(|k| k == BEVERAGE))
}

/// The one product of the FOON's blends that is a beverage; `None` where
/// none is or more than one is (the name would be a guess).
fn the_drink(rc: RepairContext) -> Option<ObjectSpec> {
    let mut drinks = foon_products(rc)
        .into_iter()
        .filter(|p| is_beverage(&p.label));
    let first = drinks.next()?;
    drinks
        .all(|p| normalize(&p.label) == normalize(&first.label))
        .then_some(first)
}

/// Writes the tree's last unit, a blend that changes nothing whose output
/// is the goal, a vessel holding two or more foods, as making the drink;
/// only when the tree checked so has no more faults and stays executable.
/// `c` is the check of `t`, kept current; `renamed` records the goal as
/// rewritten, so that the goal the tree means is kept.
pub fn blend_the_drink(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let Some(k) = t.units.len().checked_sub(1) else {
        return;
    };
    let Some(goal) = c.goal.clone() else {
        return;
    };
    let u = &t.units[k];
    if !blends(&motion_of(u), rc)
        || !changes_nothing(u)
        || goal.ingredients.len() < 2
        || !is_blender(&goal.label)
    {
        return;
    }
    let old = object_key(&goal);
    if !u.output_nodes.iter().any(|o| object_key(o) == old) {
        return;
    }
    let Some(named) = the_drink(rc) else {
        return;
    };
    let product = ObjectSpec {
        label: named.label.clone(),
        states: named.states.clone(),
        ingredients: goal.ingredients.clone(),
        container: Some(goal.label.clone()),
    };
    let blended = ObjectSpec {
        ingredients: vec![product.label.clone()],
        ..goal.clone()
    };
    // The FOON's states of its product first; a tree whose checker finds
    // them a change the motion never makes gets the product plain.
    let plain = ObjectSpec {
        states: Vec::new(),
        ..product.clone()
    };
    for product in [product, plain] {
        let mut next = t.clone();
        let outs = &mut next.units[k].output_nodes;
        outs.retain(|o| object_key(o) != old);
        outs.insert(0, blended.clone());
        outs.push(product.clone());
        let d = check(&next, rc.cx);
        let kept = |_: &ObjectSpec, b: &ObjectSpec| object_key(b) == object_key(&blended);
        if !d.no_worse_than(c, kept) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "wrote the output {} {{{}}} as {} {{{}}} with the {} in it, made of its contents, as the FOON's units of {} write their product (the FOON's one blended beverage, made there of {}): the goal is rewritten to the blended drink, {} {{{}}}",
                goal.label,
                goal.ingredients.join(", "),
                blended.label,
                product.label,
                product.label,
                t.units[k].motion_node,
                named.ingredients.join(", "),
                blended.label,
                product.label
            ),
            reason: format!(
                "unit {} ({}), the last, gives back the {} as it took it: the drink is never blended",
                k + 1,
                t.units[k].motion_node,
                goal.label
            ),
        });
        renamed.push((goal, blended));
        *t = next;
        *c = d;
        return;
    }
}
