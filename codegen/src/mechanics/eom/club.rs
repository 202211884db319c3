//! The club in the tree: the beam of [`beam`](super::super::beam) clamped in its holder's
//! frame, its inertia forces on the holder, its own equations, and the clubhead's motion in N.

use super::super::beam::{self, ClubData, FlexibleClub};
use super::super::club;
use super::super::vector::{self, M3, V3};
use super::links::{FrameMotion, Link, frame_at_address, into_basis, snap, snap_matrix};
use super::{ClubheadExprs, PoseExprs};
use crate::expr::{Arena, Id, Symbol};
use std::collections::HashMap;

/// The club and the link that holds it (`None`: ground).
pub(super) struct HeldClub {
    pub(super) frame: Option<usize>,
    pub(super) club: FlexibleClub,
}

impl HeldClub {
    /// The club as its holder's link sees it; its coordinates are numbered from
    /// `first_coordinate`.
    pub(super) fn new(
        a: &mut Arena,
        c: &model_spec::Club,
        links: &[Link],
        body_link: &[Option<usize>],
        data: &mut ClubData,
        first_coordinate: usize,
    ) -> Self {
        let frame = body_link[c.held_by];
        let (basis, centre) = frame_at_address(links, frame);
        let axes = club::section_frame(c);
        let grip =
            snap_matrix([0, 1, 2].map(|r| {
                [0, 1, 2].map(|col| (0..3).map(|m| basis[m][r] * axes[col][m]).sum::<f64>())
            }));
        let grip_origin = snap(into_basis(&basis, [0, 1, 2].map(|i| c.grip[i] - centre[i])));
        let club = beam::flexible_club(a, c, data, grip, grip_origin, first_coordinate);
        HeldClub { frame, club }
    }

    /// For a club without flexible coordinates held by a link, that link: the club is one
    /// more rigid body on it.
    pub(super) fn rigid_on_link(&self) -> Option<usize> {
        self.frame.filter(|_| self.club.names.is_empty())
    }

    /// The motion of the holding frame.
    pub(super) fn frame_motion(&self, a: &mut Arena, links: &[Link], g: [f64; 3]) -> FrameMotion {
        FrameMotion::of(a, links, self.frame, g)
    }
}

/// What the club contributes: its force and moment on the holder, the generalized forces
/// of its own coordinates (without τ), its energy terms, and its composite inertia (mass,
/// first moment, inertia about the holder's origin) for the mass matrix.
pub(super) struct ClubEquations {
    pub(super) force: V3,
    pub(super) moment: V3,
    pub(super) generalized: Vec<Id>,
    pub(super) energy: Vec<Id>,
    pub(super) composite: (Id, V3, M3),
}

