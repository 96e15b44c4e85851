#![deny(missing_docs)]
//! # foon: task-tree retrieval in a functional object-oriented network
//!
//! A FOON is a bipartite graph of object nodes (an object in a state) and
//! motion nodes; a motion with its input and output objects is a functional
//! unit. Given a goal and what the kitchen already has, retrieval extracts a
//! task tree: the units a robot must perform, in order, to make the goal.
//!
//! ```
//! use foon::{Algorithm, Dataset, Goal, Inputs, Mode, Outcome};
//!
//! // Load: the example FOON embedded in the crate. `Dataset::load` takes
//! // any inputs: a data directory (`Inputs::dir`), FOON files in any form,
//! // a directory of subgraphs, standard input.
//! let data = Dataset::load(&Inputs::default())?;
//!
//! // Search: the paper's iterative deepening search for the lemonade.
//! let row = data.search(&Goal::from("lemonade"), Algorithm::Ids, Mode::Paper)?;
//! let Outcome::Tree { found, verdict, .. } = &row.outcome else { unreachable!() };
//! assert_eq!(found.tree.units.len(), 4);
//!
//! // Check: the tree was simulated from the kitchen; it runs, in this order.
//! let foon::Verdict::Executable { order } = verdict else { panic!("it runs") };
//! assert_eq!(data.problem.foon.motion_name(order[0]), "cut in half");
//!
//! // Print: the tree as FOON text in execution order, or as JSON, SVG, DOT.
//! let mut text = String::new();
//! foon::formats::foon_text::write_units(&data.problem.foon, order, &mut text);
//! assert!(text.starts_with("//\nO\tlemon\nS\twhole\n"));
//!
//! // The pancake cannot be made from this kitchen: the sound searches say
//! // why, with the fewest objects that would have to be added.
//! let row = data.search(&Goal::from("pancake"), Algorithm::Optimal, Mode::Sound)?;
//! let Outcome::CannotMake { why, .. } = &row.outcome else { unreachable!() };
//! assert_eq!(why.additions.as_ref().map(Vec::len), Some(1));
//! let report = foon::print::why_not::report(&data.problem, why);
//! assert!(report.contains("milk"));
//!
//! // The smallest executable tree for the tomato salad, proven minimal.
//! let row = data.search(&Goal::from("tomato salad"), Algorithm::Optimal, Mode::Sound)?;
//! assert_eq!(row.units(), Some(5));
//! assert!(row.executable());
//!
//! // Every goal with every algorithm, as in the paper's table.
//! let run = data.experiment(&Algorithm::DEFAULT, Mode::Sound, |_, _| {}, &|| false)?;
//! assert_eq!(run.rows.len(), 3 * 5);
//! # Ok::<(), foon::Error>(())
//! ```
//!
//! Only the API is public: the calls on [`Dataset`] and at the crate root
//! ([`Dataset::search`], [`merge`], [`lint`], …), the types their values
//! are made of, and three facade modules: [`mod@print`] (every printer),
//! [`formats`] (reading and writing the file formats) and [`heuristics`]
//! (what a new search strategy needs). The machinery behind them is private,
//! in layers that never use a higher one (`docs/architecture.md`): `util`,
//! `error` → `model`, `similar` → `format` → `load` → `search` → `check` →
//! `answer` → `experiment`, `approx`, `kitchen` → `authoring`, `generate` →
//! `emit` → the API, which the `foon` command, the Python package and the
//! web page call.

mod answer;
mod api;
mod approx;
mod authoring;
mod check;
mod emit;
mod error;
mod experiment;
mod format;
mod generate;
mod kitchen;
mod load;
mod model;
mod search;
mod similar;
mod util;

// The API: the calls and printers of `api` (with its facade modules
// `print`, `formats` and `heuristics`), and here the types its values are
// made of, each under one name. Nothing else of the crate is reachable.
pub use api::*;
pub use util::{interrupt, limits};

// Errors.
pub use error::{Error, GoalError, Result, TooMany};
// The graph, the problem and trees.
pub use model::graph::{Foon, FoonBuilder, UnitId};
pub use model::level::Level;
pub use model::lists::MotionCosts;
pub use model::object::{Identity, ObjId, ObjectSpec};
pub use model::problem::{Problem, UNKNOWN_MOTION_RATE};
pub use model::tree::{BlockCause, TaskTree, Verdict};
// Loading.
pub use load::{Dataset, FileRead, Input, Inputs, ReadOptions, TreeFile};
// Searching, and what a retrieval returns.
pub use answer::{Outcome, Row, Settings, effective_mode, run_one};
pub use experiment::paper::units as paper_units;
pub use search::cannot_make::{CannotMake, Cite};
pub use search::reachability::Reachability;
pub use search::{Algorithm, Found, Mode, Retrieval, paper, retrieve, retrieve_spec, try_retrieve};
// The kitchen's questions.
pub use kitchen::human::HumanOutcome;
pub use kitchen::meal::MealOutcome;
pub use kitchen::menu::{Dish, Dishes, finished_dishes};
pub use kitchen::schedule::{
    Agent, DEFAULT_NODES, Planned, Request as ScheduleRequest, Schedule, ScheduleAnswer,
    ScheduleOutcome, TreeChoice,
};
pub use search::shop::Shopping;
// Approximate answers.
pub use approx::category::{of_kind as dish_of_kind, swappable as ingredients_swappable};
pub use approx::{
    Answer as ApproxAnswer, Approximation, Request as ApproxRequest, StandIns,
    THRESHOLD as APPROX_THRESHOLD,
};
pub use similar::Similarity;
// Checking trees and plans.
pub use check::consolidate::Consolidation;
pub use check::recipe_use::unused as unused_ingredients;
pub use check::reference::Reference;
pub use check::repair::Repair;
pub use check::spelling::same_object;
pub use check::transitions::{Implausible, ListCoverage};
pub use check::tree::{Detail, FaultKind, GoalQuery, TreeCheck};
// Authoring.
pub use authoring::convert::Format as ConvertFormat;
pub use authoring::lint::Report as LintReport;
pub use generate::shape::FoonStats;
pub use generate::{GOALS as GENERATED_GOALS, Options as GenerateOptions, require_empty};
