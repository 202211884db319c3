//! A swing as the CLI reports it (the fields of `runtime::report`): the table, `--json`, and
//! the files `compare`, `fit` and `--out` write.

use runtime::command::{Failure, Run};
use runtime::page::{self, Golfer, PageError};
use runtime::simulator::Outcome;
use serde_json::Value;

use crate::output::Output;

/// Writes `results.json`, each shaft's time series, the plots of `runs`, the swing page, its
/// filmstrip and GIF into `output` and moves them into place; returns the JSON objects
/// written. `model` is the golfer the runs swung.
pub fn write_results(
    output: Output,
    runs: &[Run],
    model: &model_spec::Model,
) -> Result<Vec<Value>, Failure> {
    let results: Vec<Value> = runs.iter().map(|r| r.report.to_json()).collect();
    output.write(
        "results.json",
        &(serde_json::to_string_pretty(&results).expect("JSON values serialise") + "\n"),
    )?;
    for run in runs {
        let name = &run.outcome.shaft;
        output.write(&format!("{name}_timeseries.csv"), &run.report.csv)?;
    }
    let outcomes: Vec<&Outcome> = runs.iter().map(|r| &r.outcome).collect();
    runtime::plot::write_plots(&outcomes, output.staging())
        .map_err(|e| Failure::Run(format!("plots: {e}")))?;
    write_swing(&output, &outcomes, model)?;
    output.commit()?;
    Ok(results)
}

pub fn print_swing(run: &Run, json: bool) {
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

/// `swing.html`, `swing_frames.{png,svg}` and `swing.gif` of `outcomes`.
pub fn write_swing(
    output: &Output,
    outcomes: &[&Outcome],
    model: &model_spec::Model,
) -> Result<(), Failure> {
    let failure = |e: PageError| Failure::Run(format!("swing page: {e}"));
    let golfer = Golfer::of(model);
    let scene = page::scene(outcomes, &golfer).map_err(failure)?;
    let names: Vec<&str> = outcomes.iter().map(|o| o.shaft.as_str()).collect();
    output.write("swing.html", &page::page(&scene, &format!("{} swing", names.join(", "))))?;
    page::write_filmstrip(output.staging(), outcomes, golfer.ball_radius_m).map_err(failure)?;
    let gif = output.staging().join("swing.gif");
    page::write_gif(&gif, outcomes, golfer.ball_radius_m).map_err(failure)
}
