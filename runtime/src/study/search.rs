//! The optimisation of a study's timings: the distal scan, then COBYLA on the constrained
//! problem ([`crate::constrained`]) or Nelder–Mead on the penalised objective, and the best
//! swing flown again to the accuracy a user reads.

use generated::Club;
use model_spec::Model;

use super::{Optimized, Progress, Study, StudyError, check_start};
use crate::constrained::{
    CobylaOptions, Flown, FlownWithSlopes, ReadingSlopes, SqpOptions, TimingProblem, search,
    sqp_search,
};
use crate::integrate::Options;
use crate::metrics::ImpactMetrics;
use crate::objective::Goal;
use crate::optimize::{CostFunction, Minimum, NelderMeadOptions, Optimizer, Parallel, minimize};
use crate::swing::Sensitivities;

/// The feasibility phase's cost of an infeasible swing, above any −M (M is a speed in m/s).
const INFEASIBLE_RANK: f64 = 1e6;

/// Onsets (s) and durations (s) of the arm generator tried by the distal scan
/// ([`Study::optimize`]). A zero duration is the weakest setting, not off: under eq. 1 the
/// activation term (τ_act) outgrows the deactivation term (τ_deact = 2τ_act) after the switch,
/// so the torque still rises to a quarter of Tm, 28 ms later (at s = τ_deact ln 2).
const SCAN_ARM: ([f64; 3], [f64; 4]) = ([0.03, 0.08, 0.12], [0.0, 0.02, 0.05, 0.22]);

/// Onsets (s) and durations (s) of the wrist generator tried by the distal scan. A duration of
/// 5 ms switches the generator off at a fifth of its maximum torque (τ_act = 20 ms; the torque
/// then peaks at a third of it, 18 ms later): the wrist's full 90 N·m on the grip bends a
/// flexible shaft far past the deflection limit (about 80 N on the clubhead against a static
/// stiffness of about 250 N/m at the tip).
const SCAN_WRIST: ([f64; 4], [f64; 5]) = ([0.0, 0.10, 0.15, 0.18], [0.0, 0.005, 0.02, 0.08, 0.2]);

impl<S: Club<N> + Sync, const N: usize, const M: usize> Study<S, N, M> {
    /// Optimises the timings from `start` with `optimizer` (a [`NelderMeadOptions`] is
    /// Nelder–Mead's). Candidates are flown as [`Swing::simulate_candidate`](crate::swing::Swing::simulate_candidate) (COBYLA's more loosely); the best swing is
    /// flown again at the end to the accuracy a user reads, recording its trajectory every
    /// `sample_interval` seconds if one is given.
    ///
    /// **The start.** Both optimisers are local, and the timings' landscape has several optima:
    /// the arm and wrist generators (the distal ones) can add speed, or bend a flexible shaft
    /// past the deflection limit and twist the face (their full torque on the grip bends the
    /// shaft about 0.3 m; timings that suit a rigid club, such as [`DEFAULT_START`](super::DEFAULT_START), whip the
    /// tip 0.35–0.41 m). So before the optimisation proper the **distal scan** flies 240
    /// variants of the start with the arm's and the wrist's timings from a fixed grid (off,
    /// short pulses, late onsets). Every shaft, the rigid club included, starts from the same
    /// candidates, so the comparison between shafts is not a comparison of local optima found
    /// from different places.
    ///
    /// - **COBYLA** ([`crate::constrained`]) runs from the best [`CobylaOptions::starts`]
    ///   candidates (feasible ones by cost, then infeasible ones by deflection) in parallel,
    ///   then refines the best swing of all.
    /// - **Nelder–Mead** starts from the best feasible candidate. If none is feasible, a
    ///   **feasibility phase**, a first Nelder–Mead run (the same settings, no restarts),
    ///   minimises a ranking cost — the largest tip deflection (m) plus 1e6 for an infeasible
    ///   swing, the cost for a feasible one — from the start, and the optimisation proper (cost
    ///   +∞ when infeasible) starts from its best point.
    ///
    /// Both are deterministic like the rest.
    pub fn optimize(
        &self,
        start: &[f64],
        optimizer: impl Into<Optimizer>,
        sample_interval: Option<f64>,
    ) -> Result<Optimized<N>, StudyError> {
        self.optimize_with_progress(start, optimizer, sample_interval, &mut |_| {})
    }

