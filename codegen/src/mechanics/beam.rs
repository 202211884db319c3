//! The flexible shaft: a Rayleigh beam with second-order section rotations (model reference
//! sec. 4; Sandhu et al. 2010, Shi, McPhee & Heppler 2001), clamped in the grip frame, with
//! the clubhead rigidly on its tip section.
//!
//! Every field is a polynomial in ξ = x/L whose coefficients are expressions in the flexible
//! coordinates η ([`XiPoly`]); integrals along the shaft are exact: a product of such a
//! polynomial with a property polynomial integrates term by term, ∫₀¹ ξᵏ dξ = 1/(k+1).
//!
//! The result is the club's kinetic energy T(v, ω, η, η̇), with v and ω the velocity of the
//! holding frame's origin and its angular velocity, as the quadratic form ½ yᵀ 𝕄(η) y in the
//! speeds y = (v, ω, η̇); the strain energy as a stiffness matrix; and the clubhead's
//! kinematics in the holding frame.

use super::vector::{self, M3, V3};
use crate::expr::{Arena, Id, Symbol};
use model_spec::{Club, Shaft};
use shaft_invariants::{Invariant, ShaftProperties, ShaftWeight};
use std::collections::HashMap;

/// A validated shaft's data as the invariants take them.
fn properties(shaft: &Shaft) -> ShaftProperties<'_> {
    ShaftProperties {
        length: shaft.length,
        density: shaft.density,
        area: &shaft.area.coefficients,
        youngs_modulus: &shaft.youngs_modulus.coefficients,
        shear_modulus: &shaft.shear_modulus.coefficients,
        second_moment: &shaft.second_moment.coefficients,
        damping: shaft.damping,
    }
}

/// A polynomial in ξ with symbolic coefficients, ascending powers.
#[derive(Clone, Debug)]
pub struct XiPoly(pub Vec<Id>);

impl XiPoly {
    fn constant(c: Id) -> Self {
        XiPoly(vec![c])
    }

    fn zero(a: &mut Arena) -> Self {
        XiPoly(vec![a.zero()])
    }

    fn add(&self, a: &mut Arena, o: &XiPoly) -> XiPoly {
        let n = self.0.len().max(o.0.len());
        let zero = a.zero();
        XiPoly(
            (0..n)
                .map(|k| {
                    let x = *self.0.get(k).unwrap_or(&zero);
                    let y = *o.0.get(k).unwrap_or(&zero);
                    a.add(&[x, y])
                })
                .collect(),
        )
    }

    fn scale(&self, a: &mut Arena, s: Id) -> XiPoly {
        XiPoly(self.0.iter().map(|&c| a.mul(&[s, c])).collect())
    }

    fn mul(&self, a: &mut Arena, o: &XiPoly) -> XiPoly {
        let mut terms: Vec<Vec<Id>> = vec![Vec::new(); self.0.len() + o.0.len() - 1];
        for (i, &x) in self.0.iter().enumerate() {
            for (j, &y) in o.0.iter().enumerate() {
                terms[i + j].push(a.mul(&[x, y]));
            }
        }
        XiPoly(terms.iter().map(|t| a.add(t)).collect())
    }

    /// d/dξ.
    fn derivative(&self, a: &mut Arena) -> XiPoly {
        if self.0.len() < 2 {
            return XiPoly::zero(a);
        }
        XiPoly(self.0[1..].iter().enumerate().map(|(k, &c)| a.scale((k + 1) as f64, c)).collect())
    }

    /// ∫₀^ξ.
    fn antiderivative(&self, a: &mut Arena) -> XiPoly {
        let mut c = vec![a.zero()];
        c.extend(self.0.iter().enumerate().map(|(k, &x)| a.scale(1.0 / (k + 1) as f64, x)));
        XiPoly(c)
    }

    /// Value at the tip, ξ = 1.
    fn at_tip(&self, a: &mut Arena) -> Id {
        a.add(&self.0)
    }

