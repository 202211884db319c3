//! How a failure is reported: bad input or a failed run, with the file and JSON path of a
//! refused model and the time of a failed swing. Library errors are turned into a failure
//! here, once.

use model_spec::SpecError;
use std::path::PathBuf;

use crate::design::DesignError;
use crate::integrate::IntegrateError;
use crate::study::StudyError;
use crate::swing::SwingError;

/// A failure: its one-line message and what kind of failure it is (the command line's exit
/// code is 2 for bad input, 1 for a failed run).
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// Bad input.
    Input(String),
    /// The run failed.
    Run(String),
    /// A model or shaft file was refused (bad input).
    Model {
        /// The message, naming the file and the path.
        message: String,
        /// The file.
        file: PathBuf,
        /// The JSON path of the offending value (`$` for the whole file).
        path: String,
    },
    /// A swing failed while it was flown (the run failed).
    Swing {
        /// The message.
        message: String,
        /// The simulated time at which it failed (s), when it has one.
        time_s: Option<f64>,
    },
}

impl Failure {
    /// The one-line message.
    pub fn message(&self) -> &str {
        match self {
            Failure::Input(m) | Failure::Run(m) => m,
            Failure::Model { message, .. } | Failure::Swing { message, .. } => message,
        }
    }

    /// Whether the input is at fault (else the run failed).
    pub fn is_input(&self) -> bool {
        matches!(self, Failure::Input(_) | Failure::Model { .. })
    }

    /// The same failure with `context: ` before its message.
    pub fn within(self, context: &str) -> Self {
        let put = |m: String| format!("{context}: {m}");
        match self {
            Failure::Input(m) => Failure::Input(put(m)),
            Failure::Run(m) => Failure::Run(put(m)),
            Failure::Model { message, file, path } => {
                Failure::Model { message: put(message), file, path }
            }
            Failure::Swing { message, time_s } => Failure::Swing { message: put(message), time_s },
        }
    }
}

impl From<SpecError> for Failure {
    fn from(e: SpecError) -> Self {
        model_failure(&e, one_line(&e.to_string()))
    }
}

/// A refused model or shaft file reported with `message`.
pub(super) fn model_failure(e: &SpecError, message: String) -> Failure {
    let file = match e {
        SpecError::Io { file, .. }
        | SpecError::Syntax { file, .. }
        | SpecError::Invalid { file, .. }
        | SpecError::Profile { file, .. } => file.clone(),
    };
    Failure::Model { message, file, path: e.path().to_owned() }
}

/// A swing's error as a failure.
pub fn swing_failure(e: SwingError) -> Failure {
    match e {
        SwingError::Timing(_) | SwingError::InvalidSetting { .. } => Failure::Input(e.to_string()),
        SwingError::NotASwing(_)
        | SwingError::DimensionMismatch { .. }
        | SwingError::StaleSimulator { .. }
        | SwingError::StaleShaft { .. }
        | SwingError::ShaftFile { .. }
        | SwingError::NoSensitivities { .. } => Failure::Input(e.to_string()),
        SwingError::NoImpact { max_time_s } => {
            Failure::Swing { message: format!("swing: {e}"), time_s: Some(max_time_s) }
        }
        SwingError::Integration(ref i) => {
            let time_s = match i {
                IntegrateError::Rhs { t, .. }
                | IntegrateError::NonFinite { t, .. }
                | IntegrateError::StepSizeUnderflow { t, .. }
                | IntegrateError::TooManySteps { t, .. }
                | IntegrateError::NonFiniteEvent { t, .. } => Some(*t),
                _ => None,
            };
            Failure::Swing { message: format!("swing: {e}"), time_s }
        }
        SwingError::Equilibrium(_) => {
            Failure::Swing { message: format!("swing: {e}"), time_s: None }
        }
    }
}

/// A study's error as a failure.
pub fn study_failure(e: StudyError) -> Failure {
    match e {
        StudyError::Swing(e) => swing_failure(e),
        StudyError::NoDefaultStart { .. } | StudyError::InvalidStart { .. } => {
            Failure::Input(e.to_string())
        }
        StudyError::NoFeasibleSwing { .. } | StudyError::Impact(_) | StudyError::Flight(_) => {
            Failure::Run(e.to_string())
        }
    }
}

/// A design's error as a failure.
pub fn design_failure(e: DesignError) -> Failure {
    match e {
        DesignError::Study(e) => study_failure(e),
        other => Failure::Run(other.to_string()),
    }
}

/// The message on one line, its whitespace runs collapsed to single spaces.
pub fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The message with control characters escaped (a newline in a file name or a model's name
/// would break a one-line report).
pub fn visible(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    for c in message.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}
