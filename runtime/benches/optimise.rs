//! Whole optimisations of one shaft from the default start, as `swingsim optimize` runs them
//! (distal scan, Nelder–Mead with its restarts, the best swing flown again), on every core:
//! the rigid club, and the blue shaft for the clubhead objective (eq. 3) and for carry, each
//! with the default five restarts and as plain fminsearch (no restarts).
//!
//! Ten samples each: the blue shaft's default clubhead optimisation takes 15–25 s, so the
//! whole bench takes about five minutes. `cargo bench -p runtime --bench optimise -- carry`
//! runs the carry ones only.

use criterion::{Criterion, criterion_group, criterion_main};
use runtime::objective::Goal;
use runtime::optimize::NelderMeadOptions;
use runtime::simulator::{Job, Simulator, run_simulator};
use runtime::study::DEFAULT_START;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let carry = Goal::Carry { lateral_weight: 1.0 };
    let cases = [
        ("rigid clubhead", Simulator::Rigid, Goal::Clubhead, 5),
        ("blue carry, no restarts", Simulator::Blue, carry, 0),
        ("blue carry", Simulator::Blue, carry, 5),
        ("blue clubhead, no restarts", Simulator::Blue, Goal::Clubhead, 0),
        ("blue clubhead", Simulator::Blue, Goal::Clubhead, 5),
    ];
    let mut group = c.benchmark_group("optimise");
    group.sample_size(10);
    for (name, shaft, goal, restarts) in cases {
        let options = NelderMeadOptions { max_restarts: restarts, ..Default::default() };
        let job = Job::Optimise { start: DEFAULT_START.to_vec(), options, goal };
        let run = || run_simulator(shaft, &model, &job, None, &mut |_| {}).expect("it optimises");
        let outcome = run();
        let summary = outcome.optimisation.expect("an optimisation");
        println!(
            "{name}: score {:.4}, {} swings ({} restarts), {} RHS evaluations",
            outcome.score, summary.evaluations, summary.restarts, summary.rhs_evaluations
        );
        group.bench_function(name, |b| b.iter(run));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
