//! The package's functions beside the dataset: `foon.merge`, `foon.lint`,
//! `foon.export_pddl`, and pictures of part of a FOON.

use crate::convert::{self, json_value};
use crate::dataset::{Dataset, inputs, read_options};
use crate::errors::OrRaise;
use foon::print;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

/// Reads subgraphs (FOON files, or directories whose .txt and .json files
/// are read in name order, any form) and writes them merged into one
/// universal FOON at `out` (plain dialect, replaced whole), as `foon
/// merge`. Returns the summary as a dict (files, units_read, unique_units,
/// objects, motions, skipped_units). Raises foon.ParseError with .file and
/// .line at a defect (unless skip_bad_units=True).
#[pyfunction]
#[pyo3(signature = (inputs, out, *, level = 3, skip_bad_units = false, memory_limit = None, identity = "course"))]
pub fn merge<'py>(
    py: Python<'py>,
    inputs: &Bound<'py, PyAny>,
    out: &Bound<'py, PyAny>,
    level: u8,
    skip_bad_units: bool,
    memory_limit: Option<u64>,
    identity: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let inputs = convert::foon_inputs(inputs)?;
    let out = convert::path_of(out)?;
    let opts = read_options(level, skip_bad_units, memory_limit, identity)?;
    let (summary, _) = py
        .detach(|| foon::merge_into(&inputs, &out, opts, |_| {}))
        .or_raise()?;
    json_value(py, &summary)
}

/// Runs every check of a FOON that its inputs allow, as `foon lint`:
/// self-requiring and duplicate units, similar labels, units without
/// outputs, repeated objects; unobtainable objects with a kitchen, unknown
/// motions with a motion list. The arguments are foon.load's (a data
/// directory or FOON file, foon=, kitchen=, motions=, utensils=). Returns a
/// foon.LintReport.
#[pyfunction]
#[pyo3(signature = (path_or_dir = None, *, foon = None, kitchen = None, motions = None, utensils = None, level = 3, skip_bad_units = false, memory_limit = None, identity = "course"))]
#[allow(clippy::too_many_arguments)]
pub fn lint(
    py: Python<'_>,
    path_or_dir: Option<&Bound<'_, PyAny>>,
    foon: Option<&Bound<'_, PyAny>>,
    kitchen: Option<&Bound<'_, PyAny>>,
    motions: Option<&Bound<'_, PyAny>>,
    utensils: Option<&Bound<'_, PyAny>>,
    level: u8,
    skip_bad_units: bool,
    memory_limit: Option<u64>,
    identity: &str,
) -> PyResult<LintReport> {
    let read = read_options(level, skip_bad_units, memory_limit, identity)?;
    let inputs = inputs(
        path_or_dir,
        foon,
        kitchen,
        None,
        motions,
        utensils,
        None,
        read,
    )?;
    let report = py.detach(|| foon::lint(&inputs)).or_raise()?;
    Ok(LintReport { report })
}

/// What `foon.lint` found: `findings` (kind, at, message), `notes` on the
/// checks skipped for want of an input; `str()` is `foon lint`'s text,
/// `to_dict()` its `--json` object.
#[pyclass(frozen, module = "foon")]
pub struct LintReport {
    report: foon::LintReport,
}

/// One defect `foon.lint` found.
#[pyclass(frozen, module = "foon")]
pub struct Finding {
    /// Which check found it, in kebab case: "self-requiring",
    /// "duplicate-unit", "unobtainable", "similar-labels", "unknown-motion",
    /// "no-outputs", "repeated-object".
    #[pyo3(get)]
    kind: &'static str,
    /// "file:line" of the unit concerned, or None.
    #[pyo3(get)]
    at: Option<String>,
    /// What is wrong.
    #[pyo3(get)]
    message: String,
}

#[pymethods]
impl Finding {
    fn __repr__(&self) -> String {
        format!(
            "<Finding {} at {}: {}>",
            self.kind,
            self.at.as_deref().unwrap_or("-"),
            self.message
        )
    }
}

#[pymethods]
impl LintReport {
    /// The findings, grouped by kind.
    #[getter]
    fn findings(&self) -> Vec<Finding> {
        self.report
            .findings
            .iter()
            .map(|f| Finding {
                kind: f.kind.name(),
                at: f.at.clone(),
                message: f.message.clone(),
            })
            .collect()
    }

    /// One sentence per check skipped for want of its input.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.report.notes.clone()
    }

    /// `foon lint --json`'s object: {"findings": [...], "counts": {...}}.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &print::authoring::lint_json(&self.report.findings))
    }

    fn __len__(&self) -> usize {
        self.report.findings.len()
    }

    /// `foon lint --all`'s text: every finding, then the counts.
    fn __str__(&self) -> String {
        print::authoring::lint(&self.report.findings, true)
    }

    fn __repr__(&self) -> String {
        format!("<foon.LintReport: {} findings>", self.report.findings.len())
    }
}

/// Writes a goal's planning task (see Dataset.export_pddl).
pub fn export<'py>(
    py: Python<'py>,
    data: &Arc<foon::Dataset>,
    goal: &Bound<'py, PyAny>,
    out: &Bound<'py, PyAny>,
    consume: bool,
) -> PyResult<Bound<'py, PyDict>> {
    use foon::formats::pddl::Form;
    let (goal, _) = data.goal(&convert::goal(goal)?).or_raise()?;
    let dir = convert::path_of(out)?;
    let form = if consume {
        Form::Consume
    } else {
        Form::DeleteFree
    };
    let w = py
        .detach(|| data.export_pddl(goal, form, &dir))
        .or_raise()?;
    let d = PyDict::new(py);
    d.set_item("domain", w.domain)?;
    d.set_item("problem", w.problem)?;
    d.set_item("actions", w.actions)?;
    d.set_item("propositions", w.propositions)?;
    d.set_item("form", form.name())?;
    d.set_item("cannot_make", data.cannot_make(goal))?;
    Ok(d)
}

/// Writes the planning task of `goal` in `data` as out/domain.pddl and
/// out/problem.pddl, as `foon export pddl`; the same as
/// data.export_pddl(goal, out, consume).
#[pyfunction]
#[pyo3(signature = (data, goal, out, consume = false))]
pub fn export_pddl<'py>(
    py: Python<'py>,
    data: &Bound<'py, Dataset>,
    goal: &Bound<'py, PyAny>,
    out: &Bound<'py, PyAny>,
    consume: bool,
) -> PyResult<Bound<'py, PyDict>> {
    export(py, &data.get().data, goal, out, consume)
}

/// A picture of some units, from Dataset.draw: `to_svg()`, `to_dot()`, and
/// shown in a notebook.
#[pyclass(frozen, module = "foon")]
pub struct Picture {
    picture: print::picture::Picture,
}

impl Picture {
    pub fn new(picture: print::picture::Picture) -> Picture {
        Picture { picture }
    }
}

#[pymethods]
impl Picture {
    /// The picture as SVG, laid out by foon itself (as `foon draw`).
    fn to_svg(&self) -> String {
        print::picture::svg::picture(&self.picture)
    }

    /// The picture as a Graphviz DOT graph.
    fn to_dot(&self) -> String {
        print::picture::dot::picture(&self.picture)
    }

    /// The picture a notebook shows.
    fn _repr_svg_(&self) -> String {
        self.to_svg()
    }

    /// The heading lines.
    #[getter]
    fn title(&self) -> Vec<String> {
        self.picture.title.clone()
    }
}
