//! Checks of the hand-written flexible shaft (`swing_tests::hand`, Rayleigh beam of model
//! reference sec. 4) against things independent of it: closed-form statics and frequencies
//! of clamped beams, the reference's own second-order claims about the section rotation,
//! Lagrange's equations by finite differences, energy balance, and the rigid (lumped) club.
//!
//! Tolerances: two exact computations in floating point are held to 1e-12 relative (a few
//! hundred ulps); finite-difference checks to a bound from their truncation (∝ h²) and
//! rounding (∝ ε/h) errors; Ritz approximations to the accuracy the basis can reach, stated
//! at each check.

use model_spec::{
    BasisSpec, Body, Club, Clubhead, InitialState, Joint, Model, Polynomial, Shaft, load_shaft,
};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use swing_tests::alloc::{CountingAllocator, allocations};
use swing_tests::hand::{
    HandModel, HandOptions, accelerations, forces, free_rk4_step, mass_matrix,
};
use swing_tests::random::Lcg;
use swing_tests::{along, load_model, max_abs, model_path, rel_err};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn blue() -> Shaft {
    load_shaft(&model_path("shafts/blue.json")).expect("blue shaft")
}

fn unit(n: usize, i: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[i] = 1.0;
    e
}

/// A shaft with constant properties (polynomials of degree 0).
fn uniform_shaft(area: f64, e: f64, g: f64, i: f64) -> Shaft {
    Shaft {
        name: "uniform".into(),
        length: 0.91,
        density: 1510.0,
        area: Polynomial::new(vec![area]),
        youngs_modulus: Polynomial::new(vec![e]),
        shear_modulus: Polynomial::new(vec![g]),
        second_moment: Polynomial::new(vec![i]),
        damping: 0.0,
    }
}

/// The uniform test tube: ρA = 0.0453 kg/m, EI = 50 N·m², GJ = 2GI = 40 N·m².
fn test_tube() -> Shaft {
    uniform_shaft(3.0e-5, 1.0e11, 4.0e10, 5.0e-10)
}

fn basis(stretch: &[u32], twist: &[u32], toe: &[u32], face: &[u32]) -> BasisSpec {
    BasisSpec {
        stretch: stretch.to_vec(),
        twist: twist.to_vec(),
        bend_toe: toe.to_vec(),
        bend_face: face.to_vec(),
    }
}

/// A point-like clubhead at the tip: CM on the tip, principal inertia (axial, J_t, J_t).
fn tip_body(mass: f64, axial: f64, transverse: f64) -> Clubhead {
    Clubhead {
        mass,
        com: [0.0; 3],
        principal_inertia: [axial, transverse, transverse],
        face_centre_depth: 0.0,
        static_loft: 0.0,
    }
}

/// A clamped shaft: one body on a revolute joint about Z (its coordinate is held at 0 by
/// the tests, so the grip is clamped), the grip at the origin, e1 = X, e2 = Y, e3 = Z, no
/// gravity. Built on the golfer model so that any field added to `Model` keeps a value.
fn clamped_model(shaft: Shaft, basis: BasisSpec, head: Clubhead) -> Model {
    let template = load_model("golfer.json");
    Model {
        name: "clamped".into(),
        gravity: [0.0; 3],
        bodies: vec![Body {
            name: "holder".into(),
            mass: 1.0,
            com: [0.0; 3],
            inertia: [[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]],
        }],
        joints: vec![Joint {
            name: "hold".into(),
            parent: None,
            child: 0,
            origin: [0.0; 3],
            axes: vec![[0.0, 0.0, 1.0]],
            coordinates: vec![0],
        }],
        coordinates: vec!["hold".into()],
        club: Some(Club {
            held_by: 0,
            grip: [0.0; 3],
            shaft_axis: [1.0, 0.0, 0.0],
            toe_axis: [0.0, 1.0, 0.0],
            shaft,
            basis,
            foreshortening: true,
            section_inertia: model_spec::SectionInertia::SectionFrame,
            axial: model_spec::Axial::Dynamic,
            clubhead: head,
            shaft_file: model_path("shafts/blue.json"),
        }),
        torque_generators: vec![],
        objective: None,
        initial_state: InitialState { angles: vec![0.0], rates: vec![0.0] },
        ..template
    }
}

/// Static tip deflection toward the toe under a tip load P (N): Q = J_tipᵀ P, K q_f = Q_f
/// (the joint is held, so only the flexible block enters), δ from `tip_deflection`.
fn static_tip_deflection(model: &Model, p: f64) -> f64 {
    let mut hand = HandModel::new(model);
    let (n, nj) = (hand.dof(), hand.joint_dof());
    let q0 = vec![0.0; n];
    let mut jac = DMatrix::zeros(3, n);
    assert!(hand.centroid_jacobian(&q0, 1.0, &mut jac));
    let load = Vector3::new(0.0, p, 0.0);
    let generalized = jac.transpose() * load;
    let k = hand.stiffness().expect("a beam").clone();
    let rhs = generalized.rows(nj, n - nj).into_owned();
    let qf = k.cholesky().expect("K must be positive definite").solve(&rhs);
    let mut q = q0;
    q[nj..].copy_from_slice(qf.as_slice());
    hand.tip_deflection(&q)
}

/// P ∫₀ᴸ (L − x)²/EI(x) dx by composite 8-point Gauss–Legendre on 400 panels: 1/EI is
/// smooth and EI stays above 14 N·m², so this is converged far below the 0.1 % checked.
fn unit_load_deflection(shaft: &Shaft, p: f64) -> f64 {
    let (nodes, weights) = swing_tests::hand::gauss_legendre::<8>();
    let panels = 400;
    let l = shaft.length;
    let mut sum = 0.0;
    for k in 0..panels {
        for (x, w) in nodes.iter().zip(&weights) {
            let xi = (k as f64 + x) / panels as f64;
            let ei = shaft.youngs_modulus.eval(xi) * shaft.second_moment.eval(xi);
            sum += w / panels as f64 * l * (l - xi * l).powi(2) / ei;
        }
    }
    p * sum
}

