//! An independent, hand-written implementation of the golfer's mechanics, the cross-check
//! (and the benchmark baseline) of the symbolically generated equations.
//!
//! It shares nothing with the generator's derivation: kinematics is the product of
//! exponentials of the model's address-pose joint lines (model reference sec. 1), the rigid
//! bodies' mass matrix comes from the composite rigid body algorithm and their forces from
//! recursive Newton–Euler (Featherstone, *Rigid Body Dynamics Algorithms*, 2008, ch. 5–6),
//! all with nalgebra 3-vectors. The club is the flexible Rayleigh beam of model reference
//! sec. 4 (module `beam`: Kane's method for translation and Lagrange's equations for the
//! section rotations, per Gauss–Legendre node), whose flexible coordinates follow the joint
//! coordinates in q: stretch, twist, bend toward the toe, bend toward e3, each in its basis
//! list's order. With every exponent list empty the beam is a rigid club; the original
//! lumped rigid club (one rigid body merged into the holding link, module `club`) is kept
//! as [`HandOptions::lumped_club`], the reference that the beam then reproduces.
//!
//! Equations: `M(q) q̈ = f(q, q̇, τ)` with `f = τ − c(q, q̇) + g(q) − K q_f − β K q̇_f`, τᵢ
//! acting directly on coordinate i; energy `T + V + U` with `V = −Σ m g·r_cm` and U the
//! strain energy.

mod beam;
mod club;
mod crba;
mod evaluate;
mod kinematics;
mod rnea;
mod spatial;

pub use club::{RigidClub, SHAFT_NODES, gauss_legendre, gauss_legendre_rule};
pub use evaluate::{accelerations, forces, free_rk4_step, mass_matrix};

use beam::Beam;
use kinematics::{Link, Workspace};
use model_spec::Model;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use spatial::{Inertia, Motion, Transform};

/// How the club is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HandOptions {
    /// Keep the foreshortening term `−½∫₀ˣ (v′² + w′²) dx̄` of the axial displacement (on by
    /// default; off only to show what it does, e.g. the loss of centrifugal stiffening).
    pub foreshortening: bool,
    /// Ignore the basis and merge the club, as one rigid body, into the holding link's
    /// inertia (the original rigid implementation; off by default).
    pub lumped_club: bool,
    /// Number of Gauss–Legendre nodes of the shaft's dynamics integrals; `None` (the
    /// default) takes the smallest rule that is exact for the basis (see the `beam` module).
    pub shaft_nodes: Option<usize>,
    /// Take the shaft sections' rotary inertia J = ρ·diag(2I, I, I) along the grip axes
    /// instead of the deformed section axes (the clubhead keeps its full rotation). The
    /// generated simulators make this choice, which changes the sections' O(ρI) term at
    /// first order in the deformation only; off by default.
    pub section_inertia_in_grip_axes: bool,
}

impl Default for HandOptions {
    fn default() -> Self {
        HandOptions {
            foreshortening: true,
            lumped_club: false,
            shaft_nodes: None,
            section_inertia_in_grip_axes: false,
        }
    }
}

/// A section of the shaft at a given q (see [`HandModel::shaft_section`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ShaftSection {
    /// Centroid in grip-frame components, `(x + u, v, w)` (m).
    pub centroid: Vector3<f64>,
    /// Centroid in N (m).
    pub position: Vector3<f64>,
    /// Section rotation R relative to the grip frame, grip-frame components.
    pub rotation: Matrix3<f64>,
}

/// The golfer and club, built once from a model; methods take `&mut self` only to reuse
/// the scratch buffers.
#[derive(Clone, Debug)]
pub struct HandModel {
    links: Vec<Link>,
    ws: Workspace,
    gravity: Vector3<f64>,
    /// The link each body moves with, `None` for a body fixed to ground.
    body_link: Vec<Option<usize>>,
    /// Potential energy of the bodies fixed to ground (constant, kept so that the energy is
    /// the model's `V = −Σ m g·r_cm` over every body).
    static_potential: f64,
    club: Option<RigidClub>,
    /// The link that carries the club (`None`: the club is fixed to ground).
    club_link: Option<usize>,
    /// The beam model of the club (`None`: no club, or the lumped rigid club).
    beam: Option<Beam>,
    /// Per link: does it carry the grip (is it the club's link or one of its ancestors)?
    grip_branch: Vec<bool>,
    /// Scratch for `inverse_dynamics` of the beam model.
    scratch_m: DMatrix<f64>,
    scratch_f: DVector<f64>,
    zeros: Vec<f64>,
}

