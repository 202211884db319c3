//! The timings' optimisation as a constrained problem, for COBYLA
//! ([`crate::optimize::minimize_constrained`]).
//!
//! **Variables.** Each generator's onset and duration, `(t_on, d)` with both in `[0, T]` (T the
//! model's time limit), flown as `t_on` and `t_off = min(t_on + d, T)`: every point is a valid
//! timing (0 ≤ t_on ≤ t_off ≤ T) by construction. Then one slack per penalised term.
//!
//! **The objective's kinks as constraints.** Eq. 3's penalties are weighted distances outside
//! bands, |ΔΘ|, whose kinks at the band edges stall a search that models the objective (the
//! blue optimum lies on the loft band's edge). Written in epigraph form, each distance gets a
//! slack s ≥ 0 with `s ≥ low − Θ` and `s ≥ Θ − high`, and the objective is the smooth
//! `|V| − Σ W·s`: at a minimum every slack is as small as its constraints allow, so it equals
//! the distance and the value equals M. The carry goal's `|lateral|` gets a slack the same way.
//!
//! **Feasibility.** The shaft tip's largest deflection is a constraint (in cm, so that a
//! millimetre weighs like a tenth of a degree), held a margin below the limit: candidates are
//! solved more loosely than the swing a user reads ([`CobylaOptions::candidate_rtol_factor`]),
//! and the margin covers the difference in the deflection. A swing with no value (no impact before the
//! time limit, a failed integration, a failed ball) gets [`FAILED_OBJECTIVE`] and violated
//! constraints, so the linear models see it as worse than any swing that reaches the ball.

use crate::ball::Flight;
use crate::objective::{Goal, Objective};
use crate::optimize::{
    ConstrainedSearch, GradientSearch, minimize_constrained, minimize_sqp, same_point,
};
use crate::study::Evaluation;

/// The objective of a swing with no value, above any −M (m/s) or −carry (m).
pub const FAILED_OBJECTIVE: f64 = 100.0;

/// The constraints' value at a swing with no value: violated.
const FAILED_CONSTRAINT: f64 = -1.0;

/// Centimetres per metre: the deflection constraint's unit.
const DEFLECTION_SCALE: f64 = 100.0;

/// The constrained problem of one optimisation: its variables, bounds and constraints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimingProblem {
    objective: Objective,
    goal: Goal,
    generators: usize,
    max_time: f64,
    deflection_margin: f64,
}

impl TimingProblem {
    /// The problem of optimising `generators` generators' timings for `goal`, swings being
    /// scored by `objective` and flown up to `max_time` (s), the deflection held
    /// `deflection_margin` (m) below the objective's limit.
    pub fn new(
        objective: Objective,
        goal: Goal,
        generators: usize,
        max_time: f64,
        deflection_margin: f64,
    ) -> Self {
        Self { objective, goal, generators, max_time, deflection_margin }
    }

    /// Slack variables: one per band of eq. 3 (attack, path, face, loft), or one for the
    /// carry goal's lateral deviation.
    fn slacks(&self) -> usize {
        match self.goal {
            Goal::Clubhead => 4,
            Goal::Carry { .. } => 1,
        }
    }

    /// Variables: onset and duration per generator, then the slacks.
    pub fn variables(&self) -> usize {
        2 * self.generators + self.slacks()
    }

    /// Constraints `c ≥ 0`: the deflection limit, then two per slack.
    pub fn constraints(&self) -> usize {
        1 + 2 * self.slacks()
    }

