//! The kitchen's questions, asked of the library as the CLI asks them:
//! `foon menu`, `foon search --goal A --goal B` (a meal), `foon shop`,
//! `foon search --human-steps M`.

use crate::convert;
use crate::errors::{OrRaise, usage};
use crate::reported::{HumanPlan, Meal, ShoppingList, loads};
use foon::Dishes;
use foon::HumanOutcome;
use foon::MealOutcome;
use foon::Shopping;
use foon::print::kitchen;
use foon::{Algorithm, Goal};
use pyo3::prelude::*;

/// Every dish the kitchen can make and the ones it cannot, as `foon menu`:
/// `dishes` are its `--format json` lines, `str()` its table, `report()`
/// its `--format report`.
#[pyclass(frozen, module = "foon")]
pub struct Menu {
    lines: Vec<String>,
    table: String,
    report: String,
}

#[pymethods]
impl Menu {
    /// One dict per dish, the CLI's JSON lines in its order.
    #[getter]
    fn dishes<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.lines.iter().map(|l| loads(py, l)).collect()
    }

    /// `foon menu --format json`'s output (lines joined, without the last
    /// newline).
    fn to_json(&self) -> String {
        self.lines.join("\n")
    }

    /// Every dish in full: the optimal tree's steps, or why not and the
    /// fewest additions (`foon menu --format report`).
    fn report(&self) -> String {
        self.report.clone()
    }

    fn __len__(&self) -> usize {
        self.lines.len()
    }

    fn __str__(&self) -> String {
        self.table.clone()
    }

    fn __repr__(&self) -> String {
        format!("<foon.Menu {} dishes>", self.lines.len())
    }
}

/// Goals from a Python list (or one goal).
pub fn goals(value: &Bound<'_, PyAny>) -> PyResult<Vec<Goal>> {
    if value.is_instance_of::<pyo3::types::PyList>()
        || value.is_instance_of::<pyo3::types::PyTuple>()
    {
        value.try_iter()?.map(|g| convert::goal(&g?)).collect()
    } else {
        Ok(vec![convert::goal(value)?])
    }
}

/// `foon menu` (`--all`: every finished dish instead of the goal list).
pub fn menu(py: Python<'_>, data: &foon::Dataset, all: bool) -> Menu {
    py.detach(|| {
        let p = &data.problem;
        let menu = data.menu(if all { Dishes::Finished } else { Dishes::Goals });
        Menu {
            lines: menu
                .dishes
                .iter()
                .map(|d| serde_json::to_string(&kitchen::dish_json(p, d)).expect("serializable"))
                .collect(),
            table: kitchen::menu_table(p, &menu),
            report: kitchen::menu_report(p, &menu),
        }
    })
}

/// `foon search --goal A --goal B …`.
pub fn meal(
    py: Python<'_>,
    data: &foon::Dataset,
    goals: Vec<Goal>,
    algorithm: Algorithm,
    mode: foon::Mode,
) -> PyResult<Meal> {
    py.detach(|| -> foon::Result<Meal> {
        let p = &data.problem;
        let row = data.meal(&goals, algorithm, mode)?;
        Ok(Meal {
            json: serde_json::to_string_pretty(&kitchen::meal_json(p, &row)).expect("serializable"),
            text: kitchen::meal_text(p, &row),
            yes: matches!(row.outcome, MealOutcome::Tree { .. }),
        })
    })
    .or_raise()
}

/// `foon shop`.
pub fn shop(
    py: Python<'_>,
    data: &foon::Dataset,
    goals: Vec<Goal>,
    prices: Option<&Bound<'_, PyAny>>,
) -> PyResult<ShoppingList> {
    let prices = prices.map(convert::file_input).transpose()?;
    py.detach(|| -> foon::Result<ShoppingList> {
        let prices = match &prices {
            Some(input) => foon::read_prices(input)?,
            None => Default::default(),
        };
        let list = data.shop(&goals, &prices)?;
        let p = &data.problem;
        Ok(ShoppingList {
            json: serde_json::to_string_pretty(&kitchen::shop_json(p, &list))
                .expect("serializable"),
            text: kitchen::shop_text(p, &list),
            yes: matches!(list.shopping, Shopping::Buy(_)),
        })
    })
    .or_raise()
}

/// `foon search --human-steps M` (`--human-rates`, `--human-sweep`).
pub fn human_steps(
    py: Python<'_>,
    data: &foon::Dataset,
    goals: Vec<Goal>,
    m: usize,
    human_rates: Option<&Bound<'_, PyAny>>,
    sweep: bool,
) -> PyResult<HumanPlan> {
    let human_rates = human_rates
        .map(|r| convert::table_input(r, "human_rates"))
        .transpose()?;
    py.detach(|| -> foon::Result<HumanPlan> {
        let p = &data.problem;
        let human_rates = human_rates
            .as_ref()
            .map(foon::read_human_rates)
            .transpose()?;
        let rates = data.rates(human_rates.as_ref());
        let plan = data.human_steps(&goals, &rates, m)?;
        Ok(HumanPlan {
            json: serde_json::to_string_pretty(&kitchen::human_json(p, &rates, &plan, sweep))
                .expect("serializable"),
            text: kitchen::human_text(p, &rates, &plan, sweep),
            yes: matches!(plan.outcome, HumanOutcome::Sweep(_)),
        })
    })
    .or_raise()
}

/// The CLI's refusals of `--human-steps` with another search or the
/// paper's mode: the search is exact and for the most likely tree.
pub fn human_algorithm(algorithm: Option<&str>, paper: bool) -> PyResult<()> {
    if let Some(a) = algorithm.filter(|&a| a != "max-success") {
        return Err(usage(format!(
            "human_steps searches for the most likely tree (max-success), not {a}"
        )));
    }
    if paper {
        return Err(usage(
            "human_steps is an exact search: it has no paper mode",
        ));
    }
    Ok(())
}
