//! Running a job on the simulators a command names, with a progress bar per simulator.

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use runtime::command::{Failure, Run, Shaft, prepare};
use runtime::objective::Goal;
use runtime::simulator::Job;
use runtime::study::Progress;
use std::io::IsTerminal;

/// Runs `job` on every shaft, in parallel, with a progress bar per shaft on stderr (hidden when
/// stderr is not a terminal or the output is JSON). The first failure, in the order of
/// `shafts`, is the error; the others' results are dropped with it.
pub fn execute<const K: usize>(
    shafts: &[Shaft; K],
    model: &model_spec::Model,
    job: Job,
    json: bool,
) -> Result<[Run; K], Failure> {
    let runs = execute_all(shafts, model, job, json)?;
    Ok(runs.try_into().unwrap_or_else(|_| unreachable!("one run per shaft")))
}

pub fn execute_all(
    shafts: &[Shaft],
    model: &model_spec::Model,
    job: Job,
    json: bool,
) -> Result<Vec<Run>, Failure> {
    let prepared = prepare(shafts, model, &job)?;
    let bars = MultiProgress::with_draw_target(if json || !std::io::stderr().is_terminal() {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    });
    let style =
        ProgressStyle::with_template("{spinner} {prefix:>7} {pos:>5} swings  {elapsed:>4}  {msg}")
            .expect("a valid progress template");
    let optimizing = matches!(job, Job::Optimize { .. });
    let unit = match job {
        Job::Optimize { goal: Goal::Carry { .. }, .. } => "m (carry score)",
        _ => "m/s (M)",
    };
    let shaft_bars: Vec<ProgressBar> = prepared
        .labels()
        .iter()
        .map(|label| {
            let bar = bars.add(ProgressBar::new_spinner());
            bar.set_style(style.clone());
            bar.set_prefix(label.clone());
            bar
        })
        .collect();
    let progress = |k: usize, p: &Progress| {
        let bar = &shaft_bars[k];
        bar.set_position(p.evaluations as u64);
        if p.best_value.is_finite() {
            bar.set_message(format!("best {:.3} {unit}", p.best_value));
        } else if optimizing {
            bar.set_message("no feasible swing yet");
        }
    };
    let runs = prepared.run(&job, &progress);
    for bar in &shaft_bars {
        bar.finish_and_clear();
    }
    runs
}
