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
use crate::constrained::{CobylaOptions, Flown, TimingProblem, search};
use crate::integrate::Options;
use crate::metrics::ImpactMetrics;
use crate::objective::{Goal, Objective, ObjectiveTerms};
use crate::optimize::{CostFunction, Minimum, NelderMeadOptions, Optimizer, Parallel, minimize};
use crate::swing::{Swing, SwingError, SwingResult, swing_sections};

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

/// The feasibility phase's cost of an infeasible swing, above any −M (M is a speed in m/s).
const INFEASIBLE_RANK: f64 = 1e6;

/// Onsets (s) and durations (s) of the arm generator tried by the distal scan
/// ([`Study::optimise`]). A zero duration is the weakest setting, not off: under eq. 1 the
/// activation term (τ_act) outgrows the deactivation term (τ_deact = 2τ_act) after the switch,
/// so the torque still rises to a quarter of Tm, 28 ms later (at s = τ_deact ln 2).
const SCAN_ARM: ([f64; 3], [f64; 4]) = ([0.03, 0.08, 0.12], [0.0, 0.02, 0.05, 0.22]);

/// Onsets (s) and durations (s) of the wrist generator tried by the distal scan. A duration of
/// 5 ms switches the generator off at a fifth of its maximum torque (τ_act = 20 ms; the torque
/// then peaks at a third of it, 18 ms later): the wrist's full 90 N·m on the grip bends a
/// flexible shaft far past the deflection limit (about 80 N on the clubhead against a static
/// stiffness of about 250 N/m at the tip).
const SCAN_WRIST: ([f64; 4], [f64; 5]) = ([0.0, 0.10, 0.15, 0.18], [0.0, 0.005, 0.02, 0.08, 0.2]);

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
pub struct Optimised<const N: usize> {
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
    /// too far and the distal scan found no feasible swing (see [`Study::optimise`]).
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

    /// Optimises the timings from `start` with `optimizer` (a [`NelderMeadOptions`] is
    /// Nelder–Mead's). Candidates are flown as [`Swing::simulate_candidate`]; the best swing is
    /// flown again at the end to the accuracy a user reads, recording its trajectory every
    /// `sample_interval` seconds if one is given.
    ///
    /// **The start.** Both optimisers are local, and the timings' landscape has several optima:
    /// the arm and wrist generators (the distal ones) can add speed, or bend a flexible shaft
    /// past the deflection limit and twist the face (their full torque on the grip bends the
    /// shaft about 0.3 m; timings that suit a rigid club, such as [`DEFAULT_START`], whip the
    /// tip 0.35–0.41 m). So before the optimisation proper the **distal scan** flies 240
    /// variants of the start with the arm's and the wrist's timings from a fixed grid (off,
    /// short pulses, late onsets). Every shaft, the rigid club included, starts from the same
    /// candidates, so the comparison between shafts is not a comparison of local optima found
    /// from different places.
    ///
    /// - **COBYLA** ([`crate::constrained`]) runs from the best [`CobylaOptions::starts`]
    ///   candidates (feasible ones by cost, then infeasible ones by deflection) in parallel,
    ///   then refines the best swing of all.
    /// - **Nelder–Mead** starts from the best feasible candidate. If none is feasible, a
    ///   **feasibility phase**, a first Nelder–Mead run (the same settings, no restarts),
    ///   minimises a ranking cost — the largest tip deflection (m) plus 1e6 for an infeasible
    ///   swing, the cost for a feasible one — from the start, and the optimisation proper (cost
    ///   +∞ when infeasible) starts from its best point.
    ///
    /// Both are deterministic like the rest.
    pub fn optimise(
        &self,
        start: &[f64],
        optimizer: impl Into<Optimizer>,
        sample_interval: Option<f64>,
    ) -> Result<Optimised<N>, StudyError> {
        self.optimise_with_progress(start, optimizer, sample_interval, &mut |_| {})
    }

