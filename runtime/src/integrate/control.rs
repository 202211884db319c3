//! What both adaptive methods share: the scaled error norm, the first-step heuristic, where a
//! trial step ends, and the failures of a step.

use super::dense::Dense;
use super::{IntegrateError, Options, Stats};

/// Where a stepper is: the end of its last accepted step, that step's continuous extension,
/// and the work done so far.
pub(super) struct Position<const N: usize> {
    pub(super) t: f64,
    pub(super) y: [f64; N],
    pub(super) dense: Dense<N>,
    pub(super) stats: Stats,
}

/// The tolerances of the error norm, with one absolute tolerance per state component.
#[derive(Debug, Clone, Copy)]
pub(super) struct Tolerances<const N: usize> {
    pub(super) rtol: f64,
    pub(super) atol: [f64; N],
}

/// Why the stages of a trial step could not all be computed.
pub(super) enum Halt<E, const N: usize> {
    /// The right-hand side refused the stage point.
    Rhs { t: f64, y: [f64; N], source: E },
    /// A stage derivative or the new state is not finite.
    NonFinite { t: f64, y: [f64; N] },
}

pub(super) fn all_finite<const N: usize>(v: &[f64; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A trial step: from `t` to `t_new` = t + h, the end passed separately so that a step can land
/// exactly on a given time despite rounding in t + h.
#[derive(Clone, Copy)]
pub(super) struct Span {
    pub(super) t: f64,
    pub(super) h: f64,
    pub(super) t_new: f64,
}

/// The scaled RMS norm of Hairer's codes: a step is acceptable when it is at most 1.
pub(super) fn error_norm<const N: usize>(
    err: &[f64; N],
    y: &[f64; N],
    y_new: &[f64; N],
    tol: &Tolerances<N>,
) -> f64 {
    if N == 0 {
        return 0.0;
    }
    let sum: f64 = (0..N)
        .map(|i| {
            let scale = tol.atol[i] + tol.rtol * y[i].abs().max(y_new[i].abs());
            (err[i] / scale).powi(2)
        })
        .sum();
    (sum / N as f64).sqrt()
}

pub(super) fn rhs_error<E, const N: usize>(t: f64, y: &[f64; N], source: E) -> IntegrateError<E> {
    IntegrateError::Rhs { t, y: y.to_vec(), source }
}

pub(super) fn non_finite<E, const N: usize>(t: f64, y: &[f64; N]) -> IntegrateError<E> {
    IntegrateError::NonFinite { t, y: y.to_vec() }
}

/// Hairer's starting-step heuristic (`hinit` of DOPRI5): a step with an explicit-Euler error of
/// about 1 % of the tolerance, refined with one more evaluation to estimate the second
/// derivative, so that the first step is neither wasted nor rejected many times. It assumes a
/// fifth-order method; for the third-order Rosenbrock–W steps it is only a starting guess
/// that the controller corrects within a few steps. `h_max`: the longest first step allowed.
pub(super) fn initial_step<const N: usize, E, F>(
    rhs: &mut F,
    t0: f64,
    y0: &[f64; N],
    f0: &[f64; N],
    h_max: f64,
    tol: &Tolerances<N>,
    stats: &mut Stats,
) -> Result<f64, IntegrateError<E>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    let scale: [f64; N] = std::array::from_fn(|i| tol.atol[i] + tol.rtol * y0[i].abs());
    let norm2 = |v: &[f64; N]| -> f64 { (0..N).map(|i| (v[i] / scale[i]).powi(2)).sum() };
    let (dnf, dny) = (norm2(f0), norm2(y0));
    let h0 = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6_f64.min(h_max)
    } else {
        ((dny / dnf).sqrt() * 0.01).min(h_max)
    };
    let y1: [f64; N] = std::array::from_fn(|i| y0[i] + h0 * f0[i]);
    let mut f1 = [0.0; N];
    stats.rhs_evaluations += 1;
    rhs(t0 + h0, &y1, &mut f1).map_err(|source| rhs_error(t0 + h0, &y1, source))?;
    let diff: [f64; N] = std::array::from_fn(|i| f1[i] - f0[i]);
    let der2 = norm2(&diff).sqrt() / h0;
    if !der2.is_finite() {
        // The trial point is outside the right-hand side's domain: start small, let the
        // controller grow the step.
        return Ok(h0 * 1e-3);
    }
    let der12 = der2.max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / der12).powf(0.2) };
    Ok((100.0 * h0).min(h1).min(h_max))
}

/// Where a step ends when it was proposed as `h` from `t` towards `target`: on the target
/// when it is near (within 10 % more than the proposed step, so no sliver of a step is left
/// over, but never more than the maximum step), otherwise after h. `None` when the step no
/// longer changes t in a meaningful way (Hairer's test, with a margin): a landing step may be
/// shorter, it only closes a gap.
pub(super) fn next_span(t: f64, h_proposed: f64, target: f64, options: &Options) -> Option<Span> {
    let h_prop = h_proposed.min(options.max_step);
    let remaining = target - t;
    let (h, t_new) = if remaining <= (1.1 * h_prop).min(options.max_step) {
        (remaining, target)
    } else {
        (h_prop, t + h_prop)
    };
    let h_min = 16.0 * f64::EPSILON * t.abs().max(target.abs());
    if t_new != target && h <= h_min { None } else { Some(Span { t, h, t_new }) }
}

/// The error for a step size that underflowed: the non-finite values that drove the step down,
/// if that is what happened (the cause is more useful than the symptom), else the underflow.
pub(super) fn underflow<E, const N: usize>(
    non_finite_at: Option<(f64, [f64; N])>,
    t: f64,
    h: f64,
    y: &[f64; N],
) -> IntegrateError<E> {
    match non_finite_at {
        Some((t, y)) => non_finite(t, &y),
        None => IntegrateError::StepSizeUnderflow { t, h, y: y.to_vec() },
    }
}

/// The error once [`Options::max_steps`] step attempts have been made.
pub(super) fn too_many_steps<E, const N: usize>(
    t: f64,
    y: &[f64; N],
    options: &Options,
) -> IntegrateError<E> {
    IntegrateError::TooManySteps { t, max_steps: options.max_steps, y: y.to_vec() }
}

/// The end of a trial step: `y_new` checked finite, then F(t_new, y_new) into `f_new` (for the
/// continuous extension, and the next step's first stage), checked too.
pub(super) fn evaluate_end<const N: usize, E, F>(
    rhs: &mut F,
    t_new: f64,
    y_new: &[f64; N],
    f_new: &mut [f64; N],
    rhs_evaluations: &mut usize,
) -> Result<(), Halt<E, N>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    if !all_finite(y_new) {
        return Err(Halt::NonFinite { t: t_new, y: *y_new });
    }
    *rhs_evaluations += 1;
    rhs(t_new, y_new, f_new).map_err(|source| Halt::Rhs { t: t_new, y: *y_new, source })?;
    if !all_finite(f_new) {
        return Err(Halt::NonFinite { t: t_new, y: *y_new });
    }
    Ok(())
}
