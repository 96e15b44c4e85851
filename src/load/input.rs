//! One input: a file, standard input, or text already in memory (the
//! embedded example, a string a caller hands over).

use crate::error::{Error, Result};
use crate::util::bounded::{Bound, CR_LINE_ENDS, cr_line_ends, read_bounded, read_bounded_sized};
use crate::util::limits::{MemoryLimit, small_bound};
use std::path::{Path, PathBuf};

/// Where one input comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input {
    /// A file, or for a FOON a directory standing for its `.txt` and `.json`
    /// files.
    Path(PathBuf),
    /// Standard input, read once.
    Stdin,
    /// Text in memory, with the name used in messages.
    Text {
        /// The name messages give it, e.g. `<example>/foon.txt`.
        name: String,
        /// The text itself.
        text: String,
    },
}

impl Input {
    /// A command-line argument: `-` is standard input, anything else a path.
    pub fn from_arg(arg: impl Into<PathBuf>) -> Input {
        let p = arg.into();
        if p.as_os_str() == "-" {
            Input::Stdin
        } else {
            Input::Path(p)
        }
    }

    /// Text in memory, named `name` in messages.
    pub fn text(name: impl Into<String>, text: impl Into<String>) -> Input {
        Input::Text {
            name: name.into(),
            text: text.into(),
        }
    }

    /// The name messages give this input.
    pub fn name(&self) -> String {
        match self {
            Input::Path(p) => p.display().to_string(),
            Input::Stdin => "<stdin>".to_string(),
            Input::Text { name, .. } => name.clone(),
        }
    }

    /// A small input beside a FOON (a kitchen, goal, motion, utensil, cost
    /// or plan file) as text, read with a bound: see [`read_small`].
    pub(crate) fn read_small(&self, kind: Small, limit: Option<MemoryLimit>) -> Result<String> {
        let (max, limit) = small_bound(limit);
        let name = self.name();
        let bound = Bound {
            max,
            what: kind.noun(),
            expected: kind.holds(),
            limit,
        };
        let text = match self {
            Input::Text { text, .. } => read_bounded(text.as_bytes(), &name, &bound),
            Input::Path(p) => {
                let file = std::fs::File::open(p).map_err(|e| Error::io(&name, e))?;
                // Its length, where it has one, lets it be read in one go.
                let size = file.metadata().map_or(0, |m| m.len());
                read_bounded_sized(file, size, &name, &bound)
            }
            Input::Stdin => read_bounded(std::io::stdin().lock(), &name, &bound),
        }?;
        if !matches!(kind, Small::Kitchen | Small::Goals | Small::Tree)
            && cr_line_ends(text.as_bytes())
        {
            return Err(Error::parse(&name, 1, CR_LINE_ENDS));
        }
        Ok(text)
    }
}

/// The small files beside a FOON, for bounds and messages.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Small {
    Kitchen,
    Goals,
    Motions,
    Utensils,
    Costs,
    Plan,
    Tree,
    Prices,
    HumanRates,
    Durations,
    AgentMotions,
}

impl Small {
    /// What the file is, in a message.
    fn noun(self) -> &'static str {
        match self {
            Small::Kitchen => "a kitchen file",
            Small::Goals => "a goal file",
            Small::Motions => "a motion list",
            Small::Utensils => "a utensil list",
            Small::Costs => "a cost list",
            Small::Plan => "a plan",
            Small::Tree => "a task tree",
            Small::Prices => "a price list",
            Small::HumanRates => "a list of a person's rates",
            Small::Durations => "a list of durations",
            Small::AgentMotions => "an agent's motion list",
        }
    }

    /// What it holds.
    fn holds(self) -> &'static str {
        match self {
            Small::Kitchen | Small::Goals => "a JSON list of objects",
            Small::Motions => "motion<TAB>success rate lines",
            Small::Utensils => "one utensil label per line",
            Small::Costs => "motion<TAB>cost lines",
            Small::Plan => "one (fu-<unit>-...) action per line",
            Small::Tree => "a JSON list of units, FOON text or a JSON FOON",
            Small::Prices => "WHAT<TAB>price lines",
            Small::HumanRates | Small::AgentMotions => "motion<TAB>success rate lines",
            Small::Durations => "motion<TAB>seconds lines",
        }
    }
}

impl From<&Path> for Input {
    fn from(p: &Path) -> Input {
        Input::Path(p.to_path_buf())
    }
}

impl From<PathBuf> for Input {
    fn from(p: PathBuf) -> Input {
        Input::Path(p)
    }
}
