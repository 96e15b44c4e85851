//! One goal as a PDDL planning task (domain and problem).
//!
//! Each object in a state is a 0-ary predicate (a proposition); each
//! functional unit relevant to the goal is an action without parameters
//! whose precondition is the unit's required inputs (the utensil rule
//! applies) and whose effect adds the outputs the unit makes (the outputs it
//! is a candidate unit of: a bare tool handed back is not made). Every
//! action costs 1 (`:action-costs`), so in the delete-free form an optimal
//! plan's cost is the fewest distinct units, the optimum of
//! [`crate::search::exact::optimal`].
//!
//! [`Form::Consume`] also deletes the required inputs a unit changes (those
//! not among its outputs, tools aside: see [`consumed`]), for plans that
//! respect consumption.
//!
//! Only relevant units become actions, so the files stay small: the units
//! that make the goal, then those that make a required input of a relevant
//! unit, and so on. In the delete-free form that search stops at kitchen
//! objects (nothing is gained by making what the kitchen has); in the
//! consume form it goes through them too, since a kitchen object used up by
//! one unit may have to be made again. Units are included whether or not
//! they can run, so a goal the kitchen cannot lead to still gives a task, one
//! that a complete planner proves unsolvable.
//!
//! Action names are `fu-<unit id>-<motion>-<what it makes>`, so a plan names
//! its units (see [`crate::format::pddl::plan`]); a `;` comment above each action
//! gives the unit's motion and `file:line`, and one beside each predicate the
//! object it stands for.

use crate::error::Result;
use crate::format::pddl::names::{UniqueNames, sanitize};
use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use rustc_hash::FxHashMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Which planning task to write.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum Form {
    /// Actions only add: optimal plan cost = fewest distinct units.
    #[default]
    DeleteFree,
    /// Actions also delete the required inputs they change (`consumed`).
    Consume,
}

impl Form {
    /// Its name, as the export's summary prints it: `delete-free` or `consume`.
    pub fn name(self) -> &'static str {
        match self {
            Form::DeleteFree => "delete-free",
            Form::Consume => "consume",
        }
    }
}

/// The planning task of one goal: which units and objects it has and what
/// they are called.
pub struct PddlTask<'a> {
    p: &'a Problem,
    goal: ObjId,
    form: Form,
    units: Vec<UnitId>,
    facts: Vec<ObjId>,
    fact_name: FxHashMap<ObjId, String>,
}

/// The name of the action of unit `u`: `fu-<id>-<motion>-<label>`, where the
/// label is that of the first output the unit makes (or of its first input
/// when it makes none). It depends on the unit alone, so a plan can be read
/// back against the FOON without rebuilding the task.
pub fn action_name(p: &Problem, u: UnitId) -> String {
    let f = &p.foon;
    let what = made(p, u)
        .next()
        .or_else(|| f.inputs(u).first().copied())
        .map(|o| f.names.resolve(f.object(o).label()));
    let words = sanitize([f.motion_name(u)].into_iter().chain(what));
    format!("fu-{}-{words}", u.0)
}

/// The outputs unit `u` makes (is a candidate unit of), each once.
fn made(p: &Problem, u: UnitId) -> impl Iterator<Item = ObjId> + '_ {
    let outs = p.foon.outputs(u);
    outs.iter()
        .enumerate()
        .filter(move |&(k, o)| !outs[..k].contains(o))
        .map(|(_, &o)| o)
        .filter(move |&o| p.foon.producers(o).binary_search(&u).is_ok())
}

/// The units a goal's task holds, in the order they are found: those that
/// make the goal, then those that make a required input of a unit taken
/// (kitchen objects aside in the delete-free form).
pub fn relevant_units(p: &Problem, goal: ObjId, form: Form) -> Vec<UnitId> {
    let f = &p.foon;
    let mut seen = vec![false; f.objects().len()];
    let mut taken = vec![false; f.units().len()];
    let mut queue = vec![goal];
    seen[goal.index()] = true;
    let mut units = Vec::new();
    while let Some(o) = queue.pop() {
        if form == Form::DeleteFree && p.in_kitchen(o) {
            continue;
        }
        for &u in f.producers(o) {
            if std::mem::replace(&mut taken[u.index()], true) {
                continue;
            }
            units.push(u);
            for &i in p.required(u) {
                if !std::mem::replace(&mut seen[i.index()], true) {
                    queue.push(i);
                }
            }
        }
    }
    units
}

