//! Nelder–Mead against MathWorks' published fminsearch runs, on infeasible regions, with
//! restarts and for determinism.

use runtime::optimize::{
    CostFunction, Minimum, NelderMeadOptions, Parallel, Termination, minimize,
};

fn rosenbrock(x: &[f64]) -> f64 {
    100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2)
}

/// fminsearch with its defaults and no restarts.
fn plain() -> NelderMeadOptions {
    NelderMeadOptions { max_restarts: 0, ..NelderMeadOptions::default() }
}

fn distance_to_one(m: &Minimum) -> f64 {
    m.x.iter().map(|x| (x - 1.0).abs()).fold(0.0, f64::max)
}

#[test]
fn rosenbrock_matches_matlab_fminsearch() {
    let m = minimize(rosenbrock, &[-1.2, 1.0], &plain());
    // MathWorks' fminsearch documentation (Rosenbrock from [−1.2, 1]): 85 iterations, 159
    // function evaluations, fval = 8.1777e-10. Exact counts: the algorithm is replicated step
    // for step, so any deviation is a behavioural change, not noise.
    assert_eq!((m.iterations, m.evaluations), (85, 159));
    // Matlab prints five digits, so the value is known to ±5e-15.
    assert!((m.fval - 8.1777e-10).abs() < 1e-14, "fval {:e}", m.fval);
    assert_eq!(m.termination, Termination::Converged);
    assert_eq!(m.restarts, 0);
    // TolX = 1e-4 stops the simplex within about 1e-4 of the minimum (measured 4e-5).
    assert!(distance_to_one(&m) < 1e-3, "x = {:?}", m.x);
}

#[test]
fn banana_example_matches_matlab_counts() {
    // MathWorks' "Banana function minimization" example, from [−1.9, 2]: 210 function
    // evaluations and 114 iterations.
    let m = minimize(rosenbrock, &[-1.9, 2.0], &plain());
    assert_eq!((m.iterations, m.evaluations), (114, 210));
    assert!(distance_to_one(&m) < 1e-3, "x = {:?}", m.x);
}

#[test]
fn evaluations_are_counted_honestly() {
    let mut calls = 0;
    let m = minimize(
        |x: &[f64]| {
            calls += 1;
            rosenbrock(x)
        },
        &[-1.2, 1.0],
        &NelderMeadOptions::default(),
    );
    // A restart reuses the best value, so every call is a real one and is counted once.
    assert_eq!(m.evaluations, calls);
    assert!(m.restarts >= 1);
}

#[test]
fn restarts_never_lose_ground() {
    let once = minimize(rosenbrock, &[-1.2, 1.0], &plain());
    let restarted = minimize(rosenbrock, &[-1.2, 1.0], &NelderMeadOptions::default());
    assert!(restarted.fval <= once.fval);
    assert!(restarted.restarts >= 1 && restarted.restarts <= 5);
    assert!(restarted.evaluations > once.evaluations);
    assert!(distance_to_one(&restarted) < 1e-3);
}

#[test]
fn infeasible_region_does_not_break_the_search() {
    // Rosenbrock is undefined below the line x + y = −0.2, which the simplex runs into on its
    // way round the valley's bend (17 infeasible evaluations, measured).
    let mut infeasible = 0;
    let m = minimize(
        |x: &[f64]| {
            if x[0] + x[1] < -0.2 {
                infeasible += 1;
                f64::INFINITY
            } else {
                rosenbrock(x)
            }
        },
        &[-1.2, 1.0],
        &plain(),
    );
    assert!(infeasible > 0, "the test must exercise the infeasible region");
    assert_eq!(m.termination, Termination::Converged);
    assert!(distance_to_one(&m) < 1e-3, "x = {:?}", m.x);
}

#[test]
fn optimum_on_an_infeasible_boundary_is_approached() {
    // (x − 2)² + (y − 1)² with x > 1 infeasible (NaN, as a failed simulation might return):
    // the constrained minimum is (1, 1) on the boundary, and the first reflections already
    // cross it.
    let mut infeasible = 0;
    let m = minimize(
        |x: &[f64]| {
            if x[0] > 1.0 {
                infeasible += 1;
                f64::NAN
            } else {
                (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2)
            }
        },
        &[0.0, 0.0],
        &NelderMeadOptions::default(),
    );
    assert!(infeasible > 0);
    assert!(m.fval.is_finite());
    // The simplex cannot straddle the boundary, so it converges more slowly along it; with
    // TolX = 1e-4 it still ends within 1e-3 (measured 2e-4).
    assert!(distance_to_one(&m) < 1e-3, "x = {:?}", m.x);
}

