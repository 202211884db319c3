//! Ball flight: a spinning sphere under gravity, drag and Magnus lift (model reference sec. 6).
//!
//! ```text
//! m dv/dt = −½ ρ A C_D |v| v + ½ ρ A C_L |v|² (ω̂ × v̂) + m g,     A = π r²
//! dω/dt  = −λ ω |v| / r
//! ```
//!
//! The coefficients depend on the spin ratio `S = |ω| r / |v|` and the Reynolds number
//! `Re = ρ |v| 2r / μ_air` through an [`AeroModel`]: the USGA regression Quintavalla co-authored
//! (Quintavalla 2002, the default) or Smits & Smith (1994). The lift direction is taken
//! literally as `ω̂ × v̂`, so spin along the velocity (rifle spin) gives no lift and a spin axis
//! not perpendicular to the velocity gives proportionally less; a ball without spin has no
//! lift whatever `C_L(S = 0)` says, since the lift direction is undefined.
//!
//! The equations are integrated with the classical fourth-order Runge–Kutta method
//! ([`rk4_step_from`], reusing each step's end derivative as the next one's first stage) at a
//! fixed step, 50 ms by default: the forces change on the scale of seconds, so a drive takes about
//! 110 steps and its carry is within a micrometre of a 1 ms step's (shots from a chip to a 60°
//! pop-up within 0.1 mm), far below the centimetre carry is reported to. Landing and apex are
//! located inside a step on the cubic Hermite interpolant built from the positions and
//! velocities at its ends, which has the same order as the method and is exact for a vacuum
//! trajectory. That interpolant is written in its basis form, and the roots on it are found by
//! bisection, rather than through the solver's dense output (the same cubic in nested form) and
//! Brent's [`find_root`](crate::integrate::find_root): those agree with it to rounding (carry
//! within 6e-14 m, apex 1.4e-14 m over a grid of 100 shots) but not to the bit, and reported
//! flights stay the same to the bit. Nothing is allocated per step except the trajectory, when
//! asked for.

use std::convert::Infallible;

use nalgebra::Vector3;
use thiserror::Error;

use super::impact::BallProperties;
use crate::integrate::rk4_step_from;

/// Drag and lift coefficient models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AeroModel {
    /// USGA regression (Quintavalla 2002), with Re in units of 1e5:
    /// `C_D = 0.2028 + 2.8466 S² + 0.0165 Re − 0.2159 S`,
    /// `C_L = 0.0860 + 0.6463 S − 0.0122 Re⁻² + 1.4789 S²`.
    ///
    /// The `Re⁻²` term diverges as the ball slows (at Re = 0.1e5, about 3.5 m/s, it alone
    /// would give C_L ≈ −1.2). It is evaluated with Re no smaller than [`USGA_MIN_REYNOLDS`]
    /// (about 17 m/s at sea level), a floor of ours, not part of the regression: it keeps
    /// `C_L` bounded (≥ 0.037 for S ≥ 0) and continuous, and a full shot's speed stays above it
    /// (a driver's is about 25 m/s at the apex). The other terms are used as published.
    #[default]
    Usga,
    /// Smits & Smith (1994), with Re in plain units:
    /// `C_D = 0.24 + 0.18 S + 0.06 sin(π (Re − 9e4) / 2e5)`, `C_L = 0.54 S^0.4`.
    SmitsSmith,
}

/// Fastest launch flown (m/s): Mach 0.5 in air at 15 °C (sound at 340 m/s). The coefficient
/// models are fits to incompressible flow, which Mach 0.3 (a 100 m/s long-drive ball)
/// still is; by Mach 0.5 compressibility changes a sphere's drag.
pub const MAX_LAUNCH_SPEED_MPS: f64 = 170.0;

/// Largest launch spin ratio S = r|ω|/|v|: 1 would spin the surface as fast as the ball
/// flies. Drives launch near 0.1, wedges below 0.6; both models' terms in S² make S > 1
/// stop the ball in the air.
pub const MAX_LAUNCH_SPIN_RATIO: f64 = 1.0;

/// Lower bound on the Reynolds number (plain units) used in the USGA `Re⁻²` lift term.
pub const USGA_MIN_REYNOLDS: f64 = 0.5e5;

