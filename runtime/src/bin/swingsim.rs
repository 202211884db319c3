//! `swingsim`: the command-line edge of the simulator. Errors are reported here, once, in
//! one line; exit code 2 means bad input, 1 a failure during the run.

use clap::error::ErrorKind;
use clap::{Parser, Subcommand};
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use nalgebra::Vector3;
use runtime::ball::{
    BallSetup, ClubheadAtImpact, ClubheadConditions, ClubheadGeometry, Flight, FlightError, Launch,
    MAX_CONTACT_TOE_M, MAX_CONTACT_UP_M, MAX_LAUNCH_SPEED_M_S, MIN_FACE_RADIUS_M, simulate_flight,
    solve_impact,
};
use runtime::muscle::MuscleSet;
use runtime::objective::{Goal, MAX_LATERAL_WEIGHT};
use runtime::optimize::NelderMeadOptions;
use runtime::simulator::{Job, Outcome, Simulator, run_simulators};
use runtime::study::{DEFAULT_START, Progress, StudyError};
use runtime::swing::SwingError;
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

#[path = "swingsim/output.rs"]
mod output;
use output::{Output, StagedFile};

/// `println!` for the results: a closed pipe or a full disk on stdout ends the run with one
/// line and exit code 1 instead of a panic (every file has been committed by then).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout().lock(), $($arg)*) {
            stdout_failed(e)
        }
    }};
}

fn stdout_failed(e: std::io::Error) -> ! {
    eprintln!("error: cannot write the results to stdout: {e}");
    std::process::exit(1)
}

/// Predictive golf-swing simulation with flexible shafts.
#[derive(Parser)]
#[command(name = "swingsim", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Impact and flight from clubhead conditions at impact (angles in degrees).
    Ball {
        /// Clubhead CM speed (m/s).
        #[arg(long, allow_hyphen_values = true)]
        speed_mps: f64,
        /// Dynamic loft: elevation of the face normal (degrees).
        #[arg(long, allow_hyphen_values = true)]
        loft_deg: f64,
        /// Attack angle: elevation of the clubhead velocity, positive up (degrees).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        attack_deg: f64,
        /// Face angle: horizontal direction of the face normal, positive open/right (degrees).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        face_deg: f64,
        /// Path angle: horizontal direction of the velocity, positive right (degrees).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        path_deg: f64,
        /// Contact point from the face centre toward the toe, negative toward the heel (m).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        contact_toe_m: f64,
        /// Contact point from the face centre up toward the crown, negative down (m).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        contact_up_m: f64,
        /// Bulge radius of the face, heel to toe (m); default flat.
        #[arg(long, allow_hyphen_values = true)]
        bulge_m: Option<f64>,
        /// Roll radius of the face, sole to crown (m); default flat.
        #[arg(long, allow_hyphen_values = true)]
        roll_m: Option<f64>,
        /// Model file whose clubhead, `ball` section (ball, restitution, friction, air,
        /// coefficient model) and gravity are used; default: the workspace's
        /// model-spec/models/golfer.json.
        #[arg(long)]
        model: Option<PathBuf>,
        /// Print the result as JSON on stdout.
        #[arg(long)]
        json: bool,
    },
    /// Flight alone from launch conditions, as a launch monitor reports them.
    Flight {
        /// Ball speed (m/s).
        #[arg(long, allow_hyphen_values = true)]
        ball_speed_mps: f64,
        /// Launch angle above the horizontal (degrees).
        #[arg(long, allow_hyphen_values = true)]
        launch_deg: f64,
        /// Launch direction, positive right of the target (degrees).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        direction_deg: f64,
        /// Backspin (rpm).
        #[arg(long, allow_hyphen_values = true)]
        backspin_rpm: f64,
        /// Sidespin, positive curving right (rpm).
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        sidespin_rpm: f64,
        /// Model file whose `ball` section and gravity are used; default: the workspace's
        /// model-spec/models/golfer.json.
        #[arg(long)]
        model: Option<PathBuf>,
        /// Print the result as JSON on stdout.
        #[arg(long)]
        json: bool,
    },
    /// One swing with given torque-generator timings: impact metrics, objective and ball.
    Simulate {
        /// JSON file with the 8 timings [t_on, t_off] per generator (torso, shoulder, arm,
        /// wrist) in seconds: an array, or an object with a `timings` array.
        #[arg(long)]
        timings: PathBuf,
        #[command(flatten)]
        common: Common,
    },
    /// Optimise the timings for the paper's objective (eq. 3) or the carry, and report the
    /// best swing. `rhs_evaluations` then counts the whole optimisation.
    Optimize {
        /// Starting timings (same format as `simulate --timings`); default: a
        /// proximal-to-distal sequence.
        #[arg(long)]
        start: Option<PathBuf>,
        /// Also write the optimised timings to this JSON file (usable by `simulate`).
        #[arg(long)]
        save: Option<PathBuf>,
        #[command(flatten)]
        goal: GoalArgs,
        #[command(flatten)]
        search: SearchArgs,
        #[command(flatten)]
        common: Common,
    },
    /// Optimise the shafts (in parallel), print a results table like the paper's and write
    /// `results.json`, `<shaft>_timeseries.csv` and the plots (`<shaft>_swing`, `torques`,
    /// `trajectory`, each PNG and SVG) into the output directory.
    Compare {
        #[command(flatten)]
        study: StudyArgs,
    },
    /// Design a shaft for one golfer's carry: optimise the timings on the model's shaft (or
    /// take them from a file), then the modulus changes at the butt, middle and tip (±50 % of
    /// the mean, mass unchanged) with those timings. Writes the shaft file `<name>.json` (a
    /// valid shaft file: `cargo xtask check` reads it), `design.json` with both swings and
    /// `design.{png,svg}` into the output directory. The compiled simulators fly only the
    /// four shafts they were generated for: to fly the design by name, generate a simulator
    /// for it.
    Design {
        /// Strength factor on every Tm (1 is the model's golfer; 0.25 to 3).
        #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
        strength: f64,
        /// Timings to design for (same format as `simulate --timings`); default: optimised
        /// for carry on the model's shaft first (5–10 s).
        #[arg(long)]
        timings: Option<PathBuf>,
        /// Metres of carry one metre off line is worth (0 to 20, as for `--objective carry`).
        #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
        lateral_weight: f64,
        /// Name of the designed shaft (and of its file).
        #[arg(long, default_value = "designed")]
        name: String,
        #[command(flatten)]
        search: SearchArgs,
        /// Model file.
        #[arg(long)]
        model: Option<PathBuf>,
        /// Output directory (created if missing).
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Print the result as JSON on stdout instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Golfers of other strengths: scale every torque generator's Tm by each factor, optimise
    /// every shaft for every golfer, print each golfer's results and best shaft, and write
    /// `fit.json` and `fit.{png,svg}` into the output directory.
    Fit {
        /// Strength factors on every Tm (1 is the model's golfer; 0.25 to 3), separated by
        /// commas.
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "0.8,1.0,1.2",
            allow_hyphen_values = true
        )]
        strength: Vec<f64>,
        #[command(flatten)]
        study: StudyArgs,
    },
}

