//! `swingsim ball`: impact and flight from the clubhead's conditions at impact.

use runtime::command::{Failure, Strike, strike_ball};
use std::path::PathBuf;

use crate::flight::print_flight;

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
        model,
        json,
    } = args;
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
    print_flight(&strike_ball(&strike, model.as_deref())?, json);
    Ok(())
}
