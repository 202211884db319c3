//! The state-space form of the emitted equations: y = (q, q̇), ẏ = (q̇, M⁻¹ f), with M
//! factored numerically by Cholesky at every evaluation (never inverted symbolically).

use generated::Multibody;

use crate::integrate::{Cholesky, Linearization, Lu};

/// Why accelerations could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// Cholesky failed: M(q) is not positive definite here (a singular pose or NaN state).
    #[error("mass matrix is not positive definite at q = {q:?}")]
    MassMatrixNotPositiveDefinite {
        /// The coordinates where it failed.
        q: Vec<f64>,
    },
    /// M or f evaluated to NaN or infinity (the state has diverged).
    #[error("equations of motion are not finite at q = {q:?}, q̇ = {u:?}")]
    NotFinite {
        /// Coordinates.
        q: Vec<f64>,
        /// Rates.
        u: Vec<f64>,
    },
}

/// Scratch-free evaluation of q̈ for one model: everything lives on the stack.
#[derive(Debug, Clone, Copy, Default)]
pub struct StateSpace<S> {
    /// The emitted simulator.
    pub model: S,
}

impl<S> StateSpace<S> {
    /// Wraps a simulator.
    pub fn new(model: S) -> Self {
        StateSpace { model }
    }

    /// q̈ from M(q) q̈ = f(q, q̇, τ).
    pub fn accelerations<const N: usize>(
        &self,
        q: &[f64; N],
        u: &[f64; N],
        tau: &[f64; N],
    ) -> Result<[f64; N], DynamicsError>
    where
        S: Multibody<N>,
    {
        self.accelerations_driven(q, u, tau, &[])
    }

    /// q̈ with the accelerations of some coordinates prescribed (driven joints, `(index, q̈)`):
    /// their rows become q̈_d = a_d and the others solve M_ff q̈_f = f_f − M_fd a_d. The
    /// driven coordinates' generalized forces are whatever the drive supplies.
    pub fn accelerations_driven<const N: usize>(
        &self,
        q: &[f64; N],
        u: &[f64; N],
        tau: &[f64; N],
        driven: &[(usize, f64)],
    ) -> Result<[f64; N], DynamicsError>
    where
        S: Multibody<N>,
    {
        let mut m = [[0.0; N]; N];
        let mut f = [0.0; N];
        self.model.dynamics(q, u, tau, &mut m, &mut f);
        for &(d, a) in driven {
            for r in 0..N {
                f[r] -= m[r][d] * a;
                m[r][d] = 0.0;
                m[d][r] = 0.0;
            }
        }
        for &(d, a) in driven {
            m[d][d] = 1.0;
            f[d] = a;
        }
        solve(m, f, q, u)
    }

    /// ẏ for the state y = (q, q̇) split in its two halves.
    pub fn derivative<const N: usize>(
        &self,
        q: &[f64; N],
        u: &[f64; N],
        tau: &[f64; N],
        dq: &mut [f64; N],
        du: &mut [f64; N],
    ) -> Result<(), DynamicsError>
    where
        S: Multibody<N>,
    {
        *dq = *u;
        *du = self.accelerations(q, u, tau)?;
        Ok(())
    }
}

/// The shaft's axial stretch condensed quasi-statically: its coordinate s is not integrated but
/// solved at every evaluation from the axial row of the equations of motion with s̈ = ṡ = 0,
///
/// ```text
/// f_s(q, q̇, τ) − Σ_j M_sj(q) q̈_j = 0,    M_yy q̈_y = f_y  (the other rows, s̈ = 0),
/// ```
///
/// so the stretch under the swing's centrifugal and inertial load, and the foreshortening it
/// carries, stay in the model while its 900 Hz mode, which bounds an explicit step, leaves it.
/// One Newton step from s = 0 with the elastic stiffness K_ss: the residual's other
/// s-dependence (centrifugal and geometric) is (Ω/ω_axial)² ≈ 1e-4 of K_ss, so the step lands
/// within 1e-4 of the stretch (a few nanometres), and q̈ is evaluated at it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiStaticStretch {
    /// Index of the stretch coordinate.
    pub index: usize,
    /// Its axial stiffness K_ss = −∂f_s/∂s (N/m).
    pub stiffness: f64,
}

