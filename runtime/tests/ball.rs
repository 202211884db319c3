//! Ball impact and flight against closed forms, conservation laws and the paper's result.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use runtime::ball::{
    AeroModel, BallProperties, BallSetup, ClubheadAtImpact, ClubheadConditions, ClubheadGeometry,
    ContactRegime, FlightError, FlightParameters, ImpactError, ImpactParameters, Launch,
    USGA_MIN_REYNOLDS, simulate_flight, solve_impact,
};
use std::path::Path;
use std::process::Command;

/// Relative error of `actual` against `expected`.
fn rel(actual: f64, expected: f64) -> f64 {
    (actual - expected).abs() / expected.abs()
}

fn conditions_deg(speed: f64, loft: f64, attack: f64, face: f64, path: f64) -> ClubheadConditions {
    ClubheadConditions {
        speed_mps: speed,
        dynamic_loft_rad: loft.to_radians(),
        attack_angle_rad: attack.to_radians(),
        face_angle_rad: face.to_radians(),
        path_angle_rad: path.to_radians(),
        contact_toe_m: 0.0,
        contact_up_m: 0.0,
    }
}

fn default_club(conditions: &ClubheadConditions) -> ClubheadAtImpact {
    ClubheadAtImpact::from_conditions(conditions, &ClubheadGeometry::default()).unwrap()
}

/// The paper's blue-shaft impact state (model reference sec. 5).
fn blue_conditions() -> ClubheadConditions {
    conditions_deg(40.15, 15.28, -0.14, 0.7, 0.0)
}

/// An off-centre, rotating, arbitrarily oriented clubhead: every term of the contact matrix is
/// exercised and nothing is planar.
fn general_club() -> ClubheadAtImpact {
    let face_normal = Vector3::new(
        20f64.to_radians().cos() * 3f64.to_radians().cos(),
        -20f64.to_radians().cos() * 3f64.to_radians().sin(),
        20f64.to_radians().sin(),
    );
    let toe = face_normal.cross(&Vector3::z()).normalize();
    let up_face = toe.cross(&face_normal);
    let contact = Vector3::new(0.3, -0.7, 0.05);
    // Contact 15 mm toward the toe and 10 mm above the point in front of the CM.
    let cm = contact - 0.035 * face_normal - 0.015 * toe - 0.010 * up_face;
    let axis = Unit::new_normalize(Vector3::new(0.3, -1.0, 0.7));
    ClubheadAtImpact {
        cm_position_m: cm,
        cm_velocity_mps: Vector3::new(41.0, 1.5, -2.0),
        angular_velocity_radps: Vector3::new(5.0, -10.0, 20.0),
        orientation: Rotation3::from_axis_angle(&axis, 0.9).into_inner(),
        mass_kg: 0.2,
        principal_inertia_kgm2: Vector3::new(5.7e-4, 2.1e-4, 4.2e-4),
        contact_point_m: contact,
        face_normal,
    }
}

fn club_inertia_in_ground(club: &ClubheadAtImpact) -> Matrix3<f64> {
    club.orientation
        * Matrix3::from_diagonal(&club.principal_inertia_kgm2)
        * club.orientation.transpose()
}

/// Relative velocity of the ball's contact point with respect to the clubhead's.
fn contact_relative_velocity(
    club: &ClubheadAtImpact,
    ball: &BallProperties,
    launch: &Launch,
) -> Vector3<f64> {
    let r_ball = -ball.radius_m * club.face_normal;
    let r_club = club.contact_point_m - club.cm_position_m;
    let u_ball = launch.ball_velocity_mps + launch.ball_spin_radps.cross(&r_ball);
    let u_club =
        launch.clubhead_velocity_mps + launch.clubhead_angular_velocity_radps.cross(&r_club);
    u_ball - u_club
}

#[test]
fn centred_square_impact_matches_penner_closed_form() {
    // Penner's 2D form treats the head as a point mass. It holds exactly when the clubhead's
    // rotation cannot couple into the contact: (a) CM at the contact point (r_c = 0, the
    // point-mass head), or (b) the default CM depth with a rotation-free (inertia 1e30) head.
    // Both are algebraically identical to the closed form, so only rounding of a few dozen
    // flops on O(1..100) numbers remains (~1e-15); 1e-12 leaves margin yet catches any
    // modelling error, which would show at 1e-3.
    let ball = BallProperties::default();
    let params = ImpactParameters::default();
    let (speed, loft, attack) = (40.15, 15.28_f64, -0.14_f64);
    let conditions = conditions_deg(speed, loft, attack, 0.0, 0.0);

    let mut point_mass = default_club(&conditions);
    point_mass.cm_position_m = point_mass.contact_point_m;
    let mut rotation_free = default_club(&conditions);
    rotation_free.principal_inertia_kgm2 = Vector3::repeat(1e30);

    let theta = (loft - attack).to_radians();
    let mass_ratio = ball.mass_kg / 0.2;
    let normal_expected = (1.0 + params.restitution) * speed * theta.cos() / (1.0 + mass_ratio);
    let tangential_expected = speed * theta.sin() / (3.5 + mass_ratio);
    let backspin_expected = 2.5 * tangential_expected / ball.radius_m;

    for club in [point_mass, rotation_free] {
        let launch = solve_impact(&club, &ball, &params).unwrap();
        let n = club.face_normal;
        let down_face = Vector3::new(loft.to_radians().sin(), 0.0, -loft.to_radians().cos());
        let v = launch.ball_velocity_mps;
        assert_eq!(launch.regime, ContactRegime::Rolling);
        assert!(rel(v.dot(&n), normal_expected) < 1e-12, "normal {}", v.dot(&n));
        // The ball is carried down the face with the head's tangential motion.
        assert!(rel(v.dot(&down_face), tangential_expected) < 1e-12);
        assert!(rel(launch.backspin_radps, backspin_expected) < 1e-12);
        assert!(v.y.abs() < 1e-12 * speed && launch.sidespin_radps.abs() < 1e-9);
    }
}

