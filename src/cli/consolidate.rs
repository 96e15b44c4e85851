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
    /// A folder holding the lab's motion_transitions.json, physical_state_transitions.json and location_transitions.json; the steps they list are known changes beside the FOON's.
    #[arg(long, value_name = "DIR")]
    transitions: Option<PathBuf>,
    /// Repair each candidate from the FOON before consolidating.
    #[arg(long)]
    repair: bool,
    /// The search that picks the consolidated tree.
    #[arg(long, short = 'a', default_value = "min-cost", value_parser = ["min-cost", "optimal", "max-success"])]
    algorithm: String,
    /// How to print: a table, or one JSON line per recipe then one of totals.
    #[arg(long, value_enum, default_value = "text")]
    format: ConsolidateFormat,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
    /// Also write an HTML report with a picture of each consolidated tree into this folder.
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
}

#[derive(Copy, Clone, ValueEnum, PartialEq, Eq)]
enum ConsolidateFormat {
    Text,
    Json,
}

/// What the lab knows, given to the checker: a cost list's motions, and the
/// three transition lists of a folder.
pub fn know_lab(
    checker: &mut foon::TreeChecker,
    costs: Option<&PathBuf>,
    transitions: Option<&PathBuf>,
) -> Result<(), Error> {
    if let Some(c) = costs {
        let costs = checker.read_costs(&Input::from_arg(c.clone()))?;
        checker.also_know(&costs);
    }
    if let Some(dir) = transitions {
        let lists = foon::read_lab_lists(dir)?;
        checker.know_lab(&lists);
    }
    Ok(())
}

/// A recipe without an executable consolidated tree is a "no".
pub fn run(a: ConsolidateArgs, out: &mut Out) -> Result<Done, Error> {
    let inputs = a.data.inputs(None);
    let mut checker = foon::TreeChecker::load(&inputs)?;
    let algorithm: Algorithm = a.algorithm.parse().map_err(Error::Usage)?;
    let costs = match &a.costs {
        Some(c) => checker.read_costs(&Input::from_arg(c.clone()))?,
        None => foon::unit_costs(),
    };
    checker.also_know(&costs);
    know_lab(&mut checker, None, a.transitions.as_ref())?;
    if let [dir] = &a.trees[..] {
        super::out::warn_passed_over(std::slice::from_ref(dir), 2);
    }
    let groups = foon::candidates(&a.trees)?;
    let mut read = Vec::with_capacity(groups.len());
    for (recipe, files) in &groups {
        let trees = files
            .iter()
            .map(|i| checker.read(i))
            .collect::<Result<Vec<_>, _>>()?;
        read.push((recipe, trees));
    }
    super::args::say_reference(
        &checker.data.reference(
            inputs.uses_example(),
            read.iter()
                .flat_map(|(_, ts)| ts.iter().flat_map(foon::tree_labels)),
        ),
        "the trees",
    );
    let mut rows = Vec::with_capacity(read.len());
    let mut bar = foon::print::term::Progress::new(read.len());
    for (done, (recipe, trees)) in read.into_iter().enumerate() {
        bar.update(done, recipe);
        let c = checker.consolidate(&trees, &costs, algorithm, a.repair);
        rows.push((recipe.clone(), c));
    }
    bar.finish();
    match a.json.or(ConsolidateFormat::Json, a.format) {
        ConsolidateFormat::Text => out.print(&foon::print::consolidation::table(&rows))?,
        ConsolidateFormat::Json => {
            for (recipe, c) in &rows {
                out.line(&foon::print::consolidation::json_line(recipe, c))?;
            }
            out.line(&foon::print::consolidation::totals_json(&rows))?;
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
        let room = |what: &str, need: u64| checker.data.check_memory(what, need);
        foon::write_consolidation_report(&rows, &heading, dir, &room)?;
    }
    Ok(if rows.iter().all(|(_, c)| c.tree.is_some()) {
        Done::Yes
    } else {
        Done::No
    })
}
