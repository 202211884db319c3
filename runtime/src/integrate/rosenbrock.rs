//! The Rosenbrock–W method ROS34PW2 (Rang & Angermann 2005, "New Rosenbrock W-methods of
//! order 3 for partial differential algebraic equations of index 1", BIT 45: 4 stages, order 3
//! with an embedded order-2 solution, L-stable, stiffly accurate), and the linearization W
//! that it and the additive method ([`super::additive`]) solve with.
//!
//! Each stage solves a linear system with I − γhW, where W approximates ∂F/∂y. It is a
//! W-method: the order conditions hold for *any* W, so W may be stale or leave out the
//! non-stiff part of the Jacobian and the result is still third order; how well W captures the
//! stiff part decides only stability. That is what lets a mechanical system use the elastic
//! stiffness and the mass matrix for W ([`crate::dynamics::MechanicalJacobian`]) instead of a
//! full Jacobian of M⁻¹f.
//!
//! The stages are computed in the transformed variables uᵢ = Σⱼ γᵢⱼ kⱼ (Hairer & Wanner,
//! *Solving Ordinary Differential Equations II*, IV.7), which need no products with W:
//!
//! ```text
//! (I − γhW) uᵢ = γh [F(t + αᵢh, y + Σⱼ aᵢⱼ uⱼ) + Σⱼ (cᵢⱼ/h) uⱼ],   y₁ = y + Σ mᵢ uᵢ,
//! ```
//!
//! with A = αΓ⁻¹, C = diag(1/γ) − Γ⁻¹, m = bΓ⁻¹ computed here from the published α, Γ, b.
//! Time enters only through the stage times: the W of the autonomized system has a zero time
//! column, which a W-method allows, so there is no ∂F/∂t term. The continuous extension is the
//! cubic Hermite interpolant, with F at the step's end evaluated for it (and reused as the
//! next step's first stage): four right-hand-side evaluations per step.

use super::control::{Halt, Span, all_finite, evaluate_end};
use super::lu::Lu;
use super::stiff::{Scheme, fixed_step};
use super::{FixedStep, IntegrateError};

/// An approximation W of the Jacobian ∂F/∂y of y' = F(t, y), and solves with I − γhW.
pub trait Linearization<const N: usize> {
    /// Why W could not be formed (the right-hand side's error type).
    type Error;

    /// Called at the start of every step, at (t, y): refresh W here, or keep it.
    fn update(&mut self, t: f64, y: &[f64; N]) -> Result<(), Self::Error>;

    /// Factors I − γh·W for the next solves; false when it is singular (the step is then
    /// retried shorter).
    fn factor(&mut self, gamma_h: f64) -> bool;

    /// x ← (I − γhW)⁻¹ x with the last factorization.
    fn solve(&self, x: &mut [f64; N]);

    /// out ← W x, with W as last updated: the stiff part an additive method treats implicitly.
    fn apply(&self, x: &[f64; N], out: &mut [f64; N]);
}

/// A dense W from a function that fills the N × N Jacobian (row-major) at (t, y), factored by
/// LU. Exact Jacobians give the method its full stability; any approximation keeps its order.
pub struct DenseJacobian<const N: usize, J> {
    jacobian: J,
    w: [[f64; N]; N],
    lu: Option<Lu<N>>,
}

impl<const N: usize, J> DenseJacobian<N, J> {
    /// W from `jacobian(t, y, w)`, re-evaluated at every step.
    pub fn new(jacobian: J) -> Self {
        Self { jacobian, w: [[0.0; N]; N], lu: None }
    }
}

impl<const N: usize, E, J> Linearization<N> for DenseJacobian<N, J>
where
    J: FnMut(f64, &[f64; N], &mut [[f64; N]; N]) -> Result<(), E>,
{
    type Error = E;

    fn update(&mut self, t: f64, y: &[f64; N]) -> Result<(), E> {
        (self.jacobian)(t, y, &mut self.w)
    }

    fn factor(&mut self, gamma_h: f64) -> bool {
        let a = std::array::from_fn(|r| {
            std::array::from_fn(|c| f64::from(u8::from(r == c)) - gamma_h * self.w[r][c])
        });
        self.lu = Lu::new(a);
        self.lu.is_some()
    }

    fn solve(&self, x: &mut [f64; N]) {
        if let Some(lu) = &self.lu {
            lu.solve(x);
        }
    }

    fn apply(&self, x: &[f64; N], out: &mut [f64; N]) {
        *out = std::array::from_fn(|r| super::lu::dot(&self.w[r], x));
    }
}

/// The diagonal γ of Γ.
pub(crate) const GAMMA: f64 = 4.358_665_215_084_59e-1;

/// Γ of ROS34PW2, lower triangular (Rang & Angermann 2005, Table 4.1).
const GAMMA_MATRIX: [[f64; 4]; 4] = [
    [GAMMA, 0.0, 0.0, 0.0],
    [-8.717_330_430_169_18e-1, GAMMA, 0.0, 0.0],
    [-9.033_805_701_304_408e-1, 5.418_067_238_809_533e-2, GAMMA, 0.0],
    [2.421_238_070_609_535e-1, -1.223_250_583_904_515, 5.452_602_553_351_021e-1, GAMMA],
];

