//! `swingsim fit`: golfers of other strengths, every simulator optimised for each, and each
//! golfer's best shaft.

use runtime::command::{Failure, Shaft, default_start, parse_shafts, swing_model, with_club};
use runtime::objective::Goal;
use runtime::optimize::Optimizer;
use runtime::simulator::{Job, Outcome};
use runtime::study::DEFAULT_START;
use serde_json::{Value, json};
use std::path::Path;

use crate::args::StudyArgs;
use crate::execute::execute_all;
use crate::output::Output;

/// The flags of `swingsim fit`.
#[derive(clap::Args)]
pub struct FitArgs {
    /// Strength factors on every Tm (1 is the model's golfer; 0.25 to 3), separated by
    /// commas.
    #[arg(long, value_delimiter = ',', default_value = "0.8,1.0,1.2", allow_hyphen_values = true)]
    strength: Vec<f64>,
    #[command(flatten)]
    study: StudyArgs,
}

pub fn run(args: FitArgs) -> Result<(), Failure> {
    let FitArgs {
        strength,
        study: StudyArgs { shaft, shaft_file, model, out, json, goal, search, club },
    } = args;
    let shafts = parse_shafts(&shaft, &shaft_file)?;
    let model = swing_model(model.as_deref())?;
    let shafts = with_club(shafts, &model, &club.change(&model)?)?;
    default_start(&model, "optimise it with `optimize --start FILE`")?;
    fit(&strength, &shafts, &model, goal.goal()?, search.optimizer()?, &out, json)?;
    Ok(())
}

/// `swingsim fit`: every shaft optimised for every golfer strength, in the order given.
fn fit(
    strengths: &[f64],
    shafts: &[Shaft],
    model: &model_spec::Model,
    goal: Goal,
    optimizer: Optimizer,
    out: &Path,
    json: bool,
) -> Result<(), Failure> {
    let golfers = strengths
        .iter()
        .map(|&s| runtime::fit::with_strength(model, s).map_err(|e| Failure::Input(e.to_string())))
        .collect::<Result<Vec<_>, _>>()?;
    let output = Output::prepare(out)?;
    let job = Job::Optimize { start: DEFAULT_START.to_vec(), optimizer, goal };
    let mut results = Vec::new();
    for (golfer, &strength) in golfers.iter().zip(strengths) {
        let runs = execute_all(shafts, golfer, job.clone(), json)
            .map_err(|f| f.within(&format!("strength {strength}")))?;
        results.push((strength, runs));
    }
    let report: Vec<Value> = results
        .iter()
        .map(|(strength, runs)| {
            let best = runtime::fit::best_shaft(runs.iter().map(|r| &r.outcome));
            json!({
                "strength": strength,
                "best_shaft": best,
                "shafts": runs.iter().map(|r| r.report.to_json()).collect::<Vec<_>>(),
            })
        })
        .collect();
    output.write(
        "fit.json",
        &(serde_json::to_string_pretty(&report).expect("JSON values serialise") + "\n"),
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
            let best = r["best_shaft"].as_str() == Some(o.shaft.as_str());
            say!(
                "{:<9} {:<8} {:>10.2} {:>10.2} {:>10.1} {:>10.2} {:>9}{}",
                strength,
                o.shaft,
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