/// The clubhead's state, everything in N.
#[derive(Clone, Debug, PartialEq)]
pub struct HandClubhead {
    /// Clubhead centre of mass (m).
    pub position: Vector3<f64>,
    /// Velocity of the clubhead centre of mass (m/s).
    pub velocity: Vector3<f64>,
    /// Angular velocity of the club (rad/s).
    pub angular_velocity: Vector3<f64>,
    /// Face centre F (m).
    pub face_centre: Vector3<f64>,
    /// Velocity of the face centre (m/s).
    pub face_centre_velocity: Vector3<f64>,
    /// Unit face normal n_F.
    pub face_normal: Vector3<f64>,
    /// Club orientation: columns e1, e2, e3 of the tip section (for the flexible shaft
    /// `R_grip R(L)`, orthonormal only to second order, as the model reference prescribes;
    /// the face normal is then not exactly of unit length either).
    pub orientation: Matrix3<f64>,
}

impl HandModel {
    /// [`HandModel::with_options`] with the defaults: flexible shaft with its declared
    /// basis, foreshortening on.
    pub fn new(model: &Model) -> Self {
        Self::with_options(model, HandOptions::default())
    }

    /// Builds the link tree: one link per joint axis (a universal joint's first axis gets a
    /// massless link), each body's inertia on the last link of its joint, bodies behind fixed
    /// joints merged into their parent's link, and the club either as a beam on the holding
    /// body's link or, with `lumped_club`, merged into that link's inertia.
    pub fn with_options(model: &Model, options: HandOptions) -> Self {
        let mut links: Vec<Link> = Vec::with_capacity(model.coordinates.len());
        let mut body_link: Vec<Option<usize>> = vec![None; model.bodies.len()];
        // Joints are ordered parents first, so the parent's link is known when we get here.
        for joint in &model.joints {
            let mut parent = joint.parent.and_then(|b| body_link[b]);
            let point = Vector3::from(joint.origin);
            for (axis, &coordinate) in joint.axes.iter().zip(&joint.coordinates) {
                links.push(Link::new(parent, coordinate, Vector3::from(*axis), point));
                parent = Some(links.len() - 1);
            }
            body_link[joint.child] = parent;
        }
        assert_eq!(links.len(), model.coordinates.len(), "one coordinate per joint axis");

        let joints = links.len();
        let gravity = Vector3::from(model.gravity);
        let mut static_mass = Inertia::zero();
        let mut attach = |link: Option<usize>, inertia: &Inertia| match link {
            Some(l) => links[l].inertia.add(inertia),
            None => static_mass.add(inertia),
        };
        for (body, &link) in model.bodies.iter().zip(&body_link) {
            let inertia = Inertia::from_centre_of_mass(
                body.mass,
                Vector3::from(body.com),
                Matrix3::from_fn(|r, c| body.inertia[r][c]),
            );
            attach(link, &inertia);
        }
        let club = model.club.as_ref().map(RigidClub::new);
        let club_link = model.club.as_ref().and_then(|c| body_link[c.held_by]);
        let beam = match (&model.club, options.lumped_club) {
            (Some(c), false) => Some(Beam::new(c, joints, &options)),
            _ => None,
        };
        if let (Some(club), None) = (&club, &beam) {
            attach(club_link, &club.spatial);
        }
        let static_potential = -gravity.dot(&static_mass.first_moment);
        let mut grip_branch = vec![false; joints];
        let mut l = club_link;
        while let Some(i) = l {
            grip_branch[i] = true;
            l = links[i].parent;
        }

        let n = joints + beam.as_ref().map_or(0, Beam::dof);
        HandModel {
            links,
            ws: Workspace::new(joints),
            gravity,
            body_link,
            static_potential,
            club,
            club_link,
            beam,
            grip_branch,
            scratch_m: DMatrix::zeros(n, n),
            scratch_f: DVector::zeros(n),
            zeros: vec![0.0; n],
        }
    }

    /// Number of degrees of freedom: joint coordinates, then the shaft's flexible ones.
    pub fn dof(&self) -> usize {
        self.links.len() + self.flexible_dof()
    }

    /// Number of joint coordinates (they come first in q).
    pub fn joint_dof(&self) -> usize {
        self.links.len()
    }