impl QuasiStaticStretch {
    /// The stretch and q̈ at (q, q̇) with q_s and q̇_s replaced by the quasi-static stretch and
    /// zero; q̈_s is 0.
    pub fn accelerations<S: Multibody<N>, const N: usize>(
        &self,
        model: &S,
        q: &[f64; N],
        u: &[f64; N],
        tau: &[f64; N],
    ) -> Result<(f64, [f64; N]), DynamicsError> {
        let s = self.index;
        let (mut q, mut u) = (*q, *u);
        u[s] = 0.0;
        q[s] = 0.0;
        let (residual, _) = self.balance(model, &q, &u, tau)?;
        q[s] = residual / self.stiffness;
        let (_, qdd) = self.balance(model, &q, &u, tau)?;
        Ok((q[s], qdd))
    }

    /// The axial row's residual f_s − Σ M_sj q̈_j and q̈ with s̈ = 0, at q.
    fn balance<S: Multibody<N>, const N: usize>(
        &self,
        model: &S,
        q: &[f64; N],
        u: &[f64; N],
        tau: &[f64; N],
    ) -> Result<(f64, [f64; N]), DynamicsError> {
        let s = self.index;
        let mut m = [[0.0; N]; N];
        let mut f = [0.0; N];
        model.dynamics(q, u, tau, &mut m, &mut f);
        let (row, f_s) = (m[s], f[s]);
        for m_r in &mut m {
            m_r[s] = 0.0;
        }
        m[s] = [0.0; N];
        m[s][s] = 1.0;
        f[s] = 0.0;
        let qdd = solve(m, f, q, u)?;
        let residual = f_s - row.iter().zip(&qdd).map(|(a, b)| a * b).sum::<f64>();
        Ok((residual, qdd))
    }
}

/// q̈ from M q̈ = f by Cholesky, with the failures told apart.
fn solve<const N: usize>(
    m: [[f64; N]; N],
    mut f: [f64; N],
    q: &[f64; N],
    u: &[f64; N],
) -> Result<[f64; N], DynamicsError> {
    let not_finite = || DynamicsError::NotFinite { q: q.to_vec(), u: u.to_vec() };
    // The factorization reads M's lower triangle, where a NaN or an infinity reaches a pivot
    // and fails it, and a non-finite f reaches q̈: so finiteness is checked only on the
    // way out (10 values, not 110), and a failed pivot is told apart on the cold path.
    let Some(cholesky) = Cholesky::new(m) else {
        return Err(if all_finite(&m) && all_finite(std::slice::from_ref(&f)) {
            DynamicsError::MassMatrixNotPositiveDefinite { q: q.to_vec() }
        } else {
            not_finite()
        });
    };
    cholesky.solve(&mut f);
    if !all_finite(std::slice::from_ref(&f)) {
        return Err(not_finite());
    }
    Ok(f)
}

/// The linear stiffness and damping of the equations of motion about a state:
/// K = −∂f/∂q and D = −∂f/∂q̇ at fixed generalized torques, by central differences of the
/// emitted `forces`. For a flexible shaft K holds the elastic stiffness (constant: the strain
/// energy is quadratic in the shaft coordinates) plus gravity's and the joints' much smaller
/// terms, and D the structural damping: together with M they are the stiff part of the
/// Jacobian that a Rosenbrock–W step needs ([`MechanicalJacobian`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Stiffness<const N: usize> {
    /// K (row-major).
    pub k: [[f64; N]; N],
    /// D (row-major).
    pub d: [[f64; N]; N],
}

impl<const N: usize> Stiffness<N> {
    /// K and D at (q, q̇) with zero generalized torques. The difference step is 1e-7 of each
    /// coordinate's size (at least 1e-7): f is smooth, so central differences are accurate to
    /// about 1e-9 relative, far more than a W-matrix needs.
    pub fn at<S: Multibody<N>>(model: &S, q: &[f64; N], u: &[f64; N]) -> Self {
        let tau = [0.0; N];
        let mut k = [[0.0; N]; N];
        let mut d = [[0.0; N]; N];
        let column = |x: &[f64; N], j: usize, eval: &mut dyn FnMut(&[f64; N], &mut [f64; N])| {
            let h = 1e-7 * x[j].abs().max(1.0);
            let (mut plus, mut minus) = (*x, *x);
            plus[j] += h;
            minus[j] -= h;
            let (mut f_plus, mut f_minus) = ([0.0; N], [0.0; N]);
            eval(&plus, &mut f_plus);
            eval(&minus, &mut f_minus);
            std::array::from_fn::<f64, N, _>(|i| -(f_plus[i] - f_minus[i]) / (2.0 * h))
        };
        for j in 0..N {
            let kj = column(q, j, &mut |q, f| model.forces(q, u, &tau, f));
            let dj = column(u, j, &mut |u, f| model.forces(q, u, &tau, f));
            for i in 0..N {
                k[i][j] = kj[i];
                d[i][j] = dj[i];
            }
        }
        Self { k, d }
    }
}