    /// Time derivative through the flexible coordinates: Σ ∂/∂ηᵢ η̇ᵢ, coefficient-wise.
    fn rate(&self, a: &mut Arena, beam: &mut Coordinates) -> XiPoly {
        XiPoly(self.0.iter().map(|&c| beam.rate(a, c)).collect())
    }
}

type V3p = [XiPoly; 3];

fn vadd(a: &mut Arena, x: &V3p, y: &V3p) -> V3p {
    [x[0].add(a, &y[0]), x[1].add(a, &y[1]), x[2].add(a, &y[2])]
}

fn dot(a: &mut Arena, x: &V3p, y: &V3p) -> XiPoly {
    let p = [x[0].mul(a, &y[0]), x[1].mul(a, &y[1]), x[2].mul(a, &y[2])];
    let s = p[0].add(a, &p[1]);
    s.add(a, &p[2])
}

fn cross(a: &mut Arena, x: &V3p, y: &V3p) -> V3p {
    let c = |a: &mut Arena, i: usize, j: usize| {
        let p = x[i].mul(a, &y[j]);
        let q = x[j].mul(a, &y[i]);
        let m = a.constant(-1.0);
        let q = q.scale(a, m);
        p.add(a, &q)
    };
    [c(a, 1, 2), c(a, 2, 0), c(a, 0, 1)]
}

/// Constant matrix (numeric) times a polynomial vector.
fn cmat_vec(a: &mut Arena, m: &[[f64; 3]; 3], x: &V3p) -> V3p {
    [0, 1, 2].map(|r| {
        let mut acc = XiPoly::zero(a);
        for (c, xc) in x.iter().enumerate() {
            if m[r][c] != 0.0 {
                let k = a.constant(m[r][c]);
                let t = xc.scale(a, k);
                acc = acc.add(a, &t);
            }
        }
        acc
    })
}

fn pmat_mul(a: &mut Arena, m: &[[XiPoly; 3]; 3], n: &[[XiPoly; 3]; 3]) -> [[XiPoly; 3]; 3] {
    [0, 1, 2].map(|r| {
        [0, 1, 2].map(|c| {
            let mut acc = XiPoly::zero(a);
            for k in 0..3 {
                let t = m[r][k].mul(a, &n[k][c]);
                acc = acc.add(a, &t);
            }
            acc
        })
    })
}

/// One input of a parametric simulator: a shaft invariant (or the damping coefficient) and
/// the symbol that stands for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParametricInput {
    /// The invariant.
    pub invariant: Invariant,
    /// Its symbol.
    pub symbol: Symbol,
}

/// Where integrals along the shaft get their invariants: folded from one shaft's data into
/// constants, or left as symbols that a parametric simulator takes at run time.
pub enum ShaftData<'s> {
    /// Constants of this shaft.
    Folded(&'s Shaft),
    /// Symbols, registered as they are first needed.
    Parametric(Vec<ParametricInput>),
}

impl ShaftData<'_> {
    fn invariant(&mut self, a: &mut Arena, invariant: Invariant) -> Id {
        match self {
            ShaftData::Folded(shaft) => a.constant(properties(shaft).invariant(invariant)),
            ShaftData::Parametric(list) => {
                if let Some(input) = list.iter().find(|i| i.invariant == invariant) {
                    return a.node_of_symbol(input.symbol);
                }
                let name = match invariant {
                    Invariant::Moment(w, k) => format!("{}_{k}", w.name()),
                    Invariant::Damping => "damping".to_owned(),
                };
                let (symbol, id) = a.symbol(&name);
                list.push(ParametricInput { invariant, symbol });
                id
            }
        }
    }

    /// ∫₀ᴸ w(x/L) p(x/L) dx, exactly: Σₖ pₖ ∫ w ξᵏ dx.
    fn integrate(&mut self, a: &mut Arena, p: &XiPoly, w: ShaftWeight) -> Id {
        let mut terms = Vec::with_capacity(p.0.len());
        for (k, &c) in p.0.iter().enumerate() {
            if a.as_const(c) != Some(0.0) {
                let m = self.invariant(a, Invariant::Moment(w, k));
                terms.push(a.mul(&[m, c]));
            }
        }
        a.add(&terms)
    }
}

