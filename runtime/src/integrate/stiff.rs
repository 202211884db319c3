//! The adaptive stepper of the linearly implicit methods: ROS34PW2 ([`super::rosenbrock`]) and
//! the additive pair ARK4(3)6L[2]SA ([`super::additive`]), which share the linearization W, the
//! error norm, the step-size rule and the cubic Hermite continuous extension.

use super::additive::{self, ARK436};
use super::control::{
    Halt, Position, Span, Tolerances, all_finite, error_norm, initial_step, next_span, non_finite,
    rhs_error, too_many_steps, underflow,
};
use super::dense::Dense;
use super::rosenbrock::{self, GAMMA, Linearization, StepOut};
use super::{FixedStep, IntegrateError, Options, Stats};

/// Which linearly implicit method a stepper takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scheme {
    /// ROS34PW2: 4 evaluations of F a step, third order.
    Rosenbrock,
    /// ARK4(3)6L[2]SA: 6 evaluations of F a step, fourth order.
    Additive,
}

impl Scheme {
    /// The diagonal γ of the stage solves with I − γhW.
    fn gamma(self) -> f64 {
        match self {
            Scheme::Rosenbrock => GAMMA,
            Scheme::Additive => ARK436.gamma,
        }
    }

    /// Exponent of the step-size rule: 1/(q̂ + 1) for an embedded solution of order q̂ (second
    /// order for ROS34PW2, third for the additive pair).
    fn exponent(self) -> f64 {
        match self {
            Scheme::Rosenbrock => 1.0 / 3.0,
            Scheme::Additive => 0.25,
        }
    }

    /// The stages of one trial step from (t, y) with `f0` = F(t, y), I − γhW factored.
    #[allow(clippy::too_many_arguments)]
    fn stages<const N: usize, E, F, W>(
        self,
        rhs: &mut F,
        w: &W,
        span: Span,
        y: &[f64; N],
        f0: &[f64; N],
        out: &mut StepOut<N>,
        rhs_evaluations: &mut usize,
    ) -> Result<(), Halt<E, N>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        W: Linearization<N>,
    {
        match self {
            Scheme::Rosenbrock => rosenbrock::stages(rhs, w, span, y, f0, out, rhs_evaluations),
            Scheme::Additive => {
                additive::stages(&ARK436, rhs, w, span, y, f0, out, rhs_evaluations)
            }
        }
    }
}

