//! Running a job on the simulators a command names, with a progress bar per simulator.

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use runtime::objective::Goal;
use runtime::simulator::{Job, Outcome, Simulator, run_simulators};
use runtime::study::{Progress, check_start};
use std::io::IsTerminal;
use std::time::Duration;

use crate::failure::{Failure, study_failure};
use crate::report::{SwingReport, report_of};

/// One shaft's run: the outcome, its report and the wall time.
pub struct Run {
    pub outcome: Outcome,
    pub report: SwingReport,
    pub wall_time: Duration,
}

/// Sampling interval of the recorded trajectory (s): 1 ms resolves a 0.25 s swing in 250
/// samples, fine enough for plots of angles, rates and torques.
const SAMPLE_INTERVAL: f64 = 1e-3;

/// Runs `job` on every shaft, in parallel, with a progress bar per shaft on stderr (hidden when
/// stderr is not a terminal or the output is JSON). The first failure, in the order of
/// `shafts`, is the error; the others' results are dropped with it.
pub fn execute<const K: usize>(
    shafts: &[Simulator; K],
    model: &model_spec::Model,
    job: Job,
    json: bool,
) -> Result<[Run; K], Failure> {
    let runs = execute_all(shafts, model, job, json)?;
    Ok(runs.try_into().unwrap_or_else(|_| unreachable!("one run per shaft")))
}

pub fn execute_all(
    shafts: &[Simulator],
    model: &model_spec::Model,
    job: Job,
    json: bool,
) -> Result<Vec<Run>, Failure> {
    if let Job::Optimize { start, .. } = &job {
        check_start(model.torque_generators.len(), start).map_err(study_failure)?;
    }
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
            } else if optimizing {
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

pub fn parse_shaft(name: &str) -> Result<Simulator, Failure> {
    Simulator::from_name(name).map_err(|e| Failure::Input(e.to_string()))
}

/// The shafts named on the command line, in order and without repeats; the four flexible
/// shafts when none is named.
pub fn parse_shafts(names: &[String]) -> Result<Vec<Simulator>, Failure> {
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
