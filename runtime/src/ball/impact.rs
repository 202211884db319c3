//! Clubhead–ball impact as an instantaneous impulse–momentum problem between two free rigid
//! bodies meeting at one contact point (Petersen & McPhee 2008, 2009; model reference sec. 6).
//!
//! The contact lasts about half a millisecond, during which the shaft and the golfer transmit a
//! negligible impulse compared with the ball's, so the clubhead is treated as free. With the
//! impulse `P` acting on the ball at the contact point C (and `−P` on the clubhead), the change of
//! the relative velocity of the two contact points, `u = u_ball − u_club`, is linear in `P`:
//!
//! ```text
//! Δu = K P,   K = (1/m_b + 1/m_c) 1 − [r_b]× I_b⁻¹ [r_b]× − [r_c]× I_c⁻¹ [r_c]×
//! ```
//!
//! where `r_b`, `r_c` run from each body's centre of mass to C and the inertias are expressed in
//! the ground frame N. `K` is symmetric positive definite (each inertia term is
//! `[r]×ᵀ I⁻¹ [r]×`, positive semi-definite), so it is always invertible. Two closure
//! conditions fix `P`:
//!
//! * Newton's restitution along the face normal n: `n·u⁺ = −e n·u⁻`.
//! * Tangentially, pure rolling (`u⁺` has no tangential part), which gives `P = K⁻¹ (u⁺ − u⁻)`,
//!   provided the tangential impulse it needs stays inside the friction cone, `|P_t| ≤ μ P_n`.
//!   Otherwise the ball slides for the whole contact: `P = P_n (n − μ ŝ)`, with ŝ the unit
//!   *initial* tangential slip of the ball's contact point relative to the clubhead's, and `P_n`
//!   from the restitution condition. Keeping ŝ fixed is the algebraic model of Petersen &
//!   McPhee; it ignores slip that changes direction or stops during the contact, which would
//!   need the impulse to be integrated through the compression (Stronge's method). If the
//!   initial slip is zero (to rounding) but rolling still violates the friction cone (possible
//!   through the off-diagonal terms of `K`), friction acts along the tangential impulse the
//!   rolling solution asked for, which is the direction the contact would start to slip in.
//!
//! The impact itself takes the face normal at the contact point as given. A curved face (bulge
//! and roll) enters through that normal and the contact point, which
//! [`ClubheadAtImpact::from_conditions`] places on the face for an off-centre hit; a flat face,
//! the default, tilts nothing, so an off-centre hit then changes the launch only through the
//! clubhead's rotation (the gear effect).

use nalgebra::{Matrix3, Vector3};
use thiserror::Error;

/// Physical properties of the ball (a uniform-enough sphere: one scalar inertia).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallProperties {
    /// Mass (kg).
    pub mass_kg: f64,
    /// Radius (m).
    pub radius_m: f64,
    /// Moment of inertia about any axis through the centre (kg·m²).
    pub inertia_kgm2: f64,
}

impl Default for BallProperties {
    /// The rules' ball: 45.93 g, 42.67 mm diameter, inertia `0.4 m r²` (model reference sec. 5).
    fn default() -> Self {
        let mass_kg = 0.04593;
        let radius_m = 0.021335;
        Self { mass_kg, radius_m, inertia_kgm2: 0.4 * mass_kg * radius_m * radius_m }
    }
}

/// Contact law parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactParameters {
    /// Coefficient of restitution along the face normal, in `[0, 1]`.
    pub restitution: f64,
    /// Coulomb friction coefficient between face and ball, `≥ 0`.
    pub friction: f64,
}

impl Default for ImpactParameters {
    /// `e = 0.83` (the rules' limit for a driver face) and `μ = 0.4` (model reference sec. 6).
    fn default() -> Self {
        Self { restitution: 0.83, friction: 0.4 }
    }
}

/// State and properties of the clubhead at the instant of impact, all vectors in the ground
/// frame N (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClubheadAtImpact {
    /// Position of the centre of mass (m).
    pub cm_position_m: Vector3<f64>,
    /// Velocity of the centre of mass (m/s).
    pub cm_velocity_mps: Vector3<f64>,
    /// Angular velocity (rad/s).
    pub angular_velocity_radps: Vector3<f64>,
    /// Rotation from the clubhead's principal body frame to N: column `i` is body axis `i`
    /// expressed in N.
    pub orientation: Matrix3<f64>,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Principal moments of inertia about the centre of mass, about the body axes (kg·m²).
    pub principal_inertia_kgm2: Vector3<f64>,
    /// Contact point on the face, where the ball touches it (m). The ball's centre starts at
    /// `contact_point_m + r face_normal`.
    pub contact_point_m: Vector3<f64>,
    /// Unit outward face normal at the contact point, pointing toward the ball.
    pub face_normal: Vector3<f64>,
}

