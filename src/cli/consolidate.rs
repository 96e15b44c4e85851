//! `foon consolidate`: candidate trees for one recipe (files), or a folder
//! of candidate sets grouped by recipe, merged into the cheapest executable
//! tree per recipe.

use super::args::DataArgs;
use super::exit::Done;
use super::out::Out;
use clap::{Args, ValueEnum};
use foon::{Algorithm, Error, Input};
use std::path::PathBuf;

#[derive(Args)]
pub struct ConsolidateArgs {
    /// Candidate trees for one recipe, or one folder of candidate sets (1/, 2/, ...) whose files are named by recipe id.
    #[arg(required = true, value_name = "TREES-OR-DIR")]
    trees: Vec<PathBuf>,
    #[command(flatten)]
    data: DataArgs,
    /// Motion costs: the lab's motion_cost.json (a JSON object) or motion<TAB>cost lines; without it every unit costs 1.
    #[arg(long, value_name = "FILE")]
    costs: Option<PathBuf>,
    /// Repair each candidate from the FOON before consolidating.
    #[arg(long)]
    repair: bool,
    /// The search that picks the consolidated tree.
    #[arg(long, short = 'a', default_value = "min-cost", value_parser = ["min-cost", "optimal", "max-success"])]
    algorithm: String,
    /// How to print: a table, or one JSON line per recipe then one of totals.
    #[arg(long, value_enum, default_value = "text")]
    format: ConsolidateFormat,
    /// Also write an HTML report with a picture of each consolidated tree into this folder.
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
}

#[derive(Copy, Clone, ValueEnum, PartialEq, Eq)]
enum ConsolidateFormat {
    Text,
    Json,
}

/// A recipe without an executable consolidated tree is a "no".
pub fn run(a: ConsolidateArgs, out: &mut Out) -> Result<Done, Error> {
    let mut checker = foon::TreeChecker::load(&a.data.inputs(None))?;
    let algorithm: Algorithm = a.algorithm.parse().map_err(Error::Usage)?;
    let costs = match &a.costs {
        Some(c) => checker.read_costs(&Input::from_arg(c.clone()))?,
        None => foon::unit_costs(),
    };
    checker.also_know(&costs);
    if let [dir] = &a.trees[..] {
        super::out::warn_passed_over(std::slice::from_ref(dir), 2);
    }
    let groups = foon::candidates(&a.trees)?;
    let mut rows = Vec::with_capacity(groups.len());
    for (recipe, inputs) in &groups {
        let trees = inputs
            .iter()
            .map(|i| checker.read(i))
            .collect::<Result<Vec<_>, _>>()?;
        let c = checker.consolidate(&trees, &costs, algorithm, a.repair);
        rows.push((recipe.clone(), c));
    }
    match a.format {
        ConsolidateFormat::Text => out.print(&foon::emit::consolidation::table(&rows))?,
        ConsolidateFormat::Json => {
            for (recipe, c) in &rows {
                out.line(&foon::emit::consolidation::json_line(recipe, c))?;
            }
            out.line(&foon::emit::consolidation::totals_json(&rows))?;
        }
    }
    if let Some(dir) = &a.report {
        let heading = format!(
            "Consolidated task trees ({}, {})",
            algorithm,
            if a.repair {
                "candidates repaired"
            } else {
                "candidates as written"
            }
        );
        foon::emit::consolidation::write_report(&rows, &heading, dir)?;
    }
    Ok(if rows.iter().all(|(_, c)| c.tree.is_some()) {
        Done::Yes
    } else {
        Done::No
    })
}