/// What `compare` and `fit` study: the shafts, the model, where results go, and the goal.
#[derive(clap::Args)]
struct StudyArgs {
    /// Shafts: green, orange, red, blue, rigid (repeat the flag or separate by commas).
    /// Default: the four flexible shafts, as in the paper (each optimisation flies three to
    /// five thousand swings of about 5 ms).
    #[arg(long, value_delimiter = ',')]
    shaft: Vec<String>,
    /// Model file.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Print JSON on stdout instead of the table: one object per shaft (`compare`) or per
    /// golfer (`fit`).
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    goal: GoalArgs,
    #[command(flatten)]
    search: SearchArgs,
}

/// What the optimisation maximises.
#[derive(clap::Args)]
struct GoalArgs {
    /// `clubhead`: the paper's M of eq. 3 (m/s); `carry`: the drive's carry minus
    /// `--lateral-weight` times its lateral deviation (m), with impact and flight inside the
    /// optimisation.
    #[arg(long, value_enum, default_value_t = GoalName::Clubhead)]
    objective: GoalName,
    /// Metres of carry one metre off line is worth, for `--objective carry` (0 to 20: above,
    /// a miss-hit that leaves the ball near the tee scores better than drives off line).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    lateral_weight: f64,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum GoalName {
    Clubhead,
    Carry,
}

impl GoalArgs {
    fn goal(&self) -> Result<Goal, Failure> {
        if !(0.0..=MAX_LATERAL_WEIGHT).contains(&self.lateral_weight) {
            return Err(Failure::Input(format!(
                "--lateral-weight must lie within [0, {MAX_LATERAL_WEIGHT}] (above, a miss-hit \
                 that leaves the ball near the tee beats every drive off line), got {:?}",
                self.lateral_weight
            )));
        }
        Ok(match self.objective {
            GoalName::Clubhead => Goal::Clubhead,
            GoalName::Carry => Goal::Carry { lateral_weight: self.lateral_weight },
        })
    }
}

/// How hard each Nelder–Mead search works: fminsearch's stopping tests and the restarts.
#[derive(clap::Args)]
struct SearchArgs {
    /// Nelder–Mead restarts from the best point after the first run: the first always, each
    /// further one only while the previous restart improved the best value by more than
    /// `--tol-fun`; 0 is plain fminsearch. Fewer are faster and may stop at a lower optimum.
    #[arg(long, default_value_t = NelderMeadOptions::default().max_restarts, allow_hyphen_values = true)]
    restarts: usize,
    /// fminsearch's TolX: a run stops once every vertex is within this of the best one, in
    /// every timing (s), and the values are within `--tol-fun`.
    #[arg(long, default_value_t = NelderMeadOptions::default().tol_x, allow_hyphen_values = true)]
    tol_x_s: f64,
    /// fminsearch's TolFun, in the objective's unit (m/s for `clubhead`, m for `carry`, which
    /// `design` always optimises).
    #[arg(long, default_value_t = NelderMeadOptions::default().tol_fun, allow_hyphen_values = true)]
    tol_fun: f64,
}

impl SearchArgs {
    fn options(&self) -> Result<NelderMeadOptions, Failure> {
        for (name, value) in [("tol-x-s", self.tol_x_s), ("tol-fun", self.tol_fun)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(Failure::Input(format!("--{name} must be positive and finite")));
            }
        }
        Ok(NelderMeadOptions {
            tol_x: self.tol_x_s,
            tol_fun: self.tol_fun,
            max_restarts: self.restarts,
            ..NelderMeadOptions::default()
        })
    }
}

/// Options shared by `simulate` and `optimize`.
#[derive(clap::Args)]
struct Common {
    /// Which simulator: green, orange, red, blue (flexible shafts) or rigid.
    #[arg(long, default_value = "blue")]
    shaft: String,
    /// Model file (default: the workspace's model-spec/models/golfer.json).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Also write `results.json`, `<shaft>_timeseries.csv` and the plots (`<shaft>_swing`,
    /// `torques`, `trajectory`, each PNG and SVG) into this directory, as `compare` does.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// A failure, with the exit code it maps to.
enum Failure {
    /// Bad input: exit code 2.
    Input(String),
    /// The run failed: exit code 1.
    Run(String),
}

fn main() -> ExitCode {
    output::clean_up_on_interrupt();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version (and the help shown for a bare `swingsim`) print as clap has them.
        Err(e)
            if !e.use_stderr()
                || e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand =>
        {
            e.exit()
        }
        Err(e) => {
            eprintln!("error: {}", visible(&usage_error(&e)));
            return ExitCode::from(2);
        }
    };
    let (message, code) = match run(cli.command) {
        Ok(()) => return ExitCode::SUCCESS,
        Err(Failure::Input(m)) => (m, 2),
        Err(Failure::Run(m)) => (m, 1),
    };
    eprintln!("error: {}", visible(&message));
    ExitCode::from(code)
}

/// The message with control characters escaped (a newline in a file name or a model's name
/// would break the one-line report).
fn visible(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    for c in message.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// A command-line usage error as one line, like every other error: clap's message and tips
/// without the usage synopsis and the pointer to `--help` that it appends.
fn usage_error(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let kept: Vec<&str> = text
        .split("\n\n")
        .take_while(|p| !p.starts_with("Usage:") && !p.starts_with("For more information"))
        .collect();
    one_line(kept.join("; ").trim_start_matches("error:"))
}

fn finite(name: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Failure::Input(format!("--{name} must be a finite number")))
    }
}

const RPM: f64 = std::f64::consts::PI / 30.0;

/// Fastest clubhead for `swingsim ball` (m/s): long drivers swing at about 67 m/s (150 mph),
/// and a head at 100 m/s would launch the ball near the flight's Mach 0.5 limit.
const MAX_CLUBHEAD_SPEED_M_S: f64 = 100.0;

/// Slowest speed for `ball` and `flight` (m/s): below, a ball hardly leaves the face (a long
/// putt starts at about 2 m/s) and its spin ratio has no meaning.
const MIN_SPEED_M_S: f64 = 0.1;

