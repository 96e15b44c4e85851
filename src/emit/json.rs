//! JSON for other programs. A line of `foon experiment --json` and the
//! object printed by `foon search --format json` share their keys; the
//! search adds `"tree"` (units in execution order) and `"steps"`.

use crate::answer::{Outcome, Row};
use crate::model::graph::UnitId;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::Mode;
use crate::search::cannot_make::CannotMake;
use serde::Serialize;

/// One goal and algorithm as JSON: a line of `foon experiment --json`, or, with
/// `tree` and `steps`, the answer of `foon search --format json`.
#[derive(Serialize, Debug)]
pub struct RowJson {
    /// The goal's label.
    pub goal: String,
    /// The goal as a whole object, in the shape of `kitchen.json`.
    pub goal_object: ObjectSpec,
    /// The algorithm's command-line name, such as `ids` or `optimal`.
    pub algorithm: &'static str,
    /// `"sound"` or `"paper"`.
    pub mode: &'static str,
    /// Units in the tree; `null` when there is no tree (the goal cannot be
    /// made, or is not in the FOON).
    pub units: Option<usize>,
    /// Whether the tree can be executed from the kitchen; false when there is
    /// no tree.
    pub executable: bool,
    /// Whether the goal can be made from the kitchen at all (or is in it);
    /// false when there is no tree.
    pub reachable: bool,
    /// Why the tree is not executable, or why there is none, in one line;
    /// absent when the tree is executable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub why: Option<String>,
    /// For IDS, the depth bound at which it stopped; absent for the other
    /// algorithms.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth: Option<u32>,
    /// Product of the success rates of the tree's motions.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub probability: Option<f64>,
    /// The optimum the exact searches proved (units for `optimal`,
    /// -ln(probability) for `max-success`, the user's cost for `min-cost`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost: Option<f64>,
    /// The paper's figure for this goal and algorithm, with `--paper` and where
    /// the paper has one; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper_units: Option<u32>,
    /// Present (true) when backtracking ran out of budget and the strict
    /// search answered.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub strict: bool,
    /// Why the goal cannot be made, when the search answered so; absent
    /// otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cannot_make: Option<CannotMakeJson>,
    /// Time of the search and its check, in milliseconds, rounded to a
    /// microsecond (3 decimals).
    pub time_ms: f64,
    /// The tree's units in display order (execution order when it is
    /// executable); only in the answer of `foon search`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tree: Option<Vec<UnitJson>>,
    /// The numbered steps of the execution order; only beside `tree`, and only
    /// when the tree is executable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<Vec<StepJson>>,
}

/// The answer of `foon search --format json` as [`row`] gives it with its
/// tree, but made as it is written: each unit and step is built when the
/// writer reaches it, so the memory beyond the text written is one unit's
/// (the tree held whole took about 8 bytes of memory a byte of JSON).
pub fn streamed_row<'a>(p: &'a Problem, r: &'a Row, mode: Mode) -> impl Serialize + 'a {
    let head = row(p, r, mode, false, false);
    let (order, executed) = match &r.outcome {
        Outcome::Tree { found, verdict, .. } => (
            Some(crate::emit::display_order(&found.tree, verdict)),
            match verdict {
                Verdict::Executable { order } => Some(&order[..]),
                _ => None,
            },
        ),
        _ => (None, None),
    };
    StreamedRow {
        head,
        tree: order.map(|order| Lazy {
            n: order.len(),
            item: Box::new(move |i| serde_json::to_value(unit(p, order[i]))),
        }),
        steps: executed.map(|order| Lazy {
            n: order.len(),
            item: Box::new(move |i| {
                let mut step = steps(p, &order[i..=i]).pop().expect("one step");
                step.step = i + 1;
                serde_json::to_value(step)
            }),
        }),
    }
}

/// The keys in the order the answer always had them: sorted, as a
/// `serde_json::Value` writes them (each unit and step too).
struct StreamedRow<'a> {
    head: RowJson,
    tree: Option<Lazy<'a>>,
    steps: Option<Lazy<'a>>,
}

