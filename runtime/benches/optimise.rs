//! Whole optimisations of one shaft from the default start, as `swingsim optimize` runs them
//! (distal scan, the optimiser, the best swing flown again), on every core: the rigid club,
//! and the blue shaft for the clubhead objective (eq. 3) and for carry, each with COBYLA (the
//! default) beside Nelder–Mead with the default five restarts and as plain fminsearch, and the
//! blue clubhead optimisation with COBYLA's earlier budget (4 × 150 + 150 swings, the scan at
//! the candidates' rtol), and SQP with the sensitivities' gradients for the blue shaft.
//!
//! Ten samples each: the blue shaft's Nelder–Mead clubhead optimisation takes 15–25 s, so the
//! whole bench takes about six minutes. `cargo bench -p runtime --bench optimise -- cobyla`
//! runs the COBYLA ones only, `-- blue` the blue shaft's.

use criterion::{Criterion, criterion_group, criterion_main};
use runtime::constrained::{CobylaOptions, SqpOptions};
use runtime::objective::Goal;
use runtime::optimize::{NelderMeadOptions, Optimizer};
use runtime::simulator::{Job, Simulator, run_simulator};
use runtime::study::DEFAULT_START;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).expect("the golfer model loads");
    let carry = Goal::Carry { lateral_weight: 1.0 };
    let nelder_mead = |restarts| {
        Optimizer::from(NelderMeadOptions { max_restarts: restarts, ..Default::default() })
    };
    let cobyla = Optimizer::default();
    // The budget before: 150 evaluations from each start and 150 refining, the scan at 1e-3.
    let cobyla_before = Optimizer::Cobyla(CobylaOptions {
        start_evaluations: 150,
        refine_evaluations: 150,
        scan_rtol_factor: 10.0,
        ..CobylaOptions::default()
    });
    let sqp = Optimizer::Sqp(SqpOptions::default());
    let cases = [
        ("rigid clubhead, cobyla", Simulator::Rigid, Goal::Clubhead, cobyla),
        ("rigid clubhead, nelder-mead", Simulator::Rigid, Goal::Clubhead, nelder_mead(5)),
        ("blue carry, cobyla", Simulator::Blue, carry, cobyla),
        ("blue carry, sqp", Simulator::Blue, carry, sqp),
        ("blue carry, fminsearch", Simulator::Blue, carry, nelder_mead(0)),
        ("blue carry, nelder-mead", Simulator::Blue, carry, nelder_mead(5)),
        ("blue clubhead, cobyla", Simulator::Blue, Goal::Clubhead, cobyla),
        ("blue clubhead, cobyla 4x150+150", Simulator::Blue, Goal::Clubhead, cobyla_before),
        ("blue clubhead, sqp", Simulator::Blue, Goal::Clubhead, sqp),
        ("blue clubhead, fminsearch", Simulator::Blue, Goal::Clubhead, nelder_mead(0)),
        ("blue clubhead, nelder-mead", Simulator::Blue, Goal::Clubhead, nelder_mead(5)),
    ];
    let mut group = c.benchmark_group("optimise");
    group.sample_size(10);
    for (name, shaft, goal, optimizer) in cases {
        let job = Job::Optimize { start: DEFAULT_START.to_vec(), optimizer, goal };
        let run = || run_simulator(shaft, &model, &job, None, &mut |_| {}).expect("it optimises");
        let outcome = run();
        let summary = outcome.optimization.expect("an optimisation");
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