/// A speed flag within [`MIN_SPEED_M_S`, `max`]; `why` says why not faster.
fn speed_within(name: &str, value: f64, max: f64, why: &str) -> Result<f64, Failure> {
    if (MIN_SPEED_M_S..=max).contains(&finite(name, value)?) {
        Ok(value)
    } else {
        Err(Failure::Input(format!(
            "--{name} must lie within [{MIN_SPEED_M_S}, {max}] m/s (above: {why}), got {value:?}"
        )))
    }
}

/// An angle flag (degrees) within a quarter turn of the target line, in radians: beyond it
/// the face or the ball looks backwards. Checked here so that the message names the flag and
/// its unit.
fn angle(name: &str, value: f64) -> Result<f64, Failure> {
    if finite(name, value)?.abs() < 90.0 {
        Ok(value.to_radians())
    } else {
        Err(Failure::Input(format!("--{name} must be strictly between -90 and 90 (degrees)")))
    }
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Ball {
            speed_mps,
            loft_deg,
            attack_deg,
            face_deg,
            path_deg,
            contact_toe_m,
            contact_up_m,
            bulge_m,
            roll_m,
            model: model_arg,
            json,
        } => {
            speed_within(
                "speed-mps",
                speed_mps,
                MAX_CLUBHEAD_SPEED_M_S,
                "faster than any golfer swings",
            )?;
            // Half the largest head the rules allow: beyond, the ball misses the face.
            let on_face = |name: &str, value: f64, max: f64| {
                if finite(name, value)?.abs() <= max {
                    Ok(value)
                } else {
                    Err(Failure::Input(format!(
                        "--{name} must lie within ±{max} m, half the rules' largest clubhead"
                    )))
                }
            };
            let conditions = ClubheadConditions {
                speed_m_s: speed_mps,
                dynamic_loft_rad: angle("loft-deg", loft_deg)?,
                attack_angle_rad: angle("attack-deg", attack_deg)?,
                face_angle_rad: angle("face-deg", face_deg)?,
                path_angle_rad: angle("path-deg", path_deg)?,
                contact_toe_m: on_face("contact-toe-m", contact_toe_m, MAX_CONTACT_TOE_M)?,
                contact_up_m: on_face("contact-up-m", contact_up_m, MAX_CONTACT_UP_M)?,
            };
            let radius = |name: &str, value: Option<f64>| match value {
                Some(r) if finite(name, r)? < MIN_FACE_RADIUS_M => Err(Failure::Input(format!(
                    "--{name} must be at least {MIN_FACE_RADIUS_M} m (drivers' faces curve with \
                     0.2-0.4 m)"
                ))),
                _ => Ok(value),
            };
            let model = flight_model(model_arg.as_deref())?;
            let head = striking_head(&model, &model_path(model_arg.as_deref()))?;
            let geometry = ClubheadGeometry {
                bulge_radius_m: radius("bulge-m", bulge_m)?,
                roll_radius_m: radius("roll-m", roll_m)?,
                ..head
            };
            let club = ClubheadAtImpact::from_conditions(&conditions, &geometry)
                .map_err(|e| Failure::Input(e.to_string()))?;
            let setup = BallSetup::of(&model);
            // Every input of the strike is the command line's or the model file's.
            let launch = solve_impact(&club, &setup.properties, &setup.impact)
                .map_err(|e| Failure::Input(format!("impact: {e}")))?;
            let flight = fly(&launch.ball_velocity_m_s, &launch.ball_spin_rad_s, &setup)?;
            report(launch_fields(&launch), &flight, json);
        }
        Command::Flight {
            ball_speed_mps,
            launch_deg,
            direction_deg,
            backspin_rpm,
            sidespin_rpm,
            model,
            json,
        } => {
            speed_within(
                "ball-speed-mps",
                ball_speed_mps,
                MAX_LAUNCH_SPEED_M_S,
                "Mach 0.5: the coefficient models are incompressible",
            )?;
            let elevation = angle("launch-deg", launch_deg)?;
            let direction = angle("direction-deg", direction_deg)?;
            let back = finite("backspin-rpm", backspin_rpm)? * RPM;
            let side = finite("sidespin-rpm", sidespin_rpm)? * RPM;
            // Direction positive toward −Y; backspin about ĥ × Z, sidespin −ω_z (curves right).
            let h = Vector3::new(direction.cos(), -direction.sin(), 0.0);
            let velocity = ball_speed_mps * (elevation.cos() * h + elevation.sin() * Vector3::z());
            let spin = back * h.cross(&Vector3::z()) - side * Vector3::z();
            let flight = fly(&velocity, &spin, &BallSetup::of(&flight_model(model.as_deref())?))?;
            let fields = vec![
                ("ball_speed_mps", ball_speed_mps),
                ("launch_angle_deg", launch_deg),
                ("launch_direction_deg", direction_deg),
                ("backspin_rpm", backspin_rpm),
                ("sidespin_rpm", sidespin_rpm),
            ];
            report(fields, &flight, json);
        }
        Command::Simulate { timings, common } => {
            let shaft = parse_shaft(&common.shaft)?;
            let model = swing_model(common.model.as_deref())?;
            let timings = read_timings(&timings, &model)?;
            let output = common.out.as_deref().map(Output::prepare).transpose()?;
            let [run] = execute(&[shaft], &model, Job::Simulate(timings), common.json)?;
            if let Some(output) = output {
                write_results(output, std::slice::from_ref(&run))?;
            }
            print_swing(&run, common.json);
        }
        Command::Optimize { start, save, goal, search, common } => {
            let save = save.as_deref().map(writable_file).transpose()?;
            if let (Some(file), Some(dir)) = (&save, &common.out) {
                // The run's files would overwrite it, or it one of them (or the directory it).
                let (file, dir) = (absolute(file), absolute(dir));
                if file.parent() == Some(dir.as_path()) || file == dir {
                    return Err(Failure::Input(format!(
                        "--save {} must not be inside --out {}, which the run writes",
                        file.display(),
                        dir.display()
                    )));
                }
            }
            let shaft = parse_shaft(&common.shaft)?;
            let model = swing_model(common.model.as_deref())?;
            let start = match start {
                Some(path) => read_timings(&path, &model)?,
                None => default_start(&model, "give `--start FILE`")?,
            };
            let job = Job::Optimise { start, options: search.options()?, goal: goal.goal()? };
            let output = common.out.as_deref().map(Output::prepare).transpose()?;
            let [run] = execute(&[shaft], &model, job, common.json)?;
            let text = json!({ "timings": run.report.get("timings") }).to_string() + "\n";
            let saved = save.map(|path| StagedFile::write(&path, &text)).transpose()?;
            if let Some(output) = output {
                write_results(output, std::slice::from_ref(&run))?;
            }
            // Last: a run whose directory fails leaves no timings either.
            if let Some(saved) = saved {
                saved.commit()?;
            }
            print_swing(&run, common.json);
        }
        Command::Design { strength, timings, lateral_weight, name, search, model, out, json } => {
            let goal = GoalArgs { objective: GoalName::Carry, lateral_weight }.goal()?;
            let options = search.options()?;
            // A file name on every system, and echoed on one line.
            let well_formed = name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
            if name.is_empty() || name.len() > 100 || !well_formed {
                return Err(Failure::Input(format!(
                    "--name {name:?} must be 1 to 100 letters, digits and underscores"
                )));
            }
            // The report is design.json next to the shaft file, and `Design.json` is the same
            // file on macOS and Windows.
            if name.eq_ignore_ascii_case("design") {
                return Err(Failure::Input(format!(
                    "--name `{name}` is taken by the report design.json"
                )));
            }
            let model = swing_model(model.as_deref())?;
            let golfer = runtime::fit::with_strength(&model, strength)
                .map_err(|e| Failure::Input(e.to_string()))?;
            let timings = match timings {
                Some(path) => Some(read_timings(&path, &model)?),
                None => default_start(&model, "give `--timings FILE`").map(|_| None)?,
            };
            design_shaft(&golfer, timings, goal, &options, &name, &out, json)?;
        }
        Command::Fit { strength, study: StudyArgs { shaft, model, out, json, goal, search } } => {
            let shafts = parse_shafts(&shaft)?;
            let model = swing_model(model.as_deref())?;
            default_start(&model, "optimise it with `optimize --start FILE`")?;
            fit(&strength, &shafts, &model, goal.goal()?, search.options()?, &out, json)?;
        }
        Command::Compare { study: StudyArgs { shaft, model, out, json, goal, search } } => {
            let shafts = parse_shafts(&shaft)?;
            let model = swing_model(model.as_deref())?;
            let job = Job::Optimise {
                start: default_start(&model, "optimise it with `optimize --start FILE`")?,
                options: search.options()?,
                goal: goal.goal()?,
            };
            let output = Output::prepare(&out)?;
            let clock = Instant::now();
            let runs = execute_all(&shafts, &model, job, json)?;
            let wall = clock.elapsed();
            let results = write_results(output, &runs)?;
            if json {
                for r in &results {
                    say!("{r}");
                }
            } else {
                print_table(&runs);
                print_timings(&runs, wall);
            }
        }
    }
    Ok(())
}

