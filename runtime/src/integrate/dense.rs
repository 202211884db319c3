//! The continuous extension of an accepted step, in the nested form of Hairer's DOPRI5
//! (`contd5`): y(θ) = r₀ + θ(r₁ + (1−θ)(r₂ + θ(r₃ + (1−θ) r₄))), θ = (t − t₀)/h. Both methods
//! fill it: Dormand–Prince with its fourth-order extension, Rosenbrock–W with the cubic Hermite
//! interpolant (r₄ = 0).

/// The continuous extension of one accepted step: fourth-order accurate for any t in the step,
/// exact at both ends (Hairer's `contd5`).
#[derive(Debug, Clone)]
pub(crate) struct Dense<const N: usize> {
    pub(super) t0: f64,
    pub(super) h: f64,
    pub(super) r: [[f64; N]; 5],
}

impl<const N: usize> Dense<N> {
    /// A zero-length "step" at a point, so the initial state can be shown to an observer like
    /// any other step.
    pub(crate) fn point(t: f64, y: &[f64; N]) -> Self {
        Self { t0: t, h: 0.0, r: [*y, [0.0; N], [0.0; N], [0.0; N], [0.0; N]] }
    }

    /// The cubic Hermite interpolant through (t0, y0) and (t0 + h, y1) with slopes f0 and f1:
    /// third-order accurate, the continuous extension of the Rosenbrock–W steps. It is the
    /// Dormand–Prince form with the last coefficient zero.
    pub(crate) fn hermite(
        t0: f64,
        h: f64,
        y0: &[f64; N],
        y1: &[f64; N],
        f0: &[f64; N],
        f1: &[f64; N],
    ) -> Self {
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = y1[i] - y0[i];
            let bspl = h * f0[i] - dy;
            r[0][i] = y0[i];
            r[1][i] = dy;
            r[2][i] = bspl;
            r[3][i] = dy - h * f1[i] - bspl;
        }
        Self { t0, h, r }
    }

    /// Start of the step.
    pub(crate) fn t_start(&self) -> f64 {
        self.t0
    }

    /// The interpolated state at t (extrapolated, with no accuracy promise, outside the step).
    pub(crate) fn eval(&self, t: f64) -> [f64; N] {
        if self.h == 0.0 {
            return self.r[0];
        }
        let theta = (t - self.t0) / self.h;
        let theta1 = 1.0 - theta;
        let r = &self.r;
        std::array::from_fn(|i| {
            r[0][i] + theta * (r[1][i] + theta1 * (r[2][i] + theta * (r[3][i] + theta1 * r[4][i])))
        })
    }
}