#[test]
fn all_infeasible_ends_on_the_budget() {
    let m = minimize(|_x: &[f64]| f64::INFINITY, &[1.0, 2.0], &plain());
    // ∞ − ∞ is NaN, so the value test never passes; the run ends on fminsearch's 200·n
    // evaluations. The budget is checked per iteration, as in fminsearch, and an iteration may
    // take n + 2 evaluations (reflection, contraction, shrink), so it may end up to n + 1 over.
    assert_eq!(m.termination, Termination::MaxEvaluations);
    assert!((400..=403).contains(&m.evaluations), "{}", m.evaluations);
    assert_eq!(m.fval, f64::INFINITY);
    assert_eq!(m.x, vec![1.0, 2.0]);
}

#[test]
fn initial_simplex_is_fminsearchs() {
    let mut points = Vec::new();
    minimize(
        |x: &[f64]| {
            points.push(x.to_vec());
            x[0] * x[0] + x[1] * x[1]
        },
        &[0.0, 2.0],
        &plain(),
    );
    // The start, then 0.00025 along the zero component and 5 % along the nonzero one.
    assert_eq!(points[..3], [vec![0.0, 2.0], vec![0.00025, 2.0], vec![0.0, 2.1]]);
}

#[test]
fn budgets_stop_the_search() {
    let evaluations = NelderMeadOptions { max_evaluations: Some(30), ..plain() };
    let m = minimize(rosenbrock, &[-1.2, 1.0], &evaluations);
    assert_eq!(m.termination, Termination::MaxEvaluations);
    // Up to n + 1 over, as above.
    assert!((30..=33).contains(&m.evaluations), "{}", m.evaluations);
    let iterations = NelderMeadOptions { max_iterations: Some(10), ..plain() };
    let m = minimize(rosenbrock, &[-1.2, 1.0], &iterations);
    assert_eq!((m.termination, m.iterations), (Termination::MaxIterations, 10));
}

#[test]
fn runs_are_bit_identical() {
    // An eight-dimensional problem like the swing's eight timings, with restarts.
    let objective = |x: &[f64]| {
        x.iter()
            .enumerate()
            .map(|(i, &xi)| (i as f64 + 1.0) * (xi - 0.1 * i as f64).powi(2) + (3.0 * xi).sin())
            .sum::<f64>()
    };
    let x0 = [0.05, 0.1, 0.0, 0.2, 0.15, 0.25, 0.1, 0.3];
    let a = minimize(objective, &x0, &NelderMeadOptions::default());
    let b = minimize(objective, &x0, &NelderMeadOptions::default());
    assert_eq!(a.fval.to_bits(), b.fval.to_bits());
    assert!(a.x.iter().zip(&b.x).all(|(p, q)| p.to_bits() == q.to_bits()));
    assert_eq!(
        (a.evaluations, a.iterations, a.restarts),
        (b.evaluations, b.iterations, b.restarts)
    );
}

/// Rosenbrock as a [`CostFunction`] (by reference, so the record outlives the search) that
/// evaluates every lookahead at once and keeps it, as a
/// parallel implementation would, recording what the search asks.
#[derive(Default)]
struct Eager {
    kept: Option<(Vec<f64>, f64)>,
    /// Evaluations the search made…
    asked: usize,
    /// …of which answered from a kept lookahead.
    hits: usize,
    /// Sizes of the batches asked for.
    batches: Vec<usize>,
    /// Every point evaluated, in order.
    seen: Vec<Vec<f64>>,
    /// Lookaheads offered that are the inside contraction towards an evaluated point.
    inside_contractions: usize,
    /// Lookaheads offered.
    offered: usize,
}

impl CostFunction for &mut Eager {
    fn cost(&mut self, x: &[f64]) -> f64 {
        self.asked += 1;
        self.seen.push(x.to_vec());
        match self.kept.take() {
            Some((point, value)) if point == x => {
                self.hits += 1;
                value
            }
            _ => rosenbrock(x),
        }
    }

