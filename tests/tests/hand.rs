//! Checks of the hand-written rigid-body mechanics (`swing_tests::hand`) against things
//! independent of it: the textbook double pendulum, Lagrange's equations by finite
//! differences, energy balance, exact polynomial integrals of the shaft and explicit
//! rotation products for the kinematics.
//!
//! Tolerances: comparisons of two exact formulas evaluated in floating point are held to
//! 1e-12 relative (a few hundred ulps of the O(1) quantities, leaving room for the
//! different summation orders); finite-difference checks to a bound derived from their
//! truncation error (∝ h²) and rounding (∝ ε/h), stated at each check.

use model_spec::{BasisSpec, Model, ShaftFile};
use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Point3, Unit, UnitQuaternion, Vector3};
use swing_tests::alloc::{CountingAllocator, allocations};
use swing_tests::hand::{
    HandModel, accelerations, forces, free_rk4_step, gauss_legendre, mass_matrix,
};
use swing_tests::random::Lcg;
use swing_tests::{along, load_model, max_abs, model_path, rel_err};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The golfer with a rigid club (every exponent list empty): 4 DOF. These tests check the
/// rigid-body algorithms; the flexible shaft is checked in `hand_flexible.rs`.
fn rigid_golfer() -> Model {
    let mut model = load_model("golfer.json");
    model.club.as_mut().expect("the golfer holds a club").basis = BasisSpec::rigid();
    model
}

/// A random golfer state around the top of the backswing, where the swings start, and
/// anywhere within ±1 rad of it, with rates of a few rad/s (a downswing reaches ~20 rad/s).
fn golfer_state(model: &Model, rng: &mut Lcg) -> (Vec<f64>, Vec<f64>) {
    let q = along(&model.initial_state.angles, 1.0, &rng.vec(model.joint_dof(), 1.0));
    (q, rng.vec(model.joint_dof(), 5.0))
}

#[test]
fn gauss_legendre_rule_is_exact_to_degree_15() {
    let (nodes, weights) = gauss_legendre::<8>();
    for k in 0..16 {
        let integral: f64 = nodes.iter().zip(&weights).map(|(x, w)| w * x.powi(k)).sum();
        let exact = 1.0 / (k as f64 + 1.0);
        // Eight positive weights summing to 1 and nodes in [0, 1]: rounding stays ~1e-16.
        assert!((integral - exact).abs() < 1e-15, "∫ξ^{k}: {integral} vs {exact}");
    }
    // Degree 16 is the first the 8-point rule cannot integrate. Its error is known exactly:
    // f⁽²ⁿ⁾ (n!)⁴ / ((2n + 1) ((2n)!)³) on [0, 1] (Abramowitz & Stegun 25.4.30), with
    // f⁽¹⁶⁾ = 16! for ξ¹⁶, i.e. (8!)⁴ / (17 (16!)²) ≈ 3.5e-10. Matching it to 1e-5 relative
    // (the rounding of the sum, ~1e-16, is 3e-7 of it) proves the nodes are the Legendre roots.
    let deg16: f64 = nodes.iter().zip(&weights).map(|(x, w)| w * x.powi(16)).sum();
    let fact = |n: u32| (1..=n).map(f64::from).product::<f64>();
    let predicted = fact(8).powi(4) / (17.0 * fact(16).powi(2));
    let error = 1.0 / 17.0 - deg16;
    assert!(((error - predicted) / predicted).abs() < 1e-5, "{error:e} vs {predicted:e}");
}

