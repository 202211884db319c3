//! The predictive swing on the rigid club: impact metrics on hand-made clubhead states, the
//! objective's band arithmetic, impact location, determinism and an optimised swing.

use std::path::Path;

use generated::models::golfer_rigid::Simulator;
use generated::{Club, ClubheadState};
use runtime::integrate::Options;
use runtime::metrics::{ImpactMetrics, elevation, heading};
use runtime::muscle::MuscleError;
use runtime::objective::{Objective, band_distance};
use runtime::optimize::NelderMeadOptions;
use runtime::study::{DEFAULT_START, Study};
use runtime::swing::{RigidSwing, SwingError, SwingResult};

fn model() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

fn study() -> Study<Simulator, 4, 8> {
    Study::new(Simulator, &model()).expect("the rigid study builds")
}

/// A direction with the given elevation above the horizontal and heading from +X toward −Y.
fn direction(elevation: f64, heading: f64) -> [f64; 3] {
    [elevation.cos() * heading.cos(), -elevation.cos() * heading.sin(), elevation.sin()]
}

/// Angles recovered by atan2 from vectors built with sin/cos: a few ulps of error each, so
/// 1e-12 rad is far above rounding yet far below any sign or convention mistake.
const ANGLE_TOL: f64 = 1e-12;

#[test]
fn metrics_recover_the_angles_of_hand_made_clubhead_states() {
    let (attack, path, loft, face) =
        (3f64.to_radians(), -2.5f64.to_radians(), 14f64.to_radians(), 1.5f64.to_radians());
    let speed = 41.3;
    let address = [0.2, -1.4, -1.1];
    let v = direction(attack, path);
    let state = ClubheadState {
        com_velocity: v.map(|x| speed * x),
        face_normal: direction(loft, face),
        face_centre: [0.2, -1.37, -1.16],
        ..ClubheadState::default()
    };
    let m = ImpactMetrics::new(&state, &address);
    assert!((m.speed - speed).abs() < 1e-12 * speed, "speed {}", m.speed);
    assert!((m.attack_angle - attack).abs() < ANGLE_TOL, "attack {}", m.attack_angle);
    assert!((m.path_angle - path).abs() < ANGLE_TOL, "path {}", m.path_angle);
    assert!((m.dynamic_loft - loft).abs() < ANGLE_TOL, "loft {}", m.dynamic_loft);
    assert!((m.face_angle - face).abs() < ANGLE_TOL, "face {}", m.face_angle);
    // Offsets are plain differences: exact to rounding of the subtraction.
    assert!((m.face_offset_y - 0.03).abs() < 1e-15);
    assert!((m.face_offset_z + 0.06).abs() < 1e-15);
    assert!((m.face_offset() - 0.03f64.hypot(0.06)).abs() < 1e-15);
}

#[test]
fn metric_sign_conventions_match_the_model_reference() {
    // Moving toward the target and toward −Y (away from the golfer): path positive, in-to-out.
    assert!((heading(&[1.0, -1.0, 0.0]) - 45f64.to_radians()).abs() < ANGLE_TOL);
    // A normal turned toward +Y (the golfer) is closed for a right-hander: negative face angle.
    assert!((heading(&[1.0, 1.0, 0.0]) + 45f64.to_radians()).abs() < ANGLE_TOL);
    // Upward is positive elevation, whatever the horizontal direction.
    assert!((elevation(&[0.0, -1.0, 1.0]) - 45f64.to_radians()).abs() < ANGLE_TOL);
    assert!((elevation(&[3.0, 0.0, -3.0]) + 45f64.to_radians()).abs() < ANGLE_TOL);
    // The address face normal (cos λ, 0, sin λ): square and lofted by the static loft.
    let study = study();
    let address = study.swing().address();
    let m = ImpactMetrics::new(address, &address.face_centre);
    let static_loft = study.clubhead().static_loft;
    assert!((m.dynamic_loft - static_loft).abs() < 1e-12, "loft {}", m.dynamic_loft);
    assert!(m.face_angle.abs() < 1e-12, "face {}", m.face_angle);
    assert_eq!((m.face_offset_y, m.face_offset_z), (0.0, 0.0));
}