/// The Rosenbrock–W matrix of y = (q, q̇), ẏ = (q̇, M⁻¹f): W = [[0, I], [−M⁻¹K, −M⁻¹D]] with
/// M(q) evaluated at each step's start and K, D fixed ([`Stiffness`]). W leaves out ∂M⁻¹/∂q·f
/// and the velocity-dependent inertial terms, which are not stiff; a W-method keeps its order
/// with any W.
///
/// The 2N × 2N system (I − γhW)(x, v) = (r₁, r₂) reduces to one N × N solve:
/// (M + γhD + γ²h²K) v = M r₂ − γhK r₁, then x = r₁ + γh v.
pub struct MechanicalJacobian<'a, S, const N: usize, const M: usize> {
    model: &'a S,
    stiffness: &'a Stiffness<N>,
    mass: [[f64; N]; N],
    gamma_h: f64,
    lu: Option<Lu<N>>,
}

impl<'a, S: Multibody<N>, const N: usize, const M: usize> MechanicalJacobian<'a, S, N, M> {
    /// W for `model` with `stiffness`; the state y = (q, q̇) has M = 2N entries.
    pub fn new(model: &'a S, stiffness: &'a Stiffness<N>) -> Self {
        const { assert!(M == 2 * N, "the state holds q and q̇: M must be 2N") };
        Self { model, stiffness, mass: [[0.0; N]; N], gamma_h: 0.0, lu: None }
    }
}

impl<S: Multibody<N>, const N: usize, const M: usize> Linearization<M>
    for MechanicalJacobian<'_, S, N, M>
{
    type Error = DynamicsError;

    fn update(&mut self, _t: f64, y: &[f64; M]) -> Result<(), DynamicsError> {
        let q: [f64; N] = std::array::from_fn(|i| y[i]);
        self.model.mass_matrix(&q, &mut self.mass);
        if all_finite(&self.mass) {
            Ok(())
        } else {
            Err(DynamicsError::NotFinite { q: q.to_vec(), u: y[N..].to_vec() })
        }
    }

    fn factor(&mut self, gamma_h: f64) -> bool {
        let Stiffness { k, d } = self.stiffness;
        let a = std::array::from_fn(|r| {
            std::array::from_fn(|c| self.mass[r][c] + gamma_h * (d[r][c] + gamma_h * k[r][c]))
        });
        self.gamma_h = gamma_h;
        self.lu = Lu::new(a);
        self.lu.is_some()
    }

    /// W (x, v) = (v, −M⁻¹(K x + D v)); NaN where M cannot be factored, so that the step is
    /// refused as non-finite.
    fn apply(&self, x: &[f64; M], out: &mut [f64; M]) {
        let Stiffness { k, d } = self.stiffness;
        let mut load: [f64; N] = std::array::from_fn(|r| {
            -(0..N).map(|c| k[r][c] * x[c] + d[r][c] * x[N + c]).sum::<f64>()
        });
        match Cholesky::new(self.mass) {
            Some(cholesky) => cholesky.solve(&mut load),
            None => load = [f64::NAN; N],
        }
        out[..N].copy_from_slice(&x[N..]);
        out[N..].copy_from_slice(&load);
    }

    fn solve(&self, x: &mut [f64; M]) {
        let Some(lu) = &self.lu else { return };
        let gh = self.gamma_h;
        let k = &self.stiffness.k;
        let mut v: [f64; N] = std::array::from_fn(|r| {
            (0..N).map(|c| self.mass[r][c] * x[N + c] - gh * k[r][c] * x[c]).sum()
        });
        lu.solve(&mut v);
        for (xi, vi) in x[..N].iter_mut().zip(&v) {
            *xi += gh * vi;
        }
        x[N..].copy_from_slice(&v);
    }
}

