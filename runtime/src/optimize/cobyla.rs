//! Constrained derivative-free minimisation by Powell's COBYLA ("A direct search optimization
//! method that models the objective and constraint functions by linear interpolation", 1994),
//! through the `cobyla` crate's translation of NLopt 2.7.1.
//!
//! COBYLA keeps a simplex of n + 1 points and linear models of the objective and of every
//! constraint on it, and steps within a trust region of radius ρ that shrinks from
//! `initial_step` as the models stop improving. Constraints stay constraints: an optimum on a
//! band's edge is where the linear models meet, not a kink a simplex crawls along.
//!
//! The crate asks for the objective and each constraint in separate calls at the same point;
//! [`minimize_constrained`] evaluates each point once and answers the other calls from it, so
//! the evaluation count is the count of points, as for Nelder–Mead. Bounds are kept: the crate
//! clamps every point it evaluates into them.
//!
//! Deterministic: the same evaluation function and start give the same points in the same
//! order.

use std::cell::RefCell;

use cobyla::{RhoBeg, StopTols};

use super::same_point;

/// The result of [`minimize_constrained`].
#[derive(Debug, Clone, PartialEq)]
pub struct ConstrainedRun {
    /// The point COBYLA ended at, clamped into the bounds.
    pub x: Vec<f64>,
    /// Points evaluated.
    pub evaluations: usize,
}

/// The settings of one COBYLA run.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstrainedSearch<'a> {
    /// Lower and upper bound of each variable.
    pub bounds: &'a [(f64, f64)],
    /// The trust region's initial radius along each variable (Powell's ρ_beg).
    pub initial_step: &'a [f64],
    /// Constraints `c_i(x) ≥ 0` the evaluation fills in.
    pub constraints: usize,
    /// Evaluations after which the run stops.
    pub max_evaluations: usize,
    /// The run stops when a step changes the objective by less than this.
    pub tol_fun: f64,
}

/// One constraint as the crate calls it.
type Constraint<'a> = dyn Fn(&[f64], &mut ()) -> f64 + 'a;

/// One point evaluated: the point, its objective and its constraints.
struct Evaluated {
    x: Vec<f64>,
    f: f64,
    c: Vec<f64>,
}

/// Minimises `evaluate` subject to its constraints `c(x) ≥ 0` (the slice it fills) and the
/// bounds, from `x0`. `evaluate` returns the objective; it must return finite values (a point
/// with no value is the caller's to map to a bad but finite one).
pub fn minimize_constrained(
    evaluate: impl FnMut(&[f64], &mut [f64]) -> f64,
    x0: &[f64],
    search: &ConstrainedSearch<'_>,
) -> ConstrainedRun {
    let state = RefCell::new((evaluate, None::<Evaluated>, 0_usize));
    let at = |x: &[f64]| {
        let mut guard = state.borrow_mut();
        let (evaluate, last, count) = &mut *guard;
        let fresh = last.as_ref().is_none_or(|e| !same_point(&e.x, x));
        if fresh {
            let mut c = vec![0.0; search.constraints];
            let f = evaluate(x, &mut c);
            *count += 1;
            *last = Some(Evaluated { x: x.to_vec(), f, c });
        }
    };
    let objective = |x: &[f64], _: &mut ()| {
        at(x);
        state.borrow().1.as_ref().map_or(f64::INFINITY, |e| e.f)
    };
    let constraints: Vec<Box<Constraint<'_>>> = (0..search.constraints)
        .map(|i| {
            let at = &at;
            let state = &state;
            Box::new(move |x: &[f64], _: &mut ()| {
                at(x);
                state.borrow().1.as_ref().map_or(f64::NEG_INFINITY, |e| e.c[i])
            }) as Box<Constraint<'_>>
        })
        .collect();
    let stop = StopTols { ftol_abs: search.tol_fun, ..StopTols::default() };
    let outcome = cobyla::minimize(
        objective,
        x0,
        search.bounds,
        &constraints,
        (),
        search.max_evaluations,
        RhoBeg::Set(search.initial_step.to_vec()),
        Some(stop),
    );
    let x = match outcome {
        Ok((_, x, _)) | Err((_, x, _)) => x,
    };
    drop(constraints);
    let x = x.iter().zip(search.bounds).map(|(&v, &(low, high))| v.clamp(low, high)).collect();
    ConstrainedRun { x, evaluations: state.into_inner().2 }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Powell's example: minimise x + y on the unit disc, whose minimum (−1/√2, −1/√2) lies on
    /// the constraint, and count each point once.
    #[test]
    fn finds_a_minimum_on_the_constraint() {
        let mut calls = 0;
        let run = minimize_constrained(
            |x, c| {
                calls += 1;
                c[0] = 1.0 - x[0] * x[0] - x[1] * x[1];
                x[0] + x[1]
            },
            &[0.0, 0.0],
            &ConstrainedSearch {
                bounds: &[(-2.0, 2.0), (-2.0, 2.0)],
                initial_step: &[0.5, 0.5],
                constraints: 1,
                max_evaluations: 500,
                tol_fun: 1e-12,
            },
        );
        let h = -std::f64::consts::FRAC_1_SQRT_2;
        assert!((run.x[0] - h).abs() < 1e-5 && (run.x[1] - h).abs() < 1e-5, "{:?}", run.x);
        assert_eq!(run.evaluations, calls);
    }

    /// A bound is kept even where the objective pulls beyond it.
    #[test]
    fn keeps_the_bounds() {
        let run = minimize_constrained(
            |x, _| -x[0],
            &[0.2],
            &ConstrainedSearch {
                bounds: &[(0.0, 1.0)],
                initial_step: &[0.1],
                constraints: 0,
                max_evaluations: 200,
                tol_fun: 1e-12,
            },
        );
        assert!(run.x[0] <= 1.0 && run.x[0] > 1.0 - 1e-6, "{:?}", run.x);
    }
}
