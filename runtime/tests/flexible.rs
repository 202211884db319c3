//! Swings with the flexible shafts: tip-deflection infeasibility, determinism of the parallel
//! comparison whatever the thread count, plots, and the optimised blue swing.

use std::path::{Path, PathBuf};

use runtime::optimize::NelderMeadOptions;
use runtime::simulator::{
    Job, Outcome, Simulator, UnknownSimulator, run_simulator, run_simulators,
};
use runtime::study::DEFAULT_START;

fn model() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

fn simulate(shaft: Simulator, sample_interval: Option<f64>) -> Outcome {
    run_simulator(
        shaft,
        &model(),
        &Job::Simulate(DEFAULT_START.to_vec()),
        sample_interval,
        &mut |_| {},
    )
    .expect("the start timings reach the ball")
}

#[test]
fn shaft_names_round_trip_and_unknown_names_list_the_available_ones() {
    for shaft in Simulator::ALL {
        assert_eq!(Simulator::from_name(shaft.name()), Ok(shaft));
    }
    let e = Simulator::from_name("x").unwrap_err();
    assert_eq!(e, UnknownSimulator { name: "x".into() });
    assert_eq!(e.to_string(), "unknown shaft `x`: available: green, orange, red, blue, rigid");
}

#[test]
fn a_whipped_shaft_is_reported_but_infeasible() {
    // The rigid club's start timings whip the blue shaft's tip far past the 0.15 m limit
    // (measured 0.345 m): the swing still reaches the ball and is reported, with cost +∞.
    let blue = simulate(Simulator::Blue, Some(1e-3));
    let terms = &blue.objective;
    assert!(terms.max_tip_deflection > 0.15, "{terms:?}");
    assert!(!terms.feasible && terms.cost() == f64::INFINITY);
    assert!(terms.value.is_finite() && blue.metrics.speed > 20.0);
    // The observer's maximum over steps bounds the 1 ms samples' (which are interpolated
    // within steps) to within the between-step variation: 1 %.
    let series = blue.series.as_ref().unwrap();
    let sampled = series.tip_deflection.iter().fold(0.0_f64, |m, &d| m.max(d));
    assert!(sampled <= terms.max_tip_deflection * 1.01, "{sampled} vs {terms:?}");
    assert!(sampled >= terms.max_tip_deflection * 0.99, "{sampled} vs {terms:?}");
    // It starts from the static sag, not undeformed.
    assert_eq!(series.tip_deflection[0], blue.initial_tip_deflection_m);
    assert!(blue.initial_tip_deflection_m > 1e-3);

    // The rigid club cannot deflect.
    let rigid = simulate(Simulator::Rigid, None);
    assert_eq!(rigid.objective.max_tip_deflection, 0.0);
    assert!(rigid.objective.feasible);
}