fn fly(v: &Vector3<f64>, w: &Vector3<f64>, setup: &BallSetup) -> Result<Flight, Failure> {
    simulate_flight(v, w, &setup.properties, &setup.flight).map_err(|e| match e {
        // The model's parameters are validated when it is read: what remains is the launch.
        FlightError::InvalidParameter { .. } => Failure::Input(format!("flight: {e}")),
        _ => Failure::Run(format!("flight: {e}")),
    })
}

fn launch_fields(l: &Launch) -> Vec<(&'static str, f64)> {
    vec![
        ("ball_speed_mps", l.ball_speed_m_s),
        ("launch_angle_deg", l.launch_angle_rad.to_degrees()),
        ("launch_direction_deg", l.launch_direction_rad.to_degrees()),
        ("backspin_rpm", l.backspin_rad_s / RPM),
        ("sidespin_rpm", l.sidespin_rad_s / RPM),
    ]
}

fn report(mut fields: Vec<(&'static str, f64)>, f: &Flight, json: bool) {
    fields.extend([
        ("carry_m", f.carry_m),
        ("lateral_m", f.lateral_m),
        ("apex_m", f.apex_m),
        ("landing_angle_deg", f.landing_angle_rad.to_degrees()),
        ("flight_time_s", f.flight_time_s),
    ]);
    if json {
        let object: serde_json::Map<String, Value> =
            fields.iter().map(|(k, v)| (k.to_string(), json!(v))).collect();
        say!("{}", Value::Object(object));
    } else {
        for (k, v) in fields {
            say!("{k:<22} {v:>10.3}");
        }
    }
}

fn parse_shaft(name: &str) -> Result<Simulator, Failure> {
    Simulator::from_name(name).map_err(|e| Failure::Input(e.to_string()))
}

/// The model file: the one given, else the workspace's golfer (named relative to the current
/// directory when that is the workspace, as in the README's commands). A `model-spec` in some
/// other current directory is not the workspace's and is not read.
fn model_path(path: Option<&Path>) -> PathBuf {
    const RELATIVE: &str = "model-spec/models/golfer.json";
    if let Some(p) = path {
        return p.to_owned();
    }
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let here = std::env::current_dir().and_then(|d| d.canonicalize());
    match (here, workspace.canonicalize()) {
        (Ok(here), Ok(root)) if here == root => PathBuf::from(RELATIVE),
        _ => workspace.join(RELATIVE),
    }
}

fn load_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    model_spec::load_model(&model_path(path)).map_err(|e| Failure::Input(one_line(&e.to_string())))
}

/// A model to fly a ball in: its gravity must pull down, or the ball never comes back to the
/// ground (the model file allows none, for the test bodies).
fn flight_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    let model = load_model(path)?;
    if model.gravity[2] < 0.0 {
        Ok(model)
    } else {
        Err(Failure::Input(format!(
            "{}: $.gravity_mps2: a ball's flight needs gravity with a downward (negative Z) \
             component, got {:?}",
            model_path(path).display(),
            model.gravity
        )))
    }
}

/// The model's clubhead (mass, principal inertia, CG depth behind the face centre) for a
/// strike, or the paper's 200 g head if the model has no club. The model file allows the
/// massless, depthless heads of its test bodies; a strike needs a head.
fn striking_head(model: &model_spec::Model, file: &Path) -> Result<ClubheadGeometry, Failure> {
    let Some(club) = &model.club else { return Ok(ClubheadGeometry::default()) };
    let head = &club.clubhead;
    // Drivers weigh about 0.2 kg and putters 0.35; the rules cap a driver's largest moment at
    // 5.9e-4 kg·m²; a driver's CG lies 20–40 mm behind its face. Each range is wider by far.
    let path = "$.club.clubhead";
    let what = "a striking clubhead's";
    let check = |field: String, value: f64, range: (f64, f64), unit: &str| {
        model_spec::within(file, &format!("{path}.{field}"), value, range, unit, what)
            .map_err(|e| Failure::Input(e.to_string()))
    };
    check("mass_kg".into(), head.mass, (0.05, 1.0), "kg")?;
    check("face_centre_depth_m".into(), head.face_centre_depth, (0.005, 0.1), "m")?;
    for (k, moment) in head.principal_inertia.iter().enumerate() {
        check(format!("principal_inertia_kgm2[{k}]"), *moment, (1e-5, 1e-2), "kg·m²")?;
    }
    Ok(ClubheadGeometry {
        mass_kg: head.mass,
        principal_inertia_kg_m2: Vector3::from(head.principal_inertia),
        cg_depth_m: head.face_centre_depth,
        ..ClubheadGeometry::default()
    })
}

