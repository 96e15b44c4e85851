//! The answers the library prints whole: each holds the CLI's JSON and
//! text, made by the library's emitters when the answer was computed, and
//! says yes or no as the command's exit status does.

use pyo3::prelude::*;

/// JSON text as the Python value `json.loads` makes of it.
pub fn loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

/// A pyclass holding one JSON document and a text, with a yes/no getter.
macro_rules! reported {
    ($(#[$doc:meta])* $name:ident, $yes:ident, $yes_doc:literal, $repr:literal) => {
        $(#[$doc])*
        #[pyclass(frozen, module = "foon")]
        pub struct $name {
            /// The CLI's `--format json` output, without the last newline.
            pub json: String,
            /// The CLI's text output.
            pub text: String,
            /// The answer's yes or no.
            pub yes: bool,
        }

        #[pymethods]
        impl $name {
            #[doc = $yes_doc]
            #[getter]
            fn $yes(&self) -> bool {
                self.yes
            }

            /// The CLI's `--format json` output (without the last newline).
            fn to_json(&self) -> String {
                self.json.clone()
            }

            /// The CLI's JSON as Python values (dicts, lists, ...).
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                crate::reported::loads(py, &self.json)
            }

            /// The CLI's text output.
            fn __str__(&self) -> String {
                self.text.clone()
            }

            fn __bool__(&self) -> bool {
                self.yes
            }

            fn __repr__(&self) -> String {
                format!(concat!("<foon.", $repr, " {}={}>"), stringify!($yes), self.yes)
            }
        }
    };
}

reported!(
    /// A meal: one tree for several goals, as `foon search --goal A --goal
    /// B --format json` (`to_json()`) and its text (`str()`).
    Meal,
    made,
    "Every goal of the meal can be made (a tree was found).",
    "Meal"
);

reported!(
    /// A shopping list: the fewest (or cheapest) objects to add so that
    /// every goal can be made, and the tree using them, as `foon shop
    /// --format json` (`to_json()`) and its text (`str()`).
    ShoppingList,
    possible,
    "Some list makes every goal possible (what the CLI's exit 0 says).",
    "ShoppingList"
);

reported!(
    /// The tree and the steps handed to a person, as `foon search
    /// --human-steps M --format json` (`to_json()`) and its text (`str()`).
    HumanPlan,
    made,
    "The goals can be made (a tree and an assignment were found).",
    "HumanPlan"
);

reported!(
    /// A repaired tree, as `foon check --tree F --repair -o OUT --format
    /// json` (`to_json()`); `str()` is the fixes, one a line.
    TreeRepair,
    sound,
    "The repaired tree has no faults (the CLI's exit 0).",
    "TreeRepair"
);