/// Planar compound double pendulum in absolute angles θ (from the downward vertical), the
/// textbook Lagrangian: M = [[I₁ + m₁d₁² + m₂l₁², m₂l₁d₂ cos(θ₁−θ₂)], [·, I₂ + m₂d₂²]],
/// c = m₂l₁d₂ sin(θ₁−θ₂) (θ̇₂², −θ̇₁²), generalized gravity −g((m₁d₁ + m₂l₁) sin θ₁, m₂d₂ sin θ₂).
/// Returns (M_abs, −c + gravity).
fn pendulum_closed_form(model: &Model, th: [f64; 2], thd: [f64; 2]) -> ([[f64; 2]; 2], [f64; 2]) {
    let (upper, lower) = (&model.bodies[0], &model.bodies[1]);
    let elbow_z = model.joints[1].origin[2];
    let (m1, m2) = (upper.mass, lower.mass);
    let (d1, l1, d2) = (-upper.com[2], -elbow_z, elbow_z - lower.com[2]);
    // Inertia about the hinge axis Y, through each centre of mass.
    let (i1, i2) = (upper.inertia[1][1], lower.inertia[1][1]);
    let g = -model.gravity[2];
    let k = m2 * l1 * d2;
    let m = [
        [i1 + m1 * d1 * d1 + m2 * l1 * l1, k * (th[0] - th[1]).cos()],
        [k * (th[0] - th[1]).cos(), i2 + m2 * d2 * d2],
    ];
    let s = (th[0] - th[1]).sin();
    let f = [
        -k * s * thd[1] * thd[1] - g * (m1 * d1 + m2 * l1) * th[0].sin(),
        k * s * thd[0] * thd[0] - g * m2 * d2 * th[1].sin(),
    ];
    (m, f)
}

#[test]
fn double_pendulum_matches_closed_form() {
    let model = load_model("double_pendulum.json");
    let mut hand = HandModel::new(&model);
    assert_eq!(hand.dof(), 2);
    assert!(hand.clubhead(&[0.0, 0.0], &[0.0, 0.0]).is_none());
    let mut rng = Lcg(1);
    let (mut worst_m, mut worst_f) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let q = rng.vec(2, std::f64::consts::PI);
        let qd = rng.vec(2, 10.0);
        let tau = rng.vec(2, 5.0);
        // θ = J q with J = [[1, 0], [1, 1]]; M_rel = Jᵀ M_abs J, f_rel = τ + Jᵀ(−c + g).
        let (ma, fa) = pendulum_closed_form(&model, [q[0], q[0] + q[1]], [qd[0], qd[0] + qd[1]]);
        let m_rel = [
            ma[0][0] + 2.0 * ma[0][1] + ma[1][1],
            ma[0][1] + ma[1][1],
            ma[0][1] + ma[1][1],
            ma[1][1],
        ];
        let f_rel = [tau[0] + fa[0] + fa[1], tau[1] + fa[1]];
        let m = mass_matrix(&mut hand, &q);
        let f = forces(&mut hand, &q, &qd, &tau);
        // nalgebra stores column-major; M is symmetric so the order of the four is moot
        // except for the off-diagonal pair, which both equal m_rel[1].
        worst_m = worst_m.max(rel_err(m.as_slice(), &m_rel));
        worst_f = worst_f.max(rel_err(f.as_slice(), &f_rel));
    }
    eprintln!("double pendulum: max rel error M {worst_m:.2e}, f {worst_f:.2e}");
    // Both sides are exact formulas; the recursion differs only in rounding (~1e-15).
    assert!(worst_m < 1e-12, "M: {worst_m:e}");
    assert!(worst_f < 1e-12, "f: {worst_f:e}");
}

#[test]
fn golfer_mass_matrix_is_symmetric_positive_definite() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    assert_eq!(hand.dof(), 4);
    let mut rng = Lcg(2);
    let mut smallest = f64::INFINITY;
    for _ in 0..200 {
        // Anywhere, not just near the swing: M must be SPD at every configuration.
        let q = rng.vec(4, std::f64::consts::PI);
        let m = mass_matrix(&mut hand, &q);
        let asym = max_abs((&m - m.transpose()).iter().copied());
        assert!(asym <= 1e-15 * max_abs(m.iter().copied()), "asymmetry {asym:e}");
        let eig = m.clone().symmetric_eigenvalues();
        let ratio = eig.min() / eig.max();
        smallest = smallest.min(ratio);
        assert!(ratio > 0.0, "not positive definite at {q:?}: {eig}");
        assert!(m.cholesky().is_some());
    }
    eprintln!("golfer: smallest eigenvalue ratio of M {smallest:.3e}");
}

