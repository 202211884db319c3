//! The default optimiser's optima against the restarted Nelder–Mead's (fminsearch with five
//! restarts from the distal scan's best swing, as `swingsim optimize --optimizer nelder-mead`
//! finds them): for every simulator and both goals, at least as good to 0.01 (m/s of M, m of
//! the carry score), feasible, and within 1,000 swings (Nelder–Mead's took 952–5,814).

use std::path::Path;

use runtime::objective::Goal;
use runtime::optimize::Optimizer;
use runtime::simulator::{Job, Simulator, run_simulators};
use runtime::study::DEFAULT_START;

/// An optimum's value and the swings it took.
type Optimum = (f64, usize);

/// Nelder–Mead's optima from the default start on the shipped model: M (m/s) and the carry
/// score (m, carry less the lateral deviation), and the swings each took.
const NELDER_MEAD: [(Simulator, Optimum, Optimum); 5] = [
    (Simulator::Green, (45.52, 5814), (214.98, 3758)),
    (Simulator::Orange, (45.64, 2735), (214.28, 2479)),
    (Simulator::Red, (45.58, 3439), (214.31, 5340)),
    (Simulator::Blue, (45.24, 3278), (214.60, 1776)),
    (Simulator::Rigid, (45.70, 3241), (217.49, 952)),
];

/// How far below Nelder–Mead's optimum the default's may land.
const QUALITY: f64 = 0.01;

/// The most swings the default may fly for one optimisation.
const SWINGS: usize = 1000;

#[test]
fn the_default_optimiser_finds_at_least_nelder_meads_optima_in_fewer_swings() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let simulators = NELDER_MEAD.map(|(s, _, _)| s);
    let mut shortfalls = Vec::new();
    for (goal, name) in [(Goal::Clubhead, "M"), (Goal::Carry { lateral_weight: 1.0 }, "carry")] {
        let job =
            Job::Optimize { start: DEFAULT_START.to_vec(), optimizer: Optimizer::default(), goal };
        let runs = run_simulators(&simulators, &model, &job, None, &|_, _| {});
        for (run, (simulator, clubhead, carry)) in runs.into_iter().zip(NELDER_MEAD) {
            let outcome = run.result.expect("the optimisation succeeds");
            let (optimum, nelder_mead_swings) = match goal {
                Goal::Clubhead => clubhead,
                Goal::Carry { .. } => carry,
            };
            let summary = outcome.optimization.expect("an optimisation");
            assert!(outcome.objective.feasible, "{simulator:?} {name}: {:?}", outcome.objective);
            assert!(summary.evaluations <= SWINGS, "{simulator:?} {name}: {summary:?}");
            println!(
                "{simulator:?} {name}: {:.2} against {optimum:.2}, {} swings against \
                 {nelder_mead_swings}, {} right-hand sides, tip {:.4} m, {:.1} s",
                outcome.score,
                summary.evaluations,
                summary.rhs_evaluations,
                outcome.objective.max_tip_deflection,
                run.wall_time.as_secs_f64()
            );
            if outcome.score < optimum - QUALITY {
                shortfalls.push(format!("{simulator:?} {name}: {} < {optimum}", outcome.score));
            }
        }
    }
    assert!(shortfalls.is_empty(), "{shortfalls:#?}");
}

/// The distal scan only picks COBYLA's starts, so solving it a hundred times looser than the
/// swing's candidates (the default) instead of ten ends at the same optimum, to the bit.
#[test]
fn the_loose_scan_picks_the_starts_a_tighter_one_picks() {
    use runtime::constrained::CobylaOptions;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let tighter = CobylaOptions { scan_rtol_factor: 10.0, ..CobylaOptions::default() };
    for (simulator, goal) in
        [(Simulator::Rigid, Goal::Carry { lateral_weight: 1.0 }), (Simulator::Blue, Goal::Clubhead)]
    {
        let optimum = |options: CobylaOptions| {
            let optimizer = Optimizer::Cobyla(options);
            let job = Job::Optimize { start: DEFAULT_START.to_vec(), optimizer, goal };
            let runs = run_simulators(&[simulator], &model, &job, None, &|_, _| {});
            let outcome = runs.into_iter().next().expect("one run").result.expect("it optimises");
            (outcome.timings, outcome.score.to_bits())
        };
        assert_eq!(optimum(CobylaOptions::default()), optimum(tighter), "{simulator:?}");
    }
}

/// SQP with the sensitivities' gradients (`--optimizer sqp`) on the rigid club: a feasible
/// optimum above the start's value, the same to the bit on a second run.
#[test]
fn sqp_climbs_from_the_scan_and_repeats_itself() {
    use runtime::constrained::SqpOptions;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let run = || {
        let optimizer = Optimizer::Sqp(SqpOptions::default());
        let job = Job::Optimize { start: DEFAULT_START.to_vec(), goal: Goal::Clubhead, optimizer };
        let runs = run_simulators(&[Simulator::Rigid], &model, &job, None, &|_, _| {});
        runs.into_iter().next().expect("one run").result.expect("it optimises")
    };
    let (first, second) = (run(), run());
    let start = Job::Simulate(DEFAULT_START.to_vec());
    let runs = run_simulators(&[Simulator::Rigid], &model, &start, None, &|_, _| {});
    let start = runs.into_iter().next().expect("one run").result.expect("it flies");
    assert!(first.objective.feasible, "{:?}", first.objective);
    assert!(first.score > start.score + 1.0, "{} from {}", first.score, start.score);
    assert_eq!(first.optimization.map(|o| o.optimizer), Some("sqp"));
    assert_eq!((first.timings, first.score.to_bits()), (second.timings, second.score.to_bits()));
}