#[test]
fn parallel_comparison_is_bit_identical_with_one_and_two_threads() {
    // A cheap setting: one flexible and the rigid shaft, a 10-evaluation budget per
    // Nelder–Mead run (the feasibility phase and the optimisation proper) and no restarts.
    let model = model();
    let options =
        NelderMeadOptions { max_evaluations: Some(10), max_restarts: 0, ..Default::default() };
    let job = Job::Optimize {
        start: DEFAULT_START.to_vec(),
        optimizer: options.into(),
        goal: Default::default(),
    };
    let shafts = [Simulator::Green, Simulator::Rigid];
    let run = |threads: usize| -> String {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let runs = pool.install(|| run_simulators(&shafts, &model, &job, Some(2e-3), &|_, _| {}));
        assert_eq!(runs.iter().map(|r| r.simulator).collect::<Vec<_>>(), shafts);
        // Debug prints every f64 in its shortest round-trip form: equal strings are equal bits.
        let results: Vec<_> = runs.into_iter().map(|r| r.result).collect();
        format!("{results:?}")
    };
    let one = run(1);
    // The distal scan (not bounded by the evaluation budget) gives the green shaft a feasible
    // start, so both shafts have an outcome.
    assert!(one.starts_with("[Ok(Outcome") && !one.contains("Err("), "{}", &one[..200]);
    let two = run(2);
    // Not assert_eq!: the strings are ~200 kB.
    assert!(one == two, "results differ between 1 and 2 threads");
}

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("swingsim-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn plots_are_written_as_png_and_svg() {
    let rigid = simulate(Simulator::Rigid, Some(1e-3));
    let dir = scratch_dir("plots");
    let written = runtime::plot::write_plots(&[&rigid], &dir).expect("plots are written");
    let names: Vec<String> =
        written.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    assert_eq!(
        names,
        [
            "rigid_swing.png",
            "rigid_swing.svg",
            "torques.png",
            "torques.svg",
            "trajectory.png",
            "trajectory.svg"
        ]
    );
    for path in &written {
        let bytes = std::fs::read(path).unwrap();
        assert!(bytes.len() > 1000, "{} is {} bytes", path.display(), bytes.len());
        if path.extension().unwrap() == "png" {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", path.display());
        } else {
            let text = String::from_utf8(bytes).unwrap();
            // Text is kept as text in SVG: the axis label is there.
            assert!(text.starts_with("<svg"), "{}", path.display());
            let trajectory = path.file_stem().unwrap() == "trajectory";
            let x_label = if trajectory { "down-range X (m)" } else { "time (s)" };
            assert!(text.contains(x_label), "{}", path.display());
        }
    }
    // No temporary file is left behind.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn optimized_blue_swing_is_square_in_time_and_proximal_to_distal() {
    // The paper's method, whose optimum this checks against the paper's swing.
    let model = model();
    let job = Job::Optimize {
        start: DEFAULT_START.to_vec(),
        optimizer: NelderMeadOptions::default().into(),
        goal: Default::default(),
    };
    let blue = run_simulator(Simulator::Blue, &model, &job, Some(1e-4), &mut |_| {}).unwrap();
    assert!(blue.objective.feasible, "{:?}", blue.objective);
    assert!((0.20..=0.30).contains(&blue.impact_time), "impact at {} s", blue.impact_time);
    let face = blue.metrics.face_angle.to_degrees();
    assert!(face.abs() <= 1.0, "face angle {face}°");
    // Proximal-to-distal: the torso's angular velocity peaks before the shoulder's, which
    // peaks before the wrist's (0.1 ms samples).
    let series = blue.series.as_ref().unwrap();
    let peak = |i: usize| {
        let (k, _) = series
            .u
            .iter()
            .enumerate()
            .fold((0, f64::MIN), |(k, m), (j, u)| if u[i] > m { (j, u[i]) } else { (k, m) });
        series.times[k]
    };
    let (torso, shoulder, wrist) = (peak(0), peak(1), peak(3));
    assert!(torso < shoulder && shoulder < wrist, "peaks at {torso}, {shoulder}, {wrist} s");
}

/// The blue swing from the default start, solved tightly by Dormand–Prince (rtol 1e-10).
fn tight_reference(
    swing: &runtime::swing::Swing<generated::models::golfer_blue::Simulator, 10, 20>,
) -> runtime::swing::SwingResult<10> {
    use runtime::integrate::Options;
    use runtime::swing::Method;
    swing
        .clone()
        .with_method(Method::DormandPrince)
        .with_options(Options { rtol: 1e-10, atol: 1e-12, ..Options::default() })
        .simulate(&DEFAULT_START)
        .unwrap()
}

/// The face centre's speed (m/s).
fn speed(h: &generated::ClubheadState) -> f64 {
    h.face_centre_velocity.iter().map(|v| v * v).sum::<f64>().sqrt()
}

