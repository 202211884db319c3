//! Simulators emitted by `cargo xtask gen` from the models in `model-spec/models/`.
//!
//! Each module under [`models`] is one model: a unit struct `Simulator` implementing
//! [`Multibody`] (and [`Club`] when the model has a club). Everything in those modules is
//! generated; this file only defines the interface they implement. Units are SI, angles in
//! radians, vectors in the ground frame N (X down-range, Z up, Y = Z × X).

#![warn(missing_docs)]

/// `fma_sum!(acc; a₁, b₁; a₂, b₂; …)` is acc + a₁b₁ + a₂b₂ + … in that order, for the emitted
/// code: one fused multiply-add (and one rounding) per product where the target has FMA, a
/// multiplication and an addition otherwise, since the software `mul_add` that would stand in
/// for the instruction is far slower than both. A macro, so that the thousands of sums stay
/// plain arithmetic for the compiler.
#[cfg(target_feature = "fma")]
macro_rules! fma_sum {
    ($acc:expr; $($a:expr, $b:expr);+) => {{
        let sum = $acc;
        $(let sum = f64::mul_add($a, $b, sum);)+
        sum
    }};
}

#[cfg(not(target_feature = "fma"))]
macro_rules! fma_sum {
    ($acc:expr; $($a:expr, $b:expr);+) => {{
        let sum = $acc;
        $(let sum = $a * $b + sum;)+
        sum
    }};
}

pub mod models;

/// Equations of motion M(q) q̈ = f(q, q̇, τ) of a model with `N` generalized coordinates.
pub trait Multibody<const N: usize> {
    /// `model_spec::Model::mechanics_fingerprint` of the model the equations were derived
    /// from, so that a run can refuse a model edited since; `None` for equations written by
    /// hand.
    const MECHANICS_FINGERPRINT: Option<u64> = None;
    /// For a flexible shaft, whether its equations keep the foreshortening term (the model's
    /// switch, which they compile in); `None` without shape functions or for hand-written
    /// equations.
    const FORESHORTENING: Option<bool> = None;
    /// For a flexible shaft, whether its equations take the sections' rotary inertia along
    /// the grip axes instead of the deformed sections' frame (the model's switch, compiled
    /// in); `None` without shape functions or for hand-written equations.
    const SECTION_INERTIA_IN_GRIP_AXES: Option<bool> = None;
    /// The shaft folded into the equations: its name and `model_spec::Shaft::fingerprint`,
    /// so that a run can refuse a shaft file edited since; `None` for a parametric simulator,
    /// one without a club, or hand-written equations.
    const SHAFT: Option<(&'static str, u64)> = None;
    /// Whether the clubhead is a run-time input (a parametric simulator): the simulator's
    /// `MECHANICS_FINGERPRINT` is then `model_spec::Model::fingerprint_without_clubhead`.
    const CLUBHEAD_AT_RUN_TIME: bool = false;
    /// Names of the generalized coordinates, in state order.
    fn coordinates(&self) -> [&'static str; N];
    /// The symmetric positive-definite mass matrix M(q).
    fn mass_matrix(&self, q: &[f64; N], m: &mut [[f64; N]; N]);
    /// Generalized forces f = τ − (velocity-dependent terms) + (gravity), with τ the
    /// generalized torques applied along each coordinate (N·m).
    fn forces(&self, q: &[f64; N], u: &[f64; N], tau: &[f64; N], f: &mut [f64; N]);
    /// M and f together, sharing the kinematics both need: what an integrator calls.
    fn dynamics(
        &self,
        q: &[f64; N],
        u: &[f64; N],
        tau: &[f64; N],
        m: &mut [[f64; N]; N],
        f: &mut [f64; N],
    ) {
        self.mass_matrix(q, m);
        self.forces(q, u, tau, f);
    }
    /// Total energy, kinetic plus gravitational (J), zero potential at the origin of N.
    fn energy(&self, q: &[f64; N], u: &[f64; N]) -> f64;
    /// Whether [`tangent`](Self::tangent) is emitted for these equations (models with a club).
    const TANGENT: bool = false;
    /// The tangent of the residual r = f(q, q̇, τ) − M(q) a along `along = [dq, dq̇, dτ]` at
    /// `at = [q, q̇, τ, a]`, a held fixed: `out = ∂r/∂q·dq + ∂f/∂q̇·dq̇ + ∂f/∂τ·dτ`, exact (the
    /// generator differentiates the equations in forward mode). With a = q̈ it is what a
    /// forward sensitivity of the motion needs: M·dq̈ = `out`. Equations without it
    /// ([`TANGENT`](Self::TANGENT) false, such as hand-written ones) fill `out` with NaN.
    fn tangent(&self, at: &[[f64; N]; 4], along: &[[f64; N]; 3], out: &mut [f64; N]) {
        let _ = (at, along);
        out.fill(f64::NAN);
    }
}

/// Kinematic state of the clubhead, in N.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ClubheadState {
    /// Centre of mass (m).
    pub com: [f64; 3],
    /// Velocity of the centre of mass (m/s).
    pub com_velocity: [f64; 3],
    /// Angular velocity (rad/s).
    pub angular_velocity: [f64; 3],
    /// Face centre F (m).
    pub face_centre: [f64; 3],
    /// Velocity of the face-centre point (m/s).
    pub face_centre_velocity: [f64; 3],
    /// Unit outward face normal.
    pub face_normal: [f64; 3],
    /// Orientation of the tip section: columns e1 (along the shaft), e2 (toward the toe),
    /// e3 (behind the face) in N.
    pub orientation: [[f64; 3]; 3],
}

/// A model with a club: the clubhead's state from (q, q̇).
pub trait Club<const N: usize>: Multibody<N> {
    /// Fills `out` with the clubhead's state.
    fn clubhead(&self, q: &[f64; N], u: &[f64; N], out: &mut ClubheadState);
    /// Distance of the shaft tip's centroid from the undeformed shaft line (m).
    fn tip_deflection(&self, q: &[f64; N]) -> f64;
}

/// Where the golfer and the club are, in N (m): what a picture of the swing draws.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Pose {
    /// Joint centres, in the order of [`Skeleton::JOINTS`].
    pub joints: Vec<[f64; 3]>,
    /// The shaft's centroid line at equally spaced stations ξ = x/L from the grip (ξ = 0)
    /// to the tip (ξ = 1), deformed by the flexible coordinates.
    pub shaft: Vec<[f64; 3]>,
    /// Where the same stations would be on the undeformed shaft in the same grip frame:
    /// `shaft[k] − shaft_undeformed[k]` is the deflection of station k.
    pub shaft_undeformed: Vec<[f64; 3]>,
}

/// A model with a club whose pose can be drawn: the joint centres and the shaft's centreline
/// from q.
pub trait Skeleton<const N: usize>: Club<N> {
    /// Names of the model's joints, in the order of [`Pose::joints`].
    const JOINTS: &'static [&'static str];
    /// The pose at `q`.
    fn pose(&self, q: &[f64; N]) -> Pose;
}

// What a parametric simulator takes at run time, defined once with the generator.
pub use shaft_invariants::{HeadInput, HeadProperties, Invariant, ShaftProperties, ShaftWeight};
