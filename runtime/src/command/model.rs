//! The model file a command reads, and what each command needs of it: gravity for a ball's
//! flight, a club, an objective and generators for a swing, and timings files for its
//! generators.

use std::path::{Path, PathBuf};

use super::failure::{Failure, model_failure};
use crate::swing::swing_sections;

/// The model file: the one given, else the workspace's golfer (named relative to the current
/// directory when that is the workspace, as in the README's commands). A `model-spec` in some
/// other current directory is not the workspace's and is not read.
pub fn model_path(path: Option<&Path>) -> PathBuf {
    const RELATIVE: &str = "model-spec/models/golfer.json";
    if let Some(p) = path {
        return p.to_owned();
    }
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let here = std::env::current_dir().and_then(|d| d.canonicalize());
    match (here, workspace.canonicalize()) {
        (Ok(here), Ok(root)) if here == root => PathBuf::from(RELATIVE),
        _ => workspace.join(RELATIVE),
    }
}

fn load_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    Ok(model_spec::load_model(&model_path(path))?)
}

/// A model to fly a ball in: its gravity must pull down, or the ball never comes back to the
/// ground (the model file allows none, for the test bodies).
pub fn flight_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    let model = load_model(path)?;
    if model.gravity[2] < 0.0 {
        Ok(model)
    } else {
        let file = model_path(path);
        Err(Failure::Model {
            message: format!(
                "{}: $.gravity_mps2: a ball's flight needs gravity with a downward (negative Z) \
                 component, got {:?}",
                file.display(),
                model.gravity
            ),
            file,
            path: "$.gravity_mps2".into(),
        })
    }
}

/// A model to swing: gravity for the ball's flight, and the sections of a swing
/// ([`swing_sections`]).
pub fn swing_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    // Every swing ends in a ball's flight.
    let model = flight_model(path)?;
    swing_sections(&model).map_err(|e| model_failure(&e, e.to_string()))?;
    Ok(model)
}

/// The default start's timings for `model`; `remedy` says how to give others.
pub fn default_start(model: &model_spec::Model, remedy: &str) -> Result<Vec<f64>, Failure> {
    crate::study::default_start(model)
        .map_err(|e| Failure::Input(format!("{e}: {remedy} (two timings per generator)")))
}

/// The timings in the file at `path` for `model`'s generators.
pub fn read_timings(path: &Path, model: &model_spec::Model) -> Result<Vec<f64>, Failure> {
    crate::timings::read_timings(path, model).map_err(|e| Failure::Input(e.to_string()))
}
