//! Why a swing could not be set up, or could not be flown to impact.

use model_spec::SpecError;
use thiserror::Error;

use crate::dynamics::DynamicsError;
use crate::equilibrium::EquilibriumError;
use crate::integrate::IntegrateError;
use crate::muscle::MuscleError;

/// Why a swing could not be set up or is infeasible.
#[derive(Debug, Error)]
pub enum SwingError {
    /// The timings violate `0 ≤ t_on ≤ t_off`, are not finite, or are not two per generator.
    #[error("invalid timings: {0}")]
    Timing(#[from] MuscleError),
    /// The face centre did not reach the ball's plane (moving toward the target) before the
    /// time limit.
    #[error("no impact before {max_time_s:?} s")]
    NoImpact {
        /// The time limit (s).
        max_time_s: f64,
    },
    /// The integration failed (singular mass matrix, diverging state, step-size underflow…).
    #[error("integration failed: {0}")]
    Integration(#[from] IntegrateError<DynamicsError>),
    /// The model's mechanics (bodies, joints, gravity, club geometry, and a flexible
    /// simulator's shaft basis and its switches) are not those the simulator was
    /// generated from: flying it would silently use the old equations.
    #[error(
        "model `{model}` ({file}) has other bodies, joints, gravity, club geometry or shaft \
         basis (or shaft switches) than the simulators were generated from: run \
         `cargo xtask gen` to fly it"
    )]
    StaleSimulator {
        /// The model's name.
        model: String,
        /// Its file.
        file: String,
    },
    /// The shaft file a simulator folded in (the file of its shaft's name beside the model's
    /// shaft file) has changed since it was generated: flying it would silently use the old
    /// shaft.
    #[error(
        "shaft file {file} has changed since the `{shaft}` simulator was generated from it: \
         run `cargo xtask gen` to fly it"
    )]
    StaleShaft {
        /// The shaft's name.
        shaft: String,
        /// Its file.
        file: String,
    },
    /// The shaft file a simulator folded in cannot be read or is not a valid shaft.
    #[error("the `{shaft}` simulator's shaft file: {source}")]
    ShaftFile {
        /// The shaft's name.
        shaft: String,
        /// Why the file was refused.
        source: SpecError,
    },
    /// The model has no swing to fly ([`swing_sections`](super::swing_sections)).
    #[error(transparent)]
    NotASwing(#[from] SpecError),
    /// The model's joint coordinates do not fit the simulator.
    #[error(
        "model has {model_coordinates} joint coordinates and {generators} torque generators, \
         the simulator has {simulator_coordinates} coordinates"
    )]
    DimensionMismatch {
        /// Joint coordinates in the model file.
        model_coordinates: usize,
        /// Torque generators in the model file.
        generators: usize,
        /// Generalized coordinates of the simulator.
        simulator_coordinates: usize,
    },
    /// The flexible shaft's static equilibrium at the top of the backswing was not found.
    #[error("initial shaft equilibrium: {0}")]
    Equilibrium(#[from] EquilibriumError),
    /// The swing's forward sensitivities cannot be solved.
    #[error("no sensitivities: {why}")]
    NoSensitivities {
        /// Why not.
        why: &'static str,
    },
    /// A time limit or sample interval is not positive and finite.
    #[error("{name} = {value:?} must be positive and finite")]
    InvalidSetting {
        /// Which setting.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}
