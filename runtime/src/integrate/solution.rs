//! What a solve or a fixed step returns: the end state, why it stopped, the work done.

/// One fixed step of a method without error control ([`dopri5_step`](super::dopri5_step),
/// [`ros34pw2_step`](super::ros34pw2_step)): for convergence tests and fixed-step use.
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