#[test]
fn impact_conserves_momentum_and_obeys_restitution() {
    // Linear momentum: P enters both bodies with opposite signs, so the balance is exact up to
    // rounding of m·(P/m) (~1e-16 relative); 1e-12 is generous and still far below any error
    // in the impulse's use. Angular momentum about the contact point and about a far point:
    // conserved because the impulse acts at the contact point; rounding through the inverse
    // inertia (condition ~3) stays ~1e-14 of the scale m|V|·lever + |Iω|. Restitution: K P =
    // Δu is solved by Cholesky of a matrix with condition ~5, so the residual is ~1e-15 of |Δu|.
    let ball = BallProperties::default();
    let club = general_club();
    let e = 0.83;
    let mut regimes = Vec::new();
    for friction in [0.4, 0.02] {
        let params = ImpactParameters { restitution: e, friction };
        let launch = solve_impact(&club, &ball, &params).unwrap();
        regimes.push(launch.regime);

        let p_before = club.mass_kg * club.cm_velocity_mps;
        let p_after =
            club.mass_kg * launch.clubhead_velocity_mps + ball.mass_kg * launch.ball_velocity_mps;
        assert!((p_after - p_before).norm() < 1e-12 * p_before.norm());

        let ball_centre = club.contact_point_m + ball.radius_m * club.face_normal;
        let inertia = club_inertia_in_ground(&club);
        for origin in [club.contact_point_m, Vector3::new(-3.0, 2.0, 1.5)] {
            let h_before = (club.cm_position_m - origin).cross(&p_before)
                + inertia * club.angular_velocity_radps;
            let h_after = (club.cm_position_m - origin)
                .cross(&(club.mass_kg * launch.clubhead_velocity_mps))
                + inertia * launch.clubhead_angular_velocity_radps
                + (ball_centre - origin).cross(&(ball.mass_kg * launch.ball_velocity_mps))
                + ball.inertia_kgm2 * launch.ball_spin_radps;
            let scale = p_before.norm() * (club.cm_position_m - origin).norm().max(0.05)
                + (inertia * club.angular_velocity_radps).norm();
            assert!(
                (h_after - h_before).norm() < 1e-12 * scale,
                "angular momentum about {origin:?}: {:e}",
                (h_after - h_before).norm() / scale
            );
        }

        let n = club.face_normal;
        let r_club = club.contact_point_m - club.cm_position_m;
        let u_before = -(club.cm_velocity_mps + club.angular_velocity_radps.cross(&r_club));
        let u_after = contact_relative_velocity(&club, &ball, &launch);
        let normal_before = u_before.dot(&n);
        assert!((u_after.dot(&n) + e * normal_before).abs() < 1e-12 * u_before.norm());
        if launch.regime == ContactRegime::Rolling {
            let tangential = u_after - u_after.dot(&n) * n;
            assert!(tangential.norm() < 1e-12 * u_before.norm());
        }
    }
    // Both branches must have been exercised for the checks above to cover them.
    assert_eq!(regimes, [ContactRegime::Rolling, ContactRegime::Sliding]);
}

#[test]
fn sliding_saturates_friction_against_initial_slip() {
    // High loft, low friction: friction cannot stop the slip. |P_t| = μ P_n holds by
    // construction up to rounding (1e-12 as above); the direction check compares unit vectors.
    let ball = BallProperties::default();
    let club = default_club(&conditions_deg(35.0, 30.0, -3.0, 2.0, 1.0));
    let friction = 0.05;
    let params = ImpactParameters { restitution: 0.83, friction };
    let launch = solve_impact(&club, &ball, &params).unwrap();
    assert_eq!(launch.regime, ContactRegime::Sliding);
    let n = club.face_normal;
    let p = launch.impulse_ns;
    let p_n = p.dot(&n);
    let p_t = p - p_n * n;
    assert!(rel(p_t.norm(), friction * p_n) < 1e-12);

    let r_club = club.contact_point_m - club.cm_position_m;
    let u_before = -(club.cm_velocity_mps + club.angular_velocity_radps.cross(&r_club));
    let slip_before = u_before - u_before.dot(&n) * n;
    assert!((p_t.normalize() + slip_before.normalize()).norm() < 1e-12);
    // The ball is still slipping the same way at separation (friction was too weak).
    let u_after = contact_relative_velocity(&club, &ball, &launch);
    let slip_after = u_after - u_after.dot(&n) * n;
    assert!(slip_after.dot(&slip_before) > 0.0);

    // The same shot with the default μ = 0.4 rolls, inside the friction cone.
    let rolling = solve_impact(&club, &ball, &ImpactParameters::default()).unwrap();
    assert_eq!(rolling.regime, ContactRegime::Rolling);
    let q = rolling.impulse_ns;
    assert!((q - q.dot(&n) * n).norm() < 0.4 * q.dot(&n));
}

#[test]
fn sliding_and_rolling_agree_at_the_friction_threshold() {
    // For a planar impact the initial slip is parallel to the rolling impulse, so at
    // μ = |P_t|/P_n of the rolling solution the sliding law must give the same impulse. Just
    // below the threshold (relative 1e-9) the two differ by ~1e-9 of the tangential impulse;
    // 1e-8 bounds that plus rounding.
    let ball = BallProperties::default();
    let club = default_club(&conditions_deg(40.0, 15.0, 1.0, 0.0, 0.0));
    let n = club.face_normal;
    let rolling = solve_impact(&club, &ball, &ImpactParameters::default()).unwrap();
    let p_n = rolling.impulse_ns.dot(&n);
    let threshold = (rolling.impulse_ns - p_n * n).norm() / p_n;
    let params = ImpactParameters { restitution: 0.83, friction: threshold * (1.0 - 1e-9) };
    let sliding = solve_impact(&club, &ball, &params).unwrap();
    assert_eq!(sliding.regime, ContactRegime::Sliding);
    assert!((sliding.impulse_ns - rolling.impulse_ns).norm() < 1e-8 * rolling.impulse_ns.norm());
}

#[test]
fn open_face_starts_right_and_curves_right_and_mirrors_closed_face() {
    // Mirror symmetry about the XZ plane is exact for the default (symmetric) clubhead, so the
    // closed-face shot must be the open one with Y negated, to rounding (1e-12 relative).
    let ball = BallProperties::default();
    let params = ImpactParameters::default();
    let open =
        solve_impact(&default_club(&conditions_deg(40.0, 12.0, 2.0, 4.0, 0.0)), &ball, &params)
            .unwrap();
    let closed =
        solve_impact(&default_club(&conditions_deg(40.0, 12.0, 2.0, -4.0, 0.0)), &ball, &params)
            .unwrap();
    assert!(open.launch_direction_rad > 0.0);
    assert!(open.sidespin_radps > 0.0 && open.spin_axis_tilt_rad > 0.0);
    assert!(rel(-closed.launch_direction_rad, open.launch_direction_rad) < 1e-12);
    assert!(rel(-closed.sidespin_radps, open.sidespin_radps) < 1e-12);
    assert!(rel(closed.backspin_radps, open.backspin_radps) < 1e-12);

    let flight = |launch: &Launch| {
        simulate_flight(
            &launch.ball_velocity_mps,
            &launch.ball_spin_radps,
            &ball,
            &FlightParameters::default(),
        )
        .unwrap()
    };
    let open_flight = flight(&open);
    let closed_flight = flight(&closed);
    // Starts right (launch direction) and the slice spin bends it further right.
    let start_line_lateral = -open_flight.carry_m * open.launch_direction_rad.tan();
    assert!(open_flight.lateral_m < start_line_lateral);
    assert!(rel(-closed_flight.lateral_m, open_flight.lateral_m) < 1e-9);
}

