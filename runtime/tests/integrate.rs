//! Checks of the Dormand–Prince solver against closed-form solutions: convergence order,
//! accuracy, dense output, event location, breakpoints and error reporting.

use std::convert::Infallible;
use std::f64::consts::PI;
use std::ops::ControlFlow;

use runtime::integrate::{
    Direction, IntegrateError, Options, Recorder, Solver, Stop, dopri5_step, find_root, rk4_step,
};

mod common;
use common::{G, decay, decay_exact, oscillator, oscillator_exact, projectile};

fn tight() -> Options {
    Options { rtol: 1e-10, atol: 1e-12, ..Options::default() }
}

fn max_error(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    (a[0] - b[0]).abs().max((a[1] - b[1]).abs())
}

/// Global error of `steps` fixed steps over [0, 1] of the oscillator with a one-step method.
fn fixed_step_error(steps: usize, mut step: impl FnMut(f64, &[f64; 2], f64) -> [f64; 2]) -> f64 {
    let h = 1.0 / steps as f64;
    let mut y = [1.0, 0.0];
    for i in 0..steps {
        y = step(i as f64 * h, &y, h);
    }
    max_error(&y, &oscillator_exact(1.0))
}

#[test]
fn dopri5_fixed_steps_converge_at_fifth_order() {
    let errors: Vec<f64> = [8, 16, 32]
        .iter()
        .map(|&n| {
            fixed_step_error(n, |t, y, h| {
                dopri5_step::<2, Infallible, _>(&mut oscillator, t, y, h).unwrap().y
            })
        })
        .collect();
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        // Asymptotically exactly 5; at h = 1/8…1/32 the next error term still contributes a few
        // per cent (measured 4.87, 4.94), and the errors (6e-9…7e-12) are far above rounding.
        assert!((4.8..5.3).contains(&order), "order {order}, errors {errors:?}");
    }
}

#[test]
fn dopri5_error_estimate_is_fifth_order_locally() {
    // The embedded estimate is the local error of the fourth-order solution: O(h⁵).
    let estimate = |h: f64| {
        let step = dopri5_step::<2, Infallible, _>(&mut oscillator, 0.3, &[1.0, 0.5], h).unwrap();
        step.error[0].abs().max(step.error[1].abs())
    };
    let ratio = estimate(0.2) / estimate(0.1);
    let order = ratio.log2();
    // Leading-term behaviour with a correction O(h): 5 within a few tenths at h = 0.1…0.2
    // (measured 4.97).
    assert!((4.7..5.3).contains(&order), "order {order}");
}

#[test]
fn rk4_converges_at_fourth_order() {
    let errors: Vec<f64> = [8, 16, 32]
        .iter()
        .map(|&n| fixed_step_error(n, |t, y, h| rk4_step(&mut oscillator, t, y, h).unwrap()))
        .collect();
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        // Same reasoning as for the fifth-order test (measured 3.94, 3.97).
        assert!((3.8..4.3).contains(&order), "order {order}, errors {errors:?}");
    }
}

#[test]
fn adaptive_steps_follow_the_fifth_root_of_the_tolerance() {
    // With per-step error control on an order-5 method the step is ∝ tol^{1/5}, so the step
    // count grows by 10^{1/5} per decade of tolerance.
    let steps = |tol: f64| {
        let options = Options { rtol: tol, atol: tol, ..Options::default() };
        let solution = Solver::new(options).solve(oscillator, 0.0, [1.0, 0.0], 20.0).unwrap();
        solution.stats.accepted_steps as f64
    };
    let slope = (steps(1e-11) / steps(1e-5)).log10() / 6.0;
    // 0.2 exactly in the limit; the start-up and the last step shift it slightly (measured
    // 0.198: 51 and 785 steps).
    assert!((0.18..0.22).contains(&slope), "slope {slope}");
}

#[test]
fn tight_tolerance_matches_the_exact_oscillator() {
    let t_end = 20.0;
    let solution = Solver::new(tight()).solve(oscillator, 0.0, [1.0, 0.0], t_end).unwrap();
    assert_eq!(solution.stop, Stop::End);
    assert_eq!(solution.t, t_end);
    let error = max_error(&solution.y, &oscillator_exact(t_end));
    // rtol 1e-10 per step; over ~3 periods and ~670 steps the local errors add up to a few
    // 1e-10 (measured 1.6e-10), so 1e-9 leaves margin without hiding an order-of-magnitude
    // regression.
    assert!(error < 1e-9, "error {error:e}");
}

