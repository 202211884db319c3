//! One swing, top of the backswing to impact, with the optimised timings of the four-shaft
//! comparison, at each accuracy a swing is flown to: the reported swing (the accuracy
//! contract: the additive Runge–Kutta pair at rtol 1e-4 for the blue shaft, Dormand–Prince at
//! 1e-7 for the rigid club), Nelder–Mead's candidates (Rosenbrock–W at 1e-4; 1e-6) and
//! COBYLA's (1e-3; 1e-5), the blue shaft on the parametric simulator (its properties read at
//! run time, as a shaft file flies), the blue shaft with its stretch condensed quasi-statically
//! (Dormand–Prince at each accuracy), and, for the ratios in the same run, the blue shaft's
//! reported swing by Rosenbrock–W at 3e-5 (the setting that kept the contract with that method)
//! and by Dormand–Prince at 1e-4.

use criterion::{Criterion, criterion_group, criterion_main};
use generated::models::{golfer_blue, golfer_rigid};
use runtime::constrained::CobylaOptions;
use runtime::integrate::Options;
use runtime::swing::{Method, Swing, SwingError, SwingResult};
use std::hint::black_box;
use std::path::Path;

/// `swingsim compare` optima (rounded to 0.1 ms): feasible swings for both clubs.
const BLUE: [f64; 8] = [0.0136, 0.373, 0.0324, 0.2348, 0.0787, 0.0791, 0.0, 0.0068];
const RIGID: [f64; 8] = [0.0012, 0.2847, 0.0227, 0.2499, 0.114, 0.146, 0.0004, 0.006];

/// Prints the counts of one swing and benchmarks it as `swing <name>`.
fn row<const N: usize>(
    c: &mut Criterion,
    name: &str,
    fly: impl Fn() -> Result<SwingResult<N>, SwingError>,
) {
    let r = fly().expect("the swing reaches the ball");
    println!("{name}: {} steps, {} RHS evaluations", r.steps(), r.stats.rhs_evaluations);
    c.bench_function(&format!("swing {name}"), |b| b.iter(&fly));
}

/// The swing of `club` at each accuracy.
fn accuracies<S: generated::Club<N>, const N: usize, const M: usize>(
    c: &mut Criterion,
    club: &str,
    swing: &Swing<S, N, M>,
    timings: &[f64],
) {
    let candidates = *swing.search_options();
    let cobyla = Options {
        rtol: candidates.rtol * CobylaOptions::default().candidate_rtol_factor,
        ..candidates
    };
    row(c, &format!("{club} reported"), || swing.simulate(black_box(timings)));
    row(c, &format!("{club} nelder-mead candidate"), || {
        swing.simulate_candidate(black_box(timings))
    });
    row(c, &format!("{club} cobyla candidate"), || {
        swing.simulate_with(black_box(timings), &cobyla)
    });
}

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let blue = Swing::<_, 10, 20>::new(golfer_blue::Simulator, &model).expect("blue swing");
    let rigid = Swing::<_, 4, 8>::new(golfer_rigid::Simulator, &model).expect("rigid swing");
    accuracies(c, "blue", &blue, &BLUE);
    // The stretch condensed quasi-statically (`"axial": "quasi_static"`), Dormand–Prince.
    let condensed = blue.clone().with_quasi_static_stretch(true);
    accuracies(c, "blue quasi-static", &condensed, &BLUE);
    // The model's shaft (blue) read at run time, as a shaft file flies.
    let simulator = runtime::simulator::parametric(&model).expect("the blue shaft fits");
    let parametric = Swing::<_, 10, 20>::new(simulator, &model).expect("parametric swing");
    row(c, "blue parametric reported", || parametric.simulate(black_box(&BLUE)));
    accuracies(c, "rigid", &rigid, &RIGID);
    let rosenbrock = blue
        .clone()
        .with_method(Method::RosenbrockW)
        .with_options(Options { rtol: 3e-5, ..Options::default() });
    row(c, "blue rosenbrock-w reported", || rosenbrock.simulate(black_box(&BLUE)));
    let explicit = blue
        .with_method(Method::DormandPrince)
        .with_options(Options { rtol: 1e-4, ..Options::default() });
    row(c, "blue dormand-prince", || explicit.simulate(black_box(&BLUE)));
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