/// Drag and lift coefficients at one flow state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroCoefficients {
    /// Drag coefficient C_D.
    pub drag: f64,
    /// Lift coefficient C_L.
    pub lift: f64,
}

impl AeroModel {
    /// Coefficients at spin ratio `S = |ω| r / |v|` and Reynolds number `Re = ρ |v| d / μ_air`
    /// (plain units; the USGA model rescales internally).
    pub fn coefficients(self, spin_ratio: f64, reynolds: f64) -> AeroCoefficients {
        let s = spin_ratio;
        match self {
            Self::Usga => {
                let re = reynolds * 1e-5;
                let re_lift = reynolds.max(USGA_MIN_REYNOLDS) * 1e-5;
                AeroCoefficients {
                    drag: 0.2028 + 2.8466 * s * s + 0.0165 * re - 0.2159 * s,
                    lift: 0.0860 + 0.6463 * s - 0.0122 / (re_lift * re_lift) + 1.4789 * s * s,
                }
            }
            Self::SmitsSmith => AeroCoefficients {
                drag: 0.24
                    + 0.18 * s
                    + 0.06 * (std::f64::consts::PI * (reynolds - 9e4) / 2e5).sin(),
                lift: 0.54 * s.powf(0.4),
            },
        }
    }
}

/// Air, gravity and integration settings for [`simulate_flight`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightParameters {
    /// Air density ρ (kg/m³); 0 gives a vacuum trajectory.
    pub air_density_kg_m3: f64,
    /// Dynamic viscosity of air μ_air (Pa·s).
    pub air_viscosity_pa_s: f64,
    /// Dimensionless spin decay constant λ in `dω/dt = −λ ω |v| / r`.
    pub spin_decay: f64,
    /// Gravitational acceleration in N (m/s²).
    pub gravity_mps2: Vector3<f64>,
    /// Coefficient model.
    pub aero: AeroModel,
    /// Fixed integration step (s).
    pub time_step_s: f64,
    /// Give up if the ball has not landed after this long (s).
    pub max_time_s: f64,
    /// Store the trajectory in [`Flight::trajectory`].
    pub record_trajectory: bool,
}

impl Default for FlightParameters {
    /// Sea-level air (1.225 kg/m³, 1.81e-5 Pa·s), λ = 2e-5, g = 9.81 m/s², USGA coefficients,
    /// 50 ms steps (see the module docs for their accuracy), 30 s limit, no stored trajectory.
    fn default() -> Self {
        Self {
            air_density_kg_m3: 1.225,
            air_viscosity_pa_s: 1.81e-5,
            spin_decay: 2e-5,
            gravity_mps2: Vector3::new(0.0, 0.0, -9.81),
            aero: AeroModel::Usga,
            time_step_s: 0.05,
            max_time_s: 30.0,
            record_trajectory: false,
        }
    }
}

/// Outcome of a flight, measured from the ball's start position.
#[derive(Debug, Clone, PartialEq)]
pub struct Flight {
    /// Distance along X from the start to the landing point (m).
    pub carry_m: f64,
    /// Y of the landing point (m), positive left of the target line (+Y).
    pub lateral_m: f64,
    /// Greatest height of the ball centre above its start (m).
    pub apex_m: f64,
    /// Angle of the velocity below the horizontal at landing (rad), positive descending.
    pub landing_angle_rad: f64,
    /// Time from launch to landing (s).
    pub flight_time_s: f64,
    /// `(time s, ball-centre position relative to the start m)` at every step, from the launch
    /// to the landing point inclusive; empty unless [`FlightParameters::record_trajectory`].
    pub trajectory: Vec<(f64, Vector3<f64>)>,
}

/// Why a flight could not be computed.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum FlightError {
    /// A scalar parameter is outside its admissible range.
    #[error("{name} = {value} is invalid: expected {expected}")]
    InvalidParameter {
        /// Which parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it should be.
        expected: &'static str,
    },
    /// The launch velocity, spin or gravity has a NaN or infinite component.
    #[error("{name} is not finite")]
    NonFiniteInput {
        /// Which input.
        name: &'static str,
    },
    /// The ball was still above its start height at the time limit.
    #[error("ball has not landed after {max_time_s} s{}", hint(*aero))]
    NoLanding {
        /// The time limit (s).
        max_time_s: f64,
        /// The coefficient model it flew with.
        aero: AeroModel,
    },
    /// The state became NaN or infinite during integration.
    #[error("flight state became non-finite at t = {time_s} s")]
    NonFiniteState {
        /// Time of the first non-finite state (s).
        time_s: f64,
    },
}

