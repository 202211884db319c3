//! Ball impact and flight: from the clubhead's state at impact to the carry.
//!
//! * [`impact`]: the clubhead and the ball as two free rigid bodies meeting at one point,
//!   solved by impulse–momentum with Newton restitution along the face normal and rolling or
//!   sliding friction tangentially (Petersen & McPhee 2008, 2009). It gives the ball's launch
//!   velocity and spin, including the gear effect of the clubhead's rotation and, for an
//!   off-centre hit on a face with bulge or roll, the tilt of the face normal; for a centred,
//!   square hit by a point-mass head it reduces to Penner's (2001) closed form.
//! * [`flight`]: the ball's three-dimensional trajectory under gravity, drag and Magnus lift
//!   with spin decay, with the USGA regression of Quintavalla (2002) or the coefficients of
//!   Smits & Smith (1994), giving carry, lateral deviation, apex and landing angle.
//!
//! Equations, parameter values and conventions are those of the model reference, sections 5
//! and 6. Ground frame N: X down-range, Z up, Y = Z × X (toward the golfer, who is
//! right-handed); horizontal angles are positive toward −Y (right of the target), and the
//! lateral deviation is the landing Y (positive left).
//!
//! ```
//! use runtime::ball::{
//!     simulate_flight, solve_impact, BallProperties, ClubheadAtImpact, ClubheadConditions,
//!     ClubheadGeometry, FlightParameters, ImpactParameters,
//! };
//!
//! let conditions = ClubheadConditions {
//!     speed_mps: 40.0,
//!     dynamic_loft_rad: 14f64.to_radians(),
//!     attack_angle_rad: 2f64.to_radians(),
//!     face_angle_rad: 0.0,
//!     path_angle_rad: 0.0,
//!     contact_toe_m: 0.0,
//!     contact_up_m: 0.0,
//! };
//! let club = ClubheadAtImpact::from_conditions(&conditions, &ClubheadGeometry::default())?;
//! let ball = BallProperties::default();
//! let launch = solve_impact(&club, &ball, &ImpactParameters::default())?;
//! let flight = simulate_flight(
//!     &launch.ball_velocity_mps,
//!     &launch.ball_spin_radps,
//!     &ball,
//!     &FlightParameters::default(),
//! )?;
//! assert!(launch.ball_speed_mps > 55.0 && flight.carry_m > 150.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod flight;
pub mod impact;

use model_spec::{Aerodynamics, Model};
use nalgebra::Vector3;

pub use flight::{
    AeroCoefficients, AeroModel, Flight, FlightError, FlightParameters, MAX_LAUNCH_SPEED_MPS,
    MAX_LAUNCH_SPIN_RATIO, USGA_MIN_REYNOLDS, simulate_flight,
};
pub use impact::{
    BallProperties, ClubheadAtImpact, ClubheadConditions, ClubheadGeometry, ContactRegime,
    ImpactError, ImpactParameters, Launch, MAX_CONTACT_TOE_M, MAX_CONTACT_UP_M, MIN_FACE_RADIUS_M,
    solve_impact,
};

/// The ball, the contact law and the air of a model file: its `ball` section (the model
/// reference's values where it is silent) and its gravity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallSetup {
    /// The ball.
    pub properties: BallProperties,
    /// Restitution and friction at the face.
    pub impact: ImpactParameters,
    /// Air, gravity and the flight's integration settings (the defaults' step and time limit).
    pub flight: FlightParameters,
}

impl BallSetup {
    /// The setup `model` describes.
    pub fn of(model: &Model) -> Self {
        let b = &model.ball;
        BallSetup {
            properties: BallProperties {
                mass_kg: b.mass,
                radius_m: b.radius,
                inertia_kgm2: b.inertia,
            },
            impact: ImpactParameters { restitution: b.restitution, friction: b.friction },
            flight: FlightParameters {
                air_density_kg_m3: b.air_density,
                air_viscosity_pa_s: b.air_viscosity,
                spin_decay: b.spin_decay,
                gravity_mps2: Vector3::from(model.gravity),
                aero: match b.aerodynamics {
                    Aerodynamics::Usga => AeroModel::Usga,
                    Aerodynamics::SmitsSmith => AeroModel::SmitsSmith,
                },
                ..FlightParameters::default()
            },
        }
    }
}
