//! The command line: the commands and the flag groups they share.

use clap::{Parser, Subcommand};
use runtime::command::{self, Failure, Search};
use runtime::objective::Goal;
use runtime::optimize::{NelderMeadOptions, Optimizer};
use std::path::PathBuf;

use crate::club::ClubArgs;
use crate::{ball, compare, design, fit, flight, optimize, shaft, simulate, sweep};

/// Predictive golf-swing simulation with flexible shafts.
#[derive(Parser)]
#[command(name = "swingsim", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Impact and flight from clubhead conditions at impact (angles in degrees).
    Ball(ball::BallArgs),
    /// Flight alone from launch conditions, as a launch monitor reports them.
    Flight(flight::FlightArgs),
    /// One swing with given torque-generator timings: impact metrics, objective and ball.
    Simulate(simulate::SimulateArgs),
    /// Optimise the timings for the paper's objective (eq. 3) or the carry, and report the
    /// best swing. `rhs_evaluations` then counts the whole optimisation.
    Optimize(optimize::OptimizeArgs),
    /// Optimise the shafts (in parallel), print a results table like the paper's and write
    /// `results.json`, `<shaft>_timeseries.csv`, the plots (`<shaft>_swing`, `torques`,
    /// `trajectory`, each PNG and SVG) and the swing (`swing.html`, `swing_frames.{png,svg}`,
    /// `swing.gif`) into the output directory.
    Compare(compare::CompareArgs),
    /// Design a shaft for one golfer's carry: optimise the timings on the model's shaft (or
    /// take them from a file), then the modulus changes at the butt, middle and tip (±50 % of
    /// the mean, mass unchanged) with those timings. Writes the shaft file `<name>.json` (a
    /// valid shaft file: `cargo xtask check` reads it), `design.json` with both swings,
    /// `design.{png,svg}` and both swings drawn (`swing.html`, `swing_frames.{png,svg}`,
    /// `swing.gif`) into the output directory. The compiled simulators fly only the
    /// four shafts they were generated for: to fly the design by name, generate a simulator
    /// for it.
    Design(design::DesignArgs),
    /// Golfers of other strengths: scale every torque generator's Tm by each factor, optimise
    /// every shaft for every golfer, print each golfer's results and best shaft, and write
    /// `fit.json` and `fit.{png,svg}` into the output directory.
    Fit(fit::FitArgs),
    /// A shaft's spec sheet: mass, balance point, EI at the butt, middle and tip, frequency
    /// (cpm) on a 5 in clamp with 205 g at the tip, torque (degrees under 1 ft·lbf) and bend
    /// point, from its model; `--out` also writes the EI/GJ profile plot.
    Shaft(shaft::ShaftArgs),
    /// Many independent optimisations, one job per line of a JSON-lines file (golfers ×
    /// shafts for a study), run in parallel; each result line is appended to `--out` as its
    /// job finishes, a rerun skips the jobs already there, and `--shard I/N` runs one task's
    /// share of a batch array.
    Sweep(sweep::SweepArgs),
}

/// What `compare` and `fit` study: the shafts, the model, where results go, and the goal.
#[derive(clap::Args)]
pub struct StudyArgs {
    /// Shafts: green, orange, red, blue, rigid, or shaft files (`.json`, flown by the
    /// parametric simulator without a rebuild), repeating the flag or separated by commas.
    /// Default: the four flexible shafts, as in the paper.
    #[arg(long, value_delimiter = ',')]
    pub shaft: Vec<String>,
    /// Shaft files to fly besides `--shaft`'s, their length and section properties read at
    /// run time.
    #[arg(long, value_delimiter = ',')]
    pub shaft_file: Vec<PathBuf>,
    /// Model file.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Print JSON on stdout instead of the table: one object per shaft (`compare`) or per
    /// golfer (`fit`).
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub goal: GoalArgs,
    #[command(flatten)]
    pub search: SearchArgs,
    #[command(flatten)]
    pub club: ClubArgs,
}

/// What the optimisation maximises.
#[derive(clap::Args)]
pub struct GoalArgs {
    /// `clubhead`: the paper's M of eq. 3 (m/s); `carry`: the drive's carry minus
    /// `--lateral-weight` times its lateral deviation (m), with impact and flight inside the
    /// optimisation.
    #[arg(long, value_enum, default_value_t = GoalName::Clubhead)]
    pub objective: GoalName,
    /// Metres of carry one metre off line is worth, for `--objective carry` (0 to 20: above,
    /// a miss-hit that leaves the ball near the tee scores better than drives off line).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub lateral_weight: f64,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum GoalName {
    Clubhead,
    Carry,
}

