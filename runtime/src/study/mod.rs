//! The paper's study (section 2.3): optimise the eight torque-generator timings of a swing for
//! the objective of eq. 3 (or the drive's carry), then launch and fly the ball from the
//! optimised impact (model reference sections 5 and 6). The optimiser is COBYLA on the
//! constrained problem of [`crate::constrained`] by default, or fminsearch-style Nelder–Mead
//! on the penalised objective, as the paper ran it ([`Optimizer`]).
//!
//! For Nelder–Mead, infeasibility is handled by the objective: timings violating
//! `0 ≤ t_on ≤ t_off`, a swing that misses the ball before the time limit and a failed
//! integration all cost +∞, which it treats as worse than any feasible point. A swing whose
//! shaft tip deflects more than the objective's limit is infeasible too (+∞), but it is still
//! flown to impact and assessed, so that [`Study::evaluate`] can report it.
//!
//! Everything here is deterministic: the same model, start and options give bit-identical
//! timings and results. The simulators are run by name through [`crate::simulator`].

use generated::{Club, ClubheadState};
use model_spec::{Clubhead, Model};
use thiserror::Error;

use crate::ball::{
    BallSetup, ClubheadAtImpact, Flight, FlightError, FlightParameters, ImpactError, Launch,
    simulate_flight, solve_impact,
};
use crate::clubhead::clubhead_at_impact;
use crate::metrics::ImpactMetrics;
use crate::objective::{Goal, Objective, ObjectiveTerms};
use crate::optimize::{Minimum, Optimizer};
use crate::swing::{Swing, SwingError, SwingResult, swing_sections};

mod search;

use search::Distal;

/// The default starting timings `[t_on, t_off]` per generator (torso, shoulder, arm, wrist), in
/// seconds: a proximal-to-distal sequence, as in measured swings and MacKenzie's (2009)
/// optimised ones. The torso fires first; the shoulder follows almost at once; the arm
/// (pronation, which squares the face) and the wrist (uncocking, the release) come last. Every
/// generator stays on until 0.30 s, past the expected impact (0.20–0.30 s), so the start swings
/// with full effort and the optimiser only has to learn when to switch off. Nonzero everywhere,
/// so fminsearch's initial simplex (5 % of each value) perturbs every timing.
///
/// From the calibrated top-of-backswing posture this start reaches the ball (see the tests).
pub const DEFAULT_START: [f64; 8] = [0.001, 0.30, 0.03, 0.30, 0.08, 0.30, 0.10, 0.30];

/// [`DEFAULT_START`] for `model`, whose generators must be the reference golfer's four.
pub fn default_start(model: &Model) -> Result<Vec<f64>, StudyError> {
    let generators = model.torque_generators.len();
    if 2 * generators == DEFAULT_START.len() {
        Ok(DEFAULT_START.to_vec())
    } else {
        Err(StudyError::NoDefaultStart { generators })
    }
}

/// Whether `start` holds two timings for each of `generators`.
pub fn check_start(generators: usize, start: &[f64]) -> Result<(), StudyError> {
    let expected = 2 * generators;
    if start.len() == expected {
        Ok(())
    } else {
        Err(StudyError::InvalidStart { expected, found: start.len() })
    }
}

