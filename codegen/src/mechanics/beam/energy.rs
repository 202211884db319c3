//! The club's energies as matrices: the generalized inertia 𝕄(η) and the momenta from the
//! kinetic energy, the stiffness matrix from the strain energy.

use super::invariants::ClubData;
use super::kinematics::{Coordinates, Deformation};
use super::polynomial::XiPoly;
use crate::expr::{Arena, Id, Symbol};
use shaft_invariants::ShaftWeight;
use std::collections::HashMap;

/// What the kinetic energy T = ½ `kinetic2` gives the equations, all in the speeds y.
pub(super) struct Inertia {
    /// 𝕄 = ∂²T/∂y², the Hessian of T (T is quadratic in y).
    pub(super) matrix: Vec<Vec<Id>>,
    /// The momenta ∂T/∂y.
    pub(super) momenta: Vec<Id>,
    /// ∂T/∂ηᵢ.
    pub(super) strain_free_gradient: Vec<Id>,
}

/// 𝕄, the momenta and ∂T/∂η of T = ½ `kinetic2` in the speeds `speeds`.
pub(super) fn inertia(
    a: &mut Arena,
    kinetic2: Id,
    speeds: &[Symbol],
    coords: &Coordinates,
) -> Inertia {
    let ny = speeds.len();
    let mut first: Vec<Id> = Vec::with_capacity(ny);
    for &sym in speeds {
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
    let mut matrix = vec![vec![a.zero(); ny]; ny];
    // One derivative cache per symbol, shared by every expression differentiated by it.
    let mut caches: Vec<HashMap<Id, Id>> = vec![HashMap::new(); ny];
    for i in 0..ny {
        for j in 0..=i {
            let d = a.diff(first[i], speeds[j], &mut caches[j]);
            let d = a.scale(0.5, d);
            matrix[i][j] = d;
            matrix[j][i] = d;
        }
    }
    Inertia { matrix, momenta, strain_free_gradient }
}

/// The stiffness matrix K: the strain energy ½∫(EA s′² + EI v″² + EI w″² + 2GI φ′²) dx is
/// ½ ηᵀ K η, so K is its Hessian in η. `fields` are [s, φ, v, w].
pub(super) fn stiffness(
    a: &mut Arena,
    data: &mut ClubData,
    fields: &[XiPoly; 4],
    deformation: &Deformation,
    coords: &Coordinates,
) -> Vec<Vec<Id>> {
    let [s, phi, _, _] = fields;
    let [dv, dw] = &deformation.slopes;
    let inv_l = data.inverse_length(a);
    let ds = s.derivative(a).scale(a, inv_l);
    let dphi = phi.derivative(a).scale(a, inv_l);
    let ddv = dv.derivative(a).scale(a, inv_l);
    let ddw = dw.derivative(a).scale(a, inv_l);
    let mut strain_terms = Vec::new();
    let weighted = [
        (&ds, ShaftWeight::AxialStiffness),
        (&ddv, ShaftWeight::BendingStiffness),
        (&ddw, ShaftWeight::BendingStiffness),
        (&dphi, ShaftWeight::TorsionalStiffness),
    ];
    for (f, weight) in weighted {
        let sq = f.mul(a, f);
        strain_terms.push(data.integrate(a, &sq, weight));
    }
    let strain2 = a.add(&strain_terms);
    let nf = coords.pairs.len();
    let mut stiffness = vec![vec![a.zero(); nf]; nf];
    for i in 0..nf {
        let di = a.diff(strain2, coords.pairs[i].0.0, &mut HashMap::new());
        for j in 0..nf {
            let dij = a.diff(di, coords.pairs[j].0.0, &mut HashMap::new());
            stiffness[i][j] = a.scale(0.5, dij);
        }
    }
    stiffness
}
