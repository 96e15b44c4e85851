//! `Dataset.approx`: a task tree for a recipe the FOON does not hold,
//! adapted by the library from the most similar dishes it does, as `foon
//! approx`.

use crate::convert;
use crate::errors::{OrRaise, usage};
use crate::reported::loads;
use foon::Inputs;
use pyo3::prelude::*;
use std::path::PathBuf;
use std::time::Instant;

/// What `Dataset.approx` found: `to_json()` is `foon approx --format json`,
/// `str()` its text (the candidates as `#` comments, then the best tree as
/// FOON text), `to_svg()` its picture.
#[pyclass(frozen, module = "foon")]
pub struct Approximation {
    json: String,
    text: String,
    svg: Option<String>,
    seconds: f64,
}

#[pymethods]
impl Approximation {
    /// A tree was adapted (the CLI's exit 0).
    #[getter]
    fn found(&self) -> bool {
        self.svg.is_some()
    }

    /// Seconds the approximation took (the JSON's "seconds").
    #[getter]
    fn seconds(&self) -> f64 {
        self.seconds
    }

    /// `foon approx --format json`'s output (without the last newline).
    fn to_json(&self) -> String {
        self.json.clone()
    }

    /// The JSON as Python values.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        loads(py, &self.json)
    }

    /// The best tree as SVG (`foon approx --format svg`), or None when no
    /// tree was adapted.
    fn to_svg(&self) -> Option<String> {
        self.svg.clone()
    }

    fn _repr_svg_(&self) -> Option<String> {
        self.svg.clone()
    }

    fn __str__(&self) -> String {
        self.text.clone()
    }

    fn __bool__(&self) -> bool {
        self.found()
    }

    fn __repr__(&self) -> String {
        format!("<foon.Approximation found={}>", self.found())
    }
}

/// `foon approx --recipe F` or `--ingredients LIST`.
pub fn approx(
    py: Python<'_>,
    data: &foon::Dataset,
    inputs: &Inputs,
    recipe: Option<&Bound<'_, PyAny>>,
    ingredients: Option<String>,
    vectors: Option<&Bound<'_, PyAny>>,
) -> PyResult<Approximation> {
    let recipe = recipe.map(convert::path_of).transpose()?;
    let vectors: Option<PathBuf> = vectors.map(convert::path_of).transpose()?;
    if recipe.is_some() == ingredients.is_some() {
        return Err(usage("approx: give recipe= or ingredients=, one of them"));
    }
    py.detach(|| -> foon::Result<Approximation> {
        let sim = foon::load_similarity(vectors.as_deref())?;
        let approx = data.approximator(inputs, &sim)?;
        let request = match (&recipe, &ingredients) {
            (Some(f), _) => foon::read_recipe(f)?,
            (_, Some(line)) => foon::ApproxRequest::from_line(line)?,
            _ => unreachable!("checked above"),
        };
        let start = Instant::now();
        let answer = approx.approximate(&request);
        let seconds = start.elapsed().as_secs_f64();
        // A table's corrupt vector is known only once read (as the command).
        if let Some(e) = sim.vectors.fault() {
            return Err(e);
        }
        Ok(Approximation {
            json: serde_json::to_string_pretty(&foon::answer_json(&answer, true, seconds))
                .expect("serializable"),
            text: foon::answer_text(&answer),
            svg: foon::answer_svg(&answer),
            seconds,
        })
    })
    .or_raise()
}
