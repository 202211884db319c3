//! The Dormand–Prince 5(4) pair (Dormand & Prince 1980, "A family of embedded Runge–Kutta
//! formulae", J. Comput. Appl. Math. 6; Hairer, Nørsett & Wanner, *Solving Ordinary Differential
//! Equations I*, 2nd ed., Table II.5.2), its continuous extension (ibid. II.6, coefficients of
//! Hairer's DOPRI5 code) and the adaptive stepper built on them.
//!
//! The fifth-order solution is propagated (local extrapolation) and the embedded fourth-order
//! one only estimates the error. The seventh stage is evaluated at the new point with the new
//! state, so it is the first stage of the next step (FSAL): six right-hand-side evaluations per
//! step.

use super::control::{
    Halt, Position, Span, Tolerances, all_finite, error_norm, initial_step, next_span, non_finite,
    rhs_error, too_many_steps, underflow,
};
use super::dense::Dense;
use super::{FixedStep, IntegrateError, Options, Stats};

/// Stage rows of the Butcher matrix, row s giving stage s + 1 (the first stage is f(t, y)).
/// The last row holds the fifth-order weights b: that "stage" is the new state (FSAL).
pub(crate) const A: [&[f64]; 6] = [
    &[1.0 / 5.0],
    &[3.0 / 40.0, 9.0 / 40.0],
    &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
    &[19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0],
    &[9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0],
    &[35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];

/// Nodes of stages 2 to 6 (stage 7 sits at the end of the step, taken exactly).
pub(crate) const C: [f64; 5] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0];

/// Fifth- minus fourth-order weights: h Σ E_j k_j estimates the local error of the fourth-order
/// solution, an upper bound for that of the fifth-order one we keep.
pub(crate) const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Weights of the fourth-order continuous extension's last coefficient (Hairer's `d1`…`d7`).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Safety factor on the predicted optimal step, so that most steps are accepted.
const SAFETY: f64 = 0.9;
/// Steps shrink by at most this factor per rejection and per accepted step…
const SHRINK_LIMIT: f64 = 0.2;
/// …and grow by at most this factor per accepted step.
const GROW_LIMIT: f64 = 10.0;
/// PI stabilisation exponent β of Hairer's DOPRI5: damps step-size oscillation when the step is
/// limited by stability rather than accuracy.
const BETA: f64 = 0.04;
/// The integral exponent 1/5 − 0.75β, so the controller still has order-5 behaviour.
const ALPHA: f64 = 0.2 - 0.75 * BETA;
/// Floor of the remembered error, so one very accurate step does not inflate the next.
const MIN_ERR_OLD: f64 = 1e-4;
/// A trial step that produced non-finite values is retried this much shorter: the error
/// estimate says nothing then, so cut hard.
const NON_FINITE_SHRINK: f64 = 0.25;

/// Computes stages 2 to 7 of a step from (t, y), given `k[0] = f(t, y)`. On success `y_new` holds
/// the fifth-order solution and `k[6] = f(t_new, y_new)`.
fn stages<const N: usize, E, F>(
    rhs: &mut F,
    Span { t, h, t_new }: Span,
    y: &[f64; N],
    k: &mut [[f64; N]; 7],
    y_new: &mut [f64; N],
    rhs_evaluations: &mut usize,
) -> Result<(), Halt<E, N>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    for (s, row) in A.iter().enumerate() {
        let stage: [f64; N] = std::array::from_fn(|i| {
            let slope: f64 = row.iter().zip(k.iter()).map(|(a, kj)| a * kj[i]).sum();
            y[i] + h * slope
        });
        let t_stage = if s < C.len() { t + C[s] * h } else { t_new };
        if s == A.len() - 1 {
            *y_new = stage;
            if !all_finite(y_new) {
                return Err(Halt::NonFinite { t: t_new, y: *y_new });
            }
        }
        *rhs_evaluations += 1;
        rhs(t_stage, &stage, &mut k[s + 1]).map_err(|source| Halt::Rhs {
            t: t_stage,
            y: stage,
            source,
        })?;
        if !all_finite(&k[s + 1]) {
            return Err(Halt::NonFinite { t: t_stage, y: stage });
        }
    }
    Ok(())
}

/// The embedded error estimate h Σ E_j k_j.
fn error_estimate<const N: usize>(h: f64, k: &[[f64; N]; 7]) -> [f64; N] {
    std::array::from_fn(|i| h * E.iter().zip(k).map(|(e, kj)| e * kj[i]).sum::<f64>())
}

/// One fixed step of the Dormand–Prince pair from (t, y) with step h, with no error control:
/// for convergence tests and fixed-step use. Seven right-hand-side evaluations.
pub fn dopri5_step<const N: usize, E, F>(
    rhs: &mut F,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> Result<FixedStep<N>, IntegrateError<E>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    let mut k = [[0.0; N]; 7];
    rhs(t, y, &mut k[0]).map_err(|source| rhs_error(t, y, source))?;
    if !all_finite(&k[0]) {
        return Err(non_finite(t, y));
    }
    let mut y_new = [0.0; N];
    let mut evaluations = 1;
    let span = Span { t, h, t_new: t + h };
    stages(rhs, span, y, &mut k, &mut y_new, &mut evaluations).map_err(|halt| match halt {
        Halt::Rhs { t, y, source } => rhs_error(t, &y, source),
        Halt::NonFinite { t, y } => non_finite(t, &y),
    })?;
    Ok(FixedStep { y: y_new, error: error_estimate(h, &k) })
}

