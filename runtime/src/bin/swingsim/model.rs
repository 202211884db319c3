//! The model file a command reads, and what each command needs of it: gravity for a ball's
//! flight, a club, an objective and generators for a swing, and timings files for its
//! generators.

use nalgebra::Vector3;
use runtime::ball::ClubheadGeometry;
use runtime::muscle::MuscleSet;
use runtime::study::DEFAULT_START;
use serde_json::Value;
use std::path::{Path, PathBuf};

use crate::failure::{Failure, one_line};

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
    model_spec::load_model(&model_path(path)).map_err(|e| Failure::Input(one_line(&e.to_string())))
}

/// A model to fly a ball in: its gravity must pull down, or the ball never comes back to the
/// ground (the model file allows none, for the test bodies).
pub fn flight_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    let model = load_model(path)?;
    if model.gravity[2] < 0.0 {
        Ok(model)
    } else {
        Err(Failure::Input(format!(
            "{}: $.gravity_mps2: a ball's flight needs gravity with a downward (negative Z) \
             component, got {:?}",
            model_path(path).display(),
            model.gravity
        )))
    }
}

/// The model's clubhead (mass, principal inertia, CG depth behind the face centre) for a
/// strike, or the paper's 200 g head if the model has no club. The model file allows the
/// massless, depthless heads of its test bodies; a strike needs a head.
pub fn striking_head(model: &model_spec::Model, file: &Path) -> Result<ClubheadGeometry, Failure> {
    let Some(club) = &model.club else { return Ok(ClubheadGeometry::default()) };
    let head = &club.clubhead;
    // Drivers weigh about 0.2 kg and putters 0.35; the rules cap a driver's largest moment at
    // 5.9e-4 kg·m²; a driver's CG lies 20–40 mm behind its face. Each range is wider by far.
    let path = "$.club.clubhead";
    let what = "a striking clubhead's";
    let check = |field: String, value: f64, range: (f64, f64), unit: &str| {
        model_spec::within(file, &format!("{path}.{field}"), value, range, unit, what)
            .map_err(|e| Failure::Input(e.to_string()))
    };
    check("mass_kg".into(), head.mass, (0.05, 1.0), "kg")?;
    check("face_centre_depth_m".into(), head.face_centre_depth, (0.005, 0.1), "m")?;
    for (k, moment) in head.principal_inertia.iter().enumerate() {
        check(format!("principal_inertia_kgm2[{k}]"), *moment, (1e-5, 1e-2), "kg·m²")?;
    }
    Ok(ClubheadGeometry {
        mass_kg: head.mass,
        principal_inertia_kg_m2: Vector3::from(head.principal_inertia),
        cg_depth_m: head.face_centre_depth,
        ..ClubheadGeometry::default()
    })
}

/// A model to swing: gravity for the ball's flight, a club, an objective (the time limit and
/// the impact's bands) and torque generators to drive it, and no prescribed motions (a
/// passive model is valid for `ball` and `flight`, a driven one for the spin-up benchmark,
/// but neither has a swing to time).
pub fn swing_model(path: Option<&Path>) -> Result<model_spec::Model, Failure> {
    // Every swing ends in a ball's flight.
    let model = flight_model(path)?;
    let refuse = |json_path: &str, why: &str| {
        Failure::Input(format!("{}: {json_path}: {why}", model_path(path).display()))
    };
    if model.club.is_none() {
        return Err(refuse("$.club", "the model has no club to swing"));
    }
    if model.objective.is_none() {
        return Err(refuse(
            "$.objective",
            "the model has no objective, which holds the swing's time limit and its bands",
        ));
    }
    if model.torque_generators.is_empty() {
        return Err(refuse(
            "$.torque_generators",
            "the model has no torque generators, so there is no swing to time",
        ));
    }
    if !model.drives.is_empty() {
        return Err(refuse(
            "$.drives",
            "a swing moves its joints by torque generators only; prescribed motions are for \
             the spin-up benchmark",
        ));
    }
    Ok(model)
}

/// The default start's timings, which are for the reference golfer's four generators;
/// `remedy` says how to give others.
pub fn default_start(model: &model_spec::Model, remedy: &str) -> Result<Vec<f64>, Failure> {
    let generators = model.torque_generators.len();
    if 2 * generators == DEFAULT_START.len() {
        Ok(DEFAULT_START.to_vec())
    } else {
        Err(Failure::Input(format!(
            "the default start times the reference golfer's {} torque generators and the model \
             has {generators}: {remedy} (two timings per generator)",
            DEFAULT_START.len() / 2
        )))
    }
}

/// An object holding timings among other fields, as `optimize --save` and `--json` write them.
#[derive(serde::Deserialize)]
struct TimingsRecord {
    timings: Option<Value>,
}

/// Timings from a JSON file: `[…8 numbers…]` or `{"timings": […]}`, checked against the model's
/// generators (two per generator, `0 ≤ t_on ≤ t_off`) here so that the error names the file.
pub fn read_timings(path: &Path, model: &model_spec::Model) -> Result<Vec<f64>, Failure> {
    let bad = |m: String| Failure::Input(format!("{}: {m}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    // A byte-order mark is accepted, as in model files.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let value: Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    let (list, at) = match value {
        // Read again as a record so that a second `timings` is refused, not silently taken.
        Value::Object(_) => (
            serde_json::from_str::<TimingsRecord>(text)
                .map_err(|e| bad(e.to_string()))?
                .timings
                .unwrap_or(Value::Null),
            "$.timings",
        ),
        other => (other, "$"),
    };
    let array = list.as_array().ok_or_else(|| {
        bad(format!("{at}: expected an array of numbers or an object with `timings`"))
    })?;
    let numbers = array
        .iter()
        .enumerate()
        .map(|(i, v)| v.as_f64().ok_or_else(|| bad(format!("{at}[{i}]: {v} is not a number"))))
        .collect::<Result<Vec<f64>, _>>()?;
    MuscleSet::new(&model.torque_generators)
        .timings(&numbers)
        .map_err(|e| bad(format!("{at}: {e}")))?;
    Ok(numbers)
}
