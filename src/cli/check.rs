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
    #[arg(
        short = 'o',
        long = "out",
        visible_alias = "output",
        value_name = "FILE",
        requires = "repair"
    )]
    output: Option<PathBuf>,
    /// With --tree: motion costs (the lab's motion_cost.json or motion<TAB>cost lines); the motions they list are known.
    #[arg(long, value_name = "FILE", requires = "tree")]
    costs: Option<PathBuf>,
    /// With --tree: a folder holding the lab's motion_transitions.json, physical_state_transitions.json and location_transitions.json; the steps they list are known changes beside the FOON's.
    #[arg(long, value_name = "DIR", requires = "tree")]
    transitions: Option<PathBuf>,
    /// With --tree: a recipe file {"id", "type", "ingredients": [{"object", "state"}]} (as `approx --recipe` reads); the ingredients it asks for that the tree never uses are reported.
    #[arg(long, value_name = "FILE", requires = "tree")]
    recipe: Option<PathBuf>,
    /// How to print the check: for people, one JSON object, or (with --tree) instructions for a language model.
    #[arg(long, value_enum, default_value = "text")]
    format: CheckFormat,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
}

#[derive(Copy, Clone, ValueEnum, PartialEq, Eq)]
enum CheckFormat {
    Text,
    Json,
    /// One instruction per fault, for a language model to act on.
    Feedback,
}

/// A plan that does not run, or a tree with faults, is a "no".
pub fn run(mut a: CheckArgs, out: &mut Out) -> Result<Done, Error> {
    a.format = a.json.or(CheckFormat::Json, a.format);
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
    if a.format == CheckFormat::Feedback {
        return Err(Error::Usage(
            "--format feedback is for --tree (instructions on a tree's faults); a plan's check prints as text or json".into(),
        ));
    }
    let data = super::exit::leak_until_exit(a.data.load()?);
    let (goal, _) = goal_args(a).resolve(data)?;
    let plan = Input::from_arg(plan);
    let r = data.check_plan(goal, &plan)?;
    match a.format {
        CheckFormat::Text => out.print(&foon::print::plan_check::check_result(
            &data.problem,
            &plan.name(),
            &r.steps,
            &r.check,
        ))?,
        CheckFormat::Json | CheckFormat::Feedback => out.line(
            &foon::print::plan_check::check_json(&data.problem, &plan.name(), &r.steps, &r.check)
                .to_string(),
        )?,
    }
    Ok(if r.check.is_executable() {
        Done::Yes
    } else {
        Done::No
    })
}

/// The goal of a tree: a label (that object of the tree, when one object
/// has it), or a whole object.
fn tree_goal(a: &CheckArgs) -> Result<Option<foon::GoalQuery>, Error> {
    if a.goal.is_none() && a.goal_json.is_none() {
        return Ok(None);
    }
    Ok(match goal_args(a).goal()? {
        foon::Goal::Label(l) => Some(foon::GoalQuery::Label(l)),
        foon::Goal::Object(o) => Some(foon::GoalQuery::Object(o)),
    })
}

