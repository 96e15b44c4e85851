//! A transfer folded into another motion, written out: a cut that leaves
//! the apple in the blender, a blend that takes the banana from the board.
//! The FOON writes such a move as its own unit (a pick-and-place), and its
//! motions follow each other through it (`cut`, `pick-and-place`, `blend`)
//! where they do not directly. The work stays where the tree does it; only
//! the move becomes a step, as a cook does it.

use crate::check::describe::brief as describe;
use crate::check::repair::insert_unit;
use crate::check::spelling::{ObjectKey, object_key, phrase_key};
use crate::check::transitions::TransitionModel;
use crate::check::tree::motion_of;
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The FOON's motion for moving an object into a container.
const PLACE: &str = "pick-and-place";

/// Letters and digits only, lower case: `cuttingboard` and `cutting board`
/// are one place.
/// The last unit before `k` that makes the object of `key`, when the
/// FOON's motions allow a pick-and-place between it and unit `k`; with
/// the two units' motions.
fn made_before_with_place_between(
    t: &TreeFile,
    k: usize,
    key: &ObjectKey,
    model: &TransitionModel,
) -> Option<(usize, String, String)> {
    let j = (0..k).rev().find(|&j| {
        t.units[j]
            .output_nodes
            .iter()
            .any(|o| object_key(o) == *key)
    })?;
    let (mj, mk) = (motion_of(&t.units[j]), motion_of(&t.units[k]));
    (model.follows(&mj, PLACE) && model.follows(PLACE, &mk)).then_some((j, mj, mk))
}

fn squashed(s: &str) -> String {
    s.chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect()
}

/// Unit `k` takes `x` from an earlier unit whose motion it does not follow
/// in the FOON, and that unit moved `x` into a container (`apple (sliced;
/// in [blender])` from a cut of the apple in the bowl): that unit leaves
/// `x` where it was, and a pick-and-place after it moves it (and the
/// container's contents) on, when the FOON's motions follow each other so.
/// Says what it did, or `None`.
pub fn unfold_made_move(
    t: &mut TreeFile,
    k: usize,
    x: &ObjectSpec,
    model: &TransitionModel,
) -> Option<String> {
    let key = object_key(x);
    let (j, mj, mk) = made_before_with_place_between(t, k, &key, model)?;
    let uj = &t.units[j];
    let moved = uj
        .output_nodes
        .iter()
        .find(|o| object_key(o) == key)?
        .clone();
    let to = phrase_key(moved.container.as_deref()?);
    let label = phrase_key(&moved.label);
    let before = uj
        .input_nodes
        .iter()
        .find(|i| phrase_key(&i.label) == label)?;
    if before.container.as_deref().map(phrase_key).as_deref() == Some(to.as_str()) {
        return None;
    }
    let mut here = moved.clone();
    here.container = before.container.clone();
    let vessel = |o: &&ObjectSpec| phrase_key(&o.label) == to;
    let v_in: Vec<ObjectSpec> = uj.input_nodes.iter().filter(vessel).cloned().collect();
    let v_out: Vec<ObjectSpec> = uj.output_nodes.iter().filter(vessel).cloned().collect();
    let u = &mut t.units[j];
    u.input_nodes.retain(|i| phrase_key(&i.label) != to);
    u.output_nodes
        .retain(|o| phrase_key(&o.label) != to && object_key(o) != key);
    u.output_nodes.insert(0, here.clone());
    let place = ListedUnit {
        input_nodes: std::iter::once(here.clone()).chain(v_in).collect(),
        motion_node: PLACE.to_string(),
        output_nodes: v_out
            .into_iter()
            .chain(std::iter::once(moved.clone()))
            .collect(),
    };
    insert_unit(t, j + 1, place);
    Some(format!(
        "unit {} ({mj}) leaves {} where it works, and a new unit {} ({PLACE}) moves it into the {to}: the FOON moves it so between a `{mj}` and a `{mk}`",
        j + 1,
        describe(&here),
        j + 2
    ))
}

