//! The clubhead as the ball model takes it: a strike's head from the model file, and a
//! simulated clubhead at impact.

use generated::ClubheadState;
use model_spec::{Clubhead, Model, SpecError};
use nalgebra::{Matrix3, Vector3};

use crate::ball::{ClubheadAtImpact, ClubheadGeometry};

/// The model's clubhead (mass, principal inertia, CG depth behind the face centre) for a
/// strike, or the paper's 200 g head if the model has no club. The model file allows the
/// massless, depthless heads of its test bodies; a strike needs a head.
pub fn striking_head(model: &Model) -> Result<ClubheadGeometry, SpecError> {
    let Some(club) = &model.club else { return Ok(ClubheadGeometry::default()) };
    let head = &club.clubhead;
    // Drivers weigh about 0.2 kg and putters 0.35; the rules cap a driver's largest moment at
    // 5.9e-4 kg·m²; a driver's CG lies 20–40 mm behind its face. Each range is wider by far.
    let path = "$.club.clubhead";
    let what = "a striking clubhead's";
    let check = |field: String, value: f64, range: (f64, f64), unit: &str| {
        model_spec::within(&model.file, &format!("{path}.{field}"), value, range, unit, what)
    };
    check("mass_kg".into(), head.mass, (0.05, 1.0), "kg")?;
    check("face_centre_depth_m".into(), head.face_centre_depth, (0.005, 0.1), "m")?;
    for (k, moment) in head.principal_inertia.iter().enumerate() {
        check(format!("principal_inertia_kgm2[{k}]"), *moment, (1e-5, 1e-2), "kg·m²")?;
    }
    Ok(ClubheadGeometry {
        mass_kg: head.mass,
        principal_inertia_kgm2: Vector3::from(head.principal_inertia),
        cg_depth_m: head.face_centre_depth,
        ..ClubheadGeometry::default()
    })
}

/// The ball model's view of a simulated clubhead: position, velocity, angular velocity and
/// orientation from the simulator, the clubhead's principal inertia along the tip section frame
/// (e1, e2, e3) as in the model file, contact at the face centre F with the simulated face
/// normal. The ball is taken to sit where F is at impact (the paper's assumption: the ball is
/// placed at the sweet spot); the offset from F_address is reported by the metrics.
///
/// A flexible shaft's tip orientation is the second-order elastic rotation (model reference
/// section 4), orthonormal only to second order: at impact its columns are off unit length by
/// ~1e-5 (the cube of bending angles of a few hundredths of a radian). The ball model needs a
/// proper rotation and a unit normal, so the orientation is replaced by the nearest rotation
/// (polar decomposition, R = U Vᵀ from the SVD) and the normal is normalised: a change of
/// ~1e-5 rad, a thousand times below the 0.01° to which face angles are reported. A rigid
/// club's orientation is a rotation to rounding and passes through unchanged to ~1e-16.
pub fn clubhead_at_impact(state: &ClubheadState, head: &Clubhead) -> ClubheadAtImpact {
    let o = &state.orientation;
    ClubheadAtImpact {
        cm_position_m: Vector3::from(state.com),
        cm_velocity_mps: Vector3::from(state.com_velocity),
        angular_velocity_radps: Vector3::from(state.angular_velocity),
        orientation: nearest_rotation(&Matrix3::from_fn(|r, c| o[r][c])),
        mass_kg: head.mass,
        principal_inertia_kgm2: Vector3::from(head.principal_inertia),
        contact_point_m: Vector3::from(state.face_centre),
        face_normal: Vector3::from(state.face_normal).normalize(),
    }
}

/// The rotation nearest to `m` in the Frobenius norm, U Vᵀ from m's SVD (for m close to a
/// rotation, as here, the determinant of U Vᵀ is +1).
fn nearest_rotation(m: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = m.svd(true, true);
    match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) => u * v_t,
        _ => *m,
    }
}
