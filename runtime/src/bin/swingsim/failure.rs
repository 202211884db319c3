//! How a failure maps to the exit code: bad input (2) or a failed run (1). Library errors are
//! turned into one of the two here, once.

use runtime::design::DesignError;
use runtime::study::StudyError;
use runtime::swing::SwingError;

/// A failure, with the exit code it maps to.
pub enum Failure {
    /// Bad input: exit code 2.
    Input(String),
    /// The run failed: exit code 1.
    Run(String),
}

pub fn swing_failure(e: SwingError) -> Failure {
    match e {
        SwingError::Timing(_) | SwingError::InvalidSetting { .. } => Failure::Input(e.to_string()),
        SwingError::NotASwing(_)
        | SwingError::DimensionMismatch { .. }
        | SwingError::StaleSimulator { .. }
        | SwingError::StaleShaft { .. }
        | SwingError::ShaftFile { .. } => Failure::Input(e.to_string()),
        SwingError::NoImpact { .. } | SwingError::Integration(_) | SwingError::Equilibrium(_) => {
            Failure::Run(format!("swing: {e}"))
        }
    }
}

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
