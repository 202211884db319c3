//! The emitted flexible shaft against the closed forms of a clamped beam (model reference
//! sec. 4): static tip deflection under a tip load, the first bending frequency with a tip mass
//! and rotary inertia, the first torsional frequency with a tip disc, and the energy balance of
//! a released cantilever.
//!
//! The models are `model-spec/models/cantilever.json`: the club along +X, clamped at the origin
//! in a light holder whose revolute joint `lock` the tests hold at zero (angle and rate), no
//! gravity, the clubhead a 0.2 kg point mass at the tip with principal inertia (1e-4, 2e-4,
//! 2e-4) kg·m² about (e1, e2, e3). `cantilever_uniform` has the uniform test tube
//! (`shafts/uniform.json`: EI = 100 N·m², GJ = 80 N·m²) with bending toward the toe on
//! ξ² … ξ⁸; `cantilever_blue_cubic` and `cantilever_blue_fine` the tapered blue shaft on ξ², ξ³
//! and on ξ² … ξ⁸.
//!
//! With zero rates and no gravity the emitted forces are f = −K η on the shaft coordinates
//! (the strain energy is exactly quadratic), so K is read column by column from `forces` at
//! unit vectors; M is `mass_matrix` at q = 0. Holding `lock` at zero means keeping only the
//! shaft's rows and columns.

use generated::Multibody;
use generated::models::{cantilever_blue_cubic, cantilever_blue_fine, cantilever_uniform};
use nalgebra::{DMatrix, DVector};
use runtime::dynamics::StateSpace;
use std::f64::consts::PI;
use std::path::Path;

/// The uniform test tube (`shafts/uniform.json`).
const LENGTH: f64 = 0.91;
const DENSITY: f64 = 1510.0;
const AREA: f64 = 5.0e-5;
const YOUNG: f64 = 1.0e11;
const SHEAR: f64 = 4.0e10;
const SECOND_MOMENT: f64 = 1.0e-9;
/// The clubhead of `cantilever.json`: tip mass, polar inertia (e1), bending-axis inertia (e3).
const TIP_MASS: f64 = 0.2;
const TIP_POLAR: f64 = 1.0e-4;
const TIP_ROTARY: f64 = 2.0e-4;

/// Indices and exponents of the coordinates named `shaft_<field>_<k>`.
fn field(names: &[&str], field: &str) -> Vec<(usize, u32)> {
    let prefix = format!("shaft_{field}_");
    names
        .iter()
        .enumerate()
        .filter_map(|(i, n)| n.strip_prefix(&prefix).map(|k| (i, k.parse().unwrap())))
        .collect()
}

/// The stiffness matrix on the coordinates `idx`: f = −K η at rest with no gravity.
fn stiffness<const N: usize, S: Multibody<N>>(s: &S, idx: &[usize]) -> DMatrix<f64> {
    let zero = [0.0; N];
    let mut k = DMatrix::zeros(idx.len(), idx.len());
    for (c, &j) in idx.iter().enumerate() {
        let mut q = [0.0; N];
        q[j] = 1.0;
        let mut f = [0.0; N];
        s.forces(&q, &zero, &zero, &mut f);
        for (r, &i) in idx.iter().enumerate() {
            k[(r, c)] = -f[i];
        }
    }
    // f = −∂U/∂η of a quadratic strain energy: K is symmetric up to the rounding of the
    // emitted sums (a few ulps of the largest entry).
    let asymmetry = (&k - k.transpose()).amax() / k.amax();
    assert!(asymmetry < 1e-13, "K is not symmetric: {asymmetry:e}");
    k
}

/// The mass matrix at q = 0 on the coordinates `idx`.
fn mass<const N: usize, S: Multibody<N>>(s: &S, idx: &[usize]) -> DMatrix<f64> {
    let mut m = [[0.0; N]; N];
    s.mass_matrix(&[0.0; N], &mut m);
    DMatrix::from_fn(idx.len(), idx.len(), |r, c| m[idx[r]][idx[c]])
}

