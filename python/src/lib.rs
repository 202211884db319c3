//! `swingsim._native`: the `swingsim` command line's commands as Python functions. Each
//! computes with the same library calls as its command (`runtime::command`,
//! `runtime::report`, `runtime::sweep`), so it returns the fields the command prints with
//! `--json`, bit for bit, and fails with the message the command prints. The package
//! `swingsim` (Python) wraps these functions with keyword defaults, docstrings and NumPy
//! arrays; this module does the computing, with the GIL released.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use runtime::command::{
    Failure, GoalName, LaunchConditions, OptimizerName, Search, Strike, default_start, fly_ball,
    goal, model_path, parse_shaft, parse_shafts, prepare, read_timings as timings_file, shaft_path,
    spec_figures, strike_ball, swing_model, visible,
};
use runtime::report::{SwingReport, clubhead_speed};
use runtime::simulator::{Job, Outcome};
use runtime::sweep::{JobEntry, finished, read_jobs, run_job};
use serde_json::Value;
use std::path::PathBuf;

/// A failure raised as the exception of `swingsim.errors` for its kind, with the command
/// line's one-line message.
fn raise(py: Python<'_>, failure: Failure) -> PyErr {
    let raised = (|| -> PyResult<PyErr> {
        let errors = py.import("swingsim.errors")?;
        let message = visible(failure.message());
        let error = match &failure {
            Failure::Input(_) => errors.getattr("InputError")?.call1((message,))?,
            Failure::Run(_) => errors.getattr("RunError")?.call1((message,))?,
            Failure::Model { file, path, .. } => {
                errors.getattr("ModelError")?.call1((message, file.clone(), path.clone()))?
            }
            Failure::Swing { time_s, .. } => {
                errors.getattr("SwingError")?.call1((message, *time_s))?
            }
        };
        Ok(PyErr::from_value(error))
    })();
    raised.unwrap_or_else(|e| e)
}

/// A JSON value as the Python object `json.loads` would give for its text.
fn to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) => u.into_pyobject(py)?.into_any(),
            (None, Some(i)) => i.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, to_py(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// A swing's report as a dict in reporting order, with its time series under `series`.
fn swing_dict<'py>(
    py: Python<'py>,
    report: &SwingReport,
    outcome: &Outcome,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (k, v) in &report.fields {
        dict.set_item(*k, to_py(py, v)?)?;
    }
    let series = PyDict::new(py);
    series.set_item("coordinates", outcome.coordinates.clone())?;
    if let Some(s) = &outcome.series {
        series.set_item("t", s.times.clone())?;
        series.set_item("q", s.q.clone())?;
        series.set_item("u", s.u.clone())?;
        series.set_item("torques", s.torques.clone())?;
        let speed: Vec<f64> = s.clubhead.iter().map(clubhead_speed).collect();
        series.set_item("clubhead_speed_mps", speed)?;
        let face: Vec<[f64; 3]> = s.clubhead.iter().map(|h| h.face_centre).collect();
        series.set_item("face_centre_m", face)?;
        series.set_item("tip_deflection_m", s.tip_deflection.clone())?;
    }
    dict.set_item("series", series)?;
    Ok(dict)
}

/// Named fields as a dict, in order.
fn fields_dict<'py>(py: Python<'py>, fields: &[(&str, f64)]) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (k, v) in fields {
        dict.set_item(*k, *v)?;
    }
    Ok(dict)
}

