//! `swingsim optimize`: one simulator's timings optimised, and the `--save` file they go to.

use runtime::command::{
    Failure, Shaft, default_start, one, parse_shaft, read_timings, swing_model, with_club,
};
use runtime::simulator::Job;
use serde_json::json;
use std::path::{Path, PathBuf};

use crate::args::{Common, GoalArgs, SearchArgs};
use crate::execute::execute;
use crate::output::{Output, StagedFile};
use crate::report::{print_swing, write_results};

/// The flags of `swingsim optimize`.
#[derive(clap::Args)]
pub struct OptimizeArgs {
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
}

pub fn run(args: OptimizeArgs) -> Result<(), Failure> {
    let OptimizeArgs { start, save, goal, search, common } = args;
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
    let shaft = match &common.shaft_file {
        Some(file) => Shaft::File(file.clone()),
        None => parse_shaft(&common.shaft)?,
    };
    let model = swing_model(common.model.as_deref())?;
    let shaft = one(with_club(vec![shaft], &model, &common.club.change(&model)?)?);
    let start = match start {
        Some(path) => read_timings(&path, &model)?,
        None => default_start(&model, "give `--start FILE`")?,
    };
    let job = Job::Optimize { start, optimizer: search.optimizer()?, goal: goal.goal()? };
    let output = common.out.as_deref().map(Output::prepare).transpose()?;
    let [run] = execute(&[shaft], &model, job, common.json)?;
    let text = json!({ "timings": run.report.get("timings") }).to_string() + "\n";
    let saved = save.map(|path| StagedFile::write(&path, &text)).transpose()?;
    if let Some(output) = output {
        write_results(output, std::slice::from_ref(&run), &model)?;
    }
    // Last: a run whose directory fails leaves no timings either.
    if let Some(saved) = saved {
        saved.commit()?;
    }
    print_swing(&run, common.json);
    Ok(())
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
