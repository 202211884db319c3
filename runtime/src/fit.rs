//! Golfers of other strengths: the model's golfer with every torque generator's maximum
//! torque Tm scaled by one factor, each shaft optimised for each golfer, and each golfer's
//! best shaft — the fitting question, "which shaft for this golfer?".
//!
//! One factor for every generator keeps the golfer's coordination (the ratios between Tm of
//! the paper's Table 2) and changes only the strength; activation times, Γ and ωmax stay.

use model_spec::Model;
use thiserror::Error;

use crate::simulator::Outcome;

/// The largest strength factor: three times the model's golfer (Tm of the paper's Table 2,
/// which swings at 46 m/s). Measured with the rigid club: at twice the strength the optimised
/// swing reaches 56 m/s, long-drive speeds; at five times its ball leaves the range of the
/// USGA regression (it floats past 30 s), and at a million times one optimisation runs for
/// minutes as the steps shrink. A factor above three describes no golfer the model is for.
pub const MAX_STRENGTH: f64 = 3.0;

/// The smallest strength factor: a quarter of the model's golfer, whose optimised rigid-club
/// swing reaches 28 m/s. At a tenth no swing reaches the ball within the time limit, and a
/// factor of 1e-300 spent minutes on flexible swings that all ran out of time.
pub const MIN_STRENGTH: f64 = 0.25;

/// Why a golfer could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// A strength factor that is not in [[`MIN_STRENGTH`], [`MAX_STRENGTH`]].
    #[error(
        "strength {0:?} must lie within [{MIN_STRENGTH}, {MAX_STRENGTH}] (times the model's \
         golfer)"
    )]
    InvalidStrength(f64),
    /// Per-generator strengths whose count is not the model's number of generators.
    #[error("{given} strength factors for a model with {generators} torque generators")]
    StrengthCount {
        /// Factors given.
        given: usize,
        /// Torque generators in the model.
        generators: usize,
    },
}

/// The golfer of `model` with every Tm multiplied by `strength` (1 is the model's golfer).
pub fn with_strength(model: &Model, strength: f64) -> Result<Model, FitError> {
    if !(MIN_STRENGTH..=MAX_STRENGTH).contains(&strength) {
        return Err(FitError::InvalidStrength(strength));
    }
    let mut golfer = model.clone();
    for generator in &mut golfer.torque_generators {
        generator.max_torque *= strength;
    }
    Ok(golfer)
}

/// The golfer of `model` with generator k's Tm multiplied by `strengths[k]`: a golfer
/// stronger in some joints than others (one factor per generator, in the model's order), each
/// within the bounds of [`with_strength`]. Equal factors give [`with_strength`]'s golfer.
pub fn with_strengths(model: &Model, strengths: &[f64]) -> Result<Model, FitError> {
    let generators = model.torque_generators.len();
    if strengths.len() != generators {
        return Err(FitError::StrengthCount { given: strengths.len(), generators });
    }
    if let Some(&bad) = strengths.iter().find(|s| !(MIN_STRENGTH..=MAX_STRENGTH).contains(*s)) {
        return Err(FitError::InvalidStrength(bad));
    }
    let mut golfer = model.clone();
    for (generator, strength) in golfer.torque_generators.iter_mut().zip(strengths) {
        generator.max_torque *= strength;
    }
    Ok(golfer)
}

/// The shaft whose feasible outcome scores highest (the optimisation's goal), the first of
/// equals in the given order; `None` when no outcome is feasible.
pub fn best_shaft<'a>(outcomes: impl IntoIterator<Item = &'a Outcome>) -> Option<&'a str> {
    let mut best: Option<(f64, &str)> = None;
    for o in outcomes {
        if o.objective.feasible && o.score.is_finite() && best.is_none_or(|(b, _)| o.score > b) {
            best = Some((o.score, &o.shaft));
        }
    }
    best.map(|(_, shaft)| shaft)
}
