//! Reference problems with exact solutions, shared by the integrator tests the way diffsol
//! keeps its `test_models`: each right-hand side once, beside its closed-form solution and,
//! for the Rosenbrock–W solver, its Jacobian.
//!
//! They live here, not in the library or in `swing-tests`, because only runtime's own
//! integration tests fly them: `swing-tests` depends on `runtime`, so a dev-dependency back on
//! it would link a second copy of `runtime` whose types do not mix with this one's.

// Each test binary includes this module and flies only some of the problems.
#![allow(dead_code)]

use std::convert::Infallible;

use runtime::integrate::{DenseJacobian, Linearization};

/// The harmonic oscillator x'' = −x as a first-order system (x, v).
pub fn oscillator(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), Infallible> {
    *dy = [y[1], -y[0]];
    Ok(())
}

/// The oscillator's solution from (1, 0) at t = 0: x = cos t, v = −sin t.
pub fn oscillator_exact(t: f64) -> [f64; 2] {
    [t.cos(), -t.sin()]
}

/// The oscillator's Jacobian times `scale` as the Rosenbrock–W matrix W (1 is exact; anything
/// else is a wrong W, which a W-method tolerates).
pub fn oscillator_w(scale: f64) -> impl Linearization<2, Error = Infallible> {
    DenseJacobian::new(move |_t: f64, _y: &[f64; 2], w: &mut [[f64; 2]; 2]| {
        *w = [[0.0, scale], [-scale, 0.0]];
        Ok(())
    })
}

/// Exponential decay y' = −y.
pub fn decay(_t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), Infallible> {
    dy[0] = -y[0];
    Ok(())
}

/// The decay's solution from 1 at t = 0: e^{−t}.
pub fn decay_exact(t: f64) -> f64 {
    (-t).exp()
}

/// Gravitational acceleration of [`projectile`] (m/s²).
pub const G: f64 = 9.81;

/// Height and vertical speed (y, v) of a projectile under gravity alone.
pub fn projectile(_t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), Infallible> {
    *dy = [y[1], -G];
    Ok(())
}

/// The projectile's solution from (0, v0) at t = 0: y = v0 t − G t²/2, v = v0 − G t. Quadratic
/// in t, so third- and higher-order steps and a cubic dense output are exact on it.
pub fn projectile_exact(v0: f64, t: f64) -> [f64; 2] {
    [v0 * t - 0.5 * G * t * t, v0 - G * t]
}

/// The projectile's (constant) Jacobian as W.
pub fn projectile_w() -> impl Linearization<2, Error = Infallible> {
    DenseJacobian::new(|_t: f64, _y: &[f64; 2], w: &mut [[f64; 2]; 2]| {
        *w = [[0.0, 1.0], [0.0, 0.0]];
        Ok::<(), Infallible>(())
    })
}

/// Prothero–Robinson: y' = λ(y − sin t) + cos t, with λ ≪ 0 making every deviation from the
/// solution decay at once: the classic stiff test.
pub fn prothero_robinson(
    lambda: f64,
) -> impl FnMut(f64, &[f64; 1], &mut [f64; 1]) -> Result<(), Infallible> + Copy {
    move |t, y, dy| {
        dy[0] = lambda * (y[0] - t.sin()) + t.cos();
        Ok(())
    }
}

/// Prothero–Robinson's solution from 0 at t = 0, whatever λ: sin t.
pub fn prothero_robinson_exact(t: f64) -> f64 {
    t.sin()
}

/// Prothero–Robinson's Jacobian λ as W.
pub fn prothero_robinson_w(lambda: f64) -> impl Linearization<1, Error = Infallible> {
    DenseJacobian::new(move |_t: f64, _y: &[f64; 1], w: &mut [[f64; 1]; 1]| {
        w[0][0] = lambda;
        Ok(())
    })
}
