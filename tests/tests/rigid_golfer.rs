//! The emitted rigid-club golfer: mass matrix and energy conservation.

use generated::Multibody;
use generated::models::golfer_rigid::{DOF, Simulator};
use nalgebra::SMatrix;
use rand::{Rng, SeedableRng, rngs::StdRng};
use runtime::dynamics::StateSpace;

fn random_state(rng: &mut StdRng) -> ([f64; DOF], [f64; DOF]) {
    let q = std::array::from_fn(|_| rng.random_range(-3.2..3.2));
    let u = std::array::from_fn(|_| rng.random_range(-20.0..20.0));
    (q, u)
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..1000 {
        let (q, _) = random_state(&mut rng);
        let mut m = [[0.0; DOF]; DOF];
        Simulator.mass_matrix(&q, &mut m);
        let m = SMatrix::<f64, DOF, DOF>::from_fn(|r, c| m[r][c]);
        assert_eq!(m, m.transpose());
        let eig = m.symmetric_eigenvalues();
        assert!(eig.min() > 0.0, "not positive definite at {q:?}: {eig}");
    }
}

#[test]
fn energy_is_conserved_without_torques() {
    let sys = StateSpace::new(Simulator);
    // Top of the backswing, released from rest under gravity, plus a spin so every
    // coordinate moves and velocity-dependent terms are exercised.
    let mut q = [-90f64.to_radians(), -100f64.to_radians(), 0.0, -90f64.to_radians()];
    let mut u = [2.0, -3.0, 4.0, 5.0];
    let e0 = Simulator.energy(&q, &u);
    let h = 1e-4;
    let mut worst = 0.0f64;
    let mut peak_kinetic = 0.0f64;
    for _ in 0..5000 {
        swing_tests::rk4_step(&sys, &mut q, &mut u, &[0.0; DOF], h).unwrap();
        let e = Simulator.energy(&q, &u);
        let kinetic = e - Simulator.energy(&q, &[0.0; DOF]);
        peak_kinetic = peak_kinetic.max(kinetic);
        worst = worst.max((e - e0).abs());
    }
    // Relative to the kinetic energy the swing reaches: the potential's zero is arbitrary.
    // RK4 at h = 1e-4 s drifts 1.4e-14 here: 1e-11 leaves three orders for rounding and fails
    // for any inconsistency between M and f, which shows at order one.
    let relative = worst / peak_kinetic;
    assert!(peak_kinetic > 1.0, "the swing moves ({peak_kinetic} J)");
    eprintln!("energy drift {relative:e} of {peak_kinetic:.2} J");
    assert!(relative < 1e-11, "energy drift {relative:e} of {peak_kinetic} J");
}