/// A model to swing: gravity for the ball's flight, a club, an objective (the time limit and
/// the impact's bands) and torque generators to drive it, and no prescribed motions (a
/// passive model is valid for `ball` and `flight`, a driven one for the spin-up benchmark,
/// but neither has a swing to time).
fn swing_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    // Every swing ends in a ball's flight.
    let model = flight_model(path)?;
    let refuse = |json_path: &str, why: &str| {
        Failure::Input(format!("{}: {json_path}: {why}", model_path(path).display()))
    };
    if model.club.is_none() {
        return Err(refuse("$.club", "the model has no club to swing"));
    }
    if model.objective.is_none() {
        return Err(refuse(
            "$.objective",
            "the model has no objective, which holds the swing's time limit and its bands",
        ));
    }
    if model.torque_generators.is_empty() {
        return Err(refuse(
            "$.torque_generators",
            "the model has no torque generators, so there is no swing to time",
        ));
    }
    if !model.drives.is_empty() {
        return Err(refuse(
            "$.drives",
            "a swing moves its joints by torque generators only; prescribed motions are for \
             the spin-up benchmark",
        ));
    }
    Ok(model)
}

/// The default start's timings, which are for the reference golfer's four generators;
/// `remedy` says how to give others.
fn default_start(model: &model_spec::Model, remedy: &str) -> Result<Vec<f64>, Failure> {
    let generators = model.torque_generators.len();
    if 2 * generators == DEFAULT_START.len() {
        Ok(DEFAULT_START.to_vec())
    } else {
        Err(Failure::Input(format!(
            "the default start times the reference golfer's {} torque generators and the model \
             has {generators}: {remedy} (two timings per generator)",
            DEFAULT_START.len() / 2
        )))
    }
}

