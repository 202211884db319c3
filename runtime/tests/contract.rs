//! The accuracy contract of a swing: what the user reads, flown by the default integrator, against
//! a tight solve of the same equations (Dormand–Prince 5(4) at rtol 1e-10), on a fixed set of
//! feasible swings: each shaft's optimum for both goals, random feasible timings, and swings
//! brought near the 0.15 m deflection limit.
//!
//! | what the user reads | bound |
//! |---|---|
//! | impact time | 1e-5 s |
//! | clubhead speed | 5e-3 m/s |
//! | attack, path, face angle and dynamic loft | 0.01° |
//! | largest tip deflection | 0.1 mm |
//! | carry | 5 cm |
//!
//! The bounds are about the last digit the CLI prints. Run with `--nocapture` to see the table
//! of worst errors that README shows.

use std::path::Path;

use generated::Club;
use generated::models::{golfer_blue, golfer_green, golfer_orange, golfer_red, golfer_rigid};
use runtime::integrate::Options;
use runtime::metrics::ImpactMetrics;
use runtime::study::Study;
use runtime::swing::{Method, Swing};

/// What the user reads of one swing.
#[derive(Debug, Clone, Copy)]
struct Readout {
    impact_time_s: f64,
    speed_mps: f64,
    attack_deg: f64,
    path_deg: f64,
    face_deg: f64,
    loft_deg: f64,
    max_tip_deflection_m: f64,
    carry_m: f64,
}

