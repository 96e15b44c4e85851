//! `foon.load` and `foon.Dataset`: a loaded dataset, shared by every value
//! taken from it, and the calls on it (search, experiment, drawing, PDDL).

use crate::answer;
use crate::convert;
use crate::errors::{OrRaise, usage};
use crate::kitchen;
use crate::objects::Object;
use foon::ReadOptions;
use foon::formats::OnBadUnit;
use foon::limits::MemoryLimit;
use foon::{Algorithm, Inputs, Mode};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};
use std::sync::Arc;

/// A FOON with the kitchen, goals, motion success rates and utensils beside
/// it, loaded once. Immutable: searches share it, and every tree, unit and
/// answer taken from it holds it rather than a copy.
///
/// Make one with `foon.load(...)`, the same as `foon.Dataset.load(...)`.
#[pyclass(frozen, module = "foon")]
pub struct Dataset {
    pub data: Arc<foon::Dataset>,
    /// What it was loaded from: checking trees and approximating read
    /// the kitchen, motion and utensil lists again, as the CLI does.
    pub inputs: Inputs,
}

/// How FOON files are read: level of detail, defective units, memory,
/// which objects are one.
pub fn read_options(
    level: u8,
    skip_bad_units: bool,
    memory_limit: Option<u64>,
    identity: &str,
) -> PyResult<ReadOptions> {
    Ok(ReadOptions {
        level: level.to_string().parse().map_err(usage)?,
        on_bad_unit: if skip_bad_units {
            OnBadUnit::Skip
        } else {
            OnBadUnit::Fail
        },
        memory_limit: memory_limit.map(MemoryLimit::megabytes),
        identity: identity.parse().map_err(usage)?,
    })
}

/// The library's inputs from `load`'s arguments.
#[allow(clippy::too_many_arguments)]
pub fn inputs(
    path_or_dir: Option<&Bound<'_, PyAny>>,
    foon: Option<&Bound<'_, PyAny>>,
    kitchen: Option<&Bound<'_, PyAny>>,
    goals: Option<&Bound<'_, PyAny>>,
    motions: Option<&Bound<'_, PyAny>>,
    utensils: Option<&Bound<'_, PyAny>>,
    costs: Option<&Bound<'_, PyAny>>,
    read: ReadOptions,
) -> PyResult<Inputs> {
    let mut i = Inputs {
        read,
        ..Inputs::default()
    };
    if let Some(p) = path_or_dir {
        let path = convert::path_of(p)?;
        if path.is_dir() {
            i.dir = Some(path);
        } else {
            i.foon = vec![foon::Input::from_arg(path)];
        }
    }
    if let Some(f) = foon {
        i.foon = convert::foon_inputs(f)?;
    }
    i.kitchen = kitchen
        .map(|k| convert::objects_input(k, "kitchen"))
        .transpose()?;
    i.goals = goals
        .map(|g| convert::objects_input(g, "goals"))
        .transpose()?;
    i.motions = motions
        .map(|m| convert::table_input(m, "motions"))
        .transpose()?;
    i.utensils = utensils
        .map(|u| convert::lines_input(u, "utensils"))
        .transpose()?;
    i.costs = costs
        .map(|c| convert::table_input(c, "costs"))
        .transpose()?;
    Ok(i)
}

/// The names of the algorithms, in the registry's order.
pub fn algorithm_names() -> Vec<&'static str> {
    Algorithm::all().iter().map(|a| a.name()).collect()
}

/// The mode a `paper` flag asks for.
pub fn mode(paper: bool) -> Mode {
    if paper { Mode::Paper } else { Mode::Sound }
}

impl Dataset {
    /// One goal's tree, as `foon search --goal G`.
    fn search_one(
        &self,
        py: Python<'_>,
        goal: foon::Goal,
        algorithm: Algorithm,
        mode: Mode,
    ) -> PyResult<Py<PyAny>> {
        let data = &self.data;
        let row = py
            .detach(|| data.search(&goal, algorithm, mode))
            .or_raise()?;
        answer::of_row(py, &self.data, row, mode, false)
    }
}

