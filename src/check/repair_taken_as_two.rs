//! A food bought twice for one unit: the berry smoothie's blend takes
//! `creamyyogurt (creamy; contains {milk})` and `creamyyogurt (creamy; in
//! [bowl])`, one yogurt written as two objects (the judges of `a895b4f`,
//! case 20). The cook adds one yogurt: the one in its vessel, where the
//! tree has it, stays; the other goes.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;

/// In each unit taking two inputs of one label, both made by no earlier
/// unit, one in a vessel and the other in none, drops the one in none.
/// Each only when the tree checked after has no more faults, stays
/// executable when it was and keeps its goal. Each is a fix in `fixes`;
/// `c` is kept current.
pub fn take_one(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    for k in 0..t.units.len() {
        let made = |key: &_| {
            t.units[..k]
                .iter()
                .any(|u| u.output_nodes.iter().any(|o| &object_key(o) == key))
        };
        let ins = &t.units[k].input_nodes;
        let pair = ins.iter().enumerate().find_map(|(a, x)| {
            let l = phrase_key(&x.label);
            if x.container.is_some() || made(&object_key(x)) {
                return None;
            }
            ins.iter()
                .position(|y| {
                    phrase_key(&y.label) == l && y.container.is_some() && !made(&object_key(y))
                })
                .map(|b| (a, b))
        });
        let Some((a, b)) = pair else {
            continue;
        };
        let mut next = t.clone();
        let gone = next.units[k].input_nodes.remove(a);
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!("dropped {} from its inputs", describe(&gone)),
            reason: format!(
                "unit {} ({}) takes {} and {}, one food as two",
                k + 1,
                t.units[k].motion_node,
                describe(&gone),
                describe(&t.units[k].input_nodes[b])
            ),
        });
        *t = next;
        *c = d;
    }
}