impl<'a> PddlTask<'a> {
    /// The task of `goal` in `form`: the units relevant to the goal (see the
    /// module) become actions, and the goal and those units' required inputs
    /// and made outputs become propositions.
    pub fn build(p: &'a Problem, goal: ObjId, form: Form) -> PddlTask<'a> {
        let mut units = relevant_units(p, goal, form);
        units.sort_unstable();
        let mut facts = vec![goal];
        for &u in &units {
            facts.extend(p.required(u).iter().copied());
            facts.extend(made(p, u));
        }
        facts.sort_unstable();
        facts.dedup();
        let mut names = UniqueNames::default();
        let fact_name = facts
            .iter()
            .map(|&o| (o, names.claim(object_name(p, o))))
            .collect();
        PddlTask {
            p,
            goal,
            form,
            units,
            facts,
            fact_name,
        }
    }

    /// The units that are actions, in file order.
    pub fn units(&self) -> &[UnitId] {
        &self.units
    }

    /// The objects that are propositions, in id order.
    pub fn facts(&self) -> &[ObjId] {
        &self.facts
    }

    /// The predicate of an object of the task.
    pub fn fact_name(&self, o: ObjId) -> Option<&str> {
        self.fact_name.get(&o).map(String::as_str)
    }

    /// The goal's label as an identifier: the problem's name.
    fn goal_name(&self) -> String {
        let label = self.p.foon.object(self.goal).label();
        sanitize([self.p.foon.names.resolve(label)])
    }

    fn domain_name(&self) -> String {
        format!("foon-{}", self.goal_name())
    }

    fn header(&self, what: &str) -> String {
        let f = &self.p.foon;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "; {what} written by foon {} for the goal {}",
            env!("CARGO_PKG_VERSION"),
            f.describe(self.goal)
        );
        let _ = writeln!(s, "; FOON: {}", f.sources().join(", "));
        let _ = match self.form {
            Form::DeleteFree => writeln!(
                s,
                "; Form: delete-free. Every action costs 1, so an optimal plan's cost is the\n; fewest distinct functional units that make the goal."
            ),
            Form::Consume => writeln!(
                s,
                "; Form: consume. An action also deletes the required inputs it changes (those\n; not among its outputs, bare tools such as a knife aside); every action costs 1."
            ),
        };
        s
    }

    /// The text of `domain.pddl`.
    pub fn domain(&self) -> String {
        let p = self.p;
        let f = &p.foon;
        let mut s = self.header("Domain");
        let _ = writeln!(
            s,
            "; {}: the units relevant to the goal (those that make it, or make a\n; required input of a relevant unit{}), whether or not they can run.",
            crate::util::words::count(self.units.len(), "action"),
            match self.form {
                Form::DeleteFree => ", kitchen objects aside",
                Form::Consume => "",
            }
        );
        let _ = writeln!(s, "(define (domain {})", self.domain_name());
        let _ = writeln!(s, "  (:requirements :strips :action-costs)");
        let _ = writeln!(s, "  (:predicates");
        for &o in &self.facts {
            let _ = writeln!(s, "    ({}) ; {}", self.fact_name[&o], f.describe(o));
        }
        let _ = writeln!(s, "  )");
        let _ = writeln!(s, "  (:functions (total-cost) - number)");
        for &u in &self.units {
            let _ = writeln!(s);
            let _ = writeln!(
                s,
                "  ; {} = unit {}: {}, {}",
                action_name(p, u),
                u.0,
                f.motion_name(u),
                f.locate(u)
            );
            let _ = writeln!(s, "  (:action {}", action_name(p, u));
            let _ = writeln!(s, "    :parameters ()");
            let pre: Vec<String> = p
                .required(u)
                .iter()
                .map(|o| format!("({})", self.fact_name[o]))
                .collect();
            let _ = writeln!(s, "    :precondition (and {})", pre.join(" "));
            let mut eff: Vec<String> = made(p, u)
                .map(|o| format!("({})", self.fact_name[&o]))
                .collect();
            if self.form == Form::Consume {
                eff.extend(consumed(p, u).map(|i| format!("(not ({}))", self.fact_name[&i])));
            }
            eff.push("(increase (total-cost) 1)".to_string());
            let _ = writeln!(s, "    :effect (and {}))", eff.join(" "));
        }
        let _ = writeln!(s, ")");
        s
    }

    /// The text of `problem.pddl`.
    pub fn problem(&self) -> String {
        let p = self.p;
        let mut s = self.header("Problem");
        let _ = writeln!(s, "(define (problem {})", self.goal_name());
        let _ = writeln!(s, "  (:domain {})", self.domain_name());
        let _ = writeln!(s, "  (:init");
        let _ = writeln!(s, "    ; what the kitchen has, of the objects above");
        for &o in self.facts.iter().filter(|&&o| p.in_kitchen(o)) {
            let _ = writeln!(s, "    ({})", self.fact_name[&o]);
        }
        let _ = writeln!(s, "    (= (total-cost) 0))");
        let _ = writeln!(s, "  (:goal (and ({})))", self.fact_name[&self.goal]);
        let _ = writeln!(s, "  (:metric minimize (total-cost)))");
        s
    }
}

