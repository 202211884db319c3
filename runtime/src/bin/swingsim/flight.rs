//! `swingsim flight`: the ball's flight alone from launch conditions, and the flight's report
//! that `ball` shares.

use runtime::command::{Failure, LaunchConditions, fly_ball};
use serde_json::{Value, json};
use std::path::PathBuf;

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
    let launch =
        LaunchConditions { ball_speed_mps, launch_deg, direction_deg, backspin_rpm, sidespin_rpm };
    print_flight(&fly_ball(&launch, model.as_deref())?, json);
    Ok(())
}

/// Prints a flight's fields, as a table or one JSON object.
pub fn print_flight(fields: &[(&'static str, f64)], json: bool) {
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