#[test]
fn vacuum_flight_matches_ballistic_closed_form() {
    // With ρ = 0 the acceleration is constant; RK4 and the cubic Hermite interpolant are exact
    // for quadratic motion, and bisection runs to full precision, so only rounding over ~6000
    // steps remains (~1e-13 relative). 1e-9 is tighter than the 1e-6 asked for yet safe.
    let ball = BallProperties::default();
    let params = FlightParameters { air_density_kg_m3: 0.0, ..FlightParameters::default() };
    let (speed, angle, g) = (50.0_f64, 30f64.to_radians(), 9.81);
    let velocity = speed * Vector3::new(angle.cos(), 0.0, angle.sin());
    // Spin is given to show that without air it has no effect.
    let flight =
        simulate_flight(&velocity, &Vector3::new(0.0, -300.0, 0.0), &ball, &params).unwrap();
    assert!(rel(flight.carry_m, speed * speed * (2.0 * angle).sin() / g) < 1e-9);
    assert!(rel(flight.apex_m, (speed * angle.sin()).powi(2) / (2.0 * g)) < 1e-9);
    assert!(rel(flight.flight_time_s, 2.0 * speed * angle.sin() / g) < 1e-9);
    assert!(rel(flight.landing_angle_rad, angle) < 1e-9);
    assert!(flight.lateral_m.abs() < 1e-12);
}

#[test]
fn blue_swing_carries_like_the_paper() {
    // The paper reports 185.06 m for this state with its own (unpublished) implementation of
    // the same models; our clubhead simplifications (CM straight behind the face, no rotation
    // at impact) and the paper's unknown details justify a few per cent, hence 6 %.
    let ball = BallProperties::default();
    let launch =
        solve_impact(&default_club(&blue_conditions()), &ball, &ImpactParameters::default())
            .unwrap();
    let flight = simulate_flight(
        &launch.ball_velocity_mps,
        &launch.ball_spin_radps,
        &ball,
        &FlightParameters::default(),
    )
    .unwrap();
    let smits = simulate_flight(
        &launch.ball_velocity_mps,
        &launch.ball_spin_radps,
        &ball,
        &FlightParameters { aero: AeroModel::SmitsSmith, ..FlightParameters::default() },
    )
    .unwrap();
    let rpm = 60.0 / std::f64::consts::TAU;
    eprintln!(
        "blue: ball speed {:.3} m/s, launch {:.3} deg, direction {:.3} deg, backspin {:.1} rpm, \
         sidespin {:.1} rpm, regime {:?}; USGA: carry {:.3} m, lateral {:.3} m, apex {:.3} m, \
         landing {:.2} deg, time {:.3} s; Smits & Smith: carry {:.3} m, lateral {:.3} m",
        launch.ball_speed_mps,
        launch.launch_angle_rad.to_degrees(),
        launch.launch_direction_rad.to_degrees(),
        launch.backspin_radps * rpm,
        launch.sidespin_radps * rpm,
        launch.regime,
        flight.carry_m,
        flight.lateral_m,
        flight.apex_m,
        flight.landing_angle_rad.to_degrees(),
        flight.flight_time_s,
        smits.carry_m,
        smits.lateral_m,
    );
    assert!(rel(flight.carry_m, 185.06) < 0.06, "carry {}", flight.carry_m);
    // Face 0.7° open to a square path: starts and curves right, i.e. negative lateral.
    assert!(flight.lateral_m < 0.0);
}

#[test]
fn flight_integrator_converges_at_fourth_order() {
    // Classical RK4 (and the cubic Hermite landing interpolant) have global error ∝ dt⁴, so
    // halving a coarse step must cut the carry error by 2⁴ = 16. Measured: 16.0 from 32 to
    // 16 ms; a third-order slip (e.g. a wrong stage) would give 8. The [14, 18] window
    // allows the higher-order terms still visible at these coarse steps. The 1 ms reference's
    // own error (extrapolated ~1e-14 m) and rounding (~1e-12 m over its 5,000 steps) are far
    // below the coarse errors (~1e-9 and 1e-8 m); the 1e-9 m check against a 0.5 ms run bounds
    // them with margin. The default 50 ms step's error follows from the 16 ms one times
    // (50/16)⁴ ≈ 95, about 1e-7 m (measured 8e-8 m): the 1 µm check leaves a factor ten and is
    // still 1e-4 of the centimetre to which carry is reported.
    let ball = BallProperties::default();
    let launch =
        solve_impact(&default_club(&blue_conditions()), &ball, &ImpactParameters::default())
            .unwrap();
    let carry = |dt: f64| {
        simulate_flight(
            &launch.ball_velocity_mps,
            &launch.ball_spin_radps,
            &ball,
            &FlightParameters { time_step_s: dt, ..FlightParameters::default() },
        )
        .unwrap()
        .carry_m
    };
    let reference = carry(1e-3);
    let ratio = (carry(32e-3) - reference) / (carry(16e-3) - reference);
    assert!((14.0..18.0).contains(&ratio), "error ratio {ratio}");
    assert!((reference - carry(5e-4)).abs() < 1e-9);
    assert!((carry(FlightParameters::default().time_step_s) - reference).abs() < 1e-6);
}

#[test]
fn default_flight_step_is_converged_across_shots() {
    // From a chip to a fast drive, a hook and a 60° pop-up whose apex speed falls below the
    // USGA lift term's Reynolds floor (a kink in C_L that lowers the method's order for a
    // step). The 1 ms step is converged to ~1e-12 m (see the test above). Measured errors of
    // the default step: at most 7e-5 m in carry, lateral and apex, 2e-6 s in flight time,
    // 4e-7 rad in landing angle; the bounds are a millimetre (a tenth of the centimetre carry
    // is reported to), 1e-4 s and 1e-5 rad, well above rounding yet far below what a wrong
    // stage or interpolant would give (the 32 ms errors of a third-order slip are ~centimetres).
    let ball = BallProperties::default();
    let rpm = std::f64::consts::PI / 30.0;
    // Ball speed (m/s), launch angle and direction (degrees), backspin and sidespin (rpm).
    let shots = [
        (58.6, 11.0, 1.0, 2600.0, 300.0),
        (80.0, 10.0, 0.0, 2000.0, 0.0),
        (70.0, 5.0, 0.0, 4000.0, 0.0),
        (65.0, 12.0, -2.0, 3000.0, -1500.0),
        (45.0, 20.0, 0.0, 5000.0, 0.0),
        (40.0, 25.0, 0.0, 4500.0, 0.0),
        (50.0, 60.0, 0.0, 3000.0, 0.0),
        (15.0, 40.0, 0.0, 5000.0, 0.0),
    ];
    for (speed, launch_deg, direction_deg, backspin_rpm, sidespin_rpm) in shots {
        let (elevation, direction) = (f64::to_radians(launch_deg), f64::to_radians(direction_deg));
        let heading = Vector3::new(direction.cos(), -direction.sin(), 0.0);
        let velocity = speed * (elevation.cos() * heading + elevation.sin() * Vector3::z());
        let spin =
            backspin_rpm * rpm * heading.cross(&Vector3::z()) - sidespin_rpm * rpm * Vector3::z();
        let default = simulate_flight(&velocity, &spin, &ball, &FlightParameters::default());
        let fine = FlightParameters { time_step_s: 1e-3, ..FlightParameters::default() };
        let (default, fine) =
            (default.unwrap(), simulate_flight(&velocity, &spin, &ball, &fine).unwrap());
        let shot = format!("{speed} m/s at {launch_deg} deg, {backspin_rpm} rpm");
        assert!((default.carry_m - fine.carry_m).abs() < 1e-3, "{shot}: carry");
        assert!((default.lateral_m - fine.lateral_m).abs() < 1e-3, "{shot}: lateral");
        assert!((default.apex_m - fine.apex_m).abs() < 1e-3, "{shot}: apex");
        assert!((default.flight_time_s - fine.flight_time_s).abs() < 1e-4, "{shot}: time");
        assert!((default.landing_angle_rad - fine.landing_angle_rad).abs() < 1e-5, "{shot}: angle");
    }
}

