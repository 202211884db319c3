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

mod energy;
mod invariants;
mod kinematics;
mod polynomial;

pub use invariants::{ClubData, HeadParameter, ParametricInput, RunTimeInputs};
pub use polynomial::XiPoly;

use super::vector::{self, M3, V3};
use crate::expr::{Arena, Id, Symbol};
use kinematics::{Coordinates, Deformation, FrameSpeeds, Tip};
use model_spec::Club;
use shaft_invariants::{Invariant, ShaftWeight};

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
    /// The centroid line, for drawing.
    pub line: ShaftLine,
}

/// Stations at which the shaft's centreline is emitted for drawing: enough for the cubic to
/// quintic fields of the bases here to read as a smooth curve.
pub const SHAFT_STATIONS: usize = 11;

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

/// Derives the club's energies and kinematics: `club`'s shaft, basis and clubhead, with the
/// shaft's invariants from `data`. `grip` is the grip basis (columns e1, e2, e3) and
/// `grip_origin` the grip point, both in H coordinates. `first_coordinate` numbers the new
/// symbols.
pub fn flexible_club(
    a: &mut Arena,
    club: &Club,
    data: &mut ClubData,
    grip: [[f64; 3]; 3],
    grip_origin: [f64; 3],
    first_coordinate: usize,
) -> FlexibleClub {
    let names = club.basis.coordinate_names();
    let (mut coords, fields) = Coordinates::new(a, &club.basis, first_coordinate);
    let deformation = Deformation::new(a, club, data, &fields, &mut coords);
    let speeds = FrameSpeeds::new(a);

    // Twice the kinetic energy: the shaft's translation and its sections' rotation,
    // integrated along it, and the clubhead on the tip.
    let translation = kinematics::translation_density(a, &deformation, &grip, grip_origin, &speeds);
    let t_shaft = data.integrate(a, &translation, ShaftWeight::MassPerLength);
    let rotation =
        kinematics::rotation_density(a, &deformation, &grip, &speeds, club.section_inertia);
    let t_sections = data.integrate(a, &rotation, ShaftWeight::RotaryInertiaPerLength);
    let tip = Tip::new(a, data, &deformation, grip, grip_origin, &speeds, &mut coords);
    let kinetic2 = a.add(&[t_shaft, t_sections, tip.kinetic2]);

    // 𝕄 = Hessian of T = ½ (kinetic2) in y = (v, ω, η̇).
    let y: Vec<Symbol> =
        speeds.symbols().into_iter().chain(coords.pairs.iter().map(|(_, u)| u.0)).collect();
    let inertia = energy::inertia(a, kinetic2, &y, &coords);
    let stiffness = energy::stiffness(a, data, &fields, &deformation, &coords);
    let damping = data.invariant(a, Invariant::Damping);
    let head = head_kinematics(a, club, data, grip, &tip);
    let tip_deflection = {
        let v2 = a.mul(&[tip.rho[1], tip.rho[1]]);
        let w2 = a.mul(&[tip.rho[2], tip.rho[2]]);
        let s = a.add(&[v2, w2]);
        a.sqrt(s)
    };

    FlexibleClub {
        names,
        coordinates: coords.pairs,
        inertia: inertia.matrix,
        momenta: inertia.momenta,
        strain_free_gradient: inertia.strain_free_gradient,
        frame_speeds: speeds.symbols(),
        stiffness,
        damping,
        head,
        tip_deflection,
        line: ShaftLine {
            rho: deformation.rho.clone(),
            grip,
            grip_origin,
            length: data.length_times(a, 1.0),
        },
    }
}

/// The shaft's centroid line, kept as its fields: its stations' expressions are built only
/// when asked for (by the emitter, in a copy of the arena), so that the equations' arena is
/// the same with or without them.
pub struct ShaftLine {
    rho: [XiPoly; 3],
    grip: [[f64; 3]; 3],
    grip_origin: [f64; 3],
    /// L: a constant, or the parametric simulator's input.
    length: Id,
}

impl ShaftLine {
    /// The centroids of [`SHAFT_STATIONS`] stations ξ = k/(SHAFT_STATIONS − 1), grip first,
    /// deformed and undeformed, in H coordinates: the grip point plus the grip basis applied
    /// to ρ(ξ), or to (Lξ, 0, 0).
    pub fn stations(&self, a: &mut Arena) -> (Vec<V3>, Vec<V3>) {
        let g = vector::constant_matrix(a, self.grip);
        let o = vector::constant(a, self.grip_origin);
        let (mut deformed, mut undeformed) = (Vec::new(), Vec::new());
        for k in 0..SHAFT_STATIONS {
            let xi = k as f64 / (SHAFT_STATIONS - 1) as f64;
            let rho = [0, 1, 2].map(|i| self.rho[i].at(a, xi));
            let g_rho = vector::mat_vec(a, &g, rho);
            deformed.push(vector::add(a, o, g_rho));
            let zero = a.zero();
            let straight = [a.scale(xi, self.length), zero, zero];
            let g_straight = vector::mat_vec(a, &g, straight);
            undeformed.push(vector::add(a, o, g_straight));
        }
        (deformed, undeformed)
    }
}

/// The clubhead's kinematics in H coordinates from the tip's in grip coordinates.
fn head_kinematics(
    a: &mut Arena,
    club: &Club,
    data: &mut ClubData,
    grip: [[f64; 3]; 3],
    tip: &Tip,
) -> HeadKinematics {
    let section_axes = super::club::section_frame(club);
    let g = vector::constant_matrix(a, grip);
    let head_frame = vector::mat_mul(a, &g, &tip.rotation);
    let n = data.face_normal_section(a, section_axes);
    let face_normal = vector::mat_vec(a, &head_frame, n);
    let omega_rel = vector::mat_vec(a, &g, tip.omega_rel);
    HeadKinematics {
        com: tip.com,
        com_rate: tip.com_rate,
        face_centre: tip.face_centre,
        face_centre_rate: tip.face_centre_rate,
        omega_rel,
        face_normal,
        orientation: head_frame,
    }
}