    fn costs(&mut self, points: &[Vec<f64>]) -> Vec<f64> {
        self.batches.push(points.len());
        self.kept = None;
        self.asked += points.len();
        self.seen.extend(points.iter().cloned());
        points.iter().map(|x| rosenbrock(x)).collect()
    }

    fn cost_with_lookahead(&mut self, x: &[f64], lookahead: &[f64]) -> f64 {
        // With the reflection x = 2c − w and the inside contraction ½(c + w) of the worst
        // vertex w about the centroid c, w = (4·lookahead − x)/3: a point evaluated before.
        self.offered += 1;
        let worst: Vec<f64> = x.iter().zip(lookahead).map(|(r, t)| (4.0 * t - r) / 3.0).collect();
        let near = |p: &Vec<f64>| {
            p.iter().zip(&worst).all(|(a, b)| (a - b).abs() <= 1e-12 * (1.0 + b.abs()))
        };
        if self.seen.iter().any(near) {
            self.inside_contractions += 1;
        }
        let value = self.cost(x);
        self.kept = Some((lookahead.to_vec(), rosenbrock(lookahead)));
        value
    }
}

#[test]
fn points_offered_ahead_change_nothing_and_are_the_inside_contractions() {
    let plain_run = minimize(rosenbrock, &[-1.2, 1.0], &NelderMeadOptions::default());
    let mut eager = Eager::default();
    let eager_run = minimize(&mut eager, &[-1.2, 1.0], &NelderMeadOptions::default());
    // Same path: every value, count and point bit for bit.
    assert_eq!(format!("{plain_run:?}"), format!("{eager_run:?}"));
    assert_eq!(eager.asked, eager_run.evaluations);
    // The first run's initial simplex is one batch of n + 1, each restart's one of n (the best
    // vertex's value is known); shrinks are batches of n.
    assert_eq!(eager.batches[0], 3);
    assert!(eager.batches[1..].iter().all(|&b| b == 2), "{:?}", eager.batches);
    // One lookahead per iteration after each run's initial simplex (which fminsearch counts
    // as an iteration), and every one is the inside contraction of its iteration.
    assert_eq!(eager.offered, eager_run.iterations - (1 + eager_run.restarts));
    assert_eq!(eager.inside_contractions, eager.offered);
    // About two iterations in five contract inside on Rosenbrock; each of those is a hit.
    eprintln!("{} hits in {} iterations", eager.hits, eager_run.iterations);
    assert!(
        eager.hits * 5 > eager_run.iterations,
        "{} hits in {}",
        eager.hits,
        eager_run.iterations
    );
}

#[test]
fn parallel_evaluation_books_what_the_sequential_search_evaluates() {
    // An eight-dimensional problem; each evaluation sleeps a little so that the second worker
    // has time to steal lookaheads.
    let objective = |x: &[f64]| -> f64 {
        x.iter().enumerate().map(|(i, &xi)| (i as f64 + 1.0) * (xi - 0.1 * i as f64).powi(2)).sum()
    };
    let x0 = [0.05, 0.1, 0.0, 0.2, 0.15, 0.25, 0.1, 0.3];
    let options = NelderMeadOptions { max_restarts: 1, ..NelderMeadOptions::default() };
    let mut asked = Vec::new();
    let plain = minimize(
        |x: &[f64]| {
            asked.push(x.to_vec());
            objective(x)
        },
        &x0,
        &options,
    );
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let mut booked = Vec::new();
    let evaluated = std::sync::atomic::AtomicUsize::new(0);
    let parallel = pool.install(|| {
        let evaluate = |x: &[f64]| {
            evaluated.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            std::thread::sleep(std::time::Duration::from_micros(20));
            (x.to_vec(), objective(x))
        };
        let book = |(x, value): (Vec<f64>, f64)| {
            booked.push(x);
            value
        };
        minimize(Parallel::new(evaluate, book), &x0, &options)
    });
    assert_eq!(format!("{plain:?}"), format!("{parallel:?}"));
    // The same points, in the same order: lookaheads that were not asked for are not booked.
    assert_eq!(booked.len(), parallel.evaluations);
    assert!(booked == asked, "the booked points differ from the sequential search's");
    // The idle worker did take lookaheads (flown, and booked only when asked for): without
    // that the comparisons above would hold trivially.
    assert!(evaluated.into_inner() > booked.len(), "no lookahead was flown");
}