    /// As [`optimize`](Self::optimize), calling `progress` after every objective evaluation
    /// (the callback sees the optimisation; it cannot change it).
    pub fn optimize_with_progress(
        &self,
        start: &[f64],
        optimizer: impl Into<Optimizer>,
        sample_interval: Option<f64>,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Optimized<N>, StudyError> {
        self.optimize_for(self.goal, start, &optimizer.into(), sample_interval, progress)
    }

    /// As [`optimize_with_progress`](Self::optimize_with_progress), for `goal` instead of
    /// the study's.
    pub(crate) fn optimize_for(
        &self,
        goal: Goal,
        start: &[f64],
        optimizer: &Optimizer,
        sample_interval: Option<f64>,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<Optimized<N>, StudyError> {
        check_start(self.swing.muscles().generators().len(), start)?;
        let mut books = Books {
            rhs_evaluations: 0,
            status: Progress { evaluations: 0, best_value: f64::NEG_INFINITY },
            best: Vec::new(),
            progress,
        };
        let found = match optimizer {
            Optimizer::NelderMead(options) => {
                let fly = |x: &[f64]| {
                    self.swing.simulate_candidate(x).map(|swing| self.assess_for(goal, swing))
                };
                self.nelder_mead(start, options, &fly, &mut books)
            }
            Optimizer::Cobyla(options) => {
                let candidates = self.swing.search_options();
                let at = |factor: f64| Options { rtol: candidates.rtol * factor, ..*candidates };
                let (scan, loose) =
                    (at(options.scan_rtol_factor), at(options.candidate_rtol_factor));
                let fly_at = |options: Options| {
                    move |x: &[f64]| {
                        self.swing
                            .simulate_with(x, &options)
                            .map(|swing| self.assess_for(goal, swing))
                    }
                };
                self.cobyla(goal, start, options, &fly_at(scan), &fly_at(loose), &mut books)
            }
            Optimizer::Sqp(options) => {
                self.swing.check_sensitivities()?;
                let candidates = self.swing.search_options();
                let scan =
                    Options { rtol: candidates.rtol * options.scan_rtol_factor, ..*candidates };
                let fly_scan = |x: &[f64]| {
                    self.swing.simulate_with(x, &scan).map(|swing| self.assess_for(goal, swing))
                };
                let sensitive =
                    Options { rtol: candidates.rtol * options.rtol_factor, ..*candidates };
                let fly = |x: &[f64]| match self.swing.simulate_with_sensitivities(x, &sensitive) {
                    Ok(s) => {
                        let slopes = self.slopes(goal, &s);
                        (Ok(self.assess_for(goal, s.swing)), Some(slopes))
                    }
                    Err(e) => (Err(e), None),
                };
                self.sqp(goal, start, options, &fly_scan, &fly, &mut books)
            }
        };
        if !found.cost.is_finite() {
            return Err(StudyError::NoFeasibleSwing { evaluations: books.status.evaluations });
        }
        let Books { rhs_evaluations, status, best, .. } = books;
        // The best candidate flown to the accuracy a user reads, or the next best where that
        // crosses the deflection limit, which candidates solved more loosely may miss.
        let order = std::iter::once(found.timings.clone())
            .chain(best.into_iter().map(|(_, t)| t).filter(|t| *t != found.timings));
        let mut reported = None;
        for timings in order {
            let swing = match sample_interval {
                Some(dt) => self.swing.simulate_recorded(&timings, dt)?,
                None => self.swing.simulate(&timings)?,
            };
            let evaluation = self.assess_for(goal, swing);
            if evaluation.cost.is_finite() {
                reported = Some((timings, evaluation));
                break;
            }
        }
        let Some((timings, best)) = reported else {
            return Err(StudyError::NoFeasibleSwing { evaluations: status.evaluations });
        };
        Ok(Optimized {
            optimizer: *optimizer,
            best,
            timings,
            search_cost: found.cost,
            search_evaluations: found.evaluations,
            nelder_mead: found.nelder_mead,
            feasibility: found.feasibility,
            evaluations: status.evaluations,
            rhs_evaluations,
        })
    }

    /// The distal scan's candidates with the start first, flown and booked; each with its
    /// cost under `rank`.
    fn scanned(
        &self,
        start: &[f64],
        rank: Rank,
        fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        books: &mut Books<'_>,
    ) -> Vec<(f64, Vec<f64>)> {
        let start_cost = Parallel::new(fly, |f| books.book(f, rank)).cost(start);
        let mut ranked = vec![(start_cost, start.to_vec())];
        if let Some(distal) = self.distal {
            let points = distal.candidates(start);
            let costs = Parallel::new(fly, |f| books.book(f, rank)).costs(&points);
            ranked.extend(costs.into_iter().zip(points));
        }
        ranked
    }

    /// Nelder–Mead from the best feasible candidate of the distal scan (or the feasibility
    /// phase's best point).
    fn nelder_mead(
        &self,
        start: &[f64],
        options: &NelderMeadOptions,
        fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        books: &mut Books<'_>,
    ) -> Found {
        let scanned = self.scanned(start, Rank::Cost, fly, books);
        // The start, unless a scanned swing is strictly better (the first of equals).
        let (best_cost, best) = scanned.iter().skip(1).fold(&scanned[0], |best, candidate| {
            if candidate.0 < best.0 { candidate } else { best }
        });
        let feasible_start = best_cost.is_finite().then(|| best.clone());
        let feasibility = feasible_start.is_none().then(|| {
            let phase = NelderMeadOptions { max_restarts: 0, ..*options };
            let ranked = Parallel::new(fly, |f| books.book(f, Rank::Feasibility));
            minimize(ranked, start, &phase)
        });
        let start = match (&feasible_start, &feasibility) {
            (Some(x), _) => &x[..],
            (None, Some(m)) => &m.x[..],
            (None, None) => start,
        };
        let minimum = minimize(Parallel::new(fly, |f| books.book(f, Rank::Cost)), start, options);
        Found {
            timings: minimum.x.clone(),
            cost: minimum.fval,
            evaluations: minimum.evaluations,
            nelder_mead: Some(minimum),
            feasibility,
        }
    }

    /// COBYLA from the distal scan's best candidates, then from the best swing of all.
    fn cobyla(
        &self,
        goal: Goal,
        start: &[f64],
        options: &CobylaOptions,
        scan: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        fly: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        books: &mut Books<'_>,
    ) -> Found {
        let scanned = self.scanned(start, Rank::Feasibility, scan, books);
        let before = books.status.evaluations;
        let starts = best_distinct(scanned, options.starts);
        let problem = TimingProblem::new(
            self.objective,
            goal,
            self.swing.muscles().generators().len(),
            self.swing.max_time(),
            options.deflection_margin_m,
        );
        let best = search(&problem, &starts, options, fly, &mut |f| {
            books.book(f, Rank::Cost);
        });
        let (cost, timings) = best.unwrap_or((f64::INFINITY, start.to_vec()));
        Found {
            timings,
            cost,
            evaluations: books.status.evaluations - before,
            nelder_mead: None,
            feasibility: None,
        }
    }
}

impl<S: Club<N> + Sync, const N: usize, const M: usize> Study<S, N, M> {
    /// SLSQP from the distal scan's best candidates, with the gradients of forward
    /// sensitivities.
    fn sqp(
        &self,
        goal: Goal,
        start: &[f64],
        options: &SqpOptions,
        scan: &(dyn Fn(&[f64]) -> Flown<N> + Sync),
        fly: &(dyn Fn(&[f64]) -> FlownWithSlopes<N> + Sync),
        books: &mut Books<'_>,
    ) -> Found {
        let scanned = self.scanned(start, Rank::Feasibility, scan, books);
        let before = books.status.evaluations;
        let starts = best_distinct(scanned, options.starts);
        let problem = TimingProblem::new(
            self.objective,
            goal,
            self.swing.muscles().generators().len(),
            self.swing.max_time(),
            options.deflection_margin_m,
        );
        let best = sqp_search(&problem, &starts, options, fly, &mut |f| {
            books.book(f, Rank::Cost);
        });
        let (cost, timings) = best.unwrap_or((f64::INFINITY, start.to_vec()));
        Found {
            timings,
            cost,
            evaluations: books.status.evaluations - before,
            nelder_mead: None,
            feasibility: None,
        }
    }

    /// The slopes of what the constrained problem reads, from a swing's sensitivities.
    fn slopes(&self, goal: Goal, s: &Sensitivities<N>) -> ReadingSlopes {
        let address = self.swing.address().face_centre;
        let simulator = self.swing.simulator();
        let head = |q: &[f64; N], u: &[f64; N]| {
            let mut head = generated::ClubheadState::default();
            simulator.clubhead(q, u, &mut head);
            head
        };
        let [speed, attack_deg, path_deg, face_deg, loft_deg, face_offset] =
            s.readout_gradients(|q, u| {
                let m = ImpactMetrics::new(&head(q, u), &address);
                [
                    m.speed,
                    m.attack_angle.to_degrees(),
                    m.path_angle.to_degrees(),
                    m.face_angle.to_degrees(),
                    m.dynamic_loft.to_degrees(),
                    m.face_offset(),
                ]
            });
        let [carry, lateral] = match goal {
            Goal::Clubhead => [Vec::new(), Vec::new()],
            Goal::Carry { .. } => s.readout_gradients(|q, u| {
                self.ball(&head(q, u))
                    .map_or([f64::NAN; 2], |b| [b.flight.carry_m, b.flight.lateral_m])
            }),
        };
        ReadingSlopes {
            speed,
            attack_deg,
            path_deg,
            face_deg,
            loft_deg,
            face_offset,
            max_tip_deflection: s.max_tip_deflection.clone(),
            carry,
            lateral,
        }
    }
}

/// The generators the distal scan retimes: those driving the two joint coordinates nearest
/// the club along its chain to the ground (the arm's pronation and the wrist's uncocking for
/// the paper's golfer), which whip the shaft. Indices into the model's generators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Distal {
    arm: usize,
    wrist: usize,
}

impl Distal {
    /// The distal generators of `model`, or `None` when it has no club or a generator is
    /// missing on one of those two coordinates.
    pub(super) fn of(model: &Model) -> Option<Self> {
        let mut body = model.club.as_ref()?.held_by;
        let mut nearest = Vec::new();
        loop {
            let joint = model.joints.iter().find(|j| j.child == body)?;
            nearest.extend(joint.coordinates.iter().rev());
            if nearest.len() >= 2 {
                break;
            }
            body = joint.parent?;
        }
        let driving = |coordinate: usize| {
            model.torque_generators.iter().position(|g| g.coordinate == coordinate)
        };
        Some(Self { arm: driving(nearest[1])?, wrist: driving(nearest[0])? })
    }

