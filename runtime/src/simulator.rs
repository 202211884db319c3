//! The simulators that can be run by name: the four flexible shafts of the paper and the
//! rigid club, each a monomorphised [`Study`]. [`run_simulator`] dispatches to one and returns
//! a type-erased [`Outcome`] (vectors instead of `[f64; N]`), which the CLI and
//! [`crate::plot`] format; [`run_simulators`] runs several in parallel (rayon). Each run is
//! sequential and the results are collected in the order asked, so they do not depend on the
//! number of threads.

use std::time::{Duration, Instant};

use generated::models::{
    golfer_blue, golfer_green, golfer_orange, golfer_parametric, golfer_red, golfer_rigid,
};
use generated::{ClubheadState, Pose, Skeleton};
use model_spec::Model;
use rayon::prelude::*;
use thiserror::Error;

use crate::integrate::Stats;
use crate::metrics::ImpactMetrics;
use crate::objective::{Goal, ObjectiveTerms};
use crate::optimize::Optimizer;
use crate::study::{BallOutcome, Progress, Study, StudyError};
use crate::swing::{SwingError, Trajectory, swing_sections};

/// A simulator by name: the paper's four flexible shafts and the rigid club (the blue shaft's
/// mass distribution, rigid).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Simulator {
    /// `generated::models::golfer_green`: smooth, untuned.
    Green,
    /// `generated::models::golfer_orange`: smooth, untuned.
    Orange,
    /// `generated::models::golfer_red`: tuned.
    Red,
    /// `generated::models::golfer_blue`: heavily tuned.
    Blue,
    /// `generated::models::golfer_rigid`: rigid club.
    Rigid,
    /// `generated::models::golfer_parametric`: the model's own shaft, its section properties
    /// read at run time (any shaft of the length it was generated for), without a rebuild.
    Parametric,
}

/// A name that is not one of [`Simulator::ALL`]'s.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown shaft `{name}`: available: green, orange, red, blue, rigid")]
pub struct UnknownSimulator {
    /// The name given.
    pub name: String,
}

impl Simulator {
    /// Every simulator, in reporting order.
    pub const ALL: [Simulator; 5] =
        [Simulator::Green, Simulator::Orange, Simulator::Red, Simulator::Blue, Simulator::Rigid];
    /// The flexible shafts, the default set of a comparison.
    pub const FLEXIBLE: [Simulator; 4] =
        [Simulator::Green, Simulator::Orange, Simulator::Red, Simulator::Blue];

    /// The name used on the command line and in output files.
    pub fn name(self) -> &'static str {
        match self {
            Simulator::Green => "green",
            Simulator::Orange => "orange",
            Simulator::Red => "red",
            Simulator::Blue => "blue",
            Simulator::Rigid => "rigid",
            Simulator::Parametric => "parametric",
        }
    }

    /// The simulator called `name`.
    pub fn from_name(name: &str) -> Result<Self, UnknownSimulator> {
        Self::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| UnknownSimulator { name: name.to_owned() })
    }
}

/// What to do with a simulator.
#[derive(Debug, Clone, PartialEq)]
pub enum Job {
    /// Fly these timings (`[t_on, t_off]` per generator, s).
    Simulate(Vec<f64>),
    /// Optimise the timings from `start`.
    Optimize {
        /// Starting timings.
        start: Vec<f64>,
        /// The optimiser and its settings.
        optimizer: Optimizer,
        /// What to maximise.
        goal: Goal,
    },
}

/// Optimisation work behind an [`Outcome`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptimizationSummary {
    /// The optimiser: `cobyla`, `nelder-mead` or `sqp` ([`Optimizer::name`]).
    pub optimizer: &'static str,
    /// Objective evaluations (swings flown) over all runs, the feasibility phase's included.
    pub evaluations: usize,
    /// Of those, the ones before the optimisation proper: the start's check, the distal scan
    /// and the feasibility phase ([`Study::optimize`]).
    pub feasibility_evaluations: usize,
    /// Nelder–Mead restarts (0 for COBYLA).
    pub restarts: usize,
    /// Right-hand-side evaluations over the whole optimisation.
    pub rhs_evaluations: usize,
}

/// A recorded trajectory with the clubhead evaluated at each sample, for any number of
/// coordinates. Rows are samples; each inner vector is in coordinate order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Sample times (s), the impact instant last.
    pub times: Vec<f64>,
    /// Coordinates (rad, m).
    pub q: Vec<Vec<f64>>,
    /// Rates (rad/s, m/s).
    pub u: Vec<Vec<f64>>,
    /// Generator torques along each coordinate (N·m).
    pub torques: Vec<Vec<f64>>,
    /// The clubhead's state.
    pub clubhead: Vec<ClubheadState>,
    /// Shaft tip deflection from the undeformed line (m).
    pub tip_deflection: Vec<f64>,
    /// The joint centres and the shaft's centroid line, for drawing the swing.
    pub pose: Vec<Pose>,
}