fn one_line(message: &str) -> String {
    message.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// An object holding timings among other fields, as `optimize --save` and `--json` write them.
#[derive(serde::Deserialize)]
struct TimingsRecord {
    timings: Option<Value>,
}

/// Timings from a JSON file: `[…8 numbers…]` or `{"timings": […]}`, checked against the model's
/// generators (two per generator, `0 ≤ t_on ≤ t_off`) here so that the error names the file.
fn read_timings(path: &Path, model: &model_spec::Model) -> Result<Vec<f64>, Failure> {
    let bad = |m: String| Failure::Input(format!("{}: {m}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    // A byte-order mark is accepted, as in model files.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let value: Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    let (list, at) = match value {
        // Read again as a record so that a second `timings` is refused, not silently taken.
        Value::Object(_) => (
            serde_json::from_str::<TimingsRecord>(text)
                .map_err(|e| bad(e.to_string()))?
                .timings
                .unwrap_or(Value::Null),
            "$.timings",
        ),
        other => (other, "$"),
    };
    let array = list.as_array().ok_or_else(|| {
        bad(format!("{at}: expected an array of numbers or an object with `timings`"))
    })?;
    let numbers = array
        .iter()
        .enumerate()
        .map(|(i, v)| v.as_f64().ok_or_else(|| bad(format!("{at}[{i}]: {v} is not a number"))))
        .collect::<Result<Vec<f64>, _>>()?;
    MuscleSet::new(&model.torque_generators)
        .timings(&numbers)
        .map_err(|e| bad(format!("{at}: {e}")))?;
    Ok(numbers)
}

/// A swing reported: named fields in reporting order (JSON objects sort them by name) and the
/// time series as CSV.
struct SwingReport {
    fields: Vec<(&'static str, Value)>,
    csv: String,
}

impl SwingReport {
    fn get(&self, key: &str) -> Option<&Value> {
        self.fields.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    fn to_json(&self) -> Value {
        Value::Object(self.fields.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
    }
}

/// One shaft's run: the outcome, its report and the wall time.
struct Run {
    outcome: Outcome,
    report: SwingReport,
    wall_time: Duration,
}

/// Sampling interval of the recorded trajectory (s): 1 ms resolves a 0.25 s swing in 250
/// samples, fine enough for plots of angles, rates and torques.
const SAMPLE_INTERVAL: f64 = 1e-3;

/// Runs `job` on every shaft, in parallel, with a progress bar per shaft on stderr (hidden when
/// stderr is not a terminal or the output is JSON). The first failure, in the order of
/// `shafts`, is the error; the others' results are dropped with it.
fn execute<const K: usize>(
    shafts: &[Simulator; K],
    model: &model_spec::Model,
    job: Job,
    json: bool,
) -> Result<[Run; K], Failure> {
    let runs = execute_all(shafts, model, job, json)?;
    Ok(runs.try_into().unwrap_or_else(|_| unreachable!("one run per shaft")))
}

fn execute_all(
    shafts: &[Simulator],
    model: &model_spec::Model,
    job: Job,
    json: bool,
) -> Result<Vec<Run>, Failure> {
    if let Job::Optimise { start, .. } = &job {
        let n = 2 * model.torque_generators.len();
        if start.len() != n {
            return Err(Failure::Input(format!(
                "expected {n} starting timings, got {}",
                start.len()
            )));
        }
    }
    let bars = MultiProgress::with_draw_target(if json || !std::io::stderr().is_terminal() {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    });
    let style =
        ProgressStyle::with_template("{spinner} {prefix:>7} {pos:>5} swings  {elapsed:>4}  {msg}")
            .expect("a valid progress template");
    let optimising = matches!(job, Job::Optimise { .. });
    let unit = match job {
        Job::Optimise { goal: Goal::Carry { .. }, .. } => "m (carry score)",
        _ => "m/s (M)",
    };
    let shaft_bars: Vec<ProgressBar> = shafts
        .iter()
        .map(|s| {
            let bar = bars.add(ProgressBar::new_spinner());
            bar.set_style(style.clone());
            bar.set_prefix(s.name());
            bar
        })
        .collect();
    let progress = |shaft: Simulator, p: &Progress| {
        if let Some(i) = shafts.iter().position(|s| *s == shaft) {
            let bar = &shaft_bars[i];
            bar.set_position(p.evaluations as u64);
            if p.best_value.is_finite() {
                bar.set_message(format!("best {:.3} {unit}", p.best_value));
            } else if optimising {
                bar.set_message("no feasible swing yet");
            }
        }
    };
    let runs = run_simulators(shafts, model, &job, Some(SAMPLE_INTERVAL), &progress);
    for bar in &shaft_bars {
        bar.finish_and_clear();
    }
    runs.into_iter()
        .map(|run| {
            let outcome = run.result.map_err(|e| {
                let failure = study_failure(e);
                match failure {
                    Failure::Input(m) => Failure::Input(format!("{}: {m}", run.simulator.name())),
                    Failure::Run(m) => Failure::Run(format!("{}: {m}", run.simulator.name())),
                }
            })?;
            let report = report_of(&outcome);
            Ok(Run { outcome, report, wall_time: run.wall_time })
        })
        .collect()
}

fn report_of(o: &Outcome) -> SwingReport {
    let m = &o.metrics;
    let mut fields = Vec::new();
    let mut put = |k: &'static str, v: Value| fields.push((k, v));
    put("shaft", json!(o.simulator.name()));
    put("impact_time_s", json!(o.impact_time));
    put("clubhead_speed_mps", json!(m.speed));
    put("attack_angle_deg", json!(m.attack_angle.to_degrees()));
    put("path_angle_deg", json!(m.path_angle.to_degrees()));
    put("face_angle_deg", json!(m.face_angle.to_degrees()));
    put("dynamic_loft_deg", json!(m.dynamic_loft.to_degrees()));
    put("face_offset_y_m", json!(m.face_offset_y));
    put("face_offset_z_m", json!(m.face_offset_z));
    put("face_offset_m", json!(m.face_offset()));
    put("max_tip_deflection_m", json!(o.objective.max_tip_deflection));
    put("initial_tip_deflection_m", json!(o.initial_tip_deflection_m));
    put("feasible", json!(o.objective.feasible));
    put("objective", json!(o.objective.value));
    put("goal", json!(o.goal.name()));
    put("score", json!(o.score));
    put("timings", json!(o.timings));
    let rhs = o.optimisation.map_or(o.stats.rhs_evaluations, |s| s.rhs_evaluations);
    put("rhs_evaluations", json!(rhs));
    put("swing_rhs_evaluations", json!(o.stats.rhs_evaluations));
    put("swing_steps", json!(o.stats.accepted_steps + o.stats.rejected_steps));
    if let Some(s) = &o.optimisation {
        put("objective_evaluations", json!(s.evaluations));
        put("feasibility_evaluations", json!(s.feasibility_evaluations));
        put("restarts", json!(s.restarts));
    }
    for (k, v) in launch_fields(&o.ball.launch) {
        put(k, json!(v));
    }
    put("carry_m", json!(o.ball.flight.carry_m));
    put("lateral_m", json!(o.ball.flight.lateral_m));
    put("apex_m", json!(o.ball.flight.apex_m));
    put("landing_angle_deg", json!(o.ball.flight.landing_angle_rad.to_degrees()));
    put("flight_time_s", json!(o.ball.flight.flight_time_s));
    SwingReport { fields, csv: timeseries_csv(o) }
}

/// Units of a coordinate, its rate and its generalized force in column names. The generator
/// names the shaft's coordinates `shaft_{stretch,twist,bend_toe,bend_face}_k`: stretch and
/// bending are displacements of the tip section (m, m/s, N), twist and the joints angles
/// (rad, rad/s, N·m).
fn coordinate_units(name: &str) -> [&'static str; 3] {
    if name.starts_with("shaft_stretch_") || name.starts_with("shaft_bend_") {
        ["m", "mps", "n"]
    } else {
        ["rad", "radps", "nm"]
    }
}

/// The recorded trajectory as CSV: time, coordinates, rates, generator torques, the clubhead's
/// speed and face-centre position, and the shaft tip deflection.
fn timeseries_csv(o: &Outcome) -> String {
    let mut csv = String::from("t_s");
    for (k, prefix) in ["q", "u", "tau"].into_iter().enumerate() {
        for name in &o.coordinates {
            let unit = coordinate_units(name)[k];
            write!(csv, ",{prefix}_{name}_{unit}").expect("writing to a String cannot fail");
        }
    }
    csv.push_str(",clubhead_speed_mps,face_x_m,face_y_m,face_z_m,tip_deflection_m\n");
    let Some(t) = &o.series else { return csv };
    for i in 0..t.times.len() {
        let head = &t.clubhead[i];
        let speed = head.com_velocity.iter().map(|x| x * x).sum::<f64>().sqrt();
        let row = std::iter::once(t.times[i])
            .chain(t.q[i].iter().copied())
            .chain(t.u[i].iter().copied())
            .chain(t.torques[i].iter().copied())
            .chain([speed])
            .chain(head.face_centre)
            .chain([t.tip_deflection[i]]);
        let cells: Vec<String> = row.map(|x| x.to_string()).collect();
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    csv
}

fn swing_failure(e: SwingError) -> Failure {
    match e {
        SwingError::Timing(_) | SwingError::InvalidSetting { .. } => Failure::Input(e.to_string()),
        SwingError::MissingObjective { .. }
        | SwingError::DimensionMismatch { .. }
        | SwingError::StaleSimulator { .. } => Failure::Input(e.to_string()),
        SwingError::NoImpact { .. } | SwingError::Integration(_) | SwingError::Equilibrium(_) => {
            Failure::Run(format!("swing: {e}"))
        }
    }
}

/// The shafts named on the command line, in order and without repeats; the four flexible
/// shafts when none is named.
fn parse_shafts(names: &[String]) -> Result<Vec<Simulator>, Failure> {
    if names.is_empty() {
        return Ok(Simulator::FLEXIBLE.to_vec());
    }
    let mut list = Vec::new();
    for name in names {
        let s = parse_shaft(name)?;
        if !list.contains(&s) {
            list.push(s);
        }
    }
    Ok(list)
}

/// `swingsim design`: the timings (given, or optimised for `goal` on the model's shaft), then
/// the shaft's profile for them.
fn design_shaft(
    golfer: &model_spec::Model,
    timings: Option<Vec<f64>>,
    goal: Goal,
    options: &NelderMeadOptions,
    name: &str,
    out: &Path,
    json: bool,
) -> Result<(), Failure> {
    use runtime::design::{DesignError, design, parametric_study};
    let design_failure = |e: DesignError| match e {
        DesignError::Study(e) => study_failure(e),
        other => Failure::Run(other.to_string()),
    };
    let base =
        &golfer.club.as_ref().ok_or_else(|| Failure::Input("model has no club".into()))?.shaft;
    let length = generated::models::golfer_parametric::LENGTH;
    let properties = runtime::design::shaft_properties(base);
    if generated::models::golfer_parametric::Simulator::new(&properties).is_none() {
        return Err(Failure::Input(format!(
            "{}: $.club.shaft.file: shaft `{}` is {} m long; designs are flown by the \
             parametric simulator, which was generated for {length} m",
            golfer.file.display(),
            base.name,
            base.length
        )));
    }
    if name == base.name {
        return Err(Failure::Input(format!(
            "--name `{name}` is the model's shaft's: give the design a name of its own"
        )));
    }
    let output = Output::prepare(out)?;
    let timings = match timings {
        Some(t) => t,
        None => {
            let study = parametric_study(golfer, base).map_err(design_failure)?.with_goal(goal);
            let bar = if json || !std::io::stderr().is_terminal() {
                ProgressBar::hidden()
            } else {
                ProgressBar::new_spinner()
            };
            bar.set_message("optimising the timings on the base shaft");
            let optimised = study
                .optimise_with_progress(&DEFAULT_START, options, None, &mut |p| {
                    bar.set_position(p.evaluations as u64)
                })
                .map_err(study_failure)?;
            bar.finish_and_clear();
            optimised.minimum.x
        }
    };
    let d = design(golfer, &timings, goal, options, name).map_err(design_failure)?;
    let shaft_text = serde_json::to_string_pretty(&d.file).expect("a shaft file serialises") + "\n";
    output.write(&format!("{name}.json"), &shaft_text)?;
    let row = |label: &str, e: &runtime::design::ParametricEvaluation, changes: [f64; 3]| {
        let ball = e.ball.as_ref();
        json!({
            "shaft": label,
            "butt_change": changes[0],
            "mid_change": changes[1],
            "tip_change": changes[2],
            "clubhead_speed_mps": e.metrics.speed,
            "carry_m": ball.map(|b| b.flight.carry_m),
            "lateral_m": ball.map(|b| b.flight.lateral_m),
            "score": e.score,
            "max_tip_deflection_m": e.objective.max_tip_deflection,
            "feasible": e.objective.feasible,
        })
    };
    let p = d.profile;
    let report = json!({
        "timings": timings,
        "evaluations": d.minimum.evaluations,
        "base": row(&base.name, &d.base, [0.0; 3]),
        "designed": row(name, &d.designed, [p.butt, p.mid, p.tip]),
    });
    output.write(
        "design.json",
        &(serde_json::to_string_pretty(&report).expect("JSON values serialise") + "\n"),
    )?;
    let designed = runtime::design::validated(&d.file).map_err(|e| Failure::Run(e.to_string()))?;
    let ei = |s: &model_spec::Shaft| -> Vec<(f64, f64)> {
        (0..=100)
            .map(|i| {
                let xi = i as f64 / 100.0;
                (xi, s.youngs_modulus.eval(xi) * s.second_moment.eval(xi))
            })
            .collect()
    };
    let (before, after) = (ei(base), ei(&designed));
    runtime::plot::write_curves(
        output.staging(),
        "design",
        "Bending stiffness along the shaft",
        "xi = x/L from the hands",
        "EI (N m^2)",
        &[(base.name.as_str(), &before), (name, &after)],
    )
    .map_err(|e| Failure::Run(format!("plots: {e}")))?;
    let shaft_file = output.target(&format!("{name}.json"));
    output.commit()?;
    if json {
        say!("{report}");
        return Ok(());
    }
    say!(
        "{:<10} {:>7} {:>7} {:>7} {:>10} {:>9} {:>10} {:>9} {:>10}",
        "shaft",
        "butt %",
        "mid %",
        "tip %",
        "speed m/s",
        "carry m",
        "lateral m",
        "score m",
        "tip max m"
    );
    for key in ["base", "designed"] {
        let r = &report[key];
        let f = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
        say!(
            "{:<10} {:>7.1} {:>7.1} {:>7.1} {:>10.2} {:>9.1} {:>10.2} {:>9.1} {:>10.3}",
            r["shaft"].as_str().unwrap_or(""),
            100.0 * f("butt_change"),
            100.0 * f("mid_change"),
            100.0 * f("tip_change"),
            f("clubhead_speed_mps"),
            f("carry_m"),
            f("lateral_m"),
            f("score"),
            f("max_tip_deflection_m"),
        );
    }
    say!("shaft file: {}", shaft_file.display());
    Ok(())
}

/// `swingsim fit`: every shaft optimised for every golfer strength, in the order given.
fn fit(
    strengths: &[f64],
    shafts: &[Simulator],
    model: &model_spec::Model,
    goal: Goal,
    options: NelderMeadOptions,
    out: &Path,
    json: bool,
) -> Result<(), Failure> {
    let golfers = strengths
        .iter()
        .map(|&s| runtime::fit::with_strength(model, s).map_err(|e| Failure::Input(e.to_string())))
        .collect::<Result<Vec<_>, _>>()?;
    let output = Output::prepare(out)?;
    let job = Job::Optimise { start: DEFAULT_START.to_vec(), options, goal };
    let mut results = Vec::new();
    for (golfer, &strength) in golfers.iter().zip(strengths) {
        let runs = execute_all(shafts, golfer, job.clone(), json).map_err(|f| match f {
            Failure::Input(m) => Failure::Input(format!("strength {strength}: {m}")),
            Failure::Run(m) => Failure::Run(format!("strength {strength}: {m}")),
        })?;
        results.push((strength, runs));
    }
    let report: Vec<Value> = results
        .iter()
        .map(|(strength, runs)| {
            let best = runtime::fit::best_shaft(runs.iter().map(|r| &r.outcome));
            json!({
                "strength": strength,
                "best_shaft": best.map(Simulator::name),
                "shafts": runs.iter().map(|r| r.report.to_json()).collect::<Vec<_>>(),
            })
        })
        .collect();
    output.write(
        "fit.json",
        &(serde_json::to_string_pretty(&report).expect("JSON values serialise")
            + "
"),
    )?;
    let golfers: Vec<(f64, Vec<&Outcome>)> =
        results.iter().map(|(s, runs)| (*s, runs.iter().map(|r| &r.outcome).collect())).collect();
    let score_label = match goal {
        Goal::Clubhead => "M (m/s)",
        Goal::Carry { .. } => "carry score (m)",
    };
    runtime::plot::write_fit_plot(&golfers, score_label, output.staging())
        .map_err(|e| Failure::Run(format!("plots: {e}")))?;
    output.commit()?;
    if json {
        for r in &report {
            say!("{r}");
        }
        return Ok(());
    }
    say!(
        "{:<9} {:<8} {:>10} {:>10} {:>10} {:>10} {:>9}",
        "strength",
        "shaft",
        "speed m/s",
        "score",
        "carry m",
        "lateral m",
        "feasible"
    );
    for ((strength, runs), r) in results.iter().zip(&report) {
        for run in runs {
            let o = &run.outcome;
            let best = r["best_shaft"].as_str() == Some(o.simulator.name());
            say!(
                "{:<9} {:<8} {:>10.2} {:>10.2} {:>10.1} {:>10.2} {:>9}{}",
                strength,
                o.simulator.name(),
                o.metrics.speed,
                o.score,
                o.ball.flight.carry_m,
                o.ball.flight.lateral_m,
                o.objective.feasible,
                if best { "  ← best" } else { "" }
            );
        }
    }
    Ok(())
}

fn study_failure(e: StudyError) -> Failure {
    match e {
        StudyError::Swing(e) => swing_failure(e),
        StudyError::MissingClub { .. }
        | StudyError::MissingObjective { .. }
        | StudyError::InvalidStart { .. } => Failure::Input(e.to_string()),
        StudyError::NoFeasibleSwing { .. } | StudyError::Impact(_) | StudyError::Flight(_) => {
            Failure::Run(e.to_string())
        }
    }
}

/// Writes `results.json`, each shaft's time series and the plots of `runs` into `output` and
/// moves them into place; returns the JSON objects written.
fn write_results(output: Output, runs: &[Run]) -> Result<Vec<Value>, Failure> {
    let results: Vec<Value> = runs.iter().map(|r| r.report.to_json()).collect();
    output.write(
        "results.json",
        &(serde_json::to_string_pretty(&results).expect("JSON values serialise") + "\n"),
    )?;
    for run in runs {
        let name = run.outcome.simulator.name();
        output.write(&format!("{name}_timeseries.csv"), &run.report.csv)?;
    }
    let outcomes: Vec<&Outcome> = runs.iter().map(|r| &r.outcome).collect();
    runtime::plot::write_plots(&outcomes, output.staging())
        .map_err(|e| Failure::Run(format!("plots: {e}")))?;
    output.commit()?;
    Ok(results)
}

fn print_swing(run: &Run, json: bool) {
    if json {
        say!("{}", run.report.to_json());
        return;
    }
    for (k, v) in &run.report.fields {
        match v {
            Value::Number(n) if n.is_f64() => {
                say!("{k:<22} {:>10.3}", n.as_f64().expect("an f64 number"))
            }
            other => say!("{k:<22} {other:>10}"),
        }
    }
}

fn print_table(runs: &[Run]) {
    let columns: [(&str, &str, usize); 15] = [
        ("impact_time_s", "impact s", 3),
        ("clubhead_speed_mps", "speed m/s", 2),
        ("attack_angle_deg", "attack °", 2),
        ("path_angle_deg", "path °", 2),
        ("face_angle_deg", "face °", 2),
        ("dynamic_loft_deg", "loft °", 2),
        ("face_offset_m", "offset m", 3),
        ("max_tip_deflection_m", "tip max m", 3),
        ("initial_tip_deflection_m", "sag0 mm", 1),
        ("objective", "M m/s", 2),
        ("ball_speed_mps", "ball m/s", 2),
        ("launch_angle_deg", "launch °", 2),
        ("backspin_rpm", "spin rpm", 0),
        ("carry_m", "carry m", 1),
        ("lateral_m", "lateral m", 2),
    ];
    let mut header = format!("{:<8}", "shaft");
    for (_, title, _) in columns {
        write!(header, " {title:>10}").expect("writing to a String cannot fail");
    }
    say!("{header}");
    for run in runs {
        let mut line = format!("{:<8}", run.outcome.simulator.name());
        for (key, _, digits) in columns {
            let mut v = run.report.get(key).and_then(Value::as_f64).unwrap_or(f64::NAN);
            if key == "initial_tip_deflection_m" {
                v *= 1e3;
            }
            write!(line, " {v:>10.digits$}").expect("writing to a String cannot fail");
        }
        say!("{line}");
    }
}

/// Work and wall time per shaft, and the whole comparison's wall time (the shafts run in
/// parallel, so it is less than the sum).
fn print_timings(runs: &[Run], wall: Duration) {
    say!();
    say!(
        "{:<8} {:>10} {:>8} {:>12} {:>12} {:>11}",
        "shaft",
        "wall s",
        "swings",
        "RHS total",
        "RHS/swing",
        "ms/swing"
    );
    for run in runs {
        let swings = run.outcome.optimisation.map_or(1, |s| s.evaluations).max(1);
        let rhs = run
            .outcome
            .optimisation
            .map_or(run.outcome.stats.rhs_evaluations, |s| s.rhs_evaluations);
        let wall = run.wall_time.as_secs_f64();
        say!(
            "{:<8} {:>10.1} {:>8} {:>12} {:>12.0} {:>11.2}",
            run.outcome.simulator.name(),
            wall,
            swings,
            rhs,
            rhs as f64 / swings as f64,
            1e3 * wall / swings as f64
        );
    }
    say!(
        "total wall time {:.1} s on {} thread(s)",
        wall.as_secs_f64(),
        rayon::current_num_threads()
    );
}

/// Where a file named on the command line is written: the file itself, or what its symbolic
/// link points to (the link stays). Checked before the run: a missing directory, a directory,
/// a device, a pipe or a dangling link are refused, not replaced by the written file.
fn writable_file(path: &Path) -> Result<PathBuf, Failure> {
    let refuse = |why: &str| Failure::Input(format!("cannot write {}: {why}", path.display()));
    // NAME_MAX on Linux and macOS.
    if path.file_name().is_some_and(|name| name.len() > 255) {
        return Err(refuse("the file name is longer than 255 bytes"));
    }
    if path.symlink_metadata().is_ok() {
        let target = std::fs::canonicalize(path).map_err(|_| refuse("a dangling link"))?;
        return match std::fs::metadata(&target) {
            Ok(m) if m.is_file() => Ok(target),
            Ok(m) if m.is_dir() => Err(refuse("it is a directory")),
            _ => Err(refuse("not a regular file (a device, pipe or socket)")),
        };
    }
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(refuse(&format!("{} is not a directory", dir.display())));
    }
    Ok(path.to_owned())
}

/// `path` with links resolved as far as it exists, for comparing paths given differently.
fn absolute(path: &Path) -> PathBuf {
    if let Ok(resolved) = std::fs::canonicalize(path) {
        return resolved;
    }
    match (path.parent(), path.file_name()) {
        (Some(parent), Some(name)) => {
            let parent = if parent.as_os_str().is_empty() { Path::new(".") } else { parent };
            absolute(parent).join(name)
        }
        _ => std::env::current_dir().unwrap_or_default().join(path),
    }
}
