//! The validated model: names resolved to indices, axes normalised, joints ordered so that
//! every parent comes before its children.

use crate::{Axial, BasisSpec, ForceVelocityLaw, SectionInertia, Shaft};
use shaft_invariants::HeadProperties;
use std::path::PathBuf;

/// A rigid body, with its inertial data expressed in N at the address pose.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Name.
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in N at address (m).
    pub com: [f64; 3],
    /// Inertia tensor about the centre of mass, in N axes at address (kg·m²).
    pub inertia: [[f64; 3]; 3],
}

/// A joint with resolved parent and child.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// Name.
    pub name: String,
    /// Parent body index, `None` for ground.
    pub parent: Option<usize>,
    /// Child body index.
    pub child: usize,
    /// Joint centre in N at address (m).
    pub origin: [f64; 3],
    /// Unit rotation axes in N at address, applied in order (0 for fixed, 1 revolute, 2 universal).
    pub axes: Vec<[f64; 3]>,
    /// Index into [`Model::coordinates`] of each axis's coordinate.
    pub coordinates: Vec<usize>,
}

/// The clubhead, in the tip section frame (e1, e2, e3).
#[derive(Debug, Clone, PartialEq)]
pub struct Clubhead {
    /// Mass (kg).
    pub mass: f64,
    /// CM offset from the tip along e1, e2, e3 (m).
    pub com: [f64; 3],
    /// Principal inertia along e1, e2, e3 (kg·m²).
    pub principal_inertia: [f64; 3],
    /// Face centre depth in front of the CM along −e3 (m).
    pub face_centre_depth: f64,
    /// Static loft (rad).
    pub static_loft: f64,
}

impl Clubhead {
    /// The clubhead as the generator folds it into a simulator and as a parametric simulator
    /// takes it at run time.
    pub fn properties(&self) -> HeadProperties {
        HeadProperties {
            mass: self.mass,
            com: self.com,
            principal_inertia: self.principal_inertia,
            face_centre_depth: self.face_centre_depth,
            static_loft: self.static_loft,
        }
    }
}

/// A club to fly instead of the model's: a validated [`ClubFile`](crate::ClubFile).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ClubChange {
    /// The shaft's length (m), its profile stretched to it.
    pub length: Option<f64>,
    /// The clubhead.
    pub clubhead: Option<Clubhead>,
}

impl ClubChange {
    /// Whether it changes nothing.
    pub fn is_empty(&self) -> bool {
        self.length.is_none() && self.clubhead.is_none()
    }

    /// `club` with the change.
    pub fn apply(&self, club: &mut Club) {
        if let Some(length) = self.length {
            club.shaft.length = length;
        }
        if let Some(head) = &self.clubhead {
            club.clubhead = head.clone();
        }
    }
}

/// The club.
#[derive(Debug, Clone, PartialEq)]
pub struct Club {
    /// Index of the body holding the club.
    pub held_by: usize,
    /// Grip point in N at address (m).
    pub grip: [f64; 3],
    /// Unit e1 in N at address.
    pub shaft_axis: [f64; 3],
    /// Unit e2 in N at address.
    pub toe_axis: [f64; 3],
    /// The shaft's properties.
    pub shaft: Shaft,
    /// The shaft file they were read from (the model's directory joined with its `file`):
    /// the simulators' own shaft files sit beside it, as `<name>.json`.
    pub shaft_file: PathBuf,
    /// The shaft's deformation basis.
    pub basis: BasisSpec,
    /// Whether the axial displacement keeps its foreshortening term.
    pub foreshortening: bool,
    /// The frame of the sections' rotary inertia.
    pub section_inertia: SectionInertia,
    /// How a swing treats the stretch.
    pub axial: Axial,
    /// The clubhead.
    pub clubhead: Clubhead,
}

