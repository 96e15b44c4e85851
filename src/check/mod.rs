//! Checking what others wrote: a planner's [`plan`] read back as a task tree
//! and simulated from the kitchen; a task [`tree`] written elsewhere (a
//! language model's), checked against a [`transitions`] model learned from a
//! FOON, [`repair`]ed from the FOON, and several candidates [`consolidate`]d
//! into the cheapest tree.

pub mod consolidate;
pub mod describe;
pub mod feedback;
pub mod lab_lists;
pub mod plan;
pub mod recipe_use;
pub mod reference;
pub mod repair;
pub mod repair_added_twice;
pub mod repair_blend;
pub mod repair_blend_all_held;
pub mod repair_blend_first;
pub mod repair_blend_merge;
pub mod repair_blend_whole;
pub mod repair_blended_once;
pub mod repair_cut_manner;
pub mod repair_drink;
pub mod repair_fill;
pub mod repair_from_nothing;
pub mod repair_fused;
pub mod repair_gained_contents;
pub mod repair_hand_back_last;
pub mod repair_idle_move;
pub mod repair_joined;
pub mod repair_lab_state;
pub mod repair_last_noop;
pub mod repair_left;
pub mod repair_motion;
pub mod repair_noop;
pub mod repair_not_food;
pub mod repair_one_vessel;
pub mod repair_open_first;
pub mod repair_own_part;
pub mod repair_placed_twice;
pub mod repair_poured_again;
pub mod repair_poured_contents;
pub mod repair_prepare_first;
pub mod repair_put_in;
pub mod repair_requested;
pub mod repair_restate;
pub mod repair_scoop;
pub mod repair_serve;
pub mod repair_skin;
pub mod repair_split_work;
pub mod repair_stale;
pub mod repair_state;
pub mod repair_stirred_in;
pub mod repair_straight_in;
pub mod repair_taken_again;
pub mod repair_taken_as_two;
pub mod repair_toolless_cut;
pub mod repair_transfer;
pub mod repair_unfold_state;
pub mod repair_used_up;
pub mod repair_wash_first;
pub mod repair_wash_water;
pub mod repair_washed_food;
pub mod repair_worked_vessel;
pub mod spelling;
pub mod transitions;
pub mod tree;
