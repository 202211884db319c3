//! Torque generators against hand-computed values of eq. 1 and the corrected force–velocity
//! factor (model reference section 3), with the torso parameters of Table 2.

use runtime::muscle::{
    ECCENTRIC_CAP, MuscleError, MuscleSet, Timing, TorqueGenerator, switch_times,
};

/// Table 2's torso generator.
fn torso_spec(coordinate: usize) -> model_spec::TorqueGenerator {
    model_spec::TorqueGenerator {
        name: "torso".into(),
        coordinate,
        max_torque: 200.0,
        activation_time: 0.02,
        deactivation_time: 0.04,
        gamma: 3.0,
        max_velocity: 30.0,
        law: model_spec::ForceVelocityLaw::Hill,
        eccentric_plateau: Some(ECCENTRIC_CAP),
    }
}

fn torso() -> TorqueGenerator {
    TorqueGenerator::from(&torso_spec(0))
}

/// Hand values below are written to 17 significant digits from the closed forms, and the
/// implementation evaluates the same closed forms (through `exp_m1`): they agree to rounding,
/// a few ulps of values ~100 N·m, so 1e-12 N·m is tight without being fragile.
const TORQUE_TOL: f64 = 1e-12;
/// The same for the dimensionless factor, of order 1.
const FACTOR_TOL: f64 = 1e-14;

#[test]
fn activation_ramps_match_eq_1() {
    let g = torso();
    let timing = Timing::new(0.05, 0.15).unwrap();
    let cases = [
        // Before and at switch-on: nothing (the ramp starts from zero, so it is continuous).
        (0.0, 0.0),
        (0.05, 0.0),
        // One activation time constant later: Tm (1 − e^{−1}).
        (0.07, 126.42411176571153),
        // At switch-off, five time constants: Tm (1 − e^{−5}).
        (0.15, 198.65241060018292),
        // One deactivation constant after switch-off: Tm [(1 − e^{−7}) − (1 − e^{−1})].
        (0.19, 73.39351184117756),
    ];
    for (t, expected) in cases {
        let value = g.activation(timing, t);
        assert!((value - expected).abs() < TORQUE_TOL, "t = {t}: {value}");
    }
}

#[test]
fn equal_switch_times_give_a_short_pulse() {
    // Eq. 1 with t_on = t_off is Tm (e^{−s/τ_deact} − e^{−s/τ_act}), not zero: at s = 0.02 s,
    // Tm (e^{−0.5} − e^{−1}).
    let g = torso();
    let timing = Timing::new(0.1, 0.1).unwrap();
    let value = g.activation(timing, 0.12);
    assert!((value - 47.73024370823822).abs() < TORQUE_TOL, "{value}");
}

#[test]
fn force_velocity_factor_matches_the_hill_form() {
    let g = torso();
    let cases = [
        // Isometric.
        (0.0, 1.0),
        // (30 − 10)/(30 + 30).
        (10.0, 1.0 / 3.0),
        // Eccentric below the cap: (30 + 1)/(30 − 3).
        (-1.0, 31.0 / 27.0),
        // Faster than ωmax: the muscle cannot shorten that fast.
        (30.0, 0.0),
        (30.5, 0.0),
        (1e3, 0.0),
        // Past the plateau start, at the formula's pole and beyond it: the cap.
        (-5.0, ECCENTRIC_CAP),
        (-10.0, ECCENTRIC_CAP),
        (-100.0, ECCENTRIC_CAP),
    ];
    for (omega, expected) in cases {
        let value = g.force_velocity(omega);
        assert!((value - expected).abs() < FACTOR_TOL, "ω = {omega}: {value}");
    }
    assert!(g.force_velocity(f64::NAN).is_nan());
}

