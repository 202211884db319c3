//! Project automation.
//!
//! - `cargo xtask gen` derives every model's equations and writes the simulators into
//!   `generated/`, and the JSON Schemas into `model-spec/`; it prints, per model, the
//!   derivation time and the operation count of each emitted function.
//! - `cargo xtask gen --check` writes nothing and fails, naming each file, when the
//!   checked-in output differs from what `gen` would write.
//! - `cargo xtask check FILE` validates one model or shaft file.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use clap::{Parser, Subcommand};
use codegen::emit::EmittedModel;
use targets::Target;

mod targets;

/// Project automation: generate the simulators, check a model file.
#[derive(Parser)]
#[command(name = "cargo xtask", bin_name = "cargo xtask")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Derive every model's equations and write the simulators into `generated/` and the
    /// JSON Schemas into `model-spec/`.
    Gen {
        /// Write nothing; fail, naming each file, when the checked-in output differs from
        /// what `gen` would write.
        #[arg(long)]
        check: bool,
    },
    /// Validate one model or shaft file.
    Check {
        /// The model or shaft file.
        file: PathBuf,
    },
}

fn main() -> ExitCode {
    // A usage error exits here, with clap's message and status 2.
    let cli = Cli::parse();
    match std::panic::catch_unwind(|| run(&workspace_root(), &cli.command)) {
        Ok(Ok(code)) => code,
        Ok(Err(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
        Err(_) => {
            eprintln!("error: the generator panicked");
            ExitCode::FAILURE
        }
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_owned()
}

fn run(root: &Path, command: &Command) -> Result<ExitCode, String> {
    match command {
        Command::Gen { check } => {
            let stale = generate(root, *check)?;
            for s in &stale {
                eprintln!("stale: {s} (run `cargo xtask gen`)");
            }
            Ok(if stale.is_empty() { ExitCode::SUCCESS } else { ExitCode::FAILURE })
        }
        Command::Check { file } => check_file(file),
    }
}

/// Regenerates everything under `root`; with `check`, writes nothing and returns the files
/// (relative to `root`) whose content would change.
fn generate(root: &Path, check: bool) -> Result<Vec<String>, String> {
    let started = Instant::now();
    let mut files = Vec::new();
    let all = targets::all();
    for (target, result) in all.iter().zip(emit_all(root, &all)) {
        let (emitted, elapsed) = result?;
        println!(
            "{} ({}): derived and emitted in {:.3} s",
            target.module,
            target.model,
            elapsed.as_secs_f64()
        );
        for f in &emitted.functions {
            println!("    {:<14} {}", f.name, f.ops);
        }
        files.push((
            root.join("generated/src/models").join(format!("{}.rs", target.module)),
            emitted.source,
        ));
    }
    files.push((root.join("generated/src/models/mod.rs"), targets::module_list()));
    files.extend(targets::schemas(root));

    let relative = |path: &Path| path.strip_prefix(root).unwrap_or(path).display().to_string();
    let changed: Vec<&(PathBuf, String)> = files
        .iter()
        .filter(|(path, content)| {
            std::fs::read_to_string(path).ok().as_deref() != Some(content.as_str())
        })
        .collect();
    if check {
        println!("total {:.3} s", started.elapsed().as_secs_f64());
        return Ok(changed.iter().map(|(path, _)| relative(path)).collect());
    }
    write_together(&changed)?;
    for (path, _) in &changed {
        println!("wrote {}", relative(path));
    }
    println!("total {:.3} s", started.elapsed().as_secs_f64());
    Ok(Vec::new())
}

/// Writes every file beside its target first and then moves them all into place, so that a
/// failure while writing (a full disk, a directory in the way) leaves the tree as it was
/// instead of half regenerated. A rename that fails after others succeeded (which needs the
/// tree to change under the generator) is reported with the files already replaced.
fn write_together(files: &[&(PathBuf, String)]) -> Result<(), String> {
    let failed = |path: &Path, e: std::io::Error| format!("{}: {e}", path.display());
    if let Some((path, _)) = files.iter().find(|(path, _)| path.is_dir()) {
        return Err(format!("{}: a directory is in the way", path.display()));
    }
    let mut staged: Vec<PathBuf> = Vec::with_capacity(files.len());
    let written = files.iter().try_for_each(|(path, content)| {
        std::fs::create_dir_all(path.parent().expect("files live in folders"))
            .map_err(|e| failed(path, e))?;
        let mut name = path.file_name().expect("files have names").to_owned();
        name.push(".xtask-new");
        let temporary = path.with_file_name(name);
        staged.push(temporary.clone());
        std::fs::write(&temporary, content).map_err(|e| failed(path, e))
    });
    if let Err(e) = written {
        for temporary in &staged {
            let _ = std::fs::remove_file(temporary);
        }
        return Err(e);
    }
    for (k, (temporary, (path, _))) in staged.iter().zip(files).enumerate() {
        if let Err(e) = std::fs::rename(temporary, path) {
            for left in &staged[k..] {
                let _ = std::fs::remove_file(left);
            }
            let replaced: Vec<String> =
                files[..k].iter().map(|(p, _)| p.display().to_string()).collect();
            return Err(format!(
                "{} (already replaced: {}; run the generator again)",
                failed(path, e),
                if replaced.is_empty() { "none".to_owned() } else { replaced.join(", ") }
            ));
        }
    }
    Ok(())
}

/// One target's emitted module and how long its derivation and emission took, or why it
/// failed.
type Emission = Result<(EmittedModel, Duration), String>;

/// Emits every target, the derivations spread over the machine's cores; the results come
/// back in target order, so the output does not depend on the thread count.
fn emit_all(root: &Path, all: &[Target]) -> Vec<Emission> {
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<Emission>>> = all.iter().map(|_| Mutex::new(None)).collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(all.len());
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(target) = all.get(i) else { break };
                    let t0 = Instant::now();
                    let result = targets::emit(root, target).map_err(|e| e.to_string());
                    *slots[i].lock().expect("no generator thread panics holding a slot") =
                        Some(result.map(|e| (e, t0.elapsed())));
                }
            });
        }
    });
    slots
        .into_iter()
        .map(|slot| {
            slot.into_inner()
                .expect("no generator thread panics holding a slot")
                .expect("every target was emitted")
        })
        .collect()
}

