//! Trees written elsewhere, through the front door: read one in any form,
//! check it against a transition model learned from the FOON, repair it
//! from the FOON, write it back in its form, and consolidate several
//! candidates for one recipe into the cheapest tree.

use crate::check::transitions::{Coverage, LabLists, TransitionModel};
use crate::check::tree::{self, Context, GoalQuery, TreeCheck};
use crate::error::Result;
use crate::format::{Motions, Utensils};
use crate::load::dataset::File;
use crate::load::{Dataset, Fallback, Input, Inputs, TreeFile, read_tree};
use crate::model::object::ObjectSpec;

/// What checking trees needs besides the trees: the FOON (with its kitchen,
/// for repairs), the transition model learned from it, the motion and
/// utensil lists, and the kitchen the trees run from when one is given.
#[derive(Clone, Debug)]
pub struct TreeChecker {
    /// The FOON and the files beside it.
    pub data: Dataset,
    /// What the FOON's units do to objects.
    pub model: TransitionModel,
    /// The motion list.
    pub motions: Motions,
    /// The utensils.
    pub utensils: Utensils,
    /// The kitchen given for the trees; `None`: whatever a tree does not
    /// make is at hand (its shopping list).
    pub kitchen: Option<Vec<ObjectSpec>>,
}

impl TreeChecker {
    /// Loads the FOON and its lists from `inputs`, learns the transition
    /// model; the trees' kitchen is `inputs.kitchen` when one is given.
    pub fn load(inputs: &Inputs) -> Result<TreeChecker> {
        let data = Dataset::load(inputs)?;
        let limit = data.memory_limit;
        let text = |file: File| -> Result<(String, String)> {
            let input = inputs
                .resolve(file, Fallback::Example)?
                .expect("the example fallback always gives a file");
            Ok((input.read_small(file.small(), limit)?, input.name()))
        };
        let (t, n) = text(File::Motions)?;
        let motions = crate::format::read_motions_str(&t, &n)?;
        let (t, n) = text(File::Utensils)?;
        let utensils = crate::format::read_utensils_str(&t, &n)?;
        let kitchen = match &inputs.kitchen {
            Some(k) => Some(crate::format::read_objects_str(
                &k.read_small(File::Kitchen.small(), limit)?,
                &k.name(),
            )?),
            None => None,
        };
        let model = TransitionModel::learn(&data.problem.foon);
        Ok(TreeChecker {
            data,
            model,
            motions,
            utensils,
            kitchen,
        })
    }

    /// Reads a tree in any form (the list of units, FOON text, a JSON FOON).
    pub fn read(&self, input: &Input) -> Result<TreeFile> {
        read_tree(input, self.data.memory_limit)
    }

    /// The checker's context for a goal (or the tree's own).
    pub fn context<'a>(&'a self, goal: Option<&'a GoalQuery>) -> Context<'a> {
        Context {
            model: &self.model,
            motions: &self.motions,
            utensils: &self.utensils,
            kitchen: self.kitchen.as_deref(),
            goal,
        }
    }

    /// Checks a tree as read.
    pub fn check(&self, t: &TreeFile, goal: Option<&GoalQuery>) -> TreeCheck {
        tree::check(t, self.context(goal))
    }

    /// How much of the lab's three transition lists the model covers.
    pub fn coverage(&self, lists: &LabLists) -> Coverage {
        self.model.coverage(lists)
    }
}
