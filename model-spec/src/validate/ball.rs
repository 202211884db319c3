//! The ball and the air it flies through.

use super::Validator;
use super::checks::{err, finite, positive, within};
use crate::SpecError;
use crate::file::*;
use crate::model::Ball;

impl Validator<'_> {
    pub(super) fn ball(&self, b: &BallSpec) -> Result<Ball, SpecError> {
        let f = self.file;
        within(f, "$.ball.mass_kg", b.mass_kg, BALL_MASS_KG, "kg", "a golf ball's mass")?;
        within(f, "$.ball.radius_m", b.radius_m, BALL_RADIUS_M, "m", "a golf ball's radius")?;
        // A sphere's I / (m r²) runs from 0 (all mass at the centre) to 2/3 (a thin shell).
        positive(f, "$.ball.inertia_factor", b.inertia_factor, "inertia factor")?;
        if b.inertia_factor > 2.0 / 3.0 {
            return Err(err(
                f,
                "$.ball.inertia_factor",
                format!(
                    "{} exceeds 2/3, a thin spherical shell's I / (m r²), which no ball can",
                    b.inertia_factor
                ),
            ));
        }
        finite(f, "$.ball.restitution", &[b.restitution])?;
        if !(0.0..=1.0).contains(&b.restitution) {
            return Err(err(f, "$.ball.restitution", "restitution must lie in [0, 1]"));
        }
        finite(f, "$.ball.friction", &[b.friction])?;
        if b.friction < 0.0 {
            return Err(err(f, "$.ball.friction", "must not be negative"));
        }
        within(
            f,
            "$.ball.air_density_kg_m3",
            b.air_density_kg_m3,
            AIR_DENSITY_KG_M3,
            "kg/m³",
            "air's density (0 for a vacuum)",
        )?;
        within(
            f,
            "$.ball.air_viscosity_pa_s",
            b.air_viscosity_pa_s,
            AIR_VISCOSITY_PA_S,
            "Pa·s",
            "air's viscosity",
        )?;
        within(
            f,
            "$.ball.spin_decay",
            b.spin_decay,
            SPIN_DECAY,
            "",
            "a spin decay (the reference's is 2e-5)",
        )?;
        Ok(Ball {
            mass: b.mass_kg,
            radius: b.radius_m,
            inertia: b.inertia_factor * b.mass_kg * b.radius_m * b.radius_m,
            restitution: b.restitution,
            friction: b.friction,
            air_density: b.air_density_kg_m3,
            air_viscosity: b.air_viscosity_pa_s,
            spin_decay: b.spin_decay,
            aerodynamics: b.aerodynamics,
        })
    }
}