#[pymethods]
impl Dataset {
    /// Loads a dataset. With no arguments, the example FOON embedded in the
    /// package (three goals: one that can be made, one that cannot, one that
    /// needs the utensil rule).
    ///
    /// path_or_dir: a data directory holding FOON.txt, kitchen.json,
    ///     goal_nodes.json, motion.txt, utensils.txt; or a FOON file (plain,
    ///     ID'd or JSON; "-" for standard input).
    /// foon: the FOON, overriding the one in the directory: a file, a directory
    ///     of subgraphs, or a list of them (read into one graph).
    /// kitchen, goals: a JSON file, or a list of objects (dicts like
    ///     kitchen.json entries, or foon.Object).
    /// motions: a file of motion<TAB>rate lines, or a dict {motion: rate}.
    /// utensils: a file of labels, one per line, or a list of labels.
    /// costs: per-motion costs for "min-cost": a file or a dict {motion: cost}.
    /// level: 3 = full objects, 2 = label and states, 1 = label only.
    /// skip_bad_units: leave out defective units (see Dataset.skipped) instead
    ///     of raising foon.ParseError.
    /// memory_limit: MiB the read may use (default: what the machine has).
    /// identity: which objects are one: "course" (label, states,
    ///     ingredients, the last [..] line) or "fine" (also the word before
    ///     each {..} and [..], and every [..] line, as the lab's FOON_API).
    ///
    /// Files not given come from the directory, else from the example. Raises
    /// foon.ParseError (with .file and .line), foon.FileError, foon.LimitError.
    #[staticmethod]
    #[pyo3(signature = (path_or_dir = None, *, foon = None, kitchen = None, goals = None, motions = None, utensils = None, costs = None, level = 3, skip_bad_units = false, memory_limit = None, identity = "course"))]
    #[allow(clippy::too_many_arguments)]
    fn load(
        py: Python<'_>,
        path_or_dir: Option<&Bound<'_, PyAny>>,
        foon: Option<&Bound<'_, PyAny>>,
        kitchen: Option<&Bound<'_, PyAny>>,
        goals: Option<&Bound<'_, PyAny>>,
        motions: Option<&Bound<'_, PyAny>>,
        utensils: Option<&Bound<'_, PyAny>>,
        costs: Option<&Bound<'_, PyAny>>,
        level: u8,
        skip_bad_units: bool,
        memory_limit: Option<u64>,
        identity: &str,
    ) -> PyResult<Dataset> {
        let read = read_options(level, skip_bad_units, memory_limit, identity)?;
        let inputs = inputs(
            path_or_dir,
            foon,
            kitchen,
            goals,
            motions,
            utensils,
            costs,
            read,
        )?;
        let data = py.detach(|| foon::Dataset::load(&inputs)).or_raise()?;
        Ok(Dataset {
            data: Arc::new(data),
            inputs,
        })
    }

    /// Retrieves the task tree of one goal and checks it against the kitchen.
    ///
    /// goal: a label (from the goal list, else the one finished dish of that
    ///     label; "salad#3" the third of the objects the error lists), a dict
    ///     like a kitchen.json entry, or a foon.Object.
    /// algorithm: "ids", "gbfs-success", "gbfs-inputs" (the paper's),
    ///     "optimal" (fewest units, proven), "max-success", "min-cost"
    ///     (needs costs= at load); see foon.ALGORITHMS. Default "optimal"
    ///     ("ids" with paper=True), as `foon search` and /api/search.
    /// paper: run the paper's algorithms exactly as the paper defines them
    ///     (the tree may then not be executable) instead of the sound
    ///     versions.
    ///
    /// Returns a foon.TaskTree (.units, .order, .executable, .probability,
    /// .to_json(), .to_svg(), ...) or, when the goal cannot be made from
    /// the kitchen, a foon.CannotMake whose .why holds the derivation and
    /// the fewest additions: a value, not an exception. Raises
    /// foon.GoalError for a goal the FOON does not have, foon.UsageError
    /// for an unknown algorithm. The GIL is released while it searches.
    #[pyo3(signature = (goal, algorithm = None, paper = false, human_steps = None, human_rates = None, human_sweep = false))]
    #[allow(clippy::too_many_arguments)]
    fn search(
        &self,
        py: Python<'_>,
        goal: &Bound<'_, PyAny>,
        algorithm: Option<&str>,
        paper: bool,
        human_steps: Option<usize>,
        human_rates: Option<&Bound<'_, PyAny>>,
        human_sweep: bool,
    ) -> PyResult<Py<PyAny>> {
        if let Some(m) = human_steps {
            kitchen::human_algorithm(algorithm, paper)?;
            let goals = kitchen::goals(goal)?;
            let plan = kitchen::human_steps(py, &self.data, goals, m, human_rates, human_sweep)?;
            return Ok(Py::new(py, plan)?.into_any());
        }
        if human_rates.is_some() || human_sweep {
            return Err(usage(
                "search: human_rates= and human_sweep= need human_steps=",
            ));
        }
        let algorithm = match algorithm {
            Some(name) => convert::algorithm(name)?,
            None => foon::Algorithm::default_for(paper),
        };
        let mode = mode(paper);
        if goal.is_instance_of::<PyList>() || goal.is_instance_of::<PyTuple>() {
            let goals = kitchen::goals(goal)?;
            if goals.len() > 1 {
                let meal = kitchen::meal(py, &self.data, goals, algorithm, mode)?;
                return Ok(Py::new(py, meal)?.into_any());
            }
            let [one] = &goals[..] else {
                return Err(usage("search: no goal given"));
            };
            return self.search_one(py, one.clone(), algorithm, mode);
        }
        self.search_one(py, convert::goal(goal)?, algorithm, mode)
    }

