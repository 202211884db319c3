//! The emitted rigid-club golfer against the independent hand implementation.

use generated::models::golfer_rigid::{DOF, Simulator};
use generated::{Club, ClubheadState, Multibody};
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng, rngs::StdRng};
use swing_tests::RowDiscrepancy;
use swing_tests::hand::HandModel;

fn rigid_golfer() -> model_spec::Model {
    let mut model = swing_tests::golfer_model();
    model.club.as_mut().unwrap().basis = model_spec::BasisSpec::rigid();
    model
}

#[test]
fn emitted_and_hand_implementations_agree() {
    let mut hand = HandModel::new(&rigid_golfer());
    assert_eq!(hand.dof(), DOF);
    let mut rng = StdRng::seed_from_u64(2026);
    // Row by row: M's and f's rows, the clubhead's vectors and its orientation's rows.
    let (mut worst_m, mut worst_f, mut worst_c) =
        (RowDiscrepancy::new(DOF), RowDiscrepancy::new(DOF), RowDiscrepancy::new(9));
    let mut worst_e = 0.0f64;
    let mut mh = DMatrix::zeros(DOF, DOF);
    let mut fh = DVector::zeros(DOF);
    for _ in 0..1000 {
        let q: [f64; DOF] = std::array::from_fn(|_| rng.random_range(-3.2..3.2));
        let u: [f64; DOF] = std::array::from_fn(|_| rng.random_range(-30.0..30.0));
        let tau: [f64; DOF] = std::array::from_fn(|_| rng.random_range(-200.0..200.0));
        let mut m = [[0.0; DOF]; DOF];
        let mut f = [0.0; DOF];
        Simulator.mass_matrix(&q, &mut m);
        Simulator.forces(&q, &u, &tau, &mut f);
        let (mut m2, mut f2) = ([[0.0; DOF]; DOF], [0.0; DOF]);
        Simulator.dynamics(&q, &u, &tau, &mut m2, &mut f2);
        // The same expression nodes, emitted once: the same operations, bit for bit.
        assert_eq!((m, f), (m2, f2));
        hand.mass_matrix(&q, &mut mh);
        hand.forces(&q, &u, &tau, &mut fh);
        for r in 0..DOF {
            worst_f.record(r, f[r], fh[r]);
            for c in 0..DOF {
                worst_m.record(r, m[r][c], mh[(r, c)]);
            }
        }
        let (e, eh) = (Simulator.energy(&q, &u), hand.energy(&q, &u));
        // Energy relative to the kinetic part: the potential's zero is arbitrary.
        let kinetic = eh - hand.energy(&q, &[0.0; DOF]);
        worst_e = worst_e.max((e - eh).abs() / kinetic);
        let mut c = ClubheadState::default();
        Simulator.clubhead(&q, &u, &mut c);
        let ch = hand.clubhead(&q, &u).unwrap();
        let ours = [
            c.com,
            c.com_velocity,
            c.angular_velocity,
            c.face_centre,
            c.face_centre_velocity,
            c.face_normal,
        ];
        let theirs = [
            ch.position,
            ch.velocity,
            ch.angular_velocity,
            ch.face_centre,
            ch.face_centre_velocity,
            ch.face_normal,
        ];
        for (row, (a, b)) in ours.iter().zip(&theirs).enumerate() {
            for k in 0..3 {
                worst_c.record(row, a[k], b[k]);
            }
        }
        for r in 0..3 {
            for k in 0..3 {
                worst_c.record(6 + r, c.orientation[r][k], ch.orientation[(r, k)]);
            }
        }
    }
    let (worst_m, worst_f, worst_c) = (worst_m.worst(), worst_f.worst(), worst_c.worst());
    eprintln!(
        "max relative difference: M {worst_m:e}, f {worst_f:e}, energy {worst_e:e}, clubhead {worst_c:e}"
    );
    // Two different algorithms in double precision: differences of a few ulps of each row's
    // largest term (measured 3e-15 at most), far inside the design's 1e-10.
    for (what, err) in [("M", worst_m), ("f", worst_f), ("energy", worst_e), ("clubhead", worst_c)]
    {
        assert!(err < 1e-12, "{what} differs by {err:e}");
    }
}
