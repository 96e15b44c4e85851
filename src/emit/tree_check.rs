//! The answer of `foon check --tree`: for people (the verdicts, each fault
//! at its unit, what must be at hand, outputs nothing takes) and as JSON.

// Named short: a tree of huge objects is reported in lines of at most 80
// characters of each (the JSON carries the objects whole).
use crate::check::describe::brief as describe;
use crate::check::tree::{FaultKind, TreeCheck};
use crate::emit::readable;
use crate::load::{TreeFile, TreeForm};
use crate::model::object::ObjectSpec;
use serde::Serialize;
use std::fmt::Write;

/// A tree's form, by name: `unit-list`, `plain`, `ided`, `json`.
pub fn form_name(form: TreeForm) -> &'static str {
    match form {
        TreeForm::UnitList => "unit-list",
        TreeForm::Text(crate::format::Dialect::Plain) => "plain",
        TreeForm::Text(crate::format::Dialect::Ided) => "ided",
        TreeForm::Json => "json",
    }
}

/// `3 faults (1 flow, 2 conservation)`.
pub fn fault_summary(c: &TreeCheck) -> String {
    let kinds: Vec<String> = FaultKind::ALL
        .iter()
        .filter(|&&k| c.count(k) > 0)
        .map(|&k| format!("{} {}", c.count(k), k.name()))
        .collect();
    let n = readable::count(c.faults.len(), "fault");
    if kinds.is_empty() {
        n
    } else {
        format!("{n} ({})", kinds.join(", "))
    }
}

/// The check for people.
pub fn text(t: &TreeFile, c: &TreeCheck, kitchen: bool) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "tree: {} ({}, {})",
        readable::printable(&t.name),
        readable::count(t.units.len(), "unit"),
        form_name(t.form)
    );
    let goal = c.goal.as_ref().map_or("none".to_string(), describe);
    let _ = writeln!(out, "goal: {}", readable::printable(&goal));
    let _ = writeln!(
        out,
        "sound: {}",
        if c.sound() {
            "yes".to_string()
        } else {
            format!("no, {}", fault_summary(c))
        }
    );
    let _ = match c.why_not() {
        None => writeln!(out, "executable: yes"),
        Some(why) => writeln!(out, "executable: no: {}", readable::printable(&why)),
    };
    for f in &c.faults {
        let line = t.lines.get(f.unit).copied().unwrap_or(0);
        let _ = writeln!(
            out,
            "  unit {}/{} (line {line}) {}: {}",
            f.unit + 1,
            t.units.len(),
            f.kind.name(),
            readable::printable(&f.message)
        );
    }
    let _ = writeln!(
        out,
        "at hand ({}): {}",
        if kitchen {
            "neither in the kitchen nor made by a unit"
        } else {
            "the shopping list: made by no unit"
        },
        c.at_hand.len()
    );
    for o in &c.at_hand {
        let _ = writeln!(out, "  - {}", readable::printable(&describe(o)));
    }
    if !c.unused.is_empty() {
        let _ = writeln!(out, "outputs nothing takes: {}", c.unused.len());
        for (k, o) in &c.unused {
            let _ = writeln!(
                out,
                "  unit {}: {}",
                k + 1,
                readable::printable(&describe(o))
            );
        }
    }
    out
}

/// A fault as JSON.
#[derive(Serialize, Debug)]
pub struct FaultJson {
    /// The unit's index in the tree, from 0.
    pub unit: usize,
    /// The line the unit starts on.
    pub line: usize,
    /// `form`, `flow`, `transition` or `conservation`.
    pub kind: &'static str,
    /// What is wrong.
    pub message: String,
    /// The object concerned, when one is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub object: Option<ObjectSpec>,
    /// For a fault of conservation whose object an earlier fault of the
    /// unit carries: that fault's index in `faults` (the object is written
    /// once, not once per ingredient).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub object_of: Option<usize>,
}

/// The check as JSON.
#[derive(Serialize, Debug)]
pub struct TreeCheckJson {
    /// The tree's file.
    pub tree: String,
    /// Its form.
    pub form: &'static str,
    /// How many units it has.
    pub units: usize,
    /// The goal, or `null`.
    pub goal: Option<ObjectSpec>,
    /// No faults.
    pub sound: bool,
    /// The simulation runs and no fault of form, flow or conservation
    /// remains.
    pub executable: bool,
    /// Why not, when not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
    /// Every fault, unit by unit.
    pub faults: Vec<FaultJson>,
    /// What must be at hand.
    pub at_hand: Vec<ObjectSpec>,
    /// Outputs nothing takes, with their unit's index.
    pub unused: Vec<UnusedJson>,
}

