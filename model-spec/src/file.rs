//! The JSON model file, exactly as written. Unknown fields are rejected so a typo never
//! silently falls back to a default.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A whole model file.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    /// Model name; also names the generated module.
    pub name: String,
    /// Free text for the reader.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// Gravitational acceleration in N (m/s²).
    pub gravity_mps2: [f64; 3],
    /// Rigid bodies of the golfer (the club is described separately under `club`).
    pub bodies: Vec<BodySpec>,
    /// The joint tree; exactly one joint has `parent: "ground"`.
    pub joints: Vec<JointSpec>,
    /// The club: shaft and clubhead, held by one body.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub club: Option<ClubSpec>,
    /// Muscle torque generators, one per driven coordinate.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub torque_generators: Vec<TorqueGeneratorSpec>,
    /// The generators' force–velocity factor (paper eq. 2).
    #[serde(default)]
    pub force_velocity: ForceVelocitySpec,
    /// Weights and bands of the swing objective (paper eq. 3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<ObjectiveSpec>,
    /// State at the start of the simulation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_state: Option<InitialStateSpec>,
    /// Coordinates whose motion is prescribed (driven joints): a spun-up hub, a club moved by
    /// captured kinematics.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub drives: Vec<DriveSpec>,
    /// The ball, its impact with the face and its flight; missing fields (or the whole
    /// section) take the model reference's values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ball: Option<BallSpec>,
}

/// The ball, the contact law and the air (model reference sections 5 and 6). Every field is
/// optional: the defaults are the reference's.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BallSpec {
    /// Mass (kg); the rules' minimum-weight ball, 45.93 g.
    #[schemars(range(min = BALL_MASS_KG.0, max = BALL_MASS_KG.1))]
    pub mass_kg: f64,
    /// Radius (m); the rules' 42.67 mm diameter.
    #[schemars(range(min = BALL_RADIUS_M.0, max = BALL_RADIUS_M.1))]
    pub radius_m: f64,
    /// Moment of inertia about a diameter as a fraction of m r² (0.4: a uniform sphere).
    pub inertia_factor: f64,
    /// Coefficient of restitution along the face normal, in [0, 1] (0.83: the rules' limit).
    pub restitution: f64,
    /// Coulomb friction coefficient between face and ball (0.4).
    pub friction: f64,
    /// Air density (kg/m³); 0 flies the ball in a vacuum (1.225: sea level).
    #[schemars(range(min = AIR_DENSITY_KG_M3.0, max = AIR_DENSITY_KG_M3.1))]
    pub air_density_kg_m3: f64,
    /// Dynamic viscosity of air (Pa·s), for the Reynolds number (1.81e-5).
    #[schemars(range(min = AIR_VISCOSITY_PA_S.0, max = AIR_VISCOSITY_PA_S.1))]
    pub air_viscosity_pa_s: f64,
    /// Spin decay constant λ in dω/dt = −λ ω |v| / r (2e-5).
    #[schemars(range(min = SPIN_DECAY.0, max = SPIN_DECAY.1))]
    pub spin_decay: f64,
    /// The drag and lift coefficients' model.
    pub aerodynamics: AerodynamicsSpec,
    /// Where the values come from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// The ball's mass range (kg): a factor of ten either side of the rules' 45.93 g, since the
/// impact and the aerodynamic coefficients are a golf ball's.
pub const BALL_MASS_KG: (f64, f64) = (0.004593, 0.4593);
/// The ball's radius range (m): a factor of ten either side of the rules' 21.335 mm.
pub const BALL_RADIUS_M: (f64, f64) = (0.0021335, 0.21335);
/// Air density range (kg/m³): 0 is a vacuum; sea level is 1.225, the coldest air golf is
/// played in about 1.4.
pub const AIR_DENSITY_KG_M3: (f64, f64) = (0.0, 2.0);
/// Air viscosity range (Pa·s): air's is 1.6–2.0e-5 from −20 to 60 °C; a tenth to ten times.
pub const AIR_VISCOSITY_PA_S: (f64, f64) = (1.8e-6, 1.8e-4);
/// Spin decay range: λ = 2e-5 loses about 5 % of the spin per second, 0.01 all of it within
/// a tenth of a second; beyond, faster than the flight's steps follow.
pub const SPIN_DECAY: (f64, f64) = (0.0, 0.01);

