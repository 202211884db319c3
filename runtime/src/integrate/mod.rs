//! Time integration of the equations of motion: adaptive one-step solvers with dense output,
//! event location and breakpoints, for state vectors of fixed size `[f64; N]`.
//!
//! Two methods share the step-size control, the events, the breakpoints and the observer:
//!
//! - **Dormand–Prince 5(4)** ([`Solver::solve`]): the explicit pair with FSAL, PI step-size
//!   control and its fourth-order continuous extension, as in Hairer's DOPRI5 (Hairer, Nørsett
//!   & Wanner, *Solving Ordinary Differential Equations I*, II.4–II.6); see [`dopri5_step`] for
//!   the tableau. The swing's default for a rigid club, whose equations are not stiff.
//! - **Rosenbrock–W ROS34PW2** ([`Solver::solve_stiff`]): linearly implicit, third order with
//!   an embedded second-order estimate, L-stable (Rang & Angermann 2005), whatever W
//!   approximates the Jacobian; its dense output is the cubic Hermite interpolant. See
//!   [`ros34pw2_step`]. The swing's default with a flexible shaft, whose stiff axial mode would
//!   otherwise bind an explicit method's steps.
//!
//! Classical fixed-step RK4 ([`rk4_step`]) is the independent reference the tests check the
//! adaptive solvers against, and the ball flight's integrator. The swing needs three things
//! beyond stepping:
//!
//! - **Events.** Impact is the first time the face centre crosses a plane moving one way (model
//!   reference section 5): a scalar function g(t, y) with a [`Direction`]. A sign change over an
//!   accepted step is refined by Brent's method ([`find_root`]) on the dense output to
//!   [`Options::event_tolerance`], and the solve stops there with the interpolated state.
//! - **Breakpoints.** The muscle torques have kinks at the switch times
//!   ([`crate::muscle::switch_times`]). Steps end exactly on each breakpoint and the step-size
//!   controller restarts there, so no step straddles a kink (which would make the error estimate
//!   meaningless and cost rejected steps).
//! - **Observation.** An observer sees every accepted step ([`Step`]: its ends and its dense
//!   output) and may stop the solve, e.g. when the shaft tip deflects too far; [`Recorder`]
//!   keeps a trajectory.
//!
//! Integration runs forward in time only. Nothing allocates inside a step: stages, the dense
//! output and the state are arrays on the stack (events and the observer are boxed once, when
//! the solver is built).
//!
//! Failures are typed ([`IntegrateError`]) and carry the time and state. The right-hand side
//! reports its own failures as `Err(E)`; non-finite derivatives or states are caught by the
//! solver. A trial step that produces non-finite values is retried shorter (a too-long step can
//! leave the right-hand side's domain); if that does not help before the step size underflows,
//! the error names the point where the values went non-finite.

mod cholesky;
mod control;
mod dense;
mod dopri5;
mod lu;
mod record;
mod rk4;
mod root;
mod rosenbrock;

use std::ops::ControlFlow;

use thiserror::Error;

pub use cholesky::Cholesky;
use control::{Position, Tolerances};
use dense::Dense;
use dopri5::Dopri5;
pub use dopri5::dopri5_step;
pub use lu::Lu;
pub use record::Recorder;
pub use rk4::{rk4_step, rk4_step_from};
pub use root::find_root;
use rosenbrock::RosenbrockW;
pub use rosenbrock::{DenseJacobian, Linearization, ros34pw2_step};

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

/// One fixed step of a method without error control ([`dopri5_step`], [`ros34pw2_step`]):
/// for convergence tests and fixed-step use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedStep<const N: usize> {
    /// The solution at t + h (fifth order for Dormand–Prince, third for ROS34PW2).
    pub y: [f64; N],
    /// The solution minus the embedded one of one order less: the local error estimate the
    /// adaptive solver controls (O(h⁵) and O(h³)).
    pub error: [f64; N],
}

