//! Equations of motion of a tree of rigid bodies by Kane's method, organised recursively so
//! that the emitted code stays small.
//!
//! Every joint axis k gets a *link frame*: a constant orthonormal basis C_k whose z axis is
//! the joint axis, at the joint centre. Between a link and its parent the rotation is
//! E_k = D_k R_z(q_k) with the constant D_k = C_parentᵀ C_k, so every vector is carried in
//! link coordinates and the only trigonometry is one `sin_cos` per coordinate.
//!
//! - Outward: angular velocity ω, the q̈-free angular acceleration α₀ and the q̈-free
//!   acceleration a₀ of each link origin, with the base accelerating at −g so that gravity
//!   enters as an inertia force (the usual Newton–Euler device).
//! - Generalized forces: Kane's f_r = τ_r + Σ_b V_{b,r}·F_b + W_{b,r}·T_b with the partial
//!   velocities of a downstream body V = z_r × (r − o_r), W = z_r, which is the z
//!   component, in link r's frame, of the resultant moment about o_r of the inertia forces
//!   of everything outboard of it: accumulated inward link by link.
//! - Mass matrix: M_rk = z_r · (moment about o_r of the inertia forces caused by a unit
//!   q̈_k), from the composite body outboard of link k (mass, first moment, inertia about
//!   o_k) carried inward to every ancestor r.

mod bodies;
mod club;
mod composite;
mod links;

use super::beam::{self, BeamOptions};
use super::vector::{self, M3, V3};
use crate::expr::{Arena, Id, Symbol};
use club::HeldClub;
use model_spec::Model;

/// Symbolic clubhead kinematics.
pub struct ClubheadExprs {
    /// Clubhead CM.
    pub com: V3,
    /// Clubhead CM velocity.
    pub com_velocity: V3,
    /// Clubhead angular velocity.
    pub angular_velocity: V3,
    /// Face centre F.
    pub face_centre: V3,
    /// Velocity of the face centre point.
    pub face_centre_velocity: V3,
    /// Unit face normal.
    pub face_normal: V3,
    /// Tip section frame: columns e1, e2, e3 in N.
    pub orientation: M3,
}

/// Where the golfer and the club are, in N: what a picture of the swing draws. The joint
/// centres are nodes of the equations' arena; the shaft's stations are built on request
/// ([`shaft`](Self::shaft)), so that the equations' arena is the same without them.
pub struct PoseExprs {
    /// Each joint's name and centre, in the model's joint order.
    pub joints: Vec<(String, V3)>,
    /// The world rotation of the frame holding the club.
    world: M3,
    /// The world position of its origin.
    origin: V3,
    /// The shaft's centroid line in that frame.
    line: beam::ShaftLine,
}

impl PoseExprs {
    /// The shaft's centroid at [`beam::SHAFT_STATIONS`] stations, grip first, deformed and
    /// undeformed, in N.
    pub fn shaft(&self, a: &mut Arena) -> (Vec<V3>, Vec<V3>) {
        let (deformed, undeformed) = self.line.stations(a);
        let mut in_world = |points: Vec<V3>| -> Vec<V3> {
            points
                .into_iter()
                .map(|p| {
                    let wp = vector::mat_vec(a, &self.world, p);
                    vector::add(a, self.origin, wp)
                })
                .collect()
        };
        (in_world(deformed), in_world(undeformed))
    }
}

/// The derived equations of motion, as nodes of one arena.
pub struct Equations {
    /// All expressions.
    pub arena: Arena,
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// Symbols of q.
    pub q: Vec<Symbol>,
    /// Symbols of q̇.
    pub u: Vec<Symbol>,
    /// Symbols of the generalized forces τ.
    pub tau: Vec<Symbol>,
    /// M(q), full and symmetric.
    pub mass_matrix: Vec<Vec<Id>>,
    /// f(q, q̇, τ).
    pub forces: Vec<Id>,
    /// Kinetic plus gravitational energy.
    pub energy: Id,
    /// The clubhead, if the model has a club.
    pub clubhead: Option<ClubheadExprs>,
    /// Distance of the shaft tip from the undeformed shaft line, if the model has a club.
    pub tip_deflection: Option<Id>,
    /// The joint centres and the shaft's centreline, if the model has a club.
    pub pose: Option<PoseExprs>,
    /// Shaft inputs of a parametric simulator (empty when the club's data are folded in).
    pub invariants: Vec<beam::ParametricInput>,
    /// Clubhead inputs of a parametric simulator (empty when the club's data are folded in).
    pub head_inputs: Vec<beam::HeadParameter>,
    /// [`Model::mechanics_fingerprint`] of the model derived, or for a parametric simulator
    /// [`Model::fingerprint_without_clubhead`].
    pub mechanics_fingerprint: u64,
    /// The folded-in shaft's name and [`model_spec::Shaft::fingerprint`] (`None` for a
    /// parametric simulator or a model without a club).
    pub shaft: Option<(String, u64)>,
    /// Whether the model has a swing to time (a club, torque generators, no prescribed
    /// motions), whose optimisation by forward sensitivities needs the equations' tangent.
    pub timed_swing: bool,
    /// Whether the shaft keeps the foreshortening term, for a club with shape functions.
    pub foreshortening: Option<bool>,
    /// Whether the sections' rotary inertia is taken along the grip axes, for a club with
    /// shape functions.
    pub section_inertia_in_grip_axes: Option<bool>,
}