/// An output nothing takes.
#[derive(Serialize, Debug)]
pub struct UnusedJson {
    /// The unit's index, from 0.
    pub unit: usize,
    /// The output.
    pub object: ObjectSpec,
}

/// The check as JSON.
pub fn json(t: &TreeFile, c: &TreeCheck) -> TreeCheckJson {
    TreeCheckJson {
        tree: t.name.clone(),
        form: form_name(t.form),
        units: t.units.len(),
        goal: c.goal.clone(),
        sound: c.sound(),
        executable: c.executable(),
        why: c.why_not(),
        faults: {
            let mut carried = rustc_hash::FxHashMap::default();
            c.faults
                .iter()
                .enumerate()
                .map(|(i, f)| {
                    let at = f.place().map(|p| (f.unit, p));
                    let object_of = match (&f.object, at) {
                        (Some(_), Some(at)) => {
                            carried.insert(at, i);
                            None
                        }
                        (None, Some(at)) => carried.get(&at).copied(),
                        _ => None,
                    };
                    FaultJson {
                        unit: f.unit,
                        line: t.lines.get(f.unit).copied().unwrap_or(0),
                        kind: f.kind.name(),
                        message: f.message.clone(),
                        object: f.object.clone(),
                        object_of,
                    }
                })
                .collect()
        },
        at_hand: c.at_hand.clone(),
        unused: c
            .unused
            .iter()
            .map(|(k, o)| UnusedJson {
                unit: *k,
                object: o.clone(),
            })
            .collect(),
    }
}

/// The fixes of a repair for people, one a line.
pub fn fixes_text(r: &crate::check::repair::Repair) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "repairs: {}", r.fixes.len());
    for f in &r.fixes {
        let _ = writeln!(
            out,
            "  unit {} ({}) {}: {}, because {}",
            f.unit + 1,
            if f.line == 0 {
                "added".to_string()
            } else {
                format!("line {}", f.line)
            },
            f.kind.name(),
            readable::printable(&f.fix),
            readable::printable(&f.reason)
        );
    }
    out
}

/// A fix as JSON.
#[derive(Serialize, Debug)]
pub struct FixJson {
    /// The unit's index in the tree as it was when fixed, from 0.
    pub unit: usize,
    /// The line it was read from; 0 for a unit the repair added.
    pub line: usize,
    /// The kind of fault fixed.
    pub kind: &'static str,
    /// What was done.
    pub fix: String,
    /// The fault it fixed.
    pub reason: String,
}

/// A repair as JSON: the check of the tree as read, its fixes, the check
/// of the repaired tree and where it was written.
#[derive(Serialize, Debug)]
pub struct RepairJson {
    /// The check of the tree as read.
    #[serde(flatten)]
    pub before: TreeCheckJson,
    /// Every fix, in the order made.
    pub fixes: Vec<FixJson>,
    /// The check of the repaired tree.
    pub repaired: TreeCheckJson,
    /// Where the repaired tree was written.
    pub output: String,
    /// The repaired tree's goal is another object than the tree's as read
    /// (a fix dropped or moved the unit that made it).
    pub goal_changed: bool,
}

/// The line saying the goal changed in a repair, when it did.
pub fn goal_changed_text(r: &crate::check::repair::Repair) -> Option<String> {
    r.goal_changed().then(|| {
        let name = |g: &Option<ObjectSpec>| {
            g.as_ref()
                .map_or("none".to_string(), crate::check::describe::brief)
        };
        format!(
            "goal changed: the tree as read makes {} last, the repaired tree {}: not a repair of the same dish (give --goal to name it)\n",
            readable::printable(&name(&r.before.goal)),
            readable::printable(&name(&r.check.goal))
        )
    })
}

/// The repair as JSON.
pub fn repair_json(t: &TreeFile, r: &crate::check::repair::Repair, output: &str) -> RepairJson {
    RepairJson {
        before: json(t, &r.before),
        fixes: r
            .fixes
            .iter()
            .map(|f| FixJson {
                unit: f.unit,
                line: f.line,
                kind: f.kind.name(),
                fix: f.fix.clone(),
                reason: f.reason.clone(),
            })
            .collect(),
        repaired: json(&r.tree, &r.check),
        output: output.to_string(),
        goal_changed: r.goal_changed(),
    }
}