#[test]
fn band_distance_is_zero_inside_and_linear_outside() {
    let band = [2.0, 6.0];
    assert_eq!(band_distance(4.0, band), 0.0);
    assert_eq!(band_distance(2.0, band), 0.0);
    assert_eq!(band_distance(6.0, band), 0.0);
    assert_eq!(band_distance(1.5, band), 0.5);
    assert_eq!(band_distance(-1.0, band), 3.0);
    assert_eq!(band_distance(7.25, band), 1.25);
    // A point band is the absolute value.
    assert_eq!(band_distance(-0.75, [0.0, 0.0]), 0.75);
}

#[test]
fn objective_is_speed_minus_weighted_band_distances_in_degrees() {
    let objective = Objective {
        weights: [1.0, 2.0, 3.0, 4.0],
        face_offset_weight: 10.0,
        attack_band_deg: [2.0, 6.0],
        loft_band_deg: [10.0, 15.0],
        max_tip_deflection: 0.15,
    };
    let metrics = ImpactMetrics {
        speed: 40.0,
        attack_angle: 1f64.to_radians(),    // 1° below the band
        path_angle: (-0.5f64).to_radians(), // |−0.5°|
        face_angle: 2f64.to_radians(),      // 2° open
        dynamic_loft: 16f64.to_radians(),   // 1° above the band
        face_offset_y: 0.03,
        face_offset_z: 0.04, // 5 cm from the ball
    };
    let terms = objective.terms(&metrics, 0.1);
    // Degree round trips cost an ulp or two: 1e-12 is rounding, not physics.
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(terms.attack, 1.0) && close(terms.path, 0.5), "{terms:?}");
    assert!(close(terms.face, 2.0) && close(terms.loft, 1.0), "{terms:?}");
    assert!(close(terms.face_offset, 0.05), "{terms:?}");
    let expected = 40.0 - 1.0 * 1.0 - 2.0 * 0.5 - 3.0 * 2.0 - 4.0 * 1.0 - 10.0 * 0.05;
    assert!(close(terms.value, expected), "M = {}, expected {expected}", terms.value);
    assert!(terms.feasible && terms.max_tip_deflection == 0.1);
    assert!(close(terms.cost(), -expected));
    // Beyond the deflection limit (or NaN): the same M, reported, but infeasible.
    for deflection in [0.150001, f64::NAN] {
        let whipped = objective.terms(&metrics, deflection);
        assert!(!whipped.feasible);
        assert_eq!(whipped.value, terms.value);
        assert_eq!(whipped.cost(), f64::INFINITY);
    }
    // At the limit exactly: still feasible.
    assert!(objective.terms(&metrics, 0.15).feasible);

    // Inside every band and square: M is the speed.
    let square = ImpactMetrics {
        attack_angle: 4f64.to_radians(),
        path_angle: 0.0,
        face_angle: 0.0,
        dynamic_loft: 12f64.to_radians(),
        face_offset_y: 0.0,
        face_offset_z: 0.0,
        ..metrics
    };
    assert_eq!(objective.value(&square), 40.0);
}

#[test]
fn the_model_file_objective_has_the_papers_weights_and_bands() {
    let objective = *study().objective();
    assert_eq!(objective.weights, [1.0; 4]);
    assert_eq!(objective.face_offset_weight, 0.0);
    assert_eq!(objective.attack_band_deg, [2.0, 6.0]);
    assert_eq!(objective.loft_band_deg, [10.0, 15.0]);
    assert_eq!(objective.max_tip_deflection, 0.15);
}

fn simulate(swing: &RigidSwing, timings: &[f64]) -> SwingResult<4> {
    swing.simulate_recorded(timings, 1e-3).expect("the start timings reach the ball")
}

