//! Checks of the Rosenbrock–W solver: third order whatever W is (the W-method property), the
//! embedded estimate's order, stability on a very stiff problem where the explicit solver is
//! step-bound, exact event times on polynomial solutions, the LU solves, and the mechanical W
//! (mass matrix and stiffness) against a closed-form beam stiffness.

use generated::Multibody;
use runtime::dynamics::{MechanicalJacobian, Stiffness};
use runtime::integrate::{Direction, Linearization, Lu, Options, Solver, Stop, ros34pw2_step};

mod common;
use common::{
    G, oscillator, oscillator_exact, oscillator_w, projectile, projectile_w, prothero_robinson,
    prothero_robinson_exact, prothero_robinson_w,
};

/// Global error at t = 1 of `steps` fixed ROS34PW2 steps on the oscillator with W = scale·J.
fn fixed_step_error(steps: usize, scale: f64) -> f64 {
    let h = 1.0 / steps as f64;
    let mut y = [1.0, 0.0];
    let mut w = oscillator_w(scale);
    for i in 0..steps {
        y = ros34pw2_step(&mut oscillator, &mut w, i as f64 * h, &y, h).unwrap().y;
    }
    let exact = oscillator_exact(1.0);
    (y[0] - exact[0]).abs().max((y[1] - exact[1]).abs())
}

#[test]
fn third_order_with_the_exact_a_wrong_and_a_zero_jacobian() {
    // The W-method property: the order conditions hold for any W. Scale 0 makes the method an
    // explicit Runge–Kutta method, 2.5 a badly wrong Jacobian; both stay third order.
    for scale in [1.0, 0.0, 2.5] {
        let errors: Vec<f64> = [32, 64, 128].iter().map(|&n| fixed_step_error(n, scale)).collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!((2.9..3.1).contains(&order), "W = {scale}·J: order {order}, {errors:?}");
        }
    }
}

#[test]
fn embedded_estimate_is_third_order_locally() {
    // The estimate is the local error of the second-order solution: O(h³).
    let estimate = |h: f64| {
        let mut w = oscillator_w(1.0);
        let step = ros34pw2_step(&mut oscillator, &mut w, 0.3, &[1.0, 0.5], h).unwrap();
        step.error[0].abs().max(step.error[1].abs())
    };
    let order = (estimate(0.02) / estimate(0.01)).log2();
    assert!((2.8..3.2).contains(&order), "order {order}");
}

#[test]
fn very_stiff_problem_takes_accuracy_bound_steps() {
    let options = Options { rtol: 1e-6, atol: 1e-9, ..Options::default() };
    let lambda = -1e6;
    let stiff = Solver::new(options)
        .solve_stiff(prothero_robinson(lambda), prothero_robinson_w(lambda), 0.0, [0.0], 2.0)
        .unwrap();
    assert!((stiff.y[0] - prothero_robinson_exact(2.0)).abs() < 1e-6, "{}", stiff.y[0]);
    // Measured 30 steps: the smooth solution alone sets them.
    assert!(stiff.stats.accepted_steps < 100, "{:?}", stiff.stats);

    // At a thousandth of that stiffness Dormand–Prince is already stability-bound: its steps
    // stay near 3.3/|λ| whatever the tolerance.
    let lambda = -1e3;
    let explicit = Solver::new(options).solve(prothero_robinson(lambda), 0.0, [0.0], 2.0).unwrap();
    assert!(explicit.stats.accepted_steps > 500, "{:?}", explicit.stats);
}

#[test]
fn events_on_a_quadratic_solution_are_exact() {
    // A projectile's height is quadratic in t: the third-order steps and the cubic Hermite
    // dense output are exact, so the landing time is located to the event tolerance (1e-12 s).
    let solution = Solver::new(Options::default())
        .event(Direction::Falling, |_t, y: &[f64; 2]| y[0])
        .solve_stiff(projectile, projectile_w(), 0.0, [0.0, 10.0], 10.0)
        .unwrap();
    assert_eq!(solution.stop, Stop::Event { index: 0 });
    assert!((solution.t - 20.0 / G).abs() < 1e-11, "{}", solution.t - 20.0 / G);
}

#[test]
fn per_component_absolute_tolerances_are_checked() {
    let w = prothero_robinson_w(-1.0);
    let e = Solver::new(Options::default())
        .absolute_tolerances([f64::NAN])
        .solve_stiff(prothero_robinson(-1.0), w, 0.0, [0.0], 1.0)
        .unwrap_err();
    assert_eq!(e.to_string(), "invalid integrator option atol = NaN");
}

