//! Why a solve failed, with the time and state where it did.

use thiserror::Error;

/// Why a solve failed. States are stored as `Vec` so that the error stays small whatever N is
/// (it is built once, on failure).
#[derive(Debug, Error)]
pub enum IntegrateError<E> {
    /// The right-hand side returned an error at this stage point.
    #[error("right-hand side failed at t = {t:?} s: {source}")]
    Rhs {
        /// Stage time.
        t: f64,
        /// Stage state.
        y: Vec<f64>,
        /// The right-hand side's error.
        #[source]
        source: E,
    },
    /// The derivative (or the state) is NaN or infinite, and shortening the step did not help.
    #[error("state or derivative not finite at t = {t:?} s")]
    NonFinite {
        /// Where the non-finite values appeared.
        t: f64,
        /// The state there (possibly itself non-finite).
        y: Vec<f64>,
    },
    /// The step size needed for the tolerance fell to rounding level in t: the solution is
    /// probably singular here.
    #[error("step size underflow at t = {t:?} s (h = {h:e} s)")]
    StepSizeUnderflow {
        /// Time reached.
        t: f64,
        /// The step that was too small.
        h: f64,
        /// State reached.
        y: Vec<f64>,
    },
    /// [`Options::max_steps`](super::Options::max_steps) step attempts did not reach the end.
    #[error("more than {max_steps} steps, stopped at t = {t:?} s")]
    TooManySteps {
        /// Time reached.
        t: f64,
        /// The limit.
        max_steps: usize,
        /// State reached.
        y: Vec<f64>,
    },
    /// An event function returned NaN or an infinity.
    #[error("event function {event} not finite at t = {t:?} s")]
    NonFiniteEvent {
        /// Which event (order of addition).
        event: usize,
        /// Where.
        t: f64,
    },
    /// An option is out of range: tolerances must be finite and non-negative and not both zero,
    /// steps and the event tolerance positive.
    #[error("invalid integrator option {option} = {value}")]
    InvalidOption {
        /// The option's field name.
        option: &'static str,
        /// Its value.
        value: f64,
    },
    /// The end time is not after the start time (the solver integrates forward only).
    #[error("end time {t_end} is not after start time {t0}")]
    InvalidInterval {
        /// Start time.
        t0: f64,
        /// End time.
        t_end: f64,
    },
}
