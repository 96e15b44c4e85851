//! Errors that reach the user. Every input error names the file and line and
//! says what was expected; the command prints it and exits with status 2.

use std::fmt;

/// A defect in an input file, located.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// The file, as the message names it (`<stdin>` for standard input).
    pub path: String,
    /// Line of the defect, from 1.
    pub line: usize,
    /// Column of the defect, from 1, where the reader knows it (JSON inputs).
    pub column: Option<usize>,
    /// What is wrong and what was expected.
    pub message: String,
    /// The defect is one unit's, which a read told to leave defective units
    /// out ([`crate::format::OnBadUnit::Skip`]) would have skipped, going on
    /// after it; false for a defect of the whole file, or of another input.
    pub in_unit: bool,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = shown_path(&self.path);
        match self.column {
            Some(c) => write!(f, "{path}:{}:{c}: {}", self.line, self.message),
            None => write!(f, "{path}:{}: {}", self.line, self.message),
        }
    }
}

/// A file name as an error shows it: a line break or a tab in it written
/// as `\n`, `\r`, `\t`, so that the message stays one `FILE:LINE:` line
/// that editors and scripts can parse.
pub fn shown_path(path: &str) -> std::borrow::Cow<'_, str> {
    // A path no file can have (longer than Linux's PATH_MAX, or a part past
    // NAME_MAX) is quoted as any input is, cut: a user's real path, however
    // long, is shown whole so that it can be found.
    let path = if path.len() > 4096 || path.split('/').any(|part| part.len() > 255) {
        excerpt(path)
    } else {
        std::borrow::Cow::Borrowed(path)
    };
    if !path.contains(['\n', '\r', '\t']) {
        return path;
    }
    std::borrow::Cow::Owned(
        path.replace('\n', "\\n")
            .replace('\r', "\\r")
            .replace('\t', "\\t"),
    )
}

/// A goal that cannot be looked up, as data: what was asked and what is
/// close. Worded in `emit/goal_error.rs`, as "cannot be made" is in
/// `emit/why_not.rs`; the command picks its hints by the variant.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum GoalError {
    /// The FOON has no units, so it has no goal at all.
    EmptyFoon {
        /// The goal's label, normalized.
        label: String,
        /// The files the FOON was read from (none: nothing was read).
        sources: Sample,
        /// Goal-list labels near the goal.
        close_goals: Vec<String>,
    },
    /// No object of the FOON has that label, or none in that state.
    NotFound {
        /// The goal's label, normalized.
        label: String,
        /// The objects of that label, described (empty when the FOON has no
        /// object of that label).
        same_label: Sample,
        /// The FOON's object labels nearest to the goal's.
        close_labels: Vec<String>,
        /// Goal-list labels near the goal that `close_labels` does not name.
        close_goals: Vec<String>,
    },
    /// The label is in the FOON but no unit makes an object of it.
    NotMade {
        /// The goal's label, normalized.
        label: String,
        /// Goal-list labels near the goal.
        close_goals: Vec<String>,
    },
    /// The label names several objects that units make, and it is not in
    /// the goal list: the goal must be given in full or as `label#N`.
    Ambiguous {
        /// The goal's label, normalized.
        label: String,
        /// The candidates, described and numbered from 1 in the FOON's order.
        candidates: Sample,
    },
    /// `label#N` with an N that picks no object.
    NoSuchNumber {
        /// The label before `#`.
        label: String,
        /// The N asked for.
        n: usize,
        /// How many objects of that label units make.
        made: usize,
    },
}

impl GoalError {
    /// The label names several objects: the goal must be given in full.
    pub fn wants_full_object(&self) -> bool {
        matches!(self, GoalError::Ambiguous { .. })
    }
}

/// The first few of a list and how long the whole list is, for a message
/// that shows a few and counts the rest.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Sample {
    /// The first items.
    pub items: Vec<String>,
    /// How many there are in all (at least `items.len()`).
    pub total: usize,
}

