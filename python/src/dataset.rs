//! `foon.load` and `foon.Dataset`: a loaded dataset, shared by every value
//! taken from it, and the calls on it (search, experiment, drawing, PDDL).

use crate::answer;
use crate::convert;
use crate::errors::{OrRaise, usage};
use crate::objects::Object;
use foon::format::OnBadUnit;
use foon::limits::MemoryLimit;
use foon::load::ReadOptions;
use foon::{Algorithm, Inputs, Mode};
use pyo3::prelude::*;
use std::sync::Arc;

/// A FOON with the kitchen, goals, motion success rates and utensils beside
/// it, loaded once. Immutable: searches share it, and every tree, unit and
/// answer taken from it holds it rather than a copy.
///
/// Make one with `foon.load(...)`, the same as `foon.Dataset.load(...)`.
#[pyclass(frozen, module = "foon")]
pub struct Dataset {
    pub data: Arc<foon::Dataset>,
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
        })
    }

    /// Retrieves the task tree of one goal and checks it against the kitchen.
    ///
    /// goal: a label (from the goal list, else the one finished dish of that
    ///     label), a dict like a kitchen.json entry, or a foon.Object.
    /// algorithm: "ids", "gbfs-success", "gbfs-inputs" (the paper's),
    ///     "optimal" (fewest units, proven), "max-success", "min-cost"
    ///     (needs costs= at load); see foon.ALGORITHMS.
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
    #[pyo3(signature = (goal, algorithm = "optimal", paper = false))]
    fn search(
        &self,
        py: Python<'_>,
        goal: &Bound<'_, PyAny>,
        algorithm: &str,
        paper: bool,
    ) -> PyResult<Py<PyAny>> {
        let goal = convert::goal(goal)?;
        let algorithm = convert::algorithm(algorithm)?;
        let mode = mode(paper);
        let data = &self.data;
        let row = py
            .detach(|| data.search(&goal, algorithm, mode))
            .or_raise()?;
        answer::of_row(py, &self.data, row, mode, false)
    }

    /// Every goal of the goal list with every algorithm, goal by goal, as
    /// `foon experiment` runs them.
    ///
    /// algorithms: names (default: ids, gbfs-success, gbfs-inputs, optimal,
    ///     max-success).
    /// paper: the paper's algorithms as it defines them, and its published
    ///     figures beside ours (Experiment.table(), the rows' "paper_units").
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
        crate::experiment::run(py, &self.data, algorithms, paper, progress)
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
