//! "Cannot be made", typed: the library's derivation (`CannotMake`) as
//! Python objects — causes citing earlier causes, the blocking objects and
//! the fewest additions — worded by the library's `why_not` printer.

use crate::convert::json_value;
use crate::objects::{Object, Unit};
use foon::{CannotMake, Cite};
use foon::{Outcome, Row};
use pyo3::prelude::*;
use pyo3::types::PyString;
use std::sync::Arc;

/// Why a goal cannot be made. `str(why)` is the CLI's report. `causes` is
/// the derivation for programs: each Cause is an object that cannot be made
/// with the units that make it and the input each lacks; a Lack's `cite`
/// is the 1-based number of the cause that explains that input, or
/// "itself", "cycle", "hidden". `derivation` is the same in sentences, the
/// conclusion last.
#[pyclass(frozen, module = "foon")]
pub struct Why {
    data: Arc<foon::Dataset>,
    /// The answer's row, whose outcome is "cannot be made".
    row: Row,
}

impl Why {
    /// The why of a row that says "cannot be made", else None.
    pub fn of_row(data: &Arc<foon::Dataset>, row: &Row) -> Option<Why> {
        matches!(row.outcome, Outcome::CannotMake { .. }).then(|| Why {
            data: data.clone(),
            row: row.clone(),
        })
    }

    fn why(&self) -> &CannotMake {
        match &self.row.outcome {
            Outcome::CannotMake { why, .. } => why,
            _ => unreachable!("a Why is made of a cannot-make row"),
        }
    }
}

/// One object that cannot be made, with the units that make it.
#[pyclass(frozen, module = "foon")]
pub struct Cause {
    /// The object that cannot be made.
    #[pyo3(get)]
    object: Object,
    /// The units that make it, each with what it lacks; empty when no unit
    /// makes it.
    #[pyo3(get)]
    units: Vec<Py<Lack>>,
}

/// A unit that makes a cause's object, and the required input it lacks.
#[pyclass(frozen, module = "foon")]
pub struct Lack {
    /// The unit.
    #[pyo3(get)]
    unit: Py<Unit>,
    /// The first required input it lacks that the derivation follows.
    #[pyo3(get)]
    lacks: Object,
    /// How that input is accounted for: a cause number (from 1), or
    /// "itself", "cycle", "hidden".
    #[pyo3(get)]
    cite: Py<PyAny>,
    /// The other inputs it lacks that the derivation explains, as
    /// (object, cite) pairs.
    also: Vec<(Object, Py<PyAny>)>,
}

fn cite(py: Python<'_>, c: Cite) -> PyResult<Py<PyAny>> {
    Ok(match c {
        Cite::Itself => PyString::new(py, "itself").into_any().unbind(),
        Cite::Cycle => PyString::new(py, "cycle").into_any().unbind(),
        Cite::Hidden => PyString::new(py, "hidden").into_any().unbind(),
        Cite::Cause(i) => (i + 1).into_pyobject(py)?.into_any().unbind(),
    })
}

#[pymethods]
impl Lack {
    /// The other inputs it lacks that the derivation explains, as
    /// (object, cite) pairs.
    #[getter]
    fn also(&self, py: Python<'_>) -> Vec<(Object, Py<PyAny>)> {
        self.also
            .iter()
            .map(|(o, c)| (o.clone(), c.clone_ref(py)))
            .collect()
    }

    /// The unit's motion.
    #[getter]
    fn motion(&self, py: Python<'_>) -> PyResult<String> {
        self.unit.bind(py).getattr("motion")?.extract()
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "Lack(unit={}, lacks={}, cite={})",
            self.unit.bind(py).repr()?,
            Py::new(py, self.lacks.clone())?.bind(py).repr()?,
            self.cite.bind(py).repr()?
        ))
    }
}

#[pymethods]
impl Cause {
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "Cause(object={}, units={})",
            Py::new(py, self.object.clone())?.bind(py).repr()?,
            self.units.len()
        ))
    }
}

#[pymethods]
impl Why {
    /// The goal that cannot be made.
    #[getter]
    fn goal(&self) -> Object {
        Object::of_id(&self.data, self.why().goal)
    }

    /// The derivation, causes first, each citing only earlier ones; the last
    /// is the goal's.
    #[getter]
    fn causes(&self, py: Python<'_>) -> PyResult<Vec<Cause>> {
        self.why()
            .causes
            .iter()
            .map(|c| {
                let units = c
                    .units
                    .iter()
                    .map(|l| {
                        Py::new(
                            py,
                            Lack {
                                unit: Py::new(
                                    py,
                                    Unit {
                                        data: self.data.clone(),
                                        id: l.unit,
                                    },
                                )?,
                                lacks: Object::of_id(&self.data, l.input),
                                cite: cite(py, l.cite)?,
                                also: l
                                    .also
                                    .iter()
                                    .map(|&(o, c)| Ok((Object::of_id(&self.data, o), cite(py, c)?)))
                                    .collect::<PyResult<_>>()?,
                            },
                        )
                    })
                    .collect::<PyResult<_>>()?;
                Ok(Cause {
                    object: Object::of_id(&self.data, c.object),
                    units,
                })
            })
            .collect()
    }

    /// The derivation in sentences, one per cause; the conclusion last.
    #[getter]
    fn derivation(&self) -> Vec<String> {
        foon::print::why_not::derivation(&self.data.problem, self.why())
    }

    /// Objects on which every route fails.
    #[getter]
    fn blocking(&self) -> Vec<Object> {
        Object::of_ids(&self.data, &self.why().blockers)
    }

    /// The fewest objects to add to the kitchen for the goal to become
    /// possible, where found; else None.
    #[getter]
    fn additions(&self) -> Option<Vec<Object>> {
        self.why()
            .additions
            .as_ref()
            .map(|v| Object::of_ids(&self.data, v))
    }

    /// Objects that cannot be made on chains left out of `causes`.
    #[getter]
    fn hidden(&self) -> usize {
        self.why().hidden
    }

    /// Blocking objects whose chains are left out of `causes`.
    #[getter]
    fn unexplained(&self) -> usize {
        self.why().unexplained
    }

    /// As the `cannot_make` key of `foon search --format json`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let j = foon::print::json::row(
            &self.data.problem,
            &self.row,
            foon::Mode::Sound,
            false,
            false,
        );
        json_value(py, &j.cannot_make)
    }

    /// The report `foon search` prints.
    fn __str__(&self) -> String {
        foon::print::why_not::report(&self.data.problem, self.why())
    }

    fn __repr__(&self) -> String {
        format!(
            "<foon.Why: {}>",
            foon::print::why_not::summary(&self.data.problem, self.why())
        )
    }
}