/// Whether no entry is NaN or infinite. x · 0 is NaN exactly for those, so summing it down each
/// column decides with N independent, branch-free chains, several times cheaper on the hot path
/// than testing the entries one by one.
fn all_finite<const N: usize>(rows: &[[f64; N]]) -> bool {
    let mut sums = [0.0; N];
    for row in rows {
        for (sum, x) in sums.iter_mut().zip(row) {
            *sum += x * 0.0;
        }
    }
    !sums.iter().any(|s| s.is_nan())
}

#[cfg(test)]
mod tests {
    use super::{DynamicsError, QuasiStaticStretch, StateSpace, Stiffness};
    use generated::Multibody;
    use generated::models::golfer_blue;

    #[test]
    fn the_quasi_static_stretch_balances_the_axial_row() {
        // Mid-downswing: the joints turning at 10–25 rad/s load the shaft along its axis.
        let model = golfer_blue::Simulator;
        let mut q = [0.0; 10];
        let mut u = [0.0; 10];
        q[..4].copy_from_slice(&[0.3, 1.2, 0.2, -1.0]);
        u[..4].copy_from_slice(&[10.0, 15.0, 5.0, -25.0]);
        let tau = [50.0, 30.0, 10.0, -5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let s = 4;
        assert!(model.coordinates()[s].starts_with("shaft_stretch"));
        let k = Stiffness::at(&model, &q, &u).k[s][s];
        let condensed = QuasiStaticStretch { index: s, stiffness: k };
        let (stretch, qdd) = condensed.accelerations(&model, &q, &u, &tau).unwrap();
        let (load, _) = condensed.balance(&model, &q, &u, &tau).unwrap();
        q[s] = stretch;
        let (residual, again) = condensed.balance(&model, &q, &u, &tau).unwrap();
        // Pulled outward, by the load over the axial stiffness, and balanced to 1e-4 of it.
        assert!(stretch > 0.0 && load > 0.0, "stretch {stretch:e} m under {load} N");
        assert!(residual.abs() < 1e-4 * load, "residual {residual:e} N of {load} N");
        assert_eq!(qdd[s], 0.0);
        assert_eq!(qdd, again);
    }

    /// Two coordinates with M = [[2, m01], [m01, m11]] and f = (f0, 1), from q = (m01, m11)
    /// and u = (f0, ·): every entry can be made NaN, infinite or indefinite from outside.
    struct Toy;

    impl Multibody<2> for Toy {
        fn coordinates(&self) -> [&'static str; 2] {
            ["a", "b"]
        }
        fn mass_matrix(&self, q: &[f64; 2], m: &mut [[f64; 2]; 2]) {
            *m = [[2.0, q[0]], [q[0], q[1]]];
        }
        fn forces(&self, _q: &[f64; 2], u: &[f64; 2], _tau: &[f64; 2], f: &mut [f64; 2]) {
            *f = [u[0], 1.0];
        }
        fn energy(&self, _q: &[f64; 2], _u: &[f64; 2]) -> f64 {
            0.0
        }
    }

    fn qdd(q: [f64; 2], f0: f64) -> Result<[f64; 2], DynamicsError> {
        StateSpace::new(Toy).accelerations(&q, &[f0, 0.0], &[0.0; 2])
    }

    #[test]
    fn accelerations_solve_m_and_tell_the_failures_apart() {
        // M = [[2, 1], [1, 3]], f = (3, 1): q̈ = (8/5, −1/5).
        let a = qdd([1.0, 3.0], 3.0).unwrap();
        assert!((a[0] - 1.6).abs() < 1e-15 && (a[1] + 0.2).abs() < 1e-15, "{a:?}");
        // Indefinite but finite: not positive definite.
        assert!(matches!(
            qdd([2.0, 1.0], 3.0),
            Err(DynamicsError::MassMatrixNotPositiveDefinite { .. })
        ));
        // NaN or an infinity in M (off the diagonal or on it), or in f: not finite.
        for (q, f0) in [
            ([f64::NAN, 3.0], 3.0),
            ([f64::INFINITY, 3.0], 3.0),
            ([1.0, f64::NAN], 3.0),
            ([1.0, f64::INFINITY], 3.0),
            ([1.0, 3.0], f64::NAN),
            ([1.0, 3.0], f64::NEG_INFINITY),
        ] {
            assert!(
                matches!(qdd(q, f0), Err(DynamicsError::NotFinite { .. })),
                "q = {q:?}, f0 = {f0}: {:?}",
                qdd(q, f0)
            );
        }
    }
}