/// Unit `k`, of a motion that never moves things in the FOON, gives `out`
/// another container than the input of its label had (a blend taking the
/// banana from the board): a pick-and-place before it moves the object
/// into that container, and unit `k` takes it there. Says what it did, or
/// `None`.
pub fn unfold_folded_move(
    t: &mut TreeFile,
    k: usize,
    out: &ObjectSpec,
    model: &TransitionModel,
) -> Option<String> {
    let mk = motion_of(&t.units[k]);
    if !model.follows(PLACE, &mk) {
        return None;
    }
    let to = out.container.clone()?;
    let to_key = phrase_key(&to);
    let label = phrase_key(&out.label);
    let u = &t.units[k];
    let i = u.input_nodes.iter().position(|i| {
        phrase_key(&i.label) == label
            && i.container.as_deref().map(phrase_key).as_deref() != Some(to_key.as_str())
    })?;
    let before = u.input_nodes[i].clone();
    let mut there = before.clone();
    there.container = Some(to.clone());
    let v = u
        .input_nodes
        .iter()
        .position(|x| phrase_key(&x.label) == to_key);
    let mut outs = vec![there.clone()];
    let mut ins = vec![before.clone()];
    if let Some(v) = v {
        let vin = u.input_nodes[v].clone();
        let mut vout = vin.clone();
        if !vout.ingredients.iter().any(|g| phrase_key(g) == label) {
            vout.ingredients.push(before.label.clone());
        }
        // An empty vessel is no longer empty once it holds something.
        vout.states.retain(|s| phrase_key(s) != phrase_key("empty"));
        ins.push(vin);
        outs.insert(0, vout.clone());
        t.units[k].input_nodes[v] = vout;
    }
    t.units[k].input_nodes[i] = there.clone();
    insert_unit(
        t,
        k,
        ListedUnit {
            input_nodes: ins,
            motion_node: PLACE.to_string(),
            output_nodes: outs,
        },
    );
    Some(format!(
        "a new unit {} ({PLACE}) moves {} into the {to} before unit {} ({mk}), which the FOON never moves things with; unit {} takes it there",
        k + 1,
        describe(&before),
        k + 2,
        k + 2
    ))
}

/// Unit `k`, of a motion that never puts ingredients into anything in the
/// FOON, fills the vessel `out` (a slice whose banana comes out in the
/// blender): the unit does its work where the object was (the banana
/// sliced in its bowl), and a new pick-and-place after it puts it into the
/// vessel, with the vessel and what the unit took from inside it. Says
/// what it did, or `None`.
pub fn unfold_folded_fill(
    t: &mut TreeFile,
    k: usize,
    out: &ObjectSpec,
    model: &TransitionModel,
) -> Option<String> {
    let mk = motion_of(&t.units[k]);
    if !model.follows(&mk, PLACE) {
        return None;
    }
    let v = phrase_key(&out.label);
    let v_key = object_key(out);
    let u = &t.units[k];
    let inside =
        |o: &ObjectSpec| o.container.as_deref().map(phrase_key).as_deref() == Some(v.as_str());
    // The objects the unit put into the vessel, each with the input of its
    // label that was elsewhere.
    let mut moved: Vec<(ObjectSpec, ObjectSpec)> = Vec::new();
    for o in u.output_nodes.iter().filter(|o| inside(o)) {
        let label = phrase_key(&o.label);
        if let Some(i) = u
            .input_nodes
            .iter()
            .find(|i| phrase_key(&i.label) == label && !inside(i))
        {
            let mut here = o.clone();
            here.container = i.container.clone();
            moved.push((here, o.clone()));
        }
    }
    if moved.is_empty() {
        return None;
    }
    let vessel_in: Vec<ObjectSpec> = u
        .input_nodes
        .iter()
        .filter(|i| phrase_key(&i.label) == v || inside(i))
        .cloned()
        .collect();
    let vessel_out: Vec<ObjectSpec> = u
        .output_nodes
        .iter()
        .filter(|o| object_key(o) == v_key)
        .cloned()
        .collect();
    let u = &mut t.units[k];
    u.input_nodes
        .retain(|i| phrase_key(&i.label) != v && !inside(i));
    u.output_nodes
        .retain(|o| object_key(o) != v_key && !inside(o));
    u.output_nodes.extend(moved.iter().map(|(h, _)| h.clone()));
    let place = ListedUnit {
        input_nodes: vessel_in
            .into_iter()
            .chain(moved.iter().map(|(h, _)| h.clone()))
            .collect(),
        motion_node: PLACE.to_string(),
        output_nodes: vessel_out
            .into_iter()
            .chain(moved.iter().map(|(_, o)| o.clone()))
            .collect(),
    };
    insert_unit(t, k + 1, place);
    let names: Vec<String> = moved.iter().map(|(h, _)| describe(h)).collect();
    Some(format!(
        "unit {} ({mk}) leaves {} where it works, and a new unit {} ({PLACE}) puts it into the {}: the FOON's `{mk}` puts nothing into anything",
        k + 1,
        names.join(crate::util::words::OBJECT_SEP),
        k + 2,
        out.label
    ))
}

