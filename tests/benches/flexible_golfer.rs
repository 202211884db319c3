//! One evaluation of M and f of the flexible-shaft golfer (10 DOF): emitted straight-line
//! code with the blue shaft folded in, the parametric simulator taking the blue shaft and the
//! model's clubhead at run time, and the hand implementation (quadrature at run time), in the
//! same run.

use criterion::{Criterion, criterion_group, criterion_main};
use generated::Multibody;
use generated::models::golfer_blue::{DOF, Simulator};
use nalgebra::{DMatrix, DVector};
use std::hint::black_box;
use std::path::Path;
use swing_tests::hand::HandModel;

fn bench(c: &mut Criterion) {
    let mut q = [0.0; DOF];
    let mut u = [0.0; DOF];
    q[..4].copy_from_slice(&[-1.2, -1.6, 0.3, -1.4]);
    u[..4].copy_from_slice(&[3.0, 5.0, -2.0, 8.0]);
    for i in 4..DOF {
        q[i] = 0.003 * i as f64;
        u[i] = 0.1 * i as f64;
    }
    let tau = [150.0, 90.0, 10.0, 40.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut group = c.benchmark_group("flexible_golfer_mass_matrix_and_forces");
    group.bench_function("generated", |b| {
        let mut m = [[0.0; DOF]; DOF];
        let mut f = [0.0; DOF];
        b.iter(|| {
            Simulator.dynamics(black_box(&q), black_box(&u), black_box(&tau), &mut m, &mut f);
            black_box((&m, &f));
        })
    });
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model = model_spec::load_model(&path).unwrap();
    group.bench_function("parametric", |b| {
        let club = model.club.as_ref().unwrap();
        let sim = runtime::simulator::parametric_with(club, &club.shaft);
        let mut m = [[0.0; DOF]; DOF];
        let mut f = [0.0; DOF];
        b.iter(|| {
            sim.dynamics(black_box(&q), black_box(&u), black_box(&tau), &mut m, &mut f);
            black_box((&m, &f));
        })
    });
    group.bench_function("hand", |b| {
        let mut hand = HandModel::new(&model);
        let mut m = DMatrix::zeros(DOF, DOF);
        let mut f = DVector::zeros(DOF);
        b.iter(|| {
            hand.mass_matrix(black_box(&q), &mut m);
            hand.forces(black_box(&q), black_box(&u), black_box(&tau), &mut f);
            black_box((&m, &f));
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