fn run_tree(a: &CheckArgs, tree: PathBuf, out: &mut Out) -> Result<Done, Error> {
    // Told before the work, not after the check has printed its notes.
    if let Some(o) = a
        .output
        .as_ref()
        .filter(|o| o.file_name().is_none() || o.is_dir())
    {
        return Err(Error::Usage(format!(
            "{}: not a file path: expected the name of a file to write",
            o.display()
        )));
    }
    let input = Input::from_arg(tree);
    let inputs = a.data.inputs(None);
    inputs.stdin_once(if matches!(input, Input::Stdin) {
        &["the tree"]
    } else {
        &[]
    })?;
    let mut checker = foon::TreeChecker::load(&inputs)?;
    super::consolidate::know_lab(&mut checker, a.costs.as_ref(), a.transitions.as_ref())?;
    let goal = tree_goal(a)?;
    let t = checker.read(&input)?;
    super::args::say_reference(
        &checker
            .data
            .reference(inputs.uses_example(), foon::tree_labels(&t)),
        "the tree",
    );
    let kitchen = checker.kitchen.is_some();
    let recipe = a
        .recipe
        .as_ref()
        .map(|f| foon::read_recipe(f))
        .transpose()?;
    let wanted = |t: &foon::TreeFile| -> Vec<usize> {
        recipe.as_ref().map_or(Vec::new(), |r| {
            let names: Vec<String> = r.ingredients.iter().map(|w| w.object.clone()).collect();
            foon::unused_ingredients(&names, t)
        })
    };
    if a.repair {
        let output = a.output.as_ref().expect("clap requires -o with --repair");
        // The recipe's ingredients as objects, in the states it gives, for
        // the repair to add one the tree never uses.
        let asked: Vec<foon::ObjectSpec> = recipe.as_ref().map_or(Vec::new(), |r| {
            r.ingredients
                .iter()
                .map(|w| foon::ObjectSpec {
                    label: w.object.clone(),
                    states: w.state.iter().cloned().collect(),
                    ingredients: Vec::new(),
                    container: None,
                })
                .collect()
        });
        let r = checker.repair_bounded_for(&t, goal.as_ref(), &asked)?;
        checker.write_tree(&r.tree, output)?;
        let written = output.display().to_string();
        let unused = wanted(&r.tree);
        match a.format {
            CheckFormat::Text => {
                out.print(&foon::print::tree_check::text(&t, &r.before, kitchen))?;
                out.print(&foon::print::tree_check::fixes_text(&r))?;
                out.line(&format!("repaired tree written to {written}:"))?;
                out.print(&foon::print::tree_check::text(&r.tree, &r.check, kitchen))?;
                out.print(&foon::print::repair_left::text(&r))?;
                if let Some(line) = foon::print::tree_check::goal_changed_text(&r) {
                    out.print(&line)?;
                }
                recipe_text(recipe.as_ref(), &unused, out)?;
            }
            CheckFormat::Json => {
                let v = foon::print::repair_left::RepairWithLeft {
                    repair: foon::print::tree_check::repair_json(&t, &r, &written),
                    left: foon::print::repair_left::json(&r),
                };
                out.line(&with_recipe(&v, recipe.as_ref(), &unused))?
            }
            CheckFormat::Feedback => {
                out.print(&foon::print::feedback::text(
                    &r.tree.units,
                    &r.check,
                    &checker.advise(&r.tree, &r.check),
                ))?;
                recipe_feedback(recipe.as_ref(), &unused, out)?;
            }
        }
        return Ok(if r.succeeded() && unused.is_empty() {
            Done::Yes
        } else {
            Done::No
        });
    }
    let c = checker.check(&t, goal.as_ref());
    let advice = checker.advise(&t, &c);
    let unused = wanted(&t);
    match a.format {
        CheckFormat::Text => {
            out.print(&foon::print::tree_check::text(&t, &c, kitchen))?;
            recipe_text(recipe.as_ref(), &unused, out)?;
        }
        CheckFormat::Json => {
            let v = foon::print::feedback::CheckWithFeedback {
                check: foon::print::tree_check::json(&t, &c),
                feedback: foon::print::feedback::json(&t.units, &c, &advice),
            };
            out.line(&with_recipe(&v, recipe.as_ref(), &unused))?
        }
        CheckFormat::Feedback => {
            out.print(&foon::print::feedback::text(&t.units, &c, &advice))?;
            recipe_feedback(recipe.as_ref(), &unused, out)?;
        }
    }
    Ok(if c.sound() && unused.is_empty() {
        Done::Yes
    } else {
        Done::No
    })
}

type Recipe = foon::ApproxRequest;

/// The recipe's ingredients the tree never uses, after the check's text.
fn recipe_text(r: Option<&Recipe>, unused: &[usize], out: &mut Out) -> Result<(), Error> {
    match r {
        Some(r) => out.print(&foon::print::recipe_use::text(r, unused)),
        None => Ok(()),
    }
}

/// The same as instructions, after the faults' (the feedback has no unit
/// for them: no unit is wrong, one is missing).
fn recipe_feedback(r: Option<&Recipe>, unused: &[usize], out: &mut Out) -> Result<(), Error> {
    let Some(r) = r else { return Ok(()) };
    for line in foon::print::recipe_use::instructions(r, unused) {
        out.line(&line)?;
    }
    Ok(())
}

/// The JSON, in its fields' order (the Python package writes the same),
/// with `recipe_unused` (the list; empty when the tree uses every
/// ingredient) when a recipe was given.
fn with_recipe(v: &impl serde::Serialize, r: Option<&Recipe>, unused: &[usize]) -> String {
    let Some(r) = r else {
        return serde_json::to_string(v).expect("a check serialises");
    };
    let mut v = serde_json::to_value(v).expect("a check serialises");
    if let Some(m) = v.as_object_mut() {
        m.insert(
            "recipe_unused".to_string(),
            serde_json::to_value(foon::print::recipe_use::json(r, unused))
                .expect("names serialise"),
        );
    }
    v.to_string()
}
