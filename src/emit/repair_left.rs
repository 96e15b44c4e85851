//! The faults a repair left, each with why it was left.

use crate::check::repair::Repair;
use crate::check::repair_left::{Unmended, why_left};
use serde::Serialize;

/// One fault left, as JSON.
#[derive(Serialize, Debug)]
pub struct LeftJson {
    /// The unit's index in the repaired tree, from 0.
    pub unit: usize,
    /// The fault's kind.
    pub kind: &'static str,
    /// The fault.
    pub message: String,
    /// Why the repair left it.
    pub why: String,
}

/// Why, in words.
pub fn why(u: Unmended) -> &'static str {
    match u {
        Unmended::ChangeKept => {
            "the FOON does not make this change; the repair does not rewrite the states or motions a tree writes, which would change what the recipe does"
        }
        Unmended::SuccessionKept => {
            "the FOON does not show these motions one after the other; the repair keeps the order of the recipe's steps"
        }
        Unmended::MotionNotPlaced => {
            "no motion of the FOON makes every change of this unit (or several do alike, or the unit changes nothing): the motion is left as written rather than renamed by its likeness to another"
        }
        Unmended::NoFix => "no fix the repair has removes it",
    }
}

/// The faults left, one a line, or nothing when none is.
pub fn text(r: &Repair) -> String {
    let mut out = String::new();
    let n = r.check.faults.len() + r.in_skin.len();
    if n == 0 {
        return out;
    }
    out.push_str(&format!("left by the repair: {n}\n"));
    for f in &r.check.faults {
        out.push_str(&format!(
            "  unit {}: {}: {}\n",
            f.unit + 1,
            f.kind.name(),
            why(why_left(f))
        ));
    }
    for s in &r.in_skin {
        out.push_str(&format!(
            "  unit {}: state: {}: {}\n",
            s.unit + 1,
            s.message,
            s.why
        ));
    }
    out
}

/// The faults left, as JSON: the checker's, then the fruits left in their
/// skin (kind `state`).
pub fn json(r: &Repair) -> Vec<LeftJson> {
    let faults = r.check.faults.iter().map(|f| LeftJson {
        unit: f.unit,
        kind: f.kind.name(),
        message: f.message.clone(),
        why: why(why_left(f)).to_string(),
    });
    let skins = r.in_skin.iter().map(|s| LeftJson {
        unit: s.unit,
        kind: "state",
        message: s.message.clone(),
        why: s.why.clone(),
    });
    faults.chain(skins).collect()
}

/// A repair as JSON with the faults it left, after the other keys.
#[derive(Serialize, Debug)]
pub struct RepairWithLeft {
    /// The repair.
    #[serde(flatten)]
    pub repair: crate::emit::tree_check::RepairJson,
    /// The faults left, with why.
    pub left: Vec<LeftJson>,
}
