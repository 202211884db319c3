//! The spec sheet's figures against closed forms on the uniform test tube
//! (`model-spec/models/shafts/uniform.json`: EI = 100 N·m², GJ = 80 N·m², ρA = 0.0755 kg/m,
//! L = 0.91 m), and the frequency's convergence with the mesh on the shipped shafts.

use std::path::Path;

use model_spec::{Polynomial, Shaft};
use runtime::spec_sheet::{
    BeamProfile, CLAMP_LENGTH_M, DEFAULT_ELEMENTS, SpecSheetError, TIP_MASS_KG, TORQUE_TEST_NM,
    spec_sheet,
};

fn shaft(name: &str) -> Shaft {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../model-spec/models/shafts")
        .join(format!("{name}.json"));
    model_spec::load_shaft(&path).expect("a shipped shaft file loads")
}

/// The uniform tube as the Euler–Bernoulli beam: no rotary inertia of the sections.
fn euler_bernoulli_tube() -> BeamProfile {
    BeamProfile {
        rotary_inertia_kg_m: Polynomial::new(vec![0.0]),
        ..BeamProfile::of(&shaft("uniform"))
    }
}

/// The lowest root β = kℓ of the clamped–free Euler–Bernoulli beam with a tip point mass,
/// 1 + cos β cosh β + μ β (cos β sinh β − sin β cosh β) = 0 with μ = m_tip/(ρAℓ) (model
/// reference sec. 4, the tip inertia j = 0), by bisection after a scan for the first sign
/// change from β = 0, where the left side is 2.
fn tip_mass_root(mu: f64) -> f64 {
    let f = |b: f64| 1.0 + b.cos() * b.cosh() + mu * b * (b.cos() * b.sinh() - b.sin() * b.cosh());
    let step = 1e-3;
    let mut hi = step;
    while f(hi) > 0.0 {
        hi += step;
    }
    let mut lo = hi - step;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// The closed-form frequency (Hz) of the tube clamped over `clamp` with `tip_mass` at the tip:
/// ω = β² √(EI/(ρA ℓ⁴)) on the free span ℓ.
fn closed_form_hz(clamp: f64, tip_mass: f64) -> f64 {
    let (ei, rho_a) = (100.0, 1510.0 * 5e-5);
    let span = 0.91 - clamp;
    let beta = tip_mass_root(tip_mass / (rho_a * span));
    beta * beta * (ei / (rho_a * span.powi(4))).sqrt() / std::f64::consts::TAU
}

#[test]
fn the_root_without_a_tip_mass_is_the_classical_one() {
    // 1.8751040687 (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1).
    assert!((tip_mass_root(0.0) - 1.875_104_068_7).abs() < 1e-9, "{}", tip_mass_root(0.0));
}

#[test]
fn frequency_with_a_tip_mass_matches_the_closed_form() {
    let tube = euler_bernoulli_tube();
    // The analyser's rig, no clamp with the same mass, and the bare cantilever (μ from 3.5 to 0).
    for (clamp, tip_mass) in [(CLAMP_LENGTH_M, TIP_MASS_KG), (0.0, TIP_MASS_KG), (0.0, 0.0)] {
        let fe = tube.first_bending_frequency_hz(clamp, tip_mass, DEFAULT_ELEMENTS).unwrap();
        let exact = closed_form_hz(clamp, tip_mass);
        // Cubic Hermite elements err as h⁴ in ω²: at 64 elements about 1e-11 for this smooth
        // first mode; 1e-9 leaves room for rounding in the eigen solve and the bisection.
        let error = (fe / exact - 1.0).abs();
        assert!(error < 1e-9, "clamp {clamp}, tip {tip_mass}: {fe} vs {exact} Hz ({error:e})");
    }
}

#[test]
fn rotary_inertia_lowers_the_frequency_slightly() {
    let rayleigh = BeamProfile::of(&shaft("uniform"));
    let f_r = rayleigh.first_bending_frequency_hz(CLAMP_LENGTH_M, TIP_MASS_KG, 64).unwrap();
    let f_eb = euler_bernoulli_tube().first_bending_frequency_hz(CLAMP_LENGTH_M, TIP_MASS_KG, 64);
    let drop = 1.0 - f_r / f_eb.unwrap();
    // Rotary inertia adds kinetic energy, so it lowers ω; its size is of the order of the
    // squared ratio of the section's radius of gyration (√(I/A) = 4.5 mm) to the span, 3e-5.
    assert!(drop > 0.0 && drop < 1e-4, "{drop:e}");
}

#[test]
fn frequency_converges_as_the_fourth_power_of_the_element_size() {
    for name in ["green", "orange", "red", "blue"] {
        let profile = BeamProfile::of(&shaft(name));
        let f: Vec<f64> = [4, 8, 16, 32, 64, 128]
            .iter()
            .map(|&n| profile.first_bending_frequency_hz(CLAMP_LENGTH_M, TIP_MASS_KG, n).unwrap())
            .collect();
        let changes: Vec<f64> = f.windows(2).map(|w| (w[1] - w[0]).abs() / w[1]).collect();
        // h⁴: each halving of the elements cuts the change by about 16 (measured 9 to 18 from
        // 8 to 64 elements, blue's tuned profile the least regular; from 64 on, rounding takes
        // over). h² would give 4, h⁶ 64.
        for c in changes.windows(2).skip(1).take(2) {
            let ratio = c[0] / c[1];
            assert!((8.0..24.0).contains(&ratio), "{name}: {f:?}: ratio {ratio}");
        }
        // The default mesh's error, bounded by its change to 128 elements: measured at most
        // 9e-9 (blue, 4e-6 cpm); 2e-8 is the bound the default's documentation states.
        assert_eq!(DEFAULT_ELEMENTS, 64);
        let default_error = changes[4];
        assert!(default_error < 2e-8, "{name}: {f:?}: {default_error:e}");
    }
}

#[test]
fn twist_mass_and_balance_point_of_the_tube() {
    let tube = BeamProfile::of(&shaft("uniform"));
    let span = 0.91 - CLAMP_LENGTH_M;
    let twist = tube.twist_rad(TORQUE_TEST_NM, CLAMP_LENGTH_M, 4).unwrap();
    // φ = T ℓ / GJ; the quadrature of a constant is exact up to rounding (1e-15 per point).
    let exact = TORQUE_TEST_NM * span / 80.0;
    assert!((twist / exact - 1.0).abs() < 1e-13, "{twist} vs {exact}");
    let mass = 1510.0 * 5e-5 * 0.91;
    assert!((tube.mass_kg() / mass - 1.0).abs() < 1e-14, "{}", tube.mass_kg());
    assert!((tube.balance_point_m() - 0.455).abs() < 1e-15, "{}", tube.balance_point_m());
    assert!((TORQUE_TEST_NM - 1.355_817_948_331_400_4).abs() < 1e-15);
}

#[test]
fn bend_point_of_the_tube_is_at_mid_length_under_the_euler_load() {
    let bend = euler_bernoulli_tube().bend_point(DEFAULT_ELEMENTS).unwrap();
    // Pinned–pinned buckling: w = sin(πx/L) under P = π² EI / L². The apex sits on the
    // middle node by symmetry, so it is exact; the load errs as h⁴, measured 8e-9 on the
    // default mesh (the sine has twice the first clamped mode's curvature variation).
    let euler = std::f64::consts::PI.powi(2) * 100.0 / 0.91f64.powi(2);
    assert!((bend.critical_load_n / euler - 1.0).abs() < 2e-8, "{bend:?} vs {euler}");
    assert!((bend.from_butt_m - 0.455).abs() < 1e-12, "{bend:?}");
}

#[test]
fn bend_point_moves_toward_the_softer_end() {
    // EI falling linearly from 200 to 50 N·m²: the bow's apex shifts toward the soft tip.
    let tapered = BeamProfile {
        bending_stiffness_nm2: Polynomial::new(vec![200.0, -150.0]),
        ..euler_bernoulli_tube()
    };
    let bend = tapered.bend_point(DEFAULT_ELEMENTS).unwrap();
    assert!(bend.from_butt_m > 0.5 * 0.91 + 0.02, "{bend:?}");
}

/// The shipped shafts with the butt clamped at the hands (no clamp length) and 205 g at the
/// tip against the measurement notes' own shooting solve of the same models: blue 344, green
/// 325, red 321, orange 308 cpm, given to whole cpm (ours: 344.66, 325.34, 321.24, 307.99, so
/// the notes truncate or their solve errs by under 1 cpm); and the twist under 1 ft·lbf over
/// the whole 0.91 m against the notes' 4.7–5.5° for the four (to 0.05°, their rounding).
#[test]
fn shipped_shafts_agree_with_the_measurement_notes() {
    for (name, cpm) in [("blue", 344.0), ("green", 325.0), ("red", 321.0), ("orange", 308.0)] {
        let profile = BeamProfile::of(&shaft(name));
        let f = profile.first_bending_frequency_hz(0.0, TIP_MASS_KG, DEFAULT_ELEMENTS).unwrap();
        assert!((60.0 * f - cpm).abs() < 1.0, "{name}: {} cpm vs {cpm}", 60.0 * f);
        let twist = profile.twist_rad(TORQUE_TEST_NM, 0.0, DEFAULT_ELEMENTS).unwrap();
        let degrees = twist.to_degrees();
        assert!((4.65..5.55).contains(&degrees), "{name}: {degrees} deg");
    }
}

#[test]
fn a_shaft_too_short_for_the_stations_is_refused() {
    let short = Shaft { length: 0.25, ..shaft("uniform") };
    assert_eq!(
        spec_sheet(&short),
        Err(SpecSheetError::TooShort { length_m: 0.25, min_length_m: 0.3 })
    );
}