/// One simulator's swing, flown or optimised, with its ball: everything the CLI reports,
/// without the simulator's type.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Which simulator.
    pub simulator: Simulator,
    /// The shaft's name, what reports label the swing with: the simulator's, or for
    /// [`Simulator::Parametric`] the model's shaft.
    pub shaft: String,
    /// Names of its generalized coordinates.
    pub coordinates: Vec<&'static str>,
    /// The timings flown (s).
    pub timings: Vec<f64>,
    /// Impact time (s).
    pub impact_time: f64,
    /// Clubhead metrics at impact.
    pub metrics: ImpactMetrics,
    /// Objective terms, M and feasibility (the tip deflection limit).
    pub objective: ObjectiveTerms,
    /// What the optimisation maximised ([`Goal::Clubhead`] for a simulated swing).
    pub goal: Goal,
    /// The goal's value: M (m/s) or the drive's score (m).
    pub score: f64,
    /// Integration work of this swing.
    pub stats: Stats,
    /// The shaft tip's static sag at the top of the backswing (m; 0 for the rigid club).
    pub initial_tip_deflection_m: f64,
    /// Optimisation work, for an optimised swing.
    pub optimization: Option<OptimizationSummary>,
    /// The recorded trajectory, if a sample interval was given.
    pub series: Option<Series>,
    /// Ball launch and flight from the impact.
    pub ball: BallOutcome,
}

/// Runs `job` on `simulator` with `model`, recording the swing every `sample_interval`
/// seconds if given, and flies the ball from its impact. `progress` is called after every
/// evaluation of an optimisation.
pub fn run_simulator(
    simulator: Simulator,
    model: &Model,
    job: &Job,
    sample_interval: Option<f64>,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Outcome, StudyError> {
    let run = Run { simulator, model, job, sample_interval, progress };
    match simulator {
        Simulator::Green => {
            run.on::<_, { golfer_green::DOF }, { 2 * golfer_green::DOF }>(golfer_green::Simulator)
        }
        Simulator::Orange => run
            .on::<_, { golfer_orange::DOF }, { 2 * golfer_orange::DOF }>(golfer_orange::Simulator),
        Simulator::Red => {
            run.on::<_, { golfer_red::DOF }, { 2 * golfer_red::DOF }>(golfer_red::Simulator)
        }
        Simulator::Blue => {
            run.on::<_, { golfer_blue::DOF }, { 2 * golfer_blue::DOF }>(golfer_blue::Simulator)
        }
        Simulator::Rigid => {
            run.on::<_, { golfer_rigid::DOF }, { 2 * golfer_rigid::DOF }>(golfer_rigid::Simulator)
        }
        Simulator::Parametric => run
            .on::<_, { golfer_parametric::DOF }, { 2 * golfer_parametric::DOF }>(parametric(
                model,
            )?),
    }
}

/// The parametric simulator with `model`'s shaft and clubhead, at run time: the shaft's
/// length and data and the clubhead's figures are its inputs.
pub fn parametric(model: &Model) -> Result<golfer_parametric::Simulator, StudyError> {
    let (club, _) = swing_sections(model).map_err(SwingError::from)?;
    Ok(parametric_with(club, &club.shaft))
}

/// The parametric simulator with `club`'s clubhead and `shaft`.
pub fn parametric_with(
    club: &model_spec::Club,
    shaft: &model_spec::Shaft,
) -> golfer_parametric::Simulator {
    golfer_parametric::Simulator::new(&shaft.properties(), &club.clubhead.properties())
}

/// One simulator's result from [`run_simulators`], with the wall time it took (not
/// deterministic, unlike the result).
#[derive(Debug)]
pub struct SimulatorRun {
    /// Which simulator.
    pub simulator: Simulator,
    /// Its outcome.
    pub result: Result<Outcome, StudyError>,
    /// Wall time of the run.
    pub wall_time: Duration,
}

/// Runs `job` on every simulator in `simulators`, in parallel on rayon's current thread pool,
/// and returns the results in the order of `simulators`. Each run is sequential, so the
/// results are bit-identical whatever the number of threads. `progress` is called from the
/// worker threads with the simulator it is about.
pub fn run_simulators(
    simulators: &[Simulator],
    model: &Model,
    job: &Job,
    sample_interval: Option<f64>,
    progress: &(dyn Fn(Simulator, &Progress) + Sync),
) -> Vec<SimulatorRun> {
    let runs: Vec<(Simulator, &Model)> = simulators.iter().map(|&s| (s, model)).collect();
    run_each(&runs, job, sample_interval, &|k, p| progress(simulators[k], p))
}

/// As [`run_simulators`], each simulator with a model of its own (a shaft file flown by the
/// parametric simulator is its model's shaft); `progress` is told the run's index.
pub fn run_each(
    runs: &[(Simulator, &Model)],
    job: &Job,
    sample_interval: Option<f64>,
    progress: &(dyn Fn(usize, &Progress) + Sync),
) -> Vec<SimulatorRun> {
    runs.par_iter()
        .enumerate()
        .map(|(k, &(simulator, model))| {
            let clock = Instant::now();
            let result =
                run_simulator(simulator, model, job, sample_interval, &mut |p| progress(k, p));
            SimulatorRun { simulator, result, wall_time: clock.elapsed() }
        })
        .collect()
}

/// A job for one simulator, before the simulator's type is chosen.
struct Run<'a> {
    simulator: Simulator,
    model: &'a Model,
    job: &'a Job,
    sample_interval: Option<f64>,
    progress: &'a mut dyn FnMut(&Progress),
}