#[test]
fn static_tip_deflection_matches_unit_load_integral() {
    let p = 1.0;
    let tube = test_tube();
    let ei = 1.0e11 * 5.0e-10;
    let l = tube.length;
    let uniform = clamped_model(tube, basis(&[], &[], &[2, 3], &[]), tip_body(0.0, 0.0, 0.0));
    let delta = static_tip_deflection(&uniform, p);
    let exact = p * l.powi(3) / (3.0 * ei);
    let err_uniform = (delta - exact).abs() / exact;

    let shaft = blue();
    let reference = unit_load_deflection(&shaft, p);
    let coarse =
        clamped_model(shaft.clone(), basis(&[], &[], &[2, 3], &[]), tip_body(0.0, 0.0, 0.0));
    let fine = clamped_model(
        shaft.clone(),
        basis(&[], &[], &[2, 3, 4, 5, 6, 7, 8], &[]),
        tip_body(0.0, 0.0, 0.0),
    );
    let err_coarse = (static_tip_deflection(&coarse, p) - reference).abs() / reference;
    let err_fine = (static_tip_deflection(&fine, p) - reference).abs() / reference;
    // Bending toward e3 must behave identically (same EI).
    let face = clamped_model(shaft, basis(&[], &[], &[], &[2, 3]), tip_body(0.0, 0.0, 0.0));
    let mut hand = HandModel::new(&face);
    let mut jac = DMatrix::zeros(3, 3);
    hand.centroid_jacobian(&[0.0; 3], 1.0, &mut jac);
    let qf = hand
        .stiffness()
        .unwrap()
        .clone()
        .cholesky()
        .unwrap()
        .solve(&(jac.transpose() * Vector3::new(0.0, 0.0, p)).rows(1, 2).into_owned());
    let face_delta = hand.tip_deflection(&[0.0, qf[0], qf[1]]);
    let face_coarse = static_tip_deflection(&coarse, p);
    eprintln!(
        "tip deflection under {p} N: uniform {delta:.9e} m vs PL³/3EI {exact:.9e} (rel err \
         {err_uniform:.2e}); blue ∫(L−x)²/EI = {reference:.6e} m, basis [2,3] rel err \
         {err_coarse:.3e}, [2..8] rel err {err_fine:.3e}"
    );
    // The cubic basis contains the exact solution (the deflection curve is a cubic), so
    // the Ritz solution is exact up to rounding in a 2×2 solve.
    assert!(err_uniform < 1e-9, "uniform: {err_uniform:e}");
    // Ritz stiffens the beam: the error decreases as terms are added; bounds of the brief.
    assert!(err_coarse < 0.02, "[2,3]: {err_coarse:e}");
    assert!(err_fine < 1e-3, "[2..8]: {err_fine:e}");
    assert!(err_fine < err_coarse);
    assert!(
        ((face_delta - face_coarse) / face_coarse).abs() < 1e-12,
        "{face_delta} vs {face_coarse}"
    );
}

/// The lowest eigenvalues ω² of K x = ω² M x over the flexible coordinates at q = 0 (the
/// joint held), ascending.
fn clamped_frequencies(model: &Model) -> Vec<f64> {
    let mut hand = HandModel::new(model);
    let (n, nj) = (hand.dof(), hand.joint_dof());
    let m = mass_matrix(&mut hand, &vec![0.0; n]);
    let mf = m.view((nj, nj), (n - nj, n - nj)).into_owned();
    let k = hand.stiffness().unwrap().clone();
    generalized_eigenvalues(&mf, &k).iter().map(|l| l.sqrt()).collect()
}

/// Eigenvalues of K x = λ M x via the Cholesky factor of M: λ(L⁻¹ K L⁻ᵀ), ascending.
fn generalized_eigenvalues(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let l = m.clone().cholesky().expect("M positive definite").l();
    let x = l.solve_lower_triangular(k).unwrap();
    let c = l.solve_lower_triangular(&x.transpose()).unwrap();
    let c = (&c + c.transpose()) * 0.5;
    let mut eig: Vec<f64> = c.symmetric_eigenvalues().iter().copied().collect();
    eig.sort_by(f64::total_cmp);
    eig
}

