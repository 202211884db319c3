//! A swing as the CLI reports it: named fields (the table, `--json` and `results.json`), the
//! time series as CSV, and the files `compare`, `fit` and `--out` write.

use runtime::page::{self, Golfer, PageError};
use runtime::simulator::Outcome;
use serde_json::{Value, json};
use std::fmt::Write as _;

use crate::execute::Run;
use crate::failure::Failure;
use crate::flight::launch_fields;
use crate::output::Output;

/// A swing reported: named fields in reporting order (JSON objects sort them by name) and the
/// time series as CSV.
pub struct SwingReport {
    pub fields: Vec<(&'static str, Value)>,
    pub csv: String,
}

impl SwingReport {
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.fields.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    pub fn to_json(&self) -> Value {
        Value::Object(self.fields.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
    }
}

pub fn report_of(o: &Outcome) -> SwingReport {
    let m = &o.metrics;
    let mut fields = Vec::new();
    let mut put = |k: &'static str, v: Value| fields.push((k, v));
    put("shaft", json!(o.shaft));
    put("impact_time_s", json!(o.impact_time));
    put("clubhead_speed_mps", json!(m.speed));
    put("attack_angle_deg", json!(m.attack_angle.to_degrees()));
    put("path_angle_deg", json!(m.path_angle.to_degrees()));
    put("face_angle_deg", json!(m.face_angle.to_degrees()));
    put("dynamic_loft_deg", json!(m.dynamic_loft.to_degrees()));
    put("face_offset_y_m", json!(m.face_offset_y));
    put("face_offset_z_m", json!(m.face_offset_z));
    put("face_offset_m", json!(m.face_offset()));
    put("max_tip_deflection_m", json!(o.objective.max_tip_deflection));
    put("initial_tip_deflection_m", json!(o.initial_tip_deflection_m));
    put("feasible", json!(o.objective.feasible));
    put("objective", json!(o.objective.value));
    put("goal", json!(o.goal.name()));
    put("score", json!(o.score));
    put("timings", json!(o.timings));
    let rhs = o.optimization.map_or(o.stats.rhs_evaluations, |s| s.rhs_evaluations);
    put("rhs_evaluations", json!(rhs));
    put("swing_rhs_evaluations", json!(o.stats.rhs_evaluations));
    put("swing_steps", json!(o.stats.accepted_steps + o.stats.rejected_steps));
    if let Some(s) = &o.optimization {
        put("optimizer", json!(s.optimizer));
        put("swings", json!(s.evaluations));
        put("objective_evaluations", json!(s.evaluations));
        put("feasibility_evaluations", json!(s.feasibility_evaluations));
        put("restarts", json!(s.restarts));
    }
    for (k, v) in launch_fields(&o.ball.launch) {
        put(k, json!(v));
    }
    put("carry_m", json!(o.ball.flight.carry_m));
    put("lateral_m", json!(o.ball.flight.lateral_m));
    put("apex_m", json!(o.ball.flight.apex_m));
    put("landing_angle_deg", json!(o.ball.flight.landing_angle_rad.to_degrees()));
    put("flight_time_s", json!(o.ball.flight.flight_time_s));
    SwingReport { fields, csv: timeseries_csv(o) }
}

/// Units of a coordinate, its rate and its generalized force in column names. The generator
/// names the shaft's coordinates `shaft_{stretch,twist,bend_toe,bend_face}_k`: stretch and
/// bending are displacements of the tip section (m, m/s, N), twist and the joints angles
/// (rad, rad/s, N·m).
fn coordinate_units(name: &str) -> [&'static str; 3] {
    if name.starts_with("shaft_stretch_") || name.starts_with("shaft_bend_") {
        ["m", "mps", "n"]
    } else {
        ["rad", "radps", "nm"]
    }
}

/// The recorded trajectory as CSV: time, coordinates, rates, generator torques, the clubhead's
/// speed and face-centre position, and the shaft tip deflection.
fn timeseries_csv(o: &Outcome) -> String {
    let mut csv = String::from("t_s");
    for (k, prefix) in ["q", "u", "tau"].into_iter().enumerate() {
        for name in &o.coordinates {
            let unit = coordinate_units(name)[k];
            write!(csv, ",{prefix}_{name}_{unit}").expect("writing to a String cannot fail");
        }
    }
    csv.push_str(",clubhead_speed_mps,face_x_m,face_y_m,face_z_m,tip_deflection_m\n");
    let Some(t) = &o.series else { return csv };
    for i in 0..t.times.len() {
        let head = &t.clubhead[i];
        let speed = head.com_velocity.iter().map(|x| x * x).sum::<f64>().sqrt();
        let row = std::iter::once(t.times[i])
            .chain(t.q[i].iter().copied())
            .chain(t.u[i].iter().copied())
            .chain(t.torques[i].iter().copied())
            .chain([speed])
            .chain(head.face_centre)
            .chain([t.tip_deflection[i]]);
        let cells: Vec<String> = row.map(|x| x.to_string()).collect();
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    csv
}

/// Writes `results.json`, each shaft's time series, the plots of `runs`, the swing page, its
/// filmstrip and GIF into `output` and moves them into place; returns the JSON objects
/// written. `model` is the golfer the runs swung.
pub fn write_results(
    output: Output,
    runs: &[Run],
    model: &model_spec::Model,
) -> Result<Vec<Value>, Failure> {
    let results: Vec<Value> = runs.iter().map(|r| r.report.to_json()).collect();
    output.write(
        "results.json",
        &(serde_json::to_string_pretty(&results).expect("JSON values serialise") + "\n"),
    )?;
    for run in runs {
        let name = &run.outcome.shaft;
        output.write(&format!("{name}_timeseries.csv"), &run.report.csv)?;
    }
    let outcomes: Vec<&Outcome> = runs.iter().map(|r| &r.outcome).collect();
    runtime::plot::write_plots(&outcomes, output.staging())
        .map_err(|e| Failure::Run(format!("plots: {e}")))?;
    write_swing(&output, &outcomes, model)?;
    output.commit()?;
    Ok(results)
}

pub fn print_swing(run: &Run, json: bool) {
    if json {
        say!("{}", run.report.to_json());
        return;
    }
    for (k, v) in &run.report.fields {
        match v {
            Value::Number(n) if n.is_f64() => {
                say!("{k:<22} {:>10.3}", n.as_f64().expect("an f64 number"))
            }
            other => say!("{k:<22} {other:>10}"),
        }
    }
}

/// `swing.html`, `swing_frames.{png,svg}` and `swing.gif` of `outcomes`.
pub fn write_swing(
    output: &Output,
    outcomes: &[&Outcome],
    model: &model_spec::Model,
) -> Result<(), Failure> {
    let failure = |e: PageError| Failure::Run(format!("swing page: {e}"));
    let golfer = Golfer::of(model);
    let scene = page::scene(outcomes, &golfer).map_err(failure)?;
    let names: Vec<&str> = outcomes.iter().map(|o| o.shaft.as_str()).collect();
    output.write("swing.html", &page::page(&scene, &format!("{} swing", names.join(", "))))?;
    page::write_filmstrip(output.staging(), outcomes, golfer.ball_radius_m).map_err(failure)?;
    let gif = output.staging().join("swing.gif");
    page::write_gif(&gif, outcomes, golfer.ball_radius_m).map_err(failure)
}