/// What to say about a ball that stays up: the USGA regression is the usual cause.
fn hint(aero: AeroModel) -> &'static str {
    match aero {
        AeroModel::Usga => {
            " (the USGA regression was fitted to driver launches and its lift grows with the \
             square of the spin ratio, so high-spin shots float: fly them with Smits & Smith, \
             `aerodynamics: smits_smith` in the model's ball section)"
        }
        AeroModel::SmitsSmith => "",
    }
}

/// Integrates the flight of a ball launched from the origin with the given velocity and spin
/// (in N) until its centre comes back to the start height while descending.
///
/// A ball launched downward (`v_z < 0`), or level without the lift to rise, is taken to land
/// at once (it is driven into the ground the flight starts from): carry, lateral, apex and
/// time are zero and the landing angle is the launch's angle below the horizontal.
pub fn simulate_flight(
    velocity_mps: &Vector3<f64>,
    spin_radps: &Vector3<f64>,
    ball: &BallProperties,
    params: &FlightParameters,
) -> Result<Flight, FlightError> {
    validate(velocity_mps, spin_radps, ball, params)?;
    let forces = Forces::new(ball, params);
    let dt = params.time_step_s;
    let mut trajectory = Vec::new();
    if params.record_trajectory {
        trajectory.push((0.0, Vector3::zeros()));
    }
    let mut state =
        State { position: Vector3::zeros(), velocity: *velocity_mps, spin: *spin_radps };
    let mut rates = forces.rates(&state);
    // Launched level, the ball rises if its lift beats gravity.
    if velocity_mps.z < 0.0 || (velocity_mps.z == 0.0 && rates.velocity.z <= 0.0) {
        return Ok(Flight {
            carry_m: 0.0,
            lateral_m: 0.0,
            apex_m: 0.0,
            landing_angle_rad: descent_angle(velocity_mps),
            flight_time_s: 0.0,
            trajectory,
        });
    }

    let mut apex = 0.0_f64;
    // Times are step counts times dt, so rounding does not accumulate over thousands of steps.
    let max_steps = (params.max_time_s / dt).ceil() as u64;
    for step in 0..max_steps {
        let start_time = step as f64 * dt;
        let next = rk4_step(&forces, &state, &rates, dt);
        let end_time = (step + 1) as f64 * dt;
        if !next.is_finite() {
            return Err(FlightError::NonFiniteState { time_s: end_time });
        }
        let next_rates = forces.rates(&next);
        let height =
            Hermite::new(state.position.z, state.velocity.z, next.position.z, next.velocity.z, dt);

        // The landing search starts at the apex when both fall in one step, so that its
        // bracket's low end is above the start height.
        let mut landing_bracket_low = 0.0;
        if state.velocity.z > 0.0 && next.velocity.z <= 0.0 {
            let s = bisect(|s| height.derivative(s), 0.0, 1.0);
            apex = apex.max(height.value(s));
            landing_bracket_low = s;
        }
        apex = apex.max(next.position.z);

        if next.position.z <= 0.0 {
            let s = bisect(|s| height.value(s), landing_bracket_low, 1.0);
            let position = hermite_vector(
                &state.position,
                &state.velocity,
                &next.position,
                &next.velocity,
                dt,
                s,
            );
            let velocity = hermite_vector(
                &state.velocity,
                &rates.velocity,
                &next.velocity,
                &next_rates.velocity,
                dt,
                s,
            );
            let time = start_time + s * dt;
            if params.record_trajectory {
                trajectory.push((time, position));
            }
            return Ok(Flight {
                carry_m: position.x,
                lateral_m: position.y,
                apex_m: apex,
                landing_angle_rad: descent_angle(&velocity),
                flight_time_s: time,
                trajectory,
            });
        }
        if params.record_trajectory {
            trajectory.push((end_time, next.position));
        }
        state = next;
        rates = next_rates;
    }
    Err(FlightError::NoLanding { max_time_s: params.max_time_s, aero: params.aero })
}