    /// Each variable's bounds: onsets and durations within the time limit; slacks at least 0
    /// and at most a half turn (degrees) or the greatest possible carry's order (m).
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        let mut bounds = vec![(0.0, self.max_time); 2 * self.generators];
        let slack = match self.goal {
            Goal::Clubhead => 180.0,
            Goal::Carry { .. } => 1000.0,
        };
        bounds.extend(std::iter::repeat_n((0.0, slack), self.slacks()));
        bounds
    }

    /// The trust region's initial radius: `timing_step` (s) along onsets and durations,
    /// `slack_step` (degrees or m) along slacks.
    pub fn initial_step(&self, timing_step: f64, slack_step: f64) -> Vec<f64> {
        let mut step = vec![timing_step; 2 * self.generators];
        step.extend(std::iter::repeat_n(slack_step, self.slacks()));
        step
    }

    /// The timings `[t_on, t_off]` per generator a point flies.
    pub fn timings(&self, z: &[f64]) -> Vec<f64> {
        let t = self.max_time;
        z[..2 * self.generators]
            .chunks_exact(2)
            .flat_map(|p| {
                let on = p[0].clamp(0.0, t);
                [on, (on + p[1].max(0.0)).min(t)]
            })
            .collect()
    }

    /// The point of `timings` (valid ones, with t_off ≤ T), its slacks tight at the swing's
    /// `evaluation` (0 if it has none).
    pub fn point<const N: usize>(
        &self,
        timings: &[f64],
        evaluation: Option<&Evaluation<N>>,
    ) -> Vec<f64> {
        let mut z: Vec<f64> = timings.chunks_exact(2).flat_map(|p| [p[0], p[1] - p[0]]).collect();
        let slacks: Vec<f64> = match (self.goal, evaluation) {
            (Goal::Clubhead, Some(e)) => {
                let o = &e.objective;
                vec![o.attack, o.path, o.face, o.loft]
            }
            (Goal::Carry { .. }, Some(Evaluation { ball: Some(b), .. })) => {
                vec![b.flight.lateral_m.abs()]
            }
            _ => vec![0.0; self.slacks()],
        };
        z.extend(slacks);
        z
    }

    /// The swing and its drive when the goal can value it: a finite score and, for the carry
    /// goal, a ball in the air (one driven into the ground is no drive, see `Study::assess`).
    fn valued<'e, const N: usize>(
        &self,
        evaluation: Option<&'e Evaluation<N>>,
    ) -> Option<(&'e Evaluation<N>, Option<&'e Flight>)> {
        let e = evaluation.filter(|e| e.score.is_finite())?;
        match self.goal {
            Goal::Clubhead => Some((e, None)),
            Goal::Carry { .. } => {
                let drive = e.ball.as_ref().map(|b| &b.flight);
                drive.filter(|f| f.flight_time_s > 0.0).map(|f| (e, Some(f)))
            }
        }
    }

    /// The objective at point `z` whose swing was `evaluation` (`None`: no value), filling
    /// the constraints `c`.
    pub fn assess<const N: usize>(
        &self,
        z: &[f64],
        evaluation: Option<&Evaluation<N>>,
        c: &mut [f64],
    ) -> f64 {
        let s = &z[2 * self.generators..];
        let Some((e, drive)) = self.valued(evaluation) else {
            c.fill(FAILED_CONSTRAINT);
            return FAILED_OBJECTIVE;
        };
        let limit = self.objective.max_tip_deflection - self.deflection_margin;
        c[0] = (limit - e.swing.max_tip_deflection_m) * DEFLECTION_SCALE;
        match (self.goal, drive) {
            (Goal::Carry { lateral_weight }, Some(flight)) => {
                c[1] = s[0] - flight.lateral_m;
                c[2] = s[0] + flight.lateral_m;
                -(flight.carry_m - lateral_weight * s[0])
            }
            _ => {
                let m = &e.metrics;
                let [attack_low, attack_high] = self.objective.attack_band_deg;
                let [loft_low, loft_high] = self.objective.loft_band_deg;
                let (attack, path) = (m.attack_angle.to_degrees(), m.path_angle.to_degrees());
                let (face, loft) = (m.face_angle.to_degrees(), m.dynamic_loft.to_degrees());
                let beyond = [
                    attack_low - attack,
                    attack - attack_high,
                    path,
                    -path,
                    face,
                    -face,
                    loft_low - loft,
                    loft - loft_high,
                ];
                for (k, b) in beyond.iter().enumerate() {
                    c[1 + k] = s[k / 2] - b;
                }
                let penalties: f64 = self.objective.weights.iter().zip(s).map(|(w, s)| w * s).sum();
                let offset = self.objective.face_offset_weight * m.face_offset();
                -(m.speed - penalties - offset)
            }
        }
    }
}