/// The clubhead conditions a golfer or launch monitor speaks of (model reference sec. 5).
/// Angles in radians at this API.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClubheadConditions {
    /// Clubhead centre-of-mass speed |V| (m/s).
    pub speed_mps: f64,
    /// Elevation of the face normal above the horizontal.
    pub dynamic_loft_rad: f64,
    /// Elevation of V above the horizontal, positive upward.
    pub attack_angle_rad: f64,
    /// Horizontal direction of the face normal from +X, positive toward −Y (open).
    pub face_angle_rad: f64,
    /// Horizontal direction of V from +X, positive toward −Y (in-to-out for a right-hander).
    pub path_angle_rad: f64,
    /// Where the ball meets the face: distance from the face centre toward the toe (m),
    /// negative toward the heel, measured along the face; at most 63.5 mm either way.
    pub contact_toe_m: f64,
    /// Where the ball meets the face: distance up the face toward the crown (m), negative
    /// toward the sole, measured along the face from the point `contact_toe_m` across; at
    /// most 35.56 mm either way.
    pub contact_up_m: f64,
}

/// Largest contact offset toward the toe or heel (m): half the 127 mm heel-to-toe length
/// the rules allow a driver's head (Rules of Golf, Equipment Rules, Part 2, 4b); beyond, the
/// ball misses the face.
pub const MAX_CONTACT_TOE_M: f64 = 0.0635;

/// Largest contact offset toward the crown or sole (m): half the rules' 71.12 mm sole to
/// crown.
pub const MAX_CONTACT_UP_M: f64 = 0.03556;

/// Smallest bulge or roll radius (m). Drivers' faces curve with 8–16 in, 0.2–0.4 m
/// (Tutelman 2009), which turn the normal at the face's edge (63.5 mm from the centre) by
/// 9–18°; below 0.1 m it would turn by more than 36°, a face no head has.
pub const MIN_FACE_RADIUS_M: f64 = 0.1;

/// Rigid clubhead properties used by [`ClubheadAtImpact::from_conditions`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClubheadGeometry {
    /// Mass (kg).
    pub mass_kg: f64,
    /// Principal inertia about the body axes (e1, e2, e3) (kg·m²), where e3 points straight
    /// behind the face (−n_F), e2 horizontally toward the toe, and e1 = e2 × e3 (roughly along
    /// the shaft, grip to tip).
    pub principal_inertia_kgm2: Vector3<f64>,
    /// Depth of the centre of mass behind the face centre, along −n_F (m).
    pub cg_depth_m: f64,
    /// Bulge: radius of the face's convex curvature from heel to toe (m), or `None` for a face
    /// flat across. It starts a toe hit right of the target (for the right-handed golfer of
    /// N), so that the gear effect's hook brings it back; a typical driver's is 12 in, 0.305 m
    /// (Tutelman 2009, "All about gear effect", part 1, tutelman.com).
    pub bulge_radius_m: Option<f64>,
    /// Roll: radius of the face's convex curvature from sole to crown (m), or `None` for a face
    /// flat up and down. It adds loft to high hits and takes it from low ones; a driver's is
    /// typically of the same order as its bulge.
    pub roll_radius_m: Option<f64>,
}

impl Default for ClubheadGeometry {
    /// The paper's 200 g head with the model reference's reading of its inertia (sec. 2):
    /// 5.7e-4 about the shaft axis e1, 2.1e-4 about the toe axis e2, 4.2e-4 about e3; CG depth
    /// 3.5 cm (McNally et al. 2016); a flat face, as the paper's model has.
    fn default() -> Self {
        Self {
            mass_kg: 0.2,
            principal_inertia_kgm2: Vector3::new(5.7e-4, 2.1e-4, 4.2e-4),
            cg_depth_m: 0.035,
            bulge_radius_m: None,
            roll_radius_m: None,
        }
    }
}

/// Which tangential contact law the impact ended in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactRegime {
    /// Friction was enough to end the contact with no tangential slip.
    Rolling,
    /// Friction saturated (`|P_t| = μ P_n`) and the ball slid throughout the contact.
    Sliding,
}

