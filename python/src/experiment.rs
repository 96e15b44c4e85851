//! `Dataset.experiment` and `foon.Experiment`: every goal with every
//! algorithm, run by the library with the GIL released, its rows printed by
//! the library's table and JSON printers.

use crate::convert::json_value;
use crate::errors::OrRaise;
use foon::Row;
use foon::{Algorithm, Mode};
use foon::{print::json, print::table};
use pyo3::exceptions::{PyImportError, PyIndexError};
use pyo3::prelude::*;
use pyo3::types::PyList;
use std::sync::{Arc, Mutex};

/// The rows of an experiment: goals × algorithms, goal by goal, each a
/// foon.TaskTree, foon.CannotMake or foon.NotInFoon. A sequence (len,
/// indexing, iteration); `table()` is `foon experiment`'s table,
/// `to_dicts()`/`to_json()` its `--json` lines, `to_pandas()` a DataFrame
/// of them (pandas is not a dependency: install it to use this).
#[pyclass(frozen, sequence, module = "foon")]
pub struct Experiment {
    data: Arc<foon::Dataset>,
    rows: Vec<Row>,
    algorithms: Vec<Algorithm>,
    mode: Mode,
    paper: bool,
    /// False when it was stopped (Ctrl-C) before the last goal.
    #[pyo3(get)]
    complete: bool,
    /// The goal list it ran: a file's name (the paper's paper_goals.json
    /// for paper=True when the data directory has one).
    #[pyo3(get)]
    goal_list: String,
}

/// Runs the experiment with the GIL released; `progress` (a callable) and
/// Ctrl-C are heard between searches, with the GIL taken back for them.
pub fn run(
    py: Python<'_>,
    data: &Arc<foon::Dataset>,
    algorithms: Vec<Algorithm>,
    paper: bool,
    progress: Option<Py<PyAny>>,
    goals: (Vec<foon::ObjectSpec>, String),
) -> PyResult<Experiment> {
    let mode = crate::dataset::mode(paper);
    let (goals, goal_list) = goals;
    // The first error of the callback, or the KeyboardInterrupt: the run
    // stops at the next goal and raises it.
    let failed: Mutex<Option<PyErr>> = Mutex::new(None);
    let run = py
        .detach(|| {
            data.experiment_on(
                &goals,
                &algorithms,
                mode,
                |done, goal| {
                    if let Some(cb) = &progress {
                        Python::attach(|py| {
                            if let Err(e) = cb.call1(py, (done, goal)) {
                                failed.lock().expect("not poisoned").get_or_insert(e);
                            }
                        });
                    }
                },
                &|| {
                    Python::attach(|py| {
                        if let Err(e) = py.check_signals() {
                            failed.lock().expect("not poisoned").get_or_insert(e);
                        }
                    });
                    failed.lock().expect("not poisoned").is_some()
                },
            )
        })
        .or_raise()?;
    if let Some(e) = failed.into_inner().expect("not poisoned") {
        return Err(e);
    }
    Ok(Experiment {
        data: data.clone(),
        rows: run.rows,
        algorithms,
        mode,
        paper,
        complete: run.complete,
        goal_list,
    })
}

impl Experiment {
    fn json_rows(&self) -> impl Iterator<Item = json::RowJson> + '_ {
        self.rows
            .iter()
            .map(|r| json::row(&self.data.problem, r, self.mode, self.paper, false))
    }
}

#[pymethods]
impl Experiment {
    fn __len__(&self) -> usize {
        self.rows.len()
    }

    fn __getitem__(&self, py: Python<'_>, index: isize) -> PyResult<Py<PyAny>> {
        let n = self.rows.len() as isize;
        let i = if index < 0 { index + n } else { index };
        if i < 0 || i >= n {
            return Err(PyIndexError::new_err("experiment row index out of range"));
        }
        crate::answer::of_row(
            py,
            &self.data,
            self.rows[i as usize].clone(),
            self.mode,
            self.paper,
        )
    }

    /// The rows as a list of answers.
    #[getter]
    fn rows<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let items = self
            .rows
            .iter()
            .map(|r| crate::answer::of_row(py, &self.data, r.clone(), self.mode, self.paper))
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py, items)
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.rows(py)?.try_iter().map(|i| i.into_any())
    }

    /// The algorithms' names, in column order.
    #[getter]
    fn algorithms(&self) -> Vec<&'static str> {
        self.algorithms.iter().map(|a| a.name()).collect()
    }

    /// The table `foon experiment` prints (with paper=True, the paper's
    /// figures beside ours), then why each failing goal or tree fails.
    fn table(&self) -> String {
        table::experiment(&self.data.problem, &self.rows, &self.algorithms, self.paper)
    }

    fn __str__(&self) -> String {
        self.table()
    }

    /// The rows as dicts: the lines of `foon experiment --json`.
    fn to_dicts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.json_rows().collect::<Vec<_>>())
    }

    /// Exactly what `foon experiment --json` prints: one JSON object per line.
    fn to_json(&self) -> String {
        self.json_rows()
            .map(|j| serde_json::to_string(&j).expect("serializable") + "\n")
            .collect()
    }

    /// The rows as a pandas DataFrame, a column per key of to_dicts().
    /// Raises ImportError when pandas is not installed.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            PyImportError::new_err(format!(
                "Experiment.to_pandas needs pandas, which foon does not install: pip install pandas ({e})"
            ))
        })?;
        pandas.getattr("DataFrame")?.call1((self.to_dicts(py)?,))
    }

    fn __repr__(&self) -> String {
        format!(
            "<foon.Experiment: {} rows, {} goals × {}{}>",
            self.rows.len(),
            self.rows.len() / self.algorithms.len().max(1),
            self.algorithms().join(", "),
            if self.complete { "" } else { ", stopped" }
        )
    }
}
