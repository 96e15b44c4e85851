//! What a search answers, as Python values: `foon.Answer` and its three
//! kinds — `TaskTree` (a tree, checked), `CannotMake` (the goal cannot be
//! made from the kitchen, with why) and `NotInFoon` (an experiment's goal
//! the FOON lacks). Each holds the library's row and the shared dataset.

use crate::convert::json_value;
use crate::objects::{Object, Unit};
use foon::{Mode, Verdict};
use foon::{Outcome, Row};
use foon::{print, print::json};
use pyo3::prelude::*;
use pyo3::types::PyString;
use std::sync::Arc;

/// One goal searched with one algorithm: the common part of TaskTree,
/// CannotMake and NotInFoon. `to_json()` is exactly `foon search --format
/// json`'s output (the time apart).
#[pyclass(subclass, frozen, module = "foon")]
pub struct Answer {
    pub data: Arc<foon::Dataset>,
    pub row: Row,
    pub mode: Mode,
    /// Add the paper's figures to the JSON (experiment rows under paper=True).
    pub paper: bool,
}

/// The answer of a row as the Python object of its kind.
pub fn of_row(
    py: Python<'_>,
    data: &Arc<foon::Dataset>,
    row: Row,
    mode: Mode,
    paper: bool,
) -> PyResult<Py<PyAny>> {
    let kind = match row.outcome {
        Outcome::Tree { .. } => 0,
        Outcome::CannotMake { .. } => 1,
        Outcome::NotInFoon(_) => 2,
    };
    let base = PyClassInitializer::from(Answer {
        data: data.clone(),
        row,
        mode,
        paper,
    });
    Ok(match kind {
        0 => Py::new(py, base.add_subclass(TaskTree))?.into_any(),
        1 => Py::new(py, base.add_subclass(CannotMake))?.into_any(),
        _ => Py::new(py, base.add_subclass(NotInFoon))?.into_any(),
    })
}

impl Answer {
    fn json(&self, with_tree: bool) -> json::RowJson {
        json::row(
            &self.data.problem,
            &self.row,
            self.mode,
            self.paper,
            with_tree,
        )
    }

    /// The picture the CLI's `--format svg`/`dot` draws for this answer.
    fn picture(&self) -> PyResult<print::picture::Picture> {
        let p = &self.data.problem;
        match &self.row.outcome {
            Outcome::Tree {
                goal,
                found,
                verdict,
                ..
            } => Ok(print::picture::of_tree(
                p,
                *goal,
                self.row.algorithm,
                &found.tree,
                verdict,
            )),
            Outcome::CannotMake { why, .. } => Ok(print::picture::cannot_make(p, why)),
            Outcome::NotInFoon(e) => Err(crate::errors::to_py(foon::Error::Goal(e.clone()))),
        }
    }

    fn tree(&self) -> (&foon::Found, &Verdict) {
        match &self.row.outcome {
            Outcome::Tree { found, verdict, .. } => (found, verdict),
            _ => unreachable!("a TaskTree holds a tree"),
        }
    }
}

#[pymethods]
impl Answer {
    /// The goal as asked for.
    #[getter]
    fn goal(&self) -> Object {
        Object::of_spec(self.row.goal.clone())
    }

    /// The algorithm's name.
    #[getter]
    fn algorithm(&self) -> &'static str {
        self.row.algorithm.name()
    }

    /// "sound" or "paper" (the exact searches are always "sound").
    #[getter]
    fn mode(&self) -> &'static str {
        foon::effective_mode(self.row.algorithm, self.mode)
    }

    /// Whether there is a tree and it runs from the kitchen.
    #[getter]
    fn executable(&self) -> bool {
        self.row.executable()
    }

    /// Whether the goal can be made from the kitchen at all.
    #[getter]
    fn reachable(&self) -> bool {
        self.row.reachable()
    }

    /// Time of the search and its check, in seconds.
    #[getter]
    fn seconds(&self) -> f64 {
        self.row.seconds
    }

    /// The answer as a dict: the keys of `foon search --format json`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.json(true))
    }

    /// Exactly what `foon search --format json` prints (without its final
    /// newline).
    fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.json(true)).expect("serializable")
    }

    /// The picture as SVG, as `foon search --format svg` draws it (for a
    /// goal that cannot be made, a picture that says why).
    fn to_svg(&self) -> PyResult<String> {
        Ok(print::picture::svg::picture(&self.picture()?))
    }

    /// The picture as a Graphviz DOT graph, as `foon search --format dot`.
    fn to_dot(&self) -> PyResult<String> {
        Ok(print::picture::dot::picture(&self.picture()?))
    }

    /// The picture a notebook shows; none for a goal not in the FOON.
    fn _repr_svg_(&self) -> Option<String> {
        self.to_svg().ok()
    }

    /// True for a tree, False for "cannot be made" or a goal not in the FOON.
    fn __bool__(&self) -> bool {
        matches!(self.row.outcome, Outcome::Tree { .. })
    }
}

/// A task tree: the units a robot performs, in order, to make the goal,
/// checked against the kitchen. `units` are in display order (the execution
/// order when executable); `order` is the execution order, or None when the
/// tree cannot run (only the paper's algorithms in paper mode return such
/// trees; `why` then says what blocks it).
#[pyclass(extends = Answer, frozen, module = "foon")]
pub struct TaskTree;

fn base<'a, T: pyo3::PyClass<BaseType = Answer>>(slf: &'a Bound<'_, T>) -> &'a Answer {
    slf.as_super().get()
}

#[pymethods]
impl TaskTree {
    /// The units in display order: as `tree` in `foon search --format json`.
    #[getter]
    fn units(slf: &Bound<'_, Self>) -> Vec<Unit> {
        let a = base(slf);
        let (found, verdict) = a.tree();
        Unit::of_ids(&a.data, &print::display_order(&found.tree, verdict))
    }

