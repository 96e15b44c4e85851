//! `Dataset.check_tree`, `Dataset.repair_tree` and `Dataset.consolidate`:
//! trees written elsewhere, checked, repaired and consolidated by the
//! library's `TreeChecker`, as `foon check --tree` and `foon consolidate`.

use crate::convert;
use crate::errors::{OrRaise, usage};
use crate::objects::Object;
use crate::reported::{TreeRepair, loads};
use foon::GoalQuery;
use foon::ObjectSpec;
use foon::TreeFile;
use foon::{Inputs, TreeChecker};
use foon::{print::consolidation, print::tree_check};
use pyo3::prelude::*;

/// What `Dataset.check_tree` found, as `foon check --tree F`: `to_json()`
/// is its `--format json` line, `str()` its text.
#[pyclass(frozen, module = "foon")]
pub struct TreeReport {
    json: String,
    text: String,
    sound: bool,
    executable: bool,
    at_hand: Vec<ObjectSpec>,
}

#[pymethods]
impl TreeReport {
    /// No faults: every unit well formed, every input there when it runs,
    /// every change one the FOON makes (the CLI's exit 0).
    #[getter]
    fn sound(&self) -> bool {
        self.sound
    }

    /// The tree's units run, from the kitchen (or what is at hand).
    #[getter]
    fn executable(&self) -> bool {
        self.executable
    }

    /// The faults, as the JSON's "faults": dicts with unit, line, kind,
    /// message, object.
    #[getter]
    fn faults<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.to_dict(py)?.get_item("faults")
    }

    /// What the tree takes without making it: from the kitchen, or its
    /// shopping list when no kitchen is given.
    #[getter]
    fn at_hand(&self) -> Vec<Object> {
        self.at_hand.iter().cloned().map(Object::of_spec).collect()
    }

    /// `foon check --tree F --format json`'s line (without the newline).
    fn to_json(&self) -> String {
        self.json.clone()
    }

    /// The JSON as Python values.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        loads(py, &self.json)
    }

    fn __str__(&self) -> String {
        self.text.clone()
    }

    fn __bool__(&self) -> bool {
        self.sound
    }

    fn __repr__(&self) -> String {
        format!(
            "<foon.TreeReport sound={} executable={}>",
            self.sound, self.executable
        )
    }
}

/// What `Dataset.consolidate` found, as `foon consolidate --format json`:
/// one row per recipe (`rows`), then the totals; `str()` is the table.
#[pyclass(frozen, module = "foon")]
pub struct Consolidation {
    lines: Vec<String>,
    totals: String,
    table: String,
    all_made: bool,
}

#[pymethods]
impl Consolidation {
    /// One dict per recipe, the CLI's JSON lines in its order.
    #[getter]
    fn rows<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.lines.iter().map(|l| loads(py, l)).collect()
    }

    /// The CLI's last JSON line, the totals.
    #[getter]
    fn totals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        loads(py, &self.totals)
    }

    /// Every recipe has an executable consolidated tree (the CLI's exit 0).
    #[getter]
    fn all_made(&self) -> bool {
        self.all_made
    }

    /// The CLI's JSON output: the rows' lines, then the totals' (joined by
    /// newlines, without the last one).
    fn to_json(&self) -> String {
        let mut all = self.lines.clone();
        all.push(self.totals.clone());
        all.join("\n")
    }

    fn __len__(&self) -> usize {
        self.lines.len()
    }

    fn __str__(&self) -> String {
        self.table.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "<foon.Consolidation {} recipes, all_made={}>",
            self.lines.len(),
            self.all_made
        )
    }
}

/// The inputs a checker loads: the dataset's, with the kitchen the trees
/// run from when one is given, and no costs (as `foon check` reads them).
pub fn checker_inputs(inputs: &Inputs, kitchen: Option<&Bound<'_, PyAny>>) -> PyResult<Inputs> {
    let mut i = inputs.clone();
    i.costs = None;
    if let Some(k) = kitchen {
        i.kitchen = Some(convert::objects_input(k, "kitchen")?);
    }
    Ok(i)
}

/// A tree's goal: a label (that object of the tree) or a whole object.
fn goal_query(goal: Option<&Bound<'_, PyAny>>) -> PyResult<Option<GoalQuery>> {
    Ok(match goal.map(convert::goal).transpose()? {
        None => None,
        Some(foon::Goal::Label(l)) => Some(GoalQuery::Label(l)),
        Some(foon::Goal::Object(o)) => Some(GoalQuery::Object(o)),
    })
}

