//! The shafts a command flies (compiled simulators by name, or shaft files flown by the
//! parametric simulator) and a job run on each of them.

use model_spec::ClubChange;
use std::path::PathBuf;
use std::time::Duration;

use super::failure::{Failure, study_failure};
use crate::report::{SwingReport, report_of};
use crate::simulator::{Job, Outcome, Simulator, parametric, run_each};
use crate::study::{Progress, check_start};

/// One shaft's run: the outcome, its report and the wall time.
pub struct Run {
    /// What the job gave.
    pub outcome: Outcome,
    /// Its report.
    pub report: SwingReport,
    /// How long it took.
    pub wall_time: Duration,
}

/// Sampling interval of the recorded trajectory (s): 1 ms resolves a 0.25 s swing in 250
/// samples, fine enough for plots of angles, rates and torques.
pub const SAMPLE_INTERVAL: f64 = 1e-3;

/// A job's shafts, checked and ready to fly: each one's simulator, model and label.
pub struct Prepared {
    entries: Vec<(Simulator, model_spec::Model)>,
    labels: Vec<String>,
}

/// Checks a job on `shafts` before it runs: the start has two timings per generator, every
/// shaft file is readable and of the parametric simulator's length, and no two shafts share
/// a label.
pub fn prepare(
    shafts: &[Shaft],
    model: &model_spec::Model,
    job: &Job,
) -> Result<Prepared, Failure> {
    if let Job::Optimize { start, .. } = job {
        check_start(model.torque_generators.len(), start).map_err(study_failure)?;
    }
    let models = shafts.iter().map(|s| s.model(model)).collect::<Result<Vec<_>, _>>()?;
    let labels: Vec<String> = models.iter().zip(shafts).map(|(m, s)| s.label(m)).collect();
    if let Some(twice) = labels.iter().enumerate().find(|(k, l)| labels[..*k].contains(l)) {
        return Err(Failure::Input(format!(
            "two shafts are named `{}`: their results would overwrite each other",
            twice.1
        )));
    }
    let entries = shafts.iter().map(Shaft::simulator).zip(models).collect();
    Ok(Prepared { entries, labels })
}

impl Prepared {
    /// What each shaft's results are labelled with, in order.
    pub fn labels(&self) -> &[String] {
        &self.labels
    }

    /// Runs `job` on every shaft, in parallel, telling `progress` the shaft's index and its
    /// progress. The first failure, in the order of the shafts and labelled with its shaft,
    /// is the error; the others' results are dropped with it.
    pub fn run(
        &self,
        job: &Job,
        progress: &(dyn Fn(usize, &Progress) + Sync),
    ) -> Result<Vec<Run>, Failure> {
        let entries: Vec<(Simulator, &model_spec::Model)> =
            self.entries.iter().map(|(s, m)| (*s, m)).collect();
        let runs = run_each(&entries, job, Some(SAMPLE_INTERVAL), progress);
        runs.into_iter()
            .zip(&self.labels)
            .map(|(run, label)| {
                let outcome = run.result.map_err(|e| study_failure(e).within(label))?;
                let report = report_of(&outcome);
                Ok(Run { outcome, report, wall_time: run.wall_time })
            })
            .collect()
    }
}

/// A shaft to fly: a compiled simulator by name, or a shaft file flown by the parametric
/// simulator (without a rebuild), with the model's club or with another length and clubhead.
#[derive(Debug, Clone, PartialEq)]
pub enum Shaft {
    /// A compiled simulator.
    Named(Simulator),
    /// A shaft file.
    File(PathBuf),
    /// A shaft file with the club's change.
    Club {
        /// The shaft file.
        shaft: PathBuf,
        /// The change to the model's club.
        change: ClubChange,
    },
}

impl Shaft {
    /// The simulator that flies it.
    pub fn simulator(&self) -> Simulator {
        match self {
            Shaft::Named(s) => *s,
            Shaft::File(_) | Shaft::Club { .. } => Simulator::Parametric,
        }
    }