impl Default for BallSpec {
    fn default() -> Self {
        BallSpec {
            mass_kg: 0.04593,
            radius_m: 0.021335,
            inertia_factor: 0.4,
            restitution: 0.83,
            friction: 0.4,
            air_density_kg_m3: 1.225,
            air_viscosity_pa_s: 1.81e-5,
            spin_decay: 2e-5,
            aerodynamics: AerodynamicsSpec::default(),
            source: None,
        }
    }
}

/// Drag and lift coefficient models of a golf ball.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AerodynamicsSpec {
    /// The USGA regression in spin ratio and Reynolds number (Quintavalla 2002), fitted to
    /// driver launches.
    #[default]
    Usga,
    /// Smits & Smith (1994).
    SmitsSmith,
}

/// A driven coordinate: its angle, rate and acceleration are functions of time.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DriveSpec {
    /// The driven coordinate (not also moved by a torque generator).
    pub coordinate: String,
    /// Its motion.
    pub motion: MotionSpec,
    /// Where the motion comes from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// A prescribed motion θ(t), t ≥ 0 from the start of the simulation.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MotionSpec {
    /// Kane, Ryan & Banerjee's (1987) spin-up from rest: θ̇ = (Ωs/T)(t − (T/2π) sin(2πt/T))
    /// until T, Ωs after.
    SpinUp {
        /// Ωs (rad/s), positive.
        final_rate_radps: f64,
        /// T (s), positive.
        duration_s: f64,
    },
    /// Captured kinematics: the natural cubic spline through the samples (rate and
    /// acceleration from it); before the first and after the last sample, the end rate.
    Samples {
        /// Sample times (s), strictly increasing, at least two.
        times_s: Vec<f64>,
        /// Angles at those times (degrees).
        angles_deg: Vec<f64>,
    },
}

/// A right-handed frame placed in N at the address pose.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrameSpec {
    /// Origin in N (m).
    pub origin_m: [f64; 3],
    /// Direction of the frame's z axis in N (normalised on load).
    pub z_axis: [f64; 3],
    /// Direction of the frame's x axis in N; must be perpendicular to `z_axis`.
    pub x_axis: [f64; 3],
}

/// A rigid body. Its principal axes of inertia are the axes of its frame.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Unique name.
    pub name: String,
    /// Mass (kg), positive.
    pub mass_kg: f64,
    /// The body frame at the address pose.
    pub frame: FrameSpec,
    /// Centre of mass in the body frame (m).
    pub com_m: [f64; 3],
    /// Principal moments of inertia about the centre of mass, along the frame's x, y, z (kg·m²).
    pub principal_inertia_kgm2: [f64; 3],
    /// Where the values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// Kind of joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// One rotation about `axis`.
    Revolute,
    /// Rotation about `axes[0]` (fixed in the parent) then about `axes[1]` (fixed in the child).
    Universal,
    /// No relative motion.
    Fixed,
}

/// A joint between a parent (a body or `"ground"`) and a child body.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JointSpec {
    /// Unique name.
    pub name: String,
    /// Kind of joint.
    #[serde(rename = "type")]
    pub kind: JointKind,
    /// Parent body name, or `"ground"`.
    pub parent: String,
    /// Child body name.
    pub child: String,
    /// Joint centre in N at the address pose (m).
    pub origin_m: [f64; 3],
    /// Revolute joints: the rotation axis in N at the address pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<[f64; 3]>,
    /// Universal joints: the two rotation axes in N at the address pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axes: Option<[[f64; 3]; 2]>,
    /// Names of the generalized coordinates, one per rotation axis (right-hand rule about it).
    #[serde(default)]
    pub coordinates: Vec<String>,
    /// Where the geometry comes from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// The club, held rigidly by one body at the grip point.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClubSpec {
    /// The body that holds the club.
    pub held_by: String,
    /// Grip point G (start of the shaft, x = 0) in N at address (m).
    pub grip_m: [f64; 3],
    /// Shaft direction e1 (grip → tip) in N at address.
    pub shaft_axis: [f64; 3],
    /// Toe direction e2 in N at address; perpendicular to `shaft_axis`.
    pub toe_axis: [f64; 3],
    /// The shaft.
    pub shaft: ShaftRef,
    /// The clubhead at the shaft tip.
    pub clubhead: ClubheadSpec,
}

