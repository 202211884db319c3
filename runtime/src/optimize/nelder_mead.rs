//! Derivative-free minimisation by the Nelder–Mead simplex method, step for step as Matlab's
//! `fminsearch` does it (Lagarias, Reeds, Wright & Wright 1998, "Convergence properties of the
//! Nelder–Mead simplex method in low dimensions", SIAM J. Optim. 9), which is what the paper used
//! to optimise the swing's torque-generator timings (model reference section 5).
//!
//! Reproducing fminsearch exactly (initial simplex, coefficients, tie-breaking by a stable sort,
//! stopping tests, evaluation and iteration counts) makes our optimised swings comparable with the
//! paper's, and is checked against MathWorks' published counts in the tests. Two additions:
//!
//! - **Infeasible points.** The swing objective has no value when the club never reaches the
//!   ball or the shaft deflects too far. The objective returns a non-finite value there; every
//!   non-finite value is treated as +∞, so such a point loses every comparison and the simplex
//!   moves away from it (by contraction or shrinking) instead of stopping.
//! - **Restarts.** Nelder–Mead can stall on a collapsed simplex away from a minimum. After a
//!   run, a fresh fminsearch simplex is built around the best point and the search repeated,
//!   until a run improves the value by no more than `tol_fun` or `max_restarts` is reached.
//!
//! Everything is deterministic: the same objective and start give bit-identical results.
//!
//! **Parallel evaluation.** The search is sequential, but some of its evaluations are known
//! before they are needed: the initial simplex's and a shrink's n points are independent, and
//! every iteration's inside-contraction point depends only on the simplex, not on the
//! reflection's value. A [`CostFunction`] is offered both (in [`CostFunction::costs`] and as
//! the lookahead of [`CostFunction::cost_with_lookahead`]) and may evaluate them in parallel,
//! as [`Parallel`] does on rayon's pool; the path, the counts and the result are those of the
//! sequential search whatever it does.
//! (Over a swing optimisation 40 % of the iterations contract inside, 17 % expand, 3 %
//! contract outside and 40 % only reflect.)

use super::same_point;

/// Reflection coefficient ρ.
const RHO: f64 = 1.0;
/// Expansion coefficient χ.
const CHI: f64 = 2.0;
/// Contraction coefficient ψ.
const PSI: f64 = 0.5;
/// Shrink coefficient σ.
const SIGMA: f64 = 0.5;
/// Relative offset of the initial simplex along a nonzero start component (5 %).
const USUAL_DELTA: f64 = 0.05;
/// Absolute offset along a zero start component.
const ZERO_TERM_DELTA: f64 = 0.00025;

/// Settings of [`minimize`]. The defaults are fminsearch's, plus up to five restarts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NelderMeadOptions {
    /// Stop when every vertex is within this (max-norm) distance of the best one…
    pub tol_x: f64,
    /// …and every vertex value within this of the best value (fminsearch's TolX and TolFun;
    /// both must hold).
    pub tol_fun: f64,
    /// Evaluations per run; `None` is fminsearch's 200·n.
    pub max_evaluations: Option<usize>,
    /// Iterations per run; `None` is fminsearch's 200·n.
    pub max_iterations: Option<usize>,
    /// Restarts after the first run; 0 is plain fminsearch.
    pub max_restarts: usize,
}

impl Default for NelderMeadOptions {
    fn default() -> Self {
        Self {
            tol_x: 1e-4,
            tol_fun: 1e-4,
            max_evaluations: None,
            max_iterations: None,
            max_restarts: 5,
        }
    }
}

/// Why the last run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Termination {
    /// The simplex shrank below `tol_x` with values within `tol_fun`.
    Converged,
    /// The evaluation budget ran out.
    MaxEvaluations,
    /// The iteration budget ran out.
    MaxIterations,
}

/// The result of [`minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Minimum {
    /// Best point found.
    pub x: Vec<f64>,
    /// Objective value there (+∞ if no feasible point was found).
    pub fval: f64,
    /// Objective evaluations over all runs.
    pub evaluations: usize,
    /// Iterations over all runs, counted as fminsearch does (the initial simplex is one).
    pub iterations: usize,
    /// Restarts performed.
    pub restarts: usize,
    /// How the last run ended.
    pub termination: Termination,
}

