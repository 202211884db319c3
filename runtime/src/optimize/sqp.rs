//! Constrained gradient-based minimisation by sequential quadratic programming: Kraft's SLSQP
//! ("A software package for sequential quadratic programming", DFVLR-FB 88-28, 1988), through
//! the `slsqp` crate's translation of NLopt 2.7.1.
//!
//! Each iteration solves a quadratic model of the Lagrangian (its Hessian built by BFGS updates
//! from the gradients) subject to the constraints linearised, then searches along that step on
//! an exact-penalty merit function. It needs the objective's and every constraint's gradient at
//! each point: [`minimize_sqp`] evaluates a point once, values and gradients together, and
//! answers the crate's separate calls from it, so the evaluation count is the count of points.
//!
//! Deterministic: the same evaluation function and start give the same points in the same
//! order.

use std::cell::RefCell;

use slsqp::StopTols;

use super::same_point;

/// The settings of one SLSQP run.
#[derive(Debug, Clone, PartialEq)]
pub struct GradientSearch<'a> {
    /// Lower and upper bound of each variable.
    pub bounds: &'a [(f64, f64)],
    /// Constraints `c_i(x) ≥ 0` the evaluation fills in, with their gradients.
    pub constraints: usize,
    /// Evaluations after which the run stops.
    pub max_evaluations: usize,
    /// The run stops when a step changes the objective by less than this.
    pub tol_fun: f64,
}

/// How far below zero a constraint may be at a feasible point: SLSQP reaches an active
/// constraint from outside, to rounding.
const FEASIBLE: f64 = 1e-9;

/// One point evaluated with its gradients.
struct Evaluated {
    x: Vec<f64>,
    f: f64,
    gradient: Vec<f64>,
    c: Vec<f64>,
    jacobian: Vec<Vec<f64>>,
}

/// What one evaluation fills: the constraints `c`, the objective's gradient, and the
/// constraints' gradients (one row per constraint). Returns the objective.
pub type WithGradients<'a> = dyn FnMut(&[f64], &mut [f64], &mut [f64], &mut [Vec<f64>]) -> f64 + 'a;

/// Minimises `evaluate` subject to its constraints `c(x) ≥ 0` and the bounds, from `x0`, and
/// returns the best feasible point evaluated and the number of points evaluated. `evaluate` must return finite
/// values and gradients (a point with no value is the caller's to map to a bad but finite one).
pub fn minimize_sqp(
    evaluate: &mut WithGradients<'_>,
    x0: &[f64],
    search: &GradientSearch<'_>,
) -> (Vec<f64>, usize) {
    let n = x0.len();
    let state = RefCell::new((evaluate, None::<Evaluated>, 0_usize));
    let best = RefCell::new(None::<(f64, Vec<f64>)>);
    let at = |x: &[f64]| {
        let mut guard = state.borrow_mut();
        let (evaluate, last, count) = &mut *guard;
        if last.as_ref().is_none_or(|e| !same_point(&e.x, x)) {
            let mut c = vec![0.0; search.constraints];
            let mut gradient = vec![0.0; n];
            let mut jacobian = vec![vec![0.0; n]; search.constraints];
            let f = evaluate(x, &mut c, &mut gradient, &mut jacobian);
            *count += 1;
            let mut best = best.borrow_mut();
            if c.iter().all(|&c| c >= -FEASIBLE) && best.as_ref().is_none_or(|(b, _)| f < *b) {
                *best = Some((f, x.to_vec()));
            }
            *last = Some(Evaluated { x: x.to_vec(), f, gradient, c, jacobian });
        }
    };
    let objective = |x: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
        at(x);
        let state = state.borrow();
        let e = state.1.as_ref().expect("just evaluated");
        if let Some(g) = g {
            g.copy_from_slice(&e.gradient);
        }
        e.f
    };
    // The crate's constraints are `c ≤ 0`: ours negated.
    let constraint = |i: usize| {
        let at = &at;
        let state = &state;
        move |x: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
            at(x);
            let state = state.borrow();
            let e = state.1.as_ref().expect("just evaluated");
            if let Some(g) = g {
                for (gj, d) in g.iter_mut().zip(&e.jacobian[i]) {
                    *gj = -d;
                }
            }
            -e.c[i]
        }
    };
    let constraints: Vec<_> = (0..search.constraints).map(constraint).collect();
    let stop = StopTols { ftol_abs: search.tol_fun, ..StopTols::default() };
    let outcome = slsqp::minimize(
        objective,
        x0,
        search.bounds,
        &constraints,
        (),
        search.max_evaluations,
        Some(stop),
    );
    // The crate's translation may end on "roundoff limited" handing back the start, so the
    // result is the best feasible point evaluated, the crate's point only if none was.
    drop(constraints);
    let x = match (best.into_inner(), outcome) {
        (Some((_, x)), _) => x,
        (None, Ok((_, x, _)) | Err((_, x, _))) => x,
    };
    let x = x.iter().zip(search.bounds).map(|(&v, &(low, high))| v.clamp(low, high)).collect();
    (x, state.into_inner().2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The nearest point of the unit disc to (2, 2): the minimum of (x − 2)² + (y − 2)² lies
    /// on the constraint at (1/√2, 1/√2); exact gradients, each point counted once.
    #[test]
    fn finds_a_minimum_on_the_constraint() {
        let mut calls = 0;
        let (x, evaluations) = minimize_sqp(
            &mut |x, c, g, jac| {
                calls += 1;
                c[0] = 1.0 - x[0] * x[0] - x[1] * x[1];
                jac[0] = vec![-2.0 * x[0], -2.0 * x[1]];
                g.copy_from_slice(&[2.0 * (x[0] - 2.0), 2.0 * (x[1] - 2.0)]);
                (x[0] - 2.0).powi(2) + (x[1] - 2.0).powi(2)
            },
            &[0.1, -0.2],
            &GradientSearch {
                bounds: &[(-2.0, 2.0), (-2.0, 2.0)],
                constraints: 1,
                max_evaluations: 100,
                tol_fun: 1e-14,
            },
        );
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((x[0] - h).abs() < 1e-6 && (x[1] - h).abs() < 1e-6, "{x:?}");
        assert_eq!(evaluations, calls);
        assert!(evaluations < 60, "{evaluations} evaluations");
    }
}
