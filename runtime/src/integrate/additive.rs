//! The additive Runge–Kutta pair ARK4(3)6L[2]SA (Kennedy & Carpenter 2003, "Additive
//! Runge–Kutta schemes for convection–diffusion–reaction equations", Appl. Numer. Math. 44):
//! an explicit method for the non-stiff part and an L-stable, stiffly accurate ESDIRK for the
//! stiff part, 6 stages, order 4 with an embedded order-3 solution.
//!
//! The split is F(t, y) = W y + (F(t, y) − W y) with W the step's linearization: the stiff part
//! is linear, so each implicit stage is one solve with I − γhW (γ = 1/4 for every stage, one
//! factorization a step), and the split is exact whatever W is, so the order holds for any W;
//! W decides only which part is treated implicitly.
//!
//! Its stages are second order at best (stage order 2), and a stiff component that follows a
//! fast-changing forcing held in the explicit part loses the method's order: on
//! y' = λy + cos t with λ in W and the tolerance scaled to the solution, its steps grow as
//! √|λ| (52,019 at λ = −1e6 and rtol 1e-4, where ROS34PW2, stiffly accurate for
//! differential-algebraic problems, takes 45). The swing's stiff mode is the shaft's stretch,
//! and on the swing the pair keeps the accuracy contract in half ROS34PW2's right-hand sides
//! (README *Speed*); ROS34PW2 stays the method of candidates and of the sensitivities.

use super::control::{Halt, Span, all_finite, evaluate_end};
use super::rosenbrock::{Linearization, StepOut};
use super::stiff::{Scheme, fixed_step};
use super::{FixedStep, IntegrateError};

/// An additive pair of S stages: explicit `explicit`, implicit `implicit` (diagonal γ after
/// an explicit first stage), shared weights and nodes.
pub(crate) struct AdditiveTableau<const S: usize> {
    pub(crate) gamma: f64,
    pub(crate) explicit: [[f64; S]; S],
    pub(crate) implicit: [[f64; S]; S],
    pub(crate) b: [f64; S],
    /// b − b̂: the weights of the local error estimate.
    pub(crate) e: [f64; S],
    pub(crate) nodes: [f64; S],
}

const B: [f64; 6] =
    [82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, 0.25];
const B_HAT: [f64; 6] = [
    4586570599.0 / 29645900160.0,
    0.0,
    178811875.0 / 945068544.0,
    814220225.0 / 1159782912.0,
    -3700637.0 / 11593932.0,
    61727.0 / 225920.0,
];

