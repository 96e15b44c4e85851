//! A tree's faults as instructions a language model can act on: one line
//! per fault naming the unit, what is wrong, what to do, and the FOON unit
//! that does it so (`check --tree … --format feedback`, and `feedback` in
//! the JSON).

// Objects are named short everywhere here: a unit of thousands of faults
// has a line each, and every line quotes at most 80 characters of an input.
use crate::check::describe::{brief, brief as describe};
use crate::check::feedback::{Action, Advice};
use crate::check::transitions::Implausible;
use crate::check::tree::{Detail, Fault, TreeCheck};
use crate::error::excerpt as cut;
use crate::format::unit_list::ListedUnit;
use serde::Serialize;

/// One instruction, as JSON.
#[derive(Serialize, Debug)]
pub struct FeedbackJson {
    /// The unit's index, from 0.
    pub unit: usize,
    /// The fault's kind.
    pub kind: &'static str,
    /// The instruction.
    pub instruction: String,
    /// The FOON unit that does it so (`file:line`), if one was found.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub example: Option<String>,
}

/// The fault's message without its leading `unit N (motion): `.
fn bare(f: &Fault) -> &str {
    match f.message.split_once("): ") {
        Some((head, rest)) if head.starts_with("unit ") => rest,
        _ => &f.message,
    }
}

fn wrong(units: &[ListedUnit], f: &Fault) -> String {
    let u = &units[f.unit];
    match &f.detail {
        Detail::Appears { ingredient, output } => format!(
            "{} appears in the output {} but no input holds it",
            cut(ingredient),
            cut(u.output_nodes.get(*output).map_or("", |o| o.label.as_str()))
        ),
        Detail::Vanishes { ingredient, input } => format!(
            "{} in the input {} is in no output",
            cut(ingredient),
            cut(u.input_nodes.get(*input).map_or("", |o| o.label.as_str()))
        ),
        Detail::Later { input, maker } if *maker != f.unit => format!(
            "it needs {}, which only unit {} makes, later",
            brief(input),
            maker + 1
        ),
        Detail::Unneeded => "nothing later takes what it makes, and it is not the goal".into(),
        Detail::Repeat(j) => format!("it repeats unit {}", j + 1),
        Detail::Change(Implausible::State { state, .. }) => format!(
            "{} becomes `{}`, which `{}` never makes in the FOON",
            f.object.as_ref().map_or(String::new(), brief),
            cut(state),
            cut(&u.motion_node)
        ),
        Detail::Change(Implausible::NoTool { tool, taking, of }) => format!(
            "it takes no {}, which {taking} of the FOON's {of} `{}` units take",
            cut(tool),
            cut(&u.motion_node)
        ),
        _ => bare(f).to_string(),
    }
}

fn todo(units: &[ListedUnit], f: &Fault, a: &Action) -> String {
    let u = &units[f.unit];
    match a {
        Action::AddInput(o) => format!("add {} as an input", describe(o)),
        Action::KeepIn { ingredient, output } => format!(
            "add {} to the ingredients of output {} ({})",
            cut(ingredient),
            output + 1,
            // Named short: one such line for each ingredient of the output.
            u.output_nodes.get(*output).map_or(String::new(), brief)
        ),
        Action::AddOutput(o) => format!("add {} as an output", describe(o)),
        Action::MoveBefore(m) => format!("move unit {} before unit {}", m + 1, f.unit + 1),
        Action::WriteInput { input, object } => {
            format!("write input {} as {}", input + 1, describe(object))
        }
        Action::Rewrite { from, to } => {
            format!("write {} as {}", describe(from), describe(to))
        }
        Action::OnlyFormKeys => {
            "give each object of the unit only the keys label, states, ingredients and container"
                .into()
        }
        Action::RemoveUnit => "remove the unit".into(),
        Action::UseMotion(m) => format!("write the motion as `{}`", cut(m)),
        Action::AsTheFaultSays => match &f.detail {
            Detail::Change(Implausible::State { motion_gives, .. }) if !motion_gives.is_empty() => {
                format!(
                    "no motion of the FOON gives it that; `{}` gives {}",
                    cut(&u.motion_node),
                    motion_gives
                        .iter()
                        .map(|m| cut(m))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
            _ => "the FOON shows no one change that mends it".into(),
        },
    }
}

/// The instruction for one fault.
pub fn instruction(units: &[ListedUnit], c: &TreeCheck, a: &Advice) -> String {
    let f = &c.faults[a.fault];
    let u = &units[f.unit];
    let mut s = format!(
        "unit {} ({}): {}; {}",
        f.unit + 1,
        cut(&u.motion_node),
        wrong(units, f),
        todo(units, f, &a.action)
    );
    if let Some(at) = &a.example {
        s.push_str(&format!(", as {at} does"));
    }
    s
}

/// Every instruction, one a line; a sound tree gets one line saying so.
pub fn text(units: &[ListedUnit], c: &TreeCheck, advice: &[Advice]) -> String {
    if advice.is_empty() {
        return "the tree has no faults: nothing to change\n".into();
    }
    let mut out = String::new();
    for a in advice {
        out.push_str(&instruction(units, c, a));
        out.push('\n');
    }
    out
}

/// Every instruction, as JSON.
pub fn json(units: &[ListedUnit], c: &TreeCheck, advice: &[Advice]) -> Vec<FeedbackJson> {
    advice
        .iter()
        .map(|a| {
            let f = &c.faults[a.fault];
            FeedbackJson {
                unit: f.unit,
                kind: f.kind.name(),
                instruction: instruction(units, c, a),
                example: a.example.clone(),
            }
        })
        .collect()
}

/// A tree's check as JSON with its `feedback` list after the other keys.
#[derive(Serialize, Debug)]
pub struct CheckWithFeedback {
    /// The check.
    #[serde(flatten)]
    pub check: crate::emit::tree_check::TreeCheckJson,
    /// One instruction per fault.
    pub feedback: Vec<FeedbackJson>,
}
