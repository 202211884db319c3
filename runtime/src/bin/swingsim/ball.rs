//! `swingsim ball`: impact and flight from the clubhead's conditions at impact.

use runtime::ball::{
    BallSetup, ClubheadAtImpact, ClubheadConditions, ClubheadGeometry, MAX_CONTACT_TOE_M,
    MAX_CONTACT_UP_M, MIN_FACE_RADIUS_M, solve_impact,
};
use runtime::clubhead::striking_head;
use std::path::PathBuf;

use crate::args::{angle, finite, speed_within};
use crate::failure::Failure;
use crate::flight::{fly, launch_fields, print_flight};
use crate::model::flight_model;

/// The flags of `swingsim ball`.
#[derive(clap::Args)]
pub struct BallArgs {
    /// Clubhead CM speed (m/s).
    #[arg(long, allow_hyphen_values = true)]
    speed_mps: f64,
    /// Dynamic loft: elevation of the face normal (degrees).
    #[arg(long, allow_hyphen_values = true)]
    loft_deg: f64,
    /// Attack angle: elevation of the clubhead velocity, positive up (degrees).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    attack_deg: f64,
    /// Face angle: horizontal direction of the face normal, positive open/right (degrees).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    face_deg: f64,
    /// Path angle: horizontal direction of the velocity, positive right (degrees).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    path_deg: f64,
    /// Contact point from the face centre toward the toe, negative toward the heel (m).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    contact_toe_m: f64,
    /// Contact point from the face centre up toward the crown, negative down (m).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    contact_up_m: f64,
    /// Bulge radius of the face, heel to toe (m); default flat.
    #[arg(long, allow_hyphen_values = true)]
    bulge_m: Option<f64>,
    /// Roll radius of the face, sole to crown (m); default flat.
    #[arg(long, allow_hyphen_values = true)]
    roll_m: Option<f64>,
    /// Model file whose clubhead, `ball` section (ball, restitution, friction, air,
    /// coefficient model) and gravity are used; default: the workspace's
    /// model-spec/models/golfer.json.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    json: bool,
}

/// Fastest clubhead for `swingsim ball` (m/s): long drivers swing at about 67 m/s (150 mph),
/// and a head at 100 m/s would launch the ball near the flight's Mach 0.5 limit.
const MAX_CLUBHEAD_SPEED_MPS: f64 = 100.0;

pub fn run(args: BallArgs) -> Result<(), Failure> {
    let BallArgs {
        speed_mps,
        loft_deg,
        attack_deg,
        face_deg,
        path_deg,
        contact_toe_m,
        contact_up_m,
        bulge_m,
        roll_m,
        model: model_arg,
        json,
    } = args;
    speed_within("speed-mps", speed_mps, MAX_CLUBHEAD_SPEED_MPS, "faster than any golfer swings")?;
    // Half the largest head the rules allow: beyond, the ball misses the face.
    let on_face = |name: &str, value: f64, max: f64| {
        if finite(name, value)?.abs() <= max {
            Ok(value)
        } else {
            Err(Failure::Input(format!(
                "--{name} must lie within ±{max} m, half the rules' largest clubhead"
            )))
        }
    };
    let conditions = ClubheadConditions {
        speed_mps,
        dynamic_loft_rad: angle("loft-deg", loft_deg)?,
        attack_angle_rad: angle("attack-deg", attack_deg)?,
        face_angle_rad: angle("face-deg", face_deg)?,
        path_angle_rad: angle("path-deg", path_deg)?,
        contact_toe_m: on_face("contact-toe-m", contact_toe_m, MAX_CONTACT_TOE_M)?,
        contact_up_m: on_face("contact-up-m", contact_up_m, MAX_CONTACT_UP_M)?,
    };
    let radius = |name: &str, value: Option<f64>| match value {
        Some(r) if finite(name, r)? < MIN_FACE_RADIUS_M => Err(Failure::Input(format!(
            "--{name} must be at least {MIN_FACE_RADIUS_M} m (drivers' faces curve with \
             0.2-0.4 m)"
        ))),
        _ => Ok(value),
    };
    let model = flight_model(model_arg.as_deref())?;
    let head = striking_head(&model).map_err(|e| Failure::Input(e.to_string()))?;
    let geometry = ClubheadGeometry {
        bulge_radius_m: radius("bulge-m", bulge_m)?,
        roll_radius_m: radius("roll-m", roll_m)?,
        ..head
    };
    let club = ClubheadAtImpact::from_conditions(&conditions, &geometry)
        .map_err(|e| Failure::Input(e.to_string()))?;
    let setup = BallSetup::of(&model);
    // Every input of the strike is the command line's or the model file's.
    let launch = solve_impact(&club, &setup.properties, &setup.impact)
        .map_err(|e| Failure::Input(format!("impact: {e}")))?;
    let flight = fly(&launch.ball_velocity_mps, &launch.ball_spin_radps, &setup)?;
    print_flight(launch_fields(&launch), &flight, json);
    Ok(())
}