    /// Number of flexible coordinates of the shaft (zero for a rigid or lumped club).
    pub fn flexible_dof(&self) -> usize {
        self.beam.as_ref().map_or(0, Beam::dof)
    }

    /// The shaft's stiffness matrix K over the flexible coordinates (`U = ½ q_fᵀ K q_f`);
    /// `None` without a beam.
    pub fn stiffness(&self) -> Option<&DMatrix<f64>> {
        self.beam.as_ref().map(Beam::stiffness)
    }

    /// Number of Gauss–Legendre nodes of the shaft's dynamics integrals; `None` without a
    /// beam.
    pub fn shaft_nodes(&self) -> Option<usize> {
        self.beam.as_ref().map(Beam::nodes)
    }

    /// The rigid club's data, `None` for a model without a club.
    pub fn club(&self) -> Option<&RigidClub> {
        self.club.as_ref()
    }

    /// Kinetic plus potential energy, `½ Σ vᵢ·(Iᵢ vᵢ) − Σ m g·r_cm` (zero potential at the
    /// origin of N), plus the shaft's kinetic, gravitational and strain energy.
    pub fn energy(&mut self, q: &[f64], qd: &[f64]) -> f64 {
        self.update_joints(q);
        self.update_world();
        self.update_velocities(qd);
        let mut energy = self.static_potential;
        for (i, link) in self.links.iter().enumerate() {
            let v = &self.ws.vel[i];
            let x = &self.ws.world[i];
            let kinetic = 0.5 * v.dot(&link.inertia.momentum(v));
            let first_moment = x.rot * link.inertia.first_moment + x.pos * link.inertia.mass;
            energy += kinetic - self.gravity.dot(&first_moment);
        }
        if self.beam.is_some() {
            self.set_grip(false, true, false);
            let nj = self.links.len();
            let gravity = self.gravity;
            let beam = self.beam.as_mut().expect("checked");
            energy += beam.energy(&q[nj..], &qd[nj..], &gravity);
        }
        energy
    }

    /// The pose (R_B, p_B) of body `body` at q: a point with address position X is at
    /// `R_B X + p_B`.
    pub fn body_pose(&mut self, q: &[f64], body: usize) -> (Matrix3<f64>, Vector3<f64>) {
        self.update_joints(q);
        self.update_world();
        let x = self.body_link[body].map_or(Transform::identity(), |l| self.ws.world[l]);
        (x.rot, x.pos)
    }

    /// The clubhead's position, velocity and orientation at (q, q̇); `None` without a club.
    pub fn clubhead(&mut self, q: &[f64], qd: &[f64]) -> Option<HandClubhead> {
        self.club.as_ref()?;
        self.update_joints(q);
        self.update_world();
        self.update_velocities(qd);
        if self.beam.is_some() {
            return Some(self.flexible_clubhead(q, qd));
        }
        let (x, v) = match self.club_link {
            Some(l) => (self.ws.world[l], self.ws.vel[l]),
            None => (Transform::identity(), Motion::default()),
        };
        let club = self.club.as_ref()?;
        // v is in link coordinates (= address coordinates of the moved frame): the point with
        // address position X moves at R (v_O + ω × X).
        let velocity_of = |point: &Vector3<f64>| x.rot * (v.lin + v.ang.cross(point));
        Some(HandClubhead {
            position: x.point(&club.head_com),
            velocity: velocity_of(&club.head_com),
            angular_velocity: x.rot * v.ang,
            face_centre: x.point(&club.face_centre),
            face_centre_velocity: velocity_of(&club.face_centre),
            face_normal: x.rot * club.face_normal,
            orientation: x.rot * club.axes,
        })
    }

    /// The clubhead on the beam's tip section; needs the joint, world and velocity passes.
    fn flexible_clubhead(&mut self, q: &[f64], qd: &[f64]) -> HandClubhead {
        self.set_grip(false, true, false);
        let nj = self.links.len();
        let beam = self.beam.as_mut().expect("called with a beam");
        let (com, face, normal) = beam.head_points();
        let g = &beam.grip_motion;
        let (rot, origin, vel, omega) = (g.rot, g.origin, g.vel, g.omega);
        let s = beam.tip_section(&q[nj..], &qd[nj..]);
        // Points fixed in the head at `c` (tip-section components): ρ(L) + R c, moving at
        // ρ̇(L) + Ṙ c relative to the grip frame.
        let at = |c: &Vector3<f64>| {
            let rho = s.rho + s.r * c;
            let rel = s.rho_dot + s.r_dot * c;
            (origin + rot * rho, rot * (vel + omega.cross(&rho) + rel))
        };
        let (position, velocity) = at(&com);
        let (face_centre, face_centre_velocity) = at(&face);
        HandClubhead {
            position,
            velocity,
            angular_velocity: rot * (omega + s.omega_rel),
            face_centre,
            face_centre_velocity,
            face_normal: rot * s.r * normal,
            orientation: rot * s.r,
        }
    }

