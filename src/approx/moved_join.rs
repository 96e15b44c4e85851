//! A food's join moved from one unit to another of the same vessel: the
//! vessel holds it from the new unit on, followed object by object (the
//! tree may hold other vessels of the same name, such as a second pot of
//! water, which must not gain it).

use crate::approx::adapt::{self, UnitSpec};
use crate::model::object::ObjectSpec;

/// Moves the bare food `x` from the inputs of unit `from` to those of unit
/// `to` (`to < from`), where `to` gives the vessel named `vessel`: that
/// vessel and each later one the tree makes of it, up to `from`, hold `x`.
pub fn move_earlier(units: &mut [UnitSpec], x: &ObjectSpec, from: usize, to: usize, vessel: &str) {
    units[from].inputs.retain(|o| o != x);
    units[to].inputs.push(x.clone());
    let hold = |o: &mut ObjectSpec| {
        if !o.ingredients.contains(&x.label) {
            o.ingredients.push(x.label.clone());
        }
    };
    let Some(mut cur) = units[to]
        .outputs
        .iter()
        .find(|o| o.label == vessel)
        .cloned()
    else {
        return;
    };
    for o in units[to].outputs.iter_mut().filter(|o| o.label == vessel) {
        hold(o);
    }
    for (k, u) in units.iter_mut().enumerate().take(from + 1).skip(to + 1) {
        let Some(i) = u.inputs.iter().position(|o| adapt::same(o, &cur)) else {
            continue;
        };
        hold(&mut u.inputs[i]);
        // The unit the food joined at gives it already.
        if k < from
            && let Some(next) = u.outputs.iter().position(|o| o.label == vessel)
        {
            cur = u.outputs[next].clone();
            hold(&mut u.outputs[next]);
        }
    }
}