/// Kinetic energy from the body poses alone: velocities by central differences of
/// (R_B, p_B) along q + s q̇, then ½ m |v_cm|² + ½ ωᵀ R I_cm Rᵀ ω per body and for the club.
/// Shares with the library only `body_pose` (checked against explicit rotation products in
/// `golfer_kinematics_is_the_product_of_exponentials`) and the club's inertial data
/// (checked against exact integrals in `rigid_club_inertia_matches_exact_integrals`).
fn kinetic_energy_from_poses(model: &Model, hand: &mut HandModel, q: &[f64], qd: &[f64]) -> f64 {
    let h = 1e-5;
    let mut rigid: Vec<(usize, f64, Vector3<f64>, Matrix3<f64>)> = model
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (i, b.mass, Vector3::from(b.com), Matrix3::from_fn(|r, c| b.inertia[r][c])))
        .collect();
    if let (Some(c), Some(rc)) = (&model.club, hand.club()) {
        rigid.push((c.held_by, rc.mass, rc.com, rc.inertia));
    }
    let mut kinetic = 0.0;
    for (body, mass, com, inertia) in rigid {
        let (r0, _) = hand.body_pose(q, body);
        let (rp, pp) = hand.body_pose(&along(q, h, qd), body);
        let (rm, pm) = hand.body_pose(&along(q, -h, qd), body);
        let r_dot = (rp - rm) / (2.0 * h);
        let w = r_dot * r0.transpose();
        let omega =
            Vector3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) * 0.5;
        let v = (rp * com + pp - rm * com - pm) / (2.0 * h);
        kinetic += 0.5 * mass * v.norm_squared()
            + 0.5 * omega.dot(&(r0 * inertia * r0.transpose() * omega));
    }
    kinetic
}

#[test]
fn golfer_mass_matrix_matches_kinetic_energy_from_poses() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(3);
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let (q, qd) = golfer_state(&model, &mut rng);
        let m = mass_matrix(&mut hand, &q);
        let v = DVector::from_column_slice(&qd);
        let crba = 0.5 * v.dot(&(&m * &v));
        let poses = kinetic_energy_from_poses(&model, &mut hand, &q, &qd);
        let from_energy = hand.energy(&q, &qd) - hand.energy(&q, &[0.0; 4]);
        worst = worst.max(((crba - poses) / crba).abs());
        // energy() uses the forward velocity recursion, not CRBA: two routes to T.
        assert!(((crba - from_energy) / crba).abs() < 1e-12, "{crba} vs {from_energy}");
    }
    eprintln!("golfer: ½q̇ᵀMq̇ vs finite-difference kinetic energy, max rel {worst:.2e}");
    // Central differences with h = 1e-5: truncation ~h²|q̇|²/6 relative, a few 1e-9 for the
    // sampled rates (measured 3.8e-9), rounding ~ε/h ≈ 1e-11.
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn golfer_inverse_dynamics_agrees_with_mass_matrix() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(4);
    let mut worst = 0.0f64;
    for _ in 0..100 {
        let (q, qd) = golfer_state(&model, &mut rng);
        let qdd = rng.vec(4, 50.0);
        let mut full = DVector::zeros(4);
        let mut bias = DVector::zeros(4);
        hand.inverse_dynamics(&q, &qd, &qdd, &mut full);
        hand.inverse_dynamics(&q, &qd, &[0.0; 4], &mut bias);
        let mqdd = mass_matrix(&mut hand, &q) * DVector::from_column_slice(&qdd);
        worst = worst.max(rel_err((&full - &bias).as_slice(), mqdd.as_slice()));
        // forces() is −(bias) + τ by definition.
        let tau = rng.vec(4, 100.0);
        let f = forces(&mut hand, &q, &qd, &tau);
        for i in 0..4 {
            assert!((f[i] - (tau[i] - bias[i])).abs() < 1e-12 * (1.0 + tau[i].abs()));
        }
    }
    eprintln!("golfer: RNEA vs CRBA, max rel {worst:.2e}");
    // Two exact algorithms, the difference of two RNEA results cancelling the bias: the
    // rounding of |bias| (~100 N·m) against |M q̈| (~10 N·m) stays below 1e-13.
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn golfer_gravity_is_minus_potential_gradient() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(5);
    let zero = [0.0; 4];
    let h = 1e-4;
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let (q, _) = golfer_state(&model, &mut rng);
        let g = forces(&mut hand, &q, &zero, &zero);
        let fd: Vec<f64> = (0..4)
            .map(|i| {
                let mut e = [0.0; 4];
                e[i] = 1.0;
                -(hand.energy(&along(&q, h, &e), &zero) - hand.energy(&along(&q, -h, &e), &zero))
                    / (2.0 * h)
            })
            .collect();
        worst = worst.max(rel_err(g.as_slice(), &fd));
    }
    eprintln!("golfer: gravity vs −∇V, max rel {worst:.2e}");
    // Truncation h²V'''/6 ≈ 2e-9 relative (V is trigonometric in q with O(1) rates),
    // rounding ε|V|/h ≈ 1e-11.
    assert!(worst < 1e-7, "{worst:e}");
}