/// Work done by a solve.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub accepted_steps: usize,
    /// Rejected step attempts (error too large or non-finite values).
    pub rejected_steps: usize,
    /// Right-hand-side evaluations, including the initial-step heuristic's.
    pub rhs_evaluations: usize,
    /// Event-function evaluations, including those of root finding.
    pub event_evaluations: usize,
    /// Updates of the Rosenbrock–W matrix W (one per accepted step and one at the start; 0
    /// for Dormand–Prince).
    pub jacobian_updates: usize,
    /// Factorizations of I − γhW (one per step attempt; 0 for Dormand–Prince).
    pub factorizations: usize,
}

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
    fn crossed(self, before: f64, after: f64) -> bool {
        let rising = before < 0.0 && after >= 0.0;
        let falling = before > 0.0 && after <= 0.0;
        match self {
            Self::Rising => rising,
            Self::Falling => falling,
            Self::Either => rising || falling,
        }
    }
}

/// Why a solve ended normally.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// Reached the end time.
    End,
    /// An event fired; `index` counts events in the order they were added to the solver.
    Event {
        /// Which event.
        index: usize,
    },
    /// The observer asked to stop.
    Observer,
}

/// The end of a solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution<const N: usize> {
    /// Final time: the end time, the located event time, or the end of the step at which the
    /// observer stopped.
    pub t: f64,
    /// State at `t` (interpolated on the dense output for an event).
    pub y: [f64; N],
    /// Why the solve ended.
    pub stop: Stop,
    /// Work done.
    pub stats: Stats,
}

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
    /// [`Options::max_steps`] step attempts did not reach the end.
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

/// One accepted step as seen by an observer: its interval, end state and continuous extension.
/// When an event fires inside the step, the step is cut at the event.
pub struct Step<'s, const N: usize> {
    dense: &'s Dense<N>,
    t_end: f64,
    y_end: &'s [f64; N],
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

type EventFn<'a, const N: usize> = Box<dyn FnMut(f64, &[f64; N]) -> f64 + 'a>;
type Observer<'a, const N: usize> = Box<dyn FnMut(&Step<'_, N>) -> ControlFlow<()> + 'a>;

/// An adaptive Dormand–Prince solver with its events, breakpoints and observer, built once per
/// solve and consumed by [`Solver::solve`].
///
/// ```
/// use std::convert::Infallible;
/// use runtime::integrate::{Direction, Options, Solver, Stop};
///
/// // A ball thrown up at 10 m/s lands when its height falls through zero, at 2·10/g.
/// let g = 9.81;
/// let rhs = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| -> Result<(), Infallible> {
///     *dy = [y[1], -g];
///     Ok(())
/// };
/// let solution = Solver::new(Options::default())
///     .event(Direction::Falling, |_t, y: &[f64; 2]| y[0])
///     .solve(rhs, 0.0, [0.0, 10.0], 10.0)
///     .unwrap();
/// assert_eq!(solution.stop, Stop::Event { index: 0 });
/// assert!((solution.t - 20.0 / g).abs() < 1e-9);
/// ```
pub struct Solver<'a, const N: usize> {
    options: Options,
    atol: Option<[f64; N]>,
    breakpoints: Vec<f64>,
    events: Vec<(Direction, EventFn<'a, N>)>,
    observer: Option<Observer<'a, N>>,
}

impl<'a, const N: usize> Solver<'a, N> {
    /// A solver with these settings, no events, breakpoints or observer.
    pub fn new(options: Options) -> Self {
        Self { options, atol: None, breakpoints: Vec::new(), events: Vec::new(), observer: None }
    }

    /// Replaces [`Options::atol`] by one absolute tolerance per state component, for states
    /// whose components have different scales (angles beside millimetre deflections).
    pub fn absolute_tolerances(mut self, atol: [f64; N]) -> Self {
        self.atol = Some(atol);
        self
    }

    /// The error norm's tolerances, once the options and the interval are checked.
    fn tolerances<E>(&self, t0: f64, t_end: f64) -> Result<Tolerances<N>, IntegrateError<E>> {
        check_problem(&self.options, t0, t_end)?;
        let atol = self.atol.unwrap_or([self.options.atol; N]);
        if let Some(&bad) = atol.iter().find(|a| !(a.is_finite() && **a >= 0.0)) {
            return Err(IntegrateError::InvalidOption { option: "atol", value: bad });
        }
        if self.options.rtol == 0.0 && atol.contains(&0.0) {
            return Err(IntegrateError::InvalidOption { option: "atol", value: 0.0 });
        }
        Ok(Tolerances { rtol: self.options.rtol, atol })
    }