/// Result of the impact: the ball's launch and the clubhead's state just after.
///
/// Spin components refer to the ball's horizontal direction of travel ĥ (the horizontal part
/// of its velocity, normalised; +X if the ball leaves vertically):
/// * backspin is the spin about `ĥ × Z` (horizontal, perpendicular to ĥ; `−Y` for a ball
///   going toward +X), positive for ordinary backspin that lifts the ball;
/// * sidespin is `−ω_z`: positive for clockwise spin seen from above, which curves the ball
///   right (toward −Y), a fade or slice for the right-handed golfer;
/// * rifle spin about ĥ itself enters neither component (it is in `ball_spin_radps`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Launch {
    /// Ball centre velocity in N (m/s).
    pub ball_velocity_mps: Vector3<f64>,
    /// Ball angular velocity in N (rad/s).
    pub ball_spin_radps: Vector3<f64>,
    /// Ball speed (m/s).
    pub ball_speed_mps: f64,
    /// Elevation of the ball velocity above the horizontal (rad), positive upward.
    pub launch_angle_rad: f64,
    /// Horizontal direction of the ball velocity from +X (rad), positive toward −Y (right of
    /// target), the same convention as the clubhead's path and face angles.
    pub launch_direction_rad: f64,
    /// Backspin (rad/s), see the type's docs.
    pub backspin_radps: f64,
    /// Sidespin (rad/s), positive curving right, see the type's docs.
    pub sidespin_radps: f64,
    /// Spin-axis tilt `atan2(sidespin, backspin)` (rad): positive when the axis leans so the
    /// ball curves right.
    pub spin_axis_tilt_rad: f64,
    /// Clubhead centre-of-mass velocity just after impact, in N (m/s).
    pub clubhead_velocity_mps: Vector3<f64>,
    /// Clubhead angular velocity just after impact, in N (rad/s).
    pub clubhead_angular_velocity_radps: Vector3<f64>,
    /// Impulse applied to the ball at the contact point, in N (N·s); the clubhead receives its
    /// opposite.
    pub impulse_ns: Vector3<f64>,
    /// Tangential contact law that applied.
    pub regime: ContactRegime,
}

/// Why an impact could not be solved.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum ImpactError {
    /// A scalar input is outside its admissible range.
    #[error("{name} = {value} is invalid: expected {expected}")]
    InvalidParameter {
        /// Which input.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it should be.
        expected: &'static str,
    },
    /// A vector or matrix input has a NaN or infinite entry.
    #[error("{name} is not finite")]
    NonFinite {
        /// Which input.
        name: &'static str,
    },
    /// The face normal is not a unit vector.
    #[error("face normal has norm {norm}, expected 1")]
    NotUnitNormal {
        /// Its norm.
        norm: f64,
    },
    /// The clubhead orientation is not a proper rotation matrix.
    #[error(
        "clubhead orientation is not a rotation: |RᵀR − 1| = {orthogonality_error}, det = {determinant}"
    )]
    NotRotation {
        /// Largest entry of `RᵀR − 1` in magnitude.
        orthogonality_error: f64,
        /// Determinant of R.
        determinant: f64,
    },
    /// The contact points are not closing along the normal, so there is no impact.
    #[error(
        "no approach: the face's closing speed on the ball along its normal is {:?} m/s; a \
         strike needs it positive, above rounding of zero",
        -normal_velocity_mps
    )]
    NoApproach {
        /// `n·(u_ball − u_club)` before impact (m/s); an impact needs it negative.
        normal_velocity_mps: f64,
    },
    /// The contact law would need the face to pull the ball (`P_n ≤ 0`), which a contact cannot
    /// do; it happens only for extreme friction or geometry.
    #[error("contact law gives a non-compressive normal impulse {normal_impulse_ns} N·s")]
    TensileImpulse {
        /// The normal impulse found (N·s).
        normal_impulse_ns: f64,
    },
    /// The contact matrix could not be factored (only for overflowing inputs: it is positive
    /// definite for positive masses and inertias).
    #[error("contact matrix is not positive definite")]
    SingularContactMatrix,
}

/// Tolerance on `|n| − 1` and on the entries of `RᵀR − 1`: loose enough for inputs built from
/// trigonometric functions or an integrator's orientation, tight enough that renormalising
/// them does not change the physics visibly.
const UNIT_TOLERANCE: f64 = 1e-9;