/// The slopes of what the constrained problem reads, d(reading)/d(timing) per timing of the
/// flat `[t_on, t_off]` list: from a swing's forward sensitivities
/// ([`crate::swing::Sensitivities`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReadingSlopes {
    /// Clubhead speed (m/s per s).
    pub speed: Vec<f64>,
    /// Attack angle (degrees per s).
    pub attack_deg: Vec<f64>,
    /// Path angle (degrees per s).
    pub path_deg: Vec<f64>,
    /// Face angle (degrees per s).
    pub face_deg: Vec<f64>,
    /// Dynamic loft (degrees per s).
    pub loft_deg: Vec<f64>,
    /// Face-centre offset from the ball (m per s).
    pub face_offset: Vec<f64>,
    /// Largest tip deflection (m per s).
    pub max_tip_deflection: Vec<f64>,
    /// The carry goal's carry and lateral deviation (m per s); empty for the clubhead goal.
    pub carry: Vec<f64>,
    /// See `carry`.
    pub lateral: Vec<f64>,
}

impl TimingProblem {
    /// The gradients at `z` of [`assess`](Self::assess)'s objective (into `gradient`) and
    /// constraints (one row each into `jacobian`) from the swing's reading `slopes`; zero for
    /// a swing with no value, whose values are flat penalties.
    pub fn assess_gradient(
        &self,
        z: &[f64],
        slopes: Option<&ReadingSlopes>,
        gradient: &mut [f64],
        jacobian: &mut [Vec<f64>],
    ) {
        gradient.fill(0.0);
        jacobian.iter_mut().for_each(|row| row.fill(0.0));
        let Some(r) = slopes else { return };
        let timing_vars = 2 * self.generators;
        // t_on = z_on and t_off = min(z_on + z_d, T): d/dz_on = d/dt_on + d/dt_off below T.
        let to_z = |g: &[f64]| -> Vec<f64> {
            let mut out = vec![0.0; z.len()];
            for i in 0..self.generators {
                let open = if z[2 * i] + z[2 * i + 1] < self.max_time { 1.0 } else { 0.0 };
                out[2 * i] = g[2 * i] + open * g[2 * i + 1];
                out[2 * i + 1] = open * g[2 * i + 1];
            }
            out
        };
        let set = |row: &mut [f64], sign: f64, g: &[f64], slack: Option<(usize, f64)>| {
            for (o, v) in row.iter_mut().zip(to_z(g)) {
                *o += sign * v;
            }
            if let Some((k, w)) = slack {
                row[timing_vars + k] += w;
            }
        };
        set(&mut jacobian[0], -DEFLECTION_SCALE, &r.max_tip_deflection, None);
        match self.goal {
            Goal::Carry { lateral_weight } => {
                set(gradient, -1.0, &r.carry, Some((0, lateral_weight)));
                set(&mut jacobian[1], -1.0, &r.lateral, Some((0, 1.0)));
                set(&mut jacobian[2], 1.0, &r.lateral, Some((0, 1.0)));
            }
            Goal::Clubhead => {
                set(gradient, -1.0, &r.speed, None);
                let offset = self.objective.face_offset_weight;
                set(gradient, offset, &r.face_offset, None);
                for (k, w) in self.objective.weights.iter().enumerate() {
                    gradient[timing_vars + k] += w;
                }
                let beyond: [(f64, &[f64]); 8] = [
                    (-1.0, &r.attack_deg),
                    (1.0, &r.attack_deg),
                    (1.0, &r.path_deg),
                    (-1.0, &r.path_deg),
                    (1.0, &r.face_deg),
                    (-1.0, &r.face_deg),
                    (-1.0, &r.loft_deg),
                    (1.0, &r.loft_deg),
                ];
                for (k, (sign, g)) in beyond.into_iter().enumerate() {
                    set(&mut jacobian[1 + k], -sign, g, Some((k / 2, 1.0)));
                }
            }
        }
    }
}