/// The adaptive stepper: current point, FSAL derivative, step-size controller state and the
/// continuous extension of the last accepted step. Everything lives inline: a step allocates
/// nothing.
pub(crate) struct Dopri5<const N: usize> {
    pub(super) at: Position<N>,
    /// k[0] = f(t, y); the rest are scratch for the stages of the next step.
    k: [[f64; N]; 7],
    /// Proposed size of the next step.
    h: f64,
    /// Error of the last accepted step, the "P" memory of the PI controller.
    err_old: f64,
    rejected_last: bool,
    /// The point where the last rejected trial produced non-finite values, reported if the step
    /// size then underflows: the cause is more useful than the symptom.
    non_finite: Option<(f64, [f64; N])>,
}

impl<const N: usize> Dopri5<N> {
    /// Evaluates f(t0, y0) and chooses the first step (Hairer's `hinit` unless the caller gives
    /// one). A non-finite initial state or derivative is an error at once: no step size can help.
    pub(crate) fn new<E, F>(
        rhs: &mut F,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<Self, IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    {
        if !all_finite(&y0) {
            return Err(non_finite(t0, &y0));
        }
        let mut k = [[0.0; N]; 7];
        rhs(t0, &y0, &mut k[0]).map_err(|source| rhs_error(t0, &y0, source))?;
        if !all_finite(&k[0]) {
            return Err(non_finite(t0, &y0));
        }
        let mut stats = Stats { rhs_evaluations: 1, ..Stats::default() };
        let h = match options.initial_step {
            Some(h) => h,
            None => initial_step(
                rhs,
                t0,
                &y0,
                &k[0],
                options.max_step.min(t_end - t0),
                tol,
                &mut stats,
            )?,
        };
        Ok(Self {
            at: Position { t: t0, y: y0, dense: Dense::point(t0, &y0), stats },
            k,
            h,
            err_old: MIN_ERR_OLD,
            rejected_last: false,
            non_finite: None,
        })
    }

    /// Forgets the controller's memory after a discontinuity in the right-hand side's
    /// derivatives: the last error says nothing about the smoothness beyond it.
    pub(crate) fn restart(&mut self) {
        self.err_old = MIN_ERR_OLD;
        self.rejected_last = false;
    }

    /// Takes one accepted step towards `target` without passing it, landing on it exactly when
    /// it is near ([`next_span`]).
    pub(crate) fn step<E, F>(
        &mut self,
        rhs: &mut F,
        target: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<(), IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    {
        let mut y_new = [0.0; N];
        loop {
            if self.at.stats.accepted_steps + self.at.stats.rejected_steps >= options.max_steps {
                return Err(too_many_steps(self.at.t, &self.at.y, options));
            }
            let Some(span) = next_span(self.at.t, self.h, target, options) else {
                return Err(underflow(self.non_finite.take(), self.at.t, self.h, &self.at.y));
            };
            let Span { h, t_new, .. } = span;
            let outcome = stages(
                rhs,
                span,
                &self.at.y,
                &mut self.k,
                &mut y_new,
                &mut self.at.stats.rhs_evaluations,
            );
            match outcome {
                Ok(()) => {}
                Err(Halt::Rhs { t, y, source }) => return Err(rhs_error(t, &y, source)),
                Err(Halt::NonFinite { t, y }) => {
                    self.at.stats.rejected_steps += 1;
                    self.non_finite = Some((t, y));
                    self.rejected_last = true;
                    self.h = NON_FINITE_SHRINK * h;
                    continue;
                }
            }
            let err = error_norm(&error_estimate(h, &self.k), &self.at.y, &y_new, tol);
            let fac11 = err.powf(ALPHA);
            if err <= 1.0 {
                // PI control: shrink the step when the error grew since the last step.
                let fac = (fac11 / self.err_old.powf(BETA) / SAFETY)
                    .clamp(1.0 / GROW_LIMIT, 1.0 / SHRINK_LIMIT);
                let mut h_next = h / fac;
                if self.rejected_last {
                    // Just recovered from a rejection: do not grow straight back into it.
                    h_next = h_next.min(h);
                }
                self.err_old = err.max(MIN_ERR_OLD);
                self.rejected_last = false;
                self.non_finite = None;
                self.store_dense(h, &y_new);
                self.at.t = t_new;
                self.at.y = y_new;
                self.k[0] = self.k[6];
                self.h = h_next;
                self.at.stats.accepted_steps += 1;
                return Ok(());
            }
            self.at.stats.rejected_steps += 1;
            self.rejected_last = true;
            self.non_finite = None;
            self.h = h / (fac11 / SAFETY).min(1.0 / SHRINK_LIMIT);
        }
    }

    /// Builds the continuous extension of the step just computed (before t, y are advanced).
    fn store_dense(&mut self, h: f64, y_new: &[f64; N]) {
        let (y, k) = (&self.at.y, &self.k);
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = y_new[i] - y[i];
            let bspl = h * k[0][i] - dy;
            r[0][i] = y[i];
            r[1][i] = dy;
            r[2][i] = bspl;
            r[3][i] = dy - h * k[6][i] - bspl;
            r[4][i] = h * D.iter().zip(k).map(|(d, kj)| d * kj[i]).sum::<f64>();
        }
        self.at.dense = Dense { t0: self.at.t, h, r };
    }
}