/// ARK4(3)6L[2]SA (Kennedy & Carpenter 2003, the coefficients of their fourth-order pair).
pub(crate) const ARK436: AdditiveTableau<6> = AdditiveTableau {
    gamma: 0.25,
    explicit: [
        [0.0; 6],
        [0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
        [13861.0 / 62500.0, 6889.0 / 62500.0, 0.0, 0.0, 0.0, 0.0],
        [
            -116923316275.0 / 2393684061468.0,
            -2731218467317.0 / 15368042101831.0,
            9408046702089.0 / 11113171139209.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            -451086348788.0 / 2902428689909.0,
            -2682348792572.0 / 7519795681897.0,
            12662868775082.0 / 11960479115383.0,
            3355817975965.0 / 11060851509271.0,
            0.0,
            0.0,
        ],
        [
            647845179188.0 / 3216320057751.0,
            73281519250.0 / 8382639484533.0,
            552539513391.0 / 3454668386233.0,
            3354512671639.0 / 8306763924573.0,
            4040.0 / 17871.0,
            0.0,
        ],
    ],
    implicit: [
        [0.0; 6],
        [0.25, 0.25, 0.0, 0.0, 0.0, 0.0],
        [8611.0 / 62500.0, -1743.0 / 31250.0, 0.25, 0.0, 0.0, 0.0],
        [5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, 0.25, 0.0, 0.0],
        [
            15267082809.0 / 155376265600.0,
            -71443401.0 / 120774400.0,
            730878875.0 / 902184768.0,
            2285395.0 / 8070912.0,
            0.25,
            0.0,
        ],
        B,
    ],
    b: B,
    e: [
        B[0] - B_HAT[0],
        B[1] - B_HAT[1],
        B[2] - B_HAT[2],
        B[3] - B_HAT[3],
        B[4] - B_HAT[4],
        B[5] - B_HAT[5],
    ],
    nodes: [0.0, 0.5, 83.0 / 250.0, 31.0 / 50.0, 17.0 / 20.0, 1.0],
};

/// The stages of one step from (t, y) with `f0` = F(t, y): `y_new`, the embedded difference and
/// F(t_new, y_new). Stage i solves (I − γhW) Yᵢ = Rᵢ, with Rᵢ = y + h Σⱼ<ᵢ (aᴱᵢⱼ Nⱼ + aᴵᵢⱼ Sⱼ);
/// its stiff part Sᵢ = W Yᵢ is (Yᵢ − Rᵢ)/(γh), so W is applied only to y, and Nᵢ = F(Yᵢ) − Sᵢ.
/// The weights are shared, so y_new = y + h Σ bᵢ F(Yᵢ).
#[allow(clippy::too_many_arguments)]
pub(super) fn stages<const N: usize, const S: usize, E, F, W>(
    tableau: &AdditiveTableau<S>,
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
    let gamma_h = tableau.gamma * h;
    // F and the stiff part W·Y of each stage.
    let mut full = [[0.0; N]; S];
    let mut stiff = [[0.0; N]; S];
    full[0] = *f0;
    w.apply(y, &mut stiff[0]);
    for s in 1..S {
        let r: [f64; N] = std::array::from_fn(|i| {
            y[i] + h
                * (0..s)
                    .map(|j| {
                        tableau.explicit[s][j] * (full[j][i] - stiff[j][i])
                            + tableau.implicit[s][j] * stiff[j][i]
                    })
                    .sum::<f64>()
        });
        let mut stage = r;
        w.solve(&mut stage);
        stiff[s] = std::array::from_fn(|i| (stage[i] - r[i]) / gamma_h);
        let t_stage = if tableau.nodes[s] == 1.0 { t_new } else { t + tableau.nodes[s] * h };
        *rhs_evaluations += 1;
        rhs(t_stage, &stage, &mut full[s]).map_err(|source| Halt::Rhs {
            t: t_stage,
            y: stage,
            source,
        })?;
        if !all_finite(&full[s]) {
            return Err(Halt::NonFinite { t: t_stage, y: stage });
        }
    }
    out.y_new =
        std::array::from_fn(|i| y[i] + h * (0..S).map(|s| tableau.b[s] * full[s][i]).sum::<f64>());
    out.error = std::array::from_fn(|i| h * (0..S).map(|s| tableau.e[s] * full[s][i]).sum::<f64>());
    evaluate_end(rhs, t_new, &out.y_new, &mut out.f_new, rhs_evaluations)
}

/// One fixed step of ARK4(3)6L[2]SA from (t, y) with step h and no error control, W updated
/// at (t, y): for convergence tests. Seven right-hand-side evaluations.
pub fn ark436_step<const N: usize, E, F, W>(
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
    fixed_step(Scheme::Additive, rhs, w, t, y, h)
}

#[cfg(test)]
mod tests {
    use super::ARK436;

    /// The order conditions up to order 4 of each method alone, and the coupling conditions
    /// of orders 2 and 3, to rounding: a mistyped coefficient breaks one of them.
    #[test]
    fn the_pair_keeps_its_order_conditions() {
        let t = &ARK436;
        let c = t.nodes;
        let dot = |x: &[f64; 6], y: &[f64; 6]| -> f64 { x.iter().zip(y).map(|(a, b)| a * b).sum() };
        let mul = |a: &[[f64; 6]; 6], x: &[f64; 6]| -> [f64; 6] {
            std::array::from_fn(|i| dot(&a[i], x))
        };
        let pow = |x: &[f64; 6], k: i32| -> [f64; 6] { std::array::from_fn(|i| x[i].powi(k)) };
        let had = |x: &[f64; 6], y: &[f64; 6]| -> [f64; 6] { std::array::from_fn(|i| x[i] * y[i]) };
        let ones = [1.0; 6];
        for a in [&t.explicit, &t.implicit] {
            for (row, ci) in a.iter().zip(&c) {
                assert!((row.iter().sum::<f64>() - ci).abs() < 1e-14);
            }
        }
        let b = &t.b;
        let checks = [
            (dot(b, &ones), 1.0),
            (dot(b, &c), 0.5),
            (dot(b, &pow(&c, 2)), 1.0 / 3.0),
            (dot(b, &pow(&c, 3)), 0.25),
        ];
        for (value, exact) in checks {
            assert!((value - exact).abs() < 1e-14, "{value} against {exact}");
        }
        for a1 in [&t.explicit, &t.implicit] {
            for a2 in [&t.explicit, &t.implicit] {
                let v = [
                    (dot(b, &mul(a1, &c)), 1.0 / 6.0),
                    (dot(&had(b, &c), &mul(a1, &c)), 1.0 / 8.0),
                    (dot(b, &mul(a1, &pow(&c, 2))), 1.0 / 12.0),
                ];
                for (value, exact) in v {
                    assert!((value - exact).abs() < 1e-13, "{value} against {exact}");
                }
                let nested = dot(b, &mul(a1, &mul(a2, &c)));
                assert!((nested - 1.0 / 24.0).abs() < 1e-13, "{nested}");
            }
        }
        let b_hat: [f64; 6] = std::array::from_fn(|i| t.b[i] - t.e[i]);
        assert!((dot(&b_hat, &ones) - 1.0).abs() < 1e-14);
        assert!((dot(&b_hat, &pow(&c, 2)) - 1.0 / 3.0).abs() < 1e-14);
    }
}