#[test]
fn lu_solves_match_the_matrix_and_singular_matrices_are_refused() {
    // A matrix that needs pivoting (zero leading entry).
    let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, -1.0, 4.0]];
    let x = [1.5, -2.0, 0.25];
    let mut b: [f64; 3] = std::array::from_fn(|r| (0..3).map(|c| a[r][c] * x[c]).sum());
    Lu::new(a).unwrap().solve(&mut b);
    for i in 0..3 {
        assert!((b[i] - x[i]).abs() < 1e-14, "{b:?}");
    }
    assert!(Lu::new([[1.0, 2.0], [2.0, 4.0]]).is_none());
    assert!(Lu::new([[f64::NAN, 0.0], [0.0, 1.0]]).is_none());
}

#[test]
fn beam_stiffness_is_the_closed_form_and_the_mechanical_solve_inverts_i_minus_gamma_h_w() {
    use generated::models::cantilever_uniform::Simulator as Cantilever;
    // Coordinates: the locked base, the twist, then bending toward e2 with exponents 2…8.
    const N: usize = 9;
    let beam = Cantilever;
    let stiffness = Stiffness::at(&beam, &[0.0; N], &[0.0; N]);
    // v = Σ ηᵢ ξⁱ gives v″ = Σ ηᵢ i(i−1) ξⁱ⁻²/L², so a uniform beam's stiffness is
    // EI/L³ · i(i−1) j(j−1)/(i + j − 3), with E, I and L from the shaft file. The central
    // differences of `Stiffness::at` are good to about 1e-9 relative.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../model-spec/models/shafts/uniform.json");
    let shaft = model_spec::load_shaft(&path).expect("the uniform shaft loads");
    let ei_over_l3 = shaft.youngs_modulus.coefficients[0] * shaft.second_moment.coefficients[0]
        / shaft.length.powi(3);
    for i in 2..=8 {
        for j in 2..=8 {
            let expected = (i * (i - 1) * j * (j - 1)) as f64 / (i + j - 3) as f64;
            let k = stiffness.k[i][j] / ei_over_l3;
            assert!(
                (k / expected - 1.0).abs() < 1e-8,
                "K[{i}][{j}]/(EI/L³) = {k}, expected {expected}"
            );
        }
    }

    // (I − γhW) x = r solved by the reduced N × N system, checked by applying I − γhW to x.
    let mut w = MechanicalJacobian::<_, N, 18>::new(&beam, &stiffness);
    let q = [0.0, 1e-3, 1e-3, -2e-4, 5e-4, 1e-4, 0.0, -1e-5, 2e-6];
    let mut y = [0.0; 18];
    y[..N].copy_from_slice(&q);
    w.update(0.0, &y).unwrap();
    let gamma_h = 1e-3;
    assert!(w.factor(gamma_h));
    let r: [f64; 18] = std::array::from_fn(|i| (i as f64 * 0.37).sin());
    let mut x = r;
    w.solve(&mut x);
    let mut m = [[0.0; N]; N];
    beam.mass_matrix(&q, &mut m);
    let (xq, xv) = x.split_at(N);
    for i in 0..N {
        let top = xq[i] - gamma_h * xv[i];
        // M⁻¹(Kx + Dv) multiplied through by M: M(v − r₂) + γh(K x_q + D x_v) = 0.
        let kx: f64 = (0..N).map(|j| stiffness.k[i][j] * xq[j] + stiffness.d[i][j] * xv[j]).sum();
        let mv: f64 = (0..N).map(|j| m[i][j] * (xv[j] - r[N + j])).sum();
        assert!((top - r[i]).abs() < 1e-12, "row {i}");
        let scale = (0..N).map(|j| m[i][j].abs()).sum::<f64>()
            * r.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(
            (mv + gamma_h * kx).abs() < 1e-10 * scale.max(1.0),
            "row {}: {}",
            N + i,
            mv + gamma_h * kx
        );
    }
    // W itself, as the additive method applies it: W (x, v) = (v, −M⁻¹(K x + D v)), checked
    // multiplied through by M (M is ill-conditioned for this many polynomial terms).
    let mut wx = [0.0; 18];
    w.apply(&x, &mut wx);
    for i in 0..N {
        assert_eq!(wx[i], xv[i], "row {i}");
        let load: f64 = (0..N).map(|j| stiffness.k[i][j] * xq[j] + stiffness.d[i][j] * xv[j]).sum();
        let mw: f64 = (0..N).map(|j| m[i][j] * wx[N + j]).sum();
        let scale = (0..N).map(|j| (stiffness.k[i][j] * xq[j]).abs()).sum::<f64>();
        assert!((mw + load).abs() < 1e-9 * scale.max(1.0), "row {}: {}", N + i, mw + load);
    }
}
