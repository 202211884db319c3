//! The parametric simulator, given a shaft's data at run time, equals the simulator that
//! was generated with that shaft folded in.

use generated::models::{golfer_blue, golfer_parametric};
use generated::{Club, ClubheadState, Multibody};
use rand::{Rng, SeedableRng, rngs::StdRng};
use std::path::Path;
use swing_tests::RowDiscrepancy;

const DOF: usize = golfer_blue::DOF;

fn blue() -> model_spec::Shaft {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/shafts/blue.json");
    model_spec::load_shaft(&path).unwrap()
}

#[test]
fn run_time_shaft_data_reproduce_the_folded_simulator() {
    let shaft = blue();
    let sim = golfer_parametric::Simulator::new(&shaft.properties()).unwrap();
    let mut rng = StdRng::seed_from_u64(17);
    // Row by row: M's rows, f's and the face normal.
    let (mut wm, mut wf, mut wn) =
        (RowDiscrepancy::new(DOF), RowDiscrepancy::new(DOF), RowDiscrepancy::new(1));
    for _ in 0..200 {
        let mut q = [0.0; DOF];
        let mut u = [0.0; DOF];
        for i in 0..DOF {
            let (amp, rate) = if i < 4 { (3.2, 20.0) } else { (0.02, 1.0) };
            q[i] = rng.random_range(-amp..amp);
            u[i] = rng.random_range(-rate..rate);
        }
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

#[test]
fn a_shaft_of_another_length_is_refused() {
    let mut shaft = blue();
    shaft.length = 1.0;
    assert!(golfer_parametric::Simulator::new(&shaft.properties()).is_none());
}
