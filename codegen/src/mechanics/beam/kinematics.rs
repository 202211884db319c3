//! The shaft's deformation and motion in grip coordinates: the displacement and rotation of
//! each section as polynomials in ξ, their rates through the flexible coordinates, and the
//! clubhead on the tip section.

use super::super::vector::{self, M3, V3};
use super::invariants::ClubData;
use super::polynomial::{V3p, XiPoly, cmat_vec, cross, pmat_mul, second_order_exp, skew, vadd};
use crate::expr::{Arena, Id, Symbol};
use model_spec::{BasisSpec, Club, SectionInertia};
use std::collections::HashMap;

/// The flexible coordinates and their rates, with derivative caches.
pub(super) struct Coordinates {
    /// (η, η̇) symbol pairs, in state order.
    pub(super) pairs: Vec<((Symbol, Id), (Symbol, Id))>,
    caches: Vec<HashMap<Id, Id>>,
}

impl Coordinates {
    /// The coordinates of the basis's shape functions (numbered from `first_coordinate`) and
    /// the four fields they span: stretch s, twist φ, bending v toward the toe and w toward
    /// the face.
    pub(super) fn new(
        a: &mut Arena,
        basis: &BasisSpec,
        first_coordinate: usize,
    ) -> (Self, [XiPoly; 4]) {
        let mut pairs = Vec::new();
        let mut polys: Vec<XiPoly> = Vec::new();
        for (_, exps) in basis.fields() {
            let mut poly = XiPoly::zero(a);
            for &k in exps {
                let i = first_coordinate + pairs.len();
                let q = a.symbol(&format!("q{i}"));
                let u = a.symbol(&format!("u{i}"));
                let mut mono = vec![a.zero(); k as usize + 1];
                mono[k as usize] = q.1;
                poly = poly.add(a, &XiPoly(mono));
                pairs.push((q, u));
            }
            polys.push(poly);
        }
        let nf = pairs.len();
        let fields = [polys[0].clone(), polys[1].clone(), polys[2].clone(), polys[3].clone()];
        (Coordinates { pairs, caches: vec![HashMap::new(); nf] }, fields)
    }

    /// d/dt through the flexible coordinates: Σᵢ ∂e/∂ηᵢ η̇ᵢ.
    pub(super) fn rate(&mut self, a: &mut Arena, e: Id) -> Id {
        let mut terms = Vec::with_capacity(self.pairs.len());
        for (i, ((s, _), (_, rate))) in self.pairs.iter().enumerate() {
            let d = a.diff(e, *s, &mut self.caches[i]);
            terms.push(a.mul(&[d, *rate]));
        }
        a.add(&terms)
    }
}

/// The deformed shaft in grip coordinates (e1 along the shaft).
pub(super) struct Deformation {
    /// Bending slopes v′ and w′ (per metre).
    pub(super) slopes: [XiPoly; 2],
    /// Position of each section's centroid relative to the grip.
    pub(super) rho: V3p,
    /// Its rate through η̇.
    pub(super) rho_rate: V3p,
    /// Rotation of each section: bending then twist, each to second order.
    pub(super) rotation: [[XiPoly; 3]; 3],
    /// Angular velocity of each section relative to the grip.
    pub(super) omega_rel: V3p,
}