impl Sample {
    /// The first `max` of `items`, and their number.
    pub fn of<I, S>(items: I, max: usize) -> Sample
    where
        I: IntoIterator<Item = S>,
        I::IntoIter: ExactSizeIterator,
        S: Into<String>,
    {
        let items = items.into_iter();
        let total = items.len();
        Sample {
            items: items.take(max).map(Into::into).collect(),
            total,
        }
    }
}

/// An error that reaches the user: the command prints it and exits with status
/// 2 (130 for [`Error::Interrupted`]).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A defect in an input file, located.
    #[error("{0}")]
    Parse(ParseError),
    /// A file or directory that could not be read or written.
    #[error("{}: {source}", shown_path(path))]
    Io {
        /// The file or directory.
        path: String,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// A goal the FOON does not have, or that a label does not pin down.
    #[error("{0}")]
    Goal(GoalError),
    /// A request that cannot be carried out as made: a bad or missing option or
    /// input, or a selection that matches nothing.
    #[error("{0}")]
    Usage(String),
    /// An input (or a requested output) too large for the memory the run
    /// may use; see [`crate::util::limits`].
    #[error("{0}")]
    Limit(String),
    /// More of something than the caller allowed (e.g. units to draw).
    #[error("{count} {what}, more than the limit of {limit}")]
    TooBig {
        /// What there is too much of.
        what: TooMany,
        /// How many there are.
        count: usize,
        /// How many were allowed.
        limit: usize,
    },
    /// Ctrl-C stopped a long run at a safe point; the message says what was
    /// done. The command exits with status 130.
    #[error("interrupted: {0}")]
    Interrupted(String),
}

/// What an [`Error::TooBig`] has too much of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TooMany {
    /// Units selected for a picture, past `--max-units`.
    UnitsToDraw,
    /// Faults in a tree given to `check --repair`, past
    /// `crate::check::repair::MAX_REPAIR_FAULTS`.
    FaultsToRepair,
}

impl fmt::Display for TooMany {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            TooMany::UnitsToDraw => "units to draw",
            TooMany::FaultsToRepair => "faults to repair",
        })
    }
}

impl Error {
    /// An [`Error::Parse`] at `line` of `path`, without a column.
    pub fn parse(path: &str, line: usize, message: impl Into<String>) -> Error {
        Error::Parse(ParseError {
            path: path.to_string(),
            line,
            column: None,
            message: message.into(),
            in_unit: false,
        })
    }

    /// An [`Error::Io`] on `path`.
    pub fn io(path: &str, source: std::io::Error) -> Error {
        Error::Io {
            path: path.to_string(),
            source,
        }
    }
}

/// The most characters of an input a message quotes.
pub const QUOTE_CHARS: usize = 80;

/// `text` for a message: whole up to [`QUOTE_CHARS`] characters, else its
/// start and `…`, so that a message never echoes a long line.
pub fn excerpt(text: &str) -> std::borrow::Cow<'_, str> {
    excerpt_to(text, QUOTE_CHARS)
}

/// `text` whole up to `chars` characters, else its start and `…`.
pub fn excerpt_to(text: &str, chars: usize) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(chars) {
        None => std::borrow::Cow::Borrowed(text),
        Some((end, _)) => std::borrow::Cow::Owned(format!("{}…", &text[..end])),
    }
}

/// A result whose error is, unless said otherwise, an [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    /// A line break in a file name (which Linux allows) used to split the
    /// message over two lines, so `FILE:LINE:` could not be parsed.
    #[test]
    fn a_file_name_with_a_line_break_stays_on_one_line() {
        let e = Error::parse("bad\nname\t.txt", 2, "expected x");
        assert_eq!(e.to_string(), "bad\\nname\\t.txt:2: expected x");
        let e = Error::io("a\r\nb", std::io::Error::other("gone"));
        assert_eq!(e.to_string(), "a\\r\\nb: gone");
        assert_eq!(shown_path("plain.txt"), "plain.txt");
    }
}
