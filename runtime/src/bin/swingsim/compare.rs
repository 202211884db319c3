//! `swingsim compare`: the simulators optimised in parallel, a results table like the
//! paper's, and the work each took.

use runtime::command::{Failure, Run, default_start, parse_shafts, swing_model, with_club};
use runtime::simulator::Job;
use serde_json::Value;
use std::fmt::Write as _;
use std::time::{Duration, Instant};

use crate::args::StudyArgs;
use crate::execute::execute_all;
use crate::output::Output;
use crate::report::write_results;

/// The flags of `swingsim compare`.
#[derive(clap::Args)]
pub struct CompareArgs {
    #[command(flatten)]
    study: StudyArgs,
}

pub fn run(args: CompareArgs) -> Result<(), Failure> {
    let CompareArgs {
        study: StudyArgs { shaft, shaft_file, model, out, json, goal, search, club },
    } = args;
    let shafts = parse_shafts(&shaft, &shaft_file)?;
    let model = swing_model(model.as_deref())?;
    let shafts = with_club(shafts, &model, &club.change(&model)?)?;
    let job = Job::Optimize {
        start: default_start(&model, "optimise it with `optimize --start FILE`")?,
        optimizer: search.optimizer()?,
        goal: goal.goal()?,
    };
    let output = Output::prepare(&out)?;
    let clock = Instant::now();
    let runs = execute_all(&shafts, &model, job, json)?;
    let wall = clock.elapsed();
    let results = write_results(output, &runs, &model)?;
    if json {
        for r in &results {
            say!("{r}");
        }
    } else {
        print_table(&runs);
        print_timings(&runs, wall);
    }
    Ok(())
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
        let mut line = format!("{:<8}", run.outcome.shaft);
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
        let swings = run.outcome.optimization.map_or(1, |s| s.evaluations).max(1);
        let rhs = run
            .outcome
            .optimization
            .map_or(run.outcome.stats.rhs_evaluations, |s| s.rhs_evaluations);
        let wall = run.wall_time.as_secs_f64();
        say!(
            "{:<8} {:>10.1} {:>8} {:>12} {:>12.0} {:>11.2}",
            run.outcome.shaft,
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
