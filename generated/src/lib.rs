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

/// A section property that weights an integral along the shaft (mirrors the generator's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaftWeight {
    /// ρA (kg/m).
    MassPerLength,
    /// ρI (kg·m).
    RotaryInertiaPerLength,
    /// EA (N).
    AxialStiffness,
    /// EI (N·m²).
    BendingStiffness,
    /// GJ = 2GI (N·m²).
    TorsionalStiffness,
}

/// One run-time input of a parametric simulator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Invariant {
    /// ∫₀ᴸ w(x/L) (x/L)ᵏ dx for the weight w and power k.
    Moment(ShaftWeight, usize),
    /// The stiffness-proportional damping coefficient (s).
    Damping,
}

/// A shaft's data as a parametric simulator needs them: polynomial coefficients in ascending
/// powers of ξ = x/L, SI units.
#[derive(Debug, Clone, Copy)]
pub struct ShaftProperties<'a> {
    /// Length L (m).
    pub length: f64,
    /// Density ρ (kg/m³).
    pub density: f64,
    /// A(ξ) (m²).
    pub area: &'a [f64],
    /// E(ξ) (Pa).
    pub youngs_modulus: &'a [f64],
    /// G(ξ) (Pa).
    pub shear_modulus: &'a [f64],
    /// I(ξ) (m⁴).
    pub second_moment: &'a [f64],
    /// Stiffness-proportional damping coefficient (s).
    pub damping: f64,
}

impl ShaftProperties<'_> {
    /// The value of one invariant: L Σᵢ wᵢ/(i + k + 1) for the weight polynomial w.
    pub fn invariant(&self, invariant: Invariant) -> f64 {
        let (weight, k) = match invariant {
            Invariant::Damping => return self.damping,
            Invariant::Moment(w, k) => (w, k),
        };
        // ∫₀¹ (Σᵢ aᵢ ξⁱ)(Σⱼ bⱼ ξʲ) ξᵏ dξ without forming the product polynomial.
        let product = |a: &[f64], b: &[f64], scale: f64| -> f64 {
            let mut sum = 0.0;
            for (i, x) in a.iter().enumerate() {
                for (j, y) in b.iter().enumerate() {
                    sum += x * y / (i + j + k + 1) as f64;
                }
            }
            scale * sum
        };
        let one = [1.0];
        let value = match weight {
            ShaftWeight::MassPerLength => product(self.area, &one, self.density),
            ShaftWeight::RotaryInertiaPerLength => product(self.second_moment, &one, self.density),
            ShaftWeight::AxialStiffness => product(self.youngs_modulus, self.area, 1.0),
            ShaftWeight::BendingStiffness => product(self.youngs_modulus, self.second_moment, 1.0),
            ShaftWeight::TorsionalStiffness => product(self.shear_modulus, self.second_moment, 2.0),
        };
        self.length * value
    }
}