/// The flexible coordinates and their rates, with derivative caches.
pub struct Coordinates {
    /// (η, η̇) symbol pairs, in state order.
    pub pairs: Vec<((Symbol, Id), (Symbol, Id))>,
    caches: Vec<HashMap<Id, Id>>,
}

impl Coordinates {
    fn rate(&mut self, a: &mut Arena, e: Id) -> Id {
        let mut terms = Vec::with_capacity(self.pairs.len());
        for (i, ((s, _), (_, rate))) in self.pairs.iter().enumerate() {
            let d = a.diff(e, *s, &mut self.caches[i]);
            terms.push(a.mul(&[d, *rate]));
        }
        a.add(&terms)
    }
}

/// Clubhead kinematics relative to the holding frame H, in H coordinates.
pub struct HeadKinematics {
    /// Clubhead CM position.
    pub com: V3,
    /// Its velocity relative to H (through η̇ only).
    pub com_rate: V3,
    /// Face-centre position.
    pub face_centre: V3,
    /// Its velocity relative to H.
    pub face_centre_rate: V3,
    /// Angular velocity of the tip section relative to H.
    pub omega_rel: V3,
    /// Face normal.
    pub face_normal: V3,
    /// Tip section frame (columns e1, e2, e3).
    pub orientation: M3,
}

/// The club as the holding frame sees it.
pub struct FlexibleClub {
    /// Names of the flexible coordinates, in state order.
    pub names: Vec<String>,
    /// Their (η, η̇) symbols.
    pub coordinates: Vec<((Symbol, Id), (Symbol, Id))>,
    /// Generalized inertia 𝕄(η) in the speeds y = (v, ω, η̇) of H coordinates.
    pub inertia: Vec<Vec<Id>>,
    /// Momenta ∂T/∂y, in the local frame-speed symbols.
    pub momenta: Vec<Id>,
    /// ∂T/∂ηᵢ, in the local frame-speed symbols.
    pub strain_free_gradient: Vec<Id>,
    /// The local symbols of the frame's v and ω, to be replaced by the holder's motion.
    pub frame_speeds: [Symbol; 6],
    /// Stiffness matrix of the strain energy in η (N/m, N·m/rad, …), constant in η.
    pub stiffness: Vec<Vec<Id>>,
    /// Stiffness-proportional damping coefficient (s).
    pub damping: Id,
    /// Clubhead kinematics relative to H.
    pub head: HeadKinematics,
    /// Distance of the tip centroid from the undeformed shaft line.
    pub tip_deflection: Id,
}

impl FlexibleClub {
    /// The club's mass, first moment h and inertia about H's origin, read off 𝕄: its
    /// translational block is m 1, its coupling of v and ω is −[h]× (T holds v·(ω × h)), and
    /// its rotational block is the inertia.
    pub fn composite(&self) -> (Id, V3, M3) {
        let mm = &self.inertia;
        let first = [mm[1][5], mm[2][3], mm[0][4]];
        (mm[0][0], first, [0, 1, 2].map(|r| [0, 1, 2].map(|c| mm[3 + r][3 + c])))
    }
}

/// Options of the derivation.
#[derive(Debug, Clone, Copy, Default)]
pub struct BeamOptions {
    /// Leave the shaft invariants as run-time inputs instead of folding one shaft's data in.
    /// The club needs at least one shape function then: a rigid club's inertia must be
    /// known when the equations are derived.
    pub parametric: bool,
}