fn validate(
    velocity: &Vector3<f64>,
    spin: &Vector3<f64>,
    ball: &BallProperties,
    params: &FlightParameters,
) -> Result<(), FlightError> {
    for (name, vector) in
        [("launch velocity", velocity), ("launch spin", spin), ("gravity", &params.gravity_mps2)]
    {
        if !vector.iter().all(|x| x.is_finite()) {
            return Err(FlightError::NonFiniteInput { name });
        }
    }
    let speed = velocity.norm();
    let spin_ratio = spin.norm() * ball.radius_m / speed;
    let positive = "a positive finite value";
    let non_negative = "a finite value >= 0";
    for (name, value, expected, ok) in [
        ("ball mass", ball.mass_kg, positive, ball.mass_kg > 0.0),
        ("ball radius", ball.radius_m, positive, ball.radius_m > 0.0),
        ("air density", params.air_density_kg_m3, non_negative, params.air_density_kg_m3 >= 0.0),
        ("air viscosity", params.air_viscosity_pa_s, positive, params.air_viscosity_pa_s > 0.0),
        ("spin decay", params.spin_decay, non_negative, params.spin_decay >= 0.0),
        ("time step", params.time_step_s, positive, params.time_step_s > 0.0),
        ("maximum flight time", params.max_time_s, positive, params.max_time_s > 0.0),
        (
            "launch speed",
            speed,
            "at most 170 m/s (Mach 0.5): both coefficient models are incompressible",
            speed <= MAX_LAUNCH_SPEED_MPS,
        ),
        (
            "launch spin ratio r|ω|/|v|",
            spin_ratio,
            "at most 1: no stroke spins the ball's surface faster than the ball flies",
            speed == 0.0 || spin_ratio <= MAX_LAUNCH_SPIN_RATIO,
        ),
        // The flight ends when the ball falls back to its start height.
        (
            "gravity's vertical component",
            params.gravity_mps2.z,
            "a negative value (gravity pulls down, along −Z)",
            params.gravity_mps2.z < 0.0,
        ),
    ] {
        if !(ok && value.is_finite()) {
            return Err(FlightError::InvalidParameter { name, value, expected });
        }
    }
    Ok(())
}

/// Angle of `velocity` below the horizontal, positive descending.
fn descent_angle(velocity: &Vector3<f64>) -> f64 {
    (-velocity.z).atan2(velocity.xy().norm())
}

/// Ball state; also used for its time derivative (position → velocity, velocity →
/// acceleration, spin → spin rate).
#[derive(Debug, Clone, Copy)]
struct State {
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    spin: Vector3<f64>,
}

impl State {
    /// Position, velocity and spin in one array, the integrator's state.
    fn to_array(self) -> [f64; 9] {
        let [p, v, w] = [self.position, self.velocity, self.spin];
        [p.x, p.y, p.z, v.x, v.y, v.z, w.x, w.y, w.z]
    }

    fn from_array(y: &[f64; 9]) -> Self {
        State {
            position: Vector3::new(y[0], y[1], y[2]),
            velocity: Vector3::new(y[3], y[4], y[5]),
            spin: Vector3::new(y[6], y[7], y[8]),
        }
    }

    fn is_finite(&self) -> bool {
        [self.position, self.velocity, self.spin].iter().all(|v| v.iter().all(|x| x.is_finite()))
    }
}

/// The right-hand side, with the constant factors folded once per flight.
struct Forces {
    /// `½ ρ A / m` (1/m).
    aero_factor: f64,
    /// `Re / |v| = ρ d / μ_air` (s/m).
    reynolds_per_speed: f64,
    radius: f64,
    /// `λ / r` (1/m).
    spin_decay_per_radius: f64,
    gravity: Vector3<f64>,
    aero: AeroModel,
}

impl Forces {
    fn new(ball: &BallProperties, params: &FlightParameters) -> Self {
        let r = ball.radius_m;
        let area = std::f64::consts::PI * r * r;
        Self {
            aero_factor: 0.5 * params.air_density_kg_m3 * area / ball.mass_kg,
            reynolds_per_speed: params.air_density_kg_m3 * 2.0 * r / params.air_viscosity_pa_s,
            radius: r,
            spin_decay_per_radius: params.spin_decay / r,
            gravity: params.gravity_mps2,
            aero: params.aero,
        }
    }