/// Derives M and f of a validated model. The club, if any, is the flexible shaft of
/// [`beam`](super::beam) with the clubhead on its tip (rigid when every basis list is empty);
/// its coordinates follow the joints' in the state.
pub fn derive(model: &Model, options: BeamOptions) -> Equations {
    let n = model.joint_dof();
    let mut data = match (&model.club, options.parametric) {
        (Some(c), false) => beam::ClubData::Folded(c),
        _ => beam::ClubData::Parametric(beam::RunTimeInputs::default()),
    };
    let mut arena = Arena::new();
    let mut q: Vec<(Symbol, Id)> = (0..n).map(|i| arena.symbol(&format!("q{i}"))).collect();
    let mut u: Vec<(Symbol, Id)> = (0..n).map(|i| arena.symbol(&format!("u{i}"))).collect();
    let mut tau: Vec<(Symbol, Id)> = (0..n).map(|i| arena.symbol(&format!("tau{i}"))).collect();
    let a = &mut arena;
    let zero = a.zero();

    let (links, body_link) = links::outward(a, model, &q, &u);
    let (mut local, ground_parts) = bodies::on_links(model, &links, &body_link);
    let held = model.club.as_ref().map(|c| {
        let held = HeldClub::new(a, c, &links, &body_link, &mut data, n);
        for (i, (eta, rate)) in held.club.coordinates.iter().enumerate() {
            q.push(*eta);
            u.push(*rate);
            tau.push(a.symbol(&format!("tau{}", n + i)));
        }
        held
    });
    if let Some(held) = &held {
        bodies::add_rigid_club(a, &mut local, held);
    }
    let flexible = held.as_ref().filter(|h| h.rigid_on_link().is_none());
    let dof = q.len();
    let mut coordinates = model.coordinates.clone();
    if let Some(held) = &held {
        coordinates.extend(held.club.names.iter().cloned());
    }

    let bodies::InertiaForces { mut force, mut moment, energy: mut energy_terms } =
        bodies::inertia_forces(a, model, &links, &local, &ground_parts);

    // The club's inertia forces on its holder and its own equations.
    let mut forces = vec![zero; dof];
    let mut club_composite = None;
    if let Some(held) = flexible {
        let fm = held.frame_motion(a, &links, model.gravity);
        let eq = club::club_equations(a, &fm, &held.club, &u[n..], &q[n..], model.gravity);
        if let Some(l) = held.frame {
            force[l] = vector::add(a, force[l], eq.force);
            moment[l] = vector::add(a, moment[l], eq.moment);
        }
        for (i, g) in eq.generalized.iter().enumerate() {
            forces[n + i] = a.sub(tau[n + i].1, *g);
        }
        energy_terms.extend(eq.energy);
        club_composite = Some(eq.composite);
    }

    // Inward: resultants about each link origin, in link coordinates; f_r = τ_r − N_r·z.
    for l in (0..links.len()).rev() {
        let k = links[l].coordinate;
        forces[k] = a.sub(tau[k].1, moment[l][2]);
        if let Some(p) = links[l].parent {
            let (ef, en) = links::carry_inward(a, &links[l], force[l], moment[l]);
            force[p] = vector::add(a, force[p], ef);
            moment[p] = vector::add(a, moment[p], en);
        }
    }

    let club_on_link = flexible.and_then(|h| h.frame).zip(club_composite.as_ref());
    let composite = composite::composite_bodies(a, &links, &local, club_on_link);
    let mass_matrix = composite::mass_matrix(a, &links, &composite, held.as_ref(), n, dof);

    let energy = a.add(&energy_terms);
    let (clubhead, tip_deflection, pose) = match held {
        Some(held) => {
            let fm = held.frame_motion(a, &links, model.gravity);
            let head = club::clubhead_exprs(a, &fm, &held.club);
            let tip = held.club.tip_deflection;
            (Some(head), Some(tip), Some(club::pose_exprs(model, &links, fm, held.club)))
        }
        None => (None, None, None),
    };

    Equations {
        arena,
        coordinates,
        q: q.iter().map(|p| p.0).collect(),
        u: u.iter().map(|p| p.0).collect(),
        tau: tau.iter().map(|p| p.0).collect(),
        timed_swing: model.club.is_some()
            && !model.torque_generators.is_empty()
            && model.drives.is_empty(),
        mass_matrix,
        forces,
        energy,
        clubhead,
        tip_deflection,
        pose,
        mechanics_fingerprint: match &data {
            beam::ClubData::Folded(_) => model.mechanics_fingerprint(),
            beam::ClubData::Parametric(_) => model.fingerprint_without_clubhead(),
        },
        shaft: match &data {
            beam::ClubData::Folded(club) => {
                Some((club.shaft.name.clone(), club.shaft.fingerprint()))
            }
            beam::ClubData::Parametric(_) => None,
        },
        foreshortening: model
            .club
            .as_ref()
            .filter(|c| c.basis != model_spec::BasisSpec::rigid())
            .map(|c| c.foreshortening),
        section_inertia_in_grip_axes: model
            .club
            .as_ref()
            .filter(|c| c.basis != model_spec::BasisSpec::rigid())
            .map(|c| c.section_inertia == model_spec::SectionInertia::GripAxes),
        invariants: match &data {
            beam::ClubData::Folded(_) => Vec::new(),
            beam::ClubData::Parametric(inputs) => inputs.shaft.clone(),
        },
        head_inputs: match data {
            beam::ClubData::Folded(_) => Vec::new(),
            beam::ClubData::Parametric(inputs) => inputs.head,
        },
    }
}