    /// As [`optimise`](Self::optimise), calling `progress` after every objective evaluation
    /// (the callback sees the optimisation; it cannot change it).
    pub fn optimise_with_progress(
        &self,
        start: &[f64],
        optimizer: impl Into<Optimizer>,
        sample_interval: Option<f64>,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Optimised<N>, StudyError> {
        self.optimise_for(self.goal, start, &optimizer.into(), sample_interval, progress)
    }

    /// As [`optimise_with_progress`](Self::optimise_with_progress), for `goal` instead of
    /// the study's.
    pub(crate) fn optimise_for(
        &self,
        goal: Goal,
        start: &[f64],
        optimizer: &Optimizer,
        sample_interval: Option<f64>,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Optimised<N>, StudyError> {
        check_start(self.swing.muscles().generators().len(), start)?;
        let mut books = Books {
            rhs_evaluations: 0,
            status: Progress { evaluations: 0, best_value: f64::NEG_INFINITY },
            best: Vec::new(),
            progress,
        };
        let found = match optimizer {
            Optimizer::NelderMead(options) => {
                let fly = |x: &[f64]| {
                    self.swing.simulate_candidate(x).map(|swing| self.assess_for(goal, swing))
                };
                self.nelder_mead(start, options, &fly, &mut books)
            }
            Optimizer::Cobyla(options) => {
                let candidates = self.swing.search_options();
                let loose = Options {
                    rtol: candidates.rtol * options.candidate_rtol_factor,
                    ..*candidates
                };
                let fly = |x: &[f64]| {
                    self.swing.simulate_with(x, &loose).map(|swing| self.assess_for(goal, swing))
                };
                self.cobyla(goal, start, options, &fly, &mut books)
            }
        };
        if !found.cost.is_finite() {
            return Err(StudyError::NoFeasibleSwing { evaluations: books.status.evaluations });
        }
        let Books { rhs_evaluations, status, best, .. } = books;
        // The best candidate flown to the accuracy a user reads, or the next best where that
        // crosses the deflection limit, which candidates solved more loosely may miss.
        let order = std::iter::once(found.timings.clone())
            .chain(best.into_iter().map(|(_, t)| t).filter(|t| *t != found.timings));
        let mut reported = None;
        for timings in order {
            let swing = match sample_interval {
                Some(dt) => self.swing.simulate_recorded(&timings, dt)?,
                None => self.swing.simulate(&timings)?,
            };
            let evaluation = self.assess_for(goal, swing);
            if evaluation.cost.is_finite() {
                reported = Some((timings, evaluation));
                break;
            }
        }
        let Some((timings, best)) = reported else {
            return Err(StudyError::NoFeasibleSwing { evaluations: status.evaluations });
        };
        Ok(Optimised {
            optimizer: *optimizer,
            best,
            timings,
            search_cost: found.cost,
            search_evaluations: found.evaluations,
            nelder_mead: found.nelder_mead,
            feasibility: found.feasibility,
            evaluations: status.evaluations,
            rhs_evaluations,
        })
    }

    /// The distal scan's candidates with the start first, flown and booked; each with its
    /// cost under `rank`.
    fn scanned(
        &self,
        start: &[f64],
        rank: Rank,
        fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        books: &mut Books<'_>,
    ) -> Vec<(f64, Vec<f64>)> {
        let start_cost = Parallel::new(fly, |f| books.book(f, rank)).cost(start);
        let mut ranked = vec![(start_cost, start.to_vec())];
        if let Some(distal) = self.distal {
            let points = distal.candidates(start);
            let costs = Parallel::new(fly, |f| books.book(f, rank)).costs(&points);
            ranked.extend(costs.into_iter().zip(points));
        }
        ranked
    }

    /// Nelder–Mead from the best feasible candidate of the distal scan (or the feasibility
    /// phase's best point).
    fn nelder_mead(
        &self,
        start: &[f64],
        options: &NelderMeadOptions,
        fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        books: &mut Books<'_>,
    ) -> Found {
        let scanned = self.scanned(start, Rank::Cost, fly, books);
        // The start, unless a scanned swing is strictly better (the first of equals).
        let (best_cost, best) = scanned.iter().skip(1).fold(&scanned[0], |best, candidate| {
            if candidate.0 < best.0 { candidate } else { best }
        });
        let feasible_start = best_cost.is_finite().then(|| best.clone());
        let feasibility = feasible_start.is_none().then(|| {
            let phase = NelderMeadOptions { max_restarts: 0, ..*options };
            let ranked = Parallel::new(fly, |f| books.book(f, Rank::Feasibility));
            minimize(ranked, start, &phase)
        });
        let start = match (&feasible_start, &feasibility) {
            (Some(x), _) => &x[..],
            (None, Some(m)) => &m.x[..],
            (None, None) => start,
        };
        let minimum = minimize(Parallel::new(fly, |f| books.book(f, Rank::Cost)), start, options);
        Found {
            timings: minimum.x.clone(),
            cost: minimum.fval,
            evaluations: minimum.evaluations,
            nelder_mead: Some(minimum),
            feasibility,
        }
    }

    /// COBYLA from the distal scan's best candidates, then from the best swing of all.
    fn cobyla(
        &self,
        goal: Goal,
        start: &[f64],
        options: &CobylaOptions,
        fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        books: &mut Books<'_>,
    ) -> Found {
        let scanned = self.scanned(start, Rank::Feasibility, fly, books);
        let before = books.status.evaluations;
        let starts = best_distinct(scanned, options.starts);
        let problem = TimingProblem::new(
            self.objective,
            goal,
            self.swing.muscles().generators().len(),
            self.swing.max_time(),
            options.deflection_margin_m,
        );
        let best = search(&problem, &starts, options, fly, &mut |f| {
            books.book(f, Rank::Cost);
        });
        let (cost, timings) = best.unwrap_or((f64::INFINITY, start.to_vec()));
        Found {
            timings,
            cost,
            evaluations: books.status.evaluations - before,
            nelder_mead: None,
            feasibility: None,
        }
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
            simulate_flight(&launch.ball_velocity_m_s, &launch.ball_spin_rad_s, properties, &air)?;
        Ok(BallOutcome { launch, flight })
    }
}

/// The generators the distal scan retimes: those driving the two joint coordinates nearest
/// the club along its chain to the ground (the arm's pronation and the wrist's uncocking for
/// the paper's golfer), which whip the shaft. Indices into the model's generators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Distal {
    arm: usize,
    wrist: usize,
}

impl Distal {
    /// The distal generators of `model`, or `None` when it has no club or a generator is
    /// missing on one of those two coordinates.
    fn of(model: &Model) -> Option<Self> {
        let mut body = model.club.as_ref()?.held_by;
        let mut nearest = Vec::new();
        loop {
            let joint = model.joints.iter().find(|j| j.child == body)?;
            nearest.extend(joint.coordinates.iter().rev());
            if nearest.len() >= 2 {
                break;
            }
            body = joint.parent?;
        }
        let driving = |coordinate: usize| {
            model.torque_generators.iter().position(|g| g.coordinate == coordinate)
        };
        Some(Self { arm: driving(nearest[1])?, wrist: driving(nearest[0])? })
    }

