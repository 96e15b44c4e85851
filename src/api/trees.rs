//! Trees written elsewhere, through the front door: read one in any form,
//! check it against a transition model learned from the FOON, repair it
//! from the FOON, write it back in its form, and consolidate several
//! candidates for one recipe into the cheapest tree.

use crate::check::consolidate::{Consolidation, Settings};
use crate::check::repair::{Repair, RepairContext};
use crate::check::transitions::{Coverage, LabLists, TransitionModel};
use crate::check::tree::{self, Context, GoalQuery, TreeCheck};
use crate::error::{Error, Result};
use crate::format::{SuccessRates, Utensils};
use crate::load::{Dataset, Input, Inputs, TreeFile, read_tree};
use crate::model::lists::MotionCosts;
use crate::model::object::ObjectSpec;
use crate::search::Algorithm;
use std::path::Path;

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
    pub motions: SuccessRates,
    /// The utensils.
    pub utensils: Utensils,
    /// The kitchen given for the trees; `None`: whatever a tree does not
    /// make is at hand (its shopping list).
    pub kitchen: Option<Vec<ObjectSpec>>,
    /// Every motion the motion list or the FOON knows, sorted.
    pub known_motions: Vec<String>,
    /// Motions known besides those: a cost list's, sorted.
    pub also_known: Vec<String>,
}

impl TreeChecker {
    /// Loads the FOON and its lists from `inputs`, learns the transition
    /// model; the trees' kitchen is `inputs.kitchen` when one is given.
    pub fn load(inputs: &Inputs) -> Result<TreeChecker> {
        let data = Dataset::load(inputs)?;
        let motions = data.lists.motions.clone();
        let utensils = data.lists.utensils.clone();
        let kitchen = match data.lists.kitchen_given {
            true => Some(data.lists.kitchen()?),
            false => None,
        };
        let model = TransitionModel::learn(&data.problem.foon);
        let mut known_motions: Vec<String> = motions
            .rates
            .keys()
            .cloned()
            .chain(model.motions().map(String::from))
            .collect();
        known_motions.sort();
        known_motions.dedup();
        Ok(TreeChecker {
            known_motions,
            also_known: Vec::new(),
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
            also_known: &self.also_known,
            utensils: &self.utensils,
            kitchen: self.kitchen.as_deref(),
            goal,
        }
    }

    /// Checks a tree as read.
    pub fn check(&self, t: &TreeFile, goal: Option<&GoalQuery>) -> TreeCheck {
        tree::check(t, self.context(goal))
    }

    /// For each fault of `c` (a check of `t`), what to do, with the FOON
    /// unit that does it so.
    pub fn advise(&self, t: &TreeFile, c: &TreeCheck) -> Vec<crate::check::feedback::Advice> {
        crate::check::feedback::advise(&t.units, c, &self.data.problem.foon, &self.model)
    }

    /// Takes the motions a cost list names as known too (the lab's
    /// `motion_cost.json` is its list of motions), for checks and repairs.
    pub fn also_know(&mut self, costs: &MotionCosts) {
        self.also_known.extend(costs.per_motion.keys().cloned());
        self.also_known.sort();
        self.also_known.dedup();
        self.known_motions.extend(costs.per_motion.keys().cloned());
        self.known_motions.sort();
        self.known_motions.dedup();
    }

    /// Takes the lab's three transition lists as known beside the model
    /// learned from the FOON: their steps are plausible changes, and the
    /// motions of their motion list known motions.
    pub fn know_lab(&mut self, lists: &LabLists) {
        self.model.know_lab(lists);
        let lab: Vec<String> = self.model.lab_motions().map(String::from).collect();
        for v in [&mut self.also_known, &mut self.known_motions] {
            v.extend(lab.iter().cloned());
            v.sort();
            v.dedup();
        }
    }

    /// Repairs a tree from the FOON and checks it again.
    pub fn repair(&self, t: &TreeFile, goal: Option<&GoalQuery>) -> Repair {
        self.repair_for(t, goal, &[])
    }

    /// [`TreeChecker::repair`] for a recipe that asks for `wanted` (each
    /// ingredient as an object, in the state the recipe gives): one the
    /// tree never uses joins the tree's last blend.
    pub fn repair_for(
        &self,
        t: &TreeFile,
        goal: Option<&GoalQuery>,
        wanted: &[ObjectSpec],
    ) -> Repair {
        crate::check::repair::repair(
            t,
            RepairContext {
                cx: self.context(goal),
                foon: &self.data.problem.foon,
                known_motions: &self.known_motions,
                wanted,
            },
        )
    }

    /// [`TreeChecker::repair_for`], refused with
    /// [`crate::error::Error::TooBig`] when the tree as read has more than
    /// `crate::check::repair::MAX_REPAIR_FAULTS` faults.
    pub fn repair_bounded_for(
        &self,
        t: &TreeFile,
        goal: Option<&GoalQuery>,
        wanted: &[ObjectSpec],
    ) -> Result<Repair> {
        let faults = self.check(t, goal).faults.len();
        let limit = crate::check::repair::MAX_REPAIR_FAULTS;
        if faults > limit {
            return Err(crate::error::Error::TooBig {
                what: crate::error::TooMany::FaultsToRepair,
                count: faults,
                limit,
            });
        }
        Ok(self.repair_for(t, goal, wanted))
    }

    /// Writes a tree to `path` whole, in the form it was read in.
    pub fn write_tree(&self, t: &TreeFile, path: &Path) -> Result<()> {
        let text = tree_text(t);
        crate::util::atomic_write::write_atomic(path, text.as_bytes())
    }

    /// How much of the lab's three transition lists the model covers.
    pub fn coverage(&self, lists: &LabLists) -> Coverage {
        self.model.coverage(lists)
    }

    /// Reads motion costs: the lab's `motion_cost.json` (a JSON object of
    /// motion → cost) or `motion<TAB>cost` lines. A motion not listed costs 1.
    pub fn read_costs(&self, input: &Input) -> Result<MotionCosts> {
        let text = input.read_small(crate::load::input::Small::Costs, self.data.memory_limit)?;
        crate::format::read_costs_str(&text, &input.name())
    }

    /// Consolidates candidate trees for one recipe: each checked as read
    /// (or repaired first, with `repair`), the executable ones merged, and
    /// the best tree for their common goal retrieved by `algorithm`.
    pub fn consolidate(
        &self,
        trees: &[TreeFile],
        costs: &MotionCosts,
        algorithm: Algorithm,
        repair: bool,
    ) -> Consolidation {
        let checked: Vec<(TreeFile, TreeCheck)> = trees
            .iter()
            .map(|t| {
                if repair {
                    let r = self.repair(t, None);
                    (r.tree, r.check)
                } else {
                    (t.clone(), self.check(t, None))
                }
            })
            .collect();
        crate::check::consolidate::consolidate(
            &checked,
            Settings {
                costs,
                kitchen: self.kitchen.as_deref(),
                utensils: &self.utensils,
                motions: &self.motions,
                algorithm,
            },
        )
    }
}

/// Motion costs when none are given: every unit costs 1.
pub fn unit_costs() -> MotionCosts {
    MotionCosts {
        per_motion: Default::default(),
        default: 1.0,
    }
}

/// The candidate trees under `dir`, grouped by recipe as the generated
/// trees are laid out: one folder per candidate set (`1/` … `5/`), a file
/// per recipe named by its id. Recipes come in order of id, each with its
/// candidates in folder order.
pub fn trees_by_recipe(dir: &Path) -> Result<Vec<(String, Vec<Input>)>> {
    let name = dir.display().to_string();
    let read = |d: &Path| -> Result<Vec<std::path::PathBuf>> {
        let n = d.display().to_string();
        let mut v = Vec::new();
        for e in std::fs::read_dir(d).map_err(|e| Error::io(&n, e))? {
            v.push(e.map_err(|e| Error::io(&n, e))?.path());
        }
        v.sort();
        Ok(v)
    };
    let mut groups: std::collections::BTreeMap<String, Vec<Input>> = Default::default();
    for set in read(dir)?.into_iter().filter(|p| p.is_dir()) {
        for file in read(&set)? {
            let tree = file.is_file()
                && matches!(
                    file.extension().and_then(|e| e.to_str()),
                    Some("json" | "txt")
                );
            if let (true, Some(stem)) = (tree, file.file_stem().and_then(|s| s.to_str())) {
                groups
                    .entry(stem.to_string())
                    .or_default()
                    .push(Input::Path(file));
            }
        }
    }
    if groups.is_empty() {
        return Err(Error::Usage(format!(
            "{name}: no candidate trees: expected folders (1/, 2/, ...) of .json or .txt trees named by recipe"
        )));
    }
    Ok(groups.into_iter().collect())
}

/// The candidate sets `foon consolidate` takes: one folder of candidate
/// sets, grouped by recipe ([`trees_by_recipe`]); or files, the candidates
/// of one recipe named after the first file's stem (`-` for none).
pub fn candidates(paths: &[std::path::PathBuf]) -> Result<Vec<(String, Vec<Input>)>> {
    match paths {
        [dir] if dir.is_dir() => trees_by_recipe(dir),
        [] => Err(Error::Usage("no candidate trees given".into())),
        files => {
            let inputs: Vec<Input> = files.iter().cloned().map(Input::from_arg).collect();
            let recipe = files[0]
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "-".to_string());
            Ok(vec![(recipe, inputs)])
        }
    }
}

