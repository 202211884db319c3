//! Muscle torque generators: the golfer's joints are driven by one torque generator each, with a
//! first-order activation ramp switched on and off at two times and scaled by a Hill-type
//! force–velocity factor (paper eq. 1–2, Table 2; model reference section 3).
//!
//! The activation is eq. 1 with unit steps H:
//!
//! ```text
//! T_pre(t) = Tm [ H(t − t_on)(1 − e^{−(t − t_on)/τ_act}) − H(t − t_off)(1 − e^{−(t − t_off)/τ_deact}) ]
//! ```
//!
//! and the torque is `T = T_pre · f(ω)` with ω the driven coordinate's rate. The paper prints the
//! force–velocity factor as `(ω − ωmax)/(ω + Γωmax)`, which is −1/Γ at rest: a transcription
//! error. We use the Hill form `f(ω) = (ωmax − ω)/(ωmax + Γω)`, zero above ωmax (the muscle cannot
//! shorten faster), and capped at 1.5 in eccentric motion (ω < 0), where the formula would grow
//! without bound towards its pole at ω = −ωmax/Γ. The cap is reached continuously at
//! ω = −ωmax·0.5/(1 + 1.5Γ) ([`TorqueGenerator::plateau_rate`]). A model may choose the printed
//! form's magnitude `(ωmax − ω)/(ω + Γωmax)` instead, another cap, or none (its
//! `force_velocity`), to test readings of the paper.
//!
//! Both factors are continuous, so the torque is continuous in t and ω; its derivatives jump at
//! t_on and t_off (listed by [`switch_times`] so an integrator can stop there) and at the rates
//! ωmax and the plateau start ([`TorqueGenerator::velocity_kinks`]). At ω = 0 the factor is the
//! same rational function on both sides, so it is smooth there.
//!
//! Timing convention: `0 ≤ t_on ≤ t_off` is enforced by construction. A [`Timing`] can only be
//! made through [`Timing::new`] (or [`MuscleSet::timings`]), which rejects violating or
//! non-finite values with a [`MuscleError`]; an optimiser that proposes such timings has to treat
//! the error as an infeasible point.

use model_spec::ForceVelocityLaw;
use thiserror::Error;

/// The eccentric cap on the force–velocity factor: an eccentric muscle resists with at most 1.5
/// times its isometric torque, a conventional Hill-model value that also keeps the factor away
/// from the pole of the rational formula.
pub const ECCENTRIC_CAP: f64 = 1.5;

/// Why a set of timings was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MuscleError {
    /// The times violate `0 ≤ t_on ≤ t_off` or are not finite.
    #[error("timing must satisfy 0 ≤ t_on ≤ t_off, got t_on = {on:?} s, t_off = {off:?} s")]
    InvalidTiming {
        /// Proposed switch-on time (s).
        on: f64,
        /// Proposed switch-off time (s).
        off: f64,
    },
    /// One generator's pair in a flat list of timings was refused.
    #[error("the {generator} generator's {source}")]
    Generator {
        /// The generator's name in the model.
        generator: String,
        /// Why its pair was refused.
        source: Box<MuscleError>,
    },
    /// A flat list of timings does not have two values per generator.
    #[error("expected {expected} timing values (t_on, t_off per generator), got {found}")]
    TimingCount {
        /// Two per generator.
        expected: usize,
        /// Length of the list given.
        found: usize,
    },
}

/// When a generator switches on and off: the optimisation variables of the swing.
///
/// The fields are private so that every `Timing` satisfies `0 ≤ on ≤ off` with finite values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    on: f64,
    off: f64,
}

impl Timing {
    /// Checks `0 ≤ on ≤ off` (both finite, in seconds) and builds the timing.
    pub fn new(on: f64, off: f64) -> Result<Self, MuscleError> {
        // Written so that NaN fails: every comparison with NaN is false.
        if on.is_finite() && off.is_finite() && 0.0 <= on && on <= off {
            Ok(Self { on, off })
        } else {
            Err(MuscleError::InvalidTiming { on, off })
        }
    }

    /// Switch-on time t_on (s).
    pub fn on(&self) -> f64 {
        self.on
    }

    /// Switch-off time t_off (s).
    pub fn off(&self) -> f64 {
        self.off
    }
}