    /// One tree for several goals at once (a meal), as `foon search --goal
    /// A --goal B --format json`: shared steps are done once.
    ///
    /// goals: labels, dicts or foon.Object, two or more (one is a plain
    ///     search's goal).
    ///
    /// Returns a foon.Meal (.made, .to_json(), .to_dict(), str()). Raises
    /// foon.GoalError for a goal the FOON does not have. The GIL is
    /// released while it searches.
    #[pyo3(signature = (goals, algorithm = "optimal", paper = false))]
    fn meal(
        &self,
        py: Python<'_>,
        goals: &Bound<'_, PyAny>,
        algorithm: &str,
        paper: bool,
    ) -> PyResult<crate::reported::Meal> {
        let goals = kitchen::goals(goals)?;
        kitchen::meal(
            py,
            &self.data,
            goals,
            convert::algorithm(algorithm)?,
            mode(paper),
        )
    }

    /// The tree and the units handed to a person (at most m) that make
    /// every step most likely to succeed, exact over trees and assignments,
    /// as `foon search --human-steps M --format json`.
    ///
    /// goals: one goal or a list of them.
    /// human_rates: a person's success rates: a file of motion<TAB>rate
    ///     lines or a dict {motion: rate} (otherwise a unit's own rate on
    ///     its motion line, else 1).
    /// sweep: also the best tree for every budget from 0 to m (the curve).
    ///
    /// Returns a foon.HumanPlan (.made, .to_json(), .to_dict(), str()).
    /// The GIL is released while it searches.
    #[pyo3(signature = (goals, m, human_rates = None, sweep = false))]
    fn human_steps(
        &self,
        py: Python<'_>,
        goals: &Bound<'_, PyAny>,
        m: usize,
        human_rates: Option<&Bound<'_, PyAny>>,
        sweep: bool,
    ) -> PyResult<crate::reported::HumanPlan> {
        let goals = kitchen::goals(goals)?;
        kitchen::human_steps(py, &self.data, goals, m, human_rates, sweep)
    }

    /// Who does which unit, and when: the schedule of the least makespan
    /// over the agents, as `foon schedule --format json` (the same options;
    /// `to_svg()` its timeline).
    ///
    /// goals: one goal or a list of them (a meal).
    /// agents: "robot,person" or a list of names (person/human are people,
    ///     any other name a robot).
    /// durations: seconds per motion for every agent (a file of
    ///     motion<TAB>seconds lines or a dict {motion: seconds}), or
    ///     {agent: file or dict} for each agent's own, or a list of these.
    /// agent_motions: {agent: file or {motion: rate}}: the only motions
    ///     that agent can do, at those rates.
    /// algorithm: schedule only the tree this algorithm finds (default:
    ///     every tree, the shortest schedule).
    /// human_steps, human_rates: schedule the human-steps answer with its
    ///     assignment (as `--human-steps M`).
    /// max_nodes: the search's budget of nodes.
    ///
    /// Returns a foon.Schedule (.scheduled, .to_json(), .to_dict(),
    /// .to_svg(), str()). The GIL is released while it searches.
    #[pyo3(signature = (goals, agents = None, durations = None, agent_motions = None, algorithm = None, human_steps = None, human_rates = None, max_nodes = 300000))]
    #[allow(clippy::too_many_arguments)]
    fn schedule(
        &self,
        py: Python<'_>,
        goals: &Bound<'_, PyAny>,
        agents: Option<&Bound<'_, PyAny>>,
        durations: Option<&Bound<'_, PyAny>>,
        agent_motions: Option<&Bound<'_, PyAny>>,
        algorithm: Option<&str>,
        human_steps: Option<usize>,
        human_rates: Option<&Bound<'_, PyAny>>,
        max_nodes: u64,
    ) -> PyResult<crate::schedule::Schedule> {
        // The signature's default is a literal, for Python's signature.
        const _: () = assert!(foon::DEFAULT_NODES == 300000);
        let goals = kitchen::goals(goals)?;
        let default = pyo3::types::PyString::new(py, "robot,person");
        let agents = agents.unwrap_or(default.as_any());
        crate::schedule::schedule(
            py,
            &self.data,
            goals,
            crate::schedule::Options {
                agents,
                durations,
                agent_motions,
                algorithm,
                human_steps,
                human_rates,
                max_nodes,
            },
        )
    }