/// Unit `k` takes `x` from an earlier unit whose motion it does not follow
/// in the FOON, where the FOON moves such an object between the two with a
/// pick-and-place (a rinse, then a pick-and-place onto the cutting board,
/// then the peel): a new pick-and-place before unit `k` puts `x` where the
/// FOON's units of `k`'s motion work, and unit `k` works there. Says what
/// it did, or `None` (the object is there already, or the FOON shows no
/// such way).
pub fn bridge_with_place(
    t: &mut TreeFile,
    k: usize,
    x: &ObjectSpec,
    model: &TransitionModel,
) -> Option<String> {
    let key = object_key(x);
    let (_, mj, mk) = made_before_with_place_between(t, k, &key, model)?;
    if model.mostly_moves(&mk) || crate::check::repair_noop::changes_nothing(&t.units[k]) {
        return None;
    }
    let to = model.works_in(&mk)?.to_string();
    let to_key = phrase_key(&to);
    let from = x.container.as_deref().map(phrase_key);
    if from.as_deref() == Some(to_key.as_str()) || !x.ingredients.is_empty() {
        return None;
    }
    // Only an object the unit works on, not a vessel it fills.
    if t.units[k].input_nodes.iter().any(|i| {
        i.ingredients
            .iter()
            .any(|g| phrase_key(g) == phrase_key(&x.label))
    }) {
        return None;
    }
    // The tree's own spelling of the place, when it writes one.
    let to = t
        .units
        .iter()
        .flat_map(|u| u.input_nodes.iter().chain(u.output_nodes.iter()))
        .find(|o| phrase_key(&o.label) == to_key || squashed(&o.label) == squashed(&to))
        .map_or(to.clone(), |o| o.label.clone());
    let mut there = x.clone();
    there.container = Some(to.clone());
    let board = ObjectSpec {
        label: to.clone(),
        ..ObjectSpec::default()
    };
    let mut board_out = board.clone();
    board_out.ingredients.push(x.label.clone());
    let label = phrase_key(&x.label);
    // The unit's own outputs of the label stay where it works, and the
    // later units take them from there.
    let mut renamed = Vec::new();
    for o in &mut t.units[k].output_nodes {
        if phrase_key(&o.label) == label && o.container.as_deref().map(phrase_key) == from {
            let old = object_key(o);
            o.container = Some(to.clone());
            renamed.push((old, o.clone()));
        }
    }
    for i in &mut t.units[k].input_nodes {
        if object_key(i) == key {
            *i = there.clone();
        }
    }
    for v in &mut t.units[k + 1..] {
        for i in &mut v.input_nodes {
            if let Some((_, new)) = renamed.iter().find(|(old, _)| *old == object_key(i)) {
                *i = new.clone();
            }
        }
    }
    if let Some(why) = own_place_first(t, k, x, &there, &to, &renamed) {
        return Some(why);
    }
    insert_unit(
        t,
        k,
        ListedUnit {
            input_nodes: vec![x.clone(), board],
            motion_node: PLACE.to_string(),
            output_nodes: vec![board_out, there.clone()],
        },
    );
    Some(format!(
        "a new unit {} ({PLACE}) puts {} on the {to} before unit {} ({mk}), which works there: the FOON goes from a `{mj}` to a `{mk}` through a `{PLACE}`",
        k + 1,
        describe(x),
        k + 2
    ))
}

/// The tree itself places the object on `to` after unit `k` (the peel,
/// then the tree's pick-and-place of the peeled beet onto the board): that
/// placement moves before unit `k` and puts `x` there, and the units that
/// took what it placed take unit `k`'s output instead. A new placement
/// added here left the tree's own one a placement onto where the object
/// already was. `renamed` pairs unit `k`'s outputs of the label as they
/// were with what they are now, moved onto `to`. Says what it did, or
/// `None` when the tree places no such object there.
fn own_place_first(
    t: &mut TreeFile,
    k: usize,
    x: &ObjectSpec,
    there: &ObjectSpec,
    to: &str,
    renamed: &[(crate::check::spelling::ObjectKey, ObjectSpec)],
) -> Option<String> {
    let label = phrase_key(&x.label);
    let to_key = squashed(to);
    let (_, made) = renamed.first()?;
    let made_key = object_key(made);
    let p = (k + 1..t.units.len()).find(|&p| {
        let u = &t.units[p];
        motion_of(u) == PLACE
            && u.input_nodes
                .iter()
                .any(|i| phrase_key(&i.label) == label && object_key(i) == made_key)
            && u.output_nodes.iter().any(|o| {
                phrase_key(&o.label) == label
                    && o.container.as_deref().map(squashed).as_deref() == Some(to_key.as_str())
            })
    })?;
    let placed: Vec<_> = t.units[p]
        .output_nodes
        .iter()
        .filter(|o| phrase_key(&o.label) == label)
        .map(object_key)
        .collect();
    let u = &mut t.units[p];
    for i in &mut u.input_nodes {
        if phrase_key(&i.label) == label {
            *i = x.clone();
        }
    }
    for o in &mut u.output_nodes {
        if phrase_key(&o.label) == label {
            *o = there.clone();
        }
    }
    for v in &mut t.units[p + 1..] {
        for i in &mut v.input_nodes {
            if placed.contains(&object_key(i)) {
                *i = made.clone();
            }
        }
    }
    crate::check::repair::move_unit(t, p, k);
    Some(format!(
        "unit {} ({PLACE}), the tree's own placement on the {to}, moves before unit {} ({}) and puts {} there, where unit {} works; the later units take {} from unit {}",
        p + 1,
        k + 1,
        t.units[k + 1].motion_node,
        describe(x),
        k + 2,
        describe(made),
        k + 2
    ))
}
