//! Where the club's equations get the shaft's invariants and the clubhead's figures: folded
//! from one club's data into constants, or symbols a parametric simulator takes at run time.

use super::super::vector::{self, V3};
use super::polynomial::XiPoly;
use crate::expr::{Arena, Id, Symbol};
use model_spec::Club;
use shaft_invariants::{HeadInput, Invariant, ShaftWeight};

/// One shaft input of a parametric simulator: a shaft invariant (or the damping coefficient,
/// or the length) and the symbol that stands for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParametricInput {
    /// The invariant.
    pub invariant: Invariant,
    /// Its symbol.
    pub symbol: Symbol,
}

/// One clubhead input of a parametric simulator and the symbol that stands for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadParameter {
    /// The figure.
    pub input: HeadInput,
    /// Its symbol.
    pub symbol: Symbol,
}

/// The symbols of a parametric simulator, registered as they are first needed.
#[derive(Debug, Clone, Default)]
pub struct RunTimeInputs {
    /// The shaft's.
    pub shaft: Vec<ParametricInput>,
    /// The clubhead's.
    pub head: Vec<HeadParameter>,
}

/// Where the club's equations get the shaft's invariants and the clubhead's figures.
pub enum ClubData<'c> {
    /// Constants of this club.
    Folded(&'c Club),
    /// Symbols that a parametric simulator takes at run time.
    Parametric(RunTimeInputs),
}

/// A factor of an expression: a constant folded into a scaling, or a symbol multiplied.
enum Factor {
    Constant(f64),
    Symbol(Id),
}

impl Factor {
    fn times(self, a: &mut Arena, e: Id) -> Id {
        match self {
            Factor::Constant(c) => a.scale(c, e),
            Factor::Symbol(s) => a.mul(&[s, e]),
        }
    }
}

impl ClubData<'_> {
    pub(super) fn invariant(&mut self, a: &mut Arena, invariant: Invariant) -> Id {
        match self {
            ClubData::Folded(club) => a.constant(club.shaft.properties().invariant(invariant)),
            ClubData::Parametric(inputs) => {
                let list = &mut inputs.shaft;
                if let Some(input) = list.iter().find(|i| i.invariant == invariant) {
                    return a.node_of_symbol(input.symbol);
                }
                let name = match invariant {
                    Invariant::Moment(w, k) => format!("{}_{k}", w.name()),
                    Invariant::Damping => "damping".to_owned(),
                    Invariant::Length => "length".to_owned(),
                    Invariant::InverseLength => "inverse_length".to_owned(),
                };
                let (symbol, id) = a.symbol(&name);
                list.push(ParametricInput { invariant, symbol });
                id
            }
        }
    }

    fn head(&mut self, a: &mut Arena, input: HeadInput) -> Factor {
        match self {
            ClubData::Folded(club) => Factor::Constant(club.clubhead.properties().input(input)),
            ClubData::Parametric(inputs) => {
                let list = &mut inputs.head;
                if let Some(p) = list.iter().find(|p| p.input == input) {
                    return Factor::Symbol(a.node_of_symbol(p.symbol));
                }
                let (symbol, id) = a.symbol(&format!("head_{input:?}"));
                list.push(HeadParameter { input, symbol });
                Factor::Symbol(id)
            }
        }
    }

    fn head_node(&mut self, a: &mut Arena, input: HeadInput) -> Id {
        match self.head(a, input) {
            Factor::Constant(c) => a.constant(c),
            Factor::Symbol(s) => s,
        }
    }

    /// The shaft length L times `k`.
    pub(super) fn length_times(&mut self, a: &mut Arena, k: f64) -> Id {
        match self {
            ClubData::Folded(club) => a.constant(k * club.shaft.length),
            ClubData::Parametric(_) => {
                let l = self.invariant(a, Invariant::Length);
                a.scale(k, l)
            }
        }
    }

    /// 1/L.
    pub(super) fn inverse_length(&mut self, a: &mut Arena) -> Id {
        match self {
            ClubData::Folded(club) => a.constant(1.0 / club.shaft.length),
            ClubData::Parametric(_) => self.invariant(a, Invariant::InverseLength),
        }
    }

    /// The clubhead's mass times `e`.
    pub(super) fn head_mass_times(&mut self, a: &mut Arena, e: Id) -> Id {
        self.head(a, HeadInput::Mass).times(a, e)
    }

    /// The clubhead's principal inertia along axis `k` times `e`.
    pub(super) fn head_inertia_times(&mut self, a: &mut Arena, k: usize, e: Id) -> Id {
        self.head(a, HeadInput::Inertia(k)).times(a, e)
    }

    /// The clubhead's centre of mass from the tip centroid, in the tip section's frame.
    pub(super) fn head_com(&mut self, a: &mut Arena) -> V3 {
        match self {
            ClubData::Folded(club) => vector::constant(a, club.clubhead.com),
            ClubData::Parametric(_) => [0, 1, 2].map(|k| self.head_node(a, HeadInput::Com(k))),
        }
    }

    /// The face centre from the tip centroid: the CM moved by the depth along −e3.
    pub(super) fn face_centre(&mut self, a: &mut Arena) -> V3 {
        match self {
            ClubData::Folded(club) => {
                let h = &club.clubhead;
                vector::constant(a, [h.com[0], h.com[1], h.com[2] - h.face_centre_depth])
            }
            ClubData::Parametric(_) => {
                let [x, y, z] = self.head_com(a);
                let depth = self.head_node(a, HeadInput::FaceCentreDepth);
                [x, y, a.sub(z, depth)]
            }
        }
    }

    /// The face normal in the tip section's frame, from its address value (cos λ, 0, sin λ)
    /// in N and the section's address axes `section_axes` (rows e1, e2, e3 in N).
    pub(super) fn face_normal_section(&mut self, a: &mut Arena, section_axes: [[f64; 3]; 3]) -> V3 {
        match self {
            ClubData::Folded(club) => {
                let n = super::super::club::face_normal(club);
                vector::constant(a, section_axes.map(|e| e[0] * n[0] + e[1] * n[1] + e[2] * n[2]))
            }
            ClubData::Parametric(_) => {
                let c = self.head_node(a, HeadInput::LoftCos);
                let s = self.head_node(a, HeadInput::LoftSin);
                section_axes.map(|e| {
                    let x = a.scale(e[0], c);
                    let z = a.scale(e[2], s);
                    a.add(&[x, z])
                })
            }
        }
    }

    /// ∫₀ᴸ w(x/L) p(x/L) dx, exactly: Σₖ pₖ ∫ w ξᵏ dx.
    pub(super) fn integrate(&mut self, a: &mut Arena, p: &XiPoly, w: ShaftWeight) -> Id {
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