    fn rates(&self, state: &State) -> State {
        let speed = state.velocity.norm();
        let spin_rate = state.spin.norm();
        let mut acceleration = self.gravity;
        // At zero airspeed drag and lift have no direction; only a ball launched vertically
        // can stall exactly, and then only for an instant.
        if speed > 0.0 {
            let c = self
                .aero
                .coefficients(spin_rate * self.radius / speed, self.reynolds_per_speed * speed);
            acceleration -= self.aero_factor * c.drag * speed * state.velocity;
            if spin_rate > 0.0 {
                // |v|² (ω̂ × v̂) = |v| (ω × v) / |ω|.
                acceleration += (self.aero_factor * c.lift * speed / spin_rate)
                    * state.spin.cross(&state.velocity);
            }
        }
        State {
            position: state.velocity,
            velocity: acceleration,
            spin: -self.spin_decay_per_radius * speed * state.spin,
        }
    }
}

/// One classical Runge–Kutta step ([`rk4_step_from`]); `rate` is the derivative at `state`
/// (reused from the end of the previous step). The forces do not depend on time.
fn rk4_step(forces: &Forces, state: &State, rate: &State, h: f64) -> State {
    let mut rhs = |_t: f64, y: &[f64; 9], dy: &mut [f64; 9]| -> Result<(), Infallible> {
        *dy = forces.rates(&State::from_array(y)).to_array();
        Ok(())
    };
    let next = rk4_step_from(&mut rhs, 0.0, &state.to_array(), &rate.to_array(), h);
    State::from_array(&next.unwrap_or_else(|never| match never {}))
}

/// Cubic Hermite interpolant of a scalar over one step, in the normalised time `s ∈ [0, 1]`.
struct Hermite {
    y0: f64,
    /// Derivative at s = 0 scaled to the step (`h dy/dt`).
    d0: f64,
    y1: f64,
    d1: f64,
}

impl Hermite {
    fn new(y0: f64, dy0_dt: f64, y1: f64, dy1_dt: f64, h: f64) -> Self {
        Self { y0, d0: h * dy0_dt, y1, d1: h * dy1_dt }
    }

    fn value(&self, s: f64) -> f64 {
        let [h00, h10, h01, h11] = hermite_basis(s);
        h00 * self.y0 + h10 * self.d0 + h01 * self.y1 + h11 * self.d1
    }

    /// `dy/ds` (the time derivative times the step), the same sign as `dy/dt`.
    fn derivative(&self, s: f64) -> f64 {
        let s2 = s * s;
        (6.0 * s2 - 6.0 * s) * (self.y0 - self.y1)
            + (3.0 * s2 - 4.0 * s + 1.0) * self.d0
            + (3.0 * s2 - 2.0 * s) * self.d1
    }
}

/// The four cubic Hermite basis polynomials at `s`: value at 0, slope at 0, value at 1, slope
/// at 1.
fn hermite_basis(s: f64) -> [f64; 4] {
    let s2 = s * s;
    let s3 = s2 * s;
    [2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2]
}

/// Cubic Hermite interpolation of a vector quantity `y` with time derivative `dy` over a step
/// of length `h`, at normalised time `s`.
fn hermite_vector(
    y0: &Vector3<f64>,
    dy0: &Vector3<f64>,
    y1: &Vector3<f64>,
    dy1: &Vector3<f64>,
    h: f64,
    s: f64,
) -> Vector3<f64> {
    let [h00, h10, h01, h11] = hermite_basis(s);
    h00 * y0 + (h10 * h) * dy0 + h01 * y1 + (h11 * h) * dy1
}

/// Root of `f` in `[low, high]` by bisection, for `f(low) > 0 ≥ f(high)`; returns `low` if
/// `f(low) ≤ 0` already. Bisection rather than Newton because it runs once or twice per flight
/// and cannot leave the bracket; it stops when the interval no longer shrinks, i.e. at full
/// double precision.
fn bisect(f: impl Fn(f64) -> f64, mut low: f64, mut high: f64) -> f64 {
    if f(low) <= 0.0 {
        return low;
    }
    loop {
        let mid = 0.5 * (low + high);
        if mid <= low || mid >= high {
            return mid;
        }
        if f(mid) > 0.0 {
            low = mid;
        } else {
            high = mid;
        }
    }
}
