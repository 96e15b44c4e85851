//! `foon check`: a planner's plan (`--plan`), read back and simulated, or a
//! task tree written elsewhere (`--tree`), checked unit by unit and, with
//! `--repair`, repaired from the FOON.

use super::args::{DataArgs, GoalArgs};
use super::exit::Done;
use super::out::Out;
use clap::{ArgGroup, Args, ValueEnum};
use foon::{Error, Input};
use std::path::PathBuf;

#[derive(Args)]
#[command(group(ArgGroup::new("what").required(true).args(["plan", "tree"])))]
pub struct CheckArgs {
    #[command(flatten)]
    data: DataArgs,
    /// The goal: a label from the goal list, or of a finished dish in the FOON (for --tree: one of the tree's objects; default its last unit's output).
    #[arg(long)]
    goal: Option<String>,
    /// The goal as a JSON object {"label", "states", "ingredients", "container"}.
    #[arg(long, value_name = "JSON", conflicts_with = "goal")]
    goal_json: Option<String>,
    /// The plan: one `(fu-<unit>-...)` action per line, `;` comments (Fast Downward's sas_plan).
    #[arg(long, value_name = "FILE")]
    plan: Option<PathBuf>,
    /// A task tree written elsewhere: a JSON list of units {"input_nodes", "motion_node", "output_nodes"}, FOON text (either dialect) or a JSON FOON; - for standard input.
    #[arg(long, value_name = "FILE")]
    tree: Option<PathBuf>,
    /// With --tree: repair the tree from the FOON and write it to -o in the form it was read in.
    #[arg(long, requires = "tree", requires = "output")]
    repair: bool,
    /// Where --repair writes the repaired tree.
    #[arg(short = 'o', long = "output", value_name = "FILE", requires = "repair")]
    output: Option<PathBuf>,
    /// How to print a tree's check.
    #[arg(long, value_enum, default_value = "text", requires = "tree")]
    format: CheckFormat,
}

#[derive(Copy, Clone, ValueEnum, PartialEq, Eq)]
enum CheckFormat {
    Text,
    Json,
}

/// A plan that does not run, or a tree with faults, is a "no".
pub fn run(a: CheckArgs, out: &mut Out) -> Result<Done, Error> {
    match (&a.plan, &a.tree) {
        (Some(plan), None) => run_plan(&a, plan.clone(), out),
        (None, Some(tree)) => run_tree(&a, tree.clone(), out),
        _ => unreachable!("clap requires exactly one of --plan and --tree"),
    }
}

fn goal_args(a: &CheckArgs) -> GoalArgs {
    GoalArgs {
        goal: a.goal.clone(),
        goal_json: a.goal_json.clone(),
    }
}

fn run_plan(a: &CheckArgs, plan: PathBuf, out: &mut Out) -> Result<Done, Error> {
    if a.goal.is_none() && a.goal_json.is_none() {
        return Err(Error::Usage(
            "check --plan needs --goal or --goal-json".into(),
        ));
    }
    let data = super::exit::kept_to_exit(a.data.load()?);
    let (goal, _) = goal_args(a).resolve(data)?;
    let plan = Input::from_arg(plan);
    let r = data.check_plan(goal, &plan)?;
    out.print(&foon::emit::plan_check::check_result(
        &data.problem,
        &plan.name(),
        &r.steps,
        &r.check,
    ))?;
    Ok(if r.check.is_executable() {
        Done::Yes
    } else {
        Done::No
    })
}

/// The goal of a tree: a label (that object of the tree, when one object
/// has it), or a whole object.
fn tree_goal(a: &CheckArgs) -> Result<Option<foon::check::tree::GoalQuery>, Error> {
    if a.goal.is_none() && a.goal_json.is_none() {
        return Ok(None);
    }
    Ok(match goal_args(a).goal()? {
        foon::Goal::Label(l) => Some(foon::check::tree::GoalQuery::Label(l)),
        foon::Goal::Object(o) => Some(foon::check::tree::GoalQuery::Object(o)),
    })
}

fn run_tree(a: &CheckArgs, tree: PathBuf, out: &mut Out) -> Result<Done, Error> {
    let input = Input::from_arg(tree);
    let inputs = a.data.inputs(None);
    inputs.stdin_once(if matches!(input, Input::Stdin) {
        &["the tree"]
    } else {
        &[]
    })?;
    let checker = foon::TreeChecker::load(&inputs)?;
    let goal = tree_goal(a)?;
    let t = checker.read(&input)?;
    let kitchen = checker.kitchen.is_some();
    if a.repair {
        let output = a.output.as_ref().expect("clap requires -o with --repair");
        let r = checker.repair(&t, goal.as_ref());
        checker.write_tree(&r.tree, output)?;
        let written = output.display().to_string();
        match a.format {
            CheckFormat::Text => {
                out.print(&foon::emit::tree_check::text(&t, &r.before, kitchen))?;
                out.print(&foon::emit::tree_check::fixes_text(&r))?;
                out.line(&format!("repaired tree written to {written}:"))?;
                out.print(&foon::emit::tree_check::text(&r.tree, &r.check, kitchen))?;
                if let Some(line) = foon::emit::tree_check::goal_changed_text(&r) {
                    out.print(&line)?;
                }
            }
            CheckFormat::Json => out.line(
                &serde_json::to_string(&foon::emit::tree_check::repair_json(&t, &r, &written))
                    .expect("a repair serialises"),
            )?,
        }
        return Ok(if r.succeeded() { Done::Yes } else { Done::No });
    }
    let c = checker.check(&t, goal.as_ref());
    match a.format {
        CheckFormat::Text => out.print(&foon::emit::tree_check::text(&t, &c, kitchen))?,
        CheckFormat::Json => out.line(
            &serde_json::to_string(&foon::emit::tree_check::json(&t, &c))
                .expect("a check serialises"),
        )?,
    }
    Ok(if c.sound() { Done::Yes } else { Done::No })
}