    /// Adds times at which a step must end and the controller restart: kinks of the right-hand
    /// side, such as the torque generators' switch times. Times outside the open interval
    /// (t0, t_end), and NaNs, are ignored, and so is a time within rounding of t0, t_end or
    /// the breakpoint before it (16 ulps of the interval's larger end): no step could be that
    /// short, and the kink is where the step ends anyway.
    ///
    /// Both steps next to a breakpoint evaluate the right-hand side at the breakpoint itself, so
    /// it must be continuous there; a jump in the right-hand side would need one-sided
    /// evaluation, which this solver does not offer.
    pub fn breakpoints(mut self, times: &[f64]) -> Self {
        self.breakpoints.extend_from_slice(times);
        self
    }

    /// Adds a terminal event: the solve stops at the first crossing of zero by `g(t, y)` in
    /// `direction`. Crossings are detected from g's signs at step ends, so g should be
    /// continuous and should not cross and re-cross within one step.
    pub fn event(
        mut self,
        direction: Direction,
        g: impl FnMut(f64, &[f64; N]) -> f64 + 'a,
    ) -> Self {
        self.events.push((direction, Box::new(g)));
        self
    }

    /// Sets the observer, called with the initial point (as a zero-length step) and after
    /// every accepted step. Returning `ControlFlow::Break` ends the solve at that step's end
    /// with [`Stop::Observer`], even if an event fired in it.
    pub fn observer(mut self, observer: impl FnMut(&Step<'_, N>) -> ControlFlow<()> + 'a) -> Self {
        self.observer = Some(Box::new(observer));
        self
    }

    /// Integrates y' = rhs(t, y) from (t0, y0) until `t_end`, an event or the observer stops it,
    /// with the Dormand–Prince method.
    ///
    /// `rhs(t, y, dy)` writes the derivative into `dy`; an `Err` aborts the solve with
    /// [`IntegrateError::Rhs`].
    pub fn solve<E, F>(
        self,
        mut rhs: F,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
    ) -> Result<Solution<N>, IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    {
        let tol = self.tolerances(t0, t_end)?;
        let method = Dopri5::new(&mut rhs, t0, y0, t_end, &self.options, &tol)?;
        self.drive(Explicit { method, rhs }, &tol, t0, y0, t_end)
    }

    /// As [`solve`](Self::solve), with the linearly implicit Rosenbrock–W method ROS34PW2 for
    /// stiff problems, `w` giving its approximate Jacobian and the linear solves. The stiff
    /// modes are damped instead of resolved (the method is L-stable), so the step follows the
    /// slow part of the solution only; the dense output is third-order (cubic Hermite).
    pub fn solve_stiff<E, F, W>(
        self,
        mut rhs: F,
        mut w: W,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
    ) -> Result<Solution<N>, IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        W: Linearization<N, Error = E>,
    {
        let tol = self.tolerances(t0, t_end)?;
        let method = RosenbrockW::new(&mut rhs, &mut w, t0, y0, t_end, &self.options, &tol)?;
        self.drive(LinearlyImplicit { method, rhs, w }, &tol, t0, y0, t_end)
    }

    /// The solve loop common to both methods: steps, breakpoints, events and the observer.
    fn drive<E, St: Stepper<N, E>>(
        mut self,
        mut stepper: St,
        tol: &Tolerances<N>,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
    ) -> Result<Solution<N>, IntegrateError<E>> {
        let options = self.options;
        let mut breakpoints: Vec<f64> =
            self.breakpoints.iter().copied().filter(|&b| b > t0 && b < t_end).collect();
        breakpoints.sort_by(f64::total_cmp);
        let rounding = 16.0 * f64::EPSILON * t0.abs().max(t_end.abs());
        let mut previous = t0;
        breakpoints.retain(|&b| {
            let kept = b - previous > rounding && t_end - b > rounding;
            if kept {
                previous = b;
            }
            kept
        });

        let mut event_evaluations = 0;
        let mut g_prev = Vec::with_capacity(self.events.len());
        for (index, (_, g)) in self.events.iter_mut().enumerate() {
            event_evaluations += 1;
            g_prev.push(finite_event(g(t0, &y0), index, t0)?);
        }

        let finish = |t, y, stop, stepper: &St, event_evaluations| Solution {
            t,
            y,
            stop,
            stats: Stats { event_evaluations, ..stepper.at().stats },
        };
        if let Some(observer) = &mut self.observer {
            let start = Step { dense: &stepper.at().dense, t_end: t0, y_end: &y0 };
            if observer(&start).is_break() {
                return Ok(finish(t0, y0, Stop::Observer, &stepper, event_evaluations));
            }
        }

        let mut next_breakpoint = 0;
        loop {
            let target = breakpoints.get(next_breakpoint).copied().unwrap_or(t_end);
            stepper.step(target, &options, tol)?;
            let at = stepper.at();
            let (dense, t_b, y_b) = (&at.dense, at.t, &at.y);

            // The earliest event crossing in this step, if any.
            let mut fired: Option<(usize, f64)> = None;
            for (index, (direction, g)) in self.events.iter_mut().enumerate() {
                event_evaluations += 1;
                let g_b = finite_event(g(t_b, y_b), index, t_b)?;
                if direction.crossed(g_prev[index], g_b) {
                    let root = find_root(
                        |t| {
                            event_evaluations += 1;
                            g(t, &dense.eval(t))
                        },
                        dense.t_start(),
                        t_b,
                        g_prev[index],
                        g_b,
                        options.event_tolerance,
                    );
                    if fired.is_none_or(|(_, earliest)| root < earliest) {
                        fired = Some((index, root));
                    }
                }
                g_prev[index] = g_b;
            }

            let (t_stop, y_stop) = match fired {
                Some((_, t)) if t < t_b => (t, dense.eval(t)),
                _ => (t_b, *y_b),
            };
            if let Some(observer) = &mut self.observer {
                let step = Step { dense, t_end: t_stop, y_end: &y_stop };
                if observer(&step).is_break() {
                    return Ok(finish(t_stop, y_stop, Stop::Observer, &stepper, event_evaluations));
                }
            }
            if let Some((index, _)) = fired {
                let stop = Stop::Event { index };
                return Ok(finish(t_stop, y_stop, stop, &stepper, event_evaluations));
            }
            if t_b == target {
                if target == t_end {
                    return Ok(finish(t_b, *y_b, Stop::End, &stepper, event_evaluations));
                }
                next_breakpoint += 1;
                stepper.restart();
            }
        }
    }
}

/// What the solve loop needs from a method: accepted steps towards a target, where it is, and
/// a controller restart.
trait Stepper<const N: usize, E> {
    fn step(
        &mut self,
        target: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<(), IntegrateError<E>>;
    fn at(&self) -> &Position<N>;
    fn restart(&mut self);
}

/// Dormand–Prince with its right-hand side.
struct Explicit<F, const N: usize> {
    method: Dopri5<N>,
    rhs: F,
}

impl<E, F, const N: usize> Stepper<N, E> for Explicit<F, N>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
{
    fn step(
        &mut self,
        target: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<(), IntegrateError<E>> {
        self.method.step(&mut self.rhs, target, options, tol)
    }
    fn at(&self) -> &Position<N> {
        &self.method.at
    }
    fn restart(&mut self) {
        self.method.restart();
    }
}

/// Rosenbrock–W with its right-hand side and linearization.
struct LinearlyImplicit<F, W, const N: usize> {
    method: RosenbrockW<N>,
    rhs: F,
    w: W,
}

impl<E, F, W, const N: usize> Stepper<N, E> for LinearlyImplicit<F, W, N>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    W: Linearization<N, Error = E>,
{
    fn step(
        &mut self,
        target: f64,
        options: &Options,
        tol: &Tolerances<N>,
    ) -> Result<(), IntegrateError<E>> {
        self.method.step(&mut self.rhs, &mut self.w, target, options, tol)
    }
    fn at(&self) -> &Position<N> {
        &self.method.at
    }
    fn restart(&mut self) {
        self.method.restart();
    }
}

/// Options in range and a forward interval, before anything is evaluated.
fn check_problem<E>(options: &Options, t0: f64, t_end: f64) -> Result<(), IntegrateError<E>> {
    validate(options)?;
    // Written to reject NaN too.
    if !(t0.is_finite() && t_end.is_finite() && t_end > t0) {
        return Err(IntegrateError::InvalidInterval { t0, t_end });
    }
    Ok(())
}

fn finite_event<E>(value: f64, event: usize, t: f64) -> Result<f64, IntegrateError<E>> {
    if value.is_finite() { Ok(value) } else { Err(IntegrateError::NonFiniteEvent { event, t }) }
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