impl Serialize for StreamedRow<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{Error, SerializeMap};
        let head = match serde_json::to_value(&self.head).map_err(S::Error::custom)? {
            serde_json::Value::Object(m) => m,
            _ => unreachable!("a row is an object"),
        };
        let mut m = s.serialize_map(None)?;
        // In their sorted place among the head's keys.
        let mut lazy = [("steps", &self.steps), ("tree", &self.tree)]
            .into_iter()
            .filter_map(|(name, list)| Some((name, list.as_ref()?)))
            .peekable();
        for (k, v) in &head {
            while let Some((name, list)) = lazy.next_if(|e| e.0 < k.as_str()) {
                m.serialize_entry(name, list)?;
            }
            m.serialize_entry(k, v)?;
        }
        for (name, list) in lazy {
            m.serialize_entry(name, list)?;
        }
        m.end()
    }
}

/// A list whose items are made as they are written, each a JSON value (its
/// keys sorted).
struct Lazy<'a> {
    n: usize,
    item: Box<dyn Fn(usize) -> serde_json::Result<serde_json::Value> + 'a>,
}

impl Serialize for Lazy<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{Error, SerializeSeq};
        let mut seq = s.serialize_seq(Some(self.n))?;
        for i in 0..self.n {
            seq.serialize_element(&(self.item)(i).map_err(S::Error::custom)?)?;
        }
        seq.end()
    }
}

/// A functional unit as JSON: its motion and its objects in the shape of
/// `kitchen.json`.
#[derive(Serialize, Debug, PartialEq)]
pub struct UnitJson {
    /// The motion's name.
    pub motion: String,
    /// The input objects, as the unit lists them.
    pub inputs: Vec<ObjectSpec>,
    /// The output objects, as the unit lists them.
    pub outputs: Vec<ObjectSpec>,
}

/// One numbered step of the execution order, for people.
#[derive(Serialize, Debug, PartialEq)]
pub struct StepJson {
    /// Position in the execution order, from 1.
    pub step: usize,
    /// The unit's id in the FOON (its order of first occurrence, from 0).
    pub unit: u32,
    /// The motion's name.
    pub motion: String,
    /// The input objects, each described on one line, as in
    /// `onion (chopped; in [bowl])`.
    pub inputs: Vec<String>,
    /// The output objects, each described on one line.
    pub outputs: Vec<String>,
}

/// Why a goal cannot be made, as JSON: the `cannot_make` key of a row.
#[derive(Serialize, Debug)]
pub struct CannotMakeJson {
    /// The derivation, one sentence per line; the last is the conclusion.
    pub derivation: Vec<String>,
    /// The same, for programs: per object that cannot be made, the units
    /// that make it and the input each lacks.
    pub causes: Vec<CauseJson>,
    /// Objects on which every route fails.
    pub blocking: Vec<ObjectSpec>,
    /// The fewest objects to add to the kitchen, where found.
    pub additions: Option<Vec<ObjectSpec>>,
}

/// Why one object cannot be made: the units that make it and what each lacks.
#[derive(Serialize, Debug)]
pub struct CauseJson {
    /// The object that cannot be made.
    pub object: ObjectSpec,
    /// The units that make it, each with the first required input it lacks;
    /// empty when no unit makes it.
    pub units: Vec<LackJson>,
}

/// A unit that makes the object, and the required input it lacks.
#[derive(Serialize, Debug)]
pub struct LackJson {
    /// The unit's id in the FOON.
    pub unit: u32,
    /// The unit's motion.
    pub motion: String,
    /// Where the unit was written: `file:line` of its motion.
    pub at: String,
    /// A required input it lacks: the first the derivation explains, or
    /// the first that cannot be made when it explains none.
    pub lacks: ObjectSpec,
    /// `"itself"`, `"cycle"`, `"hidden"`, or the 1-based number of the
    /// cause that explains it.
    pub cite: serde_json::Value,
    /// The other inputs it lacks that the derivation explains (they lead
    /// to other blocking objects); absent when there are none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub also: Vec<AlsoJson>,
}

/// Another input a unit lacks, as [`LackJson`] gives its first.
#[derive(Serialize, Debug)]
pub struct AlsoJson {
    /// The input.
    pub lacks: ObjectSpec,
    /// As [`LackJson::cite`].
    pub cite: serde_json::Value,
}

