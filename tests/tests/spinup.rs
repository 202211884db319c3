//! Spin-up of a rotating cantilever (Kane, Ryan & Banerjee 1987; model reference sec. 4):
//! the hub's rate rises smoothly to Ωs over T; with the foreshortening term the in-plane tip
//! deflection stays bounded and returns near zero, without it the beam diverges once Ω
//! passes its first natural frequency (3.80 rad/s).

use generated::Multibody;
use generated::models::{spinup, spinup_no_foreshortening};
use runtime::drive::Drives;
use runtime::dynamics::StateSpace;

const T: f64 = 15.0;
const DOF: usize = spinup::DOF;

/// The hub's prescribed motion, from the model file's `drives` (spin-up to 6 rad/s over T).
fn hub_drive() -> Drives {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/spinup.json");
    let drives = Drives::new(&model_spec::load_model(&path).expect("the spin-up model loads"));
    assert!(!drives.is_empty(), "the spin-up model drives its hub");
    drives
}

/// The first bending frequency of the clamped beam, 1.8751² √(EI/ρAL⁴) with EI = 1.4e4 N·m²,
/// ρA = 1.2 kg/m, L = 10 m (the benchmark's, `spinup_beam.json`).
const FIRST_FREQUENCY: f64 = 3.516_015_268 * 1.080_123_449_734_643_2;

/// The hub's rate of Kane et al.'s spin-up, Ω(t) = (Ωs/T)(t − (T/2π) sin(2πt/T)), Ωs = 6 rad/s.
fn hub_rate(t: f64) -> f64 {
    let phase = 2.0 * std::f64::consts::PI * t / T;
    6.0 / T * (t - T / (2.0 * std::f64::consts::PI) * phase.sin())
}

/// The quasi-static in-plane lag at time t (m): the hub's angular acceleration
/// α = (Ωs/T)(1 − cos 2πt/T) loads the beam with −ρA α x, whose static tip deflection is
/// 11 ρA α L⁵ / (120 EI) (a load rising linearly to ρA α L at the free end), reduced by the spin's stiffening of the first in-plane mode,
/// ω² = ω₁² + (κ − 1) Ω² with Southwell coefficient κ = 1.193 (uniform cantilever, no hub
/// radius).
fn quasi_static_lag(t: f64) -> f64 {
    let alpha = 6.0 / T * (1.0 - (2.0 * std::f64::consts::PI * t / T).cos());
    let (rho_a, ei, l): (f64, f64, f64) = (1.2, 1.4e4, 10.0);
    let static_lag = -11.0 * rho_a * alpha * l.powi(5) / (120.0 * ei);
    let w1 = FIRST_FREQUENCY * FIRST_FREQUENCY;
    static_lag * w1 / (w1 + 0.193 * hub_rate(t).powi(2))
}

/// In-plane tip deflection v(L) = Σ bend_toe amplitudes, sampled every 0.05 s to `end`;
/// `None` once the equations stop being finite or positive definite.
fn simulate<S: Multibody<DOF> + Copy>(sim: S, end: f64) -> Vec<(f64, f64)> {
    let names = sim.coordinates();
    let bend: Vec<usize> = (0..DOF).filter(|&i| names[i].starts_with("shaft_bend_toe")).collect();
    let sys = StateSpace::new(sim);
    let tau = [0.0; DOF];
    let drive = hub_drive();
    let rhs = |t: f64, q: &[f64; DOF], u: &[f64; DOF]| {
        let mut driven = [(0, 0.0); DOF];
        let n = drive.accelerations(t, &mut driven);
        sys.accelerations_driven(q, u, &tau, &driven[..n]).map(|a| (*u, a))
    };
    let (mut q, mut u) = ([0.0; DOF], [0.0; DOF]);
    // The stiffest Ritz mode is axial, ~2.4e3 rad/s: h = 2e-4 s keeps RK4 well inside its
    // stability limit (ω h < 2.8).
    let h = 2e-4;
    let steps = (end / h).round() as usize;
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        let shift = |x: &[f64; DOF], d: &[f64; DOF], s: f64| -> [f64; DOF] {
            std::array::from_fn(|i| x[i] + s * d[i])
        };
        let step = (|| {
            let (k1q, k1u) = rhs(t, &q, &u)?;
            let (k2q, k2u) =
                rhs(t + h / 2.0, &shift(&q, &k1q, h / 2.0), &shift(&u, &k1u, h / 2.0))?;
            let (k3q, k3u) =
                rhs(t + h / 2.0, &shift(&q, &k2q, h / 2.0), &shift(&u, &k2u, h / 2.0))?;
            let (k4q, k4u) = rhs(t + h, &shift(&q, &k3q, h), &shift(&u, &k3u, h))?;
            let mut q2 = q;
            let mut u2 = u;
            for i in 0..DOF {
                q2[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
                u2[i] += h / 6.0 * (k1u[i] + 2.0 * k2u[i] + 2.0 * k3u[i] + k4u[i]);
            }
            Ok::<_, runtime::dynamics::DynamicsError>((q2, u2))
        })();
        match step {
            Ok((q2, u2)) if q2.iter().all(|x| x.is_finite() && x.abs() < 1e3) => (q, u) = (q2, u2),
            _ => break,
        }
        if k % 250 == 0 {
            out.push((t, bend.iter().map(|&i| q[i]).sum()));
        }
    }
    out
}