    /// The execution order, or None when the tree cannot run.
    #[getter]
    fn order(slf: &Bound<'_, Self>) -> Option<Vec<Unit>> {
        let a = base(slf);
        match a.tree().1 {
            Verdict::Executable { order } => Some(Unit::of_ids(&a.data, order)),
            Verdict::Blocked(_) => None,
        }
    }

    /// The product of the success rates of the tree's motions.
    #[getter]
    fn probability(slf: &Bound<'_, Self>) -> f64 {
        let a = base(slf);
        a.tree().0.tree.probability(&a.data.problem)
    }

    /// For IDS, the depth bound at which it stopped; else None.
    #[getter]
    fn depth(slf: &Bound<'_, Self>) -> Option<u32> {
        base(slf).tree().0.depth
    }

    /// The optimum an exact search proved (units for "optimal",
    /// -ln(probability) for "max-success", the cost for "min-cost"); else None.
    #[getter]
    fn cost(slf: &Bound<'_, Self>) -> Option<f64> {
        base(slf).tree().0.cost
    }

    /// True when backtracking ran out of budget and the strict search answered.
    #[getter]
    fn strict(slf: &Bound<'_, Self>) -> bool {
        base(slf).tree().0.strict
    }

    /// Why the tree cannot run, in one line; None when it is executable.
    #[getter]
    fn why(slf: &Bound<'_, Self>) -> Option<String> {
        let a = base(slf);
        if a.row.executable() {
            return None;
        }
        print::why_not::why(&a.data.problem, &a.row)
    }

    /// The tree as FOON text in display order, as `foon search --format foon`.
    fn to_foon(slf: &Bound<'_, Self>) -> String {
        let a = base(slf);
        let (found, verdict) = a.tree();
        let mut text = String::new();
        foon::formats::foon_text::write_units(
            &a.data.problem.foon,
            &print::display_order(&found.tree, verdict),
            &mut text,
        );
        text
    }

    /// The tree as `foon search` prints it for people.
    fn __str__(slf: &Bound<'_, Self>) -> String {
        let a = base(slf);
        let (found, verdict) = a.tree();
        let order = print::display_order(&found.tree, verdict);
        print::text::search_result(&a.data.problem, &a.row, a.mode, found, verdict, &order)
    }

    fn __len__(slf: &Bound<'_, Self>) -> usize {
        base(slf).tree().0.tree.units.len()
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        let a = base(slf);
        let (found, verdict) = a.tree();
        format!(
            "<foon.TaskTree {:?} {}: {} units, {}, p={}>",
            a.row.goal.label,
            a.row.algorithm,
            found.tree.units.len(),
            if verdict.is_executable() {
                "executable"
            } else {
                "NOT executable"
            },
            print::readable::probability(found.tree.probability(&a.data.problem))
        )
    }
}

/// The goal cannot be made from this kitchen: `why` holds the typed
/// derivation, the blocking objects and the fewest additions. A value, not
/// an exception (it is falsy).
#[pyclass(extends = Answer, frozen, module = "foon")]
pub struct CannotMake;

#[pymethods]
impl CannotMake {
    /// Why: the derivation, the blocking objects, the fewest additions.
    #[getter]
    fn why(slf: &Bound<'_, Self>) -> crate::why::Why {
        let a = base(slf);
        crate::why::Why::of_row(&a.data, &a.row).expect("a CannotMake holds why")
    }

    /// The fewest objects to add to the kitchen for the goal to become
    /// possible, where found; else None. The same as why.additions.
    #[getter]
    fn additions(slf: &Bound<'_, Self>) -> Option<Vec<Object>> {
        let a = base(slf);
        match &a.row.outcome {
            Outcome::CannotMake { why, .. } => {
                why.additions.as_ref().map(|v| Object::of_ids(&a.data, v))
            }
            _ => unreachable!("a CannotMake holds why"),
        }
    }

    /// No tree: an empty list, so code that walks `.units` needs no case.
    #[getter]
    fn units(_slf: &Bound<'_, Self>) -> Vec<Unit> {
        Vec::new()
    }

    fn __str__(slf: &Bound<'_, Self>) -> String {
        let a = base(slf);
        match &a.row.outcome {
            Outcome::CannotMake { why, .. } => print::why_not::report(&a.data.problem, why),
            _ => unreachable!("a CannotMake holds why"),
        }
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        let a = base(slf);
        format!(
            "<foon.CannotMake {:?} {}: {}>",
            a.row.goal.label,
            a.row.algorithm,
            print::why_not::why(&a.data.problem, &a.row).unwrap_or_default()
        )
    }
}

/// An experiment's goal that the FOON does not have (`message` says what is
/// close). A search raises foon.GoalError instead.
#[pyclass(extends = Answer, frozen, module = "foon")]
pub struct NotInFoon;

#[pymethods]
impl NotInFoon {
    /// What is wrong and what is close.
    #[getter]
    fn message<'py>(slf: &Bound<'py, Self>) -> Bound<'py, PyString> {
        let a = base(slf);
        let text = match &a.row.outcome {
            Outcome::NotInFoon(e) => e.to_string(),
            _ => unreachable!("a NotInFoon holds the error"),
        };
        PyString::new(slf.py(), &text)
    }

    /// No tree: an empty list.
    #[getter]
    fn units(_slf: &Bound<'_, Self>) -> Vec<Unit> {
        Vec::new()
    }

    fn __repr__(slf: &Bound<'_, Self>) -> String {
        format!("<foon.NotInFoon {:?}>", base(slf).row.goal.label)
    }
}
