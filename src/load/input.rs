//! One input: a file, standard input, or text already in memory (the
//! embedded example, a string a caller hands over).

use crate::error::{Error, Result};
use std::io::Read;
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

    /// The path, for an input that is a file or directory.
    pub fn as_path(&self) -> Option<&Path> {
        match self {
            Input::Path(p) => Some(p),
            _ => None,
        }
    }

    /// The whole input as text. Invalid UTF-8 is an error naming the input.
    pub(crate) fn read_text(&self) -> Result<String> {
        let name = self.name();
        let bytes = match self {
            Input::Text { text, .. } => return Ok(text.clone()),
            Input::Path(p) => std::fs::read(p).map_err(|e| Error::io(&name, e))?,
            Input::Stdin => {
                let mut b = Vec::new();
                std::io::stdin()
                    .lock()
                    .read_to_end(&mut b)
                    .map_err(|e| Error::io(&name, e))?;
                b
            }
        };
        String::from_utf8(bytes).map_err(|e| {
            let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            Error::parse(&name, line, "file is not valid UTF-8 text")
        })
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
