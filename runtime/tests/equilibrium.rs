//! The flexible shafts' initial state: static equilibrium under gravity at the top of the
//! backswing with the joints held (model reference section 5).

use std::path::Path;

use generated::Club;
use generated::models::{golfer_blue, golfer_green, golfer_orange, golfer_red, golfer_rigid};
use runtime::equilibrium::{EquilibriumError, EquilibriumOptions, static_equilibrium};
use runtime::swing::Swing;

fn model() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

/// Checks one flexible simulator: the swing starts in equilibrium, the residual of the emitted
/// forces is at the tolerance, and the sag is a few millimetres. Returns the sag (m).
fn check<S: Club<10> + Copy>(simulator: S, shaft: &str) -> f64 {
    let model = model();
    let swing = Swing::<S, 10, 20>::new(simulator, &model).expect("the swing builds");
    let e = *swing.equilibrium().expect("a flexible shaft starts in equilibrium");
    let (q0, u0) = swing.initial_state();
    assert_eq!(q0, e.q);
    assert_eq!(u0, [0.0; 10]);
    // The joints are held at the model file's angles.
    for (q, deg) in q0[..4].iter().zip([-90.0, -100.0, 0.0, -90.0_f64]) {
        assert!((q - deg.to_radians()).abs() < 1e-15, "joint moved: {q}");
    }
    // An independent evaluation of the residual: the flexible rows of f at rest, no torques.
    let mut f = [0.0; 10];
    simulator.forces(&q0, &[0.0; 10], &[0.0; 10], &mut f);
    let residual = f[4..].iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    assert!(e.load > 0.1, "gravity loads the shaft: {} ", e.load);
    assert_eq!(residual, e.residual);
    assert!(residual <= 1e-12 * e.load, "residual {residual:e} for a load of {}", e.load);
    // Newton on a nearly linear f: a handful of iterations, not the limit.
    assert!(e.iterations <= 5, "{} iterations", e.iterations);
    let sag = swing.initial_tip_deflection();
    assert_eq!(sag, simulator.tip_deflection(&q0));
    // Against linear statics of the clamped shaft under its own weight and the head's
    // ([`linear_sag`]): the two-term Ritz basis and the geometric nonlinearity (micro-strains)
    // are all that differ.
    let (estimate, point_load) = linear_sag(shaft, &model, &q0);
    let ratio = sag / estimate;
    eprintln!(
        "{shaft}: sag {:.3} mm, linear statics {:.3} mm (ratio {ratio:.4}), tip point load \
         alone {:.3} mm",
        sag * 1e3,
        estimate * 1e3,
        point_load * 1e3
    );
    // The two cubic shapes per plane make the shaft a little stiffer than the tapered beam
    // (measured: 0.975–0.992 of the linear sag), never more compliant. Leaving out the
    // shaft's own weight (12 % of the sag) or the head's offset from the tip fails.
    assert!(
        (0.96..=1.0 + 1e-6).contains(&ratio),
        "{shaft}: sag {sag} m, linear statics {estimate} m"
    );
    sag
}

