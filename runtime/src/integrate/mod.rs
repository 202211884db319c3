//! Time integration of the equations of motion: adaptive one-step solvers with dense output,
//! event location and breakpoints, for state vectors of fixed size `[f64; N]`.
//!
//! Three methods share the step-size control, the events, the breakpoints and the observer:
//!
//! - **Dormand–Prince 5(4)** ([`Solver::solve`]): the explicit pair with FSAL, PI step-size
//!   control and its fourth-order continuous extension, as in Hairer's DOPRI5 (Hairer, Nørsett
//!   & Wanner, *Solving Ordinary Differential Equations I*, II.4–II.6); see [`dopri5_step`] for
//!   the tableau. The swing's default for a rigid club, whose equations are not stiff.
//! - **Rosenbrock–W ROS34PW2** ([`Solver::solve_stiff`]): linearly implicit, third order with
//!   an embedded second-order estimate, L-stable (Rang & Angermann 2005), whatever W
//!   approximates the Jacobian; its dense output is the cubic Hermite interpolant. See
//!   [`ros34pw2_step`]. The method of an optimiser's candidate swings with a flexible shaft,
//!   whose stiff axial mode would otherwise bind an explicit method's steps.
//! - **Additive Runge–Kutta ARK4(3)6L[2]SA** ([`Solver::solve_additive`]): the same W's part
//!   of F implicit (one solve with I − γhW a stage), the rest explicit, fourth order with an
//!   embedded third-order estimate whatever W is (Kennedy & Carpenter 2003); see
//!   [`ark436_step`]. The swing a user reads with a flexible shaft.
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

mod additive;
mod cholesky;
mod control;
mod dense;
mod dopri5;
mod error;
mod event;
mod lu;
mod options;
mod record;
mod rk4;
mod root;
mod rosenbrock;
mod solution;
mod solver;
mod step;
mod stiff;

pub use additive::ark436_step;
pub use cholesky::Cholesky;
pub use dopri5::dopri5_step;
/// The Dormand–Prince tableau (stage rows, nodes, error weights), for a solve that carries more
/// through the stages than a state (the swing's sensitivities).
pub(crate) use dopri5::{A as DOPRI5_A, C as DOPRI5_C, E as DOPRI5_E};
pub use error::IntegrateError;
pub use event::Direction;
pub use lu::Lu;
pub use options::Options;
pub use record::Recorder;
pub use rk4::{rk4_step, rk4_step_from};
pub use root::find_root;
pub use rosenbrock::{DenseJacobian, Linearization, ros34pw2_step};
/// ROS34PW2 in transformed variables and its γ, for the swing's sensitivities.
pub(crate) use rosenbrock::{GAMMA as ROS34PW2_GAMMA, TABLEAU as ROS34PW2};
pub use solution::{FixedStep, Solution, Stats, Stop};
pub use solver::Solver;
pub use step::Step;
