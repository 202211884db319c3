//! The link frames and the outward pass: each joint axis's frame, its motion, and how a
//! force and moment about one link's origin carry to its parent's.

use super::super::vector::{self, M3, V3};
use crate::expr::{Arena, Id, Symbol};
use model_spec::Model;

/// The identity basis: ground's frame.
pub(super) const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// One link: its frame's motion, all vectors in link coordinates.
pub(super) struct Link {
    pub(super) parent: Option<usize>,
    pub(super) coordinate: usize,
    /// Parent-frame components of this frame's basis: E = D R_z(q).
    pub(super) rotation: M3,
    /// Joint centre in the parent's frame (constant).
    pub(super) offset: [f64; 3],
    pub(super) omega: V3,
    pub(super) alpha0: V3,
    /// q̈-free acceleration of the origin, including −g.
    pub(super) accel0: V3,
    pub(super) velocity: V3,
    /// World rotation of the link frame (columns: its basis in N).
    pub(super) world: M3,
    /// World position of the origin.
    pub(super) origin: V3,
    /// The link frame's basis C in N at address (columns x, y, z; z is the joint axis).
    pub(super) basis: [[f64; 3]; 3],
    /// The joint centre in N at address.
    pub(super) centre: [f64; 3],
}

/// The links of every joint axis, parents first, with their velocities and q̈-free
/// accelerations; and for each body, the link that carries it (`None` for ground).
pub(super) fn outward(
    a: &mut Arena,
    model: &Model,
    q: &[(Symbol, Id)],
    u: &[(Symbol, Id)],
) -> (Vec<Link>, Vec<Option<usize>>) {
    let zero = a.zero();
    let zhat = vector::constant(a, [0.0, 0.0, 1.0]);
    let mut links: Vec<Link> = Vec::with_capacity(q.len());
    let mut body_link: Vec<Option<usize>> = vec![None; model.bodies.len()];
    for joint in &model.joints {
        let mut parent = joint.parent.and_then(|b| body_link[b]);
        for (axis, &k) in joint.axes.iter().zip(&joint.coordinates) {
            let basis = axis_basis(*axis);
            let (p_basis, p_centre) = frame_at_address(&links, parent);
            let rel = [0, 1, 2].map(|r| {
                [0, 1, 2].map(|c| (0..3).map(|m| p_basis[m][r] * basis[m][c]).sum::<f64>())
            });
            let d = [0, 1, 2].map(|i| joint.origin[i] - p_centre[i]);
            let offset = snap(into_basis(&p_basis, d));
            let rel = snap_matrix(rel);
            let rz = vector::z_rotation(a, q[k].1);
            let rel = vector::constant_matrix(a, rel);
            let rotation = vector::mat_mul(a, &rel, &rz);
            let dv = vector::constant(a, offset);
            let (omega_p, alpha_p, accel_p, vel_p, world_p, origin_p) = match parent {
                Some(p) => {
                    let l = &links[p];
                    (l.omega, l.alpha0, l.accel0, l.velocity, l.world, l.origin)
                }
                None => {
                    let minus_g = vector::constant(a, model.gravity.map(|x| -x));
                    ([zero; 3], [zero; 3], minus_g, [zero; 3], vector::identity(a), [zero; 3])
                }
            };
            let wd = vector::cross(a, omega_p, dv);
            let vel = vector::add(a, vel_p, wd);
            let ad = vector::cross(a, alpha_p, dv);
            let wwd = vector::cross(a, omega_p, wd);
            let acc = vector::add(a, accel_p, ad);
            let acc = vector::add(a, acc, wwd);
            let omega_in = vector::mat_t_vec(a, &rotation, omega_p);
            let spin = vector::scale(a, u[k].1, zhat);
            let omega = vector::add(a, omega_in, spin);
            let alpha_in = vector::mat_t_vec(a, &rotation, alpha_p);
            let coriolis = vector::cross(a, omega_in, spin);
            let alpha0 = vector::add(a, alpha_in, coriolis);
            let world = vector::mat_mul(a, &world_p, &rotation);
            let wd_world = vector::mat_vec(a, &world_p, dv);
            let origin = vector::add(a, origin_p, wd_world);
            links.push(Link {
                parent,
                coordinate: k,
                rotation,
                offset,
                omega,
                alpha0,
                accel0: vector::mat_t_vec(a, &rotation, acc),
                velocity: vector::mat_t_vec(a, &rotation, vel),
                world,
                origin,
                basis,
                centre: joint.origin,
            });
            parent = Some(links.len() - 1);
        }
        body_link[joint.child] = parent;
    }
    (links, body_link)
}