#[test]
fn tight_tolerance_matches_exponential_decay() {
    let solution = Solver::new(tight()).solve(decay, 0.0, [1.0], 10.0).unwrap();
    let relative = (solution.y[0] / decay_exact(10.0) - 1.0).abs();
    // At t = 10, y = 4.5e-5, so atol = 1e-12 is already 2e-8 of it and dominates the control;
    // earlier errors decay with the solution (measured 3e-9 relative).
    assert!(relative < 1e-8, "relative error {relative:e}");
}

#[test]
fn fsal_costs_six_evaluations_per_step() {
    let solution =
        Solver::new(Options::default()).solve(oscillator, 0.0, [1.0, 0.0], 10.0).unwrap();
    let s = solution.stats;
    // f(t0) and the initial-step heuristic's one, then six per attempt thanks to FSAL.
    assert_eq!(s.rhs_evaluations, 2 + 6 * (s.accepted_steps + s.rejected_steps));
}

#[test]
fn dense_output_is_accurate_between_steps() {
    let mut worst = 0.0f64;
    let mut steps = 0;
    let solution = Solver::new(tight())
        .observer(|step| {
            let (a, b) = (step.t_start(), step.t_end());
            for theta in [0.1, 0.25, 0.5, 0.75, 0.9] {
                let t = a + theta * (b - a);
                worst = worst.max(max_error(&step.interpolate(t), &oscillator_exact(t)));
            }
            steps += 1;
            ControlFlow::Continue(())
        })
        .solve(oscillator, 0.0, [1.0, 0.0], 10.0)
        .unwrap();
    assert!(steps > 10);
    assert_eq!(solution.stop, Stop::End);
    // The continuous extension is fourth order with an error constant comparable to the step's
    // own local error, so mid-step values are as good as the step ends: both are dominated by
    // the global error, measured 8.5e-11 for each.
    assert!(worst < 1e-9, "dense output error {worst:e}");
}

#[test]
fn recorder_samples_at_requested_times() {
    let times = [0.0, 0.5, 1.0, 2.5, 7.0, 11.0];
    let mut recorder = Recorder::at_times(&times);
    Solver::new(tight())
        .observer(|step| {
            recorder.record(step);
            ControlFlow::Continue(())
        })
        .solve(oscillator, 0.0, [1.0, 0.0], 10.0)
        .unwrap();
    // 11 s is past the end.
    assert_eq!(recorder.times(), &times[..5]);
    for (&t, y) in recorder.times().iter().zip(recorder.states()) {
        // Dense output at tight tolerance, as above.
        assert!(max_error(y, &oscillator_exact(t)) < 1e-9, "t = {t}");
    }
}

#[test]
fn recorder_samples_every_interval_as_far_as_the_solve_goes() {
    // The same samples as the explicit grid i · 0.5 s, i ≤ 20; the interval's grid has no end
    // of its own, so a solve that stops early costs only the samples it reaches.
    let grid: Vec<f64> = (0..=20).map(|i| i as f64 * 0.5).collect();
    let mut every = Recorder::every(0.5);
    let mut listed = Recorder::at_times(&grid);
    Solver::new(tight())
        .observer(|step| {
            every.record(step);
            listed.record(step);
            ControlFlow::Continue(())
        })
        .solve(oscillator, 0.0, [1.0, 0.0], 10.0)
        .unwrap();
    assert_eq!(every.times(), &grid[..]);
    assert_eq!(every.times(), listed.times());
    assert_eq!(every.states(), listed.states());
}

