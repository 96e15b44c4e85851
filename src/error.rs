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
    #[error("{message}")]
    Goal { message: String },
    #[error("{0}")]
    Usage(String),
    /// An input (or a requested output) too large for the memory the run
    /// may use; see [`crate::limits`].
    #[error("{0}")]
    Limit(String),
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
