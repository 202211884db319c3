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

use super::beam::{self, BeamOptions, FlexibleClub};
use super::vector::{self, M3, V3};
use super::{RigidBody, club};
use crate::expr::{Arena, Id, Symbol};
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
    /// Inputs of a parametric simulator (empty when the shaft's data are folded in).
    pub invariants: Vec<beam::ParametricInput>,
    /// The shaft length, if the model has a club.
    pub shaft_length: Option<f64>,
    /// [`Model::mechanics_fingerprint`] of the model derived.
    pub mechanics_fingerprint: u64,
    /// Whether the shaft keeps the foreshortening term, for a club with shape functions.
    pub foreshortening: Option<bool>,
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
/// the largest are dropped: that changes results by far less than the 1e-10 cross-check.
fn snap<const K: usize>(values: [f64; K]) -> [f64; K] {
    let scale = values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    values.map(|x| if x.abs() < 1e-13 * scale { 0.0 } else { x })
}

fn snap_matrix(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let flat =
        snap([m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]]);
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| flat[3 * r + c]))
}

/// Cᵀ v for a numeric basis.
fn into_basis(c: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|col| c[0][col] * v[0] + c[1][col] * v[1] + c[2][col] * v[2])
}

/// Cᵀ I C for a numeric basis.
fn inertia_in_basis(c: &[[f64; 3]; 3], i: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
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

/// One link: its frame's motion, all vectors in link coordinates.
struct Link {
    parent: Option<usize>,
    coordinate: usize,
    /// Parent-frame components of this frame's basis: E = D R_z(q).
    rotation: M3,
    /// Joint centre in the parent's frame (constant).
    offset: [f64; 3],
    omega: V3,
    alpha0: V3,
    /// q̈-free acceleration of the origin, including −g.
    accel0: V3,
    velocity: V3,
    /// World rotation of the link frame (columns: its basis in N).
    world: M3,
    /// World position of the origin.
    origin: V3,
    basis: [[f64; 3]; 3],
    centre: [f64; 3],
}

/// Derives M and f of a validated model. The club, if any, is the flexible shaft of
/// [`beam`](super::beam) with the clubhead on its tip (rigid when every basis list is empty);
/// its coordinates follow the joints' in the state.
pub fn derive(model: &Model, options: BeamOptions) -> Equations {
    let n = model.joint_dof();
    let mut data = match (&model.club, options.parametric) {
        (Some(c), false) => beam::ShaftData::Folded(&c.shaft),
        _ => beam::ShaftData::Parametric(Vec::new()),
    };
    let mut arena = Arena::new();
    let mut q: Vec<(Symbol, Id)> = (0..n).map(|i| arena.symbol(&format!("q{i}"))).collect();
    let mut u: Vec<(Symbol, Id)> = (0..n).map(|i| arena.symbol(&format!("u{i}"))).collect();
    let mut tau: Vec<(Symbol, Id)> = (0..n).map(|i| arena.symbol(&format!("tau{i}"))).collect();
    let a = &mut arena;
    let zero = a.zero();
    let zhat = vector::constant(a, [0.0, 0.0, 1.0]);
    let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    // Outward kinematics, one link per joint axis.
    let mut links: Vec<Link> = Vec::with_capacity(n);
    let mut body_link: Vec<Option<usize>> = vec![None; model.bodies.len()];
    for joint in &model.joints {
        let mut parent = joint.parent.and_then(|b| body_link[b]);
        for (axis, &k) in joint.axes.iter().zip(&joint.coordinates) {
            let basis = axis_basis(*axis);
            let (p_basis, p_centre) =
                parent.map_or((identity, [0.0; 3]), |p| (links[p].basis, links[p].centre));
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

    // Rigid bodies on each link, in link coordinates.
    let mut parts: Vec<Vec<RigidBody>> = vec![Vec::new(); links.len()];
    let mut ground_parts = Vec::new();
    let mut attach = |link: Option<usize>, body: RigidBody| match link {
        Some(l) => parts[l].push(body),
        None => ground_parts.push(body),
    };
    for (b, body) in model.bodies.iter().enumerate() {
        attach(body_link[b], RigidBody { mass: body.mass, com: body.com, inertia: body.inertia });
    }
    let mut local: Vec<Option<RigidBody>> = parts
        .iter()
        .zip(&links)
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

    // The club, seen from the link of the body that holds it; its coordinates follow the
    // joints'.
    let flex = model.club.as_ref().map(|c| {
        let frame = body_link[c.held_by];
        let (basis, centre) =
            frame.map_or((identity, [0.0; 3]), |l| (links[l].basis, links[l].centre));
        let axes = club::section_frame(c);
        let grip =
            snap_matrix([0, 1, 2].map(|r| {
                [0, 1, 2].map(|col| (0..3).map(|m| basis[m][r] * axes[col][m]).sum::<f64>())
            }));
        let grip_origin = snap(into_basis(&basis, [0, 1, 2].map(|i| c.grip[i] - centre[i])));
        let fc = beam::flexible_club(a, c, &mut data, grip, grip_origin, n);
        for (i, (eta, rate)) in fc.coordinates.iter().enumerate() {
            q.push(*eta);
            u.push(*rate);
            tau.push(a.symbol(&format!("tau{}", n + i)));
        }
        (frame, fc)
    });
    // A club without flexible coordinates is one more rigid body on its holder's link.
    let flex = match flex {
        Some((Some(l), fc)) if fc.names.is_empty() => {
            let constant = |id: Id| a.as_const(id).expect("a rigid club's inertia is constant");
            let mm = &fc.inertia;
            let mass = constant(mm[0][0]);
            let c = [mm[1][5], mm[2][3], mm[0][4]].map(|h| constant(h) / mass);
            let cc: f64 = c.iter().map(|x| x * x).sum();
            let inertia = [0, 1, 2].map(|i| {
                [0, 1, 2].map(|j| {
                    let delta = if i == j { 1.0 } else { 0.0 };
                    constant(mm[3 + i][3 + j]) - mass * (cc * delta - c[i] * c[j])
                })
            });
            let club = RigidBody { mass, com: c, inertia };
            local[l] = Some(match local[l].take() {
                Some(b) => RigidBody::composite(&[b, club]),
                None => club,
            });
            Some((Some(l), fc))
        }
        other => other,
    };
    let rigid_club = flex.as_ref().is_some_and(|(f, fc)| f.is_some() && fc.names.is_empty());
    let dof = q.len();
    let mut coordinates = model.coordinates.clone();
    if let Some((_, fc)) = &flex {
        coordinates.extend(fc.names.iter().cloned());
    }

    // Inertia forces (gravity included through a₀) and energy of each link's body.
    let mut force: Vec<V3> = vec![[zero; 3]; links.len()];
    let mut moment: Vec<V3> = vec![[zero; 3]; links.len()];
    let mut energy_terms = Vec::new();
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
        energy_terms.push(a.scale(0.5, t));
        let world_rho = vector::mat_vec(a, &link.world, rho);
        let r = vector::add(a, link.origin, world_rho);
        let g = vector::constant(a, model.gravity);
        let gr = vector::dot(a, g, r);
        energy_terms.push(a.scale(-body.mass, gr));
    }
    for b in &ground_parts {
        let gr: f64 = (0..3).map(|i| model.gravity[i] * b.com[i]).sum();
        energy_terms.push(a.constant(-b.mass * gr));
    }

    // The club's inertia forces on its holder and its own equations.
    let mut forces = vec![zero; dof];
    let mut club_composite = None;
    if let Some((frame, fc)) = flex.as_ref().filter(|_| !rigid_club) {
        let fm = FrameMotion::of(a, &links, *frame, model.gravity);
        let eq = club_equations(a, &fm, fc, &u[n..], &q[n..], model.gravity);
        if let Some(l) = frame {
            force[*l] = vector::add(a, force[*l], eq.force);
            moment[*l] = vector::add(a, moment[*l], eq.moment);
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
            let (ef, en) = carry_inward(a, &links[l], force[l], moment[l]);
            force[p] = vector::add(a, force[p], ef);
            moment[p] = vector::add(a, moment[p], en);
        }
    }

    // Composite bodies outboard of each link: mass, first moment and inertia about its origin.
    let mut c_mass = vec![zero; links.len()];
    let mut c_first: Vec<V3> = vec![[zero; 3]; links.len()];
    let mut c_inertia: Vec<M3> = vec![[[zero; 3]; 3]; links.len()];
    for (l, body) in local.iter().enumerate() {
        if let Some(b) = body {
            let m = b.mass;
            let c = b.com;
            c_mass[l] = a.constant(m);
            c_first[l] = vector::constant(a, c.map(|x| m * x));
            let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
            let about_origin = [0, 1, 2].map(|i| {
                [0, 1, 2].map(|j| {
                    let delta = if i == j { 1.0 } else { 0.0 };
                    b.inertia[i][j] + m * (cc * delta - c[i] * c[j])
                })
            });
            c_inertia[l] = vector::constant_matrix(a, about_origin);
        }
    }
    if let (Some((Some(l), _)), Some((m, h, i))) = (&flex, &club_composite) {
        c_mass[*l] = a.add(&[c_mass[*l], *m]);
        c_first[*l] = vector::add(a, c_first[*l], *h);
        for r in 0..3 {
            for c in 0..3 {
                c_inertia[*l][r][c] = a.add(&[c_inertia[*l][r][c], i[r][c]]);
            }
        }
    }
    for l in (0..links.len()).rev() {
        let Some(p) = links[l].parent else { continue };
        let link = &links[l];
        let e = link.rotation;
        let h = vector::mat_vec(a, &e, c_first[l]);
        let ie = vector::mat_mul_t(a, &c_inertia[l], &e);
        let rotated = vector::mat_mul(a, &e, &ie);
        // Parallel-axis shift by d with first moment h: m(d·d 1 − d dᵀ) + 2(h·d) 1 − h dᵀ − d hᵀ.
        let d = link.offset;
        let dd: f64 = d.iter().map(|x| x * x).sum();
        let mut shifted = rotated;
        for i in 0..3 {
            for j in 0..3 {
                let delta = if i == j { 1.0 } else { 0.0 };
                let mass_term = a.scale(dd * delta - d[i] * d[j], c_mass[l]);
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
            let md = vector::scale(a, c_mass[l], md);
            vector::add(a, h, md)
        };
        c_mass[p] = a.add(&[c_mass[p], c_mass[l]]);
        c_first[p] = vector::add(a, c_first[p], moved_first);
        for i in 0..3 {
            for j in 0..3 {
                c_inertia[p][i][j] = a.add(&[c_inertia[p][i][j], shifted[i][j]]);
            }
        }
    }
    let mut mass_matrix = vec![vec![zero; dof]; dof];
    if let Some((frame, fc)) = &flex {
        let nf = fc.names.len();
        for i in 0..nf {
            for j in 0..nf {
                mass_matrix[n + i][n + j] = fc.inertia[6 + i][6 + j];
            }
            // Unit η̈ᵢ: the club's force and moment on its holder, carried inward.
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
        // Unit q̈ of link l: force z × h and moment I z about its origin, carried inward.
        let k = links[l].coordinate;
        let mut f = vector::cross(a, zhat, c_first[l]);
        let mut m = vector::mat_vec(a, &c_inertia[l], zhat);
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

    let energy = a.add(&energy_terms);
    let (clubhead, tip_deflection) = match &flex {
        Some((frame, fc)) => {
            let fm = FrameMotion::of(a, &links, *frame, model.gravity);
            (Some(clubhead_exprs(a, &fm, fc)), Some(fc.tip_deflection))
        }
        None => (None, None),
    };

    Equations {
        arena,
        coordinates,
        q: q.iter().map(|p| p.0).collect(),
        u: u.iter().map(|p| p.0).collect(),
        tau: tau.iter().map(|p| p.0).collect(),
        mass_matrix,
        forces,
        energy,
        clubhead,
        tip_deflection,
        shaft_length: model.club.as_ref().map(|c| c.shaft.length),
        mechanics_fingerprint: model.mechanics_fingerprint(),
        foreshortening: model
            .club
            .as_ref()
            .filter(|c| c.basis != model_spec::BasisSpec::rigid())
            .map(|c| c.foreshortening),
        invariants: match data {
            beam::ShaftData::Folded(_) => Vec::new(),
            beam::ShaftData::Parametric(list) => list,
        },
    }
}

/// A force and a moment about a link's origin, in its coordinates, expressed in the
/// parent's coordinates about the parent's origin.
fn carry_inward(a: &mut Arena, link: &Link, f: V3, m: V3) -> (V3, V3) {
    let ef = vector::mat_vec(a, &link.rotation, f);
    let em = vector::mat_vec(a, &link.rotation, m);
    let d = vector::constant(a, link.offset);
    let df = vector::cross(a, d, ef);
    (ef, vector::add(a, em, df))
}

/// Motion of the frame that holds the club, in its own coordinates (ground: at rest, the
/// base accelerating at −g).
struct FrameMotion {
    velocity: V3,
    omega: V3,
    alpha0: V3,
    accel0: V3,
    world: M3,
    origin: V3,
}

impl FrameMotion {
    fn of(a: &mut Arena, links: &[Link], frame: Option<usize>, gravity: [f64; 3]) -> Self {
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

/// What the club contributes: its force and moment on the holder, the generalized forces
/// of its own coordinates (without τ), its energy terms, and its composite inertia (mass,
/// first moment, inertia about the holder's origin) for the mass matrix.
struct ClubEquations {
    force: V3,
    moment: V3,
    generalized: Vec<Id>,
    energy: Vec<Id>,
    composite: (Id, V3, M3),
}

/// Kirchhoff's equations for the club in the holder's frame. With T = ½ yᵀ 𝕄(η) y in the
/// speeds y = (v, ω, η̇) and momenta P = 𝕄 y (P_v, P_ω, P_η):
/// force = Ṗ_v + ω × P_v, moment = Ṗ_ω + ω × P_ω + v × P_v, and for η Lagrange's
/// Ṗ_η − ∂T/∂η + K(η + β η̇). These hold for any T, so the second-order truncations of the
/// beam keep M and f consistent. The q̈-free part of Ṗ is 𝕄 ẏ₀ + 𝕄̇ y with
/// ẏ₀ = (a₀ − ω × v, α₀, 0).
fn club_equations(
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
    let map: std::collections::HashMap<Symbol, Id> =
        fc.frame_speeds.iter().copied().zip(y.iter().copied()).collect();
    let mut subst_cache = std::collections::HashMap::new();
    let p: Vec<Id> = fc.momenta.iter().map(|&m| a.substitute(m, &map, &mut subst_cache)).collect();
    let wxv = vector::cross(a, fm.omega, fm.velocity);
    let rel = vector::sub(a, fm.accel0, wxv);
    let ydot0: Vec<Id> =
        rel.iter().chain(&fm.alpha0).copied().chain(std::iter::repeat_n(zero, nf)).collect();
    // Ṗ without q̈: 𝕄 ẏ₀ + Σᵢ η̇ᵢ ∂P/∂ηᵢ (P is linear in the speeds, which do not depend on η).
    let mut rate_terms: Vec<Id> = (0..ny).map(|i| row_dot(a, &mm[i], &ydot0)).collect();
    for (i, (eta, _)) in etas.iter().enumerate() {
        let mut cache = std::collections::HashMap::new();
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
    let mass = mm[0][0];
    let first = [mm[1][5], mm[2][3], mm[0][4]];
    let inertia = [0, 1, 2].map(|r| [0, 1, 2].map(|c| mm[3 + r][3 + c]));
    let world_first = vector::mat_vec(a, &fm.world, first);
    let mo = vector::scale(a, mass, fm.origin);
    let position = vector::add(a, mo, world_first);
    let g = vector::constant(a, gravity);
    let gp = vector::dot(a, g, position);
    energy.push(a.neg(gp));
    ClubEquations { force, moment, generalized, energy, composite: (mass, first, inertia) }
}

/// World-frame clubhead kinematics.
fn clubhead_exprs(a: &mut Arena, fm: &FrameMotion, fc: &FlexibleClub) -> ClubheadExprs {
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