#[test]
fn a_fixed_swing_reaches_impact_located_on_the_plane() {
    let study = study();
    let swing = study.swing();
    let plane_x = swing.address().face_centre[0];
    let result = simulate(swing, &DEFAULT_START);
    assert!(result.impact_time > 0.1 && result.impact_time < swing.max_time());

    // Re-evaluate the clubhead from the returned state: it is on the plane and moving toward
    // +X. The event is located to 1e-12 s, in which the face centre (about 40 m/s) moves 4e-11
    // m, so 1e-9 m is a margin of 25 over the locator's own width.
    let mut head = ClubheadState::default();
    Simulator.clubhead(&result.q, &result.u, &mut head);
    assert_eq!(head, result.clubhead);
    let miss = head.face_centre[0] - plane_x;
    assert!(miss.abs() < 1e-9, "face centre {miss:e} m off the plane");
    let vx = head.face_centre_velocity[0];
    assert!(vx > 10.0, "face centre must move toward the target, v_x = {vx}");

    // The impact is the *rising* crossing: the face centre starts down-range of the plane at
    // the top of the backswing and passes it toward −X first; that crossing does not count.
    let trajectory = result.trajectory.as_ref().expect("recorded");
    let face_x = |i: usize| {
        let mut h = ClubheadState::default();
        Simulator.clubhead(&trajectory.q[i], &trajectory.u[i], &mut h);
        h.face_centre[0] - plane_x
    };
    assert!(face_x(0) > 0.0, "top of backswing down-range of the ball's plane");
    // Clearly behind (a millimetre), and before the last sample, which is the impact itself.
    let before_impact = trajectory.times.len() - 1;
    let behind = (0..before_impact).find(|&i| face_x(i) < -1e-3);
    assert!(behind.is_some(), "the face centre passed behind the plane before impact");
    assert_eq!(*trajectory.times.last().unwrap(), result.impact_time);
    assert!(trajectory.times.windows(2).all(|w| w[0] < w[1]));

    // The located time converges with the integration tolerance: a 1e-10 run agrees to the
    // default run's accuracy (rtol 1e-6 per step; measured difference 2.3e-7 s).
    let tight =
        swing.clone().with_options(Options { rtol: 1e-10, atol: 1e-13, ..Options::default() });
    let reference = tight.simulate(&DEFAULT_START).unwrap();
    let dt = (reference.impact_time - result.impact_time).abs();
    assert!(dt < 1e-6, "impact time moves by {dt:e} s with the tolerance");
    assert!(reference.steps() > result.steps());
}

#[test]
fn a_generous_time_limit_changes_nothing_and_costs_nothing() {
    // The recorded trajectory is sampled as far as the swing goes, not up to the time limit:
    // with a limit of 1e9 s (a grid of 1e12 samples, were it made up front) the swing is the
    // same, sample for sample.
    let swing = study().swing().clone();
    let generous = swing.clone().with_max_time(1e9).expect("a valid limit");
    let (a, b) = (simulate(&swing, &DEFAULT_START), simulate(&generous, &DEFAULT_START));
    assert_eq!(a, b);
    assert_eq!(b.trajectory.expect("recorded").times.len(), (a.impact_time / 1e-3) as usize + 2);
}

#[test]
fn a_switch_within_rounding_of_the_start_is_a_switch_at_the_start() {
    // A subnormal onset (an optimiser can creep towards zero) is a breakpoint no step could
    // reach: it is dropped, and the swing is the one that switches on at t = 0, bit for bit.
    let swing = study().swing().clone();
    let mut at_zero = DEFAULT_START;
    at_zero[0] = 0.0;
    let mut subnormal = DEFAULT_START;
    subnormal[0] = 1e-320;
    let (a, b) = (swing.simulate(&subnormal).unwrap(), swing.simulate(&at_zero).unwrap());
    assert_eq!(
        (a.impact_time, a.q, a.u, a.clubhead, a.stats),
        (b.impact_time, b.q, b.u, b.clubhead, b.stats)
    );
}