/// One fixed step of `scheme` from (t, y) with step h and no error control, W updated at
/// (t, y): for convergence tests.
pub(super) fn fixed_step<const N: usize, E, F, W>(
    scheme: Scheme,
    rhs: &mut F,
    w: &mut W,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> Result<FixedStep<N>, IntegrateError<E>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    W: Linearization<N, Error = E>,
{
    let mut f0 = [0.0; N];
    rhs(t, y, &mut f0).map_err(|source| rhs_error(t, y, source))?;
    w.update(t, y).map_err(|source| rhs_error(t, y, source))?;
    if !all_finite(&f0) || !w.factor(scheme.gamma() * h) {
        return Err(non_finite(t, y));
    }
    let mut out = StepOut { y_new: [0.0; N], error: [0.0; N], f_new: [0.0; N] };
    let mut evaluations = 1;
    let span = Span { t, h, t_new: t + h };
    scheme.stages(rhs, w, span, y, &f0, &mut out, &mut evaluations).map_err(|halt| match halt {
        Halt::Rhs { t, y, source } => rhs_error(t, &y, source),
        Halt::NonFinite { t, y } => non_finite(t, &y),
    })?;
    Ok(FixedStep { y: out.y_new, error: out.error })
}

/// Steps grow by at most this factor…
const GROW_LIMIT: f64 = 6.0;
/// …and shrink by at most this one.
const SHRINK_LIMIT: f64 = 0.2;
/// Safety factor on the predicted optimal step.
const SAFETY: f64 = 0.9;
/// A trial that produced non-finite values or a singular I − γhW is retried this much shorter.
const NON_FINITE_SHRINK: f64 = 0.25;

/// The adaptive stepper: its scheme, current point and F there, proposed step, and the
/// continuous extension of the last accepted step. A step allocates nothing.
pub(crate) struct LinearlyImplicit<const N: usize> {
    scheme: Scheme,
    pub(super) at: Position<N>,
    f: [f64; N],
    h: f64,
    rejected_last: bool,
    /// Where the last rejected trial went non-finite, reported if the step size underflows.
    non_finite: Option<(f64, [f64; N])>,
}

impl<const N: usize> LinearlyImplicit<N> {
    /// Evaluates F and W at (t0, y0) and chooses the first step of `scheme`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new<E, F, W>(
        scheme: Scheme,
        rhs: &mut F,
        w: &mut W,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<Self, IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        W: Linearization<N, Error = E>,
    {
        if !all_finite(&y0) {
            return Err(non_finite(t0, &y0));
        }
        let mut f = [0.0; N];
        rhs(t0, &y0, &mut f).map_err(|source| rhs_error(t0, &y0, source))?;
        if !all_finite(&f) {
            return Err(non_finite(t0, &y0));
        }
        w.update(t0, &y0).map_err(|source| rhs_error(t0, &y0, source))?;
        let mut stats = Stats { rhs_evaluations: 1, jacobian_updates: 1, ..Stats::default() };
        let h = match options.initial_step {
            Some(h) => h,
            None => {
                initial_step(rhs, t0, &y0, &f, options.max_step.min(t_end - t0), tol, &mut stats)?
            }
        };
        Ok(Self {
            scheme,
            at: Position { t: t0, y: y0, dense: Dense::point(t0, &y0), stats },
            f,
            h,
            rejected_last: false,
            non_finite: None,
        })
    }

    /// Forgets the last rejection after a discontinuity in the right-hand side's derivatives.
    pub(crate) fn restart(&mut self) {
        self.rejected_last = false;
    }

    /// Takes one accepted step towards `target` without passing it ([`next_span`]).
    pub(crate) fn step<E, F, W>(
        &mut self,
        rhs: &mut F,
        w: &mut W,
        target: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<(), IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        W: Linearization<N, Error = E>,
    {
        let mut out = StepOut { y_new: [0.0; N], error: [0.0; N], f_new: [0.0; N] };
        loop {
            if self.at.stats.accepted_steps + self.at.stats.rejected_steps >= options.max_steps {
                return Err(too_many_steps(self.at.t, &self.at.y, options));
            }
            let Some(span) = next_span(self.at.t, self.h, target, options) else {
                return Err(underflow(self.non_finite.take(), self.at.t, self.h, &self.at.y));
            };
            let Span { h, t_new, .. } = span;
            self.at.stats.factorizations += 1;
            let outcome = if w.factor(self.scheme.gamma() * h) {
                let evaluations = &mut self.at.stats.rhs_evaluations;
                self.scheme.stages(rhs, w, span, &self.at.y, &self.f, &mut out, evaluations)
            } else {
                Err(Halt::NonFinite { t: self.at.t, y: self.at.y })
            };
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
            let err = error_norm(&out.error, &self.at.y, &out.y_new, tol);
            let factor =
                if err == 0.0 { GROW_LIMIT } else { SAFETY * err.powf(-self.scheme.exponent()) };
            let factor = factor.clamp(SHRINK_LIMIT, GROW_LIMIT);
            self.non_finite = None;
            if err <= 1.0 {
                let mut h_next = h * factor;
                if self.rejected_last {
                    h_next = h_next.min(h);
                }
                self.rejected_last = false;
                self.at.dense =
                    Dense::hermite(self.at.t, h, &self.at.y, &out.y_new, &self.f, &out.f_new);
                self.at.t = t_new;
                self.at.y = out.y_new;
                self.f = out.f_new;
                self.h = h_next;
                self.at.stats.accepted_steps += 1;
                self.at.stats.jacobian_updates += 1;
                w.update(self.at.t, &self.at.y)
                    .map_err(|source| rhs_error(self.at.t, &self.at.y, source))?;
                return Ok(());
            }
            self.at.stats.rejected_steps += 1;
            self.rejected_last = true;
            self.h = h * factor.min(1.0);
        }
    }
}