/// Basis and origin in N at address of a link's frame, or of ground's.
pub(super) fn frame_at_address(links: &[Link], link: Option<usize>) -> ([[f64; 3]; 3], [f64; 3]) {
    link.map_or((IDENTITY, [0.0; 3]), |l| (links[l].basis, links[l].centre))
}

/// A constant orthonormal basis (columns x, y, z) whose z is the unit `axis`.
fn axis_basis(axis: [f64; 3]) -> [[f64; 3]; 3] {
    // Start from the coordinate axis least aligned with `axis` for a well-conditioned x.
    let k = (0..3).min_by(|&i, &j| axis[i].abs().total_cmp(&axis[j].abs())).unwrap_or(0);
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let d = e[0] * axis[0] + e[1] * axis[1] + e[2] * axis[2];
    let x = [e[0] - d * axis[0], e[1] - d * axis[1], e[2] - d * axis[2]];
    let n = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let x = [x[0] / n, x[1] / n, x[2] / n];
    let y = [
        axis[1] * x[2] - axis[2] * x[1],
        axis[2] * x[0] - axis[0] * x[2],
        axis[0] * x[1] - axis[1] * x[0],
    ];
    [0, 1, 2].map(|r| [x[r], y[r], axis[r]])
}

/// Rounding noise of the constant frame algebra (1e-16-sized entries that are zero in exact
/// arithmetic) would otherwise become operations in the emitted code. Entries below 1e-13 of
/// the largest are dropped: a change of the geometry by 1e-13 relative at most, far below
/// the precision of any model's data.
pub(super) fn snap<const K: usize>(values: [f64; K]) -> [f64; K] {
    let scale = values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    values.map(|x| if x.abs() < 1e-13 * scale { 0.0 } else { x })
}

/// [`snap`] over the nine entries of a matrix together.
pub(super) fn snap_matrix(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let flat =
        snap([m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]]);
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| flat[3 * r + c]))
}

/// Cᵀ v for a numeric basis.
pub(super) fn into_basis(c: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|col| c[0][col] * v[0] + c[1][col] * v[1] + c[2][col] * v[2])
}

/// Cᵀ I C for a numeric basis.
pub(super) fn inertia_in_basis(c: &[[f64; 3]; 3], i: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (s, entry) in row.iter_mut().enumerate() {
            for a in 0..3 {
                for b in 0..3 {
                    *entry += c[a][r] * i[a][b] * c[b][s];
                }
            }
        }
    }
    out
}

/// A force and a moment about a link's origin, in its coordinates, expressed in the
/// parent's coordinates about the parent's origin.
pub(super) fn carry_inward(a: &mut Arena, link: &Link, f: V3, m: V3) -> (V3, V3) {
    let ef = vector::mat_vec(a, &link.rotation, f);
    let em = vector::mat_vec(a, &link.rotation, m);
    let d = vector::constant(a, link.offset);
    let df = vector::cross(a, d, ef);
    (ef, vector::add(a, em, df))
}

/// Motion of the frame that holds the club, in its own coordinates (ground: at rest, the
/// base accelerating at −g).
pub(super) struct FrameMotion {
    pub(super) velocity: V3,
    pub(super) omega: V3,
    pub(super) alpha0: V3,
    pub(super) accel0: V3,
    pub(super) world: M3,
    pub(super) origin: V3,
}

impl FrameMotion {
    pub(super) fn of(
        a: &mut Arena,
        links: &[Link],
        frame: Option<usize>,
        gravity: [f64; 3],
    ) -> Self {
        match frame {
            Some(l) => {
                let l = &links[l];
                FrameMotion {
                    velocity: l.velocity,
                    omega: l.omega,
                    alpha0: l.alpha0,
                    accel0: l.accel0,
                    world: l.world,
                    origin: l.origin,
                }
            }
            None => {
                let zero = a.zero();
                FrameMotion {
                    velocity: [zero; 3],
                    omega: [zero; 3],
                    alpha0: [zero; 3],
                    accel0: vector::constant(a, gravity.map(|x| -x)),
                    world: vector::identity(a),
                    origin: [zero; 3],
                }
            }
        }
    }
}