    /// The scan's candidates: the start with the arm's and the wrist's timings replaced by
    /// each pair of [`SCAN_ARM`] and [`SCAN_WRIST`] onsets and durations, 240 in a fixed order.
    fn candidates(self, start: &[f64]) -> Vec<Vec<f64>> {
        let mut points = Vec::new();
        for &arm_on in &SCAN_ARM.0 {
            for &arm_for in &SCAN_ARM.1 {
                for &wrist_on in &SCAN_WRIST.0 {
                    for &wrist_for in &SCAN_WRIST.1 {
                        let mut x = start.to_vec();
                        x[2 * self.arm..2 * self.arm + 2]
                            .copy_from_slice(&[arm_on, arm_on + arm_for]);
                        x[2 * self.wrist..2 * self.wrist + 2]
                            .copy_from_slice(&[wrist_on, wrist_on + wrist_for]);
                        points.push(x);
                    }
                }
            }
        }
        points
    }
}

/// What an optimiser found: the best timings, their cost, the swings the optimisation proper
/// flew, and Nelder–Mead's reports when it ran.
struct Found {
    timings: Vec<f64>,
    cost: f64,
    evaluations: usize,
    nelder_mead: Option<Minimum>,
    feasibility: Option<Minimum>,
}

/// The `count` lowest-ranked candidates with a finite rank, in rank order (the earlier of
/// equals), skipping any within a microsecond in every timing of one already taken; the
/// first candidate alone if none has a finite rank.
fn best_distinct(mut ranked: Vec<(f64, Vec<f64>)>, count: usize) -> Vec<Vec<f64>> {
    let first = ranked[0].1.clone();
    // A stable sort keeps the earlier of equals first.
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut taken: Vec<Vec<f64>> = Vec::with_capacity(count);
    for (rank, x) in ranked {
        if taken.len() == count || !rank.is_finite() {
            break;
        }
        let near = |y: &Vec<f64>| x.iter().zip(y).all(|(a, b)| (a - b).abs() < 1e-6);
        if !taken.iter().any(near) {
            taken.push(x);
        }
    }
    if taken.is_empty() {
        taken.push(first);
    }
    taken
}

/// How the optimisation ranks an evaluated swing (lower is better).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Rank {
    /// The swing's cost (−score, +∞ when infeasible).
    Cost,
    /// The feasibility phase's: the cost of a feasible swing, [`INFEASIBLE_RANK`] plus the
    /// largest tip deflection (m) of an infeasible one.
    Feasibility,
}

/// The bookkeeping of one optimisation: every evaluation the search makes, in its order
/// (the swings themselves may be flown in parallel, see [`Parallel`]).
struct Books<'a> {
    rhs_evaluations: usize,
    status: Progress,
    /// The [`KEPT`] lowest-cost feasible swings so far, cost and timings, lowest first (the
    /// earlier of equals).
    best: Vec<(f64, Vec<f64>)>,
    progress: &'a mut dyn FnMut(&Progress),
}

/// Feasible candidates kept, in case the best crosses the deflection limit when it is flown
/// to the accuracy a user reads.
const KEPT: usize = 8;

impl Books<'_> {
    /// Books one evaluation and returns its cost under `rank`.
    fn book<const N: usize>(&mut self, flown: Flown<N>, rank: Rank) -> f64 {
        let value = match flown {
            Ok(e) => {
                self.rhs_evaluations += e.swing.stats.rhs_evaluations;
                if e.cost.is_finite() {
                    self.status.best_value = self.status.best_value.max(e.score);
                    let at = self.best.partition_point(|(c, _)| *c <= e.cost);
                    if at < KEPT {
                        self.best.insert(at, (e.cost, e.swing.timings.clone()));
                        self.best.truncate(KEPT);
                    }
                }
                match rank {
                    Rank::Cost => e.cost,
                    Rank::Feasibility if e.cost.is_finite() => e.cost,
                    Rank::Feasibility => INFEASIBLE_RANK + e.swing.max_tip_deflection_m,
                }
            }
            Err(_) => f64::INFINITY,
        };
        self.status.evaluations += 1;
        (self.progress)(&self.status);
        value
    }
}
