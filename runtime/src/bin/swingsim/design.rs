//! `swingsim design`: a shaft's bend profile designed for one golfer's carry.

use indicatif::ProgressBar;
use runtime::command::{
    Failure, SAMPLE_INTERVAL, Shaft, default_start, design_failure, read_timings, study_failure,
    swing_model,
};
use runtime::design::{Design, ParametricEvaluation, base_shaft, design, parametric_study};
use runtime::objective::Goal;
use runtime::optimize::{NelderMeadOptions, Optimizer};
use runtime::study::DEFAULT_START;
use serde_json::{Value, json};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use runtime::simulator::{Job, Outcome, Simulator, run_simulator};

use crate::args::{GoalArgs, GoalName, SearchArgs};
use crate::club::ClubArgs;
use crate::output::Output;
use crate::report::write_swing;

/// The flags of `swingsim design`.
#[derive(clap::Args)]
pub struct DesignArgs {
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
    /// The shaft to start the design from (default: the model's).
    #[arg(long)]
    shaft_file: Option<PathBuf>,
    #[command(flatten)]
    club: ClubArgs,
    /// Output directory (created if missing).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Print the result as JSON on stdout instead of the table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: DesignArgs) -> Result<(), Failure> {
    let DesignArgs {
        strength,
        timings,
        lateral_weight,
        name,
        search,
        model,
        shaft_file,
        club,
        out,
        json,
    } = args;
    let goal = GoalArgs { objective: GoalName::Carry, lateral_weight }.goal()?;
    let options = search.nelder_mead()?;
    let optimizer = search.timings_optimizer()?;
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
        return Err(Failure::Input(format!("--name `{name}` is taken by the report design.json")));
    }
    let model = swing_model(model.as_deref())?;
    let change = club.change(&model)?;
    let model = match (shaft_file, model.club.as_ref()) {
        (None, _) if change.is_empty() => model,
        (file, Some(c)) => {
            let shaft = file.unwrap_or_else(|| c.shaft_file.clone());
            Shaft::Club { shaft, change }.model(&model)?
        }
        (_, None) => unreachable!("a swing model has a club"),
    };
    let golfer =
        runtime::fit::with_strength(&model, strength).map_err(|e| Failure::Input(e.to_string()))?;
    let timings = match timings {
        Some(path) => Some(read_timings(&path, &model)?),
        None => default_start(&model, "give `--timings FILE`").map(|_| None)?,
    };
    let searches = Searches { profile: options, timings: optimizer };
    design_shaft(&golfer, timings, goal, &searches, &name, &out, json)?;
    Ok(())
}

/// The searches of a design: Nelder–Mead over the profile, and the timings' optimiser.
struct Searches {
    profile: NelderMeadOptions,
    timings: Optimizer,
}

/// `swingsim design`: the timings (given, or optimised for `goal` on the model's shaft), then
/// the shaft's profile for them.
fn design_shaft(
    golfer: &model_spec::Model,
    timings: Option<Vec<f64>>,
    goal: Goal,
    searches: &Searches,
    name: &str,
    out: &Path,
    json: bool,
) -> Result<(), Failure> {
    let base = base_shaft(golfer).map_err(design_failure)?;
    if name == base.name {
        return Err(Failure::Input(format!(
            "--name `{name}` is the model's shaft's: give the design a name of its own"
        )));
    }
    let output = Output::prepare(out)?;
    let timings = match timings {
        Some(t) => t,
        None => base_timings(golfer, base, goal, searches.timings, json)?,
    };
    let d = design(golfer, &timings, goal, &searches.profile, name).map_err(design_failure)?;
    let shaft_text = serde_json::to_string_pretty(&d.file).expect("a shaft file serialises") + "\n";
    output.write(&format!("{name}.json"), &shaft_text)?;
    let report = design_report(&timings, &d, &base.name, name);
    output.write(
        "design.json",
        &(serde_json::to_string_pretty(&report).expect("JSON values serialise") + "\n"),
    )?;
    let designed = plot_stiffness(&output, base, &d.file, name)?;
    let swings = [base.clone(), designed]
        .map(|shaft| recorded_swing(golfer, shaft, &timings))
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    write_swing(&output, &swings.iter().collect::<Vec<_>>(), golfer)?;
    let shaft_file = output.target(&format!("{name}.json"));
    output.commit()?;
    if json {
        say!("{report}");
        return Ok(());
    }
    print_design(&report);
    say!("shaft file: {}", shaft_file.display());
    Ok(())
}

/// The timings optimised for `goal` on the base shaft, with a spinner on a terminal.
fn base_timings(
    golfer: &model_spec::Model,
    base: &model_spec::Shaft,
    goal: Goal,
    optimizer: Optimizer,
    json: bool,
) -> Result<Vec<f64>, Failure> {
    let study = parametric_study(golfer, base).map_err(design_failure)?.with_goal(goal);
    let bar = if json || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new_spinner()
    };
    bar.set_message("optimising the timings on the base shaft");
    let optimized = study
        .optimize_with_progress(&DEFAULT_START, optimizer, None, &mut |p| {
            bar.set_position(p.evaluations as u64)
        })
        .map_err(study_failure)?;
    bar.finish_and_clear();
    Ok(optimized.timings)
}

/// `design.json`: the timings and both swings, the base shaft's and the design's.
fn design_report(timings: &[f64], d: &Design, base: &str, name: &str) -> Value {
    let p = d.profile;
    json!({
        "timings": timings,
        "evaluations": d.minimum.evaluations,
        "base": design_row(base, &d.base, [0.0; 3]),
        "designed": design_row(name, &d.designed, [p.butt, p.mid, p.tip]),
    })
}

/// One shaft's swing in `design.json`, with its modulus changes at the butt, middle and tip.
fn design_row(label: &str, e: &ParametricEvaluation, changes: [f64; 3]) -> Value {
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
}

/// The swing of `timings` with `shaft`, recorded for the swing page.
fn recorded_swing(
    golfer: &model_spec::Model,
    shaft: model_spec::Shaft,
    timings: &[f64],
) -> Result<Outcome, Failure> {
    let mut model = golfer.clone();
    if let Some(club) = model.club.as_mut() {
        club.shaft = shaft;
    }
    let job = Job::Simulate(timings.to_vec());
    run_simulator(Simulator::Parametric, &model, &job, Some(SAMPLE_INTERVAL), &mut |_| {})
        .map_err(study_failure)
}

/// `design.{png,svg}`: EI along the shaft before and after; returns the designed shaft.
fn plot_stiffness(
    output: &Output,
    base: &model_spec::Shaft,
    file: &model_spec::ShaftFile,
    name: &str,
) -> Result<model_spec::Shaft, Failure> {
    let designed = runtime::design::validated(file).map_err(|e| Failure::Run(e.to_string()))?;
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
    Ok(designed)
}

/// The report's two rows as a table.
fn print_design(report: &Value) {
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
}