/// What [`minimize`] minimises. Every closure `FnMut(&[f64]) -> f64` is one, evaluated point by
/// point in fminsearch's order; an implementation may evaluate the points it is offered ahead
/// of time in parallel, as long as the value it returns for a point does not depend on when or
/// where it was computed.
pub trait CostFunction {
    /// The cost at `x`: non-finite marks an infeasible point.
    fn cost(&mut self, x: &[f64]) -> f64;

    /// The costs at `points`, in their order; all of them count as evaluations.
    fn costs(&mut self, points: &[Vec<f64>]) -> Vec<f64> {
        points.iter().map(|x| self.cost(x)).collect()
    }

    /// The cost at `x`, with `lookahead` a point that is often asked next (and only then
    /// counts as an evaluation): it may be evaluated alongside `x`, and kept.
    fn cost_with_lookahead(&mut self, x: &[f64], lookahead: &[f64]) -> f64 {
        let _ = lookahead;
        self.cost(x)
    }
}

impl<F: FnMut(&[f64]) -> f64> CostFunction for F {
    fn cost(&mut self, x: &[f64]) -> f64 {
        self(x)
    }
}

/// A [`CostFunction`] for expensive evaluations, in two parts: `evaluate`, pure and shared
/// between threads, runs on rayon's pool wherever the search offers points ahead (a batch in
/// parallel; a lookahead only when another worker is idle and steals it, so that a busy pool,
/// as in a several-shaft run, does no extra work), and `book` turns each outcome into its
/// cost in the search's order (counting, progress), so nothing it sees depends on the threads.
pub struct Parallel<E, B, O> {
    evaluate: E,
    book: B,
    /// A lookahead evaluated alongside the last point: the point and its outcome.
    ahead: Option<(Vec<f64>, O)>,
}

impl<E, B, O> Parallel<E, B, O>
where
    E: Fn(&[f64]) -> O + Sync,
    B: FnMut(O) -> f64,
    O: Send,
{
    /// The cost function `book(evaluate(x))`.
    pub fn new(evaluate: E, book: B) -> Self {
        Self { evaluate, book, ahead: None }
    }
}

impl<E, B, O> CostFunction for Parallel<E, B, O>
where
    E: Fn(&[f64]) -> O + Sync,
    B: FnMut(O) -> f64,
    O: Send,
{
    fn cost(&mut self, x: &[f64]) -> f64 {
        let outcome = match self.ahead.take() {
            Some((point, outcome)) if same_point(&point, x) => outcome,
            _ => (self.evaluate)(x),
        };
        (self.book)(outcome)
    }

    fn costs(&mut self, points: &[Vec<f64>]) -> Vec<f64> {
        use rayon::prelude::*;
        self.ahead = None;
        let evaluate = &self.evaluate;
        let outcomes: Vec<O> = points.par_iter().map(|x| evaluate(x)).collect();
        outcomes.into_iter().map(|o| (self.book)(o)).collect()
    }

    fn cost_with_lookahead(&mut self, x: &[f64], lookahead: &[f64]) -> f64 {
        let evaluate = &self.evaluate;
        let (outcome, ahead) = rayon::join_context(
            |_| evaluate(x),
            |context| context.migrated().then(|| evaluate(lookahead)),
        );
        self.ahead = ahead.map(|a| (lookahead.to_vec(), a));
        (self.book)(outcome)
    }
}

/// Minimises `objective` from `x0` by fminsearch's Nelder–Mead, with restarts.
///
/// A non-finite objective value (NaN or ±∞) marks an infeasible point. A restart reuses the
/// best value instead of evaluating the best point again, so each restart costs one evaluation
/// less than calling fminsearch again would.
pub fn minimize(
    mut objective: impl CostFunction,
    x0: &[f64],
    options: &NelderMeadOptions,
) -> Minimum {
    let mut best = fminsearch(&mut objective, x0, None, options);
    let mut restarts = 0;
    while restarts < options.max_restarts {
        let run = fminsearch(&mut objective, &best.x, Some(best.fval), options);
        restarts += 1;
        // Written so that an infeasible best (+∞) is improved by any feasible value.
        let improved = best.fval - run.fval > options.tol_fun;
        let (evaluations, iterations) = (best.evaluations, best.iterations);
        // The best vertex never gets worse within a run, so the run's result is at least as
        // good as its start.
        best = Run {
            evaluations: evaluations + run.evaluations,
            iterations: iterations + run.iterations,
            ..run
        };
        if !improved {
            break;
        }
    }
    Minimum {
        x: best.x,
        fval: best.fval,
        evaluations: best.evaluations,
        iterations: best.iterations,
        restarts,
        termination: best.termination,
    }
}