impl Deformation {
    /// The deformation of the fields [s, φ, v, w]. With the club's foreshortening switch on,
    /// the axial displacement is s − ½∫₀ˣ (v′² + w′²) dx: the bent shaft's sections move
    /// toward the grip, which carries the centrifugal stiffening.
    pub(super) fn new(
        a: &mut Arena,
        club: &Club,
        data: &mut ClubData,
        fields: &[XiPoly; 4],
        coords: &mut Coordinates,
    ) -> Self {
        let [s, phi, v, w] = fields;
        let inv_l = data.inverse_length(a);
        let dv = v.derivative(a).scale(a, inv_l);
        let dw = w.derivative(a).scale(a, inv_l);
        let mut axial = s.clone();
        if club.foreshortening {
            let slope2 = {
                let a2 = dv.mul(a, &dv);
                let b2 = dw.mul(a, &dw);
                a2.add(a, &b2)
            };
            let k = data.length_times(a, -0.5);
            let shortening = slope2.antiderivative(a).scale(a, k);
            axial = axial.add(a, &shortening);
        }
        let lxi = XiPoly(vec![a.zero(), data.length_times(a, 1.0)]);
        let rho: V3p = [lxi.add(a, &axial), v.clone(), w.clone()];
        let zero_p = XiPoly::zero(a);
        let m1 = a.constant(-1.0);
        let bend: V3p = [zero_p.clone(), dw.scale(a, m1), dv.clone()];
        let bend_skew = skew(a, &bend);
        let twist_skew = {
            let e1: V3p = [phi.clone(), zero_p.clone(), zero_p.clone()];
            skew(a, &e1)
        };
        let rotation = {
            let rb = second_order_exp(a, &bend_skew);
            let rt = second_order_exp(a, &twist_skew);
            pmat_mul(a, &rb, &rt)
        };
        let bend_rate: V3p = [0, 1, 2].map(|i| bend[i].rate(a, coords));
        let phi_rate = phi.rate(a, coords);
        let omega_rel = {
            let half = a.constant(0.5);
            let bxb = cross(a, &bend, &bend_rate);
            let bxb = [0, 1, 2].map(|i| bxb[i].scale(a, half));
            let one = a.one();
            let e1: V3p = [XiPoly::constant(one), zero_p.clone(), zero_p.clone()];
            let bxe1 = cross(a, &bend, &e1);
            let axis = vadd(a, &e1, &bxe1);
            let twist = [0, 1, 2].map(|i| axis[i].mul(a, &phi_rate));
            let sum = vadd(a, &bend_rate, &bxb);
            vadd(a, &sum, &twist)
        };
        let rho_rate: V3p = [0, 1, 2].map(|i| rho[i].rate(a, coords));
        Deformation { slopes: [dv, dw], rho, rho_rate, rotation, omega_rel }
    }
}

/// Local speed symbols of the holding frame H: its origin's velocity v and its angular
/// velocity ω, in H coordinates. Only the Hessian of T in them is kept.
pub(super) struct FrameSpeeds {
    pub(super) v: Vec<(Symbol, Id)>,
    pub(super) w: Vec<(Symbol, Id)>,
}

impl FrameSpeeds {
    pub(super) fn new(a: &mut Arena) -> Self {
        let v = (0..3).map(|i| a.symbol(&format!("frame_v{i}"))).collect();
        let w = (0..3).map(|i| a.symbol(&format!("frame_w{i}"))).collect();
        FrameSpeeds { v, w }
    }

    /// v as constant polynomials.
    pub(super) fn v_poly(&self) -> V3p {
        [0, 1, 2].map(|i| XiPoly::constant(self.v[i].1))
    }

    /// ω as constant polynomials.
    pub(super) fn w_poly(&self) -> V3p {
        [0, 1, 2].map(|i| XiPoly::constant(self.w[i].1))
    }

    /// v as a vector.
    pub(super) fn v_vec(&self) -> V3 {
        [self.v[0].1, self.v[1].1, self.v[2].1]
    }

    /// ω as a vector.
    pub(super) fn w_vec(&self) -> V3 {
        [self.w[0].1, self.w[1].1, self.w[2].1]
    }

    /// The symbols in the order of the speeds y = (v, ω, …).
    pub(super) fn symbols(&self) -> [Symbol; 6] {
        [self.v[0].0, self.v[1].0, self.v[2].0, self.w[0].0, self.w[1].0, self.w[2].0]
    }
}

/// Where a grip-frame vector is in H coordinates: G x.
pub(super) fn grip_transpose(grip: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| grip[c][r]))
}

/// The clubhead on the tip section, in H coordinates.
pub(super) struct Tip {
    /// The tip section's rotation relative to the grip.
    pub(super) rotation: M3,
    /// The tip centroid relative to the grip, in grip coordinates.
    pub(super) rho: V3,
    /// Clubhead CM and its velocity relative to H.
    pub(super) com: V3,
    pub(super) com_rate: V3,
    /// Face centre and its velocity relative to H.
    pub(super) face_centre: V3,
    pub(super) face_centre_rate: V3,
    /// Angular velocity of the tip section relative to the grip, in grip coordinates.
    pub(super) omega_rel: V3,
    /// Twice the clubhead's kinetic energy, in the local frame speeds.
    pub(super) kinetic2: Id,
}

