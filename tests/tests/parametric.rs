//! The parametric simulator, given a shaft's data and a clubhead at run time, equals the
//! simulator that was generated with that club folded in, and takes another length or head as
//! the mechanics say it must.

use generated::models::{golfer_blue, golfer_parametric};
use generated::{Club, ClubheadState, Multibody};
use rand::{Rng, SeedableRng, rngs::StdRng};
use std::path::Path;
use swing_tests::RowDiscrepancy;
use swing_tests::random::golfer_state;

const DOF: usize = golfer_blue::DOF;

fn blue() -> model_spec::Shaft {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/shafts/blue.json");
    model_spec::load_shaft(&path).unwrap()
}

fn club() -> model_spec::Club {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).unwrap().club.unwrap()
}

fn simulator(
    shaft: &model_spec::Shaft,
    head: &model_spec::Clubhead,
) -> golfer_parametric::Simulator {
    golfer_parametric::Simulator::new(&shaft.properties(), &head.properties())
}

#[test]
fn run_time_shaft_data_reproduce_the_folded_simulator() {
    let sim = simulator(&blue(), &club().clubhead);
    let mut rng = StdRng::seed_from_u64(17);
    // Row by row: M's rows, f's and the face normal.
    let (mut wm, mut wf, mut wn) =
        (RowDiscrepancy::new(DOF), RowDiscrepancy::new(DOF), RowDiscrepancy::new(1));
    for _ in 0..200 {
        let (q, u) = golfer_state(&mut rng);
        let tau: [f64; DOF] = std::array::from_fn(|_| rng.random_range(-100.0..100.0));
        let (mut m, mut f) = ([[0.0; DOF]; DOF], [0.0; DOF]);
        let (mut mb, mut fb) = ([[0.0; DOF]; DOF], [0.0; DOF]);
        sim.dynamics(&q, &u, &tau, &mut m, &mut f);
        golfer_blue::Simulator.dynamics(&q, &u, &tau, &mut mb, &mut fb);
        for r in 0..DOF {
            wf.record(r, f[r], fb[r]);
            for c in 0..DOF {
                wm.record(r, m[r][c], mb[r][c]);
            }
        }
        let (mut c, mut cb) = (ClubheadState::default(), ClubheadState::default());
        sim.clubhead(&q, &u, &mut c);
        golfer_blue::Simulator.clubhead(&q, &u, &mut cb);
        for k in 0..3 {
            wn.record(0, c.face_normal[k], cb.face_normal[k]);
        }
    }
    let worst = wm.worst().max(wf.worst()).max(wn.worst());
    eprintln!(
        "parametric against folded: M {:e}, f {:e}, face normal {:e}",
        wm.worst(),
        wf.worst(),
        wn.worst()
    );
    // Same physics, invariants computed in another order: rounding only.
    assert!(worst < 1e-12, "parametric and folded differ by {worst:e}");
}

/// At address (q = 0, the shaft straight), a shaft longer by ΔL moves the clubhead by ΔL
/// along the shaft axis and nothing else.
#[test]
fn a_longer_shaft_moves_the_head_along_the_shaft_axis() {
    let club = club();
    let mut long = blue();
    long.length += 0.05;
    let (mut short_head, mut long_head) = (ClubheadState::default(), ClubheadState::default());
    let zero = [0.0; DOF];
    simulator(&blue(), &club.clubhead).clubhead(&zero, &zero, &mut short_head);
    simulator(&long, &club.clubhead).clubhead(&zero, &zero, &mut long_head);
    for k in 0..3 {
        let moved = long_head.face_centre[k] - short_head.face_centre[k];
        assert!((moved - 0.05 * club.shaft_axis[k]).abs() < 1e-15, "axis {k}: moved {moved}");
        let moved = long_head.com[k] - short_head.com[k];
        assert!((moved - 0.05 * club.shaft_axis[k]).abs() < 1e-15, "axis {k}: moved {moved}");
        assert_eq!(long_head.face_normal[k], short_head.face_normal[k]);
    }
}

/// A heavier, stiffer-to-turn head adds exactly its own energy: ΔE = Δm (½|v|² − g·r) for
/// the mass and ½ ΔI_k ω_k² for each principal inertia, with the head's CM velocity v,
/// position r and angular velocity ω (in the tip section's frame) from `clubhead`.
#[test]
fn the_head_enters_the_energy_as_a_rigid_body() {
    let club = club();
    let g = 9.81;
    let added_inertia = [1e-4, 2e-4, 3e-4];
    let mut heavy = club.clubhead.clone();
    heavy.mass += 0.01;
    for (i, d) in heavy.principal_inertia.iter_mut().zip(added_inertia) {
        *i += d;
    }
    let (base, changed) = (simulator(&blue(), &club.clubhead), simulator(&blue(), &heavy));
    let mut rng = StdRng::seed_from_u64(5);
    for _ in 0..50 {
        let (q, u) = golfer_state(&mut rng);
        let mut head = ClubheadState::default();
        base.clubhead(&q, &u, &mut head);
        let v2: f64 = head.com_velocity.iter().map(|v| v * v).sum();
        let rotational: f64 = (0..3)
            .map(|k| {
                let w: f64 =
                    (0..3).map(|r| head.orientation[r][k] * head.angular_velocity[r]).sum();
                0.5 * added_inertia[k] * w * w
            })
            .sum();
        let expected = 0.01 * (0.5 * v2 + g * head.com[2]) + rotational;
        let gained = changed.energy(&q, &u) - base.energy(&q, &u);
        let scale = base.energy(&q, &u).abs();
        assert!((gained - expected).abs() < 1e-12 * scale, "gained {gained}, expected {expected}");
    }
}
