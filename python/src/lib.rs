//! The `foon` Python package's native module: a thin layer over the foon
//! library's public API. Each class wraps a library value (the dataset is
//! shared through an `Arc`, never copied); each function converts Python
//! arguments into the library's inputs, calls the library, and converts its
//! answer back. No retrieval, wording or format logic lives here.

mod answer;
mod approx;
mod authoring;
mod convert;
mod dataset;
mod errors;
mod experiment;
mod kitchen;
mod objects;
mod plan;
mod reported;
mod schedule;
mod trees;
mod why;

use pyo3::prelude::*;

/// The native half of the `foon` package; `import foon` re-exports it.
#[pymodule(name = "_foon")]
fn foon_native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<dataset::Dataset>()?;
    m.add_class::<answer::Answer>()?;
    m.add_class::<answer::TaskTree>()?;
    m.add_class::<answer::CannotMake>()?;
    m.add_class::<answer::NotInFoon>()?;
    m.add_class::<why::Why>()?;
    m.add_class::<why::Cause>()?;
    m.add_class::<why::Lack>()?;
    m.add_class::<objects::Object>()?;
    m.add_class::<objects::Unit>()?;
    m.add_class::<experiment::Experiment>()?;
    m.add_class::<authoring::LintReport>()?;
    m.add_class::<authoring::Finding>()?;
    m.add_class::<authoring::Picture>()?;
    m.add_class::<plan::PlanCheck>()?;
    m.add_class::<trees::TreeReport>()?;
    m.add_class::<trees::Consolidation>()?;
    m.add_class::<reported::TreeRepair>()?;
    m.add_class::<approx::Approximation>()?;
    m.add_class::<kitchen::Menu>()?;
    m.add_class::<reported::Meal>()?;
    m.add_class::<reported::ShoppingList>()?;
    m.add_class::<reported::HumanPlan>()?;
    m.add_class::<schedule::Schedule>()?;
    m.add_function(wrap_pyfunction!(authoring::merge, m)?)?;
    m.add_function(wrap_pyfunction!(authoring::lint, m)?)?;
    m.add_function(wrap_pyfunction!(authoring::export_pddl, m)?)?;
    m.add("ALGORITHMS", dataset::algorithm_names())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