#[test]
fn golfer_velocity_forces_follow_lagrange_equations() {
    // c_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k, with ∂M by central differences of
    // the CRBA matrix: the Coriolis and centrifugal terms derived by Lagrange, independently
    // of Newton–Euler. Catches power-free (gyroscopic-looking) errors that the energy
    // balance cannot see.
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(6);
    let zero = [0.0; 4];
    let h = 1e-4;
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let (q, qd) = golfer_state(&model, &mut rng);
        let dm: Vec<DMatrix<f64>> = (0..4)
            .map(|k| {
                let mut e = [0.0; 4];
                e[k] = 1.0;
                (mass_matrix(&mut hand, &along(&q, h, &e))
                    - mass_matrix(&mut hand, &along(&q, -h, &e)))
                    / (2.0 * h)
            })
            .collect();
        let mut c = [0.0; 4];
        for (i, ci) in c.iter_mut().enumerate() {
            for j in 0..4 {
                for k in 0..4 {
                    *ci += (dm[k][(i, j)] - 0.5 * dm[i][(j, k)]) * qd[j] * qd[k];
                }
            }
        }
        let with_rates = forces(&mut hand, &q, &qd, &zero);
        let without = forces(&mut hand, &q, &zero, &zero);
        let rnea: Vec<f64> = (0..4).map(|i| without[i] - with_rates[i]).collect();
        worst = worst.max(rel_err(&rnea, &c));
    }
    eprintln!("golfer: Coriolis RNEA vs Lagrange, max rel {worst:.2e}");
    // Central differences of M: truncation h²M'''/6 ≈ 2e-9 relative, rounding ε/h ≈ 2e-12.
    assert!(worst < 1e-7, "{worst:e}");
}

#[test]
fn golfer_energy_rate_equals_torque_power() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(7);
    let h = 1e-5;
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let (q, qd) = golfer_state(&model, &mut rng);
        let tau = rng.vec(4, 100.0);
        let qdd = accelerations(&mut hand, &q, &qd, &tau);
        // Second-order Taylor path through the state: E(±h) from it, dE/dt by central
        // difference. The path's O(h³) error changes the difference quotient at O(h²).
        let at = |s: f64| {
            let qs: Vec<f64> = (0..4).map(|i| q[i] + s * qd[i] + 0.5 * s * s * qdd[i]).collect();
            let vs: Vec<f64> = (0..4).map(|i| qd[i] + s * qdd[i]).collect();
            (qs, vs)
        };
        let (qp, vp) = at(h);
        let (qm, vm) = at(-h);
        let rate = (hand.energy(&qp, &vp) - hand.energy(&qm, &vm)) / (2.0 * h);
        let power: f64 = tau.iter().zip(&qd).map(|(t, v)| t * v).sum();
        // Relative to the largest single term of the power, since τ·q̇ can nearly cancel.
        let scale = max_abs(tau.iter().zip(&qd).map(|(t, v)| t * v));
        worst = worst.max((rate - power).abs() / scale);
    }
    eprintln!("golfer: dE/dt vs τ·q̇, max rel {worst:.2e}");
    // The truncation error is O(h²) with a large constant: the light hand under 100 N·m
    // reaches q̈ ~ 1e3 rad/s² (measured 1.4e-3 at h = 1e-3 and 1.4e-5 at h = 1e-4, exactly
    // h²). At h = 1e-5 it is ~1.4e-7, rounding ε|E|/(h |τ q̇|) ~ 1e-12.
    assert!(worst < 1e-6, "{worst:e}");
}

