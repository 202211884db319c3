//! `swingsim sweep`: many independent optimisations from a jobs file (golfers × shafts × goals,
//! see `runtime::sweep`), run on this machine's threads, one result line each, appended as
//! each job finishes. A rerun skips the ids already in the results file, and `--shard I/N`
//! splits the jobs among the tasks of a batch array.

use rayon::prelude::*;
use runtime::command::Failure;
use runtime::sweep::{JobEntry, finished, read_jobs, run_job};
use std::fs::{File, OpenOptions};
use std::io::Write as _;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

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

pub fn run(args: SweepArgs) -> Result<(), Failure> {
    let SweepArgs { jobs, out, shard, json } = args;
    let entries = read_jobs(&jobs)?;
    let done = finished(&jobs, &out)?;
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
        let result = run_job(&jobs, entry);
        if result.failed {
            failed.fetch_add(1, Ordering::Relaxed);
        }
        append(&file, &(result.text.clone() + "\n"))
            .map_err(|e| Failure::Run(format!("cannot write {}: {e}", out.display())))?;
        if json {
            say!("{}", result.text);
        }
        Ok::<(), Failure>(())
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
