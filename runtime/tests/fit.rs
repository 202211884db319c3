//! Golfers of other strengths: the scaled model, the stronger golfer's faster swing, and the
//! choice of the best shaft.

use std::path::Path;

use runtime::fit::{FitError, best_shaft, with_strength};
use runtime::simulator::{Job, Simulator, run_simulator};
use runtime::study::DEFAULT_START;

fn model() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

#[test]
fn strength_scales_every_maximum_torque_and_nothing_else() {
    let model = model();
    let strong = with_strength(&model, 1.25).unwrap();
    for (a, b) in model.torque_generators.iter().zip(&strong.torque_generators) {
        assert_eq!(b.max_torque, 1.25 * a.max_torque);
        assert_eq!(
            (b.activation_time, b.gamma, b.max_velocity),
            (a.activation_time, a.gamma, a.max_velocity)
        );
    }
    assert_eq!(with_strength(&model, 1.0).unwrap(), model);
    assert!(with_strength(&model, runtime::fit::MAX_STRENGTH).is_ok());
    assert!(with_strength(&model, runtime::fit::MIN_STRENGTH).is_ok());
    for bad in [0.0, 1e-300, 0.24, -1.0, 3.01, 1e6, f64::NAN, f64::INFINITY] {
        let e = with_strength(&model, bad).unwrap_err();
        assert!(matches!(e, FitError::InvalidStrength(v) if v.to_bits() == bad.to_bits()), "{e}");
    }
}

#[test]
fn a_stronger_golfer_swings_faster_and_the_best_shaft_is_the_best_feasible_one() {
    let model = model();
    let job = Job::Optimize {
        start: DEFAULT_START.to_vec(),
        optimizer: Default::default(),
        goal: Default::default(),
    };
    let optimized = |strength: f64| {
        let golfer = with_strength(&model, strength).unwrap();
        run_simulator(Simulator::Rigid, &golfer, &job, None, &mut |_| {}).unwrap()
    };
    let (weak, strong) = (optimized(0.8), optimized(1.2));
    // Measured 41.9 and 49.3 m/s: more torque, more speed.
    assert!(
        strong.metrics.speed > weak.metrics.speed + 3.0,
        "{} {}",
        weak.metrics.speed,
        strong.metrics.speed
    );

    // The rigid club's start whips the green shaft past the deflection limit: infeasible, so
    // never the best, whatever its score.
    let whipped = run_simulator(
        Simulator::Green,
        &model,
        &Job::Simulate(DEFAULT_START.to_vec()),
        None,
        &mut |_| {},
    )
    .unwrap();
    assert!(!whipped.objective.feasible);
    assert_eq!(best_shaft([&whipped]), None);
    // Relabelled copies of real outcomes, so that each shaft's score is known: the highest
    // feasible score wins wherever it stands, an infeasible one loses even when it is higher,
    // and of equal scores the first.
    let as_shaft = |o: &runtime::simulator::Outcome, shaft: Simulator, score: f64| {
        let mut o = o.clone();
        (o.simulator, o.shaft, o.score) = (shaft, shaft.name().to_owned(), score);
        o
    };
    let (low, high) =
        (as_shaft(&weak, Simulator::Blue, 40.0), as_shaft(&strong, Simulator::Red, 45.0));
    let infeasible_high = as_shaft(&whipped, Simulator::Green, 50.0);
    assert_eq!(best_shaft([&low, &high]), Some("red"));
    assert_eq!(best_shaft([&high, &low]), Some("red"));
    assert_eq!(best_shaft([&infeasible_high, &low]), Some("blue"));
    assert_eq!(best_shaft([&low, &infeasible_high, &high]), Some("red"));
    let tie = as_shaft(&strong, Simulator::Orange, 45.0);
    assert_eq!(best_shaft([&tie, &high]), Some("orange"));
    assert_eq!(best_shaft([&high, &tie]), Some("red"));
}

#[test]
fn one_strength_per_generator_scales_each_and_checks_each() {
    let model = model();
    let factors = [0.8, 1.0, 1.25, 2.0];
    let golfer = runtime::fit::with_strengths(&model, &factors).unwrap();
    for ((a, b), f) in model.torque_generators.iter().zip(&golfer.torque_generators).zip(factors) {
        assert_eq!(b.max_torque, f * a.max_torque);
    }
    assert_eq!(
        runtime::fit::with_strengths(&model, &[1.1; 4]).unwrap(),
        with_strength(&model, 1.1).unwrap()
    );
    assert!(matches!(
        runtime::fit::with_strengths(&model, &[1.0; 3]),
        Err(FitError::StrengthCount { given: 3, generators: 4 })
    ));
    assert!(matches!(
        runtime::fit::with_strengths(&model, &[1.0, 1.0, 3.5, 1.0]),
        Err(FitError::InvalidStrength(s)) if s == 3.5
    ));
}
