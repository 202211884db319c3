//! The mass matrix from composite bodies: M_rk = z_r · (moment about o_r of the inertia
//! forces caused by a unit q̈_k), from the composite body outboard of link k (mass, first
//! moment, inertia about o_k) carried inward to every ancestor r.

use super::super::vector::{self, M3, V3};
use super::super::{RigidBody, parallel_axis};
use super::club::HeldClub;
use super::links::{Link, carry_inward};
use crate::expr::{Arena, Id};

/// The composite body outboard of each link: mass, first moment and inertia about the link's
/// origin, in its coordinates.
pub(super) struct Composite {
    mass: Vec<Id>,
    first: Vec<V3>,
    inertia: Vec<M3>,
}

/// The composite bodies, from the outermost links inward. `club` is the flexible club's
/// composite inertia and the link holding it.
pub(super) fn composite_bodies(
    a: &mut Arena,
    links: &[Link],
    local: &[Option<RigidBody>],
    club: Option<(usize, &(Id, V3, M3))>,
) -> Composite {
    let zero = a.zero();
    let mut c = Composite {
        mass: vec![zero; links.len()],
        first: vec![[zero; 3]; links.len()],
        inertia: vec![[[zero; 3]; 3]; links.len()],
    };
    for (l, body) in local.iter().enumerate() {
        if let Some(b) = body {
            let m = b.mass;
            c.mass[l] = a.constant(m);
            c.first[l] = vector::constant(a, b.com.map(|x| m * x));
            let shift = parallel_axis(b.com);
            let about_origin =
                [0, 1, 2].map(|i| [0, 1, 2].map(|j| b.inertia[i][j] + m * shift[i][j]));
            c.inertia[l] = vector::constant_matrix(a, about_origin);
        }
    }
    if let Some((l, (m, h, i))) = club {
        c.mass[l] = a.add(&[c.mass[l], *m]);
        c.first[l] = vector::add(a, c.first[l], *h);
        for r in 0..3 {
            for col in 0..3 {
                c.inertia[l][r][col] = a.add(&[c.inertia[l][r][col], i[r][col]]);
            }
        }
    }
    for l in (0..links.len()).rev() {
        let Some(p) = links[l].parent else { continue };
        let (first, inertia) = c.in_parent(a, &links[l], l);
        c.mass[p] = a.add(&[c.mass[p], c.mass[l]]);
        c.first[p] = vector::add(a, c.first[p], first);
        for i in 0..3 {
            for j in 0..3 {
                c.inertia[p][i][j] = a.add(&[c.inertia[p][i][j], inertia[i][j]]);
            }
        }
    }
    c
}

impl Composite {
    /// Link `l`'s composite first moment and inertia in its parent's coordinates about the
    /// parent's origin, a shift by the link's offset d: h + m d, and the parallel-axis shift
    /// with first moment h, m(d·d 1 − d dᵀ) + 2(h·d) 1 − h dᵀ − d hᵀ.
    fn in_parent(&self, a: &mut Arena, link: &Link, l: usize) -> (V3, M3) {
        let zero = a.zero();
        let e = link.rotation;
        let h = vector::mat_vec(a, &e, self.first[l]);
        let ie = vector::mat_mul_t(a, &self.inertia[l], &e);
        let rotated = vector::mat_mul(a, &e, &ie);
        let d = link.offset;
        let shift = parallel_axis(d);
        let mut shifted = rotated;
        for i in 0..3 {
            for j in 0..3 {
                let mass_term = a.scale(shift[i][j], self.mass[l]);
                let hd = if i == j {
                    let dv = vector::constant(a, d);
                    let hdot = vector::dot(a, h, dv);
                    a.scale(2.0, hdot)
                } else {
                    zero
                };
                let cross_terms = {
                    let x = a.scale(-d[j], h[i]);
                    let y = a.scale(-d[i], h[j]);
                    a.add(&[x, y])
                };
                shifted[i][j] = a.add(&[shifted[i][j], mass_term, hd, cross_terms]);
            }
        }
        let moved_first = {
            let md = vector::constant(a, d);
            let md = vector::scale(a, self.mass[l], md);
            vector::add(a, h, md)
        };
        (moved_first, shifted)
    }
}

/// M, full and symmetric: the club's own block and its coupling to the joints first (a
/// unit η̈ᵢ's force and moment on the holder, carried inward), then each joint's column
/// (a unit q̈ of link l: force z × h and moment I z about its origin, carried inward).
pub(super) fn mass_matrix(
    a: &mut Arena,
    links: &[Link],
    composite: &Composite,
    club: Option<&HeldClub>,
    joint_dof: usize,
    dof: usize,
) -> Vec<Vec<Id>> {
    let n = joint_dof;
    let zero = a.zero();
    let zhat = vector::constant(a, [0.0, 0.0, 1.0]);
    let mut mass_matrix = vec![vec![zero; dof]; dof];
    if let Some(HeldClub { frame, club: fc }) = club {
        let nf = fc.names.len();
        for i in 0..nf {
            for j in 0..nf {
                mass_matrix[n + i][n + j] = fc.inertia[6 + i][6 + j];
            }
            let Some(mut at) = *frame else { continue };
            let mut f = [0, 1, 2].map(|r| fc.inertia[r][6 + i]);
            let mut m = [0, 1, 2].map(|r| fc.inertia[3 + r][6 + i]);
            loop {
                let k = links[at].coordinate;
                mass_matrix[k][n + i] = m[2];
                mass_matrix[n + i][k] = m[2];
                let Some(p) = links[at].parent else { break };
                (f, m) = carry_inward(a, &links[at], f, m);
                at = p;
            }
        }
    }
    for l in 0..links.len() {
        let k = links[l].coordinate;
        let mut f = vector::cross(a, zhat, composite.first[l]);
        let mut m = vector::mat_vec(a, &composite.inertia[l], zhat);
        mass_matrix[k][k] = m[2];
        let mut at = l;
        while let Some(p) = links[at].parent {
            let (ef, en) = carry_inward(a, &links[at], f, m);
            f = ef;
            m = en;
            let r = links[p].coordinate;
            mass_matrix[r][k] = m[2];
            mass_matrix[k][r] = m[2];
            at = p;
        }
    }
    mass_matrix
}
