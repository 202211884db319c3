//! Recording a trajectory through the solver's observer.

use super::Step;

/// Collects (t, y) pairs: at the end of every accepted step, at requested times, or every
/// interval from t = 0 (both interpolated on the dense output, so the record does not depend on
/// where the steps fell).
///
/// Feed it from an observer: `solver.observer(|step| { recorder.record(step); ControlFlow::Continue(()) })`.
#[derive(Debug, Clone, Default)]
pub struct Recorder<const N: usize> {
    when: When,
    /// Index of the first requested time not yet passed.
    next: usize,
    times: Vec<f64>,
    states: Vec<[f64; N]>,
}

/// Which times a [`Recorder`] keeps.
#[derive(Debug, Clone, Default)]
enum When {
    /// The end of every accepted step.
    #[default]
    EveryStep,
    /// These times, ascending.
    Times(Vec<f64>),
    /// i · interval for i = 0, 1, …: generated as the integration reaches them, so that a
    /// generous time limit costs nothing, and from the index, so that rounding does not
    /// accumulate.
    Every(f64),
}

impl<const N: usize> Recorder<N> {
    /// Records the initial point and the end of every accepted step.
    pub fn every_step() -> Self {
        Self::default()
    }

    /// Records the state at each of `times` that the integration reaches (sorted here; times
    /// before the start are skipped).
    pub fn at_times(times: &[f64]) -> Self {
        let mut requested = times.to_vec();
        requested.sort_by(f64::total_cmp);
        Self { when: When::Times(requested), ..Self::default() }
    }

    /// Records the state at 0, `interval`, 2·`interval`, … as far as the integration reaches
    /// (times before the start are skipped).
    ///
    /// # Panics
    /// If `interval` is not positive and finite (the grid would never pass a step's end): a
    /// programming error, since callers validate what users give (see
    /// [`crate::swing::Swing::simulate_recorded`]).
    pub fn every(interval: f64) -> Self {
        assert!(interval > 0.0 && interval.is_finite(), "sample interval {interval:?}");
        Self { when: When::Every(interval), ..Self::default() }
    }

    /// Takes what it needs from one step.
    pub fn record(&mut self, step: &Step<'_, N>) {
        loop {
            let t = match &self.when {
                When::EveryStep => {
                    self.times.push(step.t_end());
                    self.states.push(*step.y_end());
                    return;
                }
                When::Times(times) => match times.get(self.next) {
                    Some(&t) => t,
                    None => return,
                },
                When::Every(interval) => self.next as f64 * interval,
            };
            if t > step.t_end() {
                return;
            }
            if t >= step.t_start() {
                self.times.push(t);
                self.states.push(step.interpolate(t));
            }
            self.next += 1;
        }
    }

    /// Recorded times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Recorded states, one per time.
    pub fn states(&self) -> &[[f64; N]] {
        &self.states
    }
}