/// A shaft file and the polynomial basis of its deformation fields.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShaftRef {
    /// Shaft file, relative to the model file.
    pub file: String,
    /// Shape-function exponents of each deformation field; empty lists make the field rigid.
    #[serde(default)]
    pub basis: BasisSpec,
    /// Keep the foreshortening term −½∫(v′² + w′²) of the axial displacement, which carries
    /// the centrifugal stiffening (on by default; off only to show why it matters).
    #[serde(default = "default_true")]
    pub foreshortening: bool,
    /// The frame of the sections' rotary inertia ρ·diag(2I, I, I).
    #[serde(default)]
    pub section_inertia: SectionInertia,
    /// How the swing treats the stretch coordinate: integrated, or condensed quasi-statically.
    #[serde(default)]
    pub axial: Axial,
}

/// How a swing treats the shaft's stretch, whose mode (about 900 Hz in the golfer's hands) is
/// the stiffest of the equations. A setting of the swing, not of the equations: every simulator
/// flies both.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Axial {
    /// The stretch is a coordinate like the others, integrated with its inertia and damping.
    #[default]
    Dynamic,
    /// The stretch is solved from the axial row's balance at every evaluation (no axial
    /// inertia, no stretch rate in the forces), so the stretch and the foreshortening stay in
    /// the model and its mode leaves it. Needs a stretch basis of one term.
    QuasiStatic,
}

/// The frame in which a shaft section's rotary inertia ρ·diag(2I, I, I) acts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SectionInertia {
    /// The deformed section's own frame, as the model reference has it (sec. 4).
    #[default]
    SectionFrame,
    /// The undeformed grip axes: the sections' angular velocity is not rotated into their
    /// bent frame. Their rotary inertia is about 1e-6 of the club's about the grip: for the
    /// golfer with the blue shaft this changes M and f by 2e-6 of a row, and what the user
    /// reads by at most 1e-9 s, 9e-7 m/s, 5e-5° and 0.15 mm of carry (measured on its
    /// optima), while the section frame's rotation makes the emitted arithmetic five times
    /// larger.
    GripAxes,
}

fn default_true() -> bool {
    true
}

/// Exponents `k` of the shape functions `ξ^k` of each deformation field (ξ = x/L).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BasisSpec {
    /// Axial stretch s (k ≥ 1 for a clamped grip).
    #[serde(default = "default_linear")]
    pub stretch: Vec<u32>,
    /// Twist φ about the centroid (k ≥ 1).
    #[serde(default = "default_linear")]
    pub twist: Vec<u32>,
    /// Bending v toward the toe, e2 (k ≥ 2: zero deflection and slope at the grip).
    #[serde(default = "default_cubic")]
    pub bend_toe: Vec<u32>,
    /// Bending w toward e3, behind the face (k ≥ 2).
    #[serde(default = "default_cubic")]
    pub bend_face: Vec<u32>,
}

fn default_linear() -> Vec<u32> {
    vec![1]
}
fn default_cubic() -> Vec<u32> {
    vec![2, 3]
}

impl Default for BasisSpec {
    fn default() -> Self {
        BasisSpec {
            stretch: default_linear(),
            twist: default_linear(),
            bend_toe: default_cubic(),
            bend_face: default_cubic(),
        }
    }
}

impl BasisSpec {
    /// Every field rigid: the club is one rigid body.
    pub fn rigid() -> Self {
        BasisSpec { stretch: vec![], twist: vec![], bend_toe: vec![], bend_face: vec![] }
    }

    /// The fields with their exponents, in coordinate order: stretch, twist, bending toward
    /// the toe, bending toward the face.
    pub fn fields(&self) -> [(&'static str, &[u32]); 4] {
        [
            ("stretch", &self.stretch),
            ("twist", &self.twist),
            ("bend_toe", &self.bend_toe),
            ("bend_face", &self.bend_face),
        ]
    }

    /// The generalized coordinates these shape functions give, `shaft_{field}_{k}` in
    /// coordinate order: the names a simulator generated with this basis reports.
    pub fn coordinate_names(&self) -> Vec<String> {
        self.fields()
            .iter()
            .flat_map(|(field, exps)| exps.iter().map(move |k| format!("shaft_{field}_{k}")))
            .collect()
    }
}

/// A club file: a club's length and clubhead to fly with a model's golfer and any shaft, on
/// the parametric simulator, without a rebuild. What it leaves out stays the model's.
#[derive(Debug, Clone, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClubFile {
    /// The shaft's length from the grip to the tip (m). The shaft's property polynomials are
    /// in ξ = x/L, so another length stretches its profile evenly.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// The clubhead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clubhead: Option<ClubheadSpec>,
    /// Where the values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// The clubhead, fixed to the tip section frame (e1 along the shaft, e2 toward the toe,
/// e3 = e1 × e2 behind the face).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClubheadSpec {
    /// Mass (kg).
    pub mass_kg: f64,
    /// Centre of mass from the shaft tip, components along e1, e2, e3 (m).
    pub com_m: [f64; 3],
    /// Principal inertia about the centre of mass along e1, e2, e3 (kg·m²).
    pub principal_inertia_kgm2: [f64; 3],
    /// Face centre F is this far in front of the centre of mass, along −e3 (m).
    pub face_centre_depth_m: f64,
    /// Static loft λ: at address the face normal is (cos λ, 0, sin λ) in N (degrees).
    pub static_loft_deg: f64,
    /// Where the values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// The force–velocity factor f(ω) of every torque generator: its law and its eccentric cap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ForceVelocitySpec {
    /// The law (default `hill`).
    #[serde(default)]
    pub law: ForceVelocityLaw,
    /// The largest factor in eccentric motion (ω < 0), a number from 1 to 2 (default 1.5), or
    /// `"none"`: the law unbounded up to its pole, where the swing then fails.
    #[serde(default)]
    pub eccentric_plateau: EccentricPlateau,
}