/// A tree's text in the form it was read in: the list of units, FOON text
/// in its dialect, or our JSON (a lab-JSON tree is written as ours).
pub fn tree_text(t: &TreeFile) -> String {
    use crate::load::TreeForm;
    if t.form == TreeForm::UnitList {
        return crate::format::unit_list::write_unit_list(&t.units);
    }
    let (f, _) = crate::check::tree::tree_foon(&t.name, &t.units, &t.lines);
    let mut out = String::new();
    match t.form {
        TreeForm::Text(d) => crate::format::foon_text::write_foon(&f, d, false, &mut out),
        _ => crate::format::foon_json::write_foon(&f, &mut out),
    }
    out
}

/// Reads the lab's three transition lists from a folder holding
/// `motion_transitions.json`, `physical_state_transitions.json` and
/// `location_transitions.json` (as `generated_trees/` does).
pub fn read_lab_lists(dir: &Path) -> Result<LabLists> {
    let read = |file: &str| -> Result<Vec<Vec<String>>> {
        let path = dir.join(file);
        let text = crate::format::read_to_string(&path)?;
        crate::format::unit_list::read_word_sequences_str(&text, &path.display().to_string())
    };
    Ok(LabLists {
        motion: read("motion_transitions.json")?,
        state: read("physical_state_transitions.json")?,
        location: read("location_transitions.json")?,
    })
}