/// Kirchhoff's equations for the club in the holder's frame. With T = ½ yᵀ 𝕄(η) y in the
/// speeds y = (v, ω, η̇) and momenta P = 𝕄 y (P_v, P_ω, P_η):
/// force = Ṗ_v + ω × P_v, moment = Ṗ_ω + ω × P_ω + v × P_v, and for η Lagrange's
/// Ṗ_η − ∂T/∂η + K(η + β η̇). These hold for any T, so the second-order truncations of the
/// beam keep M and f consistent. The q̈-free part of Ṗ is 𝕄 ẏ₀ + 𝕄̇ y with
/// ẏ₀ = (a₀ − ω × v, α₀, 0).
pub(super) fn club_equations(
    a: &mut Arena,
    fm: &FrameMotion,
    fc: &FlexibleClub,
    rates: &[(Symbol, Id)],
    etas: &[(Symbol, Id)],
    gravity: [f64; 3],
) -> ClubEquations {
    let zero = a.zero();
    let nf = fc.names.len();
    let ny = 6 + nf;
    let mm = &fc.inertia;
    let y: Vec<Id> =
        fm.velocity.iter().chain(&fm.omega).copied().chain(rates.iter().map(|r| r.1)).collect();
    let row_dot = |a: &mut Arena, row: &[Id], x: &[Id]| {
        let t: Vec<Id> = row.iter().zip(x).map(|(&m, &v)| a.mul(&[m, v])).collect();
        a.add(&t)
    };
    // The holder's actual motion in place of the beam's local frame-speed symbols.
    let map: HashMap<Symbol, Id> = fc.frame_speeds.iter().copied().zip(y.iter().copied()).collect();
    let mut subst_cache = HashMap::new();
    let p: Vec<Id> = fc.momenta.iter().map(|&m| a.substitute(m, &map, &mut subst_cache)).collect();
    let wxv = vector::cross(a, fm.omega, fm.velocity);
    let rel = vector::sub(a, fm.accel0, wxv);
    let ydot0: Vec<Id> =
        rel.iter().chain(&fm.alpha0).copied().chain(std::iter::repeat_n(zero, nf)).collect();
    // Ṗ without q̈: 𝕄 ẏ₀ + Σᵢ η̇ᵢ ∂P/∂ηᵢ (P is linear in the speeds, which do not depend on η).
    let mut rate_terms: Vec<Id> = (0..ny).map(|i| row_dot(a, &mm[i], &ydot0)).collect();
    for (i, (eta, _)) in etas.iter().enumerate() {
        let mut cache = HashMap::new();
        for j in 0..ny {
            let d = a.diff(fc.momenta[j], *eta, &mut cache);
            let d = a.substitute(d, &map, &mut subst_cache);
            let t = a.mul(&[d, rates[i].1]);
            rate_terms[j] = a.add(&[rate_terms[j], t]);
        }
    }
    let pv = [p[0], p[1], p[2]];
    let pw = [p[3], p[4], p[5]];
    let force = {
        let r = [rate_terms[0], rate_terms[1], rate_terms[2]];
        let c = vector::cross(a, fm.omega, pv);
        vector::add(a, r, c)
    };
    let moment = {
        let r = [rate_terms[3], rate_terms[4], rate_terms[5]];
        let c1 = vector::cross(a, fm.omega, pw);
        let c2 = vector::cross(a, fm.velocity, pv);
        let s = vector::add(a, r, c1);
        vector::add(a, s, c2)
    };
    let generalized: Vec<Id> = (0..nf)
        .map(|i| {
            let dt_deta = a.substitute(fc.strain_free_gradient[i], &map, &mut subst_cache);
            let mut terms = vec![rate_terms[6 + i], a.neg(dt_deta)];
            for j in 0..nf {
                let k = fc.stiffness[i][j];
                let damped = a.mul(&[fc.damping, rates[j].1]);
                let deflection = a.add(&[etas[j].1, damped]);
                terms.push(a.mul(&[k, deflection]));
            }
            a.add(&terms)
        })
        .collect();
    // Energy: ½ yᵀ 𝕄 y + ½ ηᵀ K η − g·(m r_O + R h); gravity g = −(base acceleration).
    let mut energy = Vec::new();
    let yp = row_dot(a, &y, &p);
    energy.push(a.scale(0.5, yp));
    for i in 0..nf {
        for j in 0..nf {
            let e = a.mul(&[fc.stiffness[i][j], etas[i].1, etas[j].1]);
            energy.push(a.scale(0.5, e));
        }
    }
    let (mass, first, inertia) = fc.composite();
    let world_first = vector::mat_vec(a, &fm.world, first);
    let mo = vector::scale(a, mass, fm.origin);
    let position = vector::add(a, mo, world_first);
    let g = vector::constant(a, gravity);
    let gp = vector::dot(a, g, position);
    energy.push(a.neg(gp));
    ClubEquations { force, moment, generalized, energy, composite: (mass, first, inertia) }
}

/// World-frame clubhead kinematics.
pub(super) fn clubhead_exprs(a: &mut Arena, fm: &FrameMotion, fc: &FlexibleClub) -> ClubheadExprs {
    let h = &fc.head;
    let point = |a: &mut Arena, p: V3, rate: V3| {
        let wp = vector::mat_vec(a, &fm.world, p);
        let pos = vector::add(a, fm.origin, wp);
        let w_p = vector::cross(a, fm.omega, p);
        let v = vector::add(a, fm.velocity, w_p);
        let v = vector::add(a, v, rate);
        (pos, vector::mat_vec(a, &fm.world, v))
    };
    let (com, com_velocity) = point(a, h.com, h.com_rate);
    let (face_centre, face_centre_velocity) = point(a, h.face_centre, h.face_centre_rate);
    let omega = vector::add(a, fm.omega, h.omega_rel);
    let orientation = vector::mat_mul(a, &fm.world, &h.orientation);
    ClubheadExprs {
        com,
        com_velocity,
        angular_velocity: vector::mat_vec(a, &fm.world, omega),
        face_centre,
        face_centre_velocity,
        face_normal: vector::mat_vec(a, &fm.world, h.face_normal),
        orientation,
    }
}

/// The joint centres (each joint's first link origin, which every axis of the joint shares)
/// and the club's line in its holding frame.
pub(super) fn pose_exprs(
    model: &model_spec::Model,
    links: &[Link],
    fm: FrameMotion,
    fc: FlexibleClub,
) -> PoseExprs {
    let mut first_link = 0;
    let joints = model
        .joints
        .iter()
        .map(|joint| {
            let centre = links[first_link].origin;
            first_link += joint.axes.len();
            (joint.name.clone(), centre)
        })
        .collect();
    PoseExprs { joints, world: fm.world, origin: fm.origin, line: fc.line }
}