/// One torque generator with the parameters of paper Table 2.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueGenerator {
    name: String,
    coordinate: usize,
    max_torque: f64,
    activation_time: f64,
    deactivation_time: f64,
    gamma: f64,
    max_velocity: f64,
    law: ForceVelocityLaw,
    eccentric_plateau: Option<f64>,
}

impl From<&model_spec::TorqueGenerator> for TorqueGenerator {
    /// Takes the parameters as validated by `model-spec` (time constants, Γ and ωmax positive).
    fn from(spec: &model_spec::TorqueGenerator) -> Self {
        Self {
            name: spec.name.clone(),
            coordinate: spec.coordinate,
            max_torque: spec.max_torque,
            activation_time: spec.activation_time,
            deactivation_time: spec.deactivation_time,
            gamma: spec.gamma,
            max_velocity: spec.max_velocity,
            law: spec.law,
            eccentric_plateau: spec.eccentric_plateau,
        }
    }
}

impl TorqueGenerator {
    /// Index of the generalized coordinate this generator drives (and whose rate is its ω).
    pub fn coordinate(&self) -> usize {
        self.coordinate
    }

    /// The activated torque T_pre(t) of eq. 1, before the force–velocity factor (N·m).
    ///
    /// Continuous in t: each exponential ramp starts from zero at its switch time.
    pub fn activation(&self, timing: Timing, t: f64) -> f64 {
        let ramp = |since: f64, tau: f64| {
            if since > 0.0 {
                // -expm1(-x) = 1 - e^{-x} without cancellation just after the switch.
                -(-since / tau).exp_m1()
            } else {
                0.0
            }
        };
        self.max_torque
            * (ramp(t - timing.on, self.activation_time)
                - ramp(t - timing.off, self.deactivation_time))
    }

    /// The force–velocity factor f(ω) (dimensionless): for Hill's law 1 at rest, 0 at and
    /// above ωmax, the eccentric cap ([`ECCENTRIC_CAP`] by default) at and below
    /// [`plateau_rate`](Self::plateau_rate).
    ///
    /// A NaN rate gives NaN, so that a broken state is noticed by the integrator instead of
    /// being hidden behind a clamp. Without a cap, the factor past the law's pole is infinite.
    pub fn force_velocity(&self, omega: f64) -> f64 {
        let (w, g) = (self.max_velocity, self.gamma);
        let denominator = match self.law {
            ForceVelocityLaw::Hill => w + g * omega,
            ForceVelocityLaw::PrintedMagnitude => omega + g * w,
        };
        if omega > w {
            0.0
        } else if let Some(cap) = self.eccentric_plateau {
            // Also covers the pole and beyond, where min(formula, cap) is the cap.
            if omega <= self.plateau_rate() { cap } else { (w - omega) / denominator }
        } else if denominator > 0.0 {
            (w - omega) / denominator
        } else {
            f64::INFINITY
        }
    }

    /// The eccentric rate at which the law reaches the cap: for Hill's law
    /// ω = −ωmax·(cap − 1)/(1 + cap·Γ) (−2.73 rad/s for Table 2's ωmax = 30, Γ = 3), for the
    /// printed form ω = ωmax(1 − cap·Γ)/(1 + cap); without a cap, the law's pole.
    pub fn plateau_rate(&self) -> f64 {
        let (w, g) = (self.max_velocity, self.gamma);
        match (self.law, self.eccentric_plateau) {
            (ForceVelocityLaw::Hill, Some(cap)) => -w * (cap - 1.0) / (1.0 + cap * g),
            (ForceVelocityLaw::PrintedMagnitude, Some(cap)) => w * (1.0 - cap * g) / (1.0 + cap),
            (ForceVelocityLaw::Hill, None) => -w / g,
            (ForceVelocityLaw::PrintedMagnitude, None) => -g * w,
        }
    }

    /// The rates at which f(ω) has a kink, ascending: the plateau start (or the pole) and
    /// ωmax. A caller may watch `ω − kink` as event functions if it wants the integrator to
    /// stop there too.
    pub fn velocity_kinks(&self) -> [f64; 2] {
        [self.plateau_rate(), self.max_velocity]
    }

    /// The joint torque T = T_pre(t) · f(ω) (N·m) for the driven coordinate's rate ω (rad/s).
    pub fn torque(&self, timing: Timing, t: f64, omega: f64) -> f64 {
        self.activation(timing, t) * self.force_velocity(omega)
    }