impl Default for ForceVelocitySpec {
    fn default() -> Self {
        Self { law: ForceVelocityLaw::Hill, eccentric_plateau: EccentricPlateau::default() }
    }
}

/// The force–velocity law of eq. 2.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ForceVelocityLaw {
    /// Hill's (ωmax − ω)/(ωmax + Γω): 1 at rest, 0 at ωmax (the model reference's reading of
    /// the paper's misprinted eq. 2).
    #[default]
    Hill,
    /// The magnitude of eq. 2 as printed, (ωmax − ω)/(ω + Γωmax): 1/Γ at rest, 0 at ωmax.
    PrintedMagnitude,
}

/// The eccentric cap on the force–velocity factor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum EccentricPlateau {
    /// The largest factor.
    Factor(f64),
    /// No cap.
    Unbounded(NoPlateau),
}

impl Default for EccentricPlateau {
    /// 1.5: an eccentric muscle resists with about 1.5 times its isometric torque, the
    /// conventional Hill-model value.
    fn default() -> Self {
        EccentricPlateau::Factor(1.5)
    }
}

/// `"none"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum NoPlateau {
    /// No cap.
    None,
}

/// A muscle torque generator (paper eq. 1–2, Table 2) acting on one coordinate.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TorqueGeneratorSpec {
    /// Unique name.
    pub name: String,
    /// The coordinate it drives (positive: the downswing direction).
    pub coordinate: String,
    /// Peak isometric torque Tm (N·m).
    pub max_torque_nm: f64,
    /// Activation time constant τ_act (s).
    pub activation_time_s: f64,
    /// Deactivation time constant τ_deact (s).
    pub deactivation_time_s: f64,
    /// Shape factor Γ of the force–velocity curve.
    pub gamma: f64,
    /// Rate ωmax at which the generator can no longer produce torque (rad/s).
    pub max_velocity_radps: f64,
    /// Where the values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// Weights (per degree) of the penalty terms of the objective, paper eq. 3.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveWeights {
    /// W_a on the attack angle outside its band (m/s per degree).
    pub attack: f64,
    /// W_ha on the path angle (m/s per degree).
    pub path: f64,
    /// W_c on the face angle (m/s per degree).
    pub face: f64,
    /// W_l on the dynamic loft outside its band (m/s per degree).
    pub loft: f64,
    /// Optional weight on the face-centre offset at impact (m/s per metre; 0 in the paper).
    #[serde(default)]
    pub face_offset: f64,
}

/// The swing objective and what makes a swing infeasible.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    /// Penalty weights.
    pub weights: ObjectiveWeights,
    /// Attack angle band without penalty (degrees).
    pub attack_band_deg: [f64; 2],
    /// Dynamic loft band without penalty (degrees).
    pub loft_band_deg: [f64; 2],
    /// A swing that has not reached impact by then is infeasible (s).
    pub max_time_s: f64,
    /// A swing whose shaft tip deflects more than this is infeasible (m).
    pub max_tip_deflection_m: f64,
    /// Where the values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// Initial joint angles and rates, by coordinate name; missing coordinates start at zero.
#[derive(Debug, Clone, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialStateSpec {
    /// Angles (degrees).
    #[serde(default, deserialize_with = "crate::unique::numbers_by_name")]
    pub angles_deg: BTreeMap<String, f64>,
    /// Rates (degrees per second).
    #[serde(default, deserialize_with = "crate::unique::numbers_by_name")]
    pub rates_degps: BTreeMap<String, f64>,
    /// Why these values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}
