//! Where the integrals along the shaft get the shaft's invariants: folded from one shaft's
//! data into constants, or symbols a parametric simulator takes at run time.

use super::polynomial::XiPoly;
use crate::expr::{Arena, Id, Symbol};
use model_spec::Shaft;
use shaft_invariants::{Invariant, ShaftWeight};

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
    pub(super) fn invariant(&mut self, a: &mut Arena, invariant: Invariant) -> Id {
        match self {
            ShaftData::Folded(shaft) => a.constant(shaft.properties().invariant(invariant)),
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