    /// Every dish the kitchen can make, and the ones it cannot, as `foon
    /// menu`: the goal list's dishes, or with all=True every finished dish
    /// of the FOON (made by some unit, required by none).
    ///
    /// Returns a foon.Menu (.dishes: the JSON lines as dicts, .to_json(),
    /// .report(), str() the table). The GIL is released while it works.
    #[pyo3(signature = (all = false))]
    fn menu(&self, py: Python<'_>, all: bool) -> crate::kitchen::Menu {
        kitchen::menu(py, &self.data, all)
    }

    /// The fewest (or cheapest) objects to add to the kitchen so that every
    /// goal can be made, and the tree that uses them, as `foon shop
    /// --format json`.
    ///
    /// goals: one goal or a list of them.
    /// prices: a file of WHAT<TAB>price lines (WHAT a label, an object as
    ///     JSON, or * for every other object; 1 by default).
    ///
    /// Returns a foon.ShoppingList (.possible, .to_json(), .to_dict(),
    /// str()). The GIL is released while it searches.
    #[pyo3(signature = (goals, prices = None))]
    fn shop(
        &self,
        py: Python<'_>,
        goals: &Bound<'_, PyAny>,
        prices: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<crate::reported::ShoppingList> {
        let goals = kitchen::goals(goals)?;
        kitchen::shop(py, &self.data, goals, prices)
    }

    /// Checks a task tree written elsewhere unit by unit against what the
    /// FOON's units do, as `foon check --tree F --format json`.
    ///
    /// tree: a file: a JSON list of units {"input_nodes", "motion_node",
    ///     "output_nodes"}, FOON text (either dialect) or a JSON FOON.
    /// kitchen: what the tree runs from (a JSON file or a list of objects),
    ///     overriding the one given at load; with neither, whatever the tree
    ///     does not make is at hand.
    /// goal: one of the tree's objects (a label or an object; default its
    ///     last unit's output).
    ///
    /// Returns a foon.TreeReport (.sound, .executable, .faults, .at_hand,
    /// .to_json(), str()). The FOON is loaded again for the check (as the
    /// CLI loads it); the GIL is released meanwhile.
    #[pyo3(signature = (tree, kitchen = None, goal = None))]
    fn check_tree(
        &self,
        py: Python<'_>,
        tree: &Bound<'_, PyAny>,
        kitchen: Option<&Bound<'_, PyAny>>,
        goal: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<crate::trees::TreeReport> {
        let inputs = crate::trees::checker_inputs(&self.inputs, kitchen)?;
        crate::trees::check(py, inputs, tree, goal)
    }

    /// Repairs a task tree written elsewhere from the FOON, writes it to
    /// out (whole or not at all) in the form it was read in, and checks it
    /// again, as `foon check --tree F --repair -o OUT --format json`.
    /// Arguments as check_tree's.
    ///
    /// Returns a foon.TreeRepair (.sound, .to_json(), .to_dict(), str() the
    /// fixes).
    #[pyo3(signature = (tree, out, kitchen = None, goal = None))]
    fn repair_tree(
        &self,
        py: Python<'_>,
        tree: &Bound<'_, PyAny>,
        out: &Bound<'_, PyAny>,
        kitchen: Option<&Bound<'_, PyAny>>,
        goal: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<crate::reported::TreeRepair> {
        let inputs = crate::trees::checker_inputs(&self.inputs, kitchen)?;
        crate::trees::repair(py, inputs, tree, out, goal)
    }

    /// Consolidates candidate trees into the cheapest executable tree per
    /// recipe, as `foon consolidate --format json`.
    ///
    /// trees: the candidate files of one recipe (a list; the recipe is the
    ///     first file's name), or one folder of candidate sets (1/, 2/, ...)
    ///     whose files are named by recipe id.
    /// costs: motion costs: the lab's motion_cost.json, a file of
    ///     motion<TAB>cost lines, or a dict {motion: cost}; without them
    ///     every unit costs 1.
    /// kitchen: as check_tree's.
    /// repair: repair each candidate from the FOON first.
    /// algorithm: "min-cost", "optimal" or "max-success".
    ///
    /// Returns a foon.Consolidation (.rows, .totals, .all_made, .to_json(),
    /// str() the table). The GIL is released while it works.
    #[pyo3(signature = (trees, costs = None, kitchen = None, repair = false, algorithm = "min-cost"))]
    fn consolidate(
        &self,
        py: Python<'_>,
        trees: &Bound<'_, PyAny>,
        costs: Option<&Bound<'_, PyAny>>,
        kitchen: Option<&Bound<'_, PyAny>>,
        repair: bool,
        algorithm: &str,
    ) -> PyResult<crate::trees::Consolidation> {
        let inputs = crate::trees::checker_inputs(&self.inputs, kitchen)?;
        crate::trees::consolidate(py, inputs, trees, costs, repair, algorithm)
    }

    /// A task tree for a recipe the FOON does not hold, adapted from the
    /// most similar dishes it does, as `foon approx --format json`.
    ///
    /// recipe: a recipe file {"id", "type", "ingredients": [{"object",
    ///     "state"}]}; or
    /// ingredients: the recipe as a line, "dish type: a, b (chopped), ...".
    /// vectors: word vectors (GloVe's text form, the compact form or a
    ///     table of `foon compile-vectors`;
    ///     default $FOON_VECTORS, else the embedded subset).
    ///
    /// Returns a foon.Approximation (.found, .seconds, .to_json(),
    /// .to_dict(), .to_svg(), str()). The GIL is released while it works.
    #[pyo3(signature = (recipe = None, ingredients = None, vectors = None))]
    fn approx(
        &self,
        py: Python<'_>,
        recipe: Option<&Bound<'_, PyAny>>,
        ingredients: Option<String>,
        vectors: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<crate::approx::Approximation> {
        crate::approx::approx(py, &self.data, &self.inputs, recipe, ingredients, vectors)
    }

    /// Every goal of the goal list with every algorithm, goal by goal, as
    /// `foon experiment` runs them.
    ///
    /// algorithms: names (default: ids, gbfs-success, gbfs-inputs, optimal,
    ///     max-success).
    /// paper: the paper's algorithms as it defines them, and its published
    ///     figures beside ours (Experiment.table(), the rows' "paper_units"),
    ///     over the paper's goals (paper_goals.json of the data directory,
    ///     when it has one and no goals= was given at load;
    ///     Experiment.goal_list names the list run).
    /// progress: called as progress(done, goal) before each search.
    ///
    /// Returns a foon.Experiment: a sequence of answers (TaskTree,
    /// CannotMake, NotInFoon) with .table(), .to_dicts(), .to_json(),
    /// .to_pandas(). Ctrl-C stops it between goals (KeyboardInterrupt).
    #[pyo3(signature = (algorithms = None, paper = false, progress = None))]
    fn experiment(
        &self,
        py: Python<'_>,
        algorithms: Option<Vec<String>>,
        paper: bool,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<crate::experiment::Experiment> {
        let algorithms: Vec<Algorithm> = match algorithms {
            None => Algorithm::DEFAULT.to_vec(),
            Some(names) => names
                .iter()
                .map(|n| convert::algorithm(n))
                .collect::<PyResult<_>>()?,
        };
        // The paper's experiment runs the paper's goals, as `foon experiment
        // --paper` does: goal_nodes.json holds more than the seven it reports.
        let paper_goals = match paper {
            true => self
                .inputs
                .read_paper_goals(self.data.memory_limit)
                .or_raise()?,
            false => None,
        };
        let goals =
            paper_goals.unwrap_or_else(|| (self.data.goals.clone(), self.inputs.goals_name()));
        crate::experiment::run(py, &self.data, algorithms, paper, progress, goals)
    }

    /// The goal object a goal names (label, dict or foon.Object), as found
    /// in the FOON. Raises foon.GoalError when the FOON does not have it.
    fn goal(&self, goal: &Bound<'_, PyAny>) -> PyResult<Object> {
        let (id, _) = self.data.goal(&convert::goal(goal)?).or_raise()?;
        Ok(Object::of_id(&self.data, id))
    }

    /// Whether the goal cannot be made from the kitchen at all.
    fn cannot_make(&self, goal: &Bound<'_, PyAny>) -> PyResult<bool> {
        let (id, _) = self.data.goal(&convert::goal(goal)?).or_raise()?;
        Ok(self.data.cannot_make(id))
    }

    /// Writes the goal's planning task as out/domain.pddl and
    /// out/problem.pddl (whole or not at all), as `foon export pddl`.
    /// consume: actions also delete the inputs they change. Returns a dict:
    /// domain, problem (paths), actions, propositions, form, cannot_make.
    #[pyo3(signature = (goal, out, consume = false))]
    fn export_pddl<'py>(
        &self,
        py: Python<'py>,
        goal: &Bound<'py, PyAny>,
        out: &Bound<'py, PyAny>,
        consume: bool,
    ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        crate::authoring::export(py, &self.data, goal, out, consume)
    }

    /// Reads a planner's plan for the goal (one `(fu-<unit>-...)` action
    /// a line, `;` comments: Fast Downward's sas_plan) and checks it, as
    /// `foon check --plan`. Returns a foon.PlanCheck; a malformed plan
    /// raises foon.ParseError with its file and line.
    fn check_plan(
        &self,
        py: Python<'_>,
        goal: &Bound<'_, PyAny>,
        plan: &Bound<'_, PyAny>,
    ) -> PyResult<crate::plan::PlanCheck> {
        let (goal, _) = self.data.goal(&convert::goal(goal)?).or_raise()?;
        let plan = convert::file_input(plan)?;
        let data = &self.data;
        let report = py.detach(|| data.check_plan(goal, &plan)).or_raise()?;
        Ok(crate::plan::PlanCheck::new(&self.data, plan.name(), report))
    }

    /// A picture of part of the FOON (or all of it), as `foon draw`:
    /// around=label with radius=steps, or units="START-END" (ids), or
    /// neither for every unit; refused beyond max_units (foon.LimitError).
    #[pyo3(signature = (around = None, radius = 1, units = None, max_units = 150))]
    fn draw(
        &self,
        around: Option<String>,
        radius: u32,
        units: Option<String>,
        max_units: usize,
    ) -> PyResult<crate::authoring::Picture> {
        let selection = match (around, units) {
            (Some(_), Some(_)) => return Err(usage("draw: give around= or units=, not both")),
            (Some(label), None) => foon::Selection::Around { label, radius },
            (None, Some(r)) => foon::Selection::Range(r),
            (None, None) => foon::Selection::All,
        };
        let pic = self.data.draw(&selection, max_units).or_raise()?;
        Ok(crate::authoring::Picture::new(pic))
    }

    /// What the data is: the FOON file, the data directory, or the example.
    #[getter]
    fn name(&self) -> String {
        self.data.name.clone()
    }

    /// The goal list, as objects.
    #[getter]
    fn goals(&self) -> Vec<Object> {
        self.data
            .goals
            .iter()
            .cloned()
            .map(Object::of_spec)
            .collect()
    }

    /// Number of functional units in the FOON (duplicates merged).
    #[getter]
    fn unit_count(&self) -> usize {
        self.data.problem.foon.units().len()
    }

    /// Number of distinct objects in the FOON.
    #[getter]
    fn object_count(&self) -> usize {
        self.data.problem.foon.objects().len()
    }

    /// Every functional unit, as views.
    #[getter]
    fn units(&self) -> Vec<crate::objects::Unit> {
        let ids: Vec<_> = self.data.problem.foon.unit_ids().collect();
        crate::objects::Unit::of_ids(&self.data, &ids)
    }

    /// The motions the FOON uses that the motion list lacks.
    #[getter]
    fn unknown_motions(&self) -> Vec<String> {
        self.data.unknown_motions()
    }

    /// The defective units left out under skip_bad_units=True, each as
    /// "file:line: message".
    #[getter]
    fn skipped(&self) -> Vec<String> {
        self.data
            .reads
            .iter()
            .flat_map(|r| &r.skipped)
            .map(|e| e.to_string())
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "<foon.Dataset {}: {} units, {} objects, {} goals>",
            self.data.name,
            self.data.problem.foon.units().len(),
            self.data.problem.foon.objects().len(),
            self.data.goals.len()
        )
    }
}
