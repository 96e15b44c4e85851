//! The library's errors as Python exceptions: `foon.FoonError` and one
//! subclass per kind, each carrying `file`, `line` and `column` (None where
//! the error has no place) beside the library's own message.

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyKeyboardInterrupt};
use pyo3::prelude::*;

create_exception!(
    foon,
    FoonError,
    PyException,
    "Any error of the foon library. `file`, `line` and `column` locate it where it has a place (else None); `message` is what is wrong and what was expected."
);
create_exception!(
    foon,
    ParseError,
    FoonError,
    "A defect in an input file: `file` and `line` (and `column` for JSON) say where."
);
create_exception!(
    foon,
    FileError,
    FoonError,
    "A file or directory that could not be read or written (`file` names it)."
);
create_exception!(
    foon,
    GoalError,
    FoonError,
    "A goal the FOON does not have, or a label naming several objects (`wants_full_object`)."
);
create_exception!(
    foon,
    UsageError,
    FoonError,
    "A request that cannot be carried out as made: a bad argument or option."
);
create_exception!(
    foon,
    LimitError,
    FoonError,
    "An input or output too large for the memory or the limit allowed."
);

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("FoonError", py.get_type::<FoonError>())?;
    m.add("ParseError", py.get_type::<ParseError>())?;
    m.add("FileError", py.get_type::<FileError>())?;
    m.add("GoalError", py.get_type::<GoalError>())?;
    m.add("UsageError", py.get_type::<UsageError>())?;
    m.add("LimitError", py.get_type::<LimitError>())?;
    Ok(())
}

/// A library error as the Python exception of its kind.
pub fn to_py(e: foon::Error) -> PyErr {
    Python::attach(|py| {
        let message = e.to_string();
        let (err, file, line, column, detail) = match &e {
            foon::Error::Parse(p) => (
                ParseError::new_err(message),
                Some(p.path.clone()),
                Some(p.line),
                p.column,
                p.message.clone(),
            ),
            foon::Error::Io { path, source } => (
                FileError::new_err(message),
                Some(path.clone()),
                None,
                None,
                source.to_string(),
            ),
            foon::Error::Goal(_) => (
                GoalError::new_err(message.clone()),
                None,
                None,
                None,
                message,
            ),
            foon::Error::Usage(m) => (
                UsageError::new_err(message.clone()),
                None,
                None,
                None,
                m.clone(),
            ),
            foon::Error::Limit(m) => (
                LimitError::new_err(message.clone()),
                None,
                None,
                None,
                m.clone(),
            ),
            foon::Error::TooBig { .. } => (
                LimitError::new_err(message.clone()),
                None,
                None,
                None,
                message,
            ),
            foon::Error::Interrupted(m) => return PyKeyboardInterrupt::new_err(m.clone()),
        };
        let value = err.value(py);
        let set =
            |k: &str, v: Bound<'_, PyAny>| value.setattr(k, v).expect("exceptions take attributes");
        set("file", file.into_pyobject(py).expect("str").into_any());
        set("line", line.into_pyobject(py).expect("int").into_any());
        set("column", column.into_pyobject(py).expect("int").into_any());
        set("message", detail.into_pyobject(py).expect("str").into_any());
        if let foon::Error::Goal(g) = &e {
            set(
                "wants_full_object",
                pyo3::types::PyBool::new(py, g.wants_full_object())
                    .to_owned()
                    .into_any(),
            );
        }
        err
    })
}

/// A library result as a Python one.
pub trait OrRaise<T> {
    /// The value, or the error raised as its Python exception.
    fn or_raise(self) -> PyResult<T>;
}

impl<T> OrRaise<T> for foon::Result<T> {
    fn or_raise(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

/// A `UsageError` with `message`, for arguments the library never sees.
pub fn usage(message: impl Into<String>) -> PyErr {
    to_py(foon::Error::Usage(message.into()))
}