/// The tip deflection of the clamped shaft by linear statics (unit-load method), and the part
/// of a point load m g⊥ at the tip for comparison (m). In the grip's axes e1 (along the shaft),
/// e2 (toe), e3 (behind the face) at the top of the backswing, gravity g has components gᵢ;
/// the head's weight m g acts at its CM, (L + a) e1 + b e2 + c e3, and the shaft's weight
/// ρA(x) g at each section. The bending moments at x of the loads beyond it give
/// v″ = [Σ (xₚ − x) F₂ − b F₁] / EI and w″ = [Σ (xₚ − x) F₃ − c F₁] / EI, and the tip moves
/// v(L) = ∫ v″ (L − x) dx across the shaft (likewise w); the sag is |(v, w)|. Midpoint rule on
/// 4000 intervals (smooth integrands: error ~1e-7 relative).
fn linear_sag(shaft: &str, model: &model_spec::Model, q0: &[f64; 10]) -> (f64, f64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../model-spec/models/shafts/{shaft}.json"));
    let shaft = model_spec::load_shaft(&path).expect("the shaft loads");
    let head = &model.club.as_ref().expect("the golfer has a club").clubhead;
    let mut grip = generated::ClubheadState::default();
    let joints: [f64; 4] = std::array::from_fn(|i| q0[i]);
    golfer_rigid::Simulator.clubhead(&joints, &[0.0; 4], &mut grip);
    let axis = |k: usize| [grip.orientation[0][k], grip.orientation[1][k], grip.orientation[2][k]];
    let gravity = model.gravity;
    let g: [f64; 3] = std::array::from_fn(|k| (0..3).map(|r| axis(k)[r] * gravity[r]).sum());
    let (m, [a, b, c]) = (head.mass, head.com);
    let l = shaft.length;
    let n = 4000;
    let dx = l / n as f64;
    let at = |x: f64| x / l;
    let weight = |x: f64| shaft.density * shaft.area.eval(at(x));
    // The shaft's weight beyond x and its moment arm sum about x, ∫ₓᴸ (s − x) ρA(s) ds,
    // carried from the tip inward: first the half interval at the tip.
    let mut beyond = weight(l - dx / 4.0) * dx / 2.0;
    let mut first_moment = beyond * dx / 4.0;
    let (mut v, mut w) = (0.0, 0.0);
    for k in (0..n).rev() {
        let x = (k as f64 + 0.5) * dx;
        if k + 1 < n {
            let piece = weight(x + dx / 2.0) * dx;
            first_moment += beyond * dx + piece * dx / 2.0;
            beyond += piece;
        }
        let ei = shaft.youngs_modulus.eval(at(x)) * shaft.second_moment.eval(at(x));
        let arm = l + a - x;
        let curvature_v = (arm * m * g[1] + first_moment * g[1] - b * m * g[0]) / ei;
        let curvature_w = (arm * m * g[2] + first_moment * g[2] - c * m * g[0]) / ei;
        v += curvature_v * (l - x) * dx;
        w += curvature_w * (l - x) * dx;
    }
    let g_across = g[1].hypot(g[2]);
    let point: f64 = (0..n)
        .map(|k| {
            let x = (k as f64 + 0.5) * dx;
            let ei = shaft.youngs_modulus.eval(at(x)) * shaft.second_moment.eval(at(x));
            (l - x).powi(2) / ei * dx
        })
        .sum();
    (v.hypot(w), m * g_across * point)
}

#[test]
fn flexible_shafts_start_in_static_equilibrium_with_a_few_millimetres_of_sag() {
    let sags = [
        check(golfer_green::Simulator, "green"),
        check(golfer_orange::Simulator, "orange"),
        check(golfer_red::Simulator, "red"),
        check(golfer_blue::Simulator, "blue"),
    ];
    eprintln!("tip sag (m): green, orange, red, blue = {sags:?}");
}

#[test]
fn the_rigid_club_has_no_flexible_coordinate_to_solve() {
    let swing = Swing::<_, 4, 8>::new(golfer_rigid::Simulator, &model()).unwrap();
    assert!(swing.equilibrium().is_none());
    assert_eq!(swing.initial_tip_deflection(), 0.0);
    let q = [0.1, 0.2, 0.3, 0.4];
    let e = static_equilibrium(&golfer_rigid::Simulator, &q, 4, &EquilibriumOptions::default())
        .unwrap();
    assert_eq!((e.q, e.iterations, e.residual), (q, 0, 0.0));
}

#[test]
fn bad_settings_are_typed_errors() {
    let q = [0.0; 10];
    let sim = golfer_blue::Simulator;
    assert_eq!(
        static_equilibrium(&sim, &q, 11, &EquilibriumOptions::default()),
        Err(EquilibriumError::InvalidRange { first: 11, coordinates: 10 })
    );
    let options = EquilibriumOptions { step: 0.0, ..EquilibriumOptions::default() };
    assert!(matches!(
        static_equilibrium(&sim, &q, 4, &options),
        Err(EquilibriumError::InvalidOption { name: "step", .. })
    ));
    // Without iterations Newton cannot leave the undeformed guess.
    let options = EquilibriumOptions { max_iterations: 0, ..EquilibriumOptions::default() };
    assert!(matches!(
        static_equilibrium(&sim, &q, 4, &options),
        Err(EquilibriumError::NotConverged { iterations: 0, .. })
    ));
}
