//! The swing's forward sensitivities against central differences of tight solves: the
//! derivatives of the impact time, the clubhead speed, the face angle and the largest tip
//! deflection along every timing, for the flexible blue shaft (Rosenbrock–W sensitivities) and
//! the rigid club (Dormand–Prince).

use std::path::Path;

use generated::Club;
use generated::models::{golfer_blue, golfer_rigid};
use runtime::integrate::Options;
use runtime::metrics::ImpactMetrics;
use runtime::swing::{Method, Swing, SwingResult};

fn model() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

/// Near the blue shaft's optimum, every timing moved off its bounds so that both sides of a
/// central difference are valid timings.
const TIMINGS: [f64; 8] = [0.005, 0.338776, 0.032311, 0.253137, 0.078360, 0.09, 0.002, 0.007942];

/// What the derivatives are checked on: impact time (s), speed (m/s), face angle (rad),
/// largest tip deflection (m).
fn readings<const N: usize>(r: &SwingResult<N>, address: &[f64; 3]) -> [f64; 4] {
    let m = ImpactMetrics::new(&r.clubhead, address);
    [r.impact_time, m.speed, m.face_angle, r.max_tip_deflection_m]
}

/// Checks the sensitivities of `swing`'s own method, solved at `rtol` (the sensitivities ten
/// times more loosely).
fn check<S: Club<N>, const N: usize, const M: usize>(
    swing: Swing<S, N, M>,
    rtol: f64,
    label: &str,
) {
    let address = swing.address().face_centre;
    let sensitive = swing
        .simulate_with_sensitivities(&TIMINGS, &Options { rtol, ..Options::default() })
        .expect("the sensitivities solve");
    println!(
        "{label}: sensitivity solve {} steps, {} right-hand sides",
        sensitive.swing.steps(),
        sensitive.swing.stats.rhs_evaluations
    );
    let simulator = swing.simulator();
    let [speed, face] = sensitive.readout_gradients(|q, u| {
        let mut head = generated::ClubheadState::default();
        simulator.clubhead(q, u, &mut head);
        let m = ImpactMetrics::new(&head, &address);
        [m.speed, m.face_angle]
    });
    let gradients =
        [sensitive.impact_time.clone(), speed, face, sensitive.max_tip_deflection.clone()];
    // The references: Dormand–Prince at rtol 1e-11, 20 µs either side of each timing (at
    // 0.1 ms the differences' own truncation error is five times larger than what is checked).
    let tight = swing.with_method(Method::DormandPrince);
    let options = Options { rtol: 1e-11, atol: 1e-13, ..Options::default() };
    let fly = |t: &[f64]| readings(&tight.simulate_with(t, &options).expect("flies"), &address);
    let centre = fly(&TIMINGS);
    let own = readings(&sensitive.swing, &address);
    for (r, (a, b)) in own.iter().zip(&centre).enumerate() {
        assert!((a - b).abs() <= 1e-6 * b.abs().max(1e-3), "{label} reading {r}: {a} vs {b}");
    }
    let delta = 2e-5;
    let mut differences = [[0.0; 8]; 4];
    for k in 0..TIMINGS.len() {
        let (mut up, mut down) = (TIMINGS, TIMINGS);
        up[k] += delta;
        down[k] -= delta;
        let (a, b) = (fly(&up), fly(&down));
        for r in 0..4 {
            differences[r][k] = (a[r] - b[r]) / (2.0 * delta);
        }
    }
    let names = ["impact time", "speed", "face angle", "tip deflection"];
    // Relative to the largest slope: the deflection's is that of a maximum over the swing,
    // refined by a search of its own on each side.
    let bounds = [1e-5, 1e-5, 1e-5, 2e-4];
    for r in 0..4 {
        let scale = differences[r].iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        let worst =
            (0..8).map(|k| (gradients[r][k] - differences[r][k]).abs()).fold(0.0_f64, f64::max);
        println!(
            "{label} {}: worst |sensitivity − difference| {worst:.2e} of {scale:.2e}",
            names[r]
        );
        assert!(
            worst <= bounds[r] * scale,
            "{label} {}: sensitivities {:?} against differences {:?}",
            names[r],
            gradients[r],
            differences[r]
        );
    }
}

#[test]
fn the_rigid_clubs_sensitivities_are_the_swings_slopes() {
    let swing: runtime::swing::RigidSwing =
        Swing::new(golfer_rigid::Simulator, &model()).expect("builds");
    check(swing, 1e-10, "rigid");
}

#[test]
fn the_blue_shafts_sensitivities_are_the_swings_slopes() {
    let swing: Swing<_, { golfer_blue::DOF }, { 2 * golfer_blue::DOF }> =
        Swing::new(golfer_blue::Simulator, &model()).expect("builds");
    check(swing, 1e-9, "blue");
}