#[test]
fn trajectory_is_stored_only_when_asked() {
    let ball = BallProperties::default();
    let velocity = Vector3::new(55.0, -1.0, 12.0);
    let spin = Vector3::new(0.0, -280.0, 10.0);
    let quiet = simulate_flight(&velocity, &spin, &ball, &FlightParameters::default()).unwrap();
    assert!(quiet.trajectory.is_empty());
    let params = FlightParameters { record_trajectory: true, ..FlightParameters::default() };
    let recorded = simulate_flight(&velocity, &spin, &ball, &params).unwrap();
    let points = &recorded.trajectory;
    assert_eq!(points[0], (0.0, Vector3::zeros()));
    let (t_last, p_last) = *points.last().unwrap();
    assert_eq!(t_last, recorded.flight_time_s);
    assert_eq!(p_last.x, recorded.carry_m);
    assert_eq!(p_last.y, recorded.lateral_m);
    // The landing point is found by bisection to full precision on the interpolant.
    assert!(p_last.z.abs() < 1e-9);
    assert!(points.windows(2).all(|w| w[1].0 > w[0].0));
    // Samples are a step apart, so one lies within half a step of the apex, where the height
    // is below the apex by at most ½ g (dt/2)²: the velocity is horizontal there, so drag has
    // no vertical part and the lift only holds the ball up.
    let highest = points.iter().map(|(_, p)| p.z).fold(f64::MIN, f64::max);
    let dt = params.time_step_s;
    assert!(highest <= recorded.apex_m && recorded.apex_m - highest < 9.81 * dt * dt / 8.0);
    // Recording does not change the result.
    assert_eq!(quiet.carry_m, recorded.carry_m);
}

#[test]
fn aerodynamic_coefficients_match_hand_values() {
    // Hand-evaluated from the published formulas (Re = 1.5e5 is 1.5 in the USGA's units; for
    // Smits & Smith Re = 1.9e5 puts the sine at its maximum). Only rounding differs: 1e-12.
    let usga = AeroModel::Usga.coefficients(0.1, 1.5e5);
    assert!(rel(usga.drag, 0.2028 + 0.028466 + 0.02475 - 0.02159) < 1e-12);
    assert!(rel(usga.lift, 0.0860 + 0.06463 - 0.0122 / 2.25 + 0.014789) < 1e-12);
    let smits = AeroModel::SmitsSmith.coefficients(0.1, 1.9e5);
    assert!(rel(smits.drag, 0.24 + 0.018 + 0.06) < 1e-12);
    assert!(rel(smits.lift, 0.54 * 0.1_f64.powf(0.4)) < 1e-12);
    // The Re⁻² guard: lift is bounded and flat below the floor, and untouched above it.
    let at_floor = AeroModel::Usga.coefficients(0.1, USGA_MIN_REYNOLDS);
    let below = AeroModel::Usga.coefficients(0.1, 1e2);
    assert_eq!(below.lift, at_floor.lift);
    assert!(below.lift > 0.0);
    assert!(rel(at_floor.lift, 0.0860 + 0.06463 - 0.0122 / 0.25 + 0.014789) < 1e-12);
}

#[test]
fn invalid_or_impossible_inputs_give_typed_errors() {
    let ball = BallProperties::default();
    let params = ImpactParameters::default();

    // Moving away from the ball (path pointing back at the golfer's rear).
    let away = default_club(&conditions_deg(40.0, 12.0, 0.0, 0.0, 180.0));
    assert!(matches!(
        solve_impact(&away, &ball, &params),
        Err(ImpactError::NoApproach { normal_velocity_mps }) if normal_velocity_mps > 0.0
    ));

    let club = default_club(&blue_conditions());
    let bad_e = ImpactParameters { restitution: 1.5, friction: 0.4 };
    assert!(matches!(
        solve_impact(&club, &ball, &bad_e),
        Err(ImpactError::InvalidParameter { name: "restitution", .. })
    ));
    let mut skewed = club;
    skewed.orientation[(0, 1)] += 0.1;
    assert!(matches!(solve_impact(&skewed, &ball, &params), Err(ImpactError::NotRotation { .. })));
    let mut long_normal = club;
    long_normal.face_normal *= 1.01;
    assert!(matches!(
        solve_impact(&long_normal, &ball, &params),
        Err(ImpactError::NotUnitNormal { .. })
    ));
    assert!(matches!(
        ClubheadAtImpact::from_conditions(
            &conditions_deg(40.0, 90.0, 0.0, 0.0, 0.0),
            &ClubheadGeometry::default()
        ),
        Err(ImpactError::InvalidParameter { .. })
    ));

    let flight_params = FlightParameters::default();
    let spin = Vector3::new(0.0, -300.0, 0.0);
    assert!(matches!(
        simulate_flight(&Vector3::new(f64::NAN, 0.0, 10.0), &spin, &ball, &flight_params),
        Err(FlightError::NonFiniteInput { .. })
    ));
    let short = FlightParameters { max_time_s: 1.0, ..flight_params };
    assert!(matches!(
        simulate_flight(&Vector3::new(50.0, 0.0, 20.0), &spin, &ball, &short),
        Err(FlightError::NoLanding { max_time_s, .. }) if max_time_s == 1.0
    ));
    // Without gravity pulling down the ball would never come back to its start height.
    for gravity in [Vector3::zeros(), Vector3::new(0.0, 0.0, 9.81), Vector3::new(9.81, 0.0, 0.0)] {
        let params = FlightParameters { gravity_mps2: gravity, ..flight_params };
        assert!(matches!(
            simulate_flight(&Vector3::new(50.0, 0.0, 20.0), &spin, &ball, &params),
            Err(FlightError::InvalidParameter { name: "gravity's vertical component", .. })
        ));
    }
    // Beyond Mach 0.5 or a spin ratio of 1 neither coefficient model means anything: at
    // 1e5 m/s the flight gave a NaN landing angle, at 3e5 rpm a negative carry.
    let fast = Vector3::new(1e5, 0.0, 2e4);
    let limit = format!("at most {} m/s", runtime::ball::MAX_LAUNCH_SPEED_MPS);
    assert!(matches!(
        simulate_flight(&fast, &spin, &ball, &flight_params),
        Err(FlightError::InvalidParameter { name: "launch speed", expected, .. })
            if expected.contains(&limit)
    ));
    let level = Vector3::new(70.0, 0.0, 10.0);
    let whirl = Vector3::new(0.0, -1.01 * level.norm() / ball.radius_m, 0.0);
    assert!(matches!(
        simulate_flight(&level, &whirl, &ball, &flight_params),
        Err(FlightError::InvalidParameter { name: "launch spin ratio r|ω|/|v|", value, .. })
            if (value - 1.01).abs() < 1e-12
    ));
    let limit = Vector3::new(0.0, -level.norm() / ball.radius_m, 0.0);
    assert!(simulate_flight(&level, &limit, &ball, &flight_params).is_ok());
    // Launched level with backspin, the lift raises the ball: it flies as if launched a hair
    // upward, continuous with launches just above level (148 m at 1e-9°), not landing at once.
    let backspin = Vector3::new(0.0, -3000.0 * std::f64::consts::PI / 30.0, 0.0);
    let level = simulate_flight(&Vector3::new(70.0, 0.0, 0.0), &backspin, &ball, &flight_params)
        .expect("a level launch flies");
    let hair = simulate_flight(&Vector3::new(70.0, 0.0, 1e-9), &backspin, &ball, &flight_params)
        .expect("a launch a hair upward flies");
    assert!(level.carry_m > 100.0, "{}", level.carry_m);
    assert!((level.carry_m - hair.carry_m).abs() < 1e-6, "{} {}", level.carry_m, hair.carry_m);
    // A ball launched downward lands at once, without error.
    let topped =
        simulate_flight(&Vector3::new(30.0, 0.0, -3.0), &spin, &ball, &flight_params).unwrap();
    assert_eq!(topped.carry_m, 0.0);
    assert!(rel(topped.landing_angle_rad, 0.1_f64.atan()) < 1e-12);
}

