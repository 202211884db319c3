//! A sweep: many independent optimisations from a jobs file (golfers × shafts × goals), one
//! JSON result line each, appended to a results file as each job finishes. A rerun skips the
//! ids already in the results file. The command line runs the jobs on its threads, the Python
//! module as Ray tasks; both read the jobs, resume and write the lines here.

use serde::Deserialize;
use serde_json::{Map, Value};
use std::fs::OpenOptions;
use std::path::{Path, PathBuf};

use crate::command::{
    Failure, GoalName, OptimizerName, Search, default_start, goal, one_line, parse_shaft, prepare,
    swing_model, visible,
};
use crate::simulator::Job;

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
    goal: GoalName,
    lateral_weight: Option<f64>,
    #[serde(default)]
    optimizer: OptimizerName,
    model: Option<PathBuf>,
}

#[derive(Deserialize)]
#[serde(untagged, expecting = "a number or an array of numbers (one per torque generator)")]
enum Strength {
    Every(f64),
    Each(Vec<f64>),
}

/// A job as read: its line number (1-based), id and the line's object.
#[derive(Debug, Clone)]
pub struct JobEntry {
    /// Its line in the jobs file (1-based).
    pub line: usize,
    /// Its id, unique in the file.
    pub id: String,
    /// The line's object.
    pub spec: Value,
}

/// The jobs of the file at `path`, each with an id, the ids unique: a line without one cannot
/// be given a result line, so it stops the sweep before any job runs. Blank lines are not
/// jobs.
pub fn read_jobs(path: &Path) -> Result<Vec<JobEntry>, Failure> {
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

/// The ids already in the results file `out` of the jobs file `jobs` (none when it does not
/// exist), refusing a results file that is the jobs file (its job lines would read as
/// results). A last line without its newline is what a killed run was writing: it is
/// removed, and its job runs again.
pub fn finished(jobs: &Path, out: &Path) -> Result<Vec<String>, Failure> {
    if std::fs::canonicalize(out).is_ok_and(|o| std::fs::canonicalize(jobs).is_ok_and(|j| j == o)) {
        return Err(Failure::Input(format!(
            "--out {} is the jobs file: name another results file",
            out.display()
        )));
    }
    let text = match std::fs::read_to_string(out) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(Failure::Input(format!("cannot read {}: {e}", out.display()))),
    };
    let complete = text.rfind('\n').map_or(0, |end| end + 1);
    if complete < text.len() {
        let file = OpenOptions::new().write(true).open(out);
        file.and_then(|f| f.set_len(complete as u64))
            .map_err(|e| Failure::Input(format!("cannot write {}: {e}", out.display())))?;
    }
    let mut ids = Vec::new();
    for (k, raw) in text[..complete].lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let value: Option<Value> = serde_json::from_str(raw).ok();
        let Some(id) = value.as_ref().and_then(|v| v.get("id")).and_then(Value::as_str) else {
            return Err(Failure::Input(format!(
                "{}:{}: not a result line (a JSON object with an `id`): is it the results \
                 file of a sweep?",
                out.display(),
                k + 1
            )));
        };
        ids.push(id.to_owned());
    }
    Ok(ids)
}

/// A job's result line, without its newline.
pub struct ResultLine {
    /// The JSON object: the job's `id` and `optimize --json`'s fields, or an `error`.
    pub text: String,
    /// Whether it is an error line.
    pub failed: bool,
}

/// Runs the job `entry` of the jobs file `jobs` (which names it in errors).
pub fn run_job(jobs: &Path, entry: &JobEntry) -> ResultLine {
    let mut result = Map::new();
    result.insert("id".into(), Value::from(entry.id.clone()));
    let failed = match optimize(jobs, entry) {
        Ok(report) => {
            result.extend(report);
            false
        }
        Err(failure) => {
            result.insert("error".into(), Value::from(visible(failure.message())));
            true
        }
    };
    ResultLine { text: Value::Object(result).to_string(), failed }
}

/// The job's optimisation as `optimize --json` reports it, or the error it would print.
fn optimize(jobs: &Path, entry: &JobEntry) -> Result<Map<String, Value>, Failure> {
    let job = JobLine::deserialize(&entry.spec).map_err(|e| {
        Failure::Input(format!("{}:{}: {}", jobs.display(), entry.line, one_line(&e.to_string())))
    })?;
    let shaft = parse_shaft(&job.shaft)?;
    let model = swing_model(job.model.as_deref())?;
    let model = match &job.strength {
        None => Ok(model),
        Some(Strength::Every(s)) => crate::fit::with_strength(&model, *s),
        Some(Strength::Each(s)) => crate::fit::with_strengths(&model, s),
    }
    .map_err(|e| Failure::Input(e.to_string()))?;
    let search = Search { optimizer: job.optimizer, ..Search::default() };
    let job = Job::Optimize {
        start: default_start(&model, "optimise it with `optimize --start FILE`")?,
        optimizer: search.optimizer()?,
        goal: goal(job.goal, job.lateral_weight.unwrap_or(1.0))?,
    };
    let prepared = prepare(&[shaft], &model, &job)?;
    let mut runs = prepared.run(&job, &|_, _| {})?;
    let run = runs.pop().unwrap_or_else(|| unreachable!("one run per shaft"));
    Ok(run.report.fields.into_iter().map(|(k, v)| (k.to_owned(), v)).collect())
}
