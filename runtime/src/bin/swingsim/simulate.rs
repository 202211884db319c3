//! `swingsim simulate`: one swing with given timings.

use runtime::command::{Failure, Shaft, one, parse_shaft, read_timings, swing_model, with_club};
use runtime::simulator::Job;
use std::path::PathBuf;

use crate::args::Common;
use crate::execute::execute;
use crate::output::Output;
use crate::report::{print_swing, write_results};

/// The flags of `swingsim simulate`.
#[derive(clap::Args)]
pub struct SimulateArgs {
    /// JSON file with the 8 timings [t_on, t_off] per generator (torso, shoulder, arm,
    /// wrist) in seconds: an array, or an object with a `timings` array.
    #[arg(long)]
    timings: PathBuf,
    #[command(flatten)]
    common: Common,
}

pub fn run(args: SimulateArgs) -> Result<(), Failure> {
    let SimulateArgs { timings, common } = args;
    let shaft = match &common.shaft_file {
        Some(file) => Shaft::File(file.clone()),
        None => parse_shaft(&common.shaft)?,
    };
    let model = swing_model(common.model.as_deref())?;
    let shaft = one(with_club(vec![shaft], &model, &common.club.change(&model)?)?);
    let timings = read_timings(&timings, &model)?;
    let output = common.out.as_deref().map(Output::prepare).transpose()?;
    let [run] = execute(&[shaft], &model, Job::Simulate(timings), common.json)?;
    if let Some(output) = output {
        write_results(output, std::slice::from_ref(&run), &model)?;
    }
    print_swing(&run, common.json);
    Ok(())
}
