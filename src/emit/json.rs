//! JSON for other programs. A line of `foon experiment --json` and the
//! object printed by `foon search --format json` share their keys; the
//! search adds `"tree"`.

use crate::experiment::{Outcome, Row};
use crate::graph::UnitId;
use crate::object::ObjectSpec;
use crate::problem::Problem;
use crate::tree::Verdict;
use serde::Serialize;

#[derive(Serialize, Debug)]
pub struct RowJson {
    pub goal: String,
    pub goal_object: ObjectSpec,
    pub algorithm: &'static str,
    pub units: Option<usize>,
    pub executable: bool,
    pub reachable: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper_units: Option<u32>,
    pub time_ms: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tree: Option<Vec<UnitJson>>,
}

#[derive(Serialize, Debug, PartialEq)]
pub struct UnitJson {
    pub motion: String,
    pub inputs: Vec<ObjectSpec>,
    pub outputs: Vec<ObjectSpec>,
}

pub fn unit(p: &Problem, u: UnitId) -> UnitJson {
    let f = &p.foon;
    let spec = |o: &crate::object::ObjId| f.object(*o).to_spec(&f.names);
    UnitJson {
        motion: f.motion_name(u).to_string(),
        inputs: f.inputs(u).iter().map(spec).collect(),
        outputs: f.outputs(u).iter().map(spec).collect(),
    }
}

/// The JSON of a row; `with_tree` adds the units in display order.
pub fn row(p: &Problem, r: &Row, paper: bool, with_tree: bool) -> RowJson {
    let mut j = RowJson {
        goal: r.goal.label.clone(),
        goal_object: r.goal.clone(),
        algorithm: r.algorithm.name(),
        units: r.units(),
        executable: r.executable(),
        reachable: r.reachable(),
        why: None,
        depth: None,
        paper_units: if paper {
            crate::paper::units(&r.goal.label, r.algorithm)
        } else {
            None
        },
        time_ms: r.seconds * 1e3,
        tree: None,
    };
    match &r.outcome {
        Outcome::NotInFoon(msg) => j.why = Some(msg.clone()),
        Outcome::Tree { found, verdict, .. } => {
            j.depth = found.depth;
            if let Verdict::Blocked(b) = verdict {
                j.why = Some(b.explain(p));
            }
            if with_tree {
                let order = super::display_order(&found.tree, verdict);
                j.tree = Some(order.iter().map(|&u| unit(p, u)).collect());
            }
        }
    }
    j
}