/// Eigenvalues ω² of K x = ω² M x, ascending (M symmetric positive definite).
fn generalized_eigenvalues(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Vec<f64> {
    let l = m.clone().cholesky().expect("M is positive definite").l();
    let linv = l.clone().try_inverse().expect("L is invertible");
    let a = &linv * k * linv.transpose();
    let a = 0.5 * (&a + a.transpose());
    let mut w: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
    w.sort_by(f64::total_cmp);
    w
}

/// Static tip deflection v(L) = Σ ηₖ under a tip load P toward e2: K η = Q with Qₖ = P ξᵏ|ξ=1
/// = P for every bending coordinate. Returns (deflection, η on the bending coordinates).
fn tip_deflection_under_load<const N: usize, S: Multibody<N>>(
    s: &S,
    load: f64,
) -> (f64, Vec<(usize, f64)>) {
    let bend: Vec<usize> = field(&s.coordinates(), "bend_toe").iter().map(|b| b.0).collect();
    let k = stiffness(s, &bend);
    let q = DVector::from_element(bend.len(), load);
    let eta = k.clone().cholesky().expect("K is positive definite on the bending block").solve(&q);
    (eta.sum(), bend.iter().copied().zip(eta.iter().copied()).collect())
}

/// ∫₀¹ f by composite Simpson on `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, n: usize) -> f64 {
    let h = 1.0 / n as f64;
    let inner: f64 =
        (1..n).map(|i| f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum::<f64>();
    h / 3.0 * (f(0.0) + inner + f(1.0))
}

#[test]
fn static_tip_deflection_of_the_uniform_cantilever_is_exact() {
    let load = 1.0;
    let (delta, eta) = tip_deflection_under_load(&cantilever_uniform::Simulator, load);
    let exact = load * LENGTH.powi(3) / (3.0 * YOUNG * SECOND_MOMENT);
    let err = (delta - exact).abs() / exact;
    eprintln!(
        "uniform: tip deflection {delta:.12e} m, P L³/(3EI) = {exact:.12e} m, error {err:.2e}"
    );
    eprintln!("  η = {eta:?}");
    // The exact deflection, P/(6EI) (3Lx² − x³), lies in the basis, so only rounding is left.
    // The monomial stiffness on ξ² … ξ⁸ is Hilbert-like and ill-conditioned, which spreads
    // rounding into the higher coefficients (about 1e-12 m against 4e-3 m here), but the tip
    // deflection is the compliance QᵀK⁻¹Q/P: a backward-stable solve is exact for K + δK with
    // ‖δK‖ ~ ε‖K‖, which moves it by ε‖K‖|η|²/(ηᵀKη) ≈ 500 ε ≈ 1e-13. 1e-9 leaves room
    // for that and is far below any wrong stiffness coefficient.
    assert!(err < 1e-9, "relative error {err:e}");
}

#[test]
fn static_tip_deflection_of_the_blue_shaft_converges() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let blue = model_spec::load_shaft(&root.join("model-spec/models/shafts/blue.json")).unwrap();
    let l = blue.length;
    let ei = blue.youngs_modulus.mul(&blue.second_moment);
    // δ = P ∫₀ᴸ (L − x)²/EI dx = P L³ ∫₀¹ (1 − ξ)²/EI(ξ) dξ.
    let integrand = |xi: f64| (1.0 - xi).powi(2) / ei.eval(xi);
    let coarse = simpson(integrand, 2048);
    let fine = simpson(integrand, 4096);
    let quad_err = (fine - coarse).abs() / fine;
    let load = 1.0;
    let exact = load * l.powi(3) * fine;
    eprintln!("blue: P∫(L−x)²/EI dx = {exact:.12e} m (Simpson 2048 vs 4096: {quad_err:.1e})");
    let (cubic, _) = tip_deflection_under_load(&cantilever_blue_cubic::Simulator, load);
    let (fine_basis, _) = tip_deflection_under_load(&cantilever_blue_fine::Simulator, load);
    let err_cubic = (cubic - exact) / exact;
    let err_fine = (fine_basis - exact) / exact;
    eprintln!("  ξ², ξ³: {cubic:.12e} m, error {err_cubic:.3e}");
    eprintln!("  ξ² … ξ⁸: {fine_basis:.12e} m, error {err_fine:.3e}");
    // Simpson's error falls as h⁴: 16× between the two, so the difference bounds the error of
    // the coarser one, and 1e-10 is far below the tolerances below.
    assert!(quad_err < 1e-10, "quadrature {quad_err:e}");
    // The bounds: the cubic basis cannot follow the blue shaft's sharp transition to a
    // soft tip (measured −1.25 %), seven terms can (measured −1.9e-4).
    assert!(err_cubic.abs() < 0.02, "cubic basis: {err_cubic:e}");
    assert!(err_fine.abs() < 0.001, "fine basis: {err_fine:e}");
    // Ritz minimises the potential energy −½ Pδ over the basis: the computed deflection is a
    // lower bound that grows as terms are added.
    assert!(err_cubic < err_fine && err_fine < 0.0, "{err_cubic:e}, {err_fine:e}");
}

