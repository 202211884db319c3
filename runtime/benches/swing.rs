//! One swing, top of the backswing to impact, with the optimised timings of the four-shaft
//! comparison: the rigid club (Dormand–Prince) and the blue shaft (Rosenbrock–W with the
//! mass-matrix W), each also with the other integrator for the ratio in the same run.

use criterion::{Criterion, criterion_group, criterion_main};
use generated::models::{golfer_blue, golfer_rigid};
use runtime::integrate::Options;
use runtime::swing::{Method, Swing};
use std::hint::black_box;
use std::path::Path;

/// `swingsim compare` optima (rounded to 0.1 ms): feasible swings for both clubs.
const BLUE: [f64; 8] = [0.0136, 0.373, 0.0324, 0.2348, 0.0787, 0.0791, 0.0, 0.0068];
const RIGID: [f64; 8] = [0.0012, 0.2847, 0.0227, 0.2499, 0.114, 0.146, 0.0004, 0.006];

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let blue = Swing::<_, 10, 20>::new(golfer_blue::Simulator, &model).expect("blue swing");
    let rigid = Swing::<_, 4, 8>::new(golfer_rigid::Simulator, &model).expect("rigid swing");
    let explicit = blue
        .clone()
        .with_method(Method::DormandPrince)
        .with_options(Options { rtol: 1e-4, ..Options::default() });
    for (name, swing) in [("blue rosenbrock-w", &blue), ("blue dormand-prince", &explicit)] {
        let r = swing.simulate(&BLUE).expect("the blue swing reaches the ball");
        println!("{name}: {} steps, {} RHS evaluations", r.steps(), r.stats.rhs_evaluations);
        c.bench_function(&format!("swing {name}"), |b| b.iter(|| swing.simulate(black_box(&BLUE))));
    }
    let r = rigid.simulate(&RIGID).expect("the rigid swing reaches the ball");
    println!("rigid: {} steps, {} RHS evaluations", r.steps(), r.stats.rhs_evaluations);
    c.bench_function("swing rigid dormand-prince", |b| {
        b.iter(|| rigid.simulate(black_box(&RIGID)))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
