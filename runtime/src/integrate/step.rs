//! An accepted step as an observer sees it.

use super::dense::Dense;

/// One accepted step as seen by an observer: its interval, end state and continuous extension.
/// When an event fires inside the step, the step is cut at the event.
pub struct Step<'s, const N: usize> {
    pub(super) dense: &'s Dense<N>,
    pub(super) t_end: f64,
    pub(super) y_end: &'s [f64; N],
}

impl<const N: usize> Step<'_, N> {
    /// Start of the step (equal to the end for the initial point, shown as a zero-length step).
    pub fn t_start(&self) -> f64 {
        self.dense.t_start()
    }

    /// End of the step.
    pub fn t_end(&self) -> f64 {
        self.t_end
    }

    /// State at the end of the step.
    pub fn y_end(&self) -> &[f64; N] {
        self.y_end
    }

    /// State at `t` within the step, from the fourth-order dense output (exact at the step's
    /// ends). Outside the step this extrapolates, without any accuracy promise.
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        if t == self.t_end { *self.y_end } else { self.dense.eval(t) }
    }
}