impl Tip {
    /// The clubhead rigidly on the deformed tip section, with the grip basis `grip` and the
    /// grip point `grip_origin` in H coordinates.
    pub(super) fn new(
        a: &mut Arena,
        data: &mut ClubData,
        deformation: &Deformation,
        grip: [[f64; 3]; 3],
        grip_origin: [f64; 3],
        speeds: &FrameSpeeds,
        coords: &mut Coordinates,
    ) -> Self {
        let tip = |a: &mut Arena, x: &V3p| x.clone().map(|c| c.at_tip(a));
        let rot_tip = deformation.rotation.clone().map(|row| row.map(|e| e.at_tip(a)));
        let rho_tip = tip(a, &deformation.rho);
        let section_point = |a: &mut Arena, off: V3, coords: &mut Coordinates| {
            let r_off = vector::mat_vec(a, &rot_tip, off);
            let rel = vector::add(a, rho_tip, r_off);
            let g = vector::constant_matrix(a, grip);
            let g_rel = vector::mat_vec(a, &g, rel);
            let o = vector::constant(a, grip_origin);
            let pos = vector::add(a, o, g_rel);
            let rate = g_rel.map(|c| coords.rate(a, c));
            (pos, rate)
        };
        let com_offset = data.head_com(a);
        let (com, com_rate) = section_point(a, com_offset, coords);
        let face_offset = data.face_centre(a);
        let (face_centre, face_centre_rate) = section_point(a, face_offset, coords);
        let head_velocity = {
            let (v, w) = (speeds.v_vec(), speeds.w_vec());
            let wxp = vector::cross(a, w, com);
            let s = vector::add(a, v, wxp);
            vector::add(a, s, com_rate)
        };
        let omega_rel = tip(a, &deformation.omega_rel);
        let head_omega_section = {
            let w = speeds.w_vec();
            let gt = vector::constant_matrix(a, grip_transpose(&grip));
            let wg = vector::mat_vec(a, &gt, w);
            let total = vector::add(a, wg, omega_rel);
            vector::mat_t_vec(a, &rot_tip, total)
        };
        let kinetic2 = {
            let vv = vector::dot(a, head_velocity, head_velocity);
            let mut terms = vec![data.head_mass_times(a, vv)];
            for k in 0..3 {
                let sq = a.mul(&[head_omega_section[k], head_omega_section[k]]);
                terms.push(data.head_inertia_times(a, k, sq));
            }
            a.add(&terms)
        };
        Tip {
            rotation: rot_tip,
            rho: rho_tip,
            com,
            com_rate,
            face_centre,
            face_centre_rate,
            omega_rel,
            kinetic2,
        }
    }
}

/// Twice the shaft's translational kinetic energy, ∫ρA |v + ω × p + G ρ̇|² dx, before
/// integration: the integrand as a polynomial in ξ.
pub(super) fn translation_density(
    a: &mut Arena,
    deformation: &Deformation,
    grip: &[[f64; 3]; 3],
    grip_origin: [f64; 3],
    speeds: &FrameSpeeds,
) -> XiPoly {
    let origin: V3p = grip_origin.map(|x| XiPoly::constant(a.constant(x)));
    let p = {
        let g_rho = cmat_vec(a, grip, &deformation.rho);
        vadd(a, &origin, &g_rho)
    };
    let velocity = {
        let wxp = cross(a, &speeds.w_poly(), &p);
        let g_rate = cmat_vec(a, grip, &deformation.rho_rate);
        let s1 = vadd(a, &speeds.v_poly(), &wxp);
        vadd(a, &s1, &g_rate)
    };
    super::polynomial::dot(a, &velocity, &velocity)
}

/// Twice the sections' rotary kinetic energy per ρI, 2ω₁² + ω₂² + ω₃², with the section's
/// angular velocity ω_g = Gᵀω + ω_rel in grip axes rotated into the deformed section's frame,
/// ω_s = Rᵀ ω_g, as the clubhead's ([`Tip`]) and the model reference have it; or, with
/// [`SectionInertia::GripAxes`], taken along the grip axes. The rotation changes this term
/// only by O(ε·ρI), parts in 1e6 of the club's inertia for the shafts here, while it
/// multiplies the emitted arithmetic about fivefold.
pub(super) fn rotation_density(
    a: &mut Arena,
    deformation: &Deformation,
    grip: &[[f64; 3]; 3],
    speeds: &FrameSpeeds,
    frame: SectionInertia,
) -> XiPoly {
    let omega_grip = {
        let w_grip = cmat_vec(a, &grip_transpose(grip), &speeds.w_poly());
        vadd(a, &w_grip, &deformation.omega_rel)
    };
    let omega_section = match frame {
        SectionInertia::GripAxes => omega_grip,
        SectionInertia::SectionFrame => {
            let r = &deformation.rotation;
            [0, 1, 2].map(|k| {
                let terms: Vec<XiPoly> = (0..3).map(|m| r[m][k].mul(a, &omega_grip[m])).collect();
                let s = terms[0].add(a, &terms[1]);
                s.add(a, &terms[2])
            })
        }
    };
    let sq: Vec<XiPoly> = omega_section.iter().map(|c| c.mul(a, c)).collect();
    let two = a.constant(2.0);
    let axial = sq[0].scale(a, two);
    let t = axial.add(a, &sq[1]);
    t.add(a, &sq[2])
}