/// The frequency function of a clamped beam with tip mass and tip rotary inertia (model
/// reference sec. 4), μ = M/(ρAL), j = J_t/(ρAL³).
fn frequency_function(beta: f64, mu: f64, j: f64) -> f64 {
    let (s, c, sh, ch) = (beta.sin(), beta.cos(), beta.sinh(), beta.cosh());
    1.0 + c * ch + mu * beta * (c * sh - s * ch) - j * beta.powi(3) * (ch * s + sh * c)
        + mu * j * beta.powi(4) * (1.0 - c * ch)
}

/// Smallest positive root of `f` by scanning from `step` upward for a sign change, then
/// bisecting it to machine precision.
fn first_root(f: impl Fn(f64) -> f64, step: f64) -> f64 {
    let (mut a, mut fa) = (step, f(step));
    let mut b = a + step;
    while f(b).signum() == fa.signum() {
        a = b;
        fa = f(a);
        b += step;
        assert!(b < 100.0, "no root found");
    }
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if f(m).signum() == fa.signum() {
            a = m;
            fa = f(m);
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// Euler–Bernoulli first bending frequency of the uniform cantilever with the clubhead.
fn closed_form_bending_frequency() -> f64 {
    let rho_a = DENSITY * AREA;
    let mu = TIP_MASS / (rho_a * LENGTH);
    let j = TIP_ROTARY / (rho_a * LENGTH.powi(3));
    let beta = first_root(|b| frequency_function(b, mu, j), 1e-3);
    beta * beta * (YOUNG * SECOND_MOMENT / (rho_a * LENGTH.powi(4))).sqrt()
}

/// First eigenfrequency of the bending-toward-the-toe block of the emitted uniform cantilever.
fn emitted_bending_frequency() -> f64 {
    let s = cantilever_uniform::Simulator;
    let bend: Vec<usize> = field(&s.coordinates(), "bend_toe").iter().map(|b| b.0).collect();
    generalized_eigenvalues(&stiffness(&s, &bend), &mass(&s, &bend))[0].sqrt()
}

#[test]
fn frequency_equation_has_the_textbook_root_without_tip_body() {
    // Bare clamped-free beam: β₁ = 1.8751040687… (e.g. Blevins, Formulas for natural frequency
    // and mode shape, table 8-1); bisection is good to rounding.
    let beta = first_root(|b| frequency_function(b, 0.0, 0.0), 1e-3);
    assert!((beta - 1.875_104_068_711_961).abs() < 1e-12, "β = {beta}");
}

#[test]
fn first_bending_frequency_matches_the_frequency_equation() {
    let emitted = emitted_bending_frequency();
    let exact = closed_form_bending_frequency();
    let err = (emitted - exact) / exact;
    // The emitted model is a Rayleigh beam: its sections' rotary inertia ρI adds
    // ½∫ρI v̇′² dx to the kinetic energy, which the Euler–Bernoulli frequency equation lacks. To
    // first order it lowers ω by half the ratio of that energy to the rest, estimated with the
    // static (cubic) shape v = v_L (3ξ² − ξ³)/2: ∫v′² dx = 6/5 v_L²/L, ∫v² dx = 33/140 L v_L²,
    // tip slope 3/2 v_L/L. That ratio is of order (r_g/L)² with r_g² = I/A = 2e-5 m²:
    // (r_g/L)² = 2.4e-5, here further divided by the tip mass's share, a few 1e-6 in all.
    let rayleigh_ratio = DENSITY * SECOND_MOMENT * 1.2
        / LENGTH
        / (DENSITY * AREA * LENGTH * 33.0 / 140.0
            + TIP_MASS
            + TIP_ROTARY * 2.25 / (LENGTH * LENGTH));
    let rayleigh_shift = -0.5 * rayleigh_ratio;
    eprintln!(
        "first bending frequency: emitted {emitted:.9} rad/s ({:.6} Hz), Euler–Bernoulli \
         closed form {exact:.9} rad/s, relative difference {err:.3e}; estimated Rayleigh \
         rotary-inertia shift {rayleigh_shift:.3e} ((r_g/L)² = {:.2e})",
        emitted / (2.0 * PI),
        SECOND_MOMENT / AREA / (LENGTH * LENGTH)
    );
    // The bound: a wrong tip-mass, tip-inertia or distributed-mass term shows at
    // order one; the Ritz error of ξ² … ξ⁸ and the Rayleigh term are both far below it.
    assert!(err.abs() < 5e-3, "relative error {err:e}");
    // Sharper: what is left is the rotary inertia, as estimated. The estimate uses the static
    // shape for the mode shape; with the tip mass carrying over 90 % of the kinetic energy the
    // two are close and the estimate is good to a few per cent of itself (measured 0.3 %).
    // 10 % of 4.6e-6 still resolves a Rayleigh term missing or counted twice.
    assert!(
        (err - rayleigh_shift).abs() < 0.1 * rayleigh_shift.abs(),
        "difference {err:e} is not the rotary-inertia shift {rayleigh_shift:e}"
    );
}

#[test]
fn first_torsional_frequency_is_the_rayleigh_ritz_value() {
    let s = cantilever_uniform::Simulator;
    let twist: Vec<usize> = field(&s.coordinates(), "twist").iter().map(|t| t.0).collect();
    assert_eq!(twist.len(), 1, "one linear twist shape");
    let emitted = generalized_eigenvalues(&stiffness(&s, &twist), &mass(&s, &twist))[0].sqrt();
    let polar = 2.0 * SECOND_MOMENT;
    // φ = q ξ: U = ½ (GJ/L) q², T = ½ (J_h + ρ J_p L/3) q̇².
    let ritz = (SHEAR * polar / LENGTH / (TIP_POLAR + DENSITY * polar * LENGTH / 3.0)).sqrt();
    // Shaft with a tip disc: β tan β = ρ J_p L / J_h, ω = (β/L) √(G/ρ); the root lies in (0, π/2).
    let ratio = DENSITY * polar * LENGTH / TIP_POLAR;
    let beta = first_root(|b| b * b.tan() - ratio, 1e-4);
    let exact = beta / LENGTH * (SHEAR / DENSITY).sqrt();
    let err_ritz = (emitted - ritz) / ritz;
    let err_exact = (emitted - exact) / exact;
    eprintln!(
        "first torsional frequency: emitted {emitted:.12} rad/s, Rayleigh–Ritz {ritz:.12} rad/s \
         (difference {err_ritz:.2e}), exact {exact:.12} rad/s (Ritz above it by {err_exact:.3e})"
    );
    // Both sides are the same two numbers ρJ_pL/3 + J_h and GJ/L, reached by different
    // rounding: 1e-9 leaves room for the eigen-solve's few ulps, and any wrong coefficient
    // (a missing 1/3, the rotary inertia counted twice) is far outside it.
    assert!(err_ritz.abs() < 1e-9, "against the Ritz value: {err_ritz:e}");
    // Ritz bounds the lowest frequency from above.
    assert!(err_exact > 0.0);
}

/// q̈ with `lock` held: q̈ is affine in the lock torque, so two evaluations give the torque
/// (the Lagrange multiplier of the clamp) that makes the lock's acceleration vanish.
fn clamped_accelerations<const N: usize, S: Multibody<N>>(
    sys: &StateSpace<S>,
    q: &[f64; N],
    u: &[f64; N],
) -> ([f64; N], f64) {
    let free = sys.accelerations(q, u, &[0.0; N]).unwrap();
    let mut unit = [0.0; N];
    unit[0] = 1.0;
    let pushed = sys.accelerations(q, u, &unit).unwrap();
    let torque = -free[0] / (pushed[0] - free[0]);
    (std::array::from_fn(|i| free[i] + torque * (pushed[i] - free[i])), torque)
}

/// One classical RK4 step of (q, q̇) with the lock held; returns the largest clamp torque used.
fn rk4_clamped<const N: usize, S: Multibody<N>>(
    sys: &StateSpace<S>,
    q: &mut [f64; N],
    u: &mut [f64; N],
    h: f64,
) -> f64 {
    let mut torque = 0.0f64;
    let clamped = |q: &[f64; N], u: &[f64; N]| {
        let (a, t) = clamped_accelerations(sys, q, u);
        torque = torque.max(t.abs());
        Ok::<_, std::convert::Infallible>(a)
    };
    swing_tests::rk4_step_with(clamped, q, u, h).unwrap_or_else(|never| match never {});
    torque
}

#[test]
fn released_cantilever_conserves_energy_and_swings_at_the_first_frequency() {
    use cantilever_uniform::{DOF, Simulator};
    let sys = StateSpace::new(Simulator);
    let load = 1.0;
    let (delta, eta) = tip_deflection_under_load(&Simulator, load);
    let mut q = [0.0; DOF];
    let mut u = [0.0; DOF];
    for &(i, e) in &eta {
        q[i] = e;
    }
    let bend: Vec<usize> = eta.iter().map(|e| e.0).collect();
    let tip = |q: &[f64; DOF]| bend.iter().map(|&i| q[i]).sum::<f64>();
    let e0 = Simulator.energy(&q, &u);
    // At rest the energy is the strain energy, ½ P δ for the static solution.
    let strain = 0.5 * load * delta;
    assert!((e0 - strain).abs() < 1e-12 * strain, "energy {e0} vs ½Pδ {strain}");

    // The stiffest Ritz mode of ξ² … ξ⁸ is at 1.6e4 rad/s (h ω = 0.08). RK4's energy error
    // in it falls as h⁵ (measured drift 8.6e-9, 2.9e-10, 9.7e-12 at h = 2e-5, 1e-5, 5e-6 s):
    // at 5e-6 s the integrator's share is two orders below the 1e-9 bound.
    let h: f64 = 5e-6;
    let steps = (0.2 / h).round() as usize;
    let (mut worst, mut clamp, mut lock) = (0.0f64, 0.0f64, 0.0f64);
    let mut crossings = Vec::new();
    let mut previous = tip(&q);
    for n in 0..steps {
        clamp = clamp.max(rk4_clamped(&sys, &mut q, &mut u, h));
        worst = worst.max((Simulator.energy(&q, &u) - e0).abs());
        lock = lock.max(q[0].abs()).max(u[0].abs());
        let now = tip(&q);
        // Downward zero crossings of the tip deflection, linearly interpolated in the step.
        if previous > 0.0 && now <= 0.0 {
            crossings.push((n as f64 + previous / (previous - now)) * h);
        }
        previous = now;
    }
    let drift = worst / e0;
    assert!(crossings.len() >= 2, "crossings at {crossings:?}");
    let period = crossings[1] - crossings[0];
    let expected = 2.0 * PI / emitted_bending_frequency();
    let err = (period - expected) / expected;
    eprintln!(
        "released cantilever, h = {h:e} s, {steps} steps: energy {e0:.6e} J, drift {drift:.2e}; \
         period {period:.6} s against 2π/ω₁ = {expected:.6} s ({err:.2e}); crossings \
         {crossings:?}; largest clamp torque {clamp:.1e} N·m, |lock|, |lock rate| ≤ {lock:.1e}"
    );
    // The bound; a force inconsistent with M (or a strain energy missing from
    // `energy`) shows at order one within a period.
    assert!(drift < 1e-9, "energy drift {drift:e}");
    // Higher modes excited by the release shift the crossings by ~1e-5 of the period
    // (measured 1.6e-5), and the 2.5 mm amplitude's nonlinearity is (δ/L)² ~ 1e-5: 1e-4 is
    // far inside the 1 % and still fails a mass or stiffness off by 0.05 %.
    assert!(err.abs() < 1e-4, "period error {err:e}");
    // The clamp is never loaded: by the mirror symmetry about the XY plane, motion in that
    // plane does not drive the lock. Rounding-level, against the grip moment P L ≈ 0.9 N·m.
    assert!(clamp < 1e-12 && lock < 1e-12, "clamp torque {clamp:e}, lock {lock:e}");
}
