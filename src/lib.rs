#![deny(missing_docs)]
//! # foon: task-tree retrieval in a functional object-oriented network
//!
//! A FOON is a bipartite graph of object nodes (an object in a state) and
//! motion nodes; a motion with its input and output objects is a functional
//! unit. Given a goal and what the kitchen already has, retrieval extracts a
//! task tree: the units a robot must perform, in order, to make the goal.
//!
//! ```
//! use foon::answer::Outcome;
//! use foon::{Algorithm, Dataset, Goal, Inputs, Mode};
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
//! foon::format::foon_text::write_units(&data.problem.foon, order, &mut text);
//! assert!(text.starts_with("//\nO\tlemon\nS\twhole\n"));
//!
//! // The pancake cannot be made from this kitchen: the sound searches say
//! // why, with the fewest objects that would have to be added.
//! let row = data.search(&Goal::from("pancake"), Algorithm::Optimal, Mode::Sound)?;
//! let Outcome::CannotMake { why, .. } = &row.outcome else { unreachable!() };
//! assert_eq!(why.additions.as_ref().map(Vec::len), Some(1));
//! let report = foon::emit::why_not::report(&data.problem, why);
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
//! The layers, lowest first (`docs/architecture.md`; no module uses a
//! higher one): `util` (tables, interning, files, limits, Ctrl-C) →
//! [`model`] (objects, the graph, the problem, trees) → [`mod@format`] (every
//! file format, read and written) → [`load`] (the one loader) → [`search`]
//! (by family, with the evaluators apart and one registry) → [`check`] →
//! [`answer`] (what a retrieval returns) → [`experiment`] and [`kitchen`]
//! (the menu, meals, the shopping list, human steps) → [`authoring`]
//! and [`mod@generate`] → [`emit`] (text, JSON, tables, pictures, the report) →
//! the API at the crate root ([`Dataset::search`], [`merge`], [`lint`], …),
//! which the `foon` command, the Python package and the web page call.

pub mod answer;
mod api;
pub mod approx;
pub mod authoring;
pub mod check;
pub mod emit;
pub mod error;
pub mod experiment;
pub mod format;
pub mod generate;
pub mod kitchen;
pub mod load;
pub mod model;
pub mod search;
pub mod similar;
mod util;

pub use api::*;
pub use error::{Error, Result};
pub use load::{Dataset, Input, Inputs};
pub use model::graph::{Foon, FoonBuilder, UnitId};
pub use model::level::Level;
pub use model::object::{Identity, ObjId, ObjectSpec};
pub use model::problem::Problem;
pub use model::tree::{TaskTree, Verdict};
pub use search::{Algorithm, Mode};
pub use util::{interrupt, limits};

#[doc(hidden)]
pub mod test_door {
    //! Internals the project's own tests reach into, named as such: not part
    //! of the API, and free to change.
    pub use crate::search::sound::andor::{CandidateOrder, Search};

    /// The layered layout of pictures.
    pub mod layout {
        pub use crate::emit::picture::layout::{Graph, layout, max_dummies};
    }

    /// The exact search's branch and bound over hitting sets.
    pub mod hitting_set {
        pub use crate::search::exact::hitting_set::{EPS, solve};
    }
}