/// Largest |E(t) − E(0)| over 0.5 s of free motion, relative to max(|E(0)|, max T): E(0)
/// alone can be near zero (the potential's zero is arbitrary), the kinetic energy reached is
/// the energy actually exchanged.
fn free_motion_drift(model: &Model, q0: Vec<f64>, qd0: Vec<f64>) -> f64 {
    let mut hand = HandModel::new(model);
    let (mut q, mut qd) = (q0, qd0);
    let n = q.len();
    let e0 = hand.energy(&q, &qd);
    let dt = 1e-4;
    let (mut drift, mut kinetic_max) = (0.0f64, 0.0f64);
    for _ in 0..5000 {
        free_rk4_step(&mut hand, &mut q, &mut qd, dt);
        let e = hand.energy(&q, &qd);
        drift = drift.max((e - e0).abs());
        kinetic_max = kinetic_max.max(e - hand.energy(&q, &vec![0.0; n]));
    }
    drift / e0.abs().max(kinetic_max)
}

#[test]
fn golfer_free_motion_conserves_energy() {
    let model = rigid_golfer();
    let mut rng = Lcg(8);
    let mut worst = 0.0f64;
    for _ in 0..3 {
        let (q, qd) = golfer_state(&model, &mut rng);
        worst = worst.max(free_motion_drift(&model, q, qd));
    }
    let pendulum = load_model("double_pendulum.json");
    let pendulum_drift = free_motion_drift(&pendulum, vec![2.0, -1.0], vec![3.0, -4.0]);
    eprintln!(
        "RK4 dt = 1e-4 s over 0.5 s: golfer drift {worst:.2e}, pendulum {pendulum_drift:.2e}"
    );
    // RK4's global error ~ (ω dt)⁴ with ω ≲ 20 rad/s: ≈ 1e-11 over 0.5 s; 1e-8 leaves room
    // for fast wrist motion but catches any non-conservative term (those drift at O(1)).
    assert!(worst < 1e-8, "golfer drift {worst:e}");
    assert!(pendulum_drift < 1e-8, "pendulum drift {pendulum_drift:e}");
}

/// ∫₀¹ ξ^k p(ξ) dξ from the coefficients: exact, the reference for the quadrature.
fn moment(p: &[f64], k: i32) -> f64 {
    p.iter().enumerate().map(|(i, c)| c / (i as f64 + k as f64 + 1.0)).sum()
}

