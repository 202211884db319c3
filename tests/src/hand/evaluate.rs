//! The hand model's dynamics as owned nalgebra values, and its free motion stepped by RK4, for
//! checks that compare whole matrices and trajectories.

use nalgebra::{DMatrix, DVector};

use super::HandModel;
use crate::along;

/// The mass matrix M(q).
pub fn mass_matrix(hand: &mut HandModel, q: &[f64]) -> DMatrix<f64> {
    let n = hand.dof();
    let mut m = DMatrix::zeros(n, n);
    hand.mass_matrix(q, &mut m);
    m
}

/// The generalized forces f(q, q̇, τ) of `M q̈ = f`.
pub fn forces(hand: &mut HandModel, q: &[f64], qd: &[f64], tau: &[f64]) -> DVector<f64> {
    let mut f = DVector::zeros(hand.dof());
    hand.forces(q, qd, tau, &mut f);
    f
}

/// The accelerations q̈ = M⁻¹ f, by Cholesky.
pub fn accelerations(hand: &mut HandModel, q: &[f64], qd: &[f64], tau: &[f64]) -> DVector<f64> {
    let m = mass_matrix(hand, q);
    let f = forces(hand, q, qd, tau);
    m.cholesky().expect("M must be positive definite").solve(&f)
}

/// One classical RK4 step of (q, q̇) with M q̈ = f and zero torques.
pub fn free_rk4_step(hand: &mut HandModel, q: &mut [f64], qd: &mut [f64], dt: f64) {
    let n = q.len();
    let tau = vec![0.0; n];
    let k1v = accelerations(hand, q, qd, &tau);
    let k1q = qd.to_vec();
    let q2 = along(q, 0.5 * dt, &k1q);
    let v2 = along(qd, 0.5 * dt, k1v.as_slice());
    let k2v = accelerations(hand, &q2, &v2, &tau);
    let q3 = along(q, 0.5 * dt, &v2);
    let v3 = along(qd, 0.5 * dt, k2v.as_slice());
    let k3v = accelerations(hand, &q3, &v3, &tau);
    let q4 = along(q, dt, &v3);
    let v4 = along(qd, dt, k3v.as_slice());
    let k4v = accelerations(hand, &q4, &v4, &tau);
    for i in 0..n {
        q[i] += dt / 6.0 * (k1q[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
        qd[i] += dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
    }
}
