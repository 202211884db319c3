//! Ball impact and flight to landing from the paper's blue-shaft impact state (model reference
//! sec. 5): the cost the ball adds to each swing when carry is optimised (sec. 7), where the
//! budget is 50 µs for impact plus flight.

use criterion::{Criterion, criterion_group, criterion_main};
use runtime::ball::{
    BallProperties, ClubheadAtImpact, ClubheadConditions, ClubheadGeometry, FlightParameters,
    ImpactParameters, simulate_flight, solve_impact,
};
use std::hint::black_box;

/// 40.15 m/s, dynamic loft 15.28°, attack −0.14°, face 0.7° open, square path.
fn blue_conditions() -> ClubheadConditions {
    ClubheadConditions {
        speed_mps: 40.15,
        dynamic_loft_rad: 15.28f64.to_radians(),
        attack_angle_rad: (-0.14f64).to_radians(),
        face_angle_rad: 0.7f64.to_radians(),
        path_angle_rad: 0.0,
        contact_toe_m: 0.0,
        contact_up_m: 0.0,
    }
}

fn bench(c: &mut Criterion) {
    let conditions = blue_conditions();
    let geometry = ClubheadGeometry::default();
    let ball = BallProperties::default();
    let impact = ImpactParameters::default();
    let flight = FlightParameters::default();
    let club = ClubheadAtImpact::from_conditions(&conditions, &geometry).unwrap();
    let launch = solve_impact(&club, &ball, &impact).unwrap();

    let mut group = c.benchmark_group("ball_blue");
    group.bench_function("impact", |b| {
        b.iter(|| solve_impact(black_box(&club), &ball, &impact).unwrap())
    });
    group.bench_function("flight", |b| {
        b.iter(|| {
            simulate_flight(
                black_box(&launch.ball_velocity_mps),
                black_box(&launch.ball_spin_radps),
                &ball,
                &flight,
            )
            .unwrap()
        })
    });
    // The path of `swingsim ball`: conditions to clubhead state, impact, flight.
    group.bench_function("impact_and_flight", |b| {
        b.iter(|| {
            let club =
                ClubheadAtImpact::from_conditions(black_box(&conditions), &geometry).unwrap();
            let launch = solve_impact(&club, &ball, &impact).unwrap();
            simulate_flight(&launch.ball_velocity_mps, &launch.ball_spin_radps, &ball, &flight)
                .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