/// Initial tangential slip below this fraction of the relative speed counts as zero when
/// choosing the sliding direction.
const SLIP_ZERO_FRACTION: f64 = 1e-12;

impl ClubheadAtImpact {
    /// Builds a clubhead state from the user-facing conditions of model reference sec. 5.
    ///
    /// The loft and face angle give the normal n_F at the face centre F, placed at the origin
    /// of N (only relative positions matter to the impact). The ball meets the face at the
    /// contact offsets from F; on a curved face that point lies on a torus patch through F
    /// whose curve across is a circle of the bulge radius and whose curves up the face are
    /// circles of the roll radius, all convex. The offsets are arc lengths along these curves,
    /// so the normal at the contact point is n_F turned toward the toe by `contact_toe_m /
    /// bulge` and then toward the crown by `contact_up_m / roll` (radians); a missing radius
    /// leaves that direction straight and the normal untilted by it.
    ///
    /// Simplifications, all choices of this constructor rather than of the impact model:
    /// * the centre of mass lies `cg_depth_m` straight behind F along −n_F, so a centred hit
    ///   produces gear effect only through the depth (the real offsets of sec. 2 toward the toe
    ///   and up are ignored);
    /// * the principal axes are aligned with the face: e3 = −n_F, e2 horizontal toward the toe,
    ///   e1 = e2 × e3, i.e. the lie angle and any shaft lean are ignored;
    /// * the head does not rotate at impact (zero angular velocity), so closing rate is
    ///   ignored.
    ///
    /// Fails if the speed is not positive, the loft is not strictly between −90° and 90° (the
    /// toe direction is undefined for a horizontal face), an offset is not finite or a face
    /// radius that is given is not positive and finite.
    pub fn from_conditions(
        conditions: &ClubheadConditions,
        geometry: &ClubheadGeometry,
    ) -> Result<Self, ImpactError> {
        positive("clubhead speed", conditions.speed_mps)?;
        for (name, value) in [
            ("attack angle", conditions.attack_angle_rad),
            ("face angle", conditions.face_angle_rad),
            ("path angle", conditions.path_angle_rad),
        ] {
            if !value.is_finite() {
                return Err(ImpactError::InvalidParameter {
                    name,
                    value,
                    expected: "a finite angle",
                });
            }
        }
        for (name, value, half_size, expected) in [
            ("contact toe offset", conditions.contact_toe_m, MAX_CONTACT_TOE_M, "within ±0.0635 m"),
            ("contact up offset", conditions.contact_up_m, MAX_CONTACT_UP_M, "within ±0.03556 m"),
        ] {
            if value.is_nan() || value.abs() > half_size {
                return Err(ImpactError::InvalidParameter { name, value, expected });
            }
        }
        let loft = conditions.dynamic_loft_rad;
        if !loft.is_finite() || loft.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(ImpactError::InvalidParameter {
                name: "dynamic loft",
                value: loft,
                expected: "strictly between -pi/2 and pi/2",
            });
        }
        positive("clubhead mass", geometry.mass_kg)?;
        positive("clubhead CG depth", geometry.cg_depth_m)?;
        for (name, radius) in [
            ("face bulge radius", geometry.bulge_radius_m),
            ("face roll radius", geometry.roll_radius_m),
        ] {
            match radius {
                Some(radius) if !radius.is_finite() || radius < MIN_FACE_RADIUS_M => {
                    return Err(ImpactError::InvalidParameter {
                        name,
                        value: radius,
                        expected: "finite and at least 0.1 m (drivers' faces curve with 0.2-0.4 m)",
                    });
                }
                _ => {}
            }
        }