/// Skew matrix of a polynomial vector.
fn skew(a: &mut Arena, b: &V3p) -> [[XiPoly; 3]; 3] {
    let z = XiPoly::zero(a);
    let m = a.constant(-1.0);
    let neg = |a: &mut Arena, p: &XiPoly| p.scale(a, m);
    let (n0, n1, n2) = (neg(a, &b[0]), neg(a, &b[1]), neg(a, &b[2]));
    [[z.clone(), n2, b[1].clone()], [b[2].clone(), z.clone(), n0], [n1, b[0].clone(), z]]
}

/// I + K + ½K², the second-order exponential of a skew matrix.
fn second_order_exp(a: &mut Arena, k: &[[XiPoly; 3]; 3]) -> [[XiPoly; 3]; 3] {
    let k2 = pmat_mul(a, k, k);
    let half = a.constant(0.5);
    let one = a.one();
    [0, 1, 2].map(|r| {
        [0, 1, 2].map(|c| {
            let h = k2[r][c].scale(a, half);
            let s = k[r][c].add(a, &h);
            if r == c { s.add(a, &XiPoly::constant(one)) } else { s }
        })
    })
}

/// Derives the club's energies and kinematics. `grip` is the grip basis (columns e1, e2, e3)
/// and `grip_origin` the grip point, both in H coordinates; `section` maps N at address to
/// section coordinates (rows e1, e2, e3). `first_coordinate` numbers the new symbols.
pub fn flexible_club(
    a: &mut Arena,
    club: &Club,
    data: &mut ShaftData,
    grip: [[f64; 3]; 3],
    grip_origin: [f64; 3],
    first_coordinate: usize,
) -> FlexibleClub {
    let shaft = &club.shaft;
    let length = shaft.length;
    let basis = &club.basis;
    let names = basis.coordinate_names();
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
    let mut coords = Coordinates { pairs, caches: vec![HashMap::new(); nf] };
    let [s, phi, v, w] = [polys[0].clone(), polys[1].clone(), polys[2].clone(), polys[3].clone()];

    // Kinematics in grip coordinates.
    let inv_l = a.constant(1.0 / length);
    let dv = v.derivative(a).scale(a, inv_l);
    let dw = w.derivative(a).scale(a, inv_l);
    let mut axial = s.clone();
    if club.foreshortening {
        let slope2 = {
            let a2 = dv.mul(a, &dv);
            let b2 = dw.mul(a, &dw);
            a2.add(a, &b2)
        };
        let k = a.constant(-0.5 * length);
        let shortening = slope2.antiderivative(a).scale(a, k);
        axial = axial.add(a, &shortening);
    }
    let lxi = XiPoly(vec![a.zero(), a.constant(length)]);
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
    let bend_rate: V3p = [0, 1, 2].map(|i| bend[i].rate(a, &mut coords));
    let phi_rate = phi.rate(a, &mut coords);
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
    let rho_rate: V3p = [0, 1, 2].map(|i| rho[i].rate(a, &mut coords));

    // Local speed symbols of the holding frame: only the Hessian of T in them is kept.
    let vs: Vec<(Symbol, Id)> = (0..3).map(|i| a.symbol(&format!("frame_v{i}"))).collect();
    let ws: Vec<(Symbol, Id)> = (0..3).map(|i| a.symbol(&format!("frame_w{i}"))).collect();
    let v_frame: V3p = [0, 1, 2].map(|i| XiPoly::constant(vs[i].1));
    let w_frame: V3p = [0, 1, 2].map(|i| XiPoly::constant(ws[i].1));
    let grip_t = [0, 1, 2].map(|r| [0, 1, 2].map(|c| grip[c][r]));

    // Translational kinetic energy of the shaft: ½∫ρA |v + ω × p + G ρ̇|² dx.
    let origin: V3p = grip_origin.map(|x| XiPoly::constant(a.constant(x)));
    let p = {
        let g_rho = cmat_vec(a, &grip, &rho);
        vadd(a, &origin, &g_rho)
    };
    let velocity = {
        let wxp = cross(a, &w_frame, &p);
        let g_rate = cmat_vec(a, &grip, &rho_rate);
        let s1 = vadd(a, &v_frame, &wxp);
        vadd(a, &s1, &g_rate)
    };
    let vv = dot(a, &velocity, &velocity);
    let t_shaft = data.integrate(a, &vv, ShaftWeight::MassPerLength);

    // Rotary inertia of the sections: ½∫ρ (2I ω₁² + I ω₂² + I ω₃²) dx with the section's
    // angular velocity ω_s = Gᵀω + ω_rel taken along the grip axes. Rotating J = ρ·diag(2I, I, I)
    // into the deformed section frame changes this term only by O(ε·ρI), ~1e-7 of the club's
    // inertia for the shafts here, while it would multiply the emitted code fivefold; the
    // clubhead, whose inertia matters, uses the full second-order tip rotation below.
    let omega_section = {
        let w_grip = cmat_vec(a, &grip_t, &w_frame);
        vadd(a, &w_grip, &omega_rel)
    };
    let rot_density = {
        let sq: Vec<XiPoly> = omega_section.iter().map(|c| c.mul(a, c)).collect();
        let two = a.constant(2.0);
        let axial = sq[0].scale(a, two);
        let t = axial.add(a, &sq[1]);
        t.add(a, &sq[2])
    };
    let t_sections = data.integrate(a, &rot_density, ShaftWeight::RotaryInertiaPerLength);

    // The clubhead on the tip section.
    let h = &club.clubhead;
    let tip = |a: &mut Arena, x: &V3p| x.clone().map(|c| c.at_tip(a));
    let rot_tip = rotation.clone().map(|row| row.map(|e| e.at_tip(a)));
    let rho_tip = tip(a, &rho);
    let section_point = |a: &mut Arena, offset: [f64; 3], coords: &mut Coordinates| {
        let off = vector::constant(a, offset);
        let r_off = vector::mat_vec(a, &rot_tip, off);
        let rel = vector::add(a, rho_tip, r_off);
        let g = vector::constant_matrix(a, grip);
        let g_rel = vector::mat_vec(a, &g, rel);
        let o = vector::constant(a, grip_origin);
        let pos = vector::add(a, o, g_rel);
        let rate = g_rel.map(|c| coords.rate(a, c));
        (pos, rate)
    };
    let (head_com, head_rate) = section_point(a, h.com, &mut coords);
    let face_offset = [h.com[0], h.com[1], h.com[2] - h.face_centre_depth];
    let (face_centre, face_rate) = section_point(a, face_offset, &mut coords);
    let head_velocity = {
        let v = [vs[0].1, vs[1].1, vs[2].1];
        let w = [ws[0].1, ws[1].1, ws[2].1];
        let wxp = vector::cross(a, w, head_com);
        let s = vector::add(a, v, wxp);
        vector::add(a, s, head_rate)
    };
    let omega_rel_tip = tip(a, &omega_rel);
    let head_omega_section = {
        let w = [ws[0].1, ws[1].1, ws[2].1];
        let gt = vector::constant_matrix(a, grip_t);
        let wg = vector::mat_vec(a, &gt, w);
        let total = vector::add(a, wg, omega_rel_tip);
        vector::mat_t_vec(a, &rot_tip, total)
    };
    let t_head = {
        let vv = vector::dot(a, head_velocity, head_velocity);
        let mut terms = vec![a.scale(h.mass, vv)];
        for k in 0..3 {
            let sq = a.mul(&[head_omega_section[k], head_omega_section[k]]);
            terms.push(a.scale(h.principal_inertia[k], sq));
        }
        a.add(&terms)
    };
    let kinetic2 = a.add(&[t_shaft, t_sections, t_head]);

    // 𝕄 = Hessian of T = ½ (kinetic2) in y = (v, ω, η̇).
    let speeds: Vec<Symbol> =
        vs.iter().chain(&ws).map(|p| p.0).chain(coords.pairs.iter().map(|(_, u)| u.0)).collect();
    let ny = speeds.len();
    let mut first: Vec<Id> = Vec::with_capacity(ny);
    for &sym in &speeds {
        first.push(a.diff(kinetic2, sym, &mut HashMap::new()));
    }
    let momenta: Vec<Id> = first.iter().map(|&d| a.scale(0.5, d)).collect();
    let strain_free_gradient: Vec<Id> = coords
        .pairs
        .iter()
        .map(|((eta, _), _)| {
            let d = a.diff(kinetic2, *eta, &mut HashMap::new());
            a.scale(0.5, d)
        })
        .collect();
    let mut inertia = vec![vec![a.zero(); ny]; ny];
    // One derivative cache per symbol, shared by every expression differentiated by it.
    let mut caches: Vec<HashMap<Id, Id>> = vec![HashMap::new(); ny];
    for i in 0..ny {
        for j in 0..=i {
            let d = a.diff(first[i], speeds[j], &mut caches[j]);
            let d = a.scale(0.5, d);
            inertia[i][j] = d;
            inertia[j][i] = d;
        }
    }

    // Strain energy: ½∫(EA s′² + EI v″² + EI w″² + 2GI φ′²) dx, so K is its Hessian.
    let ds = s.derivative(a).scale(a, inv_l);
    let dphi = phi.derivative(a).scale(a, inv_l);
    let ddv = dv.derivative(a).scale(a, inv_l);
    let ddw = dw.derivative(a).scale(a, inv_l);
    let mut strain_terms = Vec::new();
    let fields = [
        (&ds, ShaftWeight::AxialStiffness),
        (&ddv, ShaftWeight::BendingStiffness),
        (&ddw, ShaftWeight::BendingStiffness),
        (&dphi, ShaftWeight::TorsionalStiffness),
    ];
    for (f, weight) in fields {
        let sq = f.mul(a, f);
        strain_terms.push(data.integrate(a, &sq, weight));
    }
    let strain2 = a.add(&strain_terms);
    let mut stiffness = vec![vec![a.zero(); nf]; nf];
    for i in 0..nf {
        let di = a.diff(strain2, coords.pairs[i].0.0, &mut HashMap::new());
        for j in 0..nf {
            let dij = a.diff(di, coords.pairs[j].0.0, &mut HashMap::new());
            stiffness[i][j] = a.scale(0.5, dij);
        }
    }
    let damping = data.invariant(a, Invariant::Damping);

    let section_axes = super::club::section_frame(club);
    let to_section = |n: [f64; 3]| section_axes.map(|e| e[0] * n[0] + e[1] * n[1] + e[2] * n[2]);
    let normal_section = to_section(super::club::face_normal(club));
    let g = vector::constant_matrix(a, grip);
    let head_frame = vector::mat_mul(a, &g, &rot_tip);
    let n = vector::constant(a, normal_section);
    let face_normal = vector::mat_vec(a, &head_frame, n);
    let omega_rel_h = vector::mat_vec(a, &g, omega_rel_tip);
    let tip_deflection = {
        let v2 = a.mul(&[rho_tip[1], rho_tip[1]]);
        let w2 = a.mul(&[rho_tip[2], rho_tip[2]]);
        let s = a.add(&[v2, w2]);
        a.sqrt(s)
    };

    FlexibleClub {
        names,
        coordinates: coords.pairs,
        inertia,
        momenta,
        strain_free_gradient,
        frame_speeds: [vs[0].0, vs[1].0, vs[2].0, ws[0].0, ws[1].0, ws[2].0],
        stiffness,
        damping,
        head: HeadKinematics {
            com: head_com,
            com_rate: head_rate,
            face_centre,
            face_centre_rate: face_rate,
            omega_rel: omega_rel_h,
            face_normal,
            orientation: head_frame,
        },
        tip_deflection,
    }
}
