//! Driven joints: the spin-up profile's closed forms, the spline through captured samples,
//! and the model file's drives reaching the state-space solve.

use runtime::drive::{Drives, Kinematics, Prescribed, Spline};

/// Central differences of the angle and rate agree with the rate and acceleration.
fn assert_consistent(motion: &dyn Fn(f64) -> Kinematics, t: f64, tol: f64) {
    let h = 1e-5;
    let (p, m, k) = (motion(t + h), motion(t - h), motion(t));
    let rate = (p.angle - m.angle) / (2.0 * h);
    let acceleration = (p.rate - m.rate) / (2.0 * h);
    assert!((rate - k.rate).abs() < tol, "rate at {t}: {rate} vs {}", k.rate);
    assert!(
        (acceleration - k.acceleration).abs() < tol,
        "acc at {t}: {acceleration} vs {}",
        k.acceleration
    );
}

#[test]
fn spin_up_matches_kane_ryan_and_banerjee() {
    let spin = Prescribed::SpinUp { final_rate: 6.0, duration: 15.0 };
    // Rate (Ωs/T)(t − (T/2π) sin 2πt/T); Ωs from T on, with θ(T) = Ωs T/2.
    for t in [0.5, 3.0, 7.5, 12.0, 14.9] {
        let expected = 6.0 / 15.0
            * (t - 15.0 / (2.0 * std::f64::consts::PI)
                * (2.0 * std::f64::consts::PI * t / 15.0).sin());
        assert!((spin.at(t).rate - expected).abs() < 1e-12, "t = {t}");
        assert_consistent(&|t| spin.at(t), t, 1e-6);
    }
    let end = spin.at(15.0);
    assert!((end.angle - 45.0).abs() < 1e-12 && (end.rate - 6.0).abs() < 1e-12);
    assert_eq!(spin.at(20.0), Kinematics { angle: 45.0 + 30.0, rate: 6.0, acceleration: 0.0 });
    assert_eq!(spin.at(0.0), Kinematics { angle: 0.0, rate: 0.0, acceleration: 0.0 });
}

#[test]
fn spline_interpolates_samples_and_converges_on_a_smooth_motion() {
    // Through the samples, with zero curvature at the ends (natural spline).
    let times = [0.0, 0.1, 0.25, 0.3, 0.5];
    let values = [0.0, 0.4, -0.2, 0.1, 1.0];
    let s = Spline::new(&times, &values);
    for (t, v) in times.iter().zip(values) {
        assert!((s.at(*t).angle - v).abs() < 1e-14);
    }
    assert!(s.at(0.0).acceleration.abs() < 1e-12 && s.at(0.5).acceleration.abs() < 1e-12);
    // Within a segment the spline is a cubic: central differences with h = 1e-5 are exact
    // to h²/6 times its third derivative (≲ 1e3 here), about 1e-8.
    for t in [0.05, 0.2, 0.28, 0.45] {
        assert_consistent(&|t| s.at(t), t, 1e-7);
    }
    // Linear data stay linear, and beyond the samples the end rate continues.
    let line = Spline::new(&[0.0, 1.0, 3.0], &[1.0, 3.0, 7.0]);
    assert!((line.at(2.0).angle - 5.0).abs() < 1e-14 && (line.at(2.0).rate - 2.0).abs() < 1e-14);
    assert!((line.at(4.0).angle - 9.0).abs() < 1e-13);
    // sin t sampled every 0.05 s: away from the ends the rate is within h³/24 · max|sin⁗|
    // ≈ 5e-6 of cos t (O(h³); measured at most 4.9e-7).
    let ts: Vec<f64> = (0..=40).map(|i| i as f64 * 0.05).collect();
    let ys: Vec<f64> = ts.iter().map(|t| t.sin()).collect();
    let sine = Spline::new(&ts, &ys);
    for t in [0.52, 1.0, 1.37] {
        let err = (sine.at(t).rate - f64::cos(t)).abs();
        assert!(err < 5e-6, "t = {t}: rate off by {err:e}");
    }
}

#[test]
fn model_file_drives_reach_the_state() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/spinup.json");
    let model = model_spec::load_model(&path).unwrap();
    let drives = Drives::new(&model);
    assert!(!drives.is_empty());
    let mut out = [(0, 0.0); 4];
    assert_eq!(drives.accelerations(7.5, &mut out), 1);
    // The hub (coordinate 0) at mid spin-up: θ̈ = (Ωs/T)(1 − cos π) = 2Ωs/T.
    assert_eq!(out[0].0, 0);
    assert!((out[0].1 - 2.0 * 6.0 / 15.0).abs() < 1e-12);
    let (mut q, mut u) = ([1.0; 4], [1.0; 4]);
    drives.initial_state(0.0, &mut q, &mut u);
    assert_eq!((q[0], u[0]), (0.0, 0.0));
}