    /// Distance of the shaft tip's centroid from the undeformed shaft line of the grip frame,
    /// `√(v(L)² + w(L)²)` (m); zero for a rigid club.
    pub fn tip_deflection(&mut self, q: &[f64]) -> f64 {
        assert_eq!(q.len(), self.dof(), "q has the wrong length");
        let nj = self.links.len();
        match self.beam.as_mut() {
            None => 0.0,
            Some(beam) => {
                let zeros = &self.zeros[nj..];
                let s = beam.tip_section(&q[nj..], zeros);
                s.rho.y.hypot(s.rho.z)
            }
        }
    }

    /// The shaft section at ξ = x/L ∈ [0, 1] for configuration q; `None` without a beam.
    pub fn shaft_section(&mut self, q: &[f64], xi: f64) -> Option<ShaftSection> {
        self.beam.as_ref()?;
        self.update_joints(q);
        self.update_world();
        self.set_grip(false, false, false);
        let nj = self.links.len();
        let beam = self.beam.as_mut()?;
        let (rot, origin) = (beam.grip_motion.rot, beam.grip_motion.origin);
        let s = beam.section_at(xi, &q[nj..]);
        Some(ShaftSection { centroid: s.rho, position: origin + rot * s.rho, rotation: s.r })
    }

    /// The Jacobian `∂r/∂q` (3 × dof, N components) of the centroid of the section at ξ: a
    /// force P applied there does the generalized work `Jᵀ P`. Does not allocate; `false`
    /// without a beam.
    pub fn centroid_jacobian(&mut self, q: &[f64], xi: f64, jac: &mut DMatrix<f64>) -> bool {
        if self.beam.is_none() {
            return false;
        }
        assert_eq!(jac.shape(), (3, self.dof()), "Jacobian has the wrong shape");
        self.update_joints(q);
        self.update_world();
        self.set_grip(true, false, false);
        let nj = self.links.len();
        let beam = self.beam.as_mut().expect("checked");
        let rot = beam.grip_motion.rot;
        beam.section_at(xi, &q[nj..]);
        for (c, v) in beam.centroid_partials().iter().enumerate() {
            jac.set_column(c, &(rot * v));
        }
        true
    }

    /// Loads the beam's grip data from the link passes: the pose always, the joint partials
    /// (needs `update_world`), the velocity (needs `update_velocities` or the Newton–Euler
    /// pass) and the q̈-free acceleration (needs the Newton–Euler pass) on request.
    fn set_grip(&mut self, partials: bool, velocity: bool, acceleration: bool) {
        let Some(beam) = self.beam.as_mut() else { return };
        let x = self.club_link.map_or(Transform::identity(), |h| self.ws.world[h]);
        beam.set_grip_pose(&x.rot, &x.pos);
        if partials {
            for (j, link) in self.links.iter().enumerate() {
                let (ang, lin) = if self.grip_branch[j] {
                    // The joint's screw in N, then in the holding link's coordinates.
                    let xj = &self.ws.world[j];
                    let ang = xj.rot * link.screw.ang;
                    let lin = xj.rot * link.screw.lin + xj.pos.cross(&ang);
                    let m = x.motion_to_child(&Motion { ang, lin });
                    (m.ang, m.lin)
                } else {
                    (Vector3::zeros(), Vector3::zeros())
                };
                beam.set_joint_partial(link.coordinate, &ang, &lin);
            }
        }
        if velocity {
            let (v, a) = match self.club_link {
                Some(h) => (self.ws.vel[h], self.ws.acc[h]),
                // Fixed to ground: at rest, accelerating at −g (the base acceleration).
                None => (Motion::default(), Motion { ang: Vector3::zeros(), lin: -self.gravity }),
            };
            let a = if acceleration { a } else { Motion::default() };
            beam.set_grip_motion(&v.ang, &v.lin, &a.ang, &a.lin);
        }
    }
}