/// One fminsearch run.
struct Run {
    x: Vec<f64>,
    fval: f64,
    evaluations: usize,
    iterations: usize,
    termination: Termination,
}

/// A cost function's values with every non-finite one as +∞, and the evaluations counted.
struct Counted<'a, C> {
    objective: &'a mut C,
    performed: usize,
}

impl<C: CostFunction> Counted<'_, C> {
    fn cost(&mut self, x: &[f64]) -> f64 {
        self.performed += 1;
        feasible_or_infinite(self.objective.cost(x))
    }

    fn costs(&mut self, points: &[Vec<f64>]) -> Vec<f64> {
        self.performed += points.len();
        self.objective.costs(points).into_iter().map(feasible_or_infinite).collect()
    }

    fn cost_with_lookahead(&mut self, x: &[f64], lookahead: &[f64]) -> f64 {
        self.performed += 1;
        feasible_or_infinite(self.objective.cost_with_lookahead(x, lookahead))
    }
}

fn feasible_or_infinite(value: f64) -> f64 {
    if value.is_finite() { value } else { f64::INFINITY }
}

/// fminsearch from `x0`, whose value may be known already (`f0`, for restarts).
fn fminsearch<C: CostFunction>(
    objective: &mut C,
    x0: &[f64],
    f0: Option<f64>,
    options: &NelderMeadOptions,
) -> Run {
    let n = x0.len();
    let max_evaluations = options.max_evaluations.unwrap_or(200 * n);
    let max_iterations = options.max_iterations.unwrap_or(200 * n);
    let mut eval = Counted { objective, performed: 0 };

    if n == 0 {
        // Nothing to search: the start is the minimum.
        let fval = f0.unwrap_or_else(|| eval.cost(x0));
        return Run {
            x: Vec::new(),
            fval,
            evaluations: eval.performed,
            iterations: 1,
            termination: Termination::Converged,
        };
    }
    // Vertex 0 is the start; vertex j + 1 moves component j by 5 % (or 0.00025 if zero).
    let mut v = vec![x0.to_vec(); n + 1];
    for (j, y) in v[1..].iter_mut().enumerate() {
        y[j] = if y[j] != 0.0 { (1.0 + USUAL_DELTA) * y[j] } else { ZERO_TERM_DELTA };
    }
    let mut fv = match f0 {
        Some(value) => [vec![value], eval.costs(&v[1..])].concat(),
        None => eval.costs(&v),
    };
    sort_simplex(&mut v, &mut fv);
    // fminsearch counts the start as evaluated even when its value was supplied.
    let mut evaluations = n + 1;
    let mut iterations = 1;

    let mut xbar = vec![0.0; n];
    let mut xr = vec![0.0; n];
    let mut xt = vec![0.0; n];
    while evaluations < max_evaluations && iterations < max_iterations {
        if converged(&v, &fv, options) {
            break;
        }
        // Centroid of the n best vertices, summed in vertex order as Matlab's sum does.
        for (i, c) in xbar.iter_mut().enumerate() {
            *c = v[..n].iter().map(|vj| vj[i]).sum::<f64>() / n as f64;
        }
        let along = |out: &mut [f64], worst: &[f64], a: f64, b: f64| {
            for ((o, &c), &w) in out.iter_mut().zip(&xbar).zip(worst) {
                *o = a * c - b * w;
            }
        };
        along(&mut xr, &v[n], 1.0 + RHO, RHO);
        // The inside contraction, the commonest second evaluation, is known already.
        along(&mut xt, &v[n], 1.0 - PSI, -PSI);
        let fxr = eval.cost_with_lookahead(&xr, &xt);
        evaluations += 1;
        if fxr < fv[0] {
            along(&mut xt, &v[n], 1.0 + RHO * CHI, RHO * CHI);
            let fxe = eval.cost(&xt);
            evaluations += 1;
            if fxe < fxr {
                replace_worst(&mut v, &mut fv, &xt, fxe);
            } else {
                replace_worst(&mut v, &mut fv, &xr, fxr);
            }
        } else if fxr < fv[n - 1] {
            replace_worst(&mut v, &mut fv, &xr, fxr);
        } else {
            let contracted = if fxr < fv[n] {
                // Outside contraction: between the centroid and the reflected point.
                along(&mut xt, &v[n], 1.0 + PSI * RHO, PSI * RHO);
                let fxc = eval.cost(&xt);
                evaluations += 1;
                (fxc <= fxr).then_some(fxc)
            } else {
                // Inside contraction: between the centroid and the worst vertex.
                along(&mut xt, &v[n], 1.0 - PSI, -PSI);
                let fxcc = eval.cost(&xt);
                evaluations += 1;
                (fxcc < fv[n]).then_some(fxcc)
            };
            match contracted {
                Some(value) => replace_worst(&mut v, &mut fv, &xt, value),
                None => {
                    // Shrink every vertex halfway towards the best one.
                    let (best, rest) = v.split_at_mut(1);
                    for vj in rest.iter_mut() {
                        for (x, &b) in vj.iter_mut().zip(&best[0]) {
                            *x = b + SIGMA * (*x - b);
                        }
                    }
                    fv[1..].copy_from_slice(&eval.costs(rest));
                    evaluations += n;
                }
            }
        }
        sort_simplex(&mut v, &mut fv);
        iterations += 1;
    }

    let termination = if evaluations >= max_evaluations {
        Termination::MaxEvaluations
    } else if iterations >= max_iterations {
        Termination::MaxIterations
    } else {
        Termination::Converged
    };
    Run { x: v.swap_remove(0), fval: fv[0], evaluations: eval.performed, iterations, termination }
}