/// The settings of the SQP search ([`sqp_search`]): from the distal scan's best swings (as
/// COBYLA's), SLSQP with the gradients of forward sensitivities. Not the default: measured on
/// the paper's golfer (README's *Speed*), it finds longer drives than COBYLA for four of the
/// five simulators, but its clubhead optima move by up to 0.8 m/s with the gradients' last
/// bits and the rigid club's falls below Nelder–Mead's; it takes about twice COBYLA's time
/// with a flexible shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SqpOptions {
    /// Starting points, the best of the global phase (run in parallel).
    pub starts: usize,
    /// Evaluations (sensitivity solves) per start.
    pub start_evaluations: usize,
    /// A run stops when a step changes the objective by less than this (m/s or m).
    pub tol_fun: f64,
    /// The sensitivity solves' rtol as a multiple of the swing's candidate rtol
    /// ([`crate::swing::Swing::search_options`]: 1e-4 with a flexible shaft, 1e-6 with the
    /// rigid club; the sensitivities are in the error norm, more loosely). At 0.1 the four
    /// shafts' searches take 1.6–2.1 times as long for optima no higher in sum (M 182.82
    /// against 183.25 m/s, carry scores 888.29 against 888.13 m).
    pub rtol_factor: f64,
    /// The distal scan's swings are solved at this many times the swing's candidate rtol (as
    /// [`CobylaOptions::scan_rtol_factor`]).
    pub scan_rtol_factor: f64,
    /// How far below the deflection limit the search holds the swing (m).
    pub deflection_margin_m: f64,
}

impl Default for SqpOptions {
    fn default() -> Self {
        Self {
            starts: 4,
            start_evaluations: 40,
            tol_fun: 1e-5,
            rtol_factor: 1.0,
            scan_rtol_factor: 100.0,
            deflection_margin_m: 2.5e-4,
        }
    }
}

/// A swing flown with its reading slopes (`None` when it has no value).
pub type FlownWithSlopes<const N: usize> = (Flown<N>, Option<ReadingSlopes>);

/// The SQP search: one SLSQP run from each of `starts` (in parallel), every swing passed to
/// `book` in the runs' start order. Returns the best feasible swing's cost and timings.
pub fn sqp_search<const N: usize>(
    problem: &TimingProblem,
    starts: &[Vec<f64>],
    options: &SqpOptions,
    fly: &(dyn Fn(&[f64]) -> FlownWithSlopes<N> + Sync),
    book: &mut dyn FnMut(Flown<N>),
) -> Option<(f64, Vec<f64>)> {
    use rayon::prelude::*;
    let runs: Vec<Run<N>> =
        starts.par_iter().map(|start| gradient_run(problem, start, options, fly)).collect();
    let mut best: Option<(f64, Vec<f64>)> = None;
    for r in runs {
        r.flown.into_iter().for_each(&mut *book);
        keep_better(&mut best, r.best);
    }
    best
}

