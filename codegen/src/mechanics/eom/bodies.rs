//! The rigid bodies on each link and their inertia forces: Newton–Euler at each body's
//! centre of mass, with gravity entering through the links' accelerations (the base
//! accelerates at −g).

use super::super::vector::{self, V3};
use super::super::{RigidBody, parallel_axis};
use super::club::HeldClub;
use super::links::{Link, inertia_in_basis, into_basis, snap, snap_matrix};
use crate::expr::{Arena, Id};
use model_spec::Model;

/// The bodies of the model gathered per link, in link coordinates (one composite body per
/// link that carries any), and the bodies fixed to ground, in N.
pub(super) fn on_links(
    model: &Model,
    links: &[Link],
    body_link: &[Option<usize>],
) -> (Vec<Option<RigidBody>>, Vec<RigidBody>) {
    let mut parts: Vec<Vec<RigidBody>> = vec![Vec::new(); links.len()];
    let mut ground_parts = Vec::new();
    for (b, body) in model.bodies.iter().enumerate() {
        let body = RigidBody { mass: body.mass, com: body.com, inertia: body.inertia };
        match body_link[b] {
            Some(l) => parts[l].push(body),
            None => ground_parts.push(body),
        }
    }
    let local = parts
        .iter()
        .zip(links)
        .map(|(p, l)| {
            (!p.is_empty()).then(|| {
                let b = RigidBody::composite(p);
                let rel = [0, 1, 2].map(|i| b.com[i] - l.centre[i]);
                RigidBody {
                    mass: b.mass,
                    com: snap(into_basis(&l.basis, rel)),
                    inertia: snap_matrix(inertia_in_basis(&l.basis, &b.inertia)),
                }
            })
        })
        .collect();
    (local, ground_parts)
}

/// Adds a club without flexible coordinates, held by a link, to that link's body: its
/// inertia is then a constant.
pub(super) fn add_rigid_club(a: &Arena, local: &mut [Option<RigidBody>], held: &HeldClub) {
    let Some(l) = held.rigid_on_link() else { return };
    let constant = |id: Id| a.as_const(id).expect("a rigid club's inertia is constant");
    let (mass, first, about_origin) = held.club.composite();
    let mass = constant(mass);
    let c = first.map(|h| constant(h) / mass);
    let shift = parallel_axis(c);
    let inertia =
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| constant(about_origin[i][j]) - mass * shift[i][j]));
    let club = RigidBody { mass, com: c, inertia };
    local[l] = Some(match local[l].take() {
        Some(b) => RigidBody::composite(&[b, club]),
        None => club,
    });
}

/// Inertia forces on each link's body (force at the link origin and moment about it, in
/// link coordinates), and the bodies' energy terms.
pub(super) struct InertiaForces {
    pub(super) force: Vec<V3>,
    pub(super) moment: Vec<V3>,
    pub(super) energy: Vec<Id>,
}

/// −(m a, Ḣ) of each link's body from the q̈-free motion, and its kinetic plus
/// gravitational energy; ground's bodies add constant potential energy.
pub(super) fn inertia_forces(
    a: &mut Arena,
    model: &Model,
    links: &[Link],
    local: &[Option<RigidBody>],
    ground_parts: &[RigidBody],
) -> InertiaForces {
    let zero = a.zero();
    let mut force: Vec<V3> = vec![[zero; 3]; links.len()];
    let mut moment: Vec<V3> = vec![[zero; 3]; links.len()];
    let mut energy = Vec::new();
    for (l, body) in local.iter().enumerate() {
        let Some(body) = body else { continue };
        let link = &links[l];
        let rho = vector::constant(a, body.com);
        let inertia = vector::constant_matrix(a, body.inertia);
        let mass = a.constant(body.mass);
        let w_rho = vector::cross(a, link.omega, rho);
        let al_rho = vector::cross(a, link.alpha0, rho);
        let centripetal = vector::cross(a, link.omega, w_rho);
        let acc = vector::add(a, link.accel0, al_rho);
        let acc = vector::add(a, acc, centripetal);
        let f = vector::scale(a, mass, acc);
        let i_omega = vector::mat_vec(a, &inertia, link.omega);
        let i_alpha = vector::mat_vec(a, &inertia, link.alpha0);
        let gyro = vector::cross(a, link.omega, i_omega);
        let n_cm = vector::add(a, i_alpha, gyro);
        let rf = vector::cross(a, rho, f);
        force[l] = f;
        moment[l] = vector::add(a, n_cm, rf);
        // Energy: ½ m v² + ½ ωᵀ I ω − m g·r.
        let v = vector::add(a, link.velocity, w_rho);
        let vv = vector::dot(a, v, v);
        let mvv = a.mul(&[mass, vv]);
        let wiw = vector::dot(a, link.omega, i_omega);
        let t = a.add(&[mvv, wiw]);
        energy.push(a.scale(0.5, t));
        let world_rho = vector::mat_vec(a, &link.world, rho);
        let r = vector::add(a, link.origin, world_rho);
        let g = vector::constant(a, model.gravity);
        let gr = vector::dot(a, g, r);
        energy.push(a.scale(-body.mass, gr));
    }
    for b in ground_parts {
        let gr: f64 = (0..3).map(|i| model.gravity[i] * b.com[i]).sum();
        energy.push(a.constant(-b.mass * gr));
    }
    InertiaForces { force, moment, energy }
}