/// Loads the checker and reads the tree (the GIL released), then answers
/// with `answer`: what `check` and `repair` share.
fn with_tree<T: Send>(
    py: Python<'_>,
    inputs: Inputs,
    tree: &Bound<'_, PyAny>,
    goal: Option<&Bound<'_, PyAny>>,
    answer: impl FnOnce(&TreeChecker, &TreeFile, Option<&GoalQuery>) -> foon::Result<T> + Send,
) -> PyResult<T> {
    let goal = goal_query(goal)?;
    let input = convert::file_input(tree)?;
    py.detach(|| -> foon::Result<T> {
        let checker = TreeChecker::load(&inputs)?;
        let t = checker.read(&input)?;
        answer(&checker, &t, goal.as_ref())
    })
    .or_raise()
}

/// `foon check --tree`.
pub fn check(
    py: Python<'_>,
    inputs: Inputs,
    tree: &Bound<'_, PyAny>,
    goal: Option<&Bound<'_, PyAny>>,
) -> PyResult<TreeReport> {
    with_tree(py, inputs, tree, goal, |checker, t, goal| {
        let c = checker.check(t, goal);
        // The JSON of `check --tree --format json`: the check, then what to
        // tell a language model.
        let v = foon::print::feedback::CheckWithFeedback {
            check: tree_check::json(t, &c),
            feedback: foon::print::feedback::json(&t.units, &c, &checker.advise(t, &c)),
        };
        Ok(TreeReport {
            json: serde_json::to_string(&v).expect("a check serialises"),
            text: tree_check::text(t, &c, checker.kitchen.is_some()),
            sound: c.sound(),
            executable: c.executable(),
            at_hand: c.at_hand.clone(),
        })
    })
}

/// `foon check --tree --repair -o`.
pub fn repair(
    py: Python<'_>,
    inputs: Inputs,
    tree: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    goal: Option<&Bound<'_, PyAny>>,
) -> PyResult<TreeRepair> {
    let out = convert::path_of(out)?;
    with_tree(py, inputs, tree, goal, |checker, t, goal| {
        let r = checker.repair(t, goal);
        checker.write_tree(&r.tree, &out)?;
        let written = out.display().to_string();
        let v = foon::print::repair_left::RepairWithLeft {
            repair: tree_check::repair_json(t, &r, &written),
            left: foon::print::repair_left::json(&r),
        };
        Ok(TreeRepair {
            json: serde_json::to_string(&v).expect("a repair serialises"),
            text: tree_check::fixes_text(&r),
            yes: r.succeeded(),
        })
    })
}

/// `foon consolidate`.
pub fn consolidate(
    py: Python<'_>,
    inputs: Inputs,
    trees: &Bound<'_, PyAny>,
    costs: Option<&Bound<'_, PyAny>>,
    repair: bool,
    algorithm: &str,
) -> PyResult<Consolidation> {
    let paths: Vec<std::path::PathBuf> = if trees.is_instance_of::<pyo3::types::PyList>()
        || trees.is_instance_of::<pyo3::types::PyTuple>()
    {
        trees
            .try_iter()?
            .map(|p| convert::path_of(&p?))
            .collect::<PyResult<_>>()?
    } else {
        vec![convert::path_of(trees)?]
    };
    let algorithm = convert::algorithm(algorithm)?;
    if !matches!(
        algorithm,
        foon::Algorithm::MinCost | foon::Algorithm::Optimal | foon::Algorithm::MaxSuccess
    ) {
        return Err(usage(format!(
            "consolidate: algorithm {algorithm}: expected min-cost, optimal or max-success"
        )));
    }
    let costs = costs
        .map(|c| convert::table_input(c, "costs"))
        .transpose()?;
    py.detach(|| -> foon::Result<Consolidation> {
        let mut checker = TreeChecker::load(&inputs)?;
        let costs = match &costs {
            Some(c) => checker.read_costs(c)?,
            None => foon::unit_costs(),
        };
        checker.also_know(&costs);
        let mut rows = Vec::new();
        for (recipe, inputs) in foon::candidates(&paths)? {
            let trees = inputs
                .iter()
                .map(|i| checker.read(i))
                .collect::<foon::Result<Vec<_>>>()?;
            let c = checker.consolidate(&trees, &costs, algorithm, repair);
            rows.push((recipe, c));
        }
        Ok(Consolidation {
            lines: rows
                .iter()
                .map(|(r, c)| consolidation::json_line(r, c))
                .collect(),
            totals: consolidation::totals_json(&rows),
            table: consolidation::table(&rows),
            all_made: rows.iter().all(|(_, c)| c.tree.is_some()),
        })
    })
    .or_raise()
}