#[test]
fn rigid_club_inertia_matches_exact_integrals() {
    let model = rigid_golfer();
    let hand = HandModel::new(&model);
    let club = model.club.as_ref().unwrap();
    let rc = hand.club().unwrap();
    let shaft = &club.shaft;
    let (rho, l) = (shaft.density, shaft.length);

    // The shaft file's own figure (informative, "not used" per the schema). It differs from
    // the exact integral of the coefficients as stored (7 significant digits) by 3.4e-6
    // relative: it must have been computed from the fit before rounding, or otherwise. So it
    // is checked only to 1e-5; the exact integral below is the sharp check.
    let text = std::fs::read_to_string(model_path("shafts/blue.json")).unwrap();
    let file: ShaftFile = serde_json::from_str(&text).unwrap();
    let quoted = file.derived_from_polynomials["mass_kg"];
    assert!(((rc.shaft_mass - quoted) / quoted).abs() < 1e-5, "{} vs {quoted}", rc.shaft_mass);

    // CM and inertia about the grip from exact moments of A and I.
    let a = &shaft.area.coefficients;
    let i = &shaft.second_moment.coefficients;
    let e1 = Vector3::from(club.shaft_axis);
    let e2 = Vector3::from(club.toe_axis);
    let e3 = e1.cross(&e2);
    let grip = Vector3::from(club.grip);
    let ms = rho * l * moment(a, 0);
    // Exact integrals against 8-point quadrature: both exact, rounding only.
    assert!(((rc.shaft_mass - ms) / ms).abs() < 1e-14, "{} vs {ms}", rc.shaft_mass);
    assert!(((rc.mass - (ms + club.clubhead.mass)) / rc.mass).abs() < 1e-14, "{}", rc.mass);
    let s1 = rho * l * l * moment(a, 1); // ∫ρA x dx
    let s2 = rho * l * l * l * moment(a, 2); // ∫ρA x² dx
    let js = rho * l * moment(i, 0); // ∫ρI dx
    let head = &club.clubhead;
    let tip = grip + e1 * l;
    let head_com = tip + e1 * head.com[0] + e2 * head.com[1] + e3 * head.com[2];
    let mass = ms + head.mass;
    let com = (grip * ms + e1 * s1 + head_com * head.mass) / mass;
    assert!((rc.com - com).norm() < 1e-14, "{} vs {com}", rc.com);
    // Inertia about the grip G, then shifted to the club's CM.
    let one = Matrix3::identity();
    let shaft_about_grip = (one - e1 * e1.transpose()) * s2 + (one + e1 * e1.transpose()) * js;
    let point = |m: f64, r: Vector3<f64>| (one * r.norm_squared() - r * r.transpose()) * m;
    let head_cm = e1 * e1.transpose() * head.principal_inertia[0]
        + e2 * e2.transpose() * head.principal_inertia[1]
        + e3 * e3.transpose() * head.principal_inertia[2];
    let about_grip = shaft_about_grip + head_cm + point(head.mass, head_com - grip);
    let about_cm = about_grip - point(mass, com - grip);
    let err = max_abs((rc.inertia - about_cm).iter().copied()) / max_abs(about_cm.iter().copied());
    eprintln!("rigid club: mass {:.10} kg, inertia rel err {err:.2e}", rc.mass);
    assert!(err < 1e-12, "{err:e}");
}