/// α of ROS34PW2, strictly lower triangular.
const ALPHA_MATRIX: [[f64; 4]; 4] = [
    [0.0; 4],
    [8.717_330_430_169_18e-1, 0.0, 0.0, 0.0],
    [8.445_706_001_536_942e-1, -1.129_906_423_648_418_5e-1, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];

/// Third-order weights b (stiffly accurate: the last rows of α and Γ add up to them).
const B: [f64; 4] =
    [2.421_238_070_609_535e-1, -1.223_250_583_904_515, 1.545_260_255_335_102, GAMMA];

/// Embedded second-order weights b̂.
const B_HAT: [f64; 4] =
    [3.781_090_314_581_937e-1, -9.604_229_221_242_318e-2, 0.5, 2.179_332_607_542_295e-1];

/// The method in transformed variables.
pub(crate) struct Tableau {
    pub(crate) a: [[f64; 4]; 4],
    pub(crate) c: [[f64; 4]; 4],
    /// Stage times as fractions of h: row sums of α.
    pub(crate) nodes: [f64; 4],
    pub(crate) m: [f64; 4],
    /// m − m̂: the weights of the local error estimate.
    pub(crate) e: [f64; 4],
}

pub(crate) const TABLEAU: Tableau = transform();

/// A = αΓ⁻¹, C = diag(1/γ) − Γ⁻¹, m = bΓ⁻¹, m̂ = b̂Γ⁻¹, evaluated at compile time.
const fn transform() -> Tableau {
    // Γ⁻¹ by forward substitution, column by column.
    let mut inv = [[0.0; 4]; 4];
    let mut i = 0;
    while i < 4 {
        inv[i][i] = 1.0 / GAMMA;
        let mut j = 0;
        while j < i {
            let mut s = 0.0;
            let mut k = j;
            while k < i {
                s += GAMMA_MATRIX[i][k] * inv[k][j];
                k += 1;
            }
            inv[i][j] = -s / GAMMA;
            j += 1;
        }
        i += 1;
    }
    let mut t =
        Tableau { a: [[0.0; 4]; 4], c: [[0.0; 4]; 4], nodes: [0.0; 4], m: [0.0; 4], e: [0.0; 4] };
    let mut i = 0;
    while i < 4 {
        let mut j = 0;
        while j < 4 {
            let mut s = 0.0;
            let mut k = 0;
            while k < 4 {
                s += ALPHA_MATRIX[i][k] * inv[k][j];
                k += 1;
            }
            t.a[i][j] = s;
            if j < i {
                t.c[i][j] = -inv[i][j];
            }
            t.nodes[i] += ALPHA_MATRIX[i][j];
            t.m[i] += B[j] * inv[j][i];
            t.e[i] += (B[j] - B_HAT[j]) * inv[j][i];
            j += 1;
        }
        i += 1;
    }
    t
}

/// The four stages of one step from (t, y) with `f0` = F(t, y): `y_new` and `error` (the
/// embedded difference), and `f_new` = F(t_new, y_new) for the continuous extension.
pub(super) fn stages<const N: usize, E, F, W>(
    rhs: &mut F,
    w: &W,
    Span { t, h, t_new }: Span,
    y: &[f64; N],
    f0: &[f64; N],
    out: &mut StepOut<N>,
    rhs_evaluations: &mut usize,
) -> Result<(), Halt<E, N>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    W: Linearization<N>,
{
    let gamma_h = GAMMA * h;
    let mut u = [[0.0; N]; 4];
    let mut f = *f0;
    for s in 0..4 {
        if s > 0 {
            let stage: [f64; N] = std::array::from_fn(|i| {
                y[i] + (0..s).map(|j| TABLEAU.a[s][j] * u[j][i]).sum::<f64>()
            });
            let t_stage = if TABLEAU.nodes[s] == 1.0 { t_new } else { t + TABLEAU.nodes[s] * h };
            *rhs_evaluations += 1;
            rhs(t_stage, &stage, &mut f).map_err(|source| Halt::Rhs {
                t: t_stage,
                y: stage,
                source,
            })?;
            if !all_finite(&f) {
                return Err(Halt::NonFinite { t: t_stage, y: stage });
            }
        }
        let mut x: [f64; N] = std::array::from_fn(|i| {
            let coupling: f64 = (0..s).map(|j| TABLEAU.c[s][j] * u[j][i]).sum();
            gamma_h * (f[i] + coupling / h)
        });
        w.solve(&mut x);
        u[s] = x;
    }
    out.y_new = std::array::from_fn(|i| y[i] + (0..4).map(|s| TABLEAU.m[s] * u[s][i]).sum::<f64>());
    out.error = std::array::from_fn(|i| (0..4).map(|s| TABLEAU.e[s] * u[s][i]).sum());
    evaluate_end(rhs, t_new, &out.y_new, &mut out.f_new, rhs_evaluations)
}

/// What a trial step produces.
pub(super) struct StepOut<const N: usize> {
    pub(super) y_new: [f64; N],
    pub(super) error: [f64; N],
    pub(super) f_new: [f64; N],
}

/// One fixed step of ROS34PW2 from (t, y) with step h and no error control, W updated at
/// (t, y): for convergence tests. Five right-hand-side evaluations.
pub fn ros34pw2_step<const N: usize, E, F, W>(
    rhs: &mut F,
    w: &mut W,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> Result<FixedStep<N>, IntegrateError<E>>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E>,
    W: Linearization<N, Error = E>,
{
    fixed_step(Scheme::Rosenbrock, rhs, w, t, y, h)
}
