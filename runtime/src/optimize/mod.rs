//! The optimisers of the torque-generator timings: fminsearch's Nelder–Mead, as the paper ran
//! it ([`minimize`]), and Powell's COBYLA with the objective's bands and the deflection limit
//! as constraints ([`minimize_constrained`], set up by [`crate::constrained`]).

mod cobyla;
mod nelder_mead;
mod sqp;

pub use cobyla::{ConstrainedRun, ConstrainedSearch, minimize_constrained};
pub use nelder_mead::{CostFunction, Minimum, NelderMeadOptions, Parallel, Termination, minimize};
pub use sqp::{GradientSearch, WithGradients, minimize_sqp};

use crate::constrained::{CobylaOptions, SqpOptions};

/// Which optimiser a study runs, with its settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Optimizer {
    /// COBYLA on the constrained problem, from the distal scan's best swings (the default:
    /// higher optima than Nelder–Mead's for every shaft with a third of its swings).
    Cobyla(CobylaOptions),
    /// fminsearch's Nelder–Mead with restarts on the penalised objective, as the paper ran it.
    NelderMead(NelderMeadOptions),
    /// SLSQP on the constrained problem with exact gradients from the swing's forward
    /// sensitivities, from the distal scan's best swings.
    Sqp(SqpOptions),
}

impl Default for Optimizer {
    fn default() -> Self {
        Optimizer::Cobyla(CobylaOptions::default())
    }
}

impl From<NelderMeadOptions> for Optimizer {
    fn from(options: NelderMeadOptions) -> Self {
        Optimizer::NelderMead(options)
    }
}

impl From<CobylaOptions> for Optimizer {
    fn from(options: CobylaOptions) -> Self {
        Optimizer::Cobyla(options)
    }
}

/// Bit-for-bit equality of two points: a point evaluated once is answered from its value
/// only when it is exactly the point asked for.
pub(crate) fn same_point(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits())
}

impl Optimizer {
    /// The name used on the command line and in output files: `cobyla`, `nelder-mead` or
    /// `sqp`.
    pub fn name(&self) -> &'static str {
        match self {
            Optimizer::Cobyla(_) => "cobyla",
            Optimizer::NelderMead(_) => "nelder-mead",
            Optimizer::Sqp(_) => "sqp",
        }
    }
}