/// A unit of the FOON as JSON.
pub fn unit(p: &Problem, u: UnitId) -> UnitJson {
    let f = &p.foon;
    let spec = |o: &ObjId| f.object(*o).to_spec(&f.names);
    UnitJson {
        motion: f.motion_name(u).to_string(),
        inputs: f.inputs(u).iter().map(spec).collect(),
        outputs: f.outputs(u).iter().map(spec).collect(),
    }
}

/// The numbered steps of an execution order, objects described for people.
pub fn steps(p: &Problem, order: &[UnitId]) -> Vec<StepJson> {
    let f = &p.foon;
    let names = |v: &[ObjId]| v.iter().map(|&o| f.describe(o)).collect();
    order
        .iter()
        .enumerate()
        .map(|(i, &u)| StepJson {
            step: i + 1,
            unit: u.0,
            motion: f.motion_name(u).to_string(),
            inputs: names(f.inputs(u)),
            outputs: names(f.outputs(u)),
        })
        .collect()
}

/// Why a goal cannot be made, as the `cannot_make` key of a row.
pub fn cannot_make(p: &Problem, c: &CannotMake) -> CannotMakeJson {
    let f = &p.foon;
    let specs = |v: &[ObjId]| v.iter().map(|&o| f.object(o).to_spec(&f.names)).collect();
    use crate::search::cannot_make::Cite;
    let cite = |c: Cite| -> serde_json::Value {
        match c {
            Cite::Itself => "itself".into(),
            Cite::Cycle => "cycle".into(),
            Cite::Hidden => "hidden".into(),
            Cite::Cause(i) => (i + 1).into(),
        }
    };
    let causes = c
        .causes
        .iter()
        .map(|cause| CauseJson {
            object: f.object(cause.object).to_spec(&f.names),
            units: cause
                .units
                .iter()
                .map(|l| LackJson {
                    unit: l.unit.0,
                    motion: f.motion_name(l.unit).to_string(),
                    at: f.locate(l.unit),
                    lacks: f.object(l.input).to_spec(&f.names),
                    cite: cite(l.cite),
                    also: l
                        .also
                        .iter()
                        .map(|&(x, c)| AlsoJson {
                            lacks: f.object(x).to_spec(&f.names),
                            cite: cite(c),
                        })
                        .collect(),
                })
                .collect(),
        })
        .collect();
    CannotMakeJson {
        derivation: crate::emit::why_not::derivation(p, c),
        causes,
        blocking: specs(&c.blockers),
        additions: c.additions.as_deref().map(specs),
    }
}

/// The JSON of a row; `with_tree` adds the units in display order and the
/// numbered steps.
pub fn row(p: &Problem, r: &Row, mode: Mode, paper: bool, with_tree: bool) -> RowJson {
    let mut j = RowJson {
        goal: r.goal.label.clone(),
        goal_object: r.goal.clone(),
        algorithm: r.algorithm.name(),
        mode: crate::answer::effective_mode(r.algorithm, mode),
        units: r.units(),
        executable: r.executable(),
        reachable: r.reachable(),
        why: crate::emit::why_not::why(p, r),
        depth: None,
        probability: r.probability(p),
        cost: None,
        paper_units: if paper {
            crate::experiment::paper::units(&r.goal.label, r.algorithm)
        } else {
            None
        },
        strict: false,
        cannot_make: None,
        time_ms: crate::emit::readable::json_ms(r.seconds),
        tree: None,
        steps: None,
    };
    match &r.outcome {
        Outcome::NotInFoon(_) => {}
        Outcome::CannotMake { why, .. } => j.cannot_make = Some(cannot_make(p, why)),
        Outcome::Tree { found, verdict, .. } => {
            j.depth = found.depth;
            j.cost = found.cost;
            j.strict = found.strict;
            if with_tree {
                let order = crate::emit::display_order(&found.tree, verdict);
                j.tree = Some(order.iter().map(|&u| unit(p, u)).collect());
                if let Verdict::Executable { order } = verdict {
                    j.steps = Some(steps(p, order));
                }
            }
        }
    }
    j
}
