//! Golfers of other strengths: the model's golfer with every torque generator's maximum
//! torque Tm scaled by one factor, each shaft optimised for each golfer, and each golfer's
//! best shaft — the fitting question, "which shaft for this golfer?".
//!
//! One factor for every generator keeps the golfer's coordination (the ratios between Tm of
//! the paper's Table 2) and changes only the strength; activation times, Γ and ωmax stay.

use model_spec::Model;
use thiserror::Error;

use crate::study::{Outcome, Shaft};

/// Why a golfer could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// A strength factor that is not positive and finite.
    #[error("strength {0} must be positive and finite")]
    InvalidStrength(f64),
}

/// The golfer of `model` with every Tm multiplied by `strength` (1 is the model's golfer).
pub fn with_strength(model: &Model, strength: f64) -> Result<Model, FitError> {
    if !(strength.is_finite() && strength > 0.0) {
        return Err(FitError::InvalidStrength(strength));
    }
    let mut golfer = model.clone();
    for generator in &mut golfer.torque_generators {
        generator.max_torque *= strength;
    }
    Ok(golfer)
}

/// The shaft whose feasible outcome scores highest (the optimisation's goal), the first of
/// equals in the given order; `None` when no outcome is feasible.
pub fn best_shaft<'a>(outcomes: impl IntoIterator<Item = &'a Outcome>) -> Option<Shaft> {
    let mut best: Option<(f64, Shaft)> = None;
    for o in outcomes {
        if o.objective.feasible && o.score.is_finite() && best.is_none_or(|(b, _)| o.score > b) {
            best = Some((o.score, o.shaft));
        }
    }
    best.map(|(_, shaft)| shaft)
}