/// What unit `u` uses up in the consume form: its required inputs that are
/// not among its outputs, tools aside. A tool (a bare object, by the paper's
/// rule; only at full detail, where that rule holds) is not changed by
/// being used, and the FOON often leaves it out of the outputs (of the 25
/// units of the greek salad's optimal tree, 8 take a knife and do not hand
/// it back), so deleting it would make nearly every dish unsolvable for a
/// reason that is not in the recipe.
pub fn consumed(p: &Problem, u: UnitId) -> impl Iterator<Item = ObjId> + '_ {
    let f = &p.foon;
    let outs = f.outputs(u);
    let full = f.level() == crate::Level::Full;
    p.required(u).iter().copied().filter(move |i| {
        let tool = full && f.object(*i).is_bare();
        !outs.contains(i) && !tool
    })
}

/// `label-states...-with-ingredients...-in-container`.
fn object_name(p: &Problem, o: ObjId) -> String {
    let f = &p.foon;
    let obj = f.object(o);
    let r = |s: &crate::util::intern::Sym| f.names.resolve(*s);
    let mut words: Vec<&str> = vec![r(&obj.label())];
    words.extend(obj.states().iter().map(r));
    if !obj.ingredients().is_empty() {
        words.push("with");
        words.extend(obj.ingredients().iter().map(r));
    }
    if let Some(c) = obj.container() {
        words.push("in");
        words.push(f.names.resolve(c));
    }
    sanitize(words)
}

/// What [`write()`] wrote.
pub struct Written {
    /// Path of the domain file written.
    pub domain: PathBuf,
    /// Path of the problem file written.
    pub problem: PathBuf,
    /// Actions in the domain: the units relevant to the goal.
    pub actions: usize,
    /// Propositions in the domain: the goal, and the required inputs and made
    /// outputs of those units.
    pub propositions: usize,
    /// The pair replaced the old one in one rename of `dir` (a reader sees
    /// the old pair or the new one, never a mix); false when `dir` could not
    /// be swapped and the two files were renamed one after the other.
    pub swapped: bool,
}

/// Writes `dir/domain.pddl` and `dir/problem.pddl` as a pair: both are
/// written into a new sibling of `dir`, which is then swapped with `dir` in
/// one rename, `dir`'s other files carried over (`dir` is created if
/// missing). Where `dir` cannot be swapped (the current directory, one
/// holding subdirectories; see docs/decisions.md) the two files are renamed
/// one after the other.
pub fn write(p: &Problem, goal: ObjId, form: Form, dir: &Path) -> Result<Written> {
    use crate::util::atomic_write::{Together, write_together};
    let task = PddlTask::build(p, goal, form);
    let (domain_text, problem_text) = (task.domain(), task.problem());
    let how = write_together(
        dir,
        &[
            ("domain.pddl", domain_text.as_bytes()),
            ("problem.pddl", problem_text.as_bytes()),
        ],
        &|| false,
    )?;
    Ok(Written {
        domain: dir.join("domain.pddl"),
        problem: dir.join("problem.pddl"),
        actions: task.units.len(),
        propositions: task.facts.len(),
        swapped: how == Together::Swapped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Dataset;

    /// Moved from `tests/pddl.rs` (`shared_goals_export_the_relevant_units`,
    /// whose end-to-end part stays there): every shared goal's delete-free
    /// export has exactly the units the exact search's own relevance
    /// analysis finds, runnable or not.
    #[test]
    #[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
    fn shared_goals_export_the_units_the_exact_search_finds_relevant() {
        let dir = std::env::var_os("FOON_DATA").expect("FOON_DATA");
        let data = Dataset::load(&crate::Inputs::dir(PathBuf::from(dir))).unwrap();
        let p = &data.problem;
        for spec in &data.goals {
            let Ok(g) = crate::model::goal::find(p, spec) else {
                continue;
            };
            let task = PddlTask::build(p, g, Form::DeleteFree);
            let count = &crate::search::exact::cost::UnitCount;
            let mut want: Vec<UnitId> =
                crate::search::relaxed::RelaxedTask::build(p, g, |_| true, count)
                    .map(|t| t.units)
                    .unwrap_or_default();
            want.sort();
            assert_eq!(task.units(), want.as_slice(), "{}", spec.label);
        }
    }
}