#[test]
fn swings_are_bit_identical_run_to_run() {
    let study = study();
    let a = simulate(study.swing(), &DEFAULT_START);
    let b = simulate(study.swing(), &DEFAULT_START);
    assert_eq!(a.impact_time.to_bits(), b.impact_time.to_bits());
    assert_eq!(a.stats, b.stats);
    let bits = |r: &SwingResult<4>| -> Vec<u64> {
        let t = r.trajectory.as_ref().unwrap();
        let rows = t.q.iter().chain(&t.u).chain(&t.torques).flatten();
        rows.chain(&t.times).chain(&r.q).chain(&r.u).map(|x| x.to_bits()).collect()
    };
    assert_eq!(bits(&a), bits(&b));
    // A short optimisation too (the full one runs in `optimised_swing_…`).
    let options =
        NelderMeadOptions { max_evaluations: Some(60), max_restarts: 0, ..Default::default() };
    let x = study.optimize(&DEFAULT_START, options, None).unwrap();
    let y = study.optimize(&DEFAULT_START, options, None).unwrap();
    assert_eq!(x, y);
}

#[test]
fn infeasible_timings_are_typed_errors_and_cost_infinity() {
    let study = study();
    let swing = study.swing();
    let mut reversed = DEFAULT_START;
    reversed.swap(2, 3); // shoulder on after off
    assert!(matches!(
        swing.simulate(&reversed),
        Err(SwingError::Timing(MuscleError::Generator { generator, source }))
            if generator == "shoulder" && matches!(*source, MuscleError::InvalidTiming { .. })
    ));
    let mut negative = DEFAULT_START;
    negative[0] = -0.01;
    assert!(matches!(swing.simulate(&negative), Err(SwingError::Timing(_))));
    assert!(matches!(
        swing.simulate(&DEFAULT_START[..6]),
        Err(SwingError::Timing(MuscleError::TimingCount { expected: 8, found: 6 }))
    ));
    // Generators switched on too late to bring the club back before the limit.
    let late = [0.45, 0.5, 0.45, 0.5, 0.45, 0.5, 0.45, 0.5];
    assert!(matches!(swing.simulate(&late), Err(SwingError::NoImpact { max_time_s: 0.5 })));
    for bad in [&reversed[..], &late[..]] {
        assert_eq!(study.cost(bad), f64::INFINITY);
    }
}

#[test]
fn optimized_swing_hits_square_in_the_papers_time_window() {
    let study = study();
    let optimized = study.optimize(&DEFAULT_START, NelderMeadOptions::default(), None).unwrap();
    let best = &optimized.best;
    let m = &best.metrics;
    let t = best.swing.impact_time;
    assert!((0.20..=0.30).contains(&t), "impact at {t} s");
    let face = m.face_angle.to_degrees();
    assert!(face.abs() <= 1.0, "face angle {face}°");
    // Paper: 39–40 m/s with Table 2's generators. From the best of the distal scan's starts
    // this optimum is faster (measured 45.5 m/s; the README discusses the difference), and it
    // must beat the plain start's local optimum (39.3 m/s when the scan did not exist).
    assert!((39.0..=50.0).contains(&m.speed), "speed {} m/s", m.speed);
    let plain = study.evaluate(&DEFAULT_START).unwrap();
    assert!(best.objective.value > plain.objective.value + 1.0, "{:?}", best.objective);
    // The optimum trades at most a little speed for the bands: penalties under 1 m/s.
    assert!(m.speed - best.objective.value < 1.0, "{:?}", best.objective);
    // The reported swing is the search's best flown again to the accuracy a user reads
    // (rtol 1e-7 against the candidates' 1e-6): its M moves by the candidates' integration
    // error (measured 2.1e-3 m/s).
    assert!((-optimized.search_cost - best.objective.value).abs() < 5e-3, "{best:?}");

    // The ball from the real clubhead state: a drive, not a top.
    let ball = study.ball(&best.swing.clubhead).unwrap();
    assert!(ball.launch.ball_speed_mps > 1.3 * m.speed, "smash {}", ball.launch.ball_speed_mps);
    assert!(ball.flight.carry_m > 150.0, "carry {} m", ball.flight.carry_m);
}