/// First root of the clamped beam's frequency equation with a tip mass (μ = M/ρAL) and
/// tip rotary inertia (j = J_t/ρAL³), model reference sec. 4: scan for the first sign
/// change, then bisect to machine precision.
fn first_bending_root(mu: f64, j: f64) -> f64 {
    let f = |b: f64| {
        let (s, c, sh, ch) = (b.sin(), b.cos(), b.sinh(), b.cosh());
        1.0 + c * ch + mu * b * (c * sh - s * ch) - j * b.powi(3) * (ch * s + sh * c)
            + mu * j * b.powi(4) * (1.0 - c * ch)
    };
    let mut a = 1e-3;
    while f(a).signum() == f(a + 1e-3).signum() {
        a += 1e-3;
        assert!(a < 10.0, "no root found");
    }
    let mut b = a + 1e-3;
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if f(mid).signum() == f(a).signum() {
            a = mid;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

/// First root of β tan β = r on (0, π/2) by bisection.
fn first_torsion_root(r: f64) -> f64 {
    let (mut a, mut b) = (0.0, std::f64::consts::FRAC_PI_2 - 1e-15);
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if mid * mid.tan() < r {
            a = mid;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

#[test]
fn clamped_frequencies_match_closed_forms() {
    let (area, e, g, i, rho, l) = (3.0e-5, 1.0e11, 4.0e10, 5.0e-10, 1510.0, 0.91);
    let rho_a = rho * area;
    // Bending, 0.2 kg tip mass with 2e-4 kg·m² rotary inertia about the bending axes.
    let (tip_mass, tip_rotary) = (0.2, 2.0e-4);
    let bending = clamped_model(
        test_tube(),
        basis(&[], &[], &[2, 3, 4, 5, 6, 7, 8], &[]),
        tip_body(tip_mass, 1.0e-4, tip_rotary),
    );
    let omega = clamped_frequencies(&bending)[0];
    let (mu, j) = (tip_mass / (rho_a * l), tip_rotary / (rho_a * l.powi(3)));
    let beta = first_bending_root(mu, j);
    let exact = beta * beta * (e * i / (rho_a * l.powi(4))).sqrt();
    let err_bending = (omega - exact) / exact;
    // The closed form is for an Euler–Bernoulli beam; the Rayleigh beam's section rotary
    // inertia ρI adds ½∫ρI v̇′² dx to the kinetic energy and lowers ω by half its ratio to the
    // rest, to first order. With the static shape v = v_L (3ξ² − ξ³)/2 (∫v′² dx = 6/5 v_L²/L,
    // ∫v² dx = 33/140 L v_L², tip slope 3/2 v_L/L) and the tip body carrying most of the
    // kinetic energy, that estimate is good to a few per cent of itself.
    let rayleigh_tip = -0.5 * rho * i * 1.2
        / l
        / (rho_a * l * 33.0 / 140.0 + tip_mass + tip_rotary * 2.25 / (l * l));
    // Without tip load: β = 1.8751 (checks the root finder on the textbook value).
    let beta0 = first_bending_root(0.0, 0.0);
    let bare = clamped_model(
        test_tube(),
        basis(&[], &[], &[2, 3, 4, 5, 6, 7, 8], &[]),
        tip_body(0.0, 0.0, 0.0),
    );
    let omega0 = clamped_frequencies(&bare)[0];
    let exact0 = beta0 * beta0 * (e * i / (rho_a * l.powi(4))).sqrt();
    let err_bare = (omega0 - exact0) / exact0;
    // Without a tip body the static shape is a poor mode shape; the exact one,
    // φ = cosh βξ − cos βξ − σ(sinh βξ − sin βξ) with σ = (cosh β + cos β)/(sinh β + sin β),
    // gives the first-order shift −½ (I/A L²) ∫φ′² dξ / ∫φ² dξ (Simpson's rule, 2,000 panels).
    let sigma = (beta0.cosh() + beta0.cos()) / (beta0.sinh() + beta0.sin());
    let shape = |x: f64| {
        let b = beta0 * x;
        let phi = b.cosh() - b.cos() - sigma * (b.sinh() - b.sin());
        let slope = beta0 * (b.sinh() + b.sin() - sigma * (b.cosh() - b.cos()));
        (phi * phi, slope * slope)
    };
    let panels = 2000;
    let (mut phi2, mut slope2) = (0.0, 0.0);
    for k in 0..=panels {
        let weight = match k {
            0 => 1.0,
            k if k == panels => 1.0,
            k if k % 2 == 1 => 4.0,
            _ => 2.0,
        };
        let (p, s) = shape(k as f64 / panels as f64);
        phi2 += weight * p;
        slope2 += weight * s;
    }
    let rayleigh_bare = -0.5 * i / (area * l * l) * slope2 / phi2;

    // Torsion, tip inertia J_t about the axis: β tan β = ρ J_p L / J_t, ω = (β/L)√(G/ρ).
    let j_axial = 1.0e-5;
    let torsion = clamped_model(
        test_tube(),
        basis(&[], &[1, 2, 3, 4, 5, 6, 7, 8], &[], &[]),
        tip_body(0.2, j_axial, 0.0),
    );
    let omega_t = clamped_frequencies(&torsion)[0];
    let beta_t = first_torsion_root(rho * 2.0 * i * l / j_axial);
    let exact_t = beta_t / l * (g / rho).sqrt();
    let err_torsion = (omega_t - exact_t).abs() / exact_t;
    // Without tip inertia: ω = (π/2L)√(G/ρ).
    let free = clamped_model(
        test_tube(),
        basis(&[], &[1, 2, 3, 4, 5, 6, 7, 8], &[], &[]),
        tip_body(0.0, 0.0, 0.0),
    );
    let omega_f = clamped_frequencies(&free)[0];
    let exact_f = std::f64::consts::PI / (2.0 * l) * (g / rho).sqrt();
    let err_free = (omega_f - exact_f).abs() / exact_f;
    eprintln!(
        "bending, tip 0.2 kg + 2e-4 kg·m²: β = {beta:.6}, ω = {omega:.6} rad/s vs {exact:.6} \
         (rel err {err_bending:.2e}); bare: β = {beta0:.6}, ω = {omega0:.6} vs {exact0:.6} \
         (rel err {err_bare:.2e})"
    );
    eprintln!(
        "torsion, tip J = 1e-5 kg·m²: β = {beta_t:.6}, ω = {omega_t:.4} rad/s vs {exact_t:.4} \
         (rel err {err_torsion:.2e}); free end: ω = {omega_f:.4} vs {exact_f:.4} (rel err \
         {err_free:.2e})"
    );
    assert!((beta0 - 1.875_104_068_711_961).abs() < 1e-12, "{beta0}");
    // What is left of the bending errors is the rotary inertia, as estimated: a Rayleigh term
    // missing (error 0) or counted twice (twice the shift) fails. The bare beam's estimate uses
    // the exact mode shape, so the residue is the Ritz error of seven monomials and the
    // estimate's second order, both below 1e-7.
    eprintln!("Rayleigh shifts: tip body {rayleigh_tip:.3e}, bare {rayleigh_bare:.3e}");
    assert!(
        (err_bending - rayleigh_tip).abs() < 0.1 * rayleigh_tip.abs(),
        "tip body: {err_bending:e} is not the rotary-inertia shift {rayleigh_tip:e}"
    );
    assert!(
        (err_bare - rayleigh_bare).abs() < 1e-7,
        "bare: {err_bare:e} is not the rotary-inertia shift {rayleigh_bare:e}"
    );
    // Torsion has no such term, and linear-through-octic twist shapes contain the exact
    // free-end mode's content to rounding: both frequencies to 1e-9.
    for (what, err) in [("torsion", err_torsion), ("free", err_free)] {
        assert!(err.abs() < 1e-9, "{what}: {err:e}");
    }
}

/// dω²/dΩ² at Ω = 0 of the first flapwise mode of a uniform cantilever clamped on its spin
/// axis (Southwell coefficient): first-order perturbation with the exact non-rotating mode
/// φ = cosh βξ − cos βξ − σ(sinh βξ − sin βξ), tension T = ρAΩ²L²(1 − ξ²)/2, so
/// α = ∫½(1 − ξ²) φ′² dξ / ∫φ² dξ (≈ 1.193, Wright et al. 1982), by 8-point Gauss–Legendre
/// on 200 panels.
fn southwell_coefficient() -> f64 {
    let b = first_bending_root(0.0, 0.0);
    let sigma = (b.cosh() + b.cos()) / (b.sinh() + b.sin());
    let (nodes, weights) = swing_tests::hand::gauss_legendre::<8>();
    let (mut num, mut den) = (0.0, 0.0);
    let panels = 200;
    for k in 0..panels {
        for (x, w) in nodes.iter().zip(&weights) {
            let xi = (k as f64 + x) / panels as f64;
            let (s, c, sh, ch) = ((b * xi).sin(), (b * xi).cos(), (b * xi).sinh(), (b * xi).cosh());
            let phi = ch - c - sigma * (sh - s);
            let dphi = b * (sh + s - sigma * (ch - c));
            num += w * 0.5 * (1.0 - xi * xi) * dphi * dphi;
            den += w * phi * phi;
        }
    }
    num / den
}

/// (ω² − ω₀²)/Ω² of the lowest in-plane (v) and out-of-plane (w) bending modes of the
/// clamped tube spinning at Ω about Z (the held joint's rate), linearised about q_f = 0:
/// K_eff = −∂f_f/∂q_f by central differences (f is polynomial in q_f), M_ff at q = 0.
fn centrifugal_coefficients(foreshortening: bool) -> (f64, f64) {
    let exps = [2, 3, 4, 5, 6, 7, 8];
    let mut out = [0.0; 2];
    for (i, (toe, face)) in [(&exps[..], &[][..]), (&[][..], &exps[..])].into_iter().enumerate() {
        let model = clamped_model(test_tube(), basis(&[], &[], toe, face), tip_body(0.0, 0.0, 0.0));
        let mut hand =
            HandModel::with_options(&model, HandOptions { foreshortening, ..Default::default() });
        let n = hand.dof();
        let nf = n - 1;
        let m = mass_matrix(&mut hand, &vec![0.0; n]);
        let mf = m.view((1, 1), (nf, nf)).into_owned();
        let k = hand.stiffness().unwrap().clone();
        let omega0 = generalized_eigenvalues(&mf, &k)[0];
        let spin = 5.0;
        let mut qd = vec![0.0; n];
        qd[0] = spin;
        let zero = vec![0.0; n];
        let h = 1e-6;
        let mut k_eff = DMatrix::zeros(nf, nf);
        for c in 0..nf {
            let e = unit(n, c + 1);
            let fp = forces(&mut hand, &along(&zero, h, &e), &qd, &zero);
            let fm = forces(&mut hand, &along(&zero, -h, &e), &qd, &zero);
            for r in 0..nf {
                k_eff[(r, c)] = -(fp[r + 1] - fm[r + 1]) / (2.0 * h);
            }
        }
        let k_eff = (&k_eff + k_eff.transpose()) * 0.5;
        let omega = generalized_eigenvalues(&mf, &k_eff)[0];
        out[i] = (omega - omega0) / (spin * spin);
    }
    (out[0], out[1])
}

#[test]
fn foreshortening_gives_centrifugal_stiffening() {
    // The reason the reference insists on the foreshortening integral (Kane, Ryan &
    // Banerjee 1987): with it a spinning cantilever stiffens by Southwell's coefficient
    // α out of the plane of rotation and by α − 1 in it; without it there is no stiffening
    // and the in-plane mode softens by Ω², the linear model's divergence beyond Ω = ω₀.
    let alpha = southwell_coefficient();
    let (lag, flap) = centrifugal_coefficients(true);
    let (lag_off, flap_off) = centrifugal_coefficients(false);
    eprintln!(
        "Southwell coefficient {alpha:.5}: with foreshortening flap {flap:.5}, lag {lag:.5} \
         (expected {alpha:.5}, {:.5}); without flap {flap_off:.2e}, lag {lag_off:.5} \
         (expected 0, −1)",
        alpha - 1.0
    );
    assert!((alpha - 1.193).abs() < 1e-3, "{alpha}");
    // Error budget (absolute, on coefficients of order 1): Ritz [2..8] modes ~1e-8, the
    // Rayleigh section inertia ~(r_g/L)² ≈ 2e-5 times a mode factor (measured: −9e-5 on
    // flap without foreshortening), second-order perturbation in Ω² at Ω = 5 rad/s
    // ~ α²Ω²/(ω₂² − ω₁²)/… ≈ 5e-5, finite differences of a polynomial ~1e-9. Measured
    // differences 2e-4 at most; 1e-3 is still 1/1000 of the effect tested.
    assert!((flap - alpha).abs() < 1e-3, "flap {flap} vs {alpha}");
    assert!((lag - (alpha - 1.0)).abs() < 1e-3, "lag {lag} vs {}", alpha - 1.0);
    assert!(flap_off.abs() < 1e-3, "flap without foreshortening {flap_off}");
    assert!((lag_off + 1.0).abs() < 1e-3, "lag without foreshortening {lag_off}");
}

/// v′, w′ of the golfer's default basis at ξ from q_f = [s, φ, v₂, v₃, w₂, w₃], computed
/// here from the monomials, independently of the library.
fn slopes(qf: &[f64], xi: f64, l: f64) -> (f64, f64) {
    let d = |a2: f64, a3: f64| (2.0 * a2 * xi + 3.0 * a3 * xi * xi) / l;
    (d(qf[2], qf[3]), d(qf[4], qf[5]))
}

#[test]
fn section_rotation_is_second_order_consistent() {
    let model = load_model("golfer.json");
    let l = model.club.as_ref().unwrap().shaft.length;
    let mut hand = HandModel::new(&model);
    assert_eq!(hand.dof(), 10);
    let nj = hand.joint_dof();
    let mut rng = Lcg(21);
    let stations = [0.13, 0.5, 0.77, 1.0];
    // (ε → worst tangent error, orthonormality error, FD tangent error, ω error)
    let mut results = Vec::new();
    let joints = rng.vec(nj, 2.0);
    let shape = rng.vec(6, 1.0);
    let rates = rng.vec(6, 1.0);
    for eps in [0.08, 0.04, 0.02] {
        // Stretch zero; twist and bending amplitudes ~ε (slopes ~2–3ε).
        let mut qf: Vec<f64> = shape.iter().map(|x| eps * x).collect();
        qf[0] = 0.0;
        let q: Vec<f64> = joints.iter().chain(&qf).copied().collect();
        let (mut tangent, mut ortho, mut fd) = (0.0f64, 0.0f64, 0.0f64);
        for &xi in &stations {
            let s = hand.shaft_section(&q, xi).unwrap();
            let (vp, wp) = slopes(&qf, xi, l);
            let t = Vector3::new(1.0 - 0.5 * (vp * vp + wp * wp), vp, wp);
            tangent = tangent.max((s.rotation.column(0) - t.normalize()).norm());
            ortho = ortho.max((s.rotation.transpose() * s.rotation - Matrix3::identity()).norm());
            // The centroid curve's derivative is exactly (1 + u′, v′, w′) = t with zero
            // stretch: checks the closed-form foreshortening integral.
            if xi < 1.0 {
                let h = 1e-5;
                let lo = hand.shaft_section(&q, xi - h).unwrap().centroid;
                let hi = hand.shaft_section(&q, xi + h).unwrap().centroid;
                fd = fd.max(((hi - lo) / (2.0 * h * l) - t).norm());
            }
        }
        // ω_rel against the angular velocity of the clubhead frame by central differences of
        // R_grip R(L) with the joints at rest: the reference's ω_rel is vee(Ṙ Rᵀ) to second
        // order, so the difference is O(ε² ε̇) (third order) with ε̇ ∝ ε here.
        let zero = vec![0.0; nj];
        let qd: Vec<f64> = zero
            .iter()
            .chain(&rates.iter().map(|r| eps * r).collect::<Vec<_>>())
            .copied()
            .collect();
        let dt = 1e-6;
        let c = hand.clubhead(&q, &qd).unwrap();
        let p = hand.clubhead(&along(&q, dt, &qd), &qd).unwrap();
        let m = hand.clubhead(&along(&q, -dt, &qd), &qd).unwrap();
        let w = (p.orientation - m.orientation) / (2.0 * dt) * c.orientation.transpose();
        let omega_fd =
            Vector3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) * 0.5;
        let omega_err = (omega_fd - c.angular_velocity).norm();
        results.push((eps, tangent, ortho, fd, omega_err));
    }
    for (eps, t, o, fd, w) in &results {
        eprintln!(
            "ε = {eps}: |R e1 − unit tangent| {t:.3e}, |RᵀR − 1| {o:.3e}, centroid slope vs \
             tangent {fd:.1e}, |ω_rel − vee(ṘRᵀ)| {w:.3e}"
        );
    }
    for pair in results.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        let ratios = [a.1 / b.1, a.2 / b.2, a.4 / b.4];
        eprintln!(
            "halving ε: error ratios tangent {:.2}, orthonormality {:.2}, ω {:.2}",
            ratios[0], ratios[1], ratios[2]
        );
        // O(ε³) or better shrinks by ≥ 8 per halving; 6.5 allows for the next-order term
        // at these amplitudes (measured ratios ≈ 16 for the first two: the errors are in
        // fact O(ε⁴), and ≈ 8 for ω).
        for r in ratios {
            assert!(r > 6.5, "error does not shrink as ε³: ratios {ratios:?}");
        }
    }
    // Central differences with h = 1e-5 of a polynomial of degree 5: truncation
    // h² ρ‴/6 ~ 1e-10 · ε, rounding ε_mach/h ~ 1e-11.
    for (_, _, _, fd, _) in &results {
        assert!(*fd < 1e-8, "centroid slope: {fd:e}");
    }
}

/// A random flexible-golfer state: joints around the top of the backswing with rates of a
/// few rad/s, shaft deformations of a few millimetres (twist ~0.01 rad) moving at ~0.1 m/s.
fn flexible_state(model: &Model, hand: &HandModel, rng: &mut Lcg) -> (Vec<f64>, Vec<f64>) {
    let nj = hand.joint_dof();
    let nf = hand.flexible_dof();
    let mut q = along(&model.initial_state.angles, 1.0, &rng.vec(nj, 1.0));
    q.extend(rng.vec(nf, 0.01));
    let mut qd = rng.vec(nj, 5.0);
    qd.extend(rng.vec(nf, 0.2));
    (q, qd)
}

#[test]
fn flexible_golfer_mass_matrix_is_spd_and_matches_kinetic_energy() {
    let model = load_model("golfer.json");
    let mut hand = HandModel::new(&model);
    let n = hand.dof();
    assert_eq!(n, 10);
    let mut rng = Lcg(22);
    let mut smallest = f64::INFINITY;
    let mut worst_t = 0.0f64;
    for _ in 0..200 {
        let (q, qd) = flexible_state(&model, &hand, &mut rng);
        let m = mass_matrix(&mut hand, &q);
        let asym = max_abs((&m - m.transpose()).iter().copied());
        assert!(asym == 0.0, "asymmetry {asym:e}");
        let eig = m.clone().symmetric_eigenvalues();
        assert!(eig.min() > 0.0, "not positive definite at {q:?}: {eig}");
        smallest = smallest.min(eig.min() / eig.max());
        // ½ q̇ᵀ M q̇ against the kinetic energy summed from the point velocities and section
        // angular velocities directly (energy() does not use M).
        let v = DVector::from_column_slice(&qd);
        let from_m = 0.5 * v.dot(&(&m * &v));
        let from_energy = hand.energy(&q, &qd) - hand.energy(&q, &vec![0.0; n]);
        worst_t = worst_t.max(((from_m - from_energy) / from_m).abs());
    }
    eprintln!(
        "flexible golfer: smallest eigenvalue ratio of M {smallest:.3e}; ½q̇ᵀMq̇ vs T max rel \
         {worst_t:.2e}"
    );
    // Two exact sums over the same nodes in different orders: rounding only.
    assert!(worst_t < 1e-12, "{worst_t:e}");
}

#[test]
fn flexible_golfer_forces_follow_lagrange_equations() {
    // Velocity terms: c_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k with ∂M by central
    // differences; static terms: f(q, 0, 0) = −∂(V + U)/∂q by central differences of the
    // energy. Together with the mass-matrix check these pin f to Lagrange's equations of
    // exactly this T, V and U, including the power-free terms an energy balance cannot see.
    let model = load_model("golfer.json");
    let mut hand = HandModel::new(&model);
    let n = hand.dof();
    let zero = vec![0.0; n];
    let mut rng = Lcg(23);
    let h = 1e-5;
    let (mut worst_c, mut worst_g) = (0.0f64, 0.0f64);
    for _ in 0..30 {
        let (q, qd) = flexible_state(&model, &hand, &mut rng);
        let dm: Vec<DMatrix<f64>> = (0..n)
            .map(|k| {
                let e = unit(n, k);
                (mass_matrix(&mut hand, &along(&q, h, &e))
                    - mass_matrix(&mut hand, &along(&q, -h, &e)))
                    / (2.0 * h)
            })
            .collect();
        let mut c = vec![0.0; n];
        for (i, ci) in c.iter_mut().enumerate() {
            for j in 0..n {
                for k in 0..n {
                    *ci += (dm[k][(i, j)] - 0.5 * dm[i][(j, k)]) * qd[j] * qd[k];
                }
            }
        }
        let with_rates = forces(&mut hand, &q, &qd, &zero);
        let without = forces(&mut hand, &q, &zero, &zero);
        let ours: Vec<f64> = (0..n).map(|i| without[i] - with_rates[i]).collect();
        worst_c = worst_c.max(rel_err(&ours, &c));
        let grad: Vec<f64> = (0..n)
            .map(|i| {
                let e = unit(n, i);
                -(hand.energy(&along(&q, h, &e), &zero) - hand.energy(&along(&q, -h, &e), &zero))
                    / (2.0 * h)
            })
            .collect();
        worst_g = worst_g.max(rel_err(without.as_slice(), &grad));
    }
    eprintln!(
        "flexible golfer: velocity forces vs Lagrange max rel {worst_c:.2e}; static forces vs \
         −∇(V + U) max rel {worst_g:.2e}"
    );
    // Central differences, h = 1e-5: truncation h² ∂³/6 ~ 1e-10 relative (M and E are
    // polynomial in q_f and trigonometric in the joint angles, smooth on the scale of
    // 1 rad and of the 0.01 deformations), rounding ε|M|/h ~ 1e-11. Measured 2e-10 and
    // 1e-13.
    assert!(worst_c < 1e-8, "velocity forces: {worst_c:e}");
    assert!(worst_g < 1e-8, "static forces: {worst_g:e}");
}

#[test]
fn flexible_velocities_match_finite_differences() {
    // Partial velocities (centroid Jacobian) and the clubhead's point velocities against
    // central differences of the positions along q + s q̇: the translational kinematics
    // that M and f are built from.
    let model = load_model("golfer.json");
    let mut hand = HandModel::new(&model);
    let n = hand.dof();
    let mut rng = Lcg(27);
    let h = 1e-6;
    let mut jac = DMatrix::zeros(3, n);
    let mut worst = 0.0f64;
    for _ in 0..30 {
        let (q, qd) = flexible_state(&model, &hand, &mut rng);
        for xi in [0.3, 0.8, 1.0] {
            hand.centroid_jacobian(&q, xi, &mut jac);
            let v = &jac * DVector::from_column_slice(&qd);
            let p = hand.shaft_section(&along(&q, h, &qd), xi).unwrap().position;
            let m = hand.shaft_section(&along(&q, -h, &qd), xi).unwrap().position;
            let fd = (p - m) / (2.0 * h);
            worst = worst.max((Vector3::new(v[0], v[1], v[2]) - fd).norm() / fd.norm());
        }
        let c = hand.clubhead(&q, &qd).unwrap();
        let p = hand.clubhead(&along(&q, h, &qd), &qd).unwrap();
        let m = hand.clubhead(&along(&q, -h, &qd), &qd).unwrap();
        let v = (p.position - m.position) / (2.0 * h);
        let vf = (p.face_centre - m.face_centre) / (2.0 * h);
        worst = worst
            .max((v - c.velocity).norm() / c.velocity.norm())
            .max((vf - c.face_centre_velocity).norm() / c.face_centre_velocity.norm());
    }
    eprintln!("flexible kinematics: velocities vs finite differences, max rel {worst:.2e}");
    // h = 1e-6: truncation h²|q̇|²/6 ~ 1e-11, rounding ε/h ~ 1e-10 relative.
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn damping_dissipates_beta_qd_k_qd() {
    let mut model = load_model("golfer.json");
    // Large for a shaft (real ones: ~1e-4 s) so that the dissipation is a sizeable part
    // of the power balance.
    let beta = 0.02;
    model.club.as_mut().unwrap().shaft.damping = beta;
    let mut hand = HandModel::new(&model);
    let n = hand.dof();
    let nj = hand.joint_dof();
    let k = hand.stiffness().unwrap().clone();
    let mut rng = Lcg(24);
    let h = 1e-6;
    let mut worst = 0.0f64;
    for _ in 0..30 {
        let (mut q, mut qd) = flexible_state(&model, &hand, &mut rng);
        // A realistic stretch (µm, not mm): the axial mode (≈ 5700 rad/s) would otherwise
        // dominate the Taylor path's truncation error, h² q⃛ ∝ h² ω³ q.
        q[nj] *= 1e-3;
        qd[nj] *= 1e-3;
        let mut tau = rng.vec(nj, 50.0);
        tau.extend(vec![0.0; n - nj]);
        let qdd = accelerations(&mut hand, &q, &qd, &tau);
        let at = |s: f64| {
            let qs: Vec<f64> = (0..n).map(|i| q[i] + s * qd[i] + 0.5 * s * s * qdd[i]).collect();
            let vs: Vec<f64> = (0..n).map(|i| qd[i] + s * qdd[i]).collect();
            (qs, vs)
        };
        let (qp, vp) = at(h);
        let (qm, vm) = at(-h);
        let rate = (hand.energy(&qp, &vp) - hand.energy(&qm, &vm)) / (2.0 * h);
        let vf = DVector::from_column_slice(&qd[nj..]);
        let dissipation = beta * vf.dot(&(&k * &vf));
        let power: f64 = tau.iter().zip(&qd).map(|(t, v)| t * v).sum::<f64>() - dissipation;
        let scale = max_abs(tau.iter().zip(&qd).map(|(t, v)| t * v)).max(dissipation);
        worst = worst.max((rate - power).abs() / scale);
        // The check can see the damping: it is well above the tolerance of the balance.
        assert!(dissipation > 1e-3 * scale, "{dissipation} vs {scale}");
    }
    eprintln!("damped flexible golfer: dE/dt vs τ·q̇ − β q̇ᵀKq̇, max rel {worst:.2e}");
    // Second-order Taylor path, h = 1e-6: the truncation O(h²|q⃛|) is set by the shaft's
    // bending and twist modes (q⃛ ~ ω³ q with ω ≈ 200–430 rad/s on cm deformations):
    // measured 1.5e-7; rounding ε|E|/(h·power) ~ 1e-9. The dissipation is ≥ 1e-3 of the
    // scale, so a missing or doubled damping term would fail by two orders of magnitude.
    assert!(worst < 1e-5, "{worst:e}");
}

#[test]
fn flexible_golfer_free_motion_conserves_energy() {
    let model = load_model("golfer.json");
    assert_eq!(model.club.as_ref().unwrap().shaft.damping, 0.0);
    let mut hand = HandModel::new(&model);
    let (n, nj) = (hand.dof(), hand.joint_dof());
    // Highest clamped frequency of the shaft (the axial mode) sets the step.
    let m = mass_matrix(&mut hand, &vec![0.0; n]);
    let mf = m.view((nj, nj), (n - nj, n - nj)).into_owned();
    let freqs: Vec<f64> =
        generalized_eigenvalues(&mf, hand.stiffness().unwrap()).iter().map(|l| l.sqrt()).collect();
    let omega_max = freqs[freqs.len() - 1];
    // ω_max dt ≈ 0.28: RK4's energy error per step ~ (ω dt)⁶ on the (barely excited) axial
    // mode. Measured drift over 0.5 s: 1.6e-10 at dt = 2e-5, 1.5e-8 at 5e-5, 1.6e-7 at 1e-4.
    let dt: f64 = 5e-5;
    let duration = 0.5;
    // Top of the backswing, the shaft undeformed and at rest, the joints moving so that
    // every coupling term is exercised; gravity then sets the shaft vibrating.
    let mut q: Vec<f64> = model.initial_state.angles.clone();
    q.extend(vec![0.0; n - nj]);
    let mut qd = vec![2.0, -3.0, 4.0, 5.0];
    qd.extend(vec![0.0; n - nj]);
    let e0 = hand.energy(&q, &qd);
    let steps = (duration / dt).round() as usize;
    let (mut drift, mut kinetic_max, mut tip_max) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..steps {
        free_rk4_step(&mut hand, &mut q, &mut qd, dt);
        let e = hand.energy(&q, &qd);
        drift = drift.max((e - e0).abs());
        kinetic_max = kinetic_max.max(e - hand.energy(&q, &vec![0.0; n]));
        tip_max = tip_max.max(hand.tip_deflection(&q));
    }
    let rel = drift / e0.abs().max(kinetic_max);
    eprintln!(
        "flexible golfer, RK4 dt = {dt:e} s ({steps} steps, {duration} s): clamped shaft frequencies \
         {:?} rad/s (ω_max dt = {:.3}); energy drift {rel:.2e} of max(|E0| = {:.3} J, T_max = \
         {kinetic_max:.3} J); largest tip deflection {:.2} mm",
        freqs.iter().map(|w| (w * 10.0).round() / 10.0).collect::<Vec<_>>(),
        omega_max * dt,
        e0.abs(),
        tip_max * 1e3
    );
    // Measured on deliberate errors: half the Coriolis term of the shaft nodes drifts by
    // 2e-3, a dropped ½Ωᵀ∂(RJRᵀ)Ω or a sign error in the q̈-free ω̇_rel (section rotary
    // inertia is small) by 1e-5 and 6e-6; 1e-6 catches these and leaves a 70× margin over
    // RK4's own drift. Power-free errors (a dropped Γ_k) conserve energy: the Lagrange
    // test catches those.
    assert!(rel < 1e-6, "energy drift {rel:e}");
}

#[test]
fn empty_basis_reproduces_lumped_rigid_club() {
    let mut model = load_model("golfer.json");
    model.club.as_mut().unwrap().basis = BasisSpec::rigid();
    let mut beam = HandModel::new(&model);
    let mut lumped =
        HandModel::with_options(&model, HandOptions { lumped_club: true, ..Default::default() });
    assert_eq!(beam.dof(), 4);
    assert_eq!(lumped.dof(), 4);
    let mut rng = Lcg(25);
    let (mut wm, mut wf, mut we, mut wc) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..200 {
        let q = rng.vec(4, std::f64::consts::PI);
        let qd = rng.vec(4, 20.0);
        let tau = rng.vec(4, 100.0);
        wm = wm.max(rel_err(
            mass_matrix(&mut beam, &q).as_slice(),
            mass_matrix(&mut lumped, &q).as_slice(),
        ));
        wf = wf.max(rel_err(
            forces(&mut beam, &q, &qd, &tau).as_slice(),
            forces(&mut lumped, &q, &qd, &tau).as_slice(),
        ));
        let kinetic = lumped.energy(&q, &qd) - lumped.energy(&q, &[0.0; 4]);
        we = we.max((beam.energy(&q, &qd) - lumped.energy(&q, &qd)).abs() / kinetic);
        let (a, b) = (beam.clubhead(&q, &qd).unwrap(), lumped.clubhead(&q, &qd).unwrap());
        let flat = |c: &swing_tests::hand::HandClubhead| -> Vec<f64> {
            [
                c.position,
                c.velocity,
                c.angular_velocity,
                c.face_centre,
                c.face_centre_velocity,
                c.face_normal,
            ]
            .iter()
            .flat_map(|v| [v.x, v.y, v.z])
            .chain(c.orientation.iter().copied())
            .collect()
        };
        wc = wc.max(rel_err(&flat(&a), &flat(&b)));
        assert_eq!(beam.tip_deflection(&q), 0.0);
    }
    eprintln!(
        "empty basis vs lumped rigid club: M {wm:.2e}, f {wf:.2e}, energy {we:.2e}, clubhead {wc:.2e}"
    );
    // Same integrals (quadrature exact in both), different summation: rounding only.
    for (what, err) in [("M", wm), ("f", wf), ("energy", we), ("clubhead", wc)] {
        assert!(err < 1e-12, "{what}: {err:e}");
    }
}

#[test]
fn quadrature_order_is_exact() {
    // More nodes than the rule chosen from the basis change nothing beyond rounding: the
    // chosen rule integrates every integrand exactly (for the default basis and for a long
    // one). A rule far too small must show, or the comparison would prove nothing. (The
    // degree bound is conservative: the highest-degree terms carry ε⁴ ρI and vanish below
    // rounding of M long before the rule becomes inexact, measured: 10 of the 14 default
    // nodes and 20 of the 30 long-basis nodes already agree to 1e-15.)
    const FEW: usize = 6;
    let mut rng = Lcg(28);
    for (stretch, twist, bend) in
        [(&[1][..], &[1][..], &[2, 3][..]), (&[1, 2], &[1, 2, 3], &[2, 3, 4, 5, 6])]
    {
        let mut model = load_model("golfer.json");
        model.club.as_mut().unwrap().basis = basis(stretch, twist, bend, bend);
        let mut exact = HandModel::new(&model);
        let nodes = exact.shaft_nodes().unwrap();
        let with = |n: usize| HandOptions { shaft_nodes: Some(n), ..Default::default() };
        let mut more = HandModel::with_options(&model, with(nodes + 7));
        let mut fewer = HandModel::with_options(&model, with(FEW));
        let (mut worst_more, mut worst_fewer) = (0.0f64, 0.0f64);
        for _ in 0..20 {
            // Large deformations (0.1) so that the high-degree terms matter.
            let nj = exact.joint_dof();
            let mut q = rng.vec(nj, 3.0);
            q.extend(rng.vec(exact.flexible_dof(), 0.1));
            let qd = rng.vec(q.len(), 5.0);
            let tau = vec![0.0; q.len()];
            for (other, worst) in [(&mut more, &mut worst_more), (&mut fewer, &mut worst_fewer)] {
                let m = rel_err(
                    mass_matrix(other, &q).as_slice(),
                    mass_matrix(&mut exact, &q).as_slice(),
                );
                let f = rel_err(
                    forces(other, &q, &qd, &tau).as_slice(),
                    forces(&mut exact, &q, &qd, &tau).as_slice(),
                );
                let e = (other.energy(&q, &qd) - exact.energy(&q, &qd)).abs()
                    / exact.energy(&q, &qd).abs();
                *worst = worst.max(m).max(f).max(e);
            }
        }
        eprintln!(
            "basis {stretch:?}/{twist:?}/{bend:?}: {nodes} nodes; vs {} nodes max rel diff \
             {worst_more:.1e}, vs {FEW} nodes {worst_fewer:.1e}",
            nodes + 7
        );
        assert!(worst_fewer > 1e-10, "{FEW} nodes should be inexact: {worst_fewer:e}");
        // Both exact: rounding of sums of ~20–40 terms.
        assert!(worst_more < 1e-12, "{worst_more:e}");
    }
}

#[test]
fn flexible_hot_path_does_not_allocate() {
    let model = load_model("golfer.json");
    let mut hand = HandModel::new(&model);
    let n = hand.dof();
    let mut rng = Lcg(26);
    let (q, qd) = flexible_state(&model, &hand, &mut rng);
    let tau = rng.vec(n, 50.0);
    let mut m = DMatrix::zeros(n, n);
    let mut f = DVector::zeros(n);
    let mut jac = DMatrix::zeros(3, n);
    let before = allocations();
    for _ in 0..20 {
        hand.mass_matrix(&q, &mut m);
        hand.forces(&q, &qd, &tau, &mut f);
        hand.inverse_dynamics(&q, &qd, &tau, &mut f);
        std::hint::black_box(hand.energy(&q, &qd));
        std::hint::black_box(hand.clubhead(&q, &qd));
        std::hint::black_box(hand.tip_deflection(&q));
        hand.centroid_jacobian(&q, 0.5, &mut jac);
    }
    assert_eq!(allocations() - before, 0);
}
