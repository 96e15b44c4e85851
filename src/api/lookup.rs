//! Finding objects by what a person types: a label or part of one, for
//! suggestions as they type and for a search box over the FOON.

use crate::load::Dataset;
use crate::model::object::ObjId;

impl Dataset {
    /// Objects whose label or one-line description contains `text`
    /// (compared lower-cased and trimmed), at most `limit`: those whose
    /// label starts with it first, then those whose label contains it, then
    /// the rest; within each, goals of the goal list first, then shorter
    /// descriptions, then object order. Empty text matches nothing.
    pub fn objects_matching(&self, text: &str, limit: usize) -> Vec<ObjId> {
        let q = text.trim().to_lowercase();
        if q.is_empty() || limit == 0 {
            return Vec::new();
        }
        let f = &self.problem.foon;
        let goal_labels: Vec<String> = self.goals.iter().map(|g| g.label.to_lowercase()).collect();
        let mut found: Vec<(u8, bool, usize, ObjId)> = Vec::new();
        for i in 0..f.objects().len() as u32 {
            let o = ObjId(i);
            let label = f.names.resolve(f.object(o).label()).to_lowercase();
            let describe = f.describe(o).to_lowercase();
            let rank = if label.starts_with(&q) {
                0
            } else if label.contains(&q) {
                1
            } else if describe.contains(&q) {
                2
            } else {
                continue;
            };
            let not_goal = !goal_labels.contains(&label);
            found.push((rank, not_goal, describe.len(), o));
        }
        found.sort_unstable();
        found.into_iter().take(limit).map(|t| t.3).collect()
    }
}
