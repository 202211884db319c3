//! The adaptive solver: its builder (events, breakpoints, observer) and the solve loop the two
//! methods share.

use std::ops::ControlFlow;

use super::control::{Position, Tolerances};
use super::dopri5::Dopri5;
use super::event::finite_event;
use super::options::check_problem;
use super::stiff::{LinearlyImplicit, Scheme};
use super::{
    Direction, IntegrateError, Linearization, Options, Solution, Stats, Step, Stop, find_root,
};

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
        rhs: F,
        w: W,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
    ) -> Result<Solution<N>, IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        W: Linearization<N, Error = E>,
    {
        self.linearly_implicit(Scheme::Rosenbrock, rhs, w, t0, y0, t_end)
    }

    /// As [`solve_stiff`](Self::solve_stiff), with the additive Runge–Kutta pair
    /// ARK4(3)6L[2]SA: W y implicit, F − W y explicit, fourth order whatever W is (see
    /// [`ark436_step`](super::ark436_step)). Six evaluations of F a step against ROS34PW2's four,
    /// for an order more.
    pub fn solve_additive<E, F, W>(
        self,
        rhs: F,
        w: W,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
    ) -> Result<Solution<N>, IntegrateError<E>>
    where
        F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
        W: Linearization<N, Error = E>,
    {
        self.linearly_implicit(Scheme::Additive, rhs, w, t0, y0, t_end)
    }

    fn linearly_implicit<E, F, W>(
        self,
        scheme: Scheme,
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
        let method =
            LinearlyImplicit::new(scheme, &mut rhs, &mut w, t0, y0, t_end, &self.options, &tol)?;
        self.drive(Implicit { method, rhs, w }, &tol, t0, y0, t_end)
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

/// A linearly implicit method with its right-hand side and linearization.
struct Implicit<F, W, const N: usize> {
    method: LinearlyImplicit<N>,
    rhs: F,
    w: W,
}

impl<E, F, W, const N: usize> Stepper<N, E> for Implicit<F, W, N>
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
