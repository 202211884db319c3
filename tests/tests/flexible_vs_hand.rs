//! The emitted flexible-shaft golfer against the independent hand implementation
//! (Gauss–Legendre quadrature at run time, Kane plus Lagrange for the rotations).

use generated::models::{golfer_blue, golfer_section_frame};
use generated::{Club, ClubheadState};
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng, rngs::StdRng};
use swing_tests::RowDiscrepancy;
use swing_tests::hand::{HandModel, HandOptions};

/// Worst relative differences (M, f, clubhead) of `sim` over `states` random states, row by
/// row ([`RowDiscrepancy`]: M's and f's rows, the clubhead's vectors).
fn compare<S: Club<DOF>, const DOF: usize>(
    sim: S,
    hand: &mut HandModel,
    states: usize,
) -> (f64, f64, f64) {
    assert_eq!(hand.dof(), DOF);
    let mut rng = StdRng::seed_from_u64(2027);
    let (mut wm, mut wf, mut wc) =
        (RowDiscrepancy::new(DOF), RowDiscrepancy::new(DOF), RowDiscrepancy::new(5));
    let mut mh = DMatrix::zeros(DOF, DOF);
    let mut fh = DVector::zeros(DOF);
    for _ in 0..states {
        let mut q = [0.0; DOF];
        let mut u = [0.0; DOF];
        // Joints anywhere; deformations up to a tip deflection of ~10 cm and fast rates.
        for i in 0..DOF {
            let (amp, rate) = if i < 4 { (3.2, 30.0) } else { (0.05, 5.0) };
            q[i] = rng.random_range(-amp..amp);
            u[i] = rng.random_range(-rate..rate);
        }
        let tau: [f64; DOF] = std::array::from_fn(|_| rng.random_range(-200.0..200.0));
        let (mut m, mut f) = ([[0.0; DOF]; DOF], [0.0; DOF]);
        sim.dynamics(&q, &u, &tau, &mut m, &mut f);
        hand.mass_matrix(&q, &mut mh);
        hand.forces(&q, &u, &tau, &mut fh);
        for r in 0..DOF {
            wf.record(r, f[r], fh[r]);
            for c in 0..DOF {
                wm.record(r, m[r][c], mh[(r, c)]);
            }
        }
        let mut c = ClubheadState::default();
        sim.clubhead(&q, &u, &mut c);
        let ch = hand.clubhead(&q, &u).unwrap();
        let ours = [c.com, c.com_velocity, c.angular_velocity, c.face_centre, c.face_normal];
        let theirs =
            [ch.position, ch.velocity, ch.angular_velocity, ch.face_centre, ch.face_normal];
        for (row, (a, b)) in ours.iter().zip(&theirs).enumerate() {
            for k in 0..3 {
                wc.record(row, a[k], b[k]);
            }
        }
        let tip = sim.tip_deflection(&q);
        assert!((tip - hand.tip_deflection(&q)).abs() <= 1e-12 * tip.max(1e-3));
    }
    (wm.worst(), wf.worst(), wc.worst())
}

#[test]
fn emitted_and_hand_flexible_golfers_agree() {
    let options = HandOptions { section_inertia_in_grip_axes: true, ..HandOptions::default() };
    let mut hand = HandModel::with_options(&swing_tests::golfer_model(), options);
    let (m, f, c) = compare(golfer_blue::Simulator, &mut hand, 1000);
    eprintln!("same model: M {m:e}, f {f:e}, clubhead {c:e}");
    // Exact integration against exact quadrature, two formulations: rounding only (measured
    // 3e-15, 1.2e-14 and 9e-16 of each row's largest entry), far inside the design's 1e-9.
    assert!(m < 1e-12 && f < 1e-12 && c < 1e-12, "M {m:e}, f {f:e}, clubhead {c:e}");
}

#[test]
fn section_inertia_along_the_grip_axes_is_a_negligible_simplification() {
    let mut hand = HandModel::new(&swing_tests::golfer_model());
    let (m, f, c) = compare(golfer_blue::Simulator, &mut hand, 200);
    eprintln!("sections' J rotated with the section (reference) vs grip axes: M {m:e}, f {f:e}");
    // The sections' rotary inertia is ~1e-6 of the club's about the grip and the rotation
    // changes it at first order in slopes of ~0.1: differences of order 1e-7 in the joints'
    // rows. Measured row by row, the twist row of M (whose inertia, mostly the clubhead's
    // about the shaft axis, is the smallest, so the sections' share is the largest) differs
    // by 2e-6 and the bending rows of f by 1.7e-6: at most 1e-5 of what any row carries.
    assert!(m < 1e-5 && f < 1e-5, "M {m:e}, f {f:e}");
    assert!(c < 1e-12, "clubhead kinematics do not depend on it: {c:e}");
}

/// With the switch set to the deformed sections' frame, as the model reference has it, the
/// emitted equations are the hand implementation's exactly (one shape function per field,
/// which keeps the emitted code small).
#[test]
fn section_inertia_in_the_section_frame_is_the_reference() {
    let mut model = swing_tests::golfer_model();
    let club = model.club.as_mut().expect("the golfer holds a club");
    club.basis = model_spec::BasisSpec {
        stretch: vec![1],
        twist: vec![1],
        bend_toe: vec![2],
        bend_face: vec![2],
    };
    club.section_inertia = model_spec::SectionInertia::SectionFrame;
    let mut hand = HandModel::new(&model);
    let (m, f, c) = compare(golfer_section_frame::Simulator, &mut hand, 500);
    eprintln!("section frame against the reference: M {m:e}, f {f:e}, clubhead {c:e}");
    assert!(m < 1e-12 && f < 1e-12 && c < 1e-12, "M {m:e}, f {f:e}, clubhead {c:e}");
}
