//! Timings files: the flat `[t_on, t_off]` per generator that `simulate` flies and `optimize`
//! starts from, as a JSON array or an object with a `timings` array (what `optimize --save`
//! and `--json` write). Read here, checked against the model's generators, so that every
//! error names the file and the JSON path.

use std::path::{Path, PathBuf};

use model_spec::Model;
use serde_json::Value;
use thiserror::Error;

use crate::muscle::{MuscleError, MuscleSet};

/// Why a timings file was refused: the file and the problem.
#[derive(Debug, Error)]
#[error("{}: {problem}", file.display())]
pub struct TimingsFileError {
    /// The file.
    pub file: PathBuf,
    /// What is wrong with it.
    pub problem: TimingsProblem,
}

/// What is wrong with a timings file.
#[derive(Debug, Error)]
pub enum TimingsProblem {
    /// It could not be read.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// It is not JSON, or names `timings` twice.
    #[error("{0}")]
    Json(#[from] serde_json::Error),
    /// The timings are not an array.
    #[error("{at}: expected an array of numbers or an object with `timings`")]
    NotAList {
        /// JSON path of the timings.
        at: &'static str,
    },
    /// An element is not a number.
    #[error("{at}[{index}]: {value} is not a number")]
    NotANumber {
        /// JSON path of the timings.
        at: &'static str,
        /// The element's index.
        index: usize,
        /// The element.
        value: Value,
    },
    /// The numbers do not time the model's generators (two each, `0 ≤ t_on ≤ t_off`).
    #[error("{at}: {source}")]
    Generators {
        /// JSON path of the timings.
        at: &'static str,
        /// Why not.
        source: MuscleError,
    },
}

/// An object holding timings among other fields.
#[derive(serde::Deserialize)]
struct TimingsRecord {
    timings: Option<Value>,
}

/// The timings in the file at `path`, checked against `model`'s generators.
pub fn read_timings(path: &Path, model: &Model) -> Result<Vec<f64>, TimingsFileError> {
    let bad = |problem: TimingsProblem| TimingsFileError { file: path.to_owned(), problem };
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.into()))?;
    let text = model_spec::without_byte_order_mark(&text);
    let value: Value = serde_json::from_str(text).map_err(|e| bad(e.into()))?;
    let (list, at) = match value {
        // Read again as a record so that a second `timings` is refused, not silently taken.
        Value::Object(_) => (
            serde_json::from_str::<TimingsRecord>(text)
                .map_err(|e| bad(e.into()))?
                .timings
                .unwrap_or(Value::Null),
            "$.timings",
        ),
        other => (other, "$"),
    };
    let array = list.as_array().ok_or_else(|| bad(TimingsProblem::NotAList { at }))?;
    let numbers = array
        .iter()
        .enumerate()
        .map(|(index, v)| {
            v.as_f64()
                .ok_or_else(|| bad(TimingsProblem::NotANumber { at, index, value: v.clone() }))
        })
        .collect::<Result<Vec<f64>, _>>()?;
    MuscleSet::new(&model.torque_generators)
        .timings(&numbers)
        .map_err(|source| bad(TimingsProblem::Generators { at, source }))?;
    Ok(numbers)
}