/// The clubhead `from_conditions` built before the face could curve: the ball at the face
/// centre F (the origin), the normal n_F from the loft and face angle, the CM `cg_depth_m`
/// behind F and the principal axes on the face, written out operation for operation.
fn centred_flat_club(c: &ClubheadConditions, g: &ClubheadGeometry) -> ClubheadAtImpact {
    let (sin_l, cos_l) = c.dynamic_loft_rad.sin_cos();
    let (sin_f, cos_f) = c.face_angle_rad.sin_cos();
    let (sin_a, cos_a) = c.attack_angle_rad.sin_cos();
    let (sin_p, cos_p) = c.path_angle_rad.sin_cos();
    let normal = Vector3::new(cos_l * cos_f, -cos_l * sin_f, sin_l);
    let behind = -normal;
    let toe = normal.cross(&Vector3::z()).normalize();
    ClubheadAtImpact {
        cm_position_m: g.cg_depth_m * behind,
        cm_velocity_mps: c.speed_mps * Vector3::new(cos_a * cos_p, -cos_a * sin_p, sin_a),
        angular_velocity_radps: Vector3::zeros(),
        orientation: Matrix3::from_columns(&[toe.cross(&behind), toe, behind]),
        mass_kg: g.mass_kg,
        principal_inertia_kgm2: g.principal_inertia_kgm2,
        contact_point_m: Vector3::zeros(),
        face_normal: normal,
    }
}

/// Every number of a clubhead state, as bits.
fn club_bits(c: &ClubheadAtImpact) -> Vec<u64> {
    let vectors = [
        c.cm_position_m,
        c.cm_velocity_mps,
        c.angular_velocity_radps,
        c.principal_inertia_kgm2,
        c.contact_point_m,
        c.face_normal,
    ];
    vectors
        .iter()
        .flat_map(|v| v.iter())
        .chain(c.orientation.iter())
        .chain([&c.mass_kg])
        .map(|x| x.to_bits())
        .collect()
}

/// Every number of a launch, as bits.
fn launch_bits(l: &Launch) -> Vec<u64> {
    let vectors = [
        l.ball_velocity_mps,
        l.ball_spin_radps,
        l.clubhead_velocity_mps,
        l.clubhead_angular_velocity_radps,
        l.impulse_ns,
    ];
    let scalars = [
        l.ball_speed_mps,
        l.launch_angle_rad,
        l.launch_direction_rad,
        l.backspin_radps,
        l.sidespin_radps,
        l.spin_axis_tilt_rad,
    ];
    vectors.iter().flat_map(|v| v.iter()).chain(scalars.iter()).map(|x| x.to_bits()).collect()
}

/// A 12 in bulge, Tutelman's typical driver (see `ClubheadGeometry::bulge_radius_m`).
const BULGE_M: f64 = 0.3048;

fn curved_geometry(bulge: Option<f64>, roll: Option<f64>) -> ClubheadGeometry {
    ClubheadGeometry { bulge_radius_m: bulge, roll_radius_m: roll, ..ClubheadGeometry::default() }
}

fn at_contact(conditions: &ClubheadConditions, toe_m: f64, up_m: f64) -> ClubheadConditions {
    ClubheadConditions { contact_toe_m: toe_m, contact_up_m: up_m, ..*conditions }
}

#[test]
fn flat_face_default_reproduces_the_centred_clubhead_bit_for_bit() {
    // No radius and no offset must leave the clubhead, and so the launch and all flown from it,
    // exactly those of a flat face with centred contact: bits, not a tolerance.
    let ball = BallProperties::default();
    let geometry = ClubheadGeometry::default();
    assert_eq!((geometry.bulge_radius_m, geometry.roll_radius_m), (None, None));
    for conditions in [
        blue_conditions(),
        conditions_deg(40.0, 12.0, 2.0, 4.0, -3.0),
        conditions_deg(35.0, 30.0, -3.0, -2.0, 1.0),
        conditions_deg(45.0, 9.0, 0.0, 0.0, 0.0),
    ] {
        let club = ClubheadAtImpact::from_conditions(&conditions, &geometry).unwrap();
        let reference = centred_flat_club(&conditions, &geometry);
        assert_eq!(club_bits(&club), club_bits(&reference));
        let launch = solve_impact(&club, &ball, &ImpactParameters::default()).unwrap();
        let expected = solve_impact(&reference, &ball, &ImpactParameters::default()).unwrap();
        assert_eq!(launch_bits(&launch), launch_bits(&expected));
    }
}

