//! A swing as the front ends report it: named fields (the CLI's table, `--json` and
//! `results.json`, the Python module's dicts), and the time series as CSV.

use serde_json::{Value, json};
use std::fmt::Write as _;

use crate::ball::{Flight, Launch};
use crate::simulator::Outcome;

/// A swing reported: named fields in reporting order (JSON objects sort them by name) and the
/// time series as CSV.
pub struct SwingReport {
    /// The fields, in reporting order.
    pub fields: Vec<(&'static str, Value)>,
    /// The time series.
    pub csv: String,
}

impl SwingReport {
    /// The field named `key`.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.fields.iter().find(|(k, _)| *k == key).map(|(_, v)| v)
    }

    /// The fields as one JSON object.
    pub fn to_json(&self) -> Value {
        Value::Object(self.fields.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
    }
}

/// The report of a swing.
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
    for (k, v) in flight_fields(launch_fields(&o.ball.launch), &o.ball.flight) {
        put(k, json!(v));
    }
    SwingReport { fields, csv: timeseries_csv(o) }
}

/// Radians per second in one revolution per minute.
pub const RPM: f64 = std::f64::consts::PI / 30.0;

/// A launch's fields, spins in rpm and angles in degrees.
pub fn launch_fields(l: &Launch) -> Vec<(&'static str, f64)> {
    vec![
        ("ball_speed_mps", l.ball_speed_mps),
        ("launch_angle_deg", l.launch_angle_rad.to_degrees()),
        ("launch_direction_deg", l.launch_direction_rad.to_degrees()),
        ("backspin_rpm", l.backspin_radps / RPM),
        ("sidespin_rpm", l.sidespin_radps / RPM),
    ]
}

/// `fields` followed by the flight's.
pub fn flight_fields(mut fields: Vec<(&'static str, f64)>, f: &Flight) -> Vec<(&'static str, f64)> {
    fields.extend([
        ("carry_m", f.carry_m),
        ("lateral_m", f.lateral_m),
        ("apex_m", f.apex_m),
        ("landing_angle_deg", f.landing_angle_rad.to_degrees()),
        ("flight_time_s", f.flight_time_s),
    ]);
    fields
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
        let row = std::iter::once(t.times[i])
            .chain(t.q[i].iter().copied())
            .chain(t.u[i].iter().copied())
            .chain(t.torques[i].iter().copied())
            .chain([clubhead_speed(head)])
            .chain(head.face_centre)
            .chain([t.tip_deflection[i]]);
        let cells: Vec<String> = row.map(|x| x.to_string()).collect();
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    csv
}

/// The speed of the clubhead's centre of mass (m/s), as the time series reports it.
pub fn clubhead_speed(head: &generated::ClubheadState) -> f64 {
    head.com_velocity.iter().map(|x| x * x).sum::<f64>().sqrt()
}
