//! The largest tip deflection over a step, from the step's dense output.

use generated::Club;

use super::split;
use crate::integrate::Step;

/// Samples per step at which the tip deflection is compared before its maximum is refined: a
/// step spans a small part of the fastest bending mode's period (about a twentieth in the
/// optimised blue swing), so the deflection has at most one interior maximum in it.
const DEFLECTION_SAMPLES: usize = 4;

/// Golden-section iterations refining an interior maximum: each shrinks the bracket by 0.618,
/// so 40 take a two-sample bracket of a millisecond to well under a nanosecond.
const GOLDEN_ITERATIONS: usize = 40;

/// The largest tip deflection over one step, from its dense output: the step's samples, and
/// where the largest is inside the step, the maximum of the interpolant around it found by
/// golden-section search (the deflection is smooth within a step).
pub(super) fn step_max_deflection<S: Club<N>, const N: usize, const M: usize>(
    simulator: &S,
    step: &Step<'_, M>,
) -> f64 {
    let (t0, t1) = (step.t_start(), step.t_end());
    let deflection = |t: f64| simulator.tip_deflection(&split::<N, M>(&step.interpolate(t)).0);
    let at = |k: usize| t0 + (t1 - t0) * k as f64 / DEFLECTION_SAMPLES as f64;
    let samples: [f64; DEFLECTION_SAMPLES + 1] = std::array::from_fn(|k| {
        if k == DEFLECTION_SAMPLES { deflection(t1) } else { deflection(at(k)) }
    });
    let (k, &largest) = samples
        .iter()
        .enumerate()
        .fold((0, &f64::NEG_INFINITY), |best, (k, d)| if *d > *best.1 { (k, d) } else { best });
    if k == 0 || k == DEFLECTION_SAMPLES {
        return largest;
    }
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (at(k - 1), at(k + 1));
    let mut c = b - ratio * (b - a);
    let mut d = a + ratio * (b - a);
    let (mut fc, mut fd) = (deflection(c), deflection(d));
    for _ in 0..GOLDEN_ITERATIONS {
        if fc > fd {
            b = d;
            (d, fd) = (c, fc);
            c = b - ratio * (b - a);
            fc = deflection(c);
        } else {
            a = c;
            (c, fc) = (d, fd);
            d = a + ratio * (b - a);
            fd = deflection(d);
        }
    }
    largest.max(fc).max(fd)
}
