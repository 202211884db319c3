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
    // Against the Ritz model's linear statics, derived here from the shaft file and the head
    // ([`ritz_statics`]): the tip's deflections toward the toe and toward the face are the sums
    // of the bending amplitudes (each shape ξᵏ is 1 at the tip).
    let [toe, face] = ritz_statics(shaft, &model, &q0);
    let deflections = [(q0[6] + q0[7], toe, "toe"), (q0[8] + q0[9], face, "face")];
    for (emitted, statics, plane) in deflections {
        let error = (emitted - statics) / statics;
        eprintln!(
            "{shaft}: sag {:.3} mm; toward the {plane} {:.4} mm, linear statics {:.4} mm \
             ({error:.1e})",
            sag * 1e3,
            emitted * 1e3,
            statics * 1e3
        );
        // What the statics leave out, the twist's coupling through the head's offsets and the
        // geometric nonlinearity, is measured at 1.2e-4 to 3.7e-4. Every term they keep is
        // larger than the bound: the shaft's weight is 12 % of the sag, the offsets' moments
        // under the axial part of gravity 0.8 %, the offset head's turning 0.19 % toward the
        // toe, the axial force's stiffness 0.07 %.
        assert!(error.abs() < 5e-4, "{shaft}, toward the {plane}: {emitted} m against {statics} m");
    }
    sag
}

/// The tip's deflections toward the toe and toward the face (m) of the clamped shaft's Ritz
/// model (the model's bending shapes φₖ = ξᵏ in each plane) under gravity, by linear statics
/// derived independently of the emitted equations: K η = F per plane. In the grip's axes e1
/// (along the shaft), e2 (toe), e3 (behind the face) at the top of the backswing gravity has
/// components g₁, g₂, g₃; the head (mass m) has its CM at (L + a) e1 + b e2 + c e3. For the
/// toe plane,
/// - K_ij = ∫ EI φᵢ″ φⱼ″ dx + ∫ N φᵢ′ φⱼ′ dx + k_θ φᵢ′(L) φⱼ′(L): bending; the axial force
///   N(x) = (m + the shaft's mass beyond x) g₁ through the foreshortening (a compression
///   softens); and k_θ = m (a g₁ + b g₂), the second-order potential of the offset head
///   turning with the tip's slope;
/// - F_i = ∫ ρA g₂ φᵢ dx + m [g₂ (φᵢ(L) + a φᵢ′(L)) − g₁ b φᵢ′(L)]: the shaft's and the head's
///   weight, the head's through its offsets;
///
/// and the same with g₃ and c for the face plane. Midpoint rule on 4000 intervals.
fn ritz_statics(shaft: &str, model: &model_spec::Model, q0: &[f64; 10]) -> [f64; 2] {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../model-spec/models/shafts/{shaft}.json"));
    let shaft = model_spec::load_shaft(&path).expect("the shaft loads");
    let club = model.club.as_ref().expect("the golfer has a club");
    let mut grip = generated::ClubheadState::default();
    let joints: [f64; 4] = std::array::from_fn(|i| q0[i]);
    golfer_rigid::Simulator.clubhead(&joints, &[0.0; 4], &mut grip);
    let axis = |k: usize| [grip.orientation[0][k], grip.orientation[1][k], grip.orientation[2][k]];
    let g: [f64; 3] = std::array::from_fn(|k| (0..3).map(|r| axis(k)[r] * model.gravity[r]).sum());
    let (m, [a, b, c]) = (club.clubhead.mass, club.clubhead.com);
    let (l, n) = (shaft.length, 4000);
    let dxi = 1.0 / n as f64;
    let planes = [(&club.basis.bend_toe, g[1], b), (&club.basis.bend_face, g[2], c)];
    planes.map(|(exponents, g_across, offset)| {
        let k: Vec<f64> = exponents.iter().map(|&k| f64::from(k)).collect();
        let size = k.len();
        let mut stiffness = nalgebra::DMatrix::<f64>::zeros(size, size);
        let mut load = nalgebra::DVector::<f64>::zeros(size);
        // The shaft's mass beyond the current section, carried from the tip inward.
        let mut beyond = 0.0;
        for s in (0..n).rev() {
            let xi = (s as f64 + 0.5) * dxi;
            let rho_a = shaft.density * shaft.area.eval(xi);
            let ei = shaft.youngs_modulus.eval(xi) * shaft.second_moment.eval(xi);
            let axial = (m + beyond + 0.5 * rho_a * l * dxi) * g[0];
            beyond += rho_a * l * dxi;
            for i in 0..size {
                load[i] += rho_a * g_across * xi.powf(k[i]) * l * dxi;
                for j in 0..size {
                    let (ki, kj) = (k[i], k[j]);
                    let bending = ki * (ki - 1.0) * kj * (kj - 1.0) * xi.powf(ki + kj - 4.0);
                    stiffness[(i, j)] += ei * bending / l.powi(3) * dxi
                        + axial * ki * kj * xi.powf(ki + kj - 2.0) / l * dxi;
                }
            }
        }
        // φₖ(L) = 1 and φₖ′(L) = k/L.
        let k_theta = m * (a * g[0] + offset * g_across);
        for i in 0..size {
            load[i] += m * (g_across * (1.0 + a * k[i] / l) - g[0] * offset * k[i] / l);
            for j in 0..size {
                stiffness[(i, j)] += k_theta * k[i] * k[j] / (l * l);
            }
        }
        let amplitudes = stiffness.lu().solve(&load).expect("the bending stiffness is regular");
        amplitudes.sum()
    })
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
