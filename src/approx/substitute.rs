//! Stand-ins for ordinary retrieval: when a goal cannot be made, which
//! kitchen objects could take the place of the blocking ones (the same
//! object but for a label the model finds close), and the tree with them —
//! retrieved as if the blocking objects were at hand, then rewritten to use
//! the stand-ins and checked from the kitchen as it is.

use crate::approx::THRESHOLD;
use crate::approx::adapt::{self, Checked, Rewrite};
use crate::approx::engine::Approximator;
use crate::model::graph::FoonBuilder;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::search::cannot_make::CannotMake;
use crate::search::reachability::Reachability;
use crate::search::{self, Algorithm, Mode, Retrieval};

/// A kitchen object that could stand in for a blocking one.
#[derive(Clone, Debug, PartialEq)]
pub struct StandIn {
    /// The blocking object.
    pub blocking: ObjectSpec,
    /// The kitchen object in its place.
    pub by: ObjectSpec,
    /// Similarity of their labels.
    pub score: f32,
}

/// What `--substitute` finds.
#[derive(Clone, Debug)]
pub struct StandIns {
    /// One stand-in per blocking object that has one.
    pub stand_ins: Vec<StandIn>,
    /// Blocking objects with none, and why.
    pub without: Vec<(ObjectSpec, String)>,
    /// The tree with the stand-ins, checked; `None` when some blocking
    /// object has no stand-in or the rewritten tree is not executable.
    pub tree: Option<Checked>,
    /// Why there is no tree, when there is none.
    pub why_no_tree: Option<String>,
}

impl Approximator<'_> {
    /// Stand-ins for the objects that block `why.goal`: for each of the
    /// fewest kitchen additions (or the blocking objects), the kitchen
    /// object of the same states, ingredients and container whose label is
    /// closest (above the threshold).
    pub fn stand_ins(&self, why: &CannotMake) -> StandIns {
        let f = &self.p.foon;
        let blocking: Vec<ObjId> = why
            .additions
            .clone()
            .unwrap_or_else(|| why.blockers.clone());
        let (mut stand_ins, mut without) = (Vec::new(), Vec::new());
        for &b in &blocking {
            let spec = f.object(b).to_spec(&f.names);
            let bp = self.sim.phrase(&spec.label);
            let best = self
                .kitchen
                .iter()
                .filter(|k| {
                    k.label != spec.label
                        && k.states == spec.states
                        && k.ingredients == spec.ingredients
                        && k.container == spec.container
                })
                .map(|k| (k, self.sim.score(&bp, &self.sim.phrase(&k.label))))
                .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.label.cmp(&a.0.label)));
            match best {
                Some((k, s)) if s >= THRESHOLD => stand_ins.push(StandIn {
                    blocking: spec,
                    by: k.clone(),
                    score: s,
                }),
                Some((k, s)) => without.push((
                    spec,
                    format!("the closest kitchen object of that form is '{}' ({s:.2}), below {THRESHOLD}", k.label),
                )),
                None => without.push((spec, "the kitchen has no object of that form".to_string())),
            }
        }
        let (tree, why_no_tree) = if !without.is_empty() {
            (
                None,
                Some("not every blocking object has a stand-in".to_string()),
            )
        } else {
            match self.tree_with(why.goal, &blocking, &stand_ins) {
                Ok(c) => (Some(c), None),
                Err(e) => (None, Some(e)),
            }
        };
        StandIns {
            stand_ins,
            without,
            tree,
            why_no_tree,
        }
    }

    /// The goal's optimal tree with the blocking objects at hand, rewritten
    /// to use the stand-ins, checked from the kitchen as it is.
    fn tree_with(
        &self,
        goal: ObjId,
        blocking: &[ObjId],
        stand_ins: &[StandIn],
    ) -> Result<Checked, String> {
        let f = &self.p.foon;
        // The same FOON, with the blocking objects added to the kitchen.
        let mut kitchen = self.kitchen.clone();
        kitchen.extend(blocking.iter().map(|&b| f.object(b).to_spec(&f.names)));
        let copy = rebuild(self.p);
        let goal_spec = f.object(goal).to_spec(&f.names);
        let goal = copy
            .find_spec(&goal_spec)
            .ok_or("the goal is lost in the copy")?;
        let p2 = Problem::new(copy, &kitchen, &self.utensils, &self.motions);
        let reach = Reachability::compute(&p2);
        let Retrieval::Tree(found) =
            search::retrieve(&p2, &reach, goal, Algorithm::Optimal, Mode::Sound, None)
        else {
            return Err("the goal cannot be made even with the blocking objects at hand".into());
        };
        let order = match found.tree.check(&p2) {
            crate::model::tree::Verdict::Executable { order } => order,
            crate::model::tree::Verdict::Blocked(_) => {
                return Err("the retrieved tree is not executable".into());
            }
        };
        let mut rw = Rewrite::default();
        for s in stand_ins {
            rw.replace
                .insert(s.blocking.label.clone(), s.by.label.clone());
        }
        let units = rw.units(&adapt::write_out(&p2, &order));
        let g = rw.object(&goal_spec).ok_or("the goal was dropped")?;
        let c = adapt::check(&units, &g, &self.kitchen, &self.utensils, &self.motions)
            .ok_or("the rewritten tree does not make the goal")?;
        if c.verdict.is_executable() {
            Ok(c)
        } else {
            Err("the tree with the stand-ins is not executable".into())
        }
    }
}

/// A copy of the problem's FOON, unit by unit (the problem owns its FOON;
/// a second kitchen needs a second problem).
fn rebuild(p: &Problem) -> crate::model::graph::Foon {
    let f = &p.foon;
    let mut b = FoonBuilder::at_level(f.level());
    let source = b.add_source("copy");
    for u in f.unit_ids() {
        let slots = |b: &mut FoonBuilder, v: &[ObjId]| -> Vec<crate::model::graph::Slot> {
            v.iter()
                .map(|&o| crate::model::graph::Slot {
                    object: f.object(o).to_spec(&f.names).draft(&mut b.names),
                    note: None,
                })
                .collect()
        };
        let ins = slots(&mut b, f.inputs(u));
        let outs = slots(&mut b, f.outputs(u));
        let motion = b.names.intern(&f.motion_written(u));
        let origin = crate::model::graph::Origin {
            source,
            line: u.0 + 1,
        };
        b.add_unit(motion, None, origin, &ins, &outs);
    }
    b.finish()
}