fn check_file(path: &Path) -> Result<ExitCode, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    let is_shaft = serde_json::from_str::<serde_json::Value>(&text)
        .ok()
        .and_then(|v| {
            v.as_object().map(|o| o.contains_key("properties") && !o.contains_key("joints"))
        })
        .unwrap_or(false);
    if is_shaft {
        let shaft = model_spec::parse_shaft(&text, path).map_err(|e| e.to_string())?;
        println!("{}: valid shaft `{}` ({} m)", path.display(), shaft.name, shaft.length);
    } else {
        let model = model_spec::parse_model(&text, path).map_err(|e| e.to_string())?;
        println!(
            "{}: valid model `{}` ({} bodies, {} coordinates: {})",
            path.display(),
            model.name,
            model.bodies.len(),
            model.joint_dof(),
            model.coordinates.join(", ")
        );
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_takes_gen_with_check_and_check_with_one_file() {
        Cli::command().debug_assert();
        let parse = |args: &[&str]| Cli::try_parse_from(["cargo xtask"].iter().chain(args));
        assert!(matches!(parse(&["gen"]).unwrap().command, Command::Gen { check: false }));
        assert!(matches!(
            parse(&["gen", "--check"]).unwrap().command,
            Command::Gen { check: true }
        ));
        assert!(matches!(parse(&["check", "m.json"]).unwrap().command, Command::Check { .. }));
        for refused in [
            &[][..],
            &["generate"],
            &["gen", "--check", "--check"],
            &["gen", "--write"],
            &["gen", "extra"],
            &["check"],
            &["check", "a.json", "b.json"],
        ] {
            let error = parse(refused).err().unwrap_or_else(|| panic!("{refused:?} accepted"));
            assert_eq!(error.exit_code(), 2, "{refused:?}: {error}");
        }
    }

    fn copy_tree(from: &Path, to: &Path) {
        std::fs::create_dir_all(to).unwrap();
        for entry in std::fs::read_dir(from).unwrap() {
            let entry = entry.unwrap();
            let target = to.join(entry.file_name());
            if entry.file_type().unwrap().is_dir() {
                copy_tree(&entry.path(), &target);
            } else {
                std::fs::copy(entry.path(), target).unwrap();
            }
        }
    }

    /// A scratch copy of what generation reads and writes.
    fn scratch_root(name: &str) -> PathBuf {
        let root = workspace_root();
        let scratch = std::env::temp_dir().join(format!("xtask-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&scratch);
        copy_tree(&root.join("model-spec/models"), &scratch.join("model-spec/models"));
        copy_tree(&root.join("generated/src"), &scratch.join("generated/src"));
        for schema in ["model.schema.json", "shaft.schema.json", "club.schema.json"] {
            std::fs::copy(
                root.join("model-spec").join(schema),
                scratch.join("model-spec").join(schema),
            )
            .unwrap();
        }
        scratch
    }

    /// Changes a body's mass in the scratch golfer model (3.431 kg to 3.5), which every golfer
    /// simulator compiles in.
    fn change_a_golfer_body(scratch: &Path) {
        let model = scratch.join("model-spec/models/golfer.json");
        let text = std::fs::read_to_string(&model).unwrap().replace("3.431", "3.5");
        std::fs::write(&model, text).unwrap();
    }

    #[test]
    fn generation_is_deterministic() {
        let root = workspace_root();
        for target in targets::all() {
            let a = targets::emit(&root, &target).unwrap().source;
            let b = targets::emit(&root, &target).unwrap().source;
            assert!(a == b, "{} differs between two runs", target.module);
        }
    }

    #[test]
    fn check_passes_on_the_checked_in_files_and_fails_after_a_model_change() {
        let scratch = scratch_root("check");
        let stale = generate(&scratch, true).unwrap();
        assert!(stale.is_empty(), "checked-in output is stale: {stale:?}");

        change_a_golfer_body(&scratch);
        let stale = generate(&scratch, true).unwrap();
        let golfers: Vec<String> =
            ["rigid", "green", "orange", "red", "blue", "parametric", "section_frame"]
                .iter()
                .map(|s| format!("generated/src/models/golfer_{s}.rs"))
                .collect();
        assert_eq!(stale, golfers);
        std::fs::remove_dir_all(&scratch).unwrap();
    }

    /// A golfer model whose club has no shape functions has no shaft data for the parametric
    /// simulator: it is refused with an error naming the file and the basis.
    #[test]
    fn a_rigid_basis_is_refused_for_the_parametric_simulator() {
        let scratch = scratch_root("rigid-basis");
        let model = scratch.join("model-spec/models/golfer.json");
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&model).unwrap()).unwrap();
        v["club"]["shaft"]["basis"] = serde_json::to_value(model_spec::BasisSpec::rigid()).unwrap();
        std::fs::write(&model, v.to_string()).unwrap();
        let error = generate(&scratch, true).unwrap_err();
        assert!(error.contains("golfer.json: $.club.shaft.basis"), "{error}");
        assert!(error.contains("`golfer_parametric` needs at least one shape function"), "{error}");
        std::fs::remove_dir_all(&scratch).unwrap();
    }

    /// A file that cannot be written stops the generation before any file has changed.
    #[test]
    fn a_failed_write_changes_no_file() {
        let scratch = scratch_root("blocked");
        change_a_golfer_body(&scratch);
        let models = scratch.join("generated/src/models");
        let before = std::fs::read_to_string(models.join("golfer_rigid.rs")).unwrap();
        // The last golfer's module is a directory: nothing may be written before it is found.
        let blocked = models.join("golfer_parametric.rs");
        std::fs::remove_file(&blocked).unwrap();
        std::fs::create_dir(&blocked).unwrap();
        let error = generate(&scratch, false).unwrap_err();
        assert!(error.contains("golfer_parametric.rs") && error.contains("in the way"), "{error}");
        assert_eq!(std::fs::read_to_string(models.join("golfer_rigid.rs")).unwrap(), before);
        let leftovers: Vec<_> = std::fs::read_dir(&models)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".xtask-new"))
            .collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
        std::fs::remove_dir_all(&scratch).unwrap();
    }
}
