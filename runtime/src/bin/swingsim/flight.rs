//! `swingsim flight`: the ball's flight alone from launch conditions, and the flight's report
//! that `ball` shares.

use nalgebra::Vector3;
use runtime::ball::{
    BallSetup, Flight, FlightError, Launch, MAX_LAUNCH_SPEED_MPS, simulate_flight,
};
use serde_json::{Value, json};
use std::path::PathBuf;

use crate::args::{angle, finite, speed_within};
use crate::failure::Failure;
use crate::model::flight_model;

/// The flags of `swingsim flight`.
#[derive(clap::Args)]
pub struct FlightArgs {
    /// Ball speed (m/s).
    #[arg(long, allow_hyphen_values = true)]
    ball_speed_mps: f64,
    /// Launch angle above the horizontal (degrees).
    #[arg(long, allow_hyphen_values = true)]
    launch_deg: f64,
    /// Launch direction, positive right of the target (degrees).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    direction_deg: f64,
    /// Backspin (rpm).
    #[arg(long, allow_hyphen_values = true)]
    backspin_rpm: f64,
    /// Sidespin, positive curving right (rpm).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    sidespin_rpm: f64,
    /// Model file whose `ball` section and gravity are used; default: the workspace's
    /// model-spec/models/golfer.json.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(args: FlightArgs) -> Result<(), Failure> {
    let FlightArgs {
        ball_speed_mps,
        launch_deg,
        direction_deg,
        backspin_rpm,
        sidespin_rpm,
        model,
        json,
    } = args;
    speed_within(
        "ball-speed-mps",
        ball_speed_mps,
        MAX_LAUNCH_SPEED_MPS,
        "Mach 0.5: the coefficient models are incompressible",
    )?;
    let elevation = angle("launch-deg", launch_deg)?;
    let direction = angle("direction-deg", direction_deg)?;
    let back = finite("backspin-rpm", backspin_rpm)? * RPM;
    let side = finite("sidespin-rpm", sidespin_rpm)? * RPM;
    // Direction positive toward −Y; backspin about ĥ × Z, sidespin −ω_z (curves right).
    let h = Vector3::new(direction.cos(), -direction.sin(), 0.0);
    let velocity = ball_speed_mps * (elevation.cos() * h + elevation.sin() * Vector3::z());
    let spin = back * h.cross(&Vector3::z()) - side * Vector3::z();
    let flight = fly(&velocity, &spin, &BallSetup::of(&flight_model(model.as_deref())?))?;
    let fields = vec![
        ("ball_speed_mps", ball_speed_mps),
        ("launch_angle_deg", launch_deg),
        ("launch_direction_deg", direction_deg),
        ("backspin_rpm", backspin_rpm),
        ("sidespin_rpm", sidespin_rpm),
    ];
    print_flight(fields, &flight, json);
    Ok(())
}

pub const RPM: f64 = std::f64::consts::PI / 30.0;

pub fn fly(v: &Vector3<f64>, w: &Vector3<f64>, setup: &BallSetup) -> Result<Flight, Failure> {
    simulate_flight(v, w, &setup.properties, &setup.flight).map_err(|e| match e {
        // The model's parameters are validated when it is read: what remains is the launch.
        FlightError::InvalidParameter { .. } => Failure::Input(format!("flight: {e}")),
        _ => Failure::Run(format!("flight: {e}")),
    })
}

pub fn launch_fields(l: &Launch) -> Vec<(&'static str, f64)> {
    vec![
        ("ball_speed_mps", l.ball_speed_mps),
        ("launch_angle_deg", l.launch_angle_rad.to_degrees()),
        ("launch_direction_deg", l.launch_direction_rad.to_degrees()),
        ("backspin_rpm", l.backspin_radps / RPM),
        ("sidespin_rpm", l.sidespin_radps / RPM),
    ]
}

/// Prints `fields` and the flight's, as a table or one JSON object.
pub fn print_flight(mut fields: Vec<(&'static str, f64)>, f: &Flight, json: bool) {
    fields.extend([
        ("carry_m", f.carry_m),
        ("lateral_m", f.lateral_m),
        ("apex_m", f.apex_m),
        ("landing_angle_deg", f.landing_angle_rad.to_degrees()),
        ("flight_time_s", f.flight_time_s),
    ]);
    if json {
        let object: serde_json::Map<String, Value> =
            fields.iter().map(|(k, v)| (k.to_string(), json!(v))).collect();
        say!("{}", Value::Object(object));
    } else {
        for (k, v) in fields {
            say!("{k:<22} {v:>10.3}");
        }
    }
}