#[test]
fn centred_hit_on_a_curved_face_launches_as_on_a_flat_face() {
    // At the face centre the curved face has the flat face's normal and point, so the launch
    // is the same number for number (zero tilt: cos 0 = 1 and sin 0 = 0 exactly).
    let ball = BallProperties::default();
    let params = ImpactParameters::default();
    let flat = solve_impact(&default_club(&blue_conditions()), &ball, &params).unwrap();
    let curved_club = ClubheadAtImpact::from_conditions(
        &blue_conditions(),
        &curved_geometry(Some(BULGE_M), Some(0.25)),
    )
    .unwrap();
    assert_eq!(solve_impact(&curved_club, &ball, &params).unwrap(), flat);
}

#[test]
fn face_curvature_tilts_the_normal_by_offset_over_radius() {
    // Hand values: a toe offset t on a bulge R turns the normal by t/R toward the toe, a high
    // offset u on a roll R' by u/R' toward the crown, and the contact point lies on the circle
    // (or, with both, the torus) whose radial direction is that normal. Everything is a few
    // trigonometric and vector operations on unit vectors, so rounding is ~1e-16; 1e-13 leaves
    // margin, while tilting by a sine or tangent instead of the angle would be off by ~α³/6 ≈
    // 5e-5 rad here, and a wrong direction by O(α).
    let conditions = blue_conditions();
    let centre = default_club(&conditions);
    let n_centre = centre.face_normal;
    let toe = n_centre.cross(&Vector3::z()).normalize();
    let up = toe.cross(&n_centre);
    let tilt = |n: &Vector3<f64>| n_centre.cross(n).norm().atan2(n_centre.dot(n));
    let tilt_direction = |n: &Vector3<f64>| (n - n.dot(&n_centre) * n_centre).normalize();
    let club = |toe_m: f64, up_m: f64, bulge: Option<f64>, roll: Option<f64>| {
        ClubheadAtImpact::from_conditions(
            &at_contact(&conditions, toe_m, up_m),
            &curved_geometry(bulge, roll),
        )
        .unwrap()
    };
    let (bulge, roll) = (BULGE_M, 0.25);
    let (t, u) = (0.02, 0.015);

    for (offset, direction) in [(t, toe), (-t, -toe)] {
        let toe_hit = club(offset, 0.0, Some(bulge), None);
        let n = toe_hit.face_normal;
        assert!((tilt(&n) - t / bulge).abs() < 1e-13, "bulge tilt {}", tilt(&n));
        assert!((tilt_direction(&n) - direction).norm() < 1e-13);
        // On the bulge circle, centred R behind the face centre, with the normal radial.
        let radial = toe_hit.contact_point_m - (centre.contact_point_m - bulge * n_centre);
        assert!((radial - bulge * n).norm() < 1e-13 * bulge);
        // A flat face leaves the normal alone and puts the point on the tangent plane.
        let flat = club(offset, 0.0, None, Some(roll));
        assert_eq!(flat.face_normal, n_centre);
        assert!((flat.contact_point_m - offset * toe).norm() < 1e-15);
    }

    let high_hit = club(0.0, u, Some(bulge), Some(roll));
    let n = high_hit.face_normal;
    assert!((tilt(&n) - u / roll).abs() < 1e-13, "roll tilt {}", tilt(&n));
    assert!((tilt_direction(&n) - up).norm() < 1e-13);
    let radial = high_hit.contact_point_m - (centre.contact_point_m - roll * n_centre);
    assert!((radial - roll * n).norm() < 1e-13 * roll);

    // Both: n = cos(u/R') (cos(t/R) n_F + sin(t/R) toe) + sin(u/R') up, and the point is on the
    // torus whose centre circle (radius R − R', about the axis `up` through the bulge centre)
    // lies at R' along −n from it.
    let both = club(t, u, Some(bulge), Some(roll));
    let n = both.face_normal;
    let (a, b) = (t / bulge, u / roll);
    assert!((n.dot(&n_centre) - b.cos() * a.cos()).abs() < 1e-13);
    assert!((n.dot(&toe) - b.cos() * a.sin()).abs() < 1e-13);
    assert!((n.dot(&up) - b.sin()).abs() < 1e-13);
    let bulge_centre = centre.contact_point_m - bulge * n_centre;
    let from_axis = both.contact_point_m - bulge_centre;
    let in_plane = (from_axis - from_axis.dot(&up) * up).normalize();
    let on_centre_circle = bulge_centre + (bulge - roll) * in_plane;
    assert!((both.contact_point_m - on_centre_circle - roll * n).norm() < 1e-13 * roll);
}

#[test]
fn curved_face_on_a_rotation_free_head_acts_as_a_turned_face() {
    // Without head rotation (inertia 1e30: the contact matrix's lever terms are ~1e-33 of its
    // mass terms) the impact depends only on the normal and the head's velocity. So a toe hit
    // on a bulge R of a face with no loft is a centred hit on a face open by t/R, and a high
    // hit on a roll R' is one with t/R' more loft: a second route to the same numbers, equal
    // to rounding (~1e-15 relative; 1e-12 as in the closed-form test above).
    let ball = BallProperties::default();
    let params = ImpactParameters::default();
    let rotation_free = ClubheadGeometry {
        principal_inertia_kgm2: Vector3::repeat(1e30),
        ..curved_geometry(Some(BULGE_M), Some(0.25))
    };
    let flat_rotation_free =
        ClubheadGeometry { bulge_radius_m: None, roll_radius_m: None, ..rotation_free };
    let launch = |conditions: &ClubheadConditions, geometry: &ClubheadGeometry| {
        let club = ClubheadAtImpact::from_conditions(conditions, geometry).unwrap();
        solve_impact(&club, &ball, &params).unwrap()
    };
    let (t, u) = (0.02, 0.015);
    let cases = [
        (
            at_contact(&conditions_deg(40.0, 0.0, 2.0, 0.0, 0.0), t, 0.0),
            conditions_deg(40.0, 0.0, 2.0, (t / BULGE_M).to_degrees(), 0.0),
        ),
        (
            at_contact(&conditions_deg(40.0, 12.0, 2.0, 0.0, 0.0), 0.0, u),
            conditions_deg(40.0, 12.0 + (u / 0.25).to_degrees(), 2.0, 0.0, 0.0),
        ),
    ];
    for (curved, turned) in cases {
        let on_curve = launch(&curved, &rotation_free);
        let on_turned = launch(&turned, &flat_rotation_free);
        let v = on_turned.ball_velocity_mps;
        let w = on_turned.ball_spin_radps;
        assert!((on_curve.ball_velocity_mps - v).norm() < 1e-12 * v.norm());
        assert!((on_curve.ball_spin_radps - w).norm() < 1e-12 * w.norm());
    }
    // The toe hit starts right (open), the high hit higher, as the turned faces do.
    let [(toe_hit, _), (high_hit, _)] = cases;
    let centre = |c: &ClubheadConditions| launch(&at_contact(c, 0.0, 0.0), &rotation_free);
    assert!(
        launch(&toe_hit, &rotation_free).launch_direction_rad
            > centre(&toe_hit).launch_direction_rad
    );
    assert!(
        launch(&high_hit, &rotation_free).launch_angle_rad > centre(&high_hit).launch_angle_rad
    );
}