    /// ∂T/∂t_on and ∂T/∂t_off (N·m/s) at (t, ω): each ramp's slope, −Tm e^{−(t − t_on)/τ_act}/τ_act
    /// after the switch-on and +Tm e^{−(t − t_off)/τ_deact}/τ_deact after the switch-off, times
    /// f(ω). They jump at the switch itself, where `after` chooses the limit from later times
    /// (a step that starts there) over the one from earlier times (a step that ends there).
    pub fn timing_slopes(&self, timing: Timing, t: f64, omega: f64, after: bool) -> [f64; 2] {
        let slope = |since: f64, tau: f64| {
            if since > 0.0 || (after && since == 0.0) { (-since / tau).exp() / tau } else { 0.0 }
        };
        let scale = self.max_torque * self.force_velocity(omega);
        [
            -scale * slope(t - timing.on, self.activation_time),
            scale * slope(t - timing.off, self.deactivation_time),
        ]
    }

    /// ∂T/∂ω (N·m·s): T_pre(t) times the force–velocity factor's slope, −ωmax(1 + Γ)/d² on the
    /// law's rational part (d its denominator, for both laws), 0 above ωmax and on the plateau.
    pub fn rate_slope(&self, timing: Timing, t: f64, omega: f64) -> f64 {
        let (w, g) = (self.max_velocity, self.gamma);
        let denominator = match self.law {
            ForceVelocityLaw::Hill => w + g * omega,
            ForceVelocityLaw::PrintedMagnitude => omega + g * w,
        };
        let on_plateau = match self.eccentric_plateau {
            Some(_) => omega <= self.plateau_rate(),
            None => denominator <= 0.0,
        };
        if omega > w || on_plateau {
            0.0
        } else {
            -self.activation(timing, t) * w * (1.0 + g) / (denominator * denominator)
        }
    }
}

/// The times at which some activation ramp starts (t_on and t_off of every generator), sorted
/// ascending without duplicates: the torques' time derivatives jump there, so an adaptive
/// integrator should end a step exactly at each of them rather than step across.
pub fn switch_times(timings: &[Timing]) -> Vec<f64> {
    let mut times: Vec<f64> = timings.iter().flat_map(|t| [t.on, t.off]).collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    times
}

/// All torque generators of a model, evaluated together into the generalized-force vector.
#[derive(Debug, Clone, PartialEq)]
pub struct MuscleSet {
    generators: Vec<TorqueGenerator>,
}

impl MuscleSet {
    /// Builds the generators of a model, in the model file's order (which is also the order of
    /// the timings).
    pub fn new(specs: &[model_spec::TorqueGenerator]) -> Self {
        Self { generators: specs.iter().map(TorqueGenerator::from).collect() }
    }

    /// The generators, in timing order.
    pub fn generators(&self) -> &[TorqueGenerator] {
        &self.generators
    }

    /// Validates a flat list `[t_on_0, t_off_0, t_on_1, t_off_1, …]` (the optimiser's vector)
    /// into one [`Timing`] per generator.
    pub fn timings(&self, values: &[f64]) -> Result<Vec<Timing>, MuscleError> {
        let expected = 2 * self.generators.len();
        if values.len() != expected {
            return Err(MuscleError::TimingCount { expected, found: values.len() });
        }
        let named = |generator: &TorqueGenerator, e| MuscleError::Generator {
            generator: generator.name.clone(),
            source: Box::new(e),
        };
        self.generators
            .iter()
            .zip(values.chunks_exact(2))
            .map(|(g, pair)| Timing::new(pair[0], pair[1]).map_err(|e| named(g, e)))
            .collect()
    }

    /// Writes the generalized torques at time `t` into `torques`: every entry is zeroed, then
    /// each generator adds `T = T_pre(t)·f(rates[coordinate])` to its coordinate. Allocation-free,
    /// so it can be called inside the right-hand side of the equations of motion.
    ///
    /// # Panics
    /// If `timings` does not have one entry per generator, or a generator's coordinate is out of
    /// range of `rates` or `torques`: both are programming errors, fixed by the model's
    /// dimensions.
    pub fn torques(&self, timings: &[Timing], t: f64, rates: &[f64], torques: &mut [f64]) {
        assert_eq!(timings.len(), self.generators.len(), "one timing per torque generator");
        torques.fill(0.0);
        for (generator, &timing) in self.generators.iter().zip(timings) {
            let i = generator.coordinate;
            torques[i] += generator.torque(timing, t, rates[i]);
        }
    }
}