/// One SLSQP run from `start` (timings).
fn gradient_run<const N: usize>(
    problem: &TimingProblem,
    start: &[f64],
    options: &SqpOptions,
    fly: &(dyn Fn(&[f64]) -> FlownWithSlopes<N> + Sync),
) -> Run<N> {
    let mut flown = Vec::with_capacity(options.start_evaluations + 1);
    let mut best: Option<(f64, Vec<f64>)> = None;
    let start = problem.timings(&problem.point::<N>(start, None));
    let first = fly(&start);
    let z0 = problem.point(&start, first.0.as_ref().ok());
    let mut pending = Some(first);
    let bounds = problem.bounds();
    let search = GradientSearch {
        bounds: &bounds,
        constraints: problem.constraints(),
        max_evaluations: options.start_evaluations,
        tol_fun: options.tol_fun,
    };
    minimize_sqp(
        &mut |z, c, gradient, jacobian| {
            let timings = problem.timings(z);
            let (outcome, slopes) = match pending.take() {
                Some(first) if same_point(&timings, &start) => first,
                other => {
                    pending = other;
                    fly(&timings)
                }
            };
            let value = problem.assess(z, outcome.as_ref().ok(), c);
            let valued = problem.valued(outcome.as_ref().ok()).is_some();
            problem.assess_gradient(z, slopes.as_ref().filter(|_| valued), gradient, jacobian);
            if let Ok(e) = &outcome {
                keep_better(&mut best, e.cost.is_finite().then_some((e.cost, timings)));
            }
            flown.push(outcome);
            value
        },
        &z0,
        &search,
    );
    if let Some((first, _)) = pending {
        if let Ok(e) = &first {
            keep_better(&mut best, e.cost.is_finite().then_some((e.cost, start)));
        }
        flown.push(first);
    }
    Run { best, flown }
}

/// The settings of the COBYLA search ([`search`]). The defaults are measured on the paper's
/// golfer: from the distal scan's four best swings (the scan solved at a hundred times the
/// candidates' usual rtol), 120 evaluations each with a 20 ms trust region, then 80 from the
/// best with 5 ms, with candidates solved at ten times the usual rtol, find higher optima for
/// every shaft and both goals than the restarted Nelder–Mead with a seventh to a quarter of
/// its swings (see README's *Speed*). Two starts instead of four lose three of the ten
/// optima (rigid 45.33 m/s against Nelder–Mead's 45.70); 100 evaluations per start lose the
/// rigid club's (45.04).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CobylaOptions {
    /// Starting points, the best of the global phase (flown in parallel).
    pub starts: usize,
    /// Evaluations per start.
    pub start_evaluations: usize,
    /// Evaluations of the refinement from the best point of all starts.
    pub refine_evaluations: usize,
    /// The starts' initial trust-region radius along the timings (s).
    pub initial_step_s: f64,
    /// The refinement's initial trust-region radius along the timings (s).
    pub refine_step_s: f64,
    /// The initial trust-region radius along the slacks (degrees, or m for the lateral).
    pub slack_step: f64,
    /// A run stops when a step changes the objective by less than this (m/s or m).
    pub tol_fun: f64,
    /// Candidates are solved at this many times the swing's candidate rtol
    /// ([`crate::swing::Swing::search_options`]): at 10 (rtol 1e-3 with a flexible shaft) a
    /// swing takes half the right-hand sides of 1e-4, and errs up to 9e-3 m/s in speed and
    /// 0.1° in loft on the contract's swings, enough to rank candidates: the optima found are
    /// as high as at 1e-4 (measured both ways), and the best is flown again to the contract.
    pub candidate_rtol_factor: f64,
    /// The distal scan's swings are solved at this many times the swing's candidate rtol: at
    /// 100 (rtol 1e-2 with a flexible shaft) a swing takes 2.7 times less time than at 1e-3,
    /// and the scan picks the same four starts for every shaft and both goals as at 1e-3 (and
    /// 3e-3), so the optima are the same to the bit: the scan only ranks coarse variants.
    pub scan_rtol_factor: f64,
    /// How far below the deflection limit candidates are held (m): three times the largest
    /// deflection error of candidates at rtol 1e-3 on the contract's swings (0.086 mm).
    pub deflection_margin_m: f64,
}

impl Default for CobylaOptions {
    fn default() -> Self {
        Self {
            starts: 4,
            start_evaluations: 120,
            refine_evaluations: 80,
            initial_step_s: 0.02,
            refine_step_s: 0.005,
            slack_step: 0.5,
            tol_fun: 1e-5,
            candidate_rtol_factor: 10.0,
            scan_rtol_factor: 100.0,
            deflection_margin_m: 2.5e-4,
        }
    }
}

