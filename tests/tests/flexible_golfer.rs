//! The emitted golfer with a flexible shaft: energy balance and consistency with the rigid
//! club.

use generated::models::golfer_blue::{DOF, Simulator};
use generated::{Club, ClubheadState, Multibody};
use nalgebra::SMatrix;
use rand::{Rng, SeedableRng, rngs::StdRng};
use runtime::dynamics::StateSpace;
use swing_tests::random::golfer_state;

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = StdRng::seed_from_u64(5);
    for _ in 0..500 {
        let (q, _) = golfer_state::<DOF>(&mut rng);
        let mut m = [[0.0; DOF]; DOF];
        Simulator.mass_matrix(&q, &mut m);
        let m = SMatrix::<f64, DOF, DOF>::from_fn(|r, c| m[r][c]);
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some(), "not positive definite at {q:?}");
    }
}

#[test]
fn energy_is_conserved_without_torques_or_damping() {
    let sys = StateSpace::new(Simulator);
    // Top of the backswing, joints spinning so the shaft is whipped; shaft undeformed.
    let mut q = [0.0; DOF];
    let mut u = [0.0; DOF];
    q[..4].copy_from_slice(&[-90f64.to_radians(), -100f64.to_radians(), 0.0, -90f64.to_radians()]);
    u[..4].copy_from_slice(&[2.0, -3.0, 4.0, 5.0]);
    let e0 = Simulator.energy(&q, &u);
    // The axial mode (period ~1 ms) bounds the explicit step: 2e-5 s resolves it.
    let h = 2e-5;
    let (mut worst, mut peak_kinetic, mut peak_tip) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..25_000 {
        swing_tests::rk4_step(&sys, &mut q, &mut u, &[0.0; DOF], h).unwrap();
        let e = Simulator.energy(&q, &u);
        peak_kinetic = peak_kinetic.max(e - Simulator.energy(&q, &[0.0; DOF]));
        peak_tip = peak_tip.max(Simulator.tip_deflection(&q));
        worst = worst.max((e - e0).abs());
    }
    let relative = worst / peak_kinetic;
    eprintln!(
        "energy drift {relative:e} of {peak_kinetic:.2} J, peak tip deflection {peak_tip:.4} m"
    );
    assert!(peak_tip > 1e-3, "the shaft bends ({peak_tip} m)");
    // RK4's truncation at this step: measured 1.6e-10, far inside the 1e-6. Errors
    // in the small section rotary-inertia terms drift only 6e-6 to 1e-5 (measured on the hand
    // model), so 1e-8 is a bound that tells them apart, with a 60× margin over RK4.
    assert!(relative < 1e-8, "energy drift {relative:e}");
}

#[test]
fn undeformed_shaft_moves_like_the_rigid_club() {
    use generated::models::golfer_rigid::Simulator as Rigid;
    let mut rng = StdRng::seed_from_u64(9);
    for _ in 0..100 {
        let (q, u) = golfer_state::<DOF>(&mut rng);
        let mut qf = [0.0; DOF];
        let mut uf = [0.0; DOF];
        qf[..4].copy_from_slice(&q[..4]);
        uf[..4].copy_from_slice(&u[..4]);
        let (mut c, mut cr) = (ClubheadState::default(), ClubheadState::default());
        Simulator.clubhead(&qf, &uf, &mut c);
        let (qr, ur): ([f64; 4], [f64; 4]) =
            (q[..4].try_into().unwrap(), u[..4].try_into().unwrap());
        Rigid.clubhead(&qr, &ur, &mut cr);
        let mut m = [[0.0; DOF]; DOF];
        let mut mr = [[0.0; 4]; 4];
        Simulator.mass_matrix(&qf, &mut m);
        Rigid.mass_matrix(&qr, &mut mr);
        // Joint torques only: the shaft's generalized forces are its own.
        let tau: [f64; 4] = std::array::from_fn(|_| rng.random_range(-200.0..200.0));
        let mut tau_f = [0.0; DOF];
        tau_f[..4].copy_from_slice(&tau);
        let (mut f, mut fr) = ([0.0; DOF], [0.0; 4]);
        Simulator.forces(&qf, &uf, &tau_f, &mut f);
        Rigid.forces(&qr, &ur, &tau, &mut fr);
        // Rounding only: the same physics reached through different expression trees.
        for r in 0..4 {
            for k in 0..4 {
                assert!((m[r][k] - mr[r][k]).abs() < 1e-12 * mr[0][0], "M[{r}][{k}]");
            }
        }
        let f_scale = fr.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for r in 0..4 {
            assert!((f[r] - fr[r]).abs() < 1e-12 * f_scale, "f[{r}]: {} vs {}", f[r], fr[r]);
        }
        let vectors = |c: &ClubheadState| {
            [c.com, c.com_velocity, c.angular_velocity, c.face_centre, c.face_centre_velocity]
                .into_iter()
                .chain([c.face_normal])
                .chain(c.orientation)
                .collect::<Vec<_>>()
        };
        for (a, b) in vectors(&c).iter().flatten().zip(vectors(&cr).iter().flatten()) {
            assert!((a - b).abs() < 1e-12 * (1.0 + b.abs()), "{a} vs {b}");
        }
        assert_eq!(Simulator.tip_deflection(&qf), 0.0);
    }
}
