//! The kitchen's questions, beside the goal's: what can be made with what
//! is here ([`menu`]), several dishes at once with the shared steps done
//! once ([`meal`]), what to buy so that they can be made ([`shop`]), and
//! which steps a person should do so that the meal succeeds ([`human`]).
//! Each runs the searches of [`crate::search`] (the meal's derived problem,
//! the shopping list and the budgeted human steps live there) and returns a
//! value the printers of [`crate::emit::kitchen`] print; `docs/kitchen.md`
//! gives the method and the figures.

pub mod human;
pub mod meal;
pub mod menu;
pub mod schedule;
pub mod shop;
