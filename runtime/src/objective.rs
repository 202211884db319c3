//! The swing objective of paper eq. 3, maximised by the optimiser (model reference section 5):
//!
//! ```text
//! M = |V| − Wa·|ΔΘa| − Wha·|ΔΘha| − Wc·|ΔΘc| − Wl·|ΔΘl|  (− W_off·|ΔF|)
//! ```
//!
//! with |V| in m/s and every angle in **degrees**, as in the paper, so that the weights are in
//! m/s per degree. ΔΘa is the attack angle's distance outside its band ([2°, 6°] by default, 0
//! inside), ΔΘl the dynamic loft's outside its band ([10°, 15°]), ΔΘha the path angle and ΔΘc
//! the face angle (their bands are the single point 0°). The optional last term penalises the
//! face centre's distance |ΔF| from the ball (m; weight in m/s per m, default 0 as in the
//! paper).
//!
//! A swing whose shaft tip deflects more than [`Objective::max_tip_deflection`] (0.15 m in the
//! model file) from the undeformed shaft line at any instant is **infeasible**: timings
//! tuned for a rigid club can whip a flexible shaft 0.35 m, far outside second-order beam theory
//! (model reference section 5). Its terms and M are still computed and reported; only its cost
//! is +∞.
//!
//! [`minimize`](crate::optimize::minimize) minimises, so the optimiser sees
//! [`ObjectiveTerms::cost`] = −M, and +∞ for an infeasible swing.
//!
//! The paper optimises the clubhead (M); its first future-work item is the drive itself.
//! [`Goal::Carry`] puts the ball's impact and flight inside the optimisation instead: the score
//! is the carry minus a weighted lateral deviation, in metres, with the same feasibility.

use crate::metrics::ImpactMetrics;

/// How far `x` lies outside the closed band `[low, high]` (0 inside).
pub fn band_distance(x: f64, [low, high]: [f64; 2]) -> f64 {
    if x < low {
        low - x
    } else if x > high {
        x - high
    } else {
        0.0
    }
}

/// The terms of M for one swing, in the paper's units (m/s, degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectiveTerms {
    /// |V| (m/s).
    pub speed: f64,
    /// |ΔΘa|: attack angle outside its band (degrees).
    pub attack: f64,
    /// |ΔΘha|: path angle's magnitude (degrees).
    pub path: f64,
    /// |ΔΘc|: face angle's magnitude (degrees).
    pub face: f64,
    /// |ΔΘl|: dynamic loft outside its band (degrees).
    pub loft: f64,
    /// Face-centre distance from the ball at impact (m).
    pub face_offset: f64,
    /// Largest distance of the shaft tip from the undeformed shaft line over the swing (m).
    pub max_tip_deflection: f64,
    /// Whether that deflection is within [`Objective::max_tip_deflection`].
    pub feasible: bool,
    /// M itself (m/s), larger is better; computed for infeasible swings too.
    pub value: f64,
}

impl ObjectiveTerms {
    /// What the optimiser minimises: −M, or +∞ when the swing is infeasible.
    pub fn cost(&self) -> f64 {
        if self.feasible { -self.value } else { f64::INFINITY }
    }
}

/// The largest lateral weight of [`Goal::Carry`]. Above it a miss-hit that barely moves the
/// ball (carry and lateral near 0, score near 0) beats real drives a few metres off line,
/// whose scores are negative: with the rigid club from the default start, weights of 20 and
/// 30 find 206 m drives, 50 a 5.5 m dribble and 100 a ball left at rest. `swingsim` refuses
/// larger weights; a library caller choosing one gets what it asked for.
pub const MAX_LATERAL_WEIGHT: f64 = 20.0;

/// What an optimisation maximises.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Goal {
    /// The clubhead objective M of eq. 3 (m/s), as in the paper.
    #[default]
    Clubhead,
    /// The drive: carry − `lateral_weight`·|lateral deviation| (m), from the impact and flight
    /// models with their default ball and air. A weight of 1 makes a metre off line cost a
    /// metre of carry.
    Carry {
        /// Metres of carry a metre of lateral deviation is worth (0 to [`MAX_LATERAL_WEIGHT`]).
        lateral_weight: f64,
    },
}

impl Goal {
    /// The name used on the command line and in output files: `clubhead` or `carry`.
    pub fn name(self) -> &'static str {
        match self {
            Goal::Clubhead => "clubhead",
            Goal::Carry { .. } => "carry",
        }
    }

    /// The score of a drive under this goal (m), `None` for [`Goal::Clubhead`].
    pub fn drive_score(self, carry_m: f64, lateral_m: f64) -> Option<f64> {
        match self {
            Goal::Clubhead => None,
            Goal::Carry { lateral_weight } => Some(carry_m - lateral_weight * lateral_m.abs()),
        }
    }
}

/// Weights and bands of eq. 3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Objective {
    /// Wa, Wha, Wc, Wl (m/s per degree).
    pub weights: [f64; 4],
    /// Weight on the face-centre offset (m/s per m).
    pub face_offset_weight: f64,
    /// Attack-angle band (degrees).
    pub attack_band_deg: [f64; 2],
    /// Dynamic-loft band (degrees).
    pub loft_band_deg: [f64; 2],
    /// Largest tip deflection a feasible swing may reach (m).
    pub max_tip_deflection: f64,
}

impl From<&model_spec::Objective> for Objective {
    fn from(spec: &model_spec::Objective) -> Self {
        Self {
            weights: spec.weights,
            face_offset_weight: spec.face_offset_weight,
            attack_band_deg: spec.attack_band_deg,
            loft_band_deg: spec.loft_band_deg,
            max_tip_deflection: spec.max_tip_deflection,
        }
    }
}

impl Objective {
    /// The terms of M and M itself for a swing's impact metrics and its largest tip deflection
    /// (m; 0 for a rigid club).
    pub fn terms(&self, m: &ImpactMetrics, max_tip_deflection: f64) -> ObjectiveTerms {
        let attack = band_distance(m.attack_angle.to_degrees(), self.attack_band_deg);
        let path = m.path_angle.to_degrees().abs();
        let face = m.face_angle.to_degrees().abs();
        let loft = band_distance(m.dynamic_loft.to_degrees(), self.loft_band_deg);
        let face_offset = m.face_offset();
        let [wa, wha, wc, wl] = self.weights;
        let value = m.speed
            - wa * attack
            - wha * path
            - wc * face
            - wl * loft
            - self.face_offset_weight * face_offset;
        // Written so that a NaN deflection is infeasible too.
        let feasible = max_tip_deflection <= self.max_tip_deflection;
        ObjectiveTerms {
            speed: m.speed,
            attack,
            path,
            face,
            loft,
            face_offset,
            max_tip_deflection,
            feasible,
            value,
        }
    }

    /// M (m/s), to be maximised, from the impact metrics alone (eq. 3; feasibility aside).
    pub fn value(&self, m: &ImpactMetrics) -> f64 {
        self.terms(m, 0.0).value
    }
}
