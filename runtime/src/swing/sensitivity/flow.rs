//! The flow of one swing with its sensitivities: the state and S carried through the stages
//! of Dormand–Prince 5(4) or ROS34PW2 together, and the step's error norm over both.

use generated::Club;

use super::super::{Swing, split};
use crate::dynamics::{DynamicsError, MechanicalJacobian};
use crate::integrate::{Cholesky, IntegrateError, Linearization, ROS34PW2, ROS34PW2_GAMMA, Stats};
use crate::integrate::{DOPRI5_A as A, DOPRI5_C as C, DOPRI5_E as E};
use crate::muscle::Timing;

/// The timing change (s) over which a sensitivity's error is weighed like the state's: S's
/// absolute tolerances are the state's divided by it. Without S in the error norm, the steps
/// suit y but not S, which bends sharply after each switch (measured on the rigid club at rtol
/// 1e-9: errors of 3e-4 of the largest slope, 2e-5 at 1e-11).
const SENSITIVITY_SCALE: f64 = 0.01;
/// How much more loosely than y the sensitivities are solved: a gradient a thousandth off
/// steers SQP as well as an exact one. Measured on the paper's golfer with SQP's candidates at
/// rtol 1e-4 (four shafts, both goals): at 1 the blue clubhead search took 10.1 s, at 10
/// 5.9 s (one busy run each); at 100 a further fifth less, but the clubhead optima were
/// 1.7 m/s lower in sum.
pub(super) const SENSITIVITY_LOOSENESS: f64 = 10.0;

/// Sensitivities at a point and where their derivatives go.
type Tangents<'a, const M: usize> = (&'a [[f64; M]], &'a mut [[f64; M]]);

/// One point of the flow: time, state and sensitivities.
#[derive(Clone)]
pub(super) struct Point<const M: usize> {
    pub(super) t: f64,
    pub(super) y: [f64; M],
    pub(super) s: Vec<[f64; M]>,
}

impl<const M: usize> Point<M> {
    /// Becomes a copy of `other` (with as many sensitivities), in place: no allocation.
    pub(super) fn assign(&mut self, other: &Point<M>) {
        self.t = other.t;
        self.y = other.y;
        self.s.copy_from_slice(&other.s);
    }
}

/// The flow of one swing's timings, with its sensitivities.
pub(super) struct Flow<'a, S, const N: usize, const M: usize> {
    pub(super) swing: &'a Swing<S, N, M>,
    pub(super) timings: Vec<Timing>,
    /// The flat timings: a direction whose timing is later than t has S = 0 and Ṡ = 0.
    pub(super) values: &'a [f64],
    /// W of the Rosenbrock–W steps (the swing's method with a flexible shaft), `None` for
    /// Dormand–Prince.
    pub(super) w: Option<MechanicalJacobian<'a, S, N, M>>,
    pub(super) atol: [f64; M],
    pub(super) rtol: f64,
    pub(super) stats: Stats,
    /// The sensitivities' stage derivatives, kept across steps so that a step allocates nothing.
    pub(super) stages: [Vec<[f64; M]>; 7],
}

