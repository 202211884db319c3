//! The solver's settings and the checks a problem passes before anything is evaluated.

use super::IntegrateError;

/// Solver settings. The defaults suit the swing: states are angles (rad), rates (rad/s) and
/// shaft deflections (mm-sized, in m), so an absolute tolerance of 1e-9 is well below anything
/// that matters, and a relative 1e-6 per step is far below the 0.01 m/s to which clubhead
/// speeds are reported. Tighten them to check that a result does not depend on them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Relative tolerance on each state component.
    pub rtol: f64,
    /// Absolute tolerance on each state component (matters where a component is near zero).
    pub atol: f64,
    /// First step; `None` chooses it from the problem (Hairer's heuristic).
    pub initial_step: Option<f64>,
    /// Longest step allowed, e.g. to keep an observer's sampling fine enough.
    pub max_step: f64,
    /// Step attempts (accepted and rejected) before giving up.
    pub max_steps: usize,
    /// Width to which event times are located (s). The dense output is fourth-order accurate,
    /// so the event time's true error is this plus the interpolation error, about the tolerance.
    pub event_tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            initial_step: None,
            max_step: f64::INFINITY,
            max_steps: 100_000,
            event_tolerance: 1e-12,
        }
    }
}

/// Options in range and a forward interval, before anything is evaluated.
pub(super) fn check_problem<E>(
    options: &Options,
    t0: f64,
    t_end: f64,
) -> Result<(), IntegrateError<E>> {
    validate(options)?;
    // Written to reject NaN too.
    if !(t0.is_finite() && t_end.is_finite() && t_end > t0) {
        return Err(IntegrateError::InvalidInterval { t0, t_end });
    }
    Ok(())
}

fn validate<E>(options: &Options) -> Result<(), IntegrateError<E>> {
    let invalid = |option, value| Err(IntegrateError::InvalidOption { option, value });
    let tolerance_ok = |x: f64| x.is_finite() && x >= 0.0;
    if !tolerance_ok(options.rtol) || (options.rtol == 0.0 && options.atol == 0.0) {
        return invalid("rtol", options.rtol);
    }
    if !tolerance_ok(options.atol) {
        return invalid("atol", options.atol);
    }
    // max_step may be infinite.
    if options.max_step.is_nan() || options.max_step <= 0.0 {
        return invalid("max_step", options.max_step);
    }
    if let Some(h) = options.initial_step
        && !(h.is_finite() && h > 0.0)
    {
        return invalid("initial_step", h);
    }
    if !(options.event_tolerance.is_finite() && options.event_tolerance > 0.0) {
        return invalid("event_tolerance", options.event_tolerance);
    }
    Ok(())
}