/// Why a study could not be set up or run.
#[derive(Debug, Error)]
pub enum StudyError {
    /// Setting up or flying the swing failed.
    #[error(transparent)]
    Swing(#[from] SwingError),
    /// The model's generators are not the reference golfer's four, which [`DEFAULT_START`]
    /// times.
    #[error(
        "the default start times the reference golfer's {} torque generators and the model has \
         {generators}",
        DEFAULT_START.len() / 2
    )]
    NoDefaultStart {
        /// The model's torque generators.
        generators: usize,
    },
    /// The starting timings are not two per generator.
    #[error("expected {expected} starting timings, got {found}")]
    InvalidStart {
        /// Two per generator.
        expected: usize,
        /// Given.
        found: usize,
    },
    /// The optimiser found no timing that reaches the ball within the deflection limit.
    #[error("no feasible swing found after {evaluations} evaluations")]
    NoFeasibleSwing {
        /// Objective evaluations spent.
        evaluations: usize,
    },
    /// The impact could not be solved.
    #[error("ball impact: {0}")]
    Impact(#[from] ImpactError),
    /// The ball flight could not be integrated.
    #[error("ball flight: {0}")]
    Flight(#[from] FlightError),
}

/// One swing evaluated: its impact, metrics and objective terms.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation<const N: usize> {
    /// The simulated swing.
    pub swing: SwingResult<N>,
    /// Clubhead metrics at impact.
    pub metrics: ImpactMetrics,
    /// The objective's terms and value M.
    pub objective: ObjectiveTerms,
    /// The ball's launch and flight, when the goal needs them ([`Goal::Carry`]).
    pub ball: Option<BallOutcome>,
    /// The goal's value, larger is better: M (m/s) or the drive's score (m); computed for
    /// infeasible swings too.
    pub score: f64,
    /// What the optimiser minimises: −score, or +∞ when the swing is infeasible (or, for the
    /// carry goal, when the impact or flight fails or the ball is driven into the ground).
    pub cost: f64,
}

/// The outcome of an optimisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimized<const N: usize> {
    /// The optimiser that ran, with its settings.
    pub optimizer: Optimizer,
    /// The best timings found.
    pub timings: Vec<f64>,
    /// Their cost as the search saw it, solved as a candidate
    /// ([`Swing::simulate_candidate`]): −score.
    pub search_cost: f64,
    /// Swings flown by the optimisation proper (after the start's check, the distal scan and
    /// the feasibility phase).
    pub search_evaluations: usize,
    /// Nelder–Mead's report (iterations, restarts, how the last run ended), when it ran.
    pub nelder_mead: Option<Minimum>,
    /// The feasibility phase's report, when Nelder–Mead ran, the start deflected the shaft tip
    /// too far and the distal scan found no feasible swing (see [`Study::optimize`]).
    pub feasibility: Option<Minimum>,
    /// Swings flown for the objective in all: the start's check, the distal scan, the
    /// feasibility phase and the optimisation proper.
    pub evaluations: usize,
    /// The best swing, flown again to the accuracy a user reads (with its trajectory if one
    /// was asked for).
    pub best: Evaluation<N>,
    /// Right-hand-side evaluations over the whole optimisation.
    pub rhs_evaluations: usize,
}

/// How an optimisation is going, passed to the progress callback after every evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Objective evaluations so far.
    pub evaluations: usize,
    /// The best feasible score so far (M in m/s, or the drive's score in m for the carry
    /// goal), −∞ before the first feasible swing.
    pub best_value: f64,
}

/// The ball's launch and flight from one impact.
#[derive(Debug, Clone, PartialEq)]
pub struct BallOutcome {
    /// Launch conditions after the impact.
    pub launch: Launch,
    /// The flight to the landing.
    pub flight: Flight,
}

/// A swing problem with its objective and clubhead.
#[derive(Debug, Clone)]
pub struct Study<S, const N: usize, const M: usize> {
    swing: Swing<S, N, M>,
    objective: Objective,
    clubhead: Clubhead,
    ball: BallSetup,
    goal: Goal,
    distal: Option<Distal>,
}

impl<S: Club<N> + Sync, const N: usize, const M: usize> Study<S, N, M> {
    /// The study of `model` flown with `simulator`.
    pub fn new(simulator: S, model: &Model) -> Result<Self, StudyError> {
        let (club, objective) = swing_sections(model).map_err(SwingError::from)?;
        Ok(Self {
            swing: Swing::new(simulator, model)?,
            objective: Objective::from(objective),
            clubhead: club.clubhead.clone(),
            ball: BallSetup::of(model),
            goal: Goal::default(),
            distal: Distal::of(model),
        })
    }

