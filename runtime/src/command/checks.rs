//! The checks on single settings, each naming the command-line flag in its message (the
//! Python module's keyword arguments have the same names, with underscores).

use serde::Deserialize;

use super::failure::Failure;
use crate::constrained::SqpOptions;
use crate::objective::{Goal, MAX_LATERAL_WEIGHT};
use crate::optimize::{NelderMeadOptions, Optimizer};

/// A setting that must be a finite number.
pub fn finite(name: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Failure::Input(format!("--{name} must be a finite number")))
    }
}

/// Slowest speed for `ball` and `flight` (m/s): below, a ball hardly leaves the face (a long
/// putt starts at about 2 m/s) and its spin ratio has no meaning.
const MIN_SPEED_MPS: f64 = 0.1;

/// A speed within [`MIN_SPEED_MPS`, `max`]; `why` says why not faster.
pub(super) fn speed_within(name: &str, value: f64, max: f64, why: &str) -> Result<f64, Failure> {
    if (MIN_SPEED_MPS..=max).contains(&finite(name, value)?) {
        Ok(value)
    } else {
        Err(Failure::Input(format!(
            "--{name} must lie within [{MIN_SPEED_MPS}, {max}] m/s (above: {why}), got {value:?}"
        )))
    }
}

/// An angle (degrees) within a quarter turn of the target line, in radians: beyond it the
/// face or the ball looks backwards.
pub(super) fn angle(name: &str, value: f64) -> Result<f64, Failure> {
    if finite(name, value)?.abs() < 90.0 {
        Ok(value.to_radians())
    } else {
        Err(Failure::Input(format!("--{name} must be strictly between -90 and 90 (degrees)")))
    }
}

/// What an optimisation maximises, by name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GoalName {
    /// The paper's M of eq. 3 (m/s).
    #[default]
    Clubhead,
    /// The drive's carry minus the lateral weight times its lateral deviation (m).
    Carry,
}

/// The goal named, with the lateral weight a carry goal trades the line for (checked for
/// every goal, so that a setting out of range is never silently ignored).
pub fn goal(name: GoalName, lateral_weight: f64) -> Result<Goal, Failure> {
    if !(0.0..=MAX_LATERAL_WEIGHT).contains(&lateral_weight) {
        return Err(Failure::Input(format!(
            "--lateral-weight must lie within [0, {MAX_LATERAL_WEIGHT}] (above, a miss-hit \
             that leaves the ball near the tee beats every drive off line), got {lateral_weight:?}"
        )));
    }
    Ok(match name {
        GoalName::Clubhead => Goal::Clubhead,
        GoalName::Carry => Goal::Carry { lateral_weight },
    })
}

/// The timings' optimiser, by name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OptimizerName {
    /// COBYLA with the bands and the deflection limit as constraints.
    #[default]
    Cobyla,
    /// fminsearch with restarts on the penalised objective, as the paper.
    NelderMead,
    /// SLSQP with the gradients of the swing's forward sensitivities.
    Sqp,
}

/// Which optimiser flies the timings, and how hard Nelder–Mead works: fminsearch's stopping
/// tests and the restarts (its defaults where `None`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Search {
    /// The optimiser.
    pub optimizer: OptimizerName,
    /// Nelder–Mead's restarts after the first run.
    pub restarts: Option<usize>,
    /// fminsearch's TolX (s).
    pub tol_x_s: Option<f64>,
    /// fminsearch's TolFun, in the objective's unit.
    pub tol_fun: Option<f64>,
}

impl Search {
    /// Nelder–Mead's settings: those given, fminsearch's defaults and five restarts
    /// otherwise.
    pub fn nelder_mead(&self) -> Result<NelderMeadOptions, Failure> {
        let defaults = NelderMeadOptions::default();
        let tol_x = self.tol_x_s.unwrap_or(defaults.tol_x);
        let tol_fun = self.tol_fun.unwrap_or(defaults.tol_fun);
        for (name, value) in [("tol-x-s", tol_x), ("tol-fun", tol_fun)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(Failure::Input(format!("--{name} must be positive and finite")));
            }
        }
        Ok(NelderMeadOptions {
            tol_x,
            tol_fun,
            max_restarts: self.restarts.unwrap_or(defaults.max_restarts),
            ..defaults
        })
    }

    /// The timings' optimiser. Nelder–Mead's settings are refused with COBYLA, which they
    /// would not change.
    pub fn optimizer(&self) -> Result<Optimizer, Failure> {
        let nelder_mead = self.nelder_mead()?;
        let given = self.restarts.is_some() || self.tol_x_s.is_some() || self.tol_fun.is_some();
        match self.optimizer {
            OptimizerName::NelderMead => Ok(Optimizer::NelderMead(nelder_mead)),
            OptimizerName::Cobyla | OptimizerName::Sqp if given => Err(Failure::Input(
                "--restarts, --tol-x-s and --tol-fun set Nelder–Mead's search: add \
                 `--optimizer nelder-mead`"
                    .into(),
            )),
            OptimizerName::Cobyla => Ok(Optimizer::default()),
            OptimizerName::Sqp => Ok(Optimizer::Sqp(SqpOptions::default())),
        }
    }

    /// The timings' optimiser of a design, whose Nelder–Mead settings set the profile's
    /// search ([`nelder_mead`](Self::nelder_mead)) whichever optimiser flies the timings.
    pub fn timings_optimizer(&self) -> Result<Optimizer, Failure> {
        Ok(match self.optimizer {
            OptimizerName::NelderMead => Optimizer::NelderMead(self.nelder_mead()?),
            OptimizerName::Cobyla => Optimizer::default(),
            OptimizerName::Sqp => Optimizer::Sqp(SqpOptions::default()),
        })
    }
}
