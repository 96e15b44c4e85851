//! The kitchen as a caller sees it and changes it: the objects it holds,
//! and the same data with another kitchen (a page's ticked boxes, a
//! notebook's "what if the kitchen had …").

use crate::load::Dataset;
use crate::model::object::{ObjId, ObjectSpec};

impl Dataset {
    /// The FOON objects the kitchen holds, in object order (kitchen entries
    /// that match no FOON object are left out: they cannot matter).
    pub fn kitchen_objects(&self) -> Vec<ObjId> {
        let f = &self.problem.foon;
        (0..f.objects().len() as u32)
            .map(ObjId)
            .filter(|&o| self.problem.in_kitchen(o))
            .collect()
    }

    /// The same dataset with `kitchen` in place of its kitchen: the FOON,
    /// goals, rates and utensils are kept, the kitchen is matched anew.
    pub fn with_kitchen(&self, kitchen: &[ObjectSpec]) -> Dataset {
        Dataset {
            problem: self.problem.with_kitchen(kitchen),
            goals: self.goals.clone(),
            costs: self.costs.clone(),
            reads: Vec::new(),
            name: self.name.clone(),
            memory_limit: self.memory_limit,
            lists: self.lists.with_kitchen(kitchen),
        }
    }
}