    /// Replaces what optimisations maximise (default: [`Goal::Clubhead`], eq. 3).
    pub fn with_goal(mut self, goal: Goal) -> Self {
        self.goal = goal;
        self
    }

    /// What optimisations maximise.
    pub fn goal(&self) -> Goal {
        self.goal
    }

    /// The swing problem.
    pub fn swing(&self) -> &Swing<S, N, M> {
        &self.swing
    }

    /// The objective.
    pub fn objective(&self) -> &Objective {
        &self.objective
    }

    /// The clubhead's properties.
    pub fn clubhead(&self) -> &Clubhead {
        &self.clubhead
    }

    /// Metrics, objective and (for the carry goal) the ball of a simulated swing.
    pub fn assess(&self, swing: SwingResult<N>) -> Evaluation<N> {
        self.assess_for(self.goal, swing)
    }

    fn assess_for(&self, goal: Goal, swing: SwingResult<N>) -> Evaluation<N> {
        let metrics = ImpactMetrics::new(&swing.clubhead, &self.swing.address().face_centre);
        let objective = self.objective.terms(&metrics, swing.max_tip_deflection_m);
        let (ball, score, drive) = match goal {
            Goal::Clubhead => (None, objective.value, true),
            Goal::Carry { .. } => match self.ball(&swing.clubhead) {
                Ok(b) => {
                    let score = goal.drive_score(b.flight.carry_m, b.flight.lateral_m);
                    // A ball driven into the ground is no drive: its carry and lateral of 0
                    // would beat every real drive once the lateral weight makes their scores
                    // negative.
                    let airborne = b.flight.flight_time_s > 0.0;
                    (Some(b), score.unwrap_or(f64::NAN), airborne)
                }
                Err(_) => (None, f64::NAN, false),
            },
        };
        let cost =
            if objective.feasible && drive && score.is_finite() { -score } else { f64::INFINITY };
        Evaluation { swing, metrics, objective, ball, score, cost }
    }

    /// Flies and assesses one swing.
    pub fn evaluate(&self, timings: &[f64]) -> Result<Evaluation<N>, SwingError> {
        Ok(self.assess(self.swing.simulate(timings)?))
    }

    /// What the optimiser minimises: −score, or +∞ for infeasible timings or swings
    /// (including a shaft tip deflecting beyond the limit).
    pub fn cost(&self, timings: &[f64]) -> f64 {
        self.evaluate(timings).map_or(f64::INFINITY, |e| e.cost)
    }

    /// The clubhead at impact as the ball model needs it (see [`clubhead_at_impact`]).
    pub fn clubhead_at_impact(&self, state: &ClubheadState) -> ClubheadAtImpact {
        clubhead_at_impact(state, &self.clubhead)
    }

    /// Launch and flight of the ball from a simulated impact, with the model's ball, contact
    /// law and air ([`BallSetup`]).
    pub fn ball(&self, state: &ClubheadState) -> Result<BallOutcome, StudyError> {
        self.fly(state, false)
    }

    /// The ball, contact law and air the study flies the ball with.
    pub fn ball_setup(&self) -> &BallSetup {
        &self.ball
    }

    /// As [`ball`](Self::ball), keeping the flight's trajectory if `record`.
    pub(crate) fn fly(
        &self,
        state: &ClubheadState,
        record: bool,
    ) -> Result<BallOutcome, StudyError> {
        let BallSetup { properties, impact, flight } = &self.ball;
        let launch = solve_impact(&self.clubhead_at_impact(state), properties, impact)?;
        let air = FlightParameters { record_trajectory: record, ..*flight };
        let flight =
            simulate_flight(&launch.ball_velocity_mps, &launch.ball_spin_radps, properties, &air)?;
        Ok(BallOutcome { launch, flight })
    }
}