#[test]
fn clubhead_at_address() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let club = model.club.as_ref().unwrap();
    let s = hand.clubhead(&[0.0; 4], &[0.0; 4]).unwrap();
    let e1 = Vector3::from(club.shaft_axis);
    let e2 = Vector3::from(club.toe_axis);
    let e3 = e1.cross(&e2);
    let c = club.clubhead.com;
    let cm = Vector3::from(club.grip) + e1 * (club.shaft.length + c[0]) + e2 * c[1] + e3 * c[2];
    let loft = club.clubhead.static_loft;
    assert!((s.position - cm).norm() < 1e-15);
    assert!((s.face_centre - (cm - e3 * club.clubhead.face_centre_depth)).norm() < 1e-15);
    assert!((s.face_normal - Vector3::new(loft.cos(), 0.0, loft.sin())).norm() < 1e-15);
    assert!((s.orientation - Matrix3::from_columns(&[e1, e2, e3])).norm() < 1e-15);
    assert_eq!(s.velocity, Vector3::zeros());
    assert_eq!(s.angular_velocity, Vector3::zeros());
    // Model reference sec. 2: at address e3 is −X and the face centre is in front (+X) of
    // the CM, the CM ~2.5 cm above the tip.
    assert!((e3 - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
    assert!(s.face_centre.x > s.position.x);
}

fn rotation_about(axis: [f64; 3], point: [f64; 3], angle: f64) -> Isometry3<f64> {
    let r = UnitQuaternion::from_axis_angle(&Unit::new_normalize(Vector3::from(axis)), angle);
    Isometry3::rotation_wrt_point(r, Point3::from(point))
}

#[test]
fn golfer_kinematics_is_the_product_of_exponentials() {
    // T_hand = Rot(torso) ∘ Rot(a2, θ2) ∘ Rot(arm axis, θ3) ∘ Rot(wrist, θ4), each about its
    // address-pose line, composed with nalgebra's quaternions rather than the library's
    // Rodrigues matrices.
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let [torso, shoulder, wrist] = [&model.joints[0], &model.joints[1], &model.joints[2]];
    let mut rng = Lcg(9);
    for _ in 0..50 {
        let q = rng.vec(4, std::f64::consts::PI);
        let t_torso = rotation_about(torso.axes[0], torso.origin, q[torso.coordinates[0]]);
        let t_arm = t_torso
            * rotation_about(shoulder.axes[0], shoulder.origin, q[shoulder.coordinates[0]])
            * rotation_about(shoulder.axes[1], shoulder.origin, q[shoulder.coordinates[1]]);
        let t_hand = t_arm * rotation_about(wrist.axes[0], wrist.origin, q[wrist.coordinates[0]]);
        for (body, t) in [(torso.child, t_torso), (shoulder.child, t_arm), (wrist.child, t_hand)] {
            let (r, p) = hand.body_pose(&q, body);
            assert!((r - t.rotation.to_rotation_matrix().matrix()).norm() < 1e-14);
            assert!((p - t.translation.vector).norm() < 1e-14);
        }
        let s = hand.clubhead(&q, &[0.0; 4]).unwrap();
        let at_address = hand.clubhead(&[0.0; 4], &[0.0; 4]).unwrap();
        let r = t_hand.rotation.to_rotation_matrix();
        assert!((s.position - (t_hand * Point3::from(at_address.position)).coords).norm() < 1e-14);
        let face = (t_hand * Point3::from(at_address.face_centre)).coords;
        assert!((s.face_centre - face).norm() < 1e-14);
        assert!((s.face_normal - r * at_address.face_normal).norm() < 1e-14);
        assert!((s.orientation - r.matrix() * at_address.orientation).norm() < 1e-14);
    }
}

#[test]
fn clubhead_velocities_match_finite_differences() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(10);
    let h = 1e-6;
    let mut worst = 0.0f64;
    for _ in 0..50 {
        let (q, qd) = golfer_state(&model, &mut rng);
        let s = hand.clubhead(&q, &qd).unwrap();
        let p = hand.clubhead(&along(&q, h, &qd), &qd).unwrap();
        let m = hand.clubhead(&along(&q, -h, &qd), &qd).unwrap();
        let v = (p.position - m.position) / (2.0 * h);
        let vf = (p.face_centre - m.face_centre) / (2.0 * h);
        let w = (p.orientation - m.orientation) / (2.0 * h) * s.orientation.transpose();
        let omega =
            Vector3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) * 0.5;
        let dn = (p.face_normal - m.face_normal) / (2.0 * h);
        worst = worst
            .max((v - s.velocity).norm() / s.velocity.norm())
            .max((vf - s.face_centre_velocity).norm() / s.face_centre_velocity.norm())
            .max((omega - s.angular_velocity).norm() / s.angular_velocity.norm())
            .max(
                (dn - s.angular_velocity.cross(&s.face_normal)).norm() / s.angular_velocity.norm(),
            );
    }
    eprintln!("clubhead velocities vs finite differences, max rel {worst:.2e}");
    // h = 1e-6: truncation h²|q̇|²/6 ≈ 4e-12, rounding ε/h ≈ 1e-10 relative.
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn hot_path_does_not_allocate() {
    let model = rigid_golfer();
    let mut hand = HandModel::new(&model);
    let mut rng = Lcg(11);
    let (q, qd) = golfer_state(&model, &mut rng);
    let tau = rng.vec(4, 50.0);
    let mut m = DMatrix::zeros(4, 4);
    let mut f = DVector::zeros(4);
    let before = allocations();
    for _ in 0..100 {
        hand.mass_matrix(&q, &mut m);
        hand.forces(&q, &qd, &tau, &mut f);
        hand.inverse_dynamics(&q, &qd, &tau, &mut f);
        std::hint::black_box(hand.energy(&q, &qd));
        std::hint::black_box(hand.clubhead(&q, &qd));
    }
    assert_eq!(allocations() - before, 0);
    // The counter works: a Vec allocates.
    let before = allocations();
    std::hint::black_box(vec![0.0f64; 4]);
    assert_eq!(allocations() - before, 1);
}