        let centre_normal = elevation_direction(loft, conditions.face_angle_rad);
        let velocity = conditions.speed_mps
            * elevation_direction(conditions.attack_angle_rad, conditions.path_angle_rad);
        let behind = -centre_normal;
        let toe = centre_normal.cross(&Vector3::z()).normalize();
        let along_shaft = toe.cross(&behind);
        // Up the face is the axis of the bulge circle, so it stays tangent all across the face.
        let up_face = -along_shaft;
        let (across, across_normal) =
            along_face(conditions.contact_toe_m, geometry.bulge_radius_m, &centre_normal, &toe);
        let (up, face_normal) =
            along_face(conditions.contact_up_m, geometry.roll_radius_m, &across_normal, &up_face);
        let face_centre = Vector3::zeros();
        Ok(Self {
            cm_position_m: geometry.cg_depth_m * behind,
            cm_velocity_mps: velocity,
            angular_velocity_radps: Vector3::zeros(),
            orientation: Matrix3::from_columns(&[along_shaft, toe, behind]),
            mass_kg: geometry.mass_kg,
            principal_inertia_kgm2: geometry.principal_inertia_kgm2,
            contact_point_m: face_centre + across + up,
            face_normal,
        })
    }

    fn validate(&self) -> Result<(), ImpactError> {
        positive("clubhead mass", self.mass_kg)?;
        for (name, value) in [
            "clubhead principal inertia about body axis 1",
            "clubhead principal inertia about body axis 2",
            "clubhead principal inertia about body axis 3",
        ]
        .into_iter()
        .zip(self.principal_inertia_kgm2.iter())
        {
            positive(name, *value)?;
        }
        for (name, finite) in [
            ("clubhead CM position", is_finite(&self.cm_position_m)),
            ("clubhead CM velocity", is_finite(&self.cm_velocity_mps)),
            ("clubhead angular velocity", is_finite(&self.angular_velocity_radps)),
            ("contact point", is_finite(&self.contact_point_m)),
            ("face normal", is_finite(&self.face_normal)),
            ("clubhead orientation", self.orientation.iter().all(|x| x.is_finite())),
        ] {
            if !finite {
                return Err(ImpactError::NonFinite { name });
            }
        }
        let norm = self.face_normal.norm();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(ImpactError::NotUnitNormal { norm });
        }
        let orthogonality_error =
            (self.orientation.transpose() * self.orientation - Matrix3::identity()).amax();
        let determinant = self.orientation.determinant();
        if orthogonality_error > UNIT_TOLERANCE || determinant <= 0.0 {
            return Err(ImpactError::NotRotation { orthogonality_error, determinant });
        }
        Ok(())
    }

    /// Inverse inertia tensor about the centre of mass, in N: `R diag(1/I) Rᵀ`.
    fn inverse_inertia_in_ground(&self) -> Matrix3<f64> {
        let inverse_principal = self.principal_inertia_kgm2.map(f64::recip);
        self.orientation * Matrix3::from_diagonal(&inverse_principal) * self.orientation.transpose()
    }
}

