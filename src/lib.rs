#![deny(missing_docs)]
//! # foon: task-tree retrieval in a functional object-oriented network
//!
//! A FOON is a bipartite graph of object nodes (an object in a state) and
//! motion nodes; a motion with its input and output objects is a functional
//! unit. Given a goal and what the kitchen already has, retrieval extracts a
//! task tree: the units a robot must perform, in order, to make the goal.
//!
//! ```
//! use foon::{Algorithm, Dataset, Verdict};
//!
//! // Load: the example FOON embedded in the crate (or `Dataset::load` on a
//! // directory holding FOON.txt, kitchen.json, goal_nodes.json, ...).
//! let data = Dataset::example();
//! let p = &data.problem;
//!
//! // Search: the paper's iterative deepening search for the lemonade.
//! let (goal, _) = foon::goal::resolve(p, &data.goals, "lemonade")?;
//! let found = foon::search::paper(p, goal, Algorithm::Ids);
//! assert_eq!(found.tree.units.len(), 4);
//!
//! // Check: simulate the tree from the kitchen.
//! let Verdict::Executable { order } = found.tree.check(p) else {
//!     panic!("the lemonade can be made");
//! };
//! assert_eq!(p.foon.motion_name(order[0]), "cut in half");
//!
//! // Print: the tree as FOON text, in execution order.
//! let mut text = String::new();
//! foon::crate::format::foon_text::write_units(&p.foon, &order, &mut text);
//! assert!(text.starts_with("//\nO\tlemon\nS\twhole\n"));
//!
//! // The pancake cannot be made from this kitchen. The paper's search still
//! // returns a tree, and the check says why it cannot run ...
//! let (goal, _) = foon::goal::resolve(p, &data.goals, "pancake")?;
//! let found = foon::search::paper(p, goal, Algorithm::Ids);
//! let Verdict::Blocked(why) = found.tree.check(p) else { unreachable!() };
//! assert!(foon::emit::explain::blocked(p, &why).contains("milk"));
//!
//! // ... while the sound searches answer "cannot be made", with the reason
//! // and the fewest objects that would have to be added to the kitchen.
//! use foon::search::{Mode, Retrieval, reachability::Reachability};
//! let reach = Reachability::compute(p);
//! let Retrieval::CannotMake(why) =
//!     foon::search::retrieve(p, &reach, goal, Algorithm::Optimal, Mode::Sound, None)
//! else { unreachable!() };
//! assert_eq!(why.additions.as_ref().map(Vec::len), Some(1));
//! println!("{}", foon::emit::explain::report(p, &why));
//!
//! // The smallest executable tree for the tomato salad, proven minimal.
//! let (goal, _) = foon::goal::resolve(p, &data.goals, "tomato salad")?;
//! let Retrieval::Tree(best) =
//!     foon::search::retrieve(p, &reach, goal, Algorithm::Optimal, Mode::Sound, None)
//! else { unreachable!() };
//! assert_eq!(best.tree.units.len(), 5);
//! assert!(best.tree.check(p).is_executable());
//! # Ok::<(), foon::Error>(())
//! ```
//!
//! The pipeline: [`parse`] reads the inputs into a [`Foon`] ([`graph`]);
//! a [`Problem`] adds the kitchen, utensils and motion rates; [`search`]
//! retrieves a [`TaskTree`], which [`tree`] checks; [`emit`] writes it out.
//! [`export::pddl`] writes a goal as a planning task for a classical
//! planner, and [`plan`] checks the plan it returns.

pub mod answer;
mod api;
pub mod authoring;
pub mod check;
pub mod emit;
pub mod error;
pub mod experiment;
pub mod format;
pub mod generate;
pub mod load;
pub mod model;
pub mod search;
mod util;

pub use api::*;
pub use error::{Error, Result};
pub use load::{Dataset, Input, Inputs};
pub use model::graph::{Foon, FoonBuilder, UnitId};
pub use model::level::Level;
pub use model::object::{ObjId, ObjectSpec};
pub use model::problem::Problem;
pub use model::tree::{TaskTree, Verdict};
pub use search::Algorithm;
pub use util::{interrupt, limits};

#[doc(hidden)]
pub mod test_door {
    //! Internals the project's own tests reach into, named as such: not part
    //! of the API, and free to change.
    pub use crate::search::sound::andor::{CandidateOrder, Search};
}
