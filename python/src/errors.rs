//! The one mapping from the Rust errors to Python exceptions: an I/O failure is an
//! `OSError` (its subclass by errno, e.g. `FileNotFoundError`), anything else the caller
//! got wrong is a `ValueError`. The message is the Rust error's `Display`, which names the
//! parameter or file and the rejected value. (Wrong Python types are `TypeError`s raised
//! by the argument extraction before any Rust code runs.)

use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::PyErr;

fn os_error(io: &std::io::Error, message: String) -> PyErr {
    match io.raw_os_error() {
        // OSError(errno, message) instantiates the errno's subclass.
        Some(code) => PyOSError::new_err((code, message)),
        None => PyOSError::new_err(message),
    }
}

/// The operating system's error at the root of `e`, if any (the crates nest their errors,
/// so an I/O failure may sit a few sources deep).
fn io_source<'a>(e: &'a (dyn std::error::Error + 'static)) -> Option<&'a std::io::Error> {
    let mut cur = Some(e);
    while let Some(err) = cur {
        if let Some(io) = err.downcast_ref::<std::io::Error>() {
            return Some(io);
        }
        cur = err.source();
    }
    None
}

/// Converts an error of any of the workspace's crates.
pub fn py_err<E: std::error::Error + 'static>(e: E) -> PyErr {
    match io_source(&e) {
        Some(io) => os_error(io, e.to_string()),
        None => PyValueError::new_err(e.to_string()),
    }
}

/// Converts an error of a Python function whose keyword arguments are named otherwise
/// than the Rust parameters they set: `names` maps a Rust name to the Python one
/// (`("shaft_rpm", "rpm")`), for parameters that take the Python value unchanged, so that
/// the message names what the caller wrote (`` `rpm` = -5 ``, not `` `shaft_rpm` = -5 ``).
pub fn py_err_named<E: std::error::Error + 'static>(e: E, names: &[(&str, &str)]) -> PyErr {
    // Every parameter error of the workspace is shown as `` `name` = value ... `` (the
    // crates nest it transparently or behind a prefix), so the name is renamed in the text.
    let mut message = e.to_string();
    if let Some((rust, py)) = names
        .iter()
        .find(|(rust, _)| message.contains(&format!("`{rust}` = ")))
    {
        message = message.replacen(&format!("`{rust}` = "), &format!("`{py}` = "), 1);
    }
    match io_source(&e) {
        Some(io) => os_error(io, message),
        None => PyValueError::new_err(message),
    }
}

/// Converts an error about the file `path` (the message starts with the path).
pub fn py_err_at<E: std::error::Error + 'static>(path: &str, e: E) -> PyErr {
    match io_source(&e) {
        Some(io) => os_error(io, format!("{path}: {e}")),
        None => PyValueError::new_err(format!("{path}: {e}")),
    }
}

/// Converts a dataset-engine error: `OSError` for a file-system failure, `ValueError`
/// otherwise (a bad spec, a rejected record, another dataset in the folder).
pub fn dataset_err(e: bearing_vibration::dataset::DatasetError) -> PyErr {
    py_err(e)
}
