//! Objects and units as Python sees them: an `Object` is the library's
//! `ObjectSpec` (label, states, ingredients, container, as in
//! `kitchen.json`); a `Unit` is a view of one functional unit of the shared
//! dataset, read from the graph when asked.

use crate::convert::json_value;
use foon::{ObjId, ObjectSpec, UnitId};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

/// An object in a state: `label`, `states`, `ingredients`, `container`, as
/// an entry of `kitchen.json`. Immutable and hashable; `to_dict()` gives the
/// `kitchen.json` entry, and `Object(label, states=..., ...)` makes one to
/// use as a goal or in a kitchen.
#[pyclass(frozen, eq, hash, module = "foon")]
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Object {
    spec: HashableSpec,
}

/// `ObjectSpec` with the hash its equality implies.
#[derive(Clone, PartialEq, Eq)]
struct HashableSpec(ObjectSpec);

impl std::hash::Hash for HashableSpec {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        let s = &self.0;
        (&s.label, &s.states, &s.ingredients, &s.container).hash(h);
    }
}

impl Object {
    /// The Python object of a spec.
    pub fn of_spec(spec: ObjectSpec) -> Object {
        Object {
            spec: HashableSpec(spec),
        }
    }

    /// The Python object of an object of the dataset's graph.
    pub fn of_id(data: &foon::Dataset, id: ObjId) -> Object {
        let f = &data.problem.foon;
        Object::of_spec(f.object(id).to_spec(&f.names))
    }

    /// The objects of a list of ids.
    pub fn of_ids(data: &foon::Dataset, ids: &[ObjId]) -> Vec<Object> {
        ids.iter().map(|&o| Object::of_id(data, o)).collect()
    }

    /// The library's spec.
    pub fn spec(&self) -> &ObjectSpec {
        &self.spec.0
    }
}

#[pymethods]
impl Object {
    #[new]
    #[pyo3(signature = (label, states = Vec::new(), ingredients = Vec::new(), container = None))]
    fn new(
        label: String,
        states: Vec<String>,
        ingredients: Vec<String>,
        container: Option<String>,
    ) -> Object {
        Object::of_spec(ObjectSpec {
            label,
            states,
            ingredients,
            container,
        })
    }

    /// The object's name.
    #[getter]
    fn label(&self) -> &str {
        &self.spec().label
    }

    /// Its states, in the order written.
    #[getter]
    fn states(&self) -> Vec<String> {
        self.spec().states.clone()
    }

    /// What it contains.
    #[getter]
    fn ingredients(&self) -> Vec<String> {
        self.spec().ingredients.clone()
    }

    /// What it is in, or None.
    #[getter]
    fn container(&self) -> Option<&str> {
        self.spec().container.as_deref()
    }

    /// The object as a `kitchen.json` entry: a dict with `label`, `states`,
    /// `ingredients`, `container`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, self.spec())
    }

    fn __repr__(&self) -> String {
        let s = self.spec();
        let mut r = format!("Object({:?}", s.label);
        if !s.states.is_empty() {
            r += &format!(", states={:?}", s.states);
        }
        if !s.ingredients.is_empty() {
            r += &format!(", ingredients={:?}", s.ingredients);
        }
        if let Some(c) = &s.container {
            r += &format!(", container={c:?}");
        }
        r + ")"
    }
}

/// One functional unit of the dataset: a `motion` with its `inputs` and
/// `outputs`. A view: it holds the dataset, not a copy of the unit.
#[pyclass(frozen, module = "foon")]
pub struct Unit {
    pub data: Arc<foon::Dataset>,
    pub id: UnitId,
}

impl Unit {
    /// The views of a list of units.
    pub fn of_ids(data: &Arc<foon::Dataset>, ids: &[UnitId]) -> Vec<Unit> {
        ids.iter()
            .map(|&id| Unit {
                data: data.clone(),
                id,
            })
            .collect()
    }
}

#[pymethods]
impl Unit {
    /// The unit's id in the FOON: its order of first occurrence, from 0.
    #[getter]
    fn id(&self) -> u32 {
        self.id.0
    }

    /// The motion's name.
    #[getter]
    fn motion(&self) -> String {
        self.data.problem.foon.motion_name(self.id).to_string()
    }

    /// The input objects, as the unit lists them.
    #[getter]
    fn inputs(&self) -> Vec<Object> {
        Object::of_ids(&self.data, self.data.problem.foon.inputs(self.id))
    }

    /// The output objects, as the unit lists them.
    #[getter]
    fn outputs(&self) -> Vec<Object> {
        Object::of_ids(&self.data, self.data.problem.foon.outputs(self.id))
    }

    /// The inputs the unit needs to run (utensils apart, by the utensil rule).
    #[getter]
    fn required(&self) -> Vec<Object> {
        Object::of_ids(&self.data, self.data.problem.required(self.id))
    }

    /// The motion's success rate.
    #[getter]
    fn success(&self) -> f64 {
        self.data.problem.success(self.id)
    }

    /// Where the unit was written: `file:line` of its motion.
    #[getter]
    fn at(&self) -> String {
        self.data.problem.foon.locate(self.id)
    }

    /// The unit as in the `tree` of `foon search --format json`: a dict with
    /// `motion`, `inputs` and `outputs`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &foon::print::json::unit(&self.data.problem, self.id))
    }

    /// The unit as FOON text (plain dialect).
    fn to_foon(&self) -> String {
        let mut text = String::new();
        foon::formats::foon_text::write_units(&self.data.problem.foon, &[self.id], &mut text);
        text
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<Unit>() {
            Ok(o) => {
                let o = o.get();
                Arc::ptr_eq(&self.data, &o.data) && self.id == o.id
            }
            Err(_) => false,
        }
    }

    fn __hash__(&self) -> u64 {
        (Arc::as_ptr(&self.data) as u64).wrapping_mul(31) ^ u64::from(self.id.0)
    }

    fn __repr__(&self) -> String {
        let f = &self.data.problem.foon;
        let list = |v: &[ObjId]| -> String {
            v.iter()
                .map(|&o| f.describe(o))
                .collect::<Vec<_>>()
                .join(", ")
        };
        format!(
            "<Unit {} {:?}: {} -> {}>",
            self.id.0,
            f.motion_name(self.id),
            list(f.inputs(self.id)),
            list(f.outputs(self.id))
        )
    }
}

/// A dict for a `kitchen.json` entry given as an Object, or the dict itself.
pub fn spec_of(value: &Bound<'_, PyAny>) -> PyResult<ObjectSpec> {
    if let Ok(o) = value.cast::<Object>() {
        return Ok(o.get().spec().clone());
    }
    if value.cast::<PyDict>().is_ok() {
        return crate::convert::from_json(value, "an object").map_err(|e| {
            crate::errors::usage(format!(
                "{e}; expected {{\"label\", \"states\", \"ingredients\", \"container\"}}"
            ))
        });
    }
    Err(crate::errors::usage(format!(
        "expected an object: a foon.Object or a dict {{\"label\", \"states\", \"ingredients\", \"container\"}}, got {}",
        value.get_type().name()?
    )))
}