/// The checked model file: its path (the default golfer's for `None`), name and generators.
#[pyfunction]
#[pyo3(signature = (path=None))]
fn load_model(py: Python<'_>, path: Option<PathBuf>) -> PyResult<Bound<'_, PyDict>> {
    let file = model_path(path.as_deref());
    let model =
        py.detach(|| runtime::command::flight_model(path.as_deref())).map_err(|f| raise(py, f))?;
    let dict = PyDict::new(py);
    dict.set_item("path", file)?;
    dict.set_item("name", &model.name)?;
    let generators: Vec<&str> = model.torque_generators.iter().map(|g| g.name.as_str()).collect();
    dict.set_item("generators", generators)?;
    dict.set_item("shaft", model.club.as_ref().map(|c| c.shaft.name.clone()))?;
    Ok(dict)
}

fn goal_name(name: &str) -> PyResult<GoalName> {
    match name {
        "clubhead" => Ok(GoalName::Clubhead),
        "carry" => Ok(GoalName::Carry),
        other => Err(PyValueError::new_err(format!(
            "objective must be \"clubhead\" or \"carry\", got {other:?}"
        ))),
    }
}

fn optimizer_name(name: &str) -> PyResult<OptimizerName> {
    match name {
        "cobyla" => Ok(OptimizerName::Cobyla),
        "nelder-mead" => Ok(OptimizerName::NelderMead),
        "sqp" => Ok(OptimizerName::Sqp),
        other => Err(PyValueError::new_err(format!(
            "optimizer must be \"cobyla\", \"nelder-mead\" or \"sqp\", got {other:?}"
        ))),
    }
}

/// The timings in a timings file, for the model's generators.
#[pyfunction]
#[pyo3(signature = (path, model=None))]
fn read_timings(py: Python<'_>, path: PathBuf, model: Option<PathBuf>) -> PyResult<Vec<f64>> {
    py.detach(|| {
        let model = swing_model(model.as_deref())?;
        timings_file(&path, &model)
    })
    .map_err(|f| raise(py, f))
}

/// One swing with the given timings on one shaft.
#[pyfunction]
#[pyo3(signature = (timings, shaft, model=None))]
fn simulate<'py>(
    py: Python<'py>,
    timings: Vec<f64>,
    shaft: &str,
    model: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let shaft = shaft.to_owned();
    let run = py
        .detach(|| {
            let shaft = parse_shaft(&shaft)?;
            let model = swing_model(model.as_deref())?;
            let job = Job::Simulate(timings);
            prepare(&[shaft], &model, &job)?.run(&job, &|_, _| {})
        })
        .map_err(|f| raise(py, f))?;
    let run = &run[0];
    swing_dict(py, &run.report, &run.outcome)
}

/// The search settings of `optimize`, `compare` and `fit`.
struct SearchSettings {
    objective: GoalName,
    lateral_weight: f64,
    search: Search,
}

impl SearchSettings {
    fn new(
        objective: &str,
        lateral_weight: f64,
        optimizer: &str,
        restarts: Option<usize>,
        tol_x_s: Option<f64>,
        tol_fun: Option<f64>,
    ) -> PyResult<Self> {
        Ok(Self {
            objective: goal_name(objective)?,
            lateral_weight,
            search: Search { optimizer: optimizer_name(optimizer)?, restarts, tol_x_s, tol_fun },
        })
    }

    /// The optimisation job from `start`, checked in the command line's order.
    fn job(&self, start: Vec<f64>) -> Result<Job, Failure> {
        Ok(Job::Optimize {
            start,
            optimizer: self.search.optimizer()?,
            goal: goal(self.objective, self.lateral_weight)?,
        })
    }
}

/// One shaft's timings optimised.
#[pyfunction]
#[pyo3(signature = (shaft, model, start, objective, lateral_weight, optimizer, restarts, tol_x_s, tol_fun))]
#[allow(clippy::too_many_arguments)]
fn optimize<'py>(
    py: Python<'py>,
    shaft: &str,
    model: Option<PathBuf>,
    start: Option<Vec<f64>>,
    objective: &str,
    lateral_weight: f64,
    optimizer: &str,
    restarts: Option<usize>,
    tol_x_s: Option<f64>,
    tol_fun: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let settings =
        SearchSettings::new(objective, lateral_weight, optimizer, restarts, tol_x_s, tol_fun)?;
    let shaft = shaft.to_owned();
    let run = py
        .detach(|| {
            let shaft = parse_shaft(&shaft)?;
            let model = swing_model(model.as_deref())?;
            let start = match start {
                Some(start) => start,
                None => default_start(&model, "give `start`")?,
            };
            let job = settings.job(start)?;
            prepare(&[shaft], &model, &job)?.run(&job, &|_, _| {})
        })
        .map_err(|f| raise(py, f))?;
    let run = &run[0];
    swing_dict(py, &run.report, &run.outcome)
}