/// One metric of the contract: its name, its bound, and how to read it.
type Metric = (&'static str, f64, fn(&Readout) -> f64);

/// The metrics of the contract.
const METRICS: [Metric; 8] = [
    ("impact time (s)", 1e-5, |r| r.impact_time_s),
    ("clubhead speed (m/s)", 5e-3, |r| r.speed_mps),
    ("attack angle (°)", 0.01, |r| r.attack_deg),
    ("path angle (°)", 0.01, |r| r.path_deg),
    ("face angle (°)", 0.01, |r| r.face_deg),
    ("dynamic loft (°)", 0.01, |r| r.loft_deg),
    ("largest tip deflection (m)", 1e-4, |r| r.max_tip_deflection_m),
    ("carry (m)", 0.05, |r| r.carry_m),
];

fn model() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

/// Optimised timings of each simulator, for the clubhead objective and for carry (found by
/// `swingsim optimize` with Nelder–Mead; any optimum serves as a realistic swing here).
const OPTIMA: [(&str, [[f64; 8]; 2]); 5] = [
    (
        "green",
        [
            [0.002929, 0.293425, 0.033322, 0.246988, 0.077627, 0.078203, 0.0, 0.008089],
            [0.003358, 0.322940, 0.029292, 0.284600, 0.079562, 0.082110, 0.0, 0.007076],
        ],
    ),
    (
        "orange",
        [
            [0.014610, 0.367441, 0.028275, 0.237022, 0.076020, 0.077989, 0.002018, 0.008359],
            [0.000789, 0.5, 0.028026, 0.283165, 0.078916, 0.081306, 0.0, 0.006002],
        ],
    ),
    (
        "red",
        [
            [0.003622, 0.318541, 0.032320, 0.240219, 0.077127, 0.077823, 0.0, 0.007173],
            [0.002271, 0.287747, 0.025476, 0.282362, 0.078640, 0.081779, 0.0, 0.006293],
        ],
    ),
    (
        "blue",
        [
            [0.0, 0.338776, 0.032311, 0.253137, 0.078360, 0.078360, 0.000006, 0.007942],
            [0.000991, 0.300003, 0.026144, 0.285158, 0.079187, 0.081428, 0.000217, 0.004927],
        ],
    ),
    (
        "rigid",
        [
            [0.000003, 0.280098, 0.016782, 0.227172, 0.112647, 0.143576, 0.000151, 0.001096],
            [0.000873, 0.315223, 0.018047, 0.359810, 0.092536, 0.178362, 0.001090, 0.003469],
        ],
    ),
];

/// The contract's swings of one simulator and how each was flown: default against tight.
struct Checked {
    label: String,
    default: Readout,
    reference: Readout,
}

/// A small deterministic generator (Knuth's MMIX LCG) for the random timings.
struct Lcg(u64);

impl Lcg {
    fn uniform(&mut self, low: f64, high: f64) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        low + (high - low) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Random timings near an optimum, where an optimiser flies: onsets moved by up to 10 ms and
/// durations scaled by up to ±20 % (far-off timings give miss-hits, such as a 2 m carry with
/// the face open 107°, which no study reports).
fn random_timings(rng: &mut Lcg, optimum: &[f64; 8]) -> Vec<f64> {
    optimum
        .chunks_exact(2)
        .flat_map(|p| {
            let on = (p[0] + rng.uniform(-0.01, 0.01)).max(0.0);
            [on, on + (p[1] - p[0]) * rng.uniform(0.8, 1.2)]
        })
        .collect()
}

/// The readout of a swing of `study`'s model flown by `swing`, `None` if it is infeasible.
fn readout<S: Club<N> + Sync, const N: usize, const M: usize>(
    study: &Study<S, N, M>,
    swing: &Swing<S, N, M>,
    timings: &[f64],
) -> Option<Readout> {
    let flown = swing.simulate(timings).ok()?;
    if flown.max_tip_deflection_m > study.objective().max_tip_deflection {
        return None;
    }
    let m = ImpactMetrics::new(&flown.clubhead, &swing.address().face_centre);
    let ball = study.ball(&flown.clubhead).ok()?;
    Some(Readout {
        impact_time_s: flown.impact_time,
        speed_mps: m.speed,
        attack_deg: m.attack_angle.to_degrees(),
        path_deg: m.path_angle.to_degrees(),
        face_deg: m.face_angle.to_degrees(),
        loft_deg: m.dynamic_loft.to_degrees(),
        max_tip_deflection_m: flown.max_tip_deflection_m,
        carry_m: ball.flight.carry_m,
    })
}

/// The timings between `feasible` and `beyond` (whose swing deflects past the limit) whose
/// swing deflects within 5 mm below the limit, by bisection on the blend.
fn near_the_limit<S: Club<N> + Sync, const N: usize, const M: usize>(
    study: &Study<S, N, M>,
    feasible: &[f64],
    beyond: &[f64],
) -> Option<Vec<f64>> {
    let limit = study.objective().max_tip_deflection;
    let blend = |s: f64| -> Vec<f64> {
        feasible.iter().zip(beyond).map(|(a, b)| a + s * (b - a)).collect()
    };
    let deflection =
        |s: f64| study.swing().simulate(&blend(s)).ok().map(|r| r.max_tip_deflection_m);
    let (mut low, mut high) = (0.0, 1.0);
    if deflection(high).is_none_or(|d| d <= limit) {
        return None;
    }
    for _ in 0..30 {
        let mid = 0.5 * (low + high);
        match deflection(mid) {
            Some(d) if d <= limit => {
                if d > limit - 0.005 {
                    return Some(blend(mid));
                }
                low = mid;
            }
            _ => high = mid,
        }
    }
    None
}

/// Flies the contract's swings of one simulator: its two optima, `random` random feasible
/// timings, and (for a flexible shaft) one swing near the deflection limit.
fn check_simulator<S: Club<N> + Sync + Clone, const N: usize, const M: usize>(
    simulator: S,
    name: &str,
    random: usize,
    seed: u64,
) -> Vec<Checked> {
    let study = Study::<S, N, M>::new(simulator, &model()).expect("the study builds");
    let tight = Options { rtol: 1e-10, atol: 1e-13, ..Options::default() };
    let reference = study.swing().clone().with_method(Method::DormandPrince).with_options(tight);
    let optima = OPTIMA.iter().find(|(n, _)| *n == name).expect("an optimum per simulator").1;
    let mut swings: Vec<(String, Vec<f64>)> = vec![
        (format!("{name} clubhead optimum"), optima[0].to_vec()),
        (format!("{name} carry optimum"), optima[1].to_vec()),
    ];
    let mut rng = Lcg(seed);
    let mut found = 0;
    for _ in 0..20 * random {
        if found == random {
            break;
        }
        let t = random_timings(&mut rng, &optima[found % 2]);
        if readout(&study, study.swing(), &t).is_some() {
            found += 1;
            swings.push((format!("{name} random {found}"), t));
        }
    }
    assert_eq!(found, random, "{name}: too few random timings are feasible");
    if N > 4 {
        // A longer wrist pulse whips the tip past the limit.
        let mut whip = optima[0].to_vec();
        whip[7] += 0.03;
        let near = near_the_limit(&study, &optima[0], &whip).expect("a swing near the limit");
        swings.push((format!("{name} near the limit"), near));
    }
    swings
        .into_iter()
        .map(|(label, t)| Checked {
            default: readout(&study, study.swing(), &t)
                .unwrap_or_else(|| panic!("{label}: infeasible by default")),
            reference: readout(&study, &reference, &t)
                .unwrap_or_else(|| panic!("{label}: infeasible in the tight solve")),
            label,
        })
        .collect()
}

#[test]
fn every_reading_keeps_the_contract_on_thirty_swings() {
    let mut checked = Vec::new();
    checked.extend(check_simulator::<_, { golfer_green::DOF }, 20>(
        golfer_green::Simulator,
        "green",
        4,
        1,
    ));
    checked.extend(check_simulator::<_, { golfer_orange::DOF }, 20>(
        golfer_orange::Simulator,
        "orange",
        4,
        2,
    ));
    checked.extend(check_simulator::<_, { golfer_red::DOF }, 20>(
        golfer_red::Simulator,
        "red",
        4,
        3,
    ));
    checked.extend(check_simulator::<_, { golfer_blue::DOF }, 20>(
        golfer_blue::Simulator,
        "blue",
        6,
        4,
    ));
    checked.extend(check_simulator::<_, { golfer_rigid::DOF }, 8>(
        golfer_rigid::Simulator,
        "rigid",
        4,
        5,
    ));
    assert!(checked.len() >= 30, "{} swings", checked.len());

    println!("| what the user reads | worst error | bound | swing |");
    println!("|---|---|---|---|");
    let mut failures = Vec::new();
    for (name, bound, read) in METRICS {
        let (worst, label) = checked
            .iter()
            .map(|c| ((read(&c.default) - read(&c.reference)).abs(), &c.label))
            .fold((0.0, &checked[0].label), |a, b| if b.0 > a.0 || b.0.is_nan() { b } else { a });
        println!("| {name} | {worst:.1e} | {bound:.0e} | {label} |");
        // A NaN error fails too.
        if worst.is_nan() || worst > bound {
            failures.push(format!("{name}: {worst:.2e} > {bound:.0e} ({label})"));
        }
    }
    println!("({} swings)", checked.len());
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The flexible shafts' optima flown with the stretch condensed quasi-statically (the model's
/// `"axial": "quasi_static"`): tightly, against the tight solve of the integrated stretch (the
/// condensation's own effect), and as the switch flies them by default.
fn condensed<S: Club<N> + Sync + Clone, const N: usize, const M: usize>(
    simulator: S,
    name: &str,
) -> Vec<(Checked, Readout)> {
    let study = Study::<S, N, M>::new(simulator, &model()).expect("the study builds");
    let tight = Options { rtol: 1e-10, atol: 1e-13, ..Options::default() };
    let dynamic = study.swing().clone().with_method(Method::DormandPrince).with_options(tight);
    // As the model's switch sets it.
    let mut switched = model();
    switched.club.as_mut().expect("a club").axial = model_spec::Axial::QuasiStatic;
    let condensed = Swing::<S, N, M>::new(study.swing().simulator().clone(), &switched)
        .expect("the condensed swing builds");
    assert_eq!(condensed.method(), Method::DormandPrince);
    let condensed_tight = condensed.clone().with_options(tight);
    let optima = OPTIMA.iter().find(|(n, _)| *n == name).expect("an optimum per simulator").1;
    ["clubhead", "carry"]
        .iter()
        .zip(optima)
        .map(|(goal, t)| {
            let label = format!("{name} {goal} optimum");
            let read = |swing: &Swing<S, N, M>| {
                readout(&study, swing, &t).unwrap_or_else(|| panic!("{label}: infeasible"))
            };
            let (default, reference, flown) =
                (read(&condensed_tight), read(&dynamic), read(&condensed));
            (Checked { default, reference, label }, flown)
        })
        .collect()
}

#[test]
fn the_quasi_static_stretch_keeps_the_contract_against_the_integrated_one() {
    let mut swings = condensed::<_, { golfer_green::DOF }, 20>(golfer_green::Simulator, "green");
    swings.extend(condensed::<_, { golfer_orange::DOF }, 20>(golfer_orange::Simulator, "orange"));
    swings.extend(condensed::<_, { golfer_red::DOF }, 20>(golfer_red::Simulator, "red"));
    swings.extend(condensed::<_, { golfer_blue::DOF }, 20>(golfer_blue::Simulator, "blue"));
    println!("| what the user reads | condensation (tight) | condensed as flown | bound |");
    println!("|---|---|---|---|");
    let mut failures = Vec::new();
    for (name, bound, read) in METRICS {
        let worst = |error: &dyn Fn(&(Checked, Readout)) -> f64| {
            swings.iter().map(error).fold(0.0, |a: f64, b| if b > a || b.is_nan() { b } else { a })
        };
        let effect = worst(&|(c, _)| (read(&c.default) - read(&c.reference)).abs());
        let flown = worst(&|(c, r)| (read(r) - read(&c.reference)).abs());
        println!("| {name} | {effect:.1e} | {flown:.1e} | {bound:.0e} |");
        if flown.is_nan() || flown > bound {
            failures.push(format!("{name}: {flown:.2e} > {bound:.0e}"));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
