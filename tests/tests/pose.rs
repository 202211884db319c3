//! The emitted pose (joint centres and the shaft's centreline) against the hand
//! implementation's kinematics and the emitted clubhead.

use generated::models::{golfer_blue, golfer_rigid};
use generated::{Club, ClubheadState, Skeleton};
use rand::{Rng, SeedableRng, rngs::StdRng};
use swing_tests::hand::HandModel;

const DOF: usize = golfer_blue::DOF;

/// Joints anywhere; deformations up to a tip deflection of ~10 cm.
fn random_q(rng: &mut StdRng) -> [f64; DOF] {
    std::array::from_fn(|i| {
        let amp = if i < 4 { 3.2 } else { 0.05 };
        rng.random_range(-amp..amp)
    })
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn joint_centres_and_shaft_stations_match_the_hand_implementation() {
    let model = swing_tests::golfer_model();
    let mut hand = HandModel::new(&model);
    assert_eq!(golfer_blue::Simulator::JOINTS, ["torso", "shoulder", "wrist"]);
    let mut rng = StdRng::seed_from_u64(17);
    let mut worst = 0.0f64;
    for _ in 0..200 {
        let q = random_q(&mut rng);
        let pose = golfer_blue::Simulator.pose(&q);
        assert_eq!(pose.joints.len(), model.joints.len());
        for (joint, &centre) in model.joints.iter().zip(&pose.joints) {
            let (rot, origin) = hand.body_pose(&q, joint.child);
            let x = rot * nalgebra::Vector3::from(joint.origin) + origin;
            worst = worst.max(distance(centre, x.into()));
        }
        let last = pose.shaft.len() - 1;
        for (k, &station) in pose.shaft.iter().enumerate() {
            let section = hand.shaft_section(&q, k as f64 / last as f64).expect("a flexible shaft");
            worst = worst.max(distance(station, section.position.into()));
        }
    }
    // Positions of a 2 m chain from two formulations: rounding only (measured 1e-15 m).
    assert!(worst < 1e-12, "worst distance {worst:e} m");
}

#[test]
fn the_last_station_is_the_tip_that_carries_the_clubhead() {
    let head = swing_tests::golfer_model().club.expect("a club").clubhead;
    let mut rng = StdRng::seed_from_u64(18);
    for _ in 0..200 {
        let q = random_q(&mut rng);
        let mut state = ClubheadState::default();
        golfer_blue::Simulator.clubhead(&q, &[0.0; DOF], &mut state);
        // The CM sits at the head's offset in the tip section frame (columns e1, e2, e3).
        let r = state.orientation;
        let tip: [f64; 3] = std::array::from_fn(|i| {
            state.com[i] - (0..3).map(|j| r[i][j] * head.com[j]).sum::<f64>()
        });
        let pose = golfer_blue::Simulator.pose(&q);
        let station = *pose.shaft.last().expect("stations");
        assert!(distance(station, tip) < 1e-12, "{station:?} vs {tip:?}");
        assert!(distance(pose.shaft[0], pose.shaft_undeformed[0]) < 1e-15, "the grip is clamped");
    }
}

#[test]
fn the_deflection_from_the_undeformed_line_is_the_tip_deflection() {
    let shaft_length = swing_tests::golfer_model().club.expect("a club").shaft.length;
    let mut rng = StdRng::seed_from_u64(19);
    for _ in 0..200 {
        let q = random_q(&mut rng);
        let pose = golfer_blue::Simulator.pose(&q);
        let (grip, rigid_tip) = (pose.shaft_undeformed[0], *pose.shaft_undeformed.last().unwrap());
        let length = distance(grip, rigid_tip);
        let axis: [f64; 3] = std::array::from_fn(|i| (rigid_tip[i] - grip[i]) / length);
        let d: [f64; 3] = std::array::from_fn(|i| pose.shaft.last().unwrap()[i] - rigid_tip[i]);
        let along = (0..3).map(|i| d[i] * axis[i]).sum::<f64>();
        let across = ((0..3).map(|i| d[i] * d[i]).sum::<f64>() - along * along).max(0.0).sqrt();
        let expected = golfer_blue::Simulator.tip_deflection(&q);
        // Lengths of centimetres through a difference of metre-sized positions: 1e-12 m.
        assert!((across - expected).abs() < 1e-12, "{across} vs {expected}");
        assert!((length - shaft_length).abs() < 1e-12, "undeformed length {length} m");
    }
}

#[test]
fn a_rigid_club_is_its_undeformed_line() {
    let mut rng = StdRng::seed_from_u64(20);
    for _ in 0..50 {
        let q: [f64; golfer_rigid::DOF] = std::array::from_fn(|_| rng.random_range(-3.2..3.2));
        let pose = golfer_rigid::Simulator.pose(&q);
        for (a, b) in pose.shaft.iter().zip(&pose.shaft_undeformed) {
            assert!(distance(*a, *b) < 1e-15);
        }
        let blue =
            golfer_blue::Simulator.pose(&std::array::from_fn(|i| if i < 4 { q[i] } else { 0.0 }));
        assert!(distance(pose.joints[2], blue.joints[2]) < 1e-12, "same golfer, same wrist");
    }
}
