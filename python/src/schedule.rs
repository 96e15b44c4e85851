//! `Dataset.schedule`: who does which unit, and when, as `foon schedule`
//! (the same options, the same JSON, text and timeline SVG).

use crate::convert;
use crate::errors::{OrRaise, usage};
use foon::{Dataset, Goal, Input, ScheduleAsk, ScheduleTree};
use foon::{ScheduleAnswer, ScheduleOutcome};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};
use std::sync::Arc;

/// A schedule, as `foon schedule`: `to_json()` its `--format json`,
/// `str()` its text, `to_svg()` its timeline (`--format svg`).
#[pyclass(frozen, module = "foon")]
pub struct Schedule {
    data: Arc<Dataset>,
    answer: ScheduleAnswer,
    json: String,
}

#[pymethods]
impl Schedule {
    /// A schedule was found (what the CLI's exit 0 says).
    #[getter]
    fn scheduled(&self) -> bool {
        matches!(self.answer.outcome, ScheduleOutcome::Scheduled(_))
    }

    /// `foon schedule --format json`'s output (without the last newline).
    fn to_json(&self) -> String {
        self.json.clone()
    }

    /// The CLI's JSON as Python values (dicts, lists, ...).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::reported::loads(py, &self.json)
    }

    /// The timeline (`foon schedule --format svg`); None when there is no
    /// schedule.
    fn to_svg(&self) -> Option<String> {
        foon::print::schedule::svg(&self.data.problem, &self.answer)
    }

    fn _repr_svg_(&self) -> Option<String> {
        self.to_svg()
    }

    /// The CLI's text: the `#` lines and the table.
    fn __str__(&self) -> String {
        foon::print::schedule::text(&self.data.problem, &self.answer)
    }

    fn __bool__(&self) -> bool {
        self.scheduled()
    }

    fn __repr__(&self) -> String {
        match &self.answer.outcome {
            ScheduleOutcome::Scheduled(p) => format!(
                "<foon.Schedule makespan={} s proven={}>",
                p.schedule.makespan as f64 / 1000.0,
                if p.proven { "True" } else { "False" }
            ),
            _ => "<foon.Schedule scheduled=False>".into(),
        }
    }
}

/// The agents: `"robot,person"` or a list of names.
fn agents(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = value.cast::<PyString>() {
        return s.extract();
    }
    let names: Vec<String> = value
        .extract()
        .map_err(|_| usage("agents: expected \"a,b\" or a list of names"))?;
    Ok(names.join(","))
}

/// A table `{name: number}` or a path, for one list.
fn table(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Input> {
    convert::table_input(value, name)
}

/// `durations`: one list for every agent (a path or `{motion: seconds}`),
/// `{agent: list}` for each agent's own, or a list of either.
fn durations(value: &Bound<'_, PyAny>) -> PyResult<Vec<(Option<String>, Input)>> {
    let mut out = Vec::new();
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        for v in value.try_iter()? {
            out.extend(durations(&v?)?);
        }
        return Ok(out);
    }
    if let Ok(d) = value.cast::<PyDict>() {
        // Numbers: one table; anything else: agent -> its table.
        let per_agent = d.values().iter().any(|v| v.extract::<f64>().is_err());
        if per_agent {
            for (k, v) in d.iter() {
                let k: String = k.extract()?;
                out.push((Some(k.clone()), table(&v, &format!("durations[{k}]"))?));
            }
            return Ok(out);
        }
    }
    out.push((None, table(value, "durations")?));
    Ok(out)
}

/// `agent_motions`: `{agent: path or {motion: rate}}`.
fn agent_motions(value: &Bound<'_, PyAny>) -> PyResult<Vec<(String, Input)>> {
    let d = value
        .cast::<PyDict>()
        .map_err(|_| usage("agent_motions: expected {agent: path or {motion: rate}}"))?;
    let mut out = Vec::new();
    for (k, v) in d.iter() {
        let k: String = k.extract()?;
        out.push((k.clone(), table(&v, &format!("agent_motions[{k}]"))?));
    }
    Ok(out)
}

/// What `Dataset.schedule` was given, beside the dataset and the goals.
pub struct Options<'a, 'py> {
    pub agents: &'a Bound<'py, PyAny>,
    pub durations: Option<&'a Bound<'py, PyAny>>,
    pub agent_motions: Option<&'a Bound<'py, PyAny>>,
    pub algorithm: Option<&'a str>,
    pub human_steps: Option<usize>,
    pub human_rates: Option<&'a Bound<'py, PyAny>>,
    pub max_nodes: u64,
}

/// `foon schedule`.
pub fn schedule(
    py: Python<'_>,
    data: &Arc<Dataset>,
    goals: Vec<Goal>,
    o: Options,
) -> PyResult<Schedule> {
    let tree = match (o.human_steps, o.algorithm) {
        (Some(_), Some(_)) => {
            return Err(usage(
                "schedule: human_steps chooses the tree itself (the most likely); drop algorithm",
            ));
        }
        (Some(m), None) => ScheduleTree::HumanSteps(m),
        (None, Some(a)) => ScheduleTree::Algorithm(convert::algorithm(a)?),
        (None, None) => ScheduleTree::Best,
    };
    let ask = ScheduleAsk {
        agents: agents(o.agents)?,
        durations: o.durations.map(durations).transpose()?.unwrap_or_default(),
        agent_motions: o
            .agent_motions
            .map(agent_motions)
            .transpose()?
            .unwrap_or_default(),
        human_rates: o.human_rates.map(|r| table(r, "human_rates")).transpose()?,
        tree,
        nodes: o.max_nodes,
    };
    let data = data.clone();
    py.detach(move || -> foon::Result<Schedule> {
        let answer = data.schedule_ask(&goals, &ask)?;
        let json =
            serde_json::to_string_pretty(&foon::print::schedule::json(&data.problem, &answer))
                .expect("serializable");
        Ok(Schedule { data, answer, json })
    })
    .or_raise()
}
