//! Checks of the additive Runge–Kutta pair ARK4(3)6L[2]SA: fourth order whatever W is (the
//! split F = W y + (F − W y) is exact), the embedded estimate's order, a stiff transient damped
//! by the implicit part, and exact event times on polynomial solutions. The swing it flies for
//! the user is checked in `contract.rs` and `flexible.rs`.

use std::convert::Infallible;

use runtime::integrate::{DenseJacobian, Direction, Options, Solver, Stop, ark436_step};

mod common;
use common::{G, oscillator, oscillator_exact, oscillator_w, projectile, projectile_w};

/// Global error at t = 1 of `steps` fixed steps on the oscillator with W = scale·J.
fn fixed_step_error(steps: usize, scale: f64) -> f64 {
    let h = 1.0 / steps as f64;
    let mut y = [1.0, 0.0];
    let mut w = oscillator_w(scale);
    for i in 0..steps {
        y = ark436_step(&mut oscillator, &mut w, i as f64 * h, &y, h).unwrap().y;
    }
    let exact = oscillator_exact(1.0);
    (y[0] - exact[0]).abs().max((y[1] - exact[1]).abs())
}

#[test]
fn fourth_order_with_the_exact_a_wrong_and_a_zero_jacobian() {
    // Scale 0 leaves the explicit method alone, 1 puts all of F in the implicit part, 2.5 splits
    // it into parts of opposite sign: all three are fourth order.
    for scale in [1.0, 0.0, 2.5] {
        let errors: Vec<f64> = [16, 32, 64].iter().map(|&n| fixed_step_error(n, scale)).collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!((3.8..4.3).contains(&order), "W = {scale}·J: order {order}, {errors:?}");
        }
    }
}

#[test]
fn embedded_estimate_is_fourth_order_locally() {
    // The estimate is the local error of the third-order solution: O(h⁴).
    let estimate = |h: f64| {
        let mut w = oscillator_w(1.0);
        let step = ark436_step(&mut oscillator, &mut w, 0.3, &[1.0, 0.5], h).unwrap();
        step.error[0].abs().max(step.error[1].abs())
    };
    let order = (estimate(0.02) / estimate(0.01)).log2();
    assert!((3.8..4.2).contains(&order), "order {order}");
}

#[test]
fn a_stiff_transient_is_damped_and_the_steps_follow_the_slow_part() {
    // y₀' = λ y₀ (λ = −1e6, in W) beside the slow y₁' = cos t (explicit): the L-stable
    // implicit part damps the transient at once, so the slow part alone sets the steps, where
    // Dormand–Prince is stability-bound at a thousandth of this stiffness (see the Rosenbrock
    // tests).
    let lambda = -1e6;
    let rhs = move |t: f64, y: &[f64; 2], dy: &mut [f64; 2]| -> Result<(), Infallible> {
        *dy = [lambda * y[0], t.cos()];
        Ok(())
    };
    let w = DenseJacobian::new(move |_t: f64, _y: &[f64; 2], w: &mut [[f64; 2]; 2]| {
        *w = [[lambda, 0.0], [0.0, 0.0]];
        Ok::<(), Infallible>(())
    });
    let options = Options { rtol: 1e-6, atol: 1e-9, ..Options::default() };
    let solution = Solver::new(options).solve_additive(rhs, w, 0.0, [1.0, 0.0], 2.0).unwrap();
    assert!(solution.y[0].abs() < 1e-9, "{}", solution.y[0]);
    assert!((solution.y[1] - 2.0_f64.sin()).abs() < 1e-5, "{}", solution.y[1]);
    assert!(solution.stats.accepted_steps < 100, "{:?}", solution.stats);
}

#[test]
fn events_on_a_quadratic_solution_are_exact() {
    let solution = Solver::new(Options::default())
        .event(Direction::Falling, |_t, y: &[f64; 2]| y[0])
        .solve_additive(projectile, projectile_w(), 0.0, [0.0, 10.0], 10.0)
        .unwrap();
    assert_eq!(solution.stop, Stop::Event { index: 0 });
    assert!((solution.t - 20.0 / G).abs() < 1e-11, "{}", solution.t - 20.0 / G);
}