/// Solves the impact of a clubhead on a ball at rest (see the module docs for the model).
///
/// The ball's centre is at `contact_point_m + r n`; its velocity and spin before impact are
/// zero. Fails with a typed error for invalid inputs, a clubhead not moving into the ball, or
/// a contact law that would pull the ball onto the face.
pub fn solve_impact(
    club: &ClubheadAtImpact,
    ball: &BallProperties,
    params: &ImpactParameters,
) -> Result<Launch, ImpactError> {
    club.validate()?;
    validate_ball(ball)?;
    validate_parameters(params)?;

    // Renormalised so the sub-1e-9 error a caller may pass does not leak into restitution.
    let n = club.face_normal.normalize();
    let r_ball = -ball.radius_m * n;
    let r_club = club.contact_point_m - club.cm_position_m;
    let inverse_inertia_club = club.inverse_inertia_in_ground();
    let inverse_inertia_ball = ball.inertia_kgm2.recip();

    let cross_ball = r_ball.cross_matrix();
    let cross_club = r_club.cross_matrix();
    let contact_matrix = Matrix3::identity() * (ball.mass_kg.recip() + club.mass_kg.recip())
        - cross_ball * cross_ball * inverse_inertia_ball
        - cross_club * inverse_inertia_club * cross_club;
    let cholesky = contact_matrix.cholesky().ok_or(ImpactError::SingularContactMatrix)?;

    // The ball is at rest, so the relative velocity is minus the club contact point's.
    let club_point_velocity = club.cm_velocity_mps + club.angular_velocity_radps.cross(&r_club);
    let u_before = -club_point_velocity;
    let u_normal = n.dot(&u_before);
    // A closing speed within rounding of zero (a face parallel to the path) is a graze.
    if u_normal.is_nan() || u_normal >= -1e-12 * u_before.norm() {
        return Err(ImpactError::NoApproach { normal_velocity_mps: u_normal });
    }
    let slip = u_before - u_normal * n;

    let e = params.restitution;
    let mu = params.friction;
    let rolling_impulse = cholesky.solve(&(-e * u_normal * n - u_before));
    let rolling_normal = n.dot(&rolling_impulse);
    let rolling_tangential = rolling_impulse - rolling_normal * n;

    let (impulse, regime) = if rolling_tangential.norm() <= mu * rolling_normal {
        (rolling_impulse, ContactRegime::Rolling)
    } else {
        let friction_direction = (-slip)
            .try_normalize(SLIP_ZERO_FRACTION * u_before.norm())
            .or_else(|| rolling_tangential.try_normalize(0.0))
            .unwrap_or_else(Vector3::zeros);
        let direction = n + mu * friction_direction;
        let normal_impulse = -(1.0 + e) * u_normal / n.dot(&(contact_matrix * direction));
        (normal_impulse * direction, ContactRegime::Sliding)
    };
    let normal_impulse = n.dot(&impulse);
    if !(normal_impulse > 0.0 && normal_impulse.is_finite()) {
        return Err(ImpactError::TensileImpulse { normal_impulse_ns: normal_impulse });
    }

    let ball_velocity = impulse / ball.mass_kg;
    let ball_spin = inverse_inertia_ball * r_ball.cross(&impulse);
    let clubhead_velocity = club.cm_velocity_mps - impulse / club.mass_kg;
    let clubhead_angular_velocity =
        club.angular_velocity_radps - inverse_inertia_club * r_club.cross(&impulse);

    let horizontal_speed = ball_velocity.xy().norm();
    let heading = Vector3::new(ball_velocity.x, ball_velocity.y, 0.0)
        .try_normalize(0.0)
        .unwrap_or_else(Vector3::x);
    let backspin = ball_spin.dot(&heading.cross(&Vector3::z()));
    let sidespin = -ball_spin.z;
    Ok(Launch {
        ball_velocity_mps: ball_velocity,
        ball_spin_radps: ball_spin,
        ball_speed_mps: ball_velocity.norm(),
        launch_angle_rad: ball_velocity.z.atan2(horizontal_speed),
        launch_direction_rad: (-ball_velocity.y).atan2(ball_velocity.x),
        backspin_radps: backspin,
        sidespin_radps: sidespin,
        spin_axis_tilt_rad: sidespin.atan2(backspin),
        clubhead_velocity_mps: clubhead_velocity,
        clubhead_angular_velocity_radps: clubhead_angular_velocity,
        impulse_ns: impulse,
        regime,
    })
}

/// Moves `arc` along the face from a point with outward unit normal `normal`, starting in the
/// unit tangent direction `tangent`: along a convex circle of `radius` curving away behind the
/// face, or a straight line for `None`. Returns the displacement and the normal at the end.
fn along_face(
    arc: f64,
    radius: Option<f64>,
    normal: &Vector3<f64>,
    tangent: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    match radius {
        None => (arc * tangent, *normal),
        Some(radius) => {
            let (sin, cos) = (arc / radius).sin_cos();
            (radius * (sin * tangent - (1.0 - cos) * normal), cos * normal + sin * tangent)
        }
    }
}

/// Unit vector at `elevation` above the horizontal whose horizontal part points `heading`
/// from +X toward −Y (the sign convention of path and face angles).
fn elevation_direction(elevation: f64, heading: f64) -> Vector3<f64> {
    let (sin_e, cos_e) = elevation.sin_cos();
    let (sin_h, cos_h) = heading.sin_cos();
    Vector3::new(cos_e * cos_h, -cos_e * sin_h, sin_e)
}

fn validate_ball(ball: &BallProperties) -> Result<(), ImpactError> {
    positive("ball mass", ball.mass_kg)?;
    positive("ball radius", ball.radius_m)?;
    positive("ball inertia", ball.inertia_kgm2)
}

fn validate_parameters(params: &ImpactParameters) -> Result<(), ImpactError> {
    if !(0.0..=1.0).contains(&params.restitution) {
        return Err(ImpactError::InvalidParameter {
            name: "restitution",
            value: params.restitution,
            expected: "a value in [0, 1]",
        });
    }
    if !(params.friction >= 0.0 && params.friction.is_finite()) {
        return Err(ImpactError::InvalidParameter {
            name: "friction",
            value: params.friction,
            expected: "a finite value >= 0",
        });
    }
    Ok(())
}

fn positive(name: &'static str, value: f64) -> Result<(), ImpactError> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(ImpactError::InvalidParameter { name, value, expected: "a positive finite value" })
    }
}

fn is_finite(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}
