//! Files a run writes: the output directory of `compare`, `fit`, `design` and `--out`, and
//! the `--save` file. A run writes every file into a staging directory inside its directory
//! (or, for `--save`, a temporary file beside it) and moves them into place only once all are
//! written, so a run that fails, in its computation or in a write, or is interrupted (Ctrl-C,
//! SIGTERM), leaves them as they were, and removes the directory (with any parents it made)
//! when the run created it.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use runtime::command::Failure;

/// What the interrupt handler removes: the uncommitted output directory's staging directory
/// and the directories the run created, and a staged `--save` file.
struct Pending {
    output: Option<(PathBuf, Vec<PathBuf>)>,
    saved: Option<PathBuf>,
}

static PENDING: Mutex<Pending> = Mutex::new(Pending { output: None, saved: None });

fn pending() -> std::sync::MutexGuard<'static, Pending> {
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Installs the handler that, on Ctrl-C or SIGTERM, removes the pending output and exits with
/// 130, the shell's code for a command interrupted by Ctrl-C (for SIGTERM too: the handler
/// cannot tell them apart).
pub fn clean_up_on_interrupt() {
    // Without a handler an interrupt behaves as before: a leftover staging directory is the
    // only harm, so a failure to install one is not worth stopping for.
    let _ = ctrlc::set_handler(|| {
        let pending = pending();
        if let Some((staging, created)) = &pending.output {
            // Moved aside first, so that a file another thread is writing cannot land in a
            // directory being removed and keep it.
            let aside = staging.with_extension("interrupted");
            let gone = if std::fs::rename(staging, &aside).is_ok() { &aside } else { staging };
            remove(gone, created);
        }
        if let Some(saved) = &pending.saved {
            let _ = std::fs::remove_file(saved);
        }
        // Below a progress bar, not on its line.
        if std::io::stderr().is_terminal() {
            eprintln!();
        }
        eprintln!("error: interrupted");
        std::process::exit(130);
    });
}

/// Removes the staging directory and then the directories the run created, innermost first
/// (only empty ones: a file someone else put there stays).
fn remove(staging: &Path, created: &[PathBuf]) {
    let _ = std::fs::remove_dir_all(staging);
    for dir in created {
        let _ = std::fs::remove_dir(dir);
    }
}

/// A file named on the command line (`--save`), written beside its target and moved into
/// place by [`commit`](Self::commit): a run that fails before leaves neither.
pub struct StagedFile {
    staged: PathBuf,
    target: PathBuf,
}

impl StagedFile {
    /// Writes `text` beside `target` under a short temporary name.
    pub fn write(target: &Path, text: &str) -> Result<Self, Failure> {
        let dir = target.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let staged = dir.join(format!(".swingsim-save-{}.tmp", std::process::id()));
        pending().saved = Some(staged.clone());
        let file = Self { staged, target: target.to_owned() };
        std::fs::write(&file.staged, text)
            .map_err(|e| Failure::Run(format!("cannot write {}: {e}", target.display())))?;
        Ok(file)
    }

    /// Moves the file into place.
    pub fn commit(self) -> Result<(), Failure> {
        std::fs::rename(&self.staged, &self.target)
            .map_err(|e| Failure::Run(format!("cannot write {}: {e}", self.target.display())))
    }
}

impl Drop for StagedFile {
    fn drop(&mut self) {
        let mut pending = pending();
        // Gone already once committed.
        let _ = std::fs::remove_file(&self.staged);
        pending.saved = None;
    }
}

/// An output directory being written.
pub struct Output {
    dir: PathBuf,
    staging: PathBuf,
    /// The directories this run created, innermost first.
    created: Vec<PathBuf>,
    committed: bool,
}

impl Output {
    /// Creates `dir` if needed and an empty staging directory in it, before the optimisations,
    /// which can take minutes: a directory that cannot be made is bad input, reported at once,
    /// not a result lost at the end.
    pub fn prepare(dir: &Path) -> Result<Self, Failure> {
        // PATH_MAX is 4096 bytes; the longest file written into the staging directory adds
        // about 60 (a plot's temporary name). Refused here rather than after the run, when
        // the plotting library would fail with its internals in the message.
        let absolute = std::env::current_dir().map(|cwd| cwd.join(dir)).unwrap_or_default();
        if absolute.as_os_str().len() > 3900 {
            return Err(Failure::Input(format!(
                "cannot use output directory {}: its path is too long for the files written \
                 into it (over 3900 bytes)",
                dir.display()
            )));
        }
        let created: Vec<PathBuf> = dir
            .ancestors()
            .take_while(|d| !d.as_os_str().is_empty() && !d.exists())
            .map(Path::to_owned)
            .collect();
        let cannot = |e: std::io::Error| {
            Failure::Input(format!("cannot create output directory {}: {e}", dir.display()))
        };
        std::fs::create_dir_all(dir).map_err(cannot)?;
        let staging = dir.join(format!(".swingsim-staging-{}", std::process::id()));
        let output = Self { dir: dir.to_owned(), staging, created, committed: false };
        // A leftover of an earlier process with the same id is this name's, not the user's.
        let _ = std::fs::remove_dir_all(&output.staging);
        std::fs::create_dir(&output.staging).map_err(cannot)?;
        pending().output = Some((output.staging.clone(), output.created.clone()));
        Ok(output)
    }

    /// Where the run writes its files (the plots are drawn there).
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Stages a text file named `name`: it lands with the others at [`commit`](Self::commit).
    pub fn write(&self, name: &str, text: &str) -> Result<(), Failure> {
        std::fs::write(self.staging.join(name), text)
            .map_err(|e| Failure::Run(format!("cannot write {}: {e}", self.target(name).display())))
    }

    /// Where a file named `name` ends up.
    pub fn target(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Moves every staged file into the directory, after checking that no directory stands
    /// where one of them goes (the one failure that could otherwise stop the moves half-way).
    pub fn commit(mut self) -> Result<(), Failure> {
        let listing = std::fs::read_dir(&self.staging).and_then(|entries| {
            entries.map(|e| e.map(|e| e.file_name())).collect::<Result<Vec<_>, _>>()
        });
        let mut names = listing
            .map_err(|e| Failure::Run(format!("cannot list {}: {e}", self.staging.display())))?;
        names.sort();
        for name in &names {
            let target = self.dir.join(name);
            if target.is_dir() {
                return Err(Failure::Run(format!(
                    "cannot write {}: a directory is in the way",
                    target.display()
                )));
            }
        }
        // The moves are not interrupted half-way: the handler waits for the lock.
        let mut pending = pending();
        for name in &names {
            let target = self.dir.join(name);
            std::fs::rename(self.staging.join(name), &target)
                .map_err(|e| Failure::Run(format!("cannot write {}: {e}", target.display())))?;
        }
        pending.output = None;
        drop(pending);
        self.committed = true;
        let _ = std::fs::remove_dir(&self.staging);
        Ok(())
    }
}

impl Drop for Output {
    fn drop(&mut self) {
        let mut pending = pending();
        if self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        } else {
            remove(&self.staging, &self.created);
            pending.output = None;
        }
    }
}