#[test]
fn factor_is_continuous_at_its_kinks() {
    let g = torso();
    // −ωmax·0.5/(1 + 1.5Γ) = −15/5.5.
    let plateau = g.plateau_rate();
    assert!((plateau - -2.727272727272727).abs() < FACTOR_TOL);
    assert_eq!(g.velocity_kinks(), [plateau, 30.0]);
    // |f'| ≤ 120/21.8² ≈ 0.25 near the plateau start and 1/120 near ωmax (f' =
    // −ωmax(1 + Γ)/(ωmax + Γω)²), so a 1e-9 rad/s step moves f by under 1e-9: a jump would
    // show as a difference of order 1.
    let delta = 1e-9;
    assert!((g.force_velocity(plateau + delta) - ECCENTRIC_CAP).abs() < 1e-9);
    assert!((g.force_velocity(plateau - delta) - ECCENTRIC_CAP).abs() < 1e-9);
    assert!(g.force_velocity(30.0 - delta).abs() < 1e-9);
}

#[test]
fn torque_is_activation_times_factor() {
    let g = torso();
    let timing = Timing::new(0.05, 0.15).unwrap();
    // Tm (1 − e^{−1}) · 31/27.
    let value = g.torque(timing, 0.07, -1.0);
    assert!((value - 145.15360980507623).abs() < TORQUE_TOL, "{value}");
    assert_eq!(g.torque(timing, 0.07, 31.0), 0.0);
}

#[test]
fn timings_are_validated() {
    assert!(Timing::new(0.0, 0.0).is_ok());
    assert!(Timing::new(0.1, 0.1).is_ok());
    for (on, off) in [(-0.01, 0.2), (0.3, 0.2), (f64::NAN, 0.2), (0.1, f64::INFINITY)] {
        let error = Timing::new(on, off).unwrap_err();
        assert!(matches!(error, MuscleError::InvalidTiming { .. }), "{error}");
    }
    let t = Timing::new(0.05, 0.2).unwrap();
    assert_eq!((t.on(), t.off()), (0.05, 0.2));
}

#[test]
fn muscle_set_fills_the_generalized_torques() {
    // Two generators on coordinates 2 and 0 of a four-coordinate model.
    let mut arm = torso_spec(2);
    arm.max_torque = 60.0;
    let set = MuscleSet::new(&[torso_spec(0), arm]);
    assert_eq!(set.generators().len(), 2);
    assert_eq!(set.generators()[1].coordinate(), 2);

    let timings = set.timings(&[0.05, 0.15, 0.0, 0.3]).unwrap();
    let rates = [-1.0, 7.0, 10.0, 3.0];
    let mut torques = [f64::NAN; 4];
    set.torques(&timings, 0.07, &rates, &mut torques);
    // Coordinate 0: as in `torque_is_activation_times_factor`. Coordinate 2: 60 (1 − e^{−3.5})
    // · 1/3 (switched on at 0, 0.07 s = 3.5 τ_act, ω = 10).
    let arm_expected = 60.0 * (1.0 - (-3.5f64).exp()) / 3.0;
    assert!((torques[0] - 145.15360980507623).abs() < TORQUE_TOL);
    assert!((torques[2] - arm_expected).abs() < TORQUE_TOL);
    assert_eq!((torques[1], torques[3]), (0.0, 0.0));
}

#[test]
fn flat_timings_need_two_valid_values_per_generator() {
    let set = MuscleSet::new(&[torso_spec(0), torso_spec(1)]);
    assert_eq!(
        set.timings(&[0.1, 0.2, 0.3]).unwrap_err(),
        MuscleError::TimingCount { expected: 4, found: 3 }
    );
    assert_eq!(
        set.timings(&[0.1, 0.2, 0.3, 0.25]).unwrap_err(),
        MuscleError::Generator {
            generator: "torso".into(),
            source: Box::new(MuscleError::InvalidTiming { on: 0.3, off: 0.25 })
        }
    );
}

#[test]
fn switch_times_are_sorted_and_unique() {
    let timings = [
        Timing::new(0.1, 0.3).unwrap(),
        Timing::new(0.0, 0.1).unwrap(),
        Timing::new(0.05, 0.2).unwrap(),
    ];
    assert_eq!(switch_times(&timings), vec![0.0, 0.05, 0.1, 0.2, 0.3]);
}

