//! The printers: every answer of the API as text for a person, JSON, a
//! table or a picture, each writing to a `String` or an `impl Write` and
//! none creating a file. Grouped as the answers they print.

pub use crate::emit::{display_order, display_units};
pub use crate::error::{QUOTE_CHARS, excerpt, excerpt_to};

/// Retrieval answers as JSON.
pub mod json {
    pub use crate::emit::json::{RowJson, row, streamed_row, unit};
}

/// Experiment tables and aligned columns.
pub mod table {
    pub use crate::emit::table::{aligned, experiment, experiment_styled};
}

/// Trees as commented FOON text.
pub mod text {
    pub use crate::emit::text::{bytes_for, commented, search_result};
}

/// Why a goal cannot be made.
pub mod why_not {
    pub use crate::emit::why_not::{blocked, derivation, report, summary, why};
}

/// The wording of a goal that is not found or is ambiguous.
pub mod goal_error {
    pub use crate::emit::goal_error::text;
}

/// Counts, lists and probabilities as a person reads them.
pub mod readable {
    pub use crate::emit::readable::{LIST_MAX, bounded, count, more, printable_lines, probability};
}

/// Progress bars and styles of the terminal.
pub mod term {
    pub use crate::emit::term::{Progress, Style};
}

/// Pictures of units and trees, laid out by foon, as SVG or DOT.
pub mod picture {
    pub use crate::emit::picture::{Picture, bytes_for, cannot_make, dot, of_tree, of_units, svg};
}

/// The menu, meals, the shopping list and human steps.
pub mod kitchen {
    pub use crate::emit::kitchen::{
        dish_json, human_json, human_text, meal_cannot_make, meal_json, meal_text, menu_report,
        menu_table, shop_json, shop_text,
    };
}

/// Schedules as text, JSON and SVG.
pub mod schedule {
    pub use crate::emit::schedule::{json, svg, text};
}

/// Lint, merge and stats reports.
pub mod authoring {
    pub use crate::emit::authoring::{lint, lint_json, merge_summary, progress, stats};
}

/// The check of a tree file and its repair.
pub mod tree_check {
    pub use crate::emit::tree_check::{fixes_text, goal_changed_text, json, repair_json, text};
}

/// A check with feedback for the author of a tree.
pub mod feedback {
    pub use crate::emit::feedback::{CheckWithFeedback, json, text};
}

/// A repair and what it left undone.
pub mod repair_left {
    pub use crate::emit::repair_left::{RepairWithLeft, json, text};
}

/// The consolidation of candidate trees.
pub mod consolidation {
    pub use crate::emit::consolidation::{json_line, table, totals_json};
}

/// The check of a planner's plan.
pub mod plan_check {
    pub use crate::emit::plan_check::{check_json, check_result};
}

/// Which requested ingredients a tree uses.
pub mod recipe_use {
    pub use crate::emit::recipe_use::{instructions, json, text};
}

/// A warning about a reference tree.
pub mod reference {
    pub use crate::emit::reference::warning;
}