#[test]
fn carry_goal_drives_farther_than_the_clubhead_objective() {
    use runtime::objective::Goal;
    let clubhead = study().optimize(&DEFAULT_START, NelderMeadOptions::default(), None).unwrap();
    let goal = Goal::Carry { lateral_weight: 1.0 };
    let carry = study()
        .with_goal(goal)
        .optimize(&DEFAULT_START, NelderMeadOptions::default(), None)
        .unwrap();
    let drive = carry.best.ball.as_ref().expect("the carry goal flies the ball");
    let (c, l) = (drive.flight.carry_m, drive.flight.lateral_m);
    // The score is the carry less the lateral deviation, and it is what was minimised, up to
    // the candidates' integration error (measured 3.3 cm).
    assert_eq!(carry.best.score, c - l.abs());
    assert!((carry.search_cost + carry.best.score).abs() < 0.05, "{:?}", carry.best.score);
    // The clubhead objective's best drive, flown the same way, carries less: the carry goal
    // trades the eq. 3 bands for launch (measured 219.4 m against 214.7 m).
    let reference = study().ball(&clubhead.best.swing.clubhead).unwrap().flight;
    assert!(c > reference.carry_m + 1.0, "{c} m against {} m", reference.carry_m);
    assert!(clubhead.best.ball.is_none());
}

#[test]
fn a_diverging_swing_says_when_and_why() {
    // A torso five million times too strong (beyond what a model file may hold, so set here)
    // tears the blue shaft apart within 2 ms: the error gives the time and the cause, not only
    // that the integration failed.
    let mut model = model();
    model.torque_generators[0].max_torque = 1e9;
    let study: Study<_, 10, 20> = Study::new(generated::models::golfer_blue::Simulator, &model)
        .expect("the blue study builds");
    let swing = study.swing();
    let text = swing.simulate_candidate(&DEFAULT_START).expect_err("it diverges").to_string();
    for words in ["failed at t = 0.00", "mass matrix is not positive definite"] {
        assert!(text.contains(words), "{text}");
    }
    // Solved tighter, the steps follow the shaft coming apart until the step budget runs out,
    // and the error says when.
    let text = swing.simulate(&DEFAULT_START).expect_err("it diverges").to_string();
    assert!(text.contains("integration failed") && text.contains("t = 0.0"), "{text}");
    let rigid: Study<_, 4, 8> = Study::new(Simulator, &model).expect("the rigid study builds");
    let text = rigid.swing().simulate(&DEFAULT_START).expect_err("the swing diverges").to_string();
    assert!(text.contains("integration failed") && text.contains("t = "), "{text}");
}

#[test]
fn a_ball_driven_into_the_ground_is_no_drive() {
    // The default start tops the ball with the rigid club (it leaves 28° downward). Scored as
    // a carry of 0, it beat every real drive once a large lateral weight made their scores
    // negative, and the carry search returned it.
    let study = study().with_goal(runtime::objective::Goal::Carry { lateral_weight: 1.0 });
    let topped = study.evaluate(&DEFAULT_START).expect("the start reaches the ball");
    let ball = topped.ball.as_ref().expect("the carry goal flies the ball");
    assert!(ball.launch.launch_angle_rad < 0.0, "{:?}", ball.launch);
    assert_eq!((ball.flight.carry_m, ball.flight.flight_time_s), (0.0, 0.0));
    assert!(topped.objective.feasible);
    assert_eq!(topped.cost, f64::INFINITY);
}