/// The readings of eq. 2 a model may choose: the printed form's magnitude is 1/Γ at rest, 0 at
/// ωmax and reaches its cap continuously at ωmax(1 − cΓ)/(1 + c); Hill's law reaches another
/// cap continuously; without a cap Hill's law grows to its pole at −ωmax/Γ.
#[test]
fn other_readings_of_the_force_velocity_factor() {
    let reading = |law, eccentric_plateau| {
        TorqueGenerator::from(&model_spec::TorqueGenerator {
            law,
            eccentric_plateau,
            ..torso_spec(0)
        })
    };
    let printed = reading(model_spec::ForceVelocityLaw::PrintedMagnitude, Some(1.5));
    assert!((printed.force_velocity(0.0) - 1.0 / 3.0).abs() < FACTOR_TOL);
    assert_eq!(printed.force_velocity(30.0), 0.0);
    // (30 − 10)/(10 + 90) at ω = 10 rad/s.
    assert!((printed.force_velocity(10.0) - 0.2).abs() < FACTOR_TOL);
    let start = printed.plateau_rate();
    assert!((start - 30.0 * (1.0 - 4.5) / 2.5).abs() < 1e-12, "{start}");
    assert!((printed.force_velocity(start + 1e-9) - 1.5).abs() < 1e-9);
    assert_eq!(printed.force_velocity(start - 1.0), 1.5);

    let strong = reading(model_spec::ForceVelocityLaw::Hill, Some(1.8));
    let start = strong.plateau_rate();
    assert!((start + 30.0 * 0.8 / (1.0 + 5.4)).abs() < 1e-12, "{start}");
    assert!((strong.force_velocity(start + 1e-9) - 1.8).abs() < 1e-9);
    assert_eq!(strong.force_velocity(-20.0), 1.8);

    let unbounded = reading(model_spec::ForceVelocityLaw::Hill, None);
    // (30 + 5)/(30 − 15) at ω = −5 rad/s, past the default cap's start.
    assert!((unbounded.force_velocity(-5.0) - 35.0 / 15.0).abs() < FACTOR_TOL);
    assert_eq!(unbounded.force_velocity(-10.0), f64::INFINITY);
    assert_eq!(unbounded.plateau_rate(), -10.0);
}

/// The slopes a swing's sensitivities use, against central differences of the torque: along
/// t_on and t_off on each side of the switches, and along the rate on the rational part and
/// past ωmax.
#[test]
fn the_torques_slopes_are_its_derivatives() {
    let g = torso();
    let (on, off) = (0.05, 0.15);
    let torque = |on: f64, off: f64, t: f64, w: f64| g.torque(Timing::new(on, off).unwrap(), t, w);
    let timing = Timing::new(on, off).unwrap();
    let h = 1e-7;
    for (t, w) in [(0.07, 2.0), (0.2, -1.0), (0.16, 10.0), (0.12, 0.0)] {
        let [d_on, d_off] = g.timing_slopes(timing, t, w, false);
        let fd_on = (torque(on + h, off, t, w) - torque(on - h, off, t, w)) / (2.0 * h);
        let fd_off = (torque(on, off + h, t, w) - torque(on, off - h, t, w)) / (2.0 * h);
        assert!((d_on - fd_on).abs() < 1e-5 * fd_on.abs().max(1.0), "t_on at {t}: {d_on} {fd_on}");
        assert!((d_off - fd_off).abs() < 1e-5 * fd_off.abs().max(1.0), "t_off at {t}: {d_off}");
        let d_w = g.rate_slope(timing, t, w);
        let fd_w = (torque(on, off, t, w + h) - torque(on, off, t, w - h)) / (2.0 * h);
        assert!((d_w - fd_w).abs() < 1e-5 * fd_w.abs().max(1.0), "ω at {t}, {w}: {d_w} {fd_w}");
    }
    // At the switch-on itself: zero from before, the ramp's full slope −Tm/τ_act from after.
    assert_eq!(g.timing_slopes(timing, on, 0.0, false)[0], 0.0);
    let after = g.timing_slopes(timing, on, 0.0, true)[0];
    assert!((after + 200.0 / 0.02).abs() < 1e-9, "{after}");
    // Past ωmax the generator gives nothing, so nothing changes it.
    assert_eq!(g.rate_slope(timing, 0.1, 31.0), 0.0);
    assert_eq!(g.timing_slopes(timing, 0.1, 31.0, false), [0.0, 0.0]);
}
