//! `swingsim sweep`: many independent optimisations from a jobs file (golfers × shafts × goals),
//! one result line each, appended as each job finishes. A rerun skips the ids already in the
//! results file, and `--shard I/N` splits the jobs among the tasks of a batch array.

use rayon::prelude::*;
use runtime::simulator::Job;
use serde::Deserialize;
use serde_json::{Map, Value};
use std::fs::{File, OpenOptions};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use crate::args::{GoalArgs, GoalName, OptimizerName, SearchArgs};
use crate::execute::{execute, parse_shaft};
use crate::failure::{Failure, one_line};
use crate::model::{default_start, swing_model};

/// The flags of `swingsim sweep`.
#[derive(clap::Args)]
pub struct SweepArgs {
    /// The jobs: one JSON object per line with `id` (unique), `shaft` (a simulator's name or
    /// a shaft file), and optionally `strength` (one factor on every Tm, or one per
    /// generator), `goal` (`clubhead` or `carry`), `lateral_weight`, `optimizer` (`cobyla` or
    /// `nelder-mead`) and `model`. Blank lines are not jobs.
    jobs: PathBuf,
    /// The results file, appended to: one JSON line per job, in the order the jobs finish,
    /// each with the job's `id` and `optimize --json`'s fields or an `error`. The ids already
    /// in it are skipped.
    #[arg(long)]
    out: PathBuf,
    /// Run only the jobs whose index k (0-based, among the job lines) has k % N == I: one
    /// task of a batch array, e.g. `$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`.
    #[arg(long, value_parser = parse_shard)]
    shard: Option<Shard>,
    /// Also print each result line on stdout as it is written; the summary goes to stderr.
    #[arg(long)]
    json: bool,
}

/// One task's share of the jobs: those whose index is `index` modulo `count`.
#[derive(Clone, Copy)]
struct Shard {
    index: usize,
    count: usize,
}

fn parse_shard(text: &str) -> Result<Shard, String> {
    let bad = || format!("`{text}` is not I/N with 0 <= I < N (e.g. 0/4)");
    let (index, count) = text.split_once('/').ok_or_else(bad)?;
    let (index, count) = (index.trim().parse().map_err(|_| bad())?, count.trim().parse());
    match count {
        Ok(count) if index < count => Ok(Shard { index, count }),
        _ => Err(bad()),
    }
}

/// A job line's settings; the defaults are `optimize`'s.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobLine {
    /// Read, and checked unique, with the file ([`read_jobs`]).
    #[serde(rename = "id")]
    _id: String,
    shaft: String,
    strength: Option<Strength>,
    #[serde(default)]
    goal: GoalKey,
    lateral_weight: Option<f64>,
    #[serde(default)]
    optimizer: OptimizerKey,
    model: Option<PathBuf>,
}

#[derive(Deserialize)]
#[serde(untagged, expecting = "a number or an array of numbers (one per torque generator)")]
enum Strength {
    Every(f64),
    Each(Vec<f64>),
}

#[derive(Default, Deserialize)]
#[serde(rename_all = "kebab-case")]
enum GoalKey {
    #[default]
    Clubhead,
    Carry,
}

#[derive(Default, Deserialize)]
#[serde(rename_all = "kebab-case")]
enum OptimizerKey {
    #[default]
    Cobyla,
    NelderMead,
}

/// A job as read: its line number (1-based), id and the line's object.
struct JobEntry {
    line: usize,
    id: String,
    spec: Value,
}

pub fn run(args: SweepArgs) -> Result<(), Failure> {
    let SweepArgs { jobs, out, shard, json } = args;
    let entries = read_jobs(&jobs)?;
    // Its job lines would read as results (each has an id), and results be appended to it.
    if std::fs::canonicalize(&out).is_ok_and(|o| std::fs::canonicalize(&jobs).is_ok_and(|j| j == o))
    {
        return Err(Failure::Input(format!(
            "--out {} is the jobs file: name another results file",
            out.display()
        )));
    }
    let done = resume(&out)?;
    let shard = shard.unwrap_or(Shard { index: 0, count: 1 });
    let mine: Vec<&JobEntry> = entries
        .iter()
        .enumerate()
        .filter(|(k, _)| k % shard.count == shard.index)
        .map(|e| e.1)
        .collect();
    let pending: Vec<&JobEntry> = mine.iter().copied().filter(|e| !done.contains(&e.id)).collect();
    let skipped = mine.len() - pending.len();
    let file = OpenOptions::new()
        .create(true)
        .append(true)
        .open(&out)
        .map_err(|e| Failure::Input(format!("cannot write {}: {e}", out.display())))?;
    let file = Mutex::new(file);
    let failed = AtomicUsize::new(0);
    let clock = Instant::now();
    pending.par_iter().try_for_each(|entry| {
        let mut result = Map::new();
        result.insert("id".into(), Value::from(entry.id.clone()));
        match run_job(&jobs, entry) {
            Ok(report) => result.extend(report),
            Err(Failure::Input(m) | Failure::Run(m)) => {
                failed.fetch_add(1, Ordering::Relaxed);
                result.insert("error".into(), Value::from(crate::visible(&m)));
            }
        }
        let line = Value::Object(result).to_string() + "\n";
        append(&file, &line)
            .map_err(|e| Failure::Run(format!("cannot write {}: {e}", out.display())))?;
        if json {
            say!("{}", line.trim_end());
        }
        Ok(())
    })?;
    let wall = clock.elapsed().as_secs_f64();
    let summary = format!(
        "{} jobs: {} ran ({} failed), {} skipped (already in {}) in {wall:.1} s: {:.2} \
         optimisations per second on {} thread(s)",
        mine.len(),
        pending.len(),
        failed.load(Ordering::Relaxed),
        skipped,
        out.display(),
        pending.len() as f64 / wall.max(f64::MIN_POSITIVE),
        rayon::current_num_threads()
    );
    if json {
        eprintln!("{summary}");
    } else {
        say!("{summary}");
    }
    Ok(())
}