impl GoalArgs {
    pub fn goal(&self) -> Result<Goal, Failure> {
        let name = match self.objective {
            GoalName::Clubhead => command::GoalName::Clubhead,
            GoalName::Carry => command::GoalName::Carry,
        };
        command::goal(name, self.lateral_weight)
    }
}

/// Which optimiser flies the timings, and how hard Nelder–Mead works: fminsearch's stopping
/// tests and the restarts.
#[derive(clap::Args)]
pub struct SearchArgs {
    /// The timings' optimiser: `cobyla` (the bands and the deflection limit as constraints,
    /// from the distal scan's four best swings: about 800 swings), `nelder-mead` (fminsearch
    /// with restarts on the penalised objective, as the paper: 3,000–6,000) or `sqp` (SLSQP on
    /// COBYLA's problem with exact gradients from forward sensitivities, from the same starts).
    #[arg(long, value_enum, default_value_t = OptimizerName::Cobyla)]
    pub optimizer: OptimizerName,
    /// Nelder–Mead restarts from the best point after the first run: the first always, each
    /// further one only while the previous restart improved the best value by more than
    /// `--tol-fun`; 0 is plain fminsearch. Fewer are faster and may stop at a lower optimum
    /// [default: 5].
    #[arg(long, allow_hyphen_values = true)]
    pub restarts: Option<usize>,
    /// fminsearch's TolX: a run stops once every vertex is within this of the best one, in
    /// every timing (s), and the values are within `--tol-fun` [default: 0.0001].
    #[arg(long, allow_hyphen_values = true)]
    pub tol_x_s: Option<f64>,
    /// fminsearch's TolFun, in the objective's unit (m/s for `clubhead`, m for `carry`, which
    /// `design` always optimises) [default: 0.0001].
    #[arg(long, allow_hyphen_values = true)]
    pub tol_fun: Option<f64>,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OptimizerName {
    Cobyla,
    NelderMead,
    Sqp,
}

impl SearchArgs {
    fn search(&self) -> Search {
        Search {
            optimizer: match self.optimizer {
                OptimizerName::Cobyla => command::OptimizerName::Cobyla,
                OptimizerName::NelderMead => command::OptimizerName::NelderMead,
                OptimizerName::Sqp => command::OptimizerName::Sqp,
            },
            restarts: self.restarts,
            tol_x_s: self.tol_x_s,
            tol_fun: self.tol_fun,
        }
    }

    /// Nelder–Mead's settings: the flags given, fminsearch's defaults and five restarts
    /// otherwise.
    pub fn nelder_mead(&self) -> Result<NelderMeadOptions, Failure> {
        self.search().nelder_mead()
    }

    /// The timings' optimiser. Nelder–Mead's flags are refused with COBYLA, which they would
    /// not change.
    pub fn optimizer(&self) -> Result<Optimizer, Failure> {
        self.search().optimizer()
    }

    /// The timings' optimiser of `design`, whose Nelder–Mead flags set the profile's search
    /// ([`nelder_mead`](Self::nelder_mead)) whichever optimiser flies the timings.
    pub fn timings_optimizer(&self) -> Result<Optimizer, Failure> {
        self.search().timings_optimizer()
    }
}

/// Options shared by `simulate` and `optimize`.
#[derive(clap::Args)]
pub struct Common {
    /// Which simulator: green, orange, red, blue (flexible shafts) or rigid, or a shaft file
    /// (`.json`) flown by the parametric simulator without a rebuild.
    #[arg(long, default_value = "blue")]
    pub shaft: String,
    /// A shaft file to fly instead of `--shaft`, its length and section properties read at
    /// run time.
    #[arg(long, conflicts_with = "shaft")]
    pub shaft_file: Option<PathBuf>,
    /// Model file (default: the workspace's model-spec/models/golfer.json).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Also write `results.json`, `<shaft>_timeseries.csv`, the plots (`<shaft>_swing`,
    /// `torques`, `trajectory`, each PNG and SVG) and the swing (`swing.html`,
    /// `swing_frames.{png,svg}`, `swing.gif`) into this directory, as `compare` does.
    #[arg(long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub club: ClubArgs,
}
