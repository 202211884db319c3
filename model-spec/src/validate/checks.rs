//! The checks every field shares: finite, positive, [`within`] a range, a printable name.

use crate::SpecError;
use std::path::Path;

pub(super) fn err(file: &Path, path: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError::Invalid { file: file.to_owned(), path: path.into(), message: message.into() }
}

pub(super) fn finite(file: &Path, path: &str, values: &[f64]) -> Result<(), SpecError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) if values.len() > 1 => {
            Err(err(file, format!("{path}[{i}]"), "must be a finite number"))
        }
        Some(_) => Err(err(file, path, "must be a finite number")),
        None => Ok(()),
    }
}

pub(super) fn positive(file: &Path, path: &str, value: f64, what: &str) -> Result<(), SpecError> {
    finite(file, path, &[value])?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(err(file, path, format!("{what} must be positive, got {value}")))
    }
}

/// A name as messages and files show it: 1 to 100 characters, none of them a control
/// character (a newline would split a one-line error).
pub(super) fn name(file: &Path, path: &str, name: &str) -> Result<(), SpecError> {
    if name.trim().is_empty() {
        return Err(err(file, path, "must not be empty"));
    }
    if name.chars().count() > 100 || name.chars().any(char::is_control) {
        return Err(err(
            file,
            path,
            "must be at most 100 characters, none of them a control character",
        ));
    }
    Ok(())
}

/// A finite value in `[lo, hi]`, or an error at `path` of `file` saying what the range is
/// (`what`) in `unit`. Public for checks a use of a model adds to its validation (a strike
/// needs a heavier head than the test bodies have).
pub fn within(
    file: &Path,
    path: &str,
    value: f64,
    (lo, hi): (f64, f64),
    unit: &str,
    what: &str,
) -> Result<(), SpecError> {
    finite(file, path, &[value])?;
    if (lo..=hi).contains(&value) {
        return Ok(());
    }
    let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
    let (value, lo, hi) = (number(value), number(lo), number(hi));
    Err(err(file, path, format!("{value}{unit} is outside [{lo}, {hi}]{unit}, {what}")))
}

/// A number as written by hand: plain between 1e-3 and 1e5, in scientific notation beyond.
pub(super) fn number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e5).contains(&x.abs()) { format!("{x}") } else { format!("{x:e}") }
}