/// One whole line in one write, so that a run killed at any moment leaves only complete
/// lines (or, at worst, a partial last one that the next run removes).
fn append(file: &Mutex<File>, line: &str) -> std::io::Result<()> {
    let mut file = file.lock().unwrap_or_else(|e| e.into_inner());
    file.write_all(line.as_bytes())?;
    file.flush()
}

/// The jobs of the file at `path`, each with an id, the ids unique: a line without one cannot
/// be given a result line, so it stops the sweep before any job runs.
fn read_jobs(path: &Path) -> Result<Vec<JobEntry>, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::Input(format!("cannot read {}: {e}", path.display())))?;
    let mut entries: Vec<JobEntry> = Vec::new();
    for (k, raw) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let line = k + 1;
        let at = |why: String| Failure::Input(format!("{}:{line}: {why}", path.display()));
        let spec: Value = serde_json::from_str(raw)
            .map_err(|e| at(format!("not a JSON object: {}", one_line(&e.to_string()))))?;
        let Some(id) = spec.get("id").and_then(Value::as_str).map(str::to_owned) else {
            return Err(at("a job needs an `id`, a string".into()));
        };
        if let Some(first) = entries.iter().find(|e| e.id == id) {
            return Err(at(format!("id `{id}` is also line {}'s", first.line)));
        }
        entries.push(JobEntry { line, id, spec });
    }
    Ok(entries)
}

/// The ids already in the results file at `path` (none when it does not exist). A last line
/// without its newline is what a killed run was writing: it is removed, and its job runs
/// again.
fn resume(path: &Path) -> Result<Vec<String>, Failure> {
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(Failure::Input(format!("cannot read {}: {e}", path.display()))),
    };
    let complete = text.rfind('\n').map_or(0, |end| end + 1);
    if complete < text.len() {
        let file = OpenOptions::new().write(true).open(path);
        file.and_then(|f| f.set_len(complete as u64))
            .map_err(|e| Failure::Input(format!("cannot write {}: {e}", path.display())))?;
    }
    let mut ids = Vec::new();
    for (k, raw) in text[..complete].lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let value: Option<Value> = serde_json::from_str(raw).ok();
        let Some(id) = value.as_ref().and_then(|v| v.get("id")).and_then(Value::as_str) else {
            return Err(Failure::Input(format!(
                "{}:{}: not a result line (a JSON object with an `id`): is it the results \
                 file of a sweep?",
                path.display(),
                k + 1
            )));
        };
        ids.push(id.to_owned());
    }
    Ok(ids)
}

/// The job's optimisation as `optimize --json` reports it, or the error it would print.
fn run_job(jobs: &Path, entry: &JobEntry) -> Result<Map<String, Value>, Failure> {
    let job = JobLine::deserialize(&entry.spec).map_err(|e| {
        Failure::Input(format!("{}:{}: {}", jobs.display(), entry.line, one_line(&e.to_string())))
    })?;
    let shaft = parse_shaft(&job.shaft)?;
    let model = swing_model(job.model.as_deref())?;
    let model = match &job.strength {
        None => Ok(model),
        Some(Strength::Every(s)) => runtime::fit::with_strength(&model, *s),
        Some(Strength::Each(s)) => runtime::fit::with_strengths(&model, s),
    }
    .map_err(|e| Failure::Input(e.to_string()))?;
    let goal = GoalArgs {
        objective: match job.goal {
            GoalKey::Clubhead => GoalName::Clubhead,
            GoalKey::Carry => GoalName::Carry,
        },
        lateral_weight: job.lateral_weight.unwrap_or(1.0),
    };
    let search = SearchArgs {
        optimizer: match job.optimizer {
            OptimizerKey::Cobyla => OptimizerName::Cobyla,
            OptimizerKey::NelderMead => OptimizerName::NelderMead,
        },
        restarts: None,
        tol_x_s: None,
        tol_fun: None,
    };
    let job = Job::Optimize {
        start: default_start(&model, "optimise it with `optimize --start FILE`")?,
        optimizer: search.optimizer()?,
        goal: goal.goal()?,
    };
    let [run] = execute(&[shaft], &model, job, true)?;
    Ok(run.report.fields.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
}