/// The shafts optimised in parallel, one dict each.
#[pyfunction]
#[pyo3(signature = (shafts, shaft_files, model, objective, lateral_weight, optimizer, restarts, tol_x_s, tol_fun))]
#[allow(clippy::too_many_arguments)]
fn compare<'py>(
    py: Python<'py>,
    shafts: Vec<String>,
    shaft_files: Vec<PathBuf>,
    model: Option<PathBuf>,
    objective: &str,
    lateral_weight: f64,
    optimizer: &str,
    restarts: Option<usize>,
    tol_x_s: Option<f64>,
    tol_fun: Option<f64>,
) -> PyResult<Bound<'py, PyList>> {
    let settings =
        SearchSettings::new(objective, lateral_weight, optimizer, restarts, tol_x_s, tol_fun)?;
    let runs = py
        .detach(|| {
            let shafts = parse_shafts(&shafts, &shaft_files)?;
            let model = swing_model(model.as_deref())?;
            let job =
                settings.job(default_start(&model, "optimise it with `optimize(start=…)`")?)?;
            prepare(&shafts, &model, &job)?.run(&job, &|_, _| {})
        })
        .map_err(|f| raise(py, f))?;
    let list = PyList::empty(py);
    for run in &runs {
        list.append(swing_dict(py, &run.report, &run.outcome)?)?;
    }
    Ok(list)
}

/// Golfers of other strengths: every shaft optimised for every golfer, and each golfer's best
/// shaft, as `fit.json`'s objects.
#[pyfunction]
#[pyo3(signature = (strengths, shafts, model, objective, lateral_weight, optimizer, restarts, tol_x_s, tol_fun))]
#[allow(clippy::too_many_arguments)]
fn fit<'py>(
    py: Python<'py>,
    strengths: Vec<f64>,
    shafts: Vec<String>,
    model: Option<PathBuf>,
    objective: &str,
    lateral_weight: f64,
    optimizer: &str,
    restarts: Option<usize>,
    tol_x_s: Option<f64>,
    tol_fun: Option<f64>,
) -> PyResult<Bound<'py, PyList>> {
    let settings =
        SearchSettings::new(objective, lateral_weight, optimizer, restarts, tol_x_s, tol_fun)?;
    let golfers = py
        .detach(|| {
            let shafts = parse_shafts(&shafts, &[])?;
            let model = swing_model(model.as_deref())?;
            let job =
                settings.job(default_start(&model, "optimise it with `optimize(start=…)`")?)?;
            let golfers = strengths
                .iter()
                .map(|&s| {
                    runtime::fit::with_strength(&model, s)
                        .map_err(|e| Failure::Input(e.to_string()))
                })
                .collect::<Result<Vec<_>, _>>()?;
            let mut results = Vec::new();
            for (golfer, &strength) in golfers.iter().zip(&strengths) {
                let runs = prepare(&shafts, golfer, &job)
                    .and_then(|p| p.run(&job, &|_, _| {}))
                    .map_err(|f| f.within(&format!("strength {strength}")))?;
                results.push((strength, runs));
            }
            Ok(results)
        })
        .map_err(|f| raise(py, f))?;
    let list = PyList::empty(py);
    for (strength, runs) in &golfers {
        let best = runtime::fit::best_shaft(runs.iter().map(|r| &r.outcome));
        let dict = PyDict::new(py);
        dict.set_item("strength", *strength)?;
        dict.set_item("best_shaft", best)?;
        let swings = PyList::empty(py);
        for run in runs {
            swings.append(swing_dict(py, &run.report, &run.outcome)?)?;
        }
        dict.set_item("shafts", swings)?;
        list.append(dict)?;
    }
    Ok(list)
}