#[test]
fn bulge_starts_a_toe_hit_right_and_cancels_most_of_the_gear_effect_hook() {
    // A toe hit turns the head open about its CM, and the gear effect spins the ball the other
    // way: a hook (negative sidespin) on a flat face. The bulge tilts the normal toward the
    // toe by α = t/R, which starts the ball right and adds slice spin, by design of the same
    // size as the hook (Tutelman's 12 in example: 338 rpm against 553 for a ¼ in miss). The
    // direction moves by less than α because the tangential impulse drags the ball toward the
    // clubhead's path: in Penner's 2D form by atan(v_t/v_n) ≈ 0.18 α, so ≈ 0.82 α (measured
    // 0.82 α); the [0.75, 0.9] window allows for the head's rotation, which the 2D form lacks.
    let ball = BallProperties::default();
    let params = ImpactParameters::default();
    let square = conditions_deg(40.15, 15.28, -0.14, 0.0, 0.0);
    let launch = |toe_m: f64, bulge: Option<f64>| {
        let club = ClubheadAtImpact::from_conditions(
            &at_contact(&square, toe_m, 0.0),
            &curved_geometry(bulge, None),
        )
        .unwrap();
        solve_impact(&club, &ball, &params).unwrap()
    };
    for toe_m in [0.00635, 0.02] {
        let flat = launch(toe_m, None);
        let bulged = launch(toe_m, Some(BULGE_M));
        let alpha = toe_m / BULGE_M;
        let turn = bulged.launch_direction_rad - flat.launch_direction_rad;
        assert!((0.75 * alpha..0.9 * alpha).contains(&turn), "{toe_m} m: turn {turn} of {alpha}");
        assert!(flat.sidespin_radps < 0.0, "{toe_m} m: flat-face toe hit should hook");
        assert!(
            flat.sidespin_radps < bulged.sidespin_radps && bulged.sidespin_radps < 0.0,
            "{toe_m} m: sidespin flat {} bulged {}",
            flat.sidespin_radps,
            bulged.sidespin_radps
        );
        // The default head is mirror-symmetric, so a heel hit is the toe hit mirrored: starts
        // left with a partly cancelled fade, to rounding (1e-12 as in the mirror test above).
        let heel = launch(-toe_m, Some(BULGE_M));
        assert!(rel(-heel.launch_direction_rad, bulged.launch_direction_rad) < 1e-12);
        assert!(rel(-heel.sidespin_radps, bulged.sidespin_radps) < 1e-12);
    }
}

#[test]
fn invalid_face_radii_and_contact_offsets_give_typed_errors() {
    let conditions = blue_conditions();
    for bad in [0.0, -0.3, f64::NAN, f64::INFINITY] {
        for (geometry, which) in [
            (curved_geometry(Some(bad), None), "face bulge radius"),
            (curved_geometry(Some(BULGE_M), Some(bad)), "face roll radius"),
        ] {
            let result = ClubheadAtImpact::from_conditions(&conditions, &geometry);
            assert!(
                matches!(result, Err(ImpactError::InvalidParameter { name, .. }) if name == which),
                "{which} = {bad}: {result:?}"
            );
        }
    }
    // Beyond half the rules' largest head (127 mm by 71.12 mm) the ball misses the face.
    // The messages state the limits the checks use.
    let expected = |result: Result<ClubheadAtImpact, ImpactError>| match result {
        Err(ImpactError::InvalidParameter { expected, .. }) => expected,
        other => panic!("{other:?}"),
    };
    let edge = |toe, up| {
        ClubheadAtImpact::from_conditions(
            &at_contact(&conditions, toe, up),
            &ClubheadGeometry::default(),
        )
    };
    assert!(expected(edge(1.0, 0.0)).contains(&runtime::ball::MAX_CONTACT_TOE_M.to_string()));
    assert!(expected(edge(0.0, 1.0)).contains(&runtime::ball::MAX_CONTACT_UP_M.to_string()));
    let tight = curved_geometry(Some(0.05), None);
    let narrow = expected(ClubheadAtImpact::from_conditions(&conditions, &tight));
    assert!(narrow.contains(&format!("{} m", runtime::ball::MIN_FACE_RADIUS_M)), "{narrow}");
    for (contact, which) in [
        (at_contact(&conditions, f64::NAN, 0.0), "contact toe offset"),
        (at_contact(&conditions, 0.0, f64::NEG_INFINITY), "contact up offset"),
        (at_contact(&conditions, 0.0636, 0.0), "contact toe offset"),
        (at_contact(&conditions, -90.0, 0.0), "contact toe offset"),
        (at_contact(&conditions, 0.0, -0.0356), "contact up offset"),
    ] {
        let result = ClubheadAtImpact::from_conditions(&contact, &ClubheadGeometry::default());
        assert!(
            matches!(result, Err(ImpactError::InvalidParameter { name, .. }) if name == which),
            "{which}: {result:?}"
        );
    }
}

#[test]
fn swingsim_ball_takes_face_radii_and_rejects_bad_ones() {
    // The flags reach the library unchanged, and a bad radius is bad input: exit code 2 and one
    // `error:` line naming the flag. Only the printing (degrees, rpm) and serde_json's default
    // float parsing (within an ulp or so) stand between the two: 1e-14.
    let swingsim = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_swingsim"))
            .args(["ball", "--speed-mps", "40.15", "--loft-deg", "15.28", "--attack-deg", "-0.14"])
            .args(["--face-deg", "0.7", "--contact-toe-m", "0.02"])
            .args(extra)
            .output()
            .expect("run swingsim")
    };
    for (flag, value) in [("--bulge-m", "0"), ("--bulge-m", "nan"), ("--roll-m", "-0.25")] {
        let output = swingsim(&[flag, value]);
        let stderr = String::from_utf8(output.stderr).unwrap();
        assert_eq!(output.status.code(), Some(2), "{flag} {value}: {stderr}");
        assert!(output.stdout.is_empty());
        let line = stderr.strip_suffix('\n').expect("one line");
        assert!(
            line.starts_with("error: ") && !line.contains('\n') && line.contains(flag),
            "{line}"
        );
    }

    let output = swingsim(&["--bulge-m", "0.3048", "--roll-m", "0.25", "--json"]);
    assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let conditions = at_contact(&blue_conditions(), 0.02, 0.0);
    let club =
        ClubheadAtImpact::from_conditions(&conditions, &curved_geometry(Some(BULGE_M), Some(0.25)))
            .unwrap();
    let launch =
        solve_impact(&club, &BallProperties::default(), &ImpactParameters::default()).unwrap();
    let field = |name: &str| report[name].as_f64().expect("a number");
    assert!(rel(field("launch_direction_deg"), launch.launch_direction_rad.to_degrees()) < 1e-14);
    assert!(
        rel(field("sidespin_rpm"), launch.sidespin_radps * 30.0 / std::f64::consts::PI) < 1e-14
    );
}