/// fminsearch's stopping test: every vertex within TolX (max norm) of the best and every value
/// within TolFun of the best, each tolerance raised to 10 ulps of the quantity it is compared
/// with so that huge values can still converge.
fn converged(v: &[Vec<f64>], fv: &[f64], options: &NelderMeadOptions) -> bool {
    let f_spread = nan_max(fv[1..].iter().map(|&f| (fv[0] - f).abs()));
    let x_spread =
        nan_max(v[1..].iter().flat_map(|vj| vj.iter().zip(&v[0]).map(|(x, b)| (x - b).abs())));
    let largest = nan_max(v[0].iter().copied());
    f_spread <= options.tol_fun.max(10.0 * matlab_eps(fv[0]))
        && x_spread <= options.tol_x.max(10.0 * matlab_eps(largest))
}

/// Matlab's `max` of a vector: NaNs are ignored unless everything is NaN, and then the result is
/// NaN, so that the stopping test fails as in Matlab (e.g. for an all-infeasible simplex, where
/// ∞ − ∞ is NaN).
fn nan_max(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(f64::NAN, f64::max)
}

/// Matlab's `eps(x)`: the spacing of doubles at |x| (NaN for NaN and infinities).
fn matlab_eps(x: f64) -> f64 {
    if !x.is_finite() {
        return f64::NAN;
    }
    let exponent = (x.abs().to_bits() >> 52) as i64;
    if exponent > 52 {
        // 2^(exponent − 1023 − 52), still a normal number.
        f64::from_bits(((exponent - 52) as u64) << 52)
    } else {
        // The spacing is subnormal: 2^(exponent − 1075), or the smallest subnormal at zero.
        f64::from_bits(1u64 << (exponent.max(1) - 1))
    }
}

fn replace_worst(v: &mut [Vec<f64>], fv: &mut [f64], x: &[f64], value: f64) {
    let n = fv.len() - 1;
    v[n].copy_from_slice(x);
    fv[n] = value;
}

/// Stable insertion sort of the vertices by value, as Matlab's `sort` (stable) orders them: ties
/// keep their order, which decides which vertex is "worst" and so the path of the search.
fn sort_simplex(v: &mut [Vec<f64>], fv: &mut [f64]) {
    for i in 1..fv.len() {
        let mut j = i;
        while j > 0 && fv[j - 1] > fv[j] {
            fv.swap(j - 1, j);
            v.swap(j - 1, j);
            j -= 1;
        }
    }
}