    /// The scan's candidates: the start with the arm's and the wrist's timings replaced by
    /// each pair of [`SCAN_ARM`] and [`SCAN_WRIST`] onsets and durations, 240 in a fixed order.
    fn candidates(self, start: &[f64]) -> Vec<Vec<f64>> {
        let mut points = Vec::new();
        for &arm_on in &SCAN_ARM.0 {
            for &arm_for in &SCAN_ARM.1 {
                for &wrist_on in &SCAN_WRIST.0 {
                    for &wrist_for in &SCAN_WRIST.1 {
                        let mut x = start.to_vec();
                        x[2 * self.arm..2 * self.arm + 2]
                            .copy_from_slice(&[arm_on, arm_on + arm_for]);
                        x[2 * self.wrist..2 * self.wrist + 2]
                            .copy_from_slice(&[wrist_on, wrist_on + wrist_for]);
                        points.push(x);
                    }
                }
            }
        }
        points
    }
}

/// What an optimiser found: the best timings, their cost, the swings the optimisation proper
/// flew, and Nelder–Mead's reports when it ran.
struct Found {
    timings: Vec<f64>,
    cost: f64,
    evaluations: usize,
    nelder_mead: Option<Minimum>,
    feasibility: Option<Minimum>,
}

/// The `count` lowest-ranked candidates with a finite rank, in rank order (the earlier of
/// equals), skipping any within a microsecond in every timing of one already taken; the
/// first candidate alone if none has a finite rank.
fn best_distinct(mut ranked: Vec<(f64, Vec<f64>)>, count: usize) -> Vec<Vec<f64>> {
    let first = ranked[0].1.clone();
    // A stable sort keeps the earlier of equals first.
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut taken: Vec<Vec<f64>> = Vec::with_capacity(count);
    for (rank, x) in ranked {
        if taken.len() == count || !rank.is_finite() {
            break;
        }
        let near = |y: &Vec<f64>| x.iter().zip(y).all(|(a, b)| (a - b).abs() < 1e-6);
        if !taken.iter().any(near) {
            taken.push(x);
        }
    }
    if taken.is_empty() {
        taken.push(first);
    }
    taken
}

/// How the optimisation ranks an evaluated swing (lower is better).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Rank {
    /// The swing's cost (−score, +∞ when infeasible).
    Cost,
    /// The feasibility phase's: the cost of a feasible swing, [`INFEASIBLE_RANK`] plus the
    /// largest tip deflection (m) of an infeasible one.
    Feasibility,
}