#[test]
fn recorder_keeps_every_step() {
    let mut recorder = Recorder::every_step();
    let solution = Solver::new(Options::default())
        .observer(|step| {
            recorder.record(step);
            ControlFlow::Continue(())
        })
        .solve(decay, 0.0, [1.0], 3.0)
        .unwrap();
    // The initial point plus one entry per accepted step.
    assert_eq!(recorder.times().len(), solution.stats.accepted_steps + 1);
    assert_eq!(recorder.times()[0], 0.0);
    assert_eq!(*recorder.times().last().unwrap(), 3.0);
    assert!(recorder.times().windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn brent_finds_roots_fast_and_exactly_enough() {
    let mut calls = 0;
    let root = find_root(
        |t| {
            calls += 1;
            t.cos()
        },
        0.0,
        2.0,
        1.0,
        2.0f64.cos(),
        1e-12,
    );
    // The bracket is closed to the 1e-12 requested (plus ulps); superlinear convergence needs
    // far fewer evaluations than bisection's 41 (measured 6).
    assert!((root - PI / 2.0).abs() < 1e-12, "root {root}");
    assert!(calls < 15, "{calls} evaluations");
    // An exact zero at the end of the bracket is returned as is.
    assert_eq!(find_root(|t| t - 1.0, 0.0, 1.0, -1.0, 0.0, 1e-12), 1.0);
}

#[test]
fn projectile_lands_at_the_exact_time() {
    let v0 = 12.0;
    let solution = Solver::new(tight())
        // Height is zero at the start too: a zero at a step's start is not a crossing.
        .event(Direction::Falling, |_t, y: &[f64; 2]| y[0])
        .solve(projectile, 0.0, [0.0, v0], 100.0)
        .unwrap();
    assert_eq!(solution.stop, Stop::Event { index: 0 });
    let t_land = 2.0 * v0 / G;
    // The solution is quadratic, so the fourth-order dense output is exact up to rounding and
    // the event time is limited by the root finder's 1e-12 s.
    assert!((solution.t - t_land).abs() < 1e-11, "t = {}", solution.t - t_land);
    assert!(solution.y[0].abs() < 1e-9);
    assert!((solution.y[1] + v0).abs() < 1e-9);
}

#[test]
fn oscillator_crosses_zero_at_half_pi() {
    let solution = Solver::new(tight())
        .event(Direction::Falling, |_t, y: &[f64; 2]| y[0])
        .solve(oscillator, 0.0, [1.0, 0.0], 10.0)
        .unwrap();
    assert_eq!(solution.stop, Stop::Event { index: 0 });
    // x' = −1 at the crossing, so the time error equals the interpolated position's error
    // (≲ 1e-10 at this tolerance) plus the root finder's 1e-12 (measured 1.1e-12).
    assert!((solution.t - PI / 2.0).abs() < 1e-9, "t = {}", solution.t);
    assert!((solution.y[1] + 1.0).abs() < 1e-9);
}

#[test]
fn direction_selects_the_crossing() {
    let solve = |direction| {
        Solver::new(tight())
            .event(direction, |_t, y: &[f64; 2]| y[0])
            .solve(oscillator, 0.0, [1.0, 0.0], 10.0)
            .unwrap()
            .t
    };
    // cos t falls through zero at π/2 and rises at 3π/2; tolerance as above.
    assert!((solve(Direction::Rising) - 1.5 * PI).abs() < 1e-9);
    assert!((solve(Direction::Either) - 0.5 * PI).abs() < 1e-9);
}

#[test]
fn earliest_of_several_events_wins() {
    let solution = Solver::new(tight())
        .event(Direction::Either, |t, _y: &[f64; 2]| t - 5.0)
        .event(Direction::Falling, |_t, y: &[f64; 2]| y[0] - 0.5)
        .solve(oscillator, 0.0, [1.0, 0.0], 10.0)
        .unwrap();
    assert_eq!(solution.stop, Stop::Event { index: 1 });
    // cos t = 0.5 at π/3; slope −sin(π/3) ≈ −0.87, so the time error is about the position
    // error, as above.
    assert!((solution.t - PI / 3.0).abs() < 1e-9);
}

/// y' = max(t − 0.3, 0): continuous with a kink at 0.3, like a torque switching on. Exact
/// solution (t − 0.3)²/2 after the kink, 0 before.
fn kinked(t: f64, _y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), Infallible> {
    dy[0] = (t - KINK).max(0.0);
    Ok(())
}

const KINK: f64 = 0.3;

fn solve_kinked(breakpoints: &[f64]) -> (f64, Vec<f64>, usize) {
    let mut recorder = Recorder::every_step();
    let solution = Solver::new(Options::default())
        .breakpoints(breakpoints)
        .observer(|step| {
            recorder.record(step);
            ControlFlow::Continue(())
        })
        .solve(kinked, 0.0, [0.0], 1.0)
        .unwrap();
    let error = (solution.y[0] - 0.7f64.powi(2) / 2.0).abs();
    (error, recorder.times().to_vec(), solution.stats.rejected_steps)
}

#[test]
fn steps_end_on_breakpoints() {
    // Either side of the kink the solution is a polynomial of degree ≤ 2, which a fifth-order
    // method integrates exactly: landing on the kink leaves rounding only (a few additions of
    // numbers ≤ 1).
    let (error, times, rejected) = solve_kinked(&[KINK, -1.0, 7.0]);
    assert!(times.contains(&KINK));
    assert!(error < 1e-14, "error {error:e}");
    assert_eq!(rejected, 0);
    // Stepping across the kink instead costs accuracy and rejected steps, because the error
    // estimate is not valid across it (measured: error 1.8e-8, 15 rejections).
    let (error_across, times_across, _) = solve_kinked(&[]);
    assert!(!times_across.contains(&KINK));
    assert!(error_across > 1e3 * error.max(1e-16), "error {error_across:e}");
}

#[test]
fn observer_can_stop_the_solve() {
    let solution = Solver::new(Options::default())
        .observer(|step| {
            if step.y_end()[0] < 0.5 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
        })
        .solve(decay, 0.0, [1.0], 10.0)
        .unwrap();
    assert_eq!(solution.stop, Stop::Observer);
    assert!(solution.y[0] < 0.5);
    assert!(solution.t > 2.0f64.ln() && solution.t < 10.0);
}

#[test]
fn nan_derivative_is_reported_with_its_time() {
    // The right-hand side is undefined past t = 1: shortening the step approaches t = 1 but
    // cannot pass it, and the error names the first point where NaN appeared.
    let rhs = |t: f64, y: &[f64; 1], dy: &mut [f64; 1]| -> Result<(), Infallible> {
        dy[0] = if t > 1.0 { f64::NAN } else { -y[0] };
        Ok(())
    };
    let error = Solver::new(Options::default()).solve(rhs, 0.0, [1.0], 2.0).unwrap_err();
    match error {
        IntegrateError::NonFinite { t, y } => {
            // The last trial stage before the step size underflowed: within rounding-level
            // steps of 1.
            assert!(t > 1.0 && t - 1.0 < 1e-12, "t = {t}");
            assert!((y[0] - decay_exact(1.0)).abs() < 1e-5);
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn nan_at_the_start_is_reported_at_once() {
    let rhs = |_t: f64, _y: &[f64; 1], dy: &mut [f64; 1]| -> Result<(), Infallible> {
        dy[0] = f64::NAN;
        Ok(())
    };
    let error = Solver::new(Options::default()).solve(rhs, 0.5, [1.0], 2.0).unwrap_err();
    assert!(matches!(error, IntegrateError::NonFinite { t: 0.5, .. }), "{error:?}");
}

/// What a right-hand side might refuse with, e.g. a mass matrix that is not positive definite.
#[derive(Debug, thiserror::Error)]
#[error("refused at t = {0}")]
struct Refused(f64);

#[test]
fn rhs_error_is_passed_through_with_its_time() {
    let rhs = |t: f64, y: &[f64; 1], dy: &mut [f64; 1]| {
        if t > 0.75 {
            return Err(Refused(t));
        }
        dy[0] = -y[0];
        Ok(())
    };
    let error = Solver::new(Options::default()).solve(rhs, 0.0, [1.0], 2.0).unwrap_err();
    match error {
        IntegrateError::Rhs { t, y, source } => {
            assert!(t > 0.75 && t < 2.0);
            assert_eq!(source.0, t);
            assert_eq!(y.len(), 1);
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn blow_up_underflows_the_step_size() {
    // y' = y², y(0) = 1: y = 1/(1 − t) is singular at t = 1.
    let rhs = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| -> Result<(), Infallible> {
        dy[0] = y[0] * y[0];
        Ok(())
    };
    let error = Solver::new(Options::default()).solve(rhs, 0.0, [1.0], 2.0).unwrap_err();
    match error {
        IntegrateError::StepSizeUnderflow { t, h, .. } => {
            // The computed solution's singularity is shifted by about its accumulated relative
            // error (rtol 1e-6; measured 2.4e-7 past 1), and the steps shrink with the distance
            // to it until they reach rounding level there.
            assert!((t - 1.0).abs() < 1e-5, "t = {t}");
            assert!(h < 1e-14);
        }
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn step_budget_is_enforced() {
    let options = Options { max_steps: 10, ..tight() };
    let error = Solver::new(options).solve(oscillator, 0.0, [1.0, 0.0], 100.0).unwrap_err();
    assert!(
        matches!(error, IntegrateError::TooManySteps { max_steps: 10, t, .. } if t > 0.0 && t < 100.0),
        "{error:?}"
    );
}

#[test]
fn bad_options_and_intervals_are_refused() {
    let solve = |options: Options, t_end: f64| {
        Solver::new(options).solve(decay, 0.0, [1.0], t_end).unwrap_err()
    };
    let zero = Options { rtol: 0.0, atol: 0.0, ..Options::default() };
    assert!(matches!(solve(zero, 1.0), IntegrateError::InvalidOption { option: "rtol", .. }));
    let no_step = Options { max_step: f64::NAN, ..Options::default() };
    assert!(matches!(
        solve(no_step, 1.0),
        IntegrateError::InvalidOption { option: "max_step", .. }
    ));
    assert!(matches!(solve(Options::default(), 0.0), IntegrateError::InvalidInterval { .. }));
}