/// A torque generator, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueGenerator {
    /// Name.
    pub name: String,
    /// Index of the driven coordinate.
    pub coordinate: usize,
    /// Tm (N·m).
    pub max_torque: f64,
    /// τ_act (s).
    pub activation_time: f64,
    /// τ_deact (s).
    pub deactivation_time: f64,
    /// Γ.
    pub gamma: f64,
    /// ωmax (rad/s).
    pub max_velocity: f64,
    /// The force–velocity law.
    pub law: ForceVelocityLaw,
    /// The eccentric cap on the factor; `None`: unbounded.
    pub eccentric_plateau: Option<f64>,
}

/// Objective weights and bands, angles in degrees as in the paper's eq. 3.
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// W_a, W_ha, W_c, W_l (m/s per degree).
    pub weights: [f64; 4],
    /// Weight on the face-centre offset at impact (m/s per m).
    pub face_offset_weight: f64,
    /// Attack band (degrees).
    pub attack_band_deg: [f64; 2],
    /// Loft band (degrees).
    pub loft_band_deg: [f64; 2],
    /// Latest admissible impact (s).
    pub max_time: f64,
    /// Largest admissible tip deflection (m).
    pub max_tip_deflection: f64,
}

/// Initial coordinates and rates (rad, rad/s), one entry per coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialState {
    /// Angles (rad).
    pub angles: Vec<f64>,
    /// Rates (rad/s).
    pub rates: Vec<f64>,
}

/// A validated model.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Name.
    pub name: String,
    /// The file it was loaded from.
    pub file: std::path::PathBuf,
    /// Gravity in N (m/s²).
    pub gravity: [f64; 3],
    /// Bodies, in file order.
    pub bodies: Vec<Body>,
    /// Joints, parents before children.
    pub joints: Vec<Joint>,
    /// Names of the generalized coordinates, in joint order.
    pub coordinates: Vec<String>,
    /// The club, if any.
    pub club: Option<Club>,
    /// Torque generators.
    pub torque_generators: Vec<TorqueGenerator>,
    /// Objective, if any.
    pub objective: Option<Objective>,
    /// Initial state.
    pub initial_state: InitialState,
    /// Driven coordinates.
    pub drives: Vec<Drive>,
    /// The ball, its contact with the face and the air it flies through.
    pub ball: Ball,
}

/// The ball and its environment, validated (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball {
    /// Mass (kg).
    pub mass: f64,
    /// Radius (m).
    pub radius: f64,
    /// Moment of inertia about a diameter (kg·m²).
    pub inertia: f64,
    /// Coefficient of restitution along the face normal.
    pub restitution: f64,
    /// Coulomb friction coefficient between face and ball.
    pub friction: f64,
    /// Air density (kg/m³).
    pub air_density: f64,
    /// Dynamic viscosity of air (Pa·s).
    pub air_viscosity: f64,
    /// Spin decay constant λ (dimensionless).
    pub spin_decay: f64,
    /// Drag and lift coefficient model.
    pub aerodynamics: Aerodynamics,
}

/// Drag and lift coefficient model.
pub type Aerodynamics = crate::AerodynamicsSpec;

/// A driven coordinate, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct Drive {
    /// Index into [`Model::coordinates`].
    pub coordinate: usize,
    /// Its motion.
    pub motion: Motion,
}

/// A prescribed motion, SI units.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    /// Kane, Ryan & Banerjee's spin-up to `final_rate` (rad/s) over `duration` (s).
    SpinUp {
        /// Ωs (rad/s).
        final_rate: f64,
        /// T (s).
        duration: f64,
    },
    /// The natural cubic spline through `(times, angles)` (s, rad).
    Samples {
        /// Strictly increasing times (s).
        times: Vec<f64>,
        /// Angles (rad).
        angles: Vec<f64>,
    },
}

impl Model {
    /// Number of rigid-body coordinates (joint angles).
    pub fn joint_dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Index of a coordinate by name.
    pub fn coordinate(&self, name: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c == name)
    }
}
