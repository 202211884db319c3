//! Terminal events: which sign changes of an event function count, and its values checked.

use super::IntegrateError;

/// Which sign changes of an event function count.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// From negative to zero or positive.
    Rising,
    /// From positive to zero or negative.
    Falling,
    /// Either.
    Either,
}

impl Direction {
    /// Whether g went from `before` to `after` across zero in this direction. A value exactly
    /// zero at the start of a step does not count: the crossing was there already (or is the
    /// event the solve has just stopped at).
    pub(super) fn crossed(self, before: f64, after: f64) -> bool {
        let rising = before < 0.0 && after >= 0.0;
        let falling = before > 0.0 && after <= 0.0;
        match self {
            Self::Rising => rising,
            Self::Falling => falling,
            Self::Either => rising || falling,
        }
    }
}

pub(super) fn finite_event<E>(value: f64, event: usize, t: f64) -> Result<f64, IntegrateError<E>> {
    if value.is_finite() { Ok(value) } else { Err(IntegrateError::NonFiniteEvent { event, t }) }
}