#[test]
fn the_model_files_ball_section_and_gravity_set_the_ball_the_contact_and_the_air() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let mut model = model_spec::load_model(&path).expect("the golfer model loads");
    // The shipped section is the reference's values, which the library's defaults also are.
    let shipped = BallSetup::of(&model);
    assert_eq!(shipped.properties, BallProperties::default());
    assert_eq!(shipped.impact, ImpactParameters::default());
    assert_eq!(shipped.flight, FlightParameters::default());
    // A vacuum on the Moon, a lighter ball, a softer face: each value lands where it belongs.
    model.gravity = [0.0, 0.0, -1.62];
    model.ball.air_density = 0.0;
    model.ball.mass = 0.04;
    model.ball.restitution = 0.7;
    model.ball.aerodynamics = model_spec::Aerodynamics::SmitsSmith;
    let setup = BallSetup::of(&model);
    assert_eq!(setup.properties.mass_kg, 0.04);
    assert_eq!(setup.impact.restitution, 0.7);
    assert_eq!(setup.flight.aero, AeroModel::SmitsSmith);
    let (speed, angle, g) = (30.0_f64, 30f64.to_radians(), 1.62);
    let velocity = speed * Vector3::new(angle.cos(), 0.0, angle.sin());
    let flight =
        simulate_flight(&velocity, &Vector3::zeros(), &setup.properties, &setup.flight).unwrap();
    // Exact for quadratic motion up to rounding, as in the vacuum test above.
    assert!(rel(flight.carry_m, speed * speed * (2.0 * angle).sin() / g) < 1e-9);
}

#[test]
fn swingsim_flight_flies_with_the_models_coefficients() {
    // A high-spin iron shot: the USGA regression (fitted to drivers) keeps it aloft past the
    // time limit and says so; Smits & Smith, chosen in the model's ball section, lands it.
    let path = edited_golfer("smits", |m| m["ball"]["aerodynamics"] = "smits_smith".into());
    let flight = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_swingsim"))
            .args(["flight", "--ball-speed-mps", "50", "--launch-deg", "20"])
            .args(["--backspin-rpm", "9000", "--json"])
            .args(extra)
            .output()
            .expect("run swingsim")
    };
    let usga = flight(&[]);
    let stderr = String::from_utf8(usga.stderr).unwrap();
    assert_eq!(usga.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("not landed") && stderr.contains("smits_smith"), "{stderr}");
    let smits = flight(&["--model", path.to_str().unwrap()]);
    std::fs::remove_file(&path).unwrap();
    assert_eq!(smits.status.code(), Some(0), "{}", String::from_utf8_lossy(&smits.stderr));
    let report: serde_json::Value = serde_json::from_slice(&smits.stdout).unwrap();
    let ball = BallProperties::default();
    let spin = 9000.0 * std::f64::consts::PI / 30.0;
    let (v, a) = (50.0_f64, 20f64.to_radians());
    let expected = simulate_flight(
        &(v * Vector3::new(a.cos(), 0.0, a.sin())),
        &Vector3::new(0.0, -spin, 0.0),
        &ball,
        &FlightParameters { aero: AeroModel::SmitsSmith, ..FlightParameters::default() },
    )
    .unwrap();
    assert!(rel(report["carry_m"].as_f64().unwrap(), expected.carry_m) < 1e-12);
}

#[test]
fn a_study_flies_the_ball_of_its_model() {
    use runtime::study::{DEFAULT_START, Study};
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let mut model = model_spec::load_model(&path).expect("the golfer model loads");
    model.ball.restitution = 0.7;
    model.ball.air_density = 1.0;
    let study = Study::<_, 4, 8>::new(generated::models::golfer_rigid::Simulator, &model).unwrap();
    assert_eq!(study.ball_setup(), &BallSetup::of(&model));
    let swing = study.swing().simulate(&DEFAULT_START).expect("the start reaches the ball");
    let outcome = study.ball(&swing.clubhead).unwrap();
    let setup = BallSetup::of(&model);
    let club = study.clubhead_at_impact(&swing.clubhead);
    let launch = solve_impact(&club, &setup.properties, &setup.impact).unwrap();
    assert_eq!(outcome.launch, launch);
    let default_launch =
        solve_impact(&club, &BallProperties::default(), &ImpactParameters::default()).unwrap();
    assert!(launch.ball_speed_mps < default_launch.ball_speed_mps);
}

#[test]
fn swingsim_ball_strikes_with_the_models_clubhead() {
    let path = edited_golfer("heavy", |m| m["club"]["clubhead"]["mass_kg"] = 0.3.into());
    let output = Command::new(env!("CARGO_BIN_EXE_swingsim"))
        .args(["ball", "--speed-mps", "40.15", "--loft-deg", "15.28", "--json"])
        .args(["--model", path.to_str().unwrap()])
        .output()
        .expect("run swingsim");
    std::fs::remove_file(&path).unwrap();
    assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let conditions = ClubheadConditions {
        speed_mps: 40.15,
        dynamic_loft_rad: 15.28f64.to_radians(),
        attack_angle_rad: 0.0,
        face_angle_rad: 0.0,
        path_angle_rad: 0.0,
        contact_toe_m: 0.0,
        contact_up_m: 0.0,
    };
    let launch = |mass_kg: f64| {
        let geometry = ClubheadGeometry { mass_kg, ..ClubheadGeometry::default() };
        let club = ClubheadAtImpact::from_conditions(&conditions, &geometry).unwrap();
        solve_impact(&club, &BallProperties::default(), &ImpactParameters::default()).unwrap()
    };
    let heavy = launch(0.3);
    assert!(heavy.ball_speed_mps > launch(0.2).ball_speed_mps + 1.0);
    assert!(rel(report["ball_speed_mps"].as_f64().unwrap(), heavy.ball_speed_mps) < 1e-12);
}

/// The workspace's golfer model edited by `edit`, written to a temporary file (its shaft file
/// made absolute, since it is resolved from the model file's directory).
fn edited_golfer(name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> std::path::PathBuf {
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models");
    let mut model: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(models.join("golfer.json")).unwrap())
            .unwrap();
    model["club"]["shaft"]["file"] =
        serde_json::Value::from(models.join("shafts/blue.json").to_str().unwrap());
    edit(&mut model);
    let path = std::env::temp_dir().join(format!("swingsim-{name}-{}.json", std::process::id()));
    std::fs::write(&path, model.to_string()).unwrap();
    path
}
