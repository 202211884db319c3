//! A swing as the CLI reports it (the fields of `runtime::report`): the table, `--json`, and
//! the files `compare`, `fit` and `--out` write.

use runtime::command::{Failure, Run};
use runtime::simulator::Outcome;
use serde_json::Value;

use crate::output::Output;

/// Writes `results.json`, each shaft's time series and the plots of `runs` into `output` and
/// moves them into place; returns the JSON objects written.
pub fn write_results(output: Output, runs: &[Run]) -> Result<Vec<Value>, Failure> {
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
