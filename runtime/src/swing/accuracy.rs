//! How tightly a swing is solved: the absolute tolerances' typical magnitudes, and the
//! integrator settings of the swing a user reads (the accuracy contract, README *Speed*) and
//! of an optimiser's candidates.

use crate::integrate::Options;

/// The size below which a coordinate's error is held to an absolute rather than a relative
/// tolerance: each component's absolute tolerance is `rtol` times its typical magnitude (or
/// [`Options::atol`] if larger), so that a state component passing through zero, as every rate
/// does at the top of the backswing, is not resolved to 1e-9 of nothing. At the flexible
/// swing's rtol of 1e-4 the magnitudes below give a micro-radian and a micrometre at the tip,
/// a milliradian and a millimetre per second: far below what moves the metrics (mm, 0.01 m/s
/// and 0.01°), and for the shaft large against the axial mode's oscillation (about 0.1 µm),
/// which the linearly implicit steps can then damp instead of resolve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TypicalMagnitudes {
    /// Joint angles (rad).
    pub joint_angle: f64,
    /// Joint rates (rad/s): the downswing's peak rates are 10–30 rad/s.
    pub joint_rate: f64,
    /// Shaft coordinates (m, or rad for twist): the tip deflects centimetres.
    pub shaft_coordinate: f64,
    /// Shaft coordinate rates (m/s, rad/s).
    pub shaft_rate: f64,
}

/// The magnitudes of every swing.
pub const TYPICAL_MAGNITUDES: TypicalMagnitudes = TypicalMagnitudes {
    joint_angle: 0.01,
    joint_rate: 10.0,
    shaft_coordinate: 0.01,
    shaft_rate: 10.0,
};

/// The integrator settings of a swing with a flexible shaft that a user reads:
/// [`Method::AdditiveRungeKutta`](super::Method::AdditiveRungeKutta) at a relative tolerance of
/// 1e-4 (absolute tolerances from [`TYPICAL_MAGNITUDES`]), the loosest of 5e-5, 7e-5, 1e-4 and
/// 2e-4 that keeps the accuracy contract (README *Speed*: impact time 1e-5 s, speed 5e-3 m/s,
/// angles 0.01°, deflection 0.1 mm, carry 5 cm against Dormand–Prince at 1e-10) on the
/// contract's 36 swings: measured worst 4.1e-3° of face angle, 3.8e-3° of loft and 3.9 cm of
/// carry, where 2e-4 errs 0.011° of loft and 7.9 cm (see `tests/contract.rs`).
pub fn flexible_options() -> Options {
    Options { rtol: 1e-4, ..Options::default() }
}

/// The integrator settings of a swing with the stretch condensed quasi-statically that a user
/// reads: Dormand–Prince at 3e-5, which keeps the contract against the integrated stretch on
/// the flexible shafts' optima (measured worst 3.1e-3 m/s of speed and 6.6e-3° of loft).
pub fn condensed_options() -> Options {
    Options { rtol: 3e-5, ..Options::default() }
}

/// The integrator settings of a swing with the rigid club that a user reads: Dormand–Prince
/// at a relative tolerance of 1e-7, where the contract's worst rigid swing errs 4.0e-3° in face
/// angle (at 1e-6, the candidates' setting, the rigid swings erred up to 7.9e-3° of loft and
/// 4.3 cm of carry, close to the bounds).
pub fn rigid_options() -> Options {
    Options { rtol: 1e-7, ..Options::default() }
}

/// The integrator settings of an optimiser's candidate swings with a flexible shaft:
/// [`Method::RosenbrockW`](super::Method::RosenbrockW) at rtol 1e-4, as the paper's search has
/// always flown them, so that Nelder–Mead's search stays the same to the bit (COBYLA's and
/// SQP's candidates are solved looser still). Its worst errors on the contract's swings, 9e-4
/// m/s of speed, 0.013° of loft and 9 cm of carry, move M by about 0.01 m/s: enough to rank
/// candidates, and the optimum is flown again to the contract.
pub fn flexible_search_options() -> Options {
    Options { rtol: 1e-4, ..Options::default() }
}