/// Impact and flight from the clubhead's conditions at impact.
#[pyfunction]
#[pyo3(signature = (speed_mps, loft_deg, attack_deg, face_deg, path_deg, contact_toe_m, contact_up_m, bulge_m, roll_m, model))]
#[allow(clippy::too_many_arguments)]
fn ball(
    py: Python<'_>,
    speed_mps: f64,
    loft_deg: f64,
    attack_deg: f64,
    face_deg: f64,
    path_deg: f64,
    contact_toe_m: f64,
    contact_up_m: f64,
    bulge_m: Option<f64>,
    roll_m: Option<f64>,
    model: Option<PathBuf>,
) -> PyResult<Bound<'_, PyDict>> {
    let strike = Strike {
        speed_mps,
        loft_deg,
        attack_deg,
        face_deg,
        path_deg,
        contact_toe_m,
        contact_up_m,
        bulge_m,
        roll_m,
    };
    let fields = py.detach(|| strike_ball(&strike, model.as_deref())).map_err(|f| raise(py, f))?;
    fields_dict(py, &fields)
}

/// The flight alone from launch conditions.
#[pyfunction]
#[pyo3(signature = (ball_speed_mps, launch_deg, direction_deg, backspin_rpm, sidespin_rpm, model))]
fn flight(
    py: Python<'_>,
    ball_speed_mps: f64,
    launch_deg: f64,
    direction_deg: f64,
    backspin_rpm: f64,
    sidespin_rpm: f64,
    model: Option<PathBuf>,
) -> PyResult<Bound<'_, PyDict>> {
    let launch =
        LaunchConditions { ball_speed_mps, launch_deg, direction_deg, backspin_rpm, sidespin_rpm };
    let fields = py.detach(|| fly_ball(&launch, model.as_deref())).map_err(|f| raise(py, f))?;
    fields_dict(py, &fields)
}

/// A shaft's spec-sheet figures: a shipped shaft's name or a shaft file.
#[pyfunction]
fn shaft<'py>(py: Python<'py>, shaft: &str) -> PyResult<Bound<'py, PyAny>> {
    let arg = shaft.to_owned();
    let figures = py
        .detach(|| {
            let path = shaft_path(&arg)?;
            let shaft = model_spec::load_shaft(&path)?;
            spec_figures(&shaft, &path)
        })
        .map_err(|f| raise(py, f))?;
    to_py(py, &figures)
}

/// The jobs of a sweep file: (line, id, the job as JSON text) each.
#[pyfunction]
fn sweep_jobs(py: Python<'_>, jobs: PathBuf) -> PyResult<Vec<(usize, String, String)>> {
    let entries = py.detach(|| read_jobs(&jobs)).map_err(|f| raise(py, f))?;
    Ok(entries.into_iter().map(|e| (e.line, e.id, e.spec.to_string())).collect())
}

/// The ids already in a sweep's results file (a partial last line is removed).
#[pyfunction]
fn sweep_finished(py: Python<'_>, jobs: PathBuf, out: PathBuf) -> PyResult<Vec<String>> {
    py.detach(|| finished(&jobs, &out)).map_err(|f| raise(py, f))
}

/// One job's result line (without its newline), and whether it is an error line.
#[pyfunction]
fn sweep_job(
    py: Python<'_>,
    jobs: PathBuf,
    line: usize,
    id: String,
    spec: &str,
) -> PyResult<(String, bool)> {
    let spec: Value = serde_json::from_str(spec)
        .map_err(|e| PyValueError::new_err(format!("spec is not a JSON object: {e}")))?;
    let entry = JobEntry { line, id, spec };
    let result = py.detach(|| run_job(&jobs, &entry));
    Ok((result.text, result.failed))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(load_model, m)?)?;
    m.add_function(wrap_pyfunction!(read_timings, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_function(wrap_pyfunction!(ball, m)?)?;
    m.add_function(wrap_pyfunction!(flight, m)?)?;
    m.add_function(wrap_pyfunction!(shaft, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_jobs, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_finished, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_job, m)?)?;
    Ok(())
}
