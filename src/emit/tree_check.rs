//! The answer of `foon check --tree`: for people (the verdicts, each fault
//! at its unit, what must be at hand, outputs nothing takes) and as JSON.

use crate::check::describe::describe;
use crate::check::tree::{FaultKind, TreeCheck};
use crate::emit::human;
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
    let n = human::count(c.faults.len(), "fault");
    if kinds.is_empty() {
        n
    } else {
        format!("{n} ({})", kinds.join(", "))
    }
}

/// Why the simulation or the faults say the tree cannot run, in one line.
pub fn why_not_executable(c: &TreeCheck) -> Option<String> {
    if c.executable() {
        return None;
    }
    if let crate::model::tree::Verdict::Blocked(b) = &c.verdict {
        return Some(crate::emit::why_not::blocked(&c.problem, b));
    }
    let blocking: Vec<&str> = c
        .faults
        .iter()
        .filter(|f| f.kind != FaultKind::Transition)
        .map(|f| f.kind.name())
        .collect();
    Some(format!(
        "the simulation runs, but {} of form, flow or conservation remain",
        human::count(blocking.len(), "fault")
    ))
}

/// The check for people.
pub fn text(t: &TreeFile, c: &TreeCheck, kitchen: bool) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "tree: {} ({}, {})",
        human::printable(&t.name),
        human::count(t.units.len(), "unit"),
        form_name(t.form)
    );
    let goal = c.goal.as_ref().map_or("none".to_string(), describe);
    let _ = writeln!(out, "goal: {}", human::printable(&goal));
    let _ = writeln!(
        out,
        "sound: {}",
        if c.sound() {
            "yes".to_string()
        } else {
            format!("no, {}", fault_summary(c))
        }
    );
    let _ = match why_not_executable(c) {
        None => writeln!(out, "executable: yes"),
        Some(why) => writeln!(out, "executable: no: {}", human::printable(&why)),
    };
    for f in &c.faults {
        let line = t.lines.get(f.unit).copied().unwrap_or(0);
        let _ = writeln!(
            out,
            "  unit {}/{} (line {line}) {}: {}",
            f.unit + 1,
            t.units.len(),
            f.kind.name(),
            human::printable(&f.message)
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
        let _ = writeln!(out, "  - {}", human::printable(&describe(o)));
    }
    if !c.unused.is_empty() {
        let _ = writeln!(out, "outputs nothing takes: {}", c.unused.len());
        for (k, o) in &c.unused {
            let _ = writeln!(out, "  unit {}: {}", k + 1, human::printable(&describe(o)));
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
        why: why_not_executable(c),
        faults: c
            .faults
            .iter()
            .map(|f| FaultJson {
                unit: f.unit,
                line: t.lines.get(f.unit).copied().unwrap_or(0),
                kind: f.kind.name(),
                message: f.message.clone(),
                object: f.object.clone(),
            })
            .collect(),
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