impl Run<'_> {
    /// The job on `club`'s study of the model.
    fn on<S: Skeleton<N> + Sync, const N: usize, const M: usize>(
        self,
        club: S,
    ) -> Result<Outcome, StudyError> {
        let study = Study::<S, N, M>::new(club, self.model)?;
        let (evaluation, optimization) = match self.job {
            Job::Simulate(timings) => {
                let swing = match self.sample_interval {
                    Some(dt) => study.swing().simulate_recorded(timings, dt)?,
                    None => study.swing().simulate(timings)?,
                };
                (study.assess(swing), None)
            }
            Job::Optimize { start, optimizer, goal } => {
                let o = study.optimize_for(
                    *goal,
                    start,
                    optimizer,
                    self.sample_interval,
                    self.progress,
                )?;
                let summary = OptimizationSummary {
                    optimizer: o.optimizer.name(),
                    evaluations: o.evaluations,
                    feasibility_evaluations: o.evaluations - o.search_evaluations,
                    restarts: o.nelder_mead.as_ref().map_or(0, |m| m.restarts),
                    rhs_evaluations: o.rhs_evaluations,
                };
                (o.best, Some(summary))
            }
        };
        // Flown again with its trajectory for the plots (tens of microseconds).
        let ball = study.fly(&evaluation.swing.clubhead, true)?;
        let goal = match self.job {
            Job::Simulate(_) => Goal::Clubhead,
            Job::Optimize { goal, .. } => *goal,
        };
        let series =
            evaluation.swing.trajectory.as_ref().map(|t| series(study.swing().simulator(), t));
        let swing = evaluation.swing;
        let shaft = match self.simulator {
            Simulator::Parametric => {
                self.model.club.as_ref().map_or("parametric", |c| c.shaft.name.as_str())
            }
            named => named.name(),
        };
        Ok(Outcome {
            simulator: self.simulator,
            shaft: shaft.to_owned(),
            coordinates: study.swing().simulator().coordinates().to_vec(),
            timings: swing.timings,
            impact_time: swing.impact_time,
            metrics: evaluation.metrics,
            objective: evaluation.objective,
            goal,
            score: evaluation.score,
            stats: swing.stats,
            initial_tip_deflection_m: study.swing().initial_tip_deflection(),
            optimization,
            series,
            ball,
        })
    }
}

/// `t` with the clubhead, the tip deflection and the pose evaluated at every sample.
fn series<S: Skeleton<N>, const N: usize>(simulator: &S, t: &Trajectory<N>) -> Series {
    let clubhead =
        t.q.iter()
            .zip(&t.u)
            .map(|(q, u)| {
                let mut head = ClubheadState::default();
                simulator.clubhead(q, u, &mut head);
                head
            })
            .collect();
    Series {
        times: t.times.clone(),
        q: t.q.iter().map(|x| x.to_vec()).collect(),
        u: t.u.iter().map(|x| x.to_vec()).collect(),
        torques: t.torques.iter().map(|x| x.to_vec()).collect(),
        clubhead,
        tip_deflection: t.q.iter().map(|q| simulator.tip_deflection(q)).collect(),
        pose: t.q.iter().map(|q| simulator.pose(q)).collect(),
    }
}