    /// The model it flies with: `model`, or for a shaft file `model` with that shaft (and the
    /// club's change), refused (naming the file) when it cannot be read.
    pub fn model(&self, model: &model_spec::Model) -> Result<model_spec::Model, Failure> {
        let (path, change) = match self {
            Shaft::Named(_) => return Ok(model.clone()),
            Shaft::File(path) => (path, None),
            Shaft::Club { shaft, change } => (shaft, Some(change)),
        };
        let shaft = model_spec::load_shaft(path)?;
        let mut model = model.clone();
        if let Some(club) = model.club.as_mut() {
            club.shaft = shaft;
            club.shaft_file = path.clone();
            if let Some(change) = change {
                change.apply(club);
            }
        }
        parametric(&model).map_err(study_failure)?;
        Ok(model)
    }

    /// What its results are labelled with: the simulator's name, or the file's shaft.
    fn label(&self, model: &model_spec::Model) -> String {
        match self {
            Shaft::Named(s) => s.name().to_owned(),
            Shaft::File(_) | Shaft::Club { .. } => {
                model.club.as_ref().map_or("parametric", |c| &c.shaft.name).into()
            }
        }
    }
}

/// A shaft by name: a simulator's name, or a shaft file (a `.json` path).
pub fn parse_shaft(name: &str) -> Result<Shaft, Failure> {
    if name.ends_with(".json") {
        return Ok(Shaft::File(PathBuf::from(name)));
    }
    Simulator::from_name(name).map(Shaft::Named).map_err(|e| {
        Failure::Input(format!("{e}, or a shaft file (`.json`) to fly without a rebuild"))
    })
}

/// The shafts named (names and files, then `files`), in order and without repeats; the four
/// flexible shafts when none is named.
pub fn parse_shafts(names: &[String], files: &[PathBuf]) -> Result<Vec<Shaft>, Failure> {
    if names.is_empty() && files.is_empty() {
        return Ok(Simulator::FLEXIBLE.map(Shaft::Named).to_vec());
    }
    let mut list = Vec::new();
    let given = names.iter().map(|n| parse_shaft(n));
    for s in given.chain(files.iter().map(|f| Ok(Shaft::File(f.clone())))) {
        let s = s?;
        if !list.contains(&s) {
            list.push(s);
        }
    }
    Ok(list)
}

/// `shafts` flown with the club `change`: on the parametric simulator, the compiled ones from
/// the shaft files they were generated from (beside the model's). The rigid club's clubhead is
/// compiled in, so it cannot take another.
pub fn with_club(
    shafts: Vec<Shaft>,
    model: &model_spec::Model,
    change: &ClubChange,
) -> Result<Vec<Shaft>, Failure> {
    if change.is_empty() {
        return Ok(shafts);
    }
    let Some(club) = &model.club else {
        return Err(Failure::Input("the model has no club to change".into()));
    };
    shafts
        .into_iter()
        .map(|s| {
            let shaft = match s {
                Shaft::Named(Simulator::Rigid) => {
                    return Err(Failure::Input(
                        "the rigid club's length and clubhead are compiled in: a club file or \
                         the club flags fly the flexible shafts and shaft files"
                            .into(),
                    ));
                }
                Shaft::Named(Simulator::Parametric) => club.shaft_file.clone(),
                Shaft::Named(s) => club.shaft_file.with_file_name(format!("{}.json", s.name())),
                Shaft::File(path) | Shaft::Club { shaft: path, .. } => path,
            };
            Ok(Shaft::Club { shaft, change: change.clone() })
        })
        .collect()
}

/// The one shaft of a list made from one.
pub fn one(shafts: Vec<Shaft>) -> Shaft {
    let [shaft] = shafts.try_into().unwrap_or_else(|_| unreachable!("one shaft in, one out"));
    shaft
}
