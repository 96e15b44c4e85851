//! Errors that reach the user. Every input error names the file and line and
//! says what was expected; the command prints it and exits with status 2.

use std::fmt;

/// A defect in an input file, located.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub path: String,
    pub line: usize,
    pub column: Option<usize>,
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.column {
            Some(c) => write!(f, "{}:{}:{}: {}", self.path, self.line, c, self.message),
            None => write!(f, "{}:{}: {}", self.path, self.line, self.message),
        }
    }
}

/// A goal that cannot be looked up: not in the FOON, or a label naming
/// several objects. The message lists what is close.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GoalError {
    /// What is wrong and what is close.
    pub message: String,
    /// The label names several objects: the goal must be given in full.
    pub wants_full_object: bool,
}

impl fmt::Display for GoalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{0}")]
    Parse(ParseError),
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A goal the FOON does not have, or that a label does not pin down.
    #[error("{0}")]
    Goal(GoalError),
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
        what: &'static str,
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

impl Error {
    pub fn parse(path: &str, line: usize, message: impl Into<String>) -> Error {
        Error::Parse(ParseError {
            path: path.to_string(),
            line,
            column: None,
            message: message.into(),
        })
    }

    pub fn io(path: &str, source: std::io::Error) -> Error {
        Error::Io {
            path: path.to_string(),
            source,
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