#[test]
fn rosenbrock_swing_matches_a_tight_dormand_prince_swing_in_fewer_evaluations() {
    use generated::models::golfer_blue::Simulator as Blue;
    use runtime::integrate::Options;
    use runtime::swing::{Method, Swing};
    let swing = Swing::<Blue, 10, 20>::new(Blue, &model()).unwrap();
    assert_eq!(swing.search_method(), Method::RosenbrockW);
    // The candidates' setting, rtol 1e-4.
    let fast = swing.simulate_candidate(&DEFAULT_START).unwrap();
    let reference = tight_reference(&swing);
    // Measured: 8e-7 s, 6e-5 m/s and 2e-5 in the face normal; the bounds are what the reported
    // precision needs (1 µs, 0.01 m/s, 0.01° ≈ 1.7e-4).
    assert!((fast.impact_time - reference.impact_time).abs() < 1e-6);
    assert!((speed(&fast.clubhead) - speed(&reference.clubhead)).abs() < 1e-2);
    for k in 0..3 {
        let d = fast.clubhead.face_normal[k] - reference.clubhead.face_normal[k];
        assert!(d.abs() < 1.7e-4, "face normal {k}: {d}");
    }
    // Every absolute tolerance scales with the relative one (rtol × a typical magnitude), so
    // tightening rtol tightens the whole solve: at 1e-6 both errors fall more than tenfold,
    // which absolute floors fixed at the default's would not allow (measured 120× in the impact
    // time and 18× in the speed).
    let tight = swing
        .clone()
        .with_method(Method::RosenbrockW)
        .with_options(Options { rtol: 1e-6, ..Options::default() })
        .simulate(&DEFAULT_START)
        .unwrap();
    let impact_error =
        |r: &runtime::swing::SwingResult<10>| (r.impact_time - reference.impact_time).abs();
    let speed_error = |r: &runtime::swing::SwingResult<10>| {
        (speed(&r.clubhead) - speed(&reference.clubhead)).abs()
    };
    assert!(impact_error(&tight) * 10.0 < impact_error(&fast), "{:?}", tight.stats);
    assert!(speed_error(&tight) * 10.0 < speed_error(&fast), "{:?}", tight.stats);
    // The explicit solver at the same tolerances is bound by the 950 Hz axial mode.
    let explicit = swing
        .clone()
        .with_method(Method::DormandPrince)
        .simulate_candidate(&DEFAULT_START)
        .unwrap();
    assert!(
        2 * fast.stats.rhs_evaluations < explicit.stats.rhs_evaluations,
        "Rosenbrock–W {:?}, Dormand–Prince {:?}",
        fast.stats,
        explicit.stats
    );
}

#[test]
fn the_reported_swing_keeps_the_bounds_in_fewer_evaluations_than_rosenbrock() {
    use generated::models::golfer_blue::Simulator as Blue;
    use runtime::integrate::Options;
    use runtime::swing::{Method, Swing};
    let swing = Swing::<Blue, 10, 20>::new(Blue, &model()).unwrap();
    assert_eq!(swing.method(), Method::AdditiveRungeKutta);
    let reference = tight_reference(&swing);
    // Errors in speed (m/s) and in the face normal (a unit vector: 1.7e-4 is about 0.01°).
    let errors = |r: &runtime::swing::SwingResult<10>| {
        let normal = (0..3)
            .map(|k| (r.clubhead.face_normal[k] - reference.clubhead.face_normal[k]).abs())
            .fold(0.0, f64::max);
        ((speed(&r.clubhead) - speed(&reference.clubhead)).abs(), normal)
    };
    // The additive pair at its reported setting against ROS34PW2 at the setting that kept the
    // contract with it: inside the contract's speed and angle bounds (measured 1.1e-4 m/s and
    // 3.2e-6 in the normal, against 2.1e-6 m/s and 5.2e-6), in fewer evaluations.
    let additive = swing.simulate(&DEFAULT_START).unwrap();
    let rosenbrock = swing
        .clone()
        .with_method(Method::RosenbrockW)
        .with_options(Options { rtol: 3e-5, ..Options::default() })
        .simulate(&DEFAULT_START)
        .unwrap();
    let (speed_error, normal_error) = errors(&additive);
    assert!(speed_error < 5e-3 && normal_error < 1.7e-4, "{speed_error:e} m/s, {normal_error:e}");
    assert!(
        additive.stats.rhs_evaluations < rosenbrock.stats.rhs_evaluations,
        "additive {:?}, Rosenbrock–W {:?}",
        additive.stats,
        rosenbrock.stats
    );
}