/// A swing flown and assessed, or why it could not be.
pub type Flown<const N: usize> = Result<Evaluation<N>, crate::swing::SwingError>;

/// One COBYLA run's outcome: its best feasible swing (cost and timings) and every evaluation
/// in the order it was made.
struct Run<const N: usize> {
    best: Option<(f64, Vec<f64>)>,
    flown: Vec<Flown<N>>,
}

/// The constrained search: one COBYLA run from each of `starts` (in parallel), then one from
/// the best swing found. Every swing is passed to `book` in a fixed order (the runs' in
/// start order, then the refinement's), so nothing it sees depends on the threads. Returns
/// the best feasible swing's cost and timings, `None` if no swing was feasible.
pub fn search<const N: usize>(
    problem: &TimingProblem,
    starts: &[Vec<f64>],
    options: &CobylaOptions,
    fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
    book: &mut dyn FnMut(Flown<N>),
) -> Option<(f64, Vec<f64>)> {
    use rayon::prelude::*;
    let run = |start: &[f64], step: f64, evaluations: usize| {
        constrained_run(problem, start, step, evaluations, options, fly)
    };
    let runs: Vec<Run<N>> = starts
        .par_iter()
        .map(|start| run(start, options.initial_step_s, options.start_evaluations))
        .collect();
    let mut best: Option<(f64, Vec<f64>)> = None;
    for r in runs {
        r.flown.into_iter().for_each(&mut *book);
        keep_better(&mut best, r.best);
    }
    let from = best.as_ref().map(|(_, x)| x.clone()).or_else(|| starts.first().cloned())?;
    let refined = run(&from, options.refine_step_s, options.refine_evaluations);
    refined.flown.into_iter().for_each(&mut *book);
    keep_better(&mut best, refined.best);
    best
}

/// Keeps `candidate` in `best` if its cost is lower (the earlier of equals).
fn keep_better(best: &mut Option<(f64, Vec<f64>)>, candidate: Option<(f64, Vec<f64>)>) {
    if let Some((cost, x)) = candidate
        && best.as_ref().is_none_or(|(b, _)| cost < *b)
    {
        *best = Some((cost, x));
    }
}

/// One COBYLA run from `start` (timings), its trust region starting at `step` (s).
fn constrained_run<const N: usize>(
    problem: &TimingProblem,
    start: &[f64],
    step: f64,
    max_evaluations: usize,
    options: &CobylaOptions,
    fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
) -> Run<N> {
    let mut flown = Vec::with_capacity(max_evaluations + 1);
    let mut best: Option<(f64, Vec<f64>)> = None;
    // The start is flown once: for its slacks, and as COBYLA's first point.
    let start = problem.timings(&problem.point::<N>(start, None));
    let first = fly(&start);
    let z0 = problem.point(&start, first.as_ref().ok());
    let mut pending = Some(first);
    let bounds = problem.bounds();
    let initial_step = problem.initial_step(step, options.slack_step);
    let search = ConstrainedSearch {
        bounds: &bounds,
        initial_step: &initial_step,
        constraints: problem.constraints(),
        max_evaluations,
        tol_fun: options.tol_fun,
    };
    minimize_constrained(
        |z, c| {
            let timings = problem.timings(z);
            let outcome = match pending.take() {
                Some(first) if same_point(&timings, &start) => first,
                other => {
                    pending = other;
                    fly(&timings)
                }
            };
            let value = problem.assess(z, outcome.as_ref().ok(), c);
            if let Ok(e) = &outcome {
                keep_better(&mut best, e.cost.is_finite().then_some((e.cost, timings)));
            }
            flown.push(outcome);
            value
        },
        &z0,
        &search,
    );
    if let Some(first) = pending {
        if let Ok(e) = &first {
            keep_better(&mut best, e.cost.is_finite().then_some((e.cost, start)));
        }
        flown.push(first);
    }
    Run { best, flown }
}