impl<S: Club<N>, const N: usize, const M: usize> Flow<'_, S, N, M> {
    /// ẏ at (t, y), and when `s` is given, Ṡ into `ds`. `after`: t is a step's start, where
    /// the torques' timing slopes take their limit from later times.
    pub(super) fn derivative(
        &mut self,
        t: f64,
        y: &[f64; M],
        s: Option<Tangents<'_, M>>,
        after: bool,
    ) -> Result<[f64; M], IntegrateError<DynamicsError>> {
        self.stats.rhs_evaluations += 1;
        let (q, u) = split::<N, M>(y);
        let tau = self.swing.torques(&self.timings, t, &u);
        let model = &self.swing.dynamics.model;
        let (mut m, mut f) = ([[0.0; N]; N], [0.0; N]);
        model.dynamics(&q, &u, &tau, &mut m, &mut f);
        let Some(cholesky) = Cholesky::new(m) else {
            let source = DynamicsError::MassMatrixNotPositiveDefinite { q: q.to_vec() };
            return Err(IntegrateError::Rhs { t, y: y.to_vec(), source });
        };
        cholesky.solve(&mut f);
        let mut dy = [0.0; M];
        dy[..N].copy_from_slice(&u);
        dy[N..].copy_from_slice(&f);
        if !dy.iter().all(|v| v.is_finite()) {
            return Err(IntegrateError::NonFinite { t, y: y.to_vec() });
        }
        let Some((s, ds)) = s else { return Ok(dy) };
        let generators = self.swing.muscles.generators();
        for (k, (sk, dsk)) in s.iter().zip(ds.iter_mut()).enumerate() {
            // Before its switch (at it, from earlier times) a timing has changed nothing yet.
            if t < self.values[k] || (t == self.values[k] && !after) {
                *dsk = [0.0; M];
                continue;
            }
            let (dq, du) = split::<N, M>(sk);
            let mut dtau = [0.0; N];
            for (g, (generator, &timing)) in generators.iter().zip(&self.timings).enumerate() {
                let i = generator.coordinate();
                dtau[i] += generator.rate_slope(timing, t, u[i]) * du[i];
                if k / 2 == g {
                    dtau[i] += generator.timing_slopes(timing, t, u[i], after)[k % 2];
                }
            }
            let mut w = [0.0; N];
            model.tangent(&[q, u, tau, f], &[dq, du, dtau], &mut w);
            cholesky.solve(&mut w);
            dsk[..N].copy_from_slice(&du);
            dsk[N..].copy_from_slice(&w);
        }
        Ok(dy)
    }

    /// The scaled RMS norm of a step's error estimates, `ey(i)` of y's component i and
    /// `es(d, i)` of the first `p` directions' (0 when the step did not carry S), each
    /// against its tolerances.
    fn error_norm(
        &self,
        from: &Point<M>,
        to: &Point<M>,
        p: usize,
        ey: impl Fn(usize) -> f64,
        es: impl Fn(usize, usize) -> f64,
    ) -> f64 {
        let scaled = |e: f64, atol: f64, rtol: f64, a: f64, b: f64| {
            (e / (atol + rtol * a.abs().max(b.abs()))).powi(2)
        };
        let mut err: f64 =
            (0..M).map(|i| scaled(ey(i), self.atol[i], self.rtol, from.y[i], to.y[i])).sum();
        let (loose_atol, rtol) =
            (SENSITIVITY_LOOSENESS / SENSITIVITY_SCALE, SENSITIVITY_LOOSENESS * self.rtol);
        for d in 0..p {
            for i in 0..M {
                err += scaled(es(d, i), loose_atol * self.atol[i], rtol, from.s[d][i], to.s[d][i]);
            }
        }
        (err / ((p + 1) * M) as f64).sqrt()
    }

    /// One Dormand–Prince step of length `h` from `from` (whose derivative is `k0`) into `to`,
    /// with the sensitivities if `with_s`; returns the scaled error estimate of y.
    pub(super) fn step(
        &mut self,
        from: &Point<M>,
        k0: &[f64; M],
        h: f64,
        with_s: bool,
        to: &mut Point<M>,
    ) -> Result<f64, IntegrateError<DynamicsError>> {
        let mut ks = std::mem::take(&mut self.stages);
        let result = if self.w.is_some() {
            self.rosenbrock_stages(from, k0, h, with_s, to, &mut ks)
        } else {
            self.stages_into(from, k0, h, with_s, to, &mut ks)
        };
        self.stages = ks;
        result
    }

    /// One ROS34PW2 step (the swing's Rosenbrock–W method) of y and S together: the augmented
    /// system's W is the swing's W on each block, so one factorization of I − γhW serves the
    /// state and every sensitivity, and S is third order like y.
    fn rosenbrock_stages(
        &mut self,
        from: &Point<M>,
        k0: &[f64; M],
        h: f64,
        with_s: bool,
        to: &mut Point<M>,
        ks: &mut [Vec<[f64; M]>; 7],
    ) -> Result<f64, IntegrateError<DynamicsError>> {
        let p = if with_s { from.s.len() } else { 0 };
        let mut w = self.w.take().expect("a Rosenbrock flow has W");
        let factored = w.update(from.t, &from.y).and_then(|()| {
            if w.factor(ROS34PW2_GAMMA * h) {
                Ok(())
            } else {
                Err(DynamicsError::MassMatrixNotPositiveDefinite { q: from.y[..N].to_vec() })
            }
        });
        let result = factored
            .map_err(|source| IntegrateError::Rhs { t: from.t, y: from.y.to_vec(), source })
            .and_then(|()| self.rosenbrock_with(&w, from, k0, h, p, to, ks));
        self.w = Some(w);
        result
    }

    // The stages combine several arrays component by component.
    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    fn rosenbrock_with(
        &mut self,
        w: &MechanicalJacobian<'_, S, N, M>,
        from: &Point<M>,
        k0: &[f64; M],
        h: f64,
        p: usize,
        to: &mut Point<M>,
        ks: &mut [Vec<[f64; M]>; 7],
    ) -> Result<f64, IntegrateError<DynamicsError>> {
        let tab = &ROS34PW2;
        let gamma_h = ROS34PW2_GAMMA * h;
        // The stages' u (state) and their sensitivities' (in ks[3 + i]); ks[0] holds the
        // stage's derivative of S, solved at once.
        let mut u = [[0.0; M]; 4];
        let mut f = *k0;
        let (derivs, stages) = ks.split_at_mut(3);
        for stage in 0..4 {
            let slot = 0;
            if stage > 0 {
                let y: [f64; M] = std::array::from_fn(|i| {
                    from.y[i] + (0..stage).map(|j| tab.a[stage][j] * u[j][i]).sum::<f64>()
                });
                for d in 0..p {
                    for i in 0..M {
                        to.s[d][i] = from.s[d][i]
                            + (0..stage).map(|j| tab.a[stage][j] * stages[j][d][i]).sum::<f64>();
                    }
                }
                let t = if tab.nodes[stage] == 1.0 {
                    from.t + h
                } else {
                    from.t + tab.nodes[stage] * h
                };
                let sens = (p > 0).then(|| (&to.s[..], &mut derivs[slot][..]));
                f = self.derivative(t, &y, sens, false)?;
            } else if p > 0 {
                self.derivative(from.t, &from.y, Some((&from.s, &mut derivs[0])), true)?;
            }
            let mut x: [f64; M] = std::array::from_fn(|i| {
                let coupling: f64 = (0..stage).map(|j| tab.c[stage][j] * u[j][i]).sum();
                gamma_h * (f[i] + coupling / h)
            });
            w.solve(&mut x);
            u[stage] = x;
            for d in 0..p {
                let mut x: [f64; M] = std::array::from_fn(|i| {
                    let coupling: f64 = (0..stage).map(|j| tab.c[stage][j] * stages[j][d][i]).sum();
                    gamma_h * (derivs[slot][d][i] + coupling / h)
                });
                w.solve(&mut x);
                stages[stage][d] = x;
            }
        }
        to.t = from.t + h;
        to.y = std::array::from_fn(|i| from.y[i] + (0..4).map(|j| tab.m[j] * u[j][i]).sum::<f64>());
        for d in 0..p {
            for i in 0..M {
                to.s[d][i] = from.s[d][i] + (0..4).map(|j| tab.m[j] * stages[j][d][i]).sum::<f64>();
            }
        }
        if !to.y.iter().all(|v| v.is_finite()) {
            return Err(IntegrateError::NonFinite { t: to.t, y: to.y.to_vec() });
        }
        let err = self.error_norm(
            from,
            to,
            p,
            |i| (0..4).map(|j| tab.e[j] * u[j][i]).sum(),
            |d, i| (0..4).map(|j| tab.e[j] * stages[j][d][i]).sum(),
        );
        Ok(err)
    }

    // The stages combine several arrays component by component.
    #[allow(clippy::needless_range_loop)]
    fn stages_into(
        &mut self,
        from: &Point<M>,
        k0: &[f64; M],
        h: f64,
        with_s: bool,
        to: &mut Point<M>,
        ks: &mut [Vec<[f64; M]>; 7],
    ) -> Result<f64, IntegrateError<DynamicsError>> {
        let p = if with_s { from.s.len() } else { 0 };
        let mut k = [[0.0; M]; 7];
        k[0] = *k0;
        if with_s {
            self.derivative(from.t, &from.y, Some((&from.s, &mut ks[0])), true)?;
        }
        for (stage, row) in A.iter().enumerate() {
            let t = if stage == 5 { from.t + h } else { from.t + C[stage] * h };
            for i in 0..M {
                to.y[i] = from.y[i] + h * row.iter().zip(&k).map(|(a, kj)| a * kj[i]).sum::<f64>();
            }
            for d in 0..p {
                for i in 0..M {
                    to.s[d][i] = from.s[d][i]
                        + h * row.iter().zip(ks.iter()).map(|(a, kj)| a * kj[d][i]).sum::<f64>();
                }
            }
            let sens = with_s.then(|| (&to.s[..], &mut ks[stage + 1][..]));
            k[stage + 1] = self.derivative(t, &to.y, sens, false)?;
        }
        to.t = from.t + h;
        Ok(self.error_norm(
            from,
            to,
            p,
            |i| h * E.iter().zip(&k).map(|(e, kj)| e * kj[i]).sum::<f64>(),
            |d, i| h * E.iter().zip(ks.iter()).map(|(e, kj)| e * kj[d][i]).sum::<f64>(),
        ))
    }
}