#[test]
fn foreshortening_keeps_the_spin_up_bounded_and_its_absence_diverges() {
    let with = simulate(spinup::Simulator, 20.0);
    let without = simulate(spinup_no_foreshortening::Simulator, 20.0);
    let peak = with.iter().fold(0.0f64, |m, &(_, v)| m.max(v.abs()));
    let (t_lowest, lowest) =
        with.iter().fold((0.0, f64::INFINITY), |m, &(t, v)| if v < m.1 { (t, v) } else { m });
    let settled =
        with.iter().filter(|(t, _)| *t > T + 1.0).fold(0.0f64, |m, &(_, v)| m.max(v.abs()));
    let peak_without = without.iter().fold(0.0f64, |m, &(_, v)| m.max(v.abs()));
    let last_without = without.last().map_or(0.0, |p| p.0);
    let quasi_static = (0..=400).map(|k| quasi_static_lag(k as f64 * T / 400.0));
    let lag_estimate = quasi_static.fold(f64::INFINITY, f64::min);
    eprintln!(
        "with foreshortening: peak {peak:.3} m (v(L) = {lowest:.3} m at {t_lowest:.2} s; \
         quasi-static estimate {lag_estimate:.3} m), after T {settled:.4} m; without: peak \
         {peak_without:.2} m (simulated to {last_without:.2} s)"
    );
    assert_eq!(with.last().map(|p| p.0.round()), Some(20.0), "the bounded run completes");
    // The beam lags the hub (v < 0 for a positive spin) by what its stiffness, stiffened by
    // the spin, allows against the hub's angular acceleration: the spin-up is slow against
    // the 1.7 s period, so the quasi-static lag holds to a few per cent (Kane et al. report a
    // lag of a few tenths of a metre).
    assert_eq!(peak, -lowest, "the largest deflection is a lag");
    assert!(
        (lowest - lag_estimate).abs() < 0.05 * lag_estimate.abs(),
        "peak lag {lowest} m against the quasi-static {lag_estimate} m"
    );
    assert!(settled < 0.1 * peak, "back near zero after T: {settled} m");
    // Without the geometric stiffening the spin softens the beam, ω² = ω₁² − Ω², and the
    // deflection grows without bound once Ω passes ω₁ = 3.80 rad/s, not before.
    let departs = without.iter().find(|(_, v)| v.abs() > 10.0).map(|&(t, _)| t);
    let omega_at_departure = departs.map(hub_rate);
    eprintln!("without: |v(L)| passes 10 m at {departs:?} s, Ω = {omega_at_departure:?} rad/s");
    assert!(
        omega_at_departure.is_some_and(|w| w > FIRST_FREQUENCY && w < 1.25 * FIRST_FREQUENCY),
        "no divergence just past Ω = ω₁: {departs:?} s, Ω = {omega_at_departure:?}"
    );

    // Both curves as a figure; the divergent one clipped to the plot's range.
    let clipped: Vec<(f64, f64)> = without.iter().map(|&(t, v)| (t, v.clamp(-2.0, 2.0))).collect();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let [png, _svg] = runtime::plot::write_time_series(
        dir,
        "spinup",
        "Spin-up: in-plane tip deflection (m), Kane et al. 1987",
        "v(L) (m)",
        &[("with foreshortening", &with), ("without (clipped at ±2 m)", &clipped)],
    )
    .unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    eprintln!("wrote {}", png.display());
}
