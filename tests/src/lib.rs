//! Cross-crate checks of the golf-swing simulator: closed forms, an independent hand
//! implementation of the mechanics ([`hand`]) and benchmarks of generated against hand code.

#![warn(missing_docs)]

pub mod alloc;
pub mod hand;
pub mod random;

use std::path::PathBuf;

use generated::Multibody;
use runtime::dynamics::{DynamicsError, StateSpace};

/// One classical fixed-step RK4 step of (q, q̇) with constant generalized forces `tau`: the
/// tests' yardstick integrator, independent of the adaptive one under test.
pub fn rk4_step<S: Multibody<N>, const N: usize>(
    sys: &StateSpace<S>,
    q: &mut [f64; N],
    u: &mut [f64; N],
    tau: &[f64; N],
    h: f64,
) -> Result<(), DynamicsError> {
    rk4_step_with(|q, u| sys.accelerations(q, u, tau), q, u, h)
}

/// One classical fixed-step RK4 step of (q, q̇) with q̈ = `accelerations(q, q̇)`, e.g. with a
/// constraint held by the accelerations.
pub fn rk4_step_with<E, const N: usize>(
    mut accelerations: impl FnMut(&[f64; N], &[f64; N]) -> Result<[f64; N], E>,
    q: &mut [f64; N],
    u: &mut [f64; N],
    h: f64,
) -> Result<(), E> {
    let mut eval = |q: &[f64; N], u: &[f64; N]| accelerations(q, u).map(|a| (*u, a));
    let shift = |x: &[f64; N], d: &[f64; N], s: f64| std::array::from_fn(|i| x[i] + s * d[i]);
    let (k1q, k1u) = eval(q, u)?;
    let (k2q, k2u) = eval(&shift(q, &k1q, h / 2.0), &shift(u, &k1u, h / 2.0))?;
    let (k3q, k3u) = eval(&shift(q, &k2q, h / 2.0), &shift(u, &k2u, h / 2.0))?;
    let (k4q, k4u) = eval(&shift(q, &k3q, h), &shift(u, &k3u, h))?;
    for i in 0..N {
        q[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
        u[i] += h / 6.0 * (k1u[i] + 2.0 * k2u[i] + 2.0 * k3u[i] + k4u[i]);
    }
    Ok(())
}

/// The golfer model of `model-spec/models/golfer.json`.
pub fn golfer_model() -> model_spec::Model {
    load_model("golfer.json")
}

/// The path of a file under `model-spec/models`, e.g. `"shafts/blue.json"`.
pub fn model_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models").join(name)
}

/// The model file `name` under `model-spec/models`; panics with the file's error if invalid.
pub fn load_model(name: &str) -> model_spec::Model {
    model_spec::load_model(&model_path(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Largest absolute value (0 for none).
pub fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Largest entry difference relative to the largest entry of the reference: entries that are
/// zero in the reference (M₁₂ at θ₁ − θ₂ = ±90°) would make an entrywise ratio meaningless.
pub fn rel_err(a: &[f64], reference: &[f64]) -> f64 {
    assert_eq!(a.len(), reference.len());
    max_abs(a.iter().zip(reference).map(|(x, y)| x - y)) / max_abs(reference.iter().copied())
}

/// `x + s·d`.
pub fn along(x: &[f64], s: f64, d: &[f64]) -> Vec<f64> {
    x.iter().zip(d).map(|(a, b)| a + s * b).collect()
}

/// The worst difference between computed values and a reference over many samples, each
/// entry judged against the largest magnitude its row of the reference reached in any sample.
/// One scale for every entry would hide errors in rows whose physics is small (the shaft's
/// twist beside its axial stiffness), and an entrywise relative error means nothing where an
/// entry passes through zero.
#[derive(Debug, Clone)]
pub struct RowDiscrepancy {
    diff: Vec<f64>,
    scale: Vec<f64>,
}

impl RowDiscrepancy {
    /// No samples yet, for `rows` rows.
    pub fn new(rows: usize) -> Self {
        Self { diff: vec![0.0; rows], scale: vec![0.0; rows] }
    }

    /// One entry of row `row`: `value` against `reference`.
    pub fn record(&mut self, row: usize, value: f64, reference: f64) {
        // `f64::max` drops a NaN: a NaN difference is kept, so that it fails the comparison.
        let diff = (value - reference).abs();
        if diff.is_nan() || diff > self.diff[row] {
            self.diff[row] = diff;
        }
        self.scale[row] = self.scale[row].max(reference.abs());
    }

    /// Largest difference relative to its row's scale (infinite for a row whose reference was
    /// always zero but whose values were not; NaN if a value or a reference ever was).
    pub fn worst(&self) -> f64 {
        self.diff.iter().zip(&self.scale).fold(0.0, |worst: f64, (&d, &s)| {
            let r = if d == 0.0 { 0.0 } else { d / s };
            if r.is_nan() || worst.is_nan() { f64::NAN } else { worst.max(r) }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::RowDiscrepancy;

    #[test]
    fn rows_are_judged_by_their_own_scale_and_nan_is_kept() {
        let mut d = RowDiscrepancy::new(2);
        d.record(0, 1e5 + 1.0, 1e5);
        d.record(1, 1.1, 1.0);
        assert!((d.worst() - 0.1).abs() < 1e-12, "{}", d.worst());
        d.record(1, f64::NAN, 1.0);
        d.record(1, 1.0, 1.0);
        assert!(d.worst().is_nan());
        let mut zero = RowDiscrepancy::new(1);
        zero.record(0, 1e-300, 0.0);
        assert_eq!(zero.worst(), f64::INFINITY);
    }
}