/// The bookkeeping of one optimisation: every evaluation the search makes, in its order
/// (the swings themselves may be flown in parallel, see [`Parallel`]).
struct Books<'a> {
    rhs_evaluations: usize,
    status: Progress,
    /// The [`KEPT`] lowest-cost feasible swings so far, cost and timings, lowest first (the
    /// earlier of equals).
    best: Vec<(f64, Vec<f64>)>,
    progress: &'a mut dyn FnMut(&Progress),
}

/// Feasible candidates kept, in case the best crosses the deflection limit when it is flown
/// to the accuracy a user reads.
const KEPT: usize = 8;

impl Books<'_> {
    /// Books one evaluation and returns its cost under `rank`.
    fn book<const N: usize>(&mut self, flown: Flown<N>, rank: Rank) -> f64 {
        let value = match flown {
            Ok(e) => {
                self.rhs_evaluations += e.swing.stats.rhs_evaluations;
                if e.cost.is_finite() {
                    self.status.best_value = self.status.best_value.max(e.score);
                    let at = self.best.partition_point(|(c, _)| *c <= e.cost);
                    if at < KEPT {
                        self.best.insert(at, (e.cost, e.swing.timings.clone()));
                        self.best.truncate(KEPT);
                    }
                }
                match rank {
                    Rank::Cost => e.cost,
                    Rank::Feasibility if e.cost.is_finite() => e.cost,
                    Rank::Feasibility => INFEASIBLE_RANK + e.swing.max_tip_deflection_m,
                }
            }
            Err(_) => f64::INFINITY,
        };
        self.status.evaluations += 1;
        (self.progress)(&self.status);
        value
    }
}
