//! A ball struck from clubhead conditions at impact, and a ball flown from launch conditions,
//! with the checks on their settings.

use nalgebra::Vector3;
use std::path::Path;

use super::checks::{angle, finite, speed_within};
use super::failure::Failure;
use super::model::flight_model;
use crate::ball::{
    BallSetup, ClubheadAtImpact, ClubheadConditions, ClubheadGeometry, Flight, FlightError,
    MAX_CONTACT_TOE_M, MAX_CONTACT_UP_M, MAX_LAUNCH_SPEED_MPS, MIN_FACE_RADIUS_M, simulate_flight,
    solve_impact,
};
use crate::clubhead::striking_head;
use crate::report::{RPM, flight_fields, launch_fields};

/// Fastest clubhead for a strike (m/s): long drivers swing at about 67 m/s (150 mph), and a
/// head at 100 m/s would launch the ball near the flight's Mach 0.5 limit.
const MAX_CLUBHEAD_SPEED_MPS: f64 = 100.0;

/// The clubhead at impact (angles in degrees, as given by a user).
#[derive(Clone, Copy, Debug)]
pub struct Strike {
    /// Clubhead CM speed (m/s).
    pub speed_mps: f64,
    /// Dynamic loft: elevation of the face normal.
    pub loft_deg: f64,
    /// Attack angle: elevation of the clubhead velocity, positive up.
    pub attack_deg: f64,
    /// Face angle: horizontal direction of the face normal, positive open/right.
    pub face_deg: f64,
    /// Path angle: horizontal direction of the velocity, positive right.
    pub path_deg: f64,
    /// Contact point from the face centre toward the toe (m).
    pub contact_toe_m: f64,
    /// Contact point from the face centre up toward the crown (m).
    pub contact_up_m: f64,
    /// Bulge radius of the face, heel to toe (m); `None` is flat.
    pub bulge_m: Option<f64>,
    /// Roll radius of the face, sole to crown (m); `None` is flat.
    pub roll_m: Option<f64>,
}

/// The launch and flight of the ball struck by `strike`, with the clubhead, ball and gravity
/// of the model at `model` (the default golfer when `None`), as named fields.
pub fn strike_ball(
    strike: &Strike,
    model: Option<&Path>,
) -> Result<Vec<(&'static str, f64)>, Failure> {
    speed_within(
        "speed-mps",
        strike.speed_mps,
        MAX_CLUBHEAD_SPEED_MPS,
        "faster than any golfer swings",
    )?;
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
        speed_mps: strike.speed_mps,
        dynamic_loft_rad: angle("loft-deg", strike.loft_deg)?,
        attack_angle_rad: angle("attack-deg", strike.attack_deg)?,
        face_angle_rad: angle("face-deg", strike.face_deg)?,
        path_angle_rad: angle("path-deg", strike.path_deg)?,
        contact_toe_m: on_face("contact-toe-m", strike.contact_toe_m, MAX_CONTACT_TOE_M)?,
        contact_up_m: on_face("contact-up-m", strike.contact_up_m, MAX_CONTACT_UP_M)?,
    };
    let radius = |name: &str, value: Option<f64>| match value {
        Some(r) if finite(name, r)? < MIN_FACE_RADIUS_M => Err(Failure::Input(format!(
            "--{name} must be at least {MIN_FACE_RADIUS_M} m (drivers' faces curve with \
             0.2-0.4 m)"
        ))),
        _ => Ok(value),
    };
    let model = flight_model(model)?;
    let head = striking_head(&model).map_err(|e| Failure::Input(e.to_string()))?;
    let geometry = ClubheadGeometry {
        bulge_radius_m: radius("bulge-m", strike.bulge_m)?,
        roll_radius_m: radius("roll-m", strike.roll_m)?,
        ..head
    };
    let club = ClubheadAtImpact::from_conditions(&conditions, &geometry)
        .map_err(|e| Failure::Input(e.to_string()))?;
    let setup = BallSetup::of(&model);
    // Every input of the strike is the user's or the model file's.
    let launch = solve_impact(&club, &setup.properties, &setup.impact)
        .map_err(|e| Failure::Input(format!("impact: {e}")))?;
    let flight = fly(&launch.ball_velocity_mps, &launch.ball_spin_radps, &setup)?;
    Ok(flight_fields(launch_fields(&launch), &flight))
}

/// A ball's launch, as a launch monitor reports it (angles in degrees).
#[derive(Clone, Copy, Debug)]
pub struct LaunchConditions {
    /// Ball speed (m/s).
    pub ball_speed_mps: f64,
    /// Launch angle above the horizontal.
    pub launch_deg: f64,
    /// Launch direction, positive right of the target.
    pub direction_deg: f64,
    /// Backspin (rpm).
    pub backspin_rpm: f64,
    /// Sidespin, positive curving right (rpm).
    pub sidespin_rpm: f64,
}

/// The flight of the ball launched with `l`, with the ball and gravity of the model at
/// `model` (the default golfer when `None`), as named fields.
pub fn fly_ball(
    l: &LaunchConditions,
    model: Option<&Path>,
) -> Result<Vec<(&'static str, f64)>, Failure> {
    speed_within(
        "ball-speed-mps",
        l.ball_speed_mps,
        MAX_LAUNCH_SPEED_MPS,
        "Mach 0.5: the coefficient models are incompressible",
    )?;
    let elevation = angle("launch-deg", l.launch_deg)?;
    let direction = angle("direction-deg", l.direction_deg)?;
    let back = finite("backspin-rpm", l.backspin_rpm)? * RPM;
    let side = finite("sidespin-rpm", l.sidespin_rpm)? * RPM;
    // Direction positive toward −Y; backspin about ĥ × Z, sidespin −ω_z (curves right).
    let h = Vector3::new(direction.cos(), -direction.sin(), 0.0);
    let velocity = l.ball_speed_mps * (elevation.cos() * h + elevation.sin() * Vector3::z());
    let spin = back * h.cross(&Vector3::z()) - side * Vector3::z();
    let flight = fly(&velocity, &spin, &BallSetup::of(&flight_model(model)?))?;
    let fields = vec![
        ("ball_speed_mps", l.ball_speed_mps),
        ("launch_angle_deg", l.launch_deg),
        ("launch_direction_deg", l.direction_deg),
        ("backspin_rpm", l.backspin_rpm),
        ("sidespin_rpm", l.sidespin_rpm),
    ];
    Ok(flight_fields(fields, &flight))
}

fn fly(v: &Vector3<f64>, w: &Vector3<f64>, setup: &BallSetup) -> Result<Flight, Failure> {
    simulate_flight(v, w, &setup.properties, &setup.flight).map_err(|e| match e {
        // The model's parameters are validated when it is read: what remains is the launch.
        FlightError::InvalidParameter { .. } => Failure::Input(format!("flight: {e}")),
        _ => Failure::Run(format!("flight: {e}")),
    })
}
