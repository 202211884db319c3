//! The integrals along a shaft that its equations of motion need, and the clubhead's figures,
//! defined once for the generator (which folds one club's values into a simulator as
//! constants) and for the parametric simulator (which takes them at run time).
//!
//! The beam's energies integrate products of its displacement fields, polynomials in
//! ξ = x/L, against a section property (model reference sec. 4). Term by term, every such
//! integral is a combination of the shaft's *invariants* ∫₀ᴸ w(x/L) (x/L)ᵏ dx, one for each
//! weight w (ρA, ρI, EA, EI, GJ) and power k. The weights are products of the property
//! polynomials, so each invariant is exact: L Σᵢ wᵢ/(i + k + 1).

#![warn(missing_docs)]

/// A section property that weights an integral along the shaft.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShaftWeight {
    /// ρA (kg/m).
    MassPerLength,
    /// ρI (kg·m): the sections' rotary inertia per length about a transverse axis.
    RotaryInertiaPerLength,
    /// EA (N).
    AxialStiffness,
    /// EI (N·m²).
    BendingStiffness,
    /// GJ = 2GI (N·m²).
    TorsionalStiffness,
}

impl ShaftWeight {
    /// Every weight.
    pub const ALL: [ShaftWeight; 5] = [
        ShaftWeight::MassPerLength,
        ShaftWeight::RotaryInertiaPerLength,
        ShaftWeight::AxialStiffness,
        ShaftWeight::BendingStiffness,
        ShaftWeight::TorsionalStiffness,
    ];

    /// The variant's name, as generated code spells it (`ShaftWeight::MassPerLength`).
    pub fn name(self) -> &'static str {
        match self {
            ShaftWeight::MassPerLength => "MassPerLength",
            ShaftWeight::RotaryInertiaPerLength => "RotaryInertiaPerLength",
            ShaftWeight::AxialStiffness => "AxialStiffness",
            ShaftWeight::BendingStiffness => "BendingStiffness",
            ShaftWeight::TorsionalStiffness => "TorsionalStiffness",
        }
    }

    /// The weight w(ξ) of a shaft, coefficients in ascending powers of ξ.
    pub fn polynomial(self, shaft: &ShaftProperties) -> Vec<f64> {
        let scaled = |p: &[f64], k: f64| p.iter().map(|c| c * k).collect();
        match self {
            ShaftWeight::MassPerLength => scaled(shaft.area, shaft.density),
            ShaftWeight::RotaryInertiaPerLength => scaled(shaft.second_moment, shaft.density),
            ShaftWeight::AxialStiffness => product(shaft.youngs_modulus, shaft.area),
            ShaftWeight::BendingStiffness => product(shaft.youngs_modulus, shaft.second_moment),
            ShaftWeight::TorsionalStiffness => {
                scaled(&product(shaft.shear_modulus, shaft.second_moment), 2.0)
            }
        }
    }
}

/// The product of two polynomials (ascending coefficients).
fn product(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut c = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            c[i + j] += x * y;
        }
    }
    c
}

/// One run-time input of a parametric simulator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Invariant {
    /// ∫₀ᴸ w(x/L) (x/L)ᵏ dx for the weight w and power k.
    Moment(ShaftWeight, usize),
    /// The stiffness-proportional damping coefficient (s).
    Damping,
    /// The length L (m): the deformed sections' positions along the shaft.
    Length,
    /// 1/L (1/m): the slopes and curvatures, d/dx = (1/L) d/dξ. An input of its own so that
    /// the emitted code multiplies instead of dividing.
    InverseLength,
}

/// A shaft's data as the integrals need them: polynomial coefficients in ascending powers of
/// ξ = x/L, SI units.
#[derive(Debug, Clone, Copy)]
pub struct ShaftProperties<'a> {
    /// Length L (m).
    pub length: f64,
    /// Density ρ (kg/m³).
    pub density: f64,
    /// A(ξ) (m²).
    pub area: &'a [f64],
    /// E(ξ) (Pa).
    pub youngs_modulus: &'a [f64],
    /// G(ξ) (Pa).
    pub shear_modulus: &'a [f64],
    /// I(ξ) (m⁴).
    pub second_moment: &'a [f64],
    /// Stiffness-proportional damping coefficient (s).
    pub damping: f64,
}

impl ShaftProperties<'_> {
    /// ∫₀ᴸ w(x/L) (x/L)ᵏ dx = L Σᵢ wᵢ/(i + k + 1) for the weight polynomial w.
    pub fn moment(&self, weight: ShaftWeight, k: usize) -> f64 {
        let w = weight.polynomial(self);
        self.length * w.iter().enumerate().map(|(i, c)| c / (i + k + 1) as f64).sum::<f64>()
    }

    /// The value of one invariant.
    pub fn invariant(&self, invariant: Invariant) -> f64 {
        match invariant {
            Invariant::Moment(weight, k) => self.moment(weight, k),
            Invariant::Damping => self.damping,
            Invariant::Length => self.length,
            Invariant::InverseLength => 1.0 / self.length,
        }
    }
}

/// One run-time figure of the clubhead in a parametric simulator, in the tip section's frame
/// (e1 along the shaft, e2 toward the toe, e3 behind the face).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeadInput {
    /// Mass (kg).
    Mass,
    /// The centre of mass's offset from the tip centroid along e1, e2 or e3 (m).
    Com(usize),
    /// Principal inertia about the centre of mass along e1, e2 or e3 (kg·m²).
    Inertia(usize),
    /// The face centre's depth in front of the centre of mass, along −e3 (m).
    FaceCentreDepth,
    /// cos λ of the static loft λ: the face normal at address is (cos λ, 0, sin λ) in N.
    LoftCos,
    /// sin λ.
    LoftSin,
}

/// The clubhead as a parametric simulator takes it: SI units, the loft in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadProperties {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass from the tip centroid along e1, e2, e3 (m).
    pub com: [f64; 3],
    /// Principal inertia along e1, e2, e3 (kg·m²).
    pub principal_inertia: [f64; 3],
    /// Face centre depth in front of the centre of mass along −e3 (m).
    pub face_centre_depth: f64,
    /// Static loft λ (rad).
    pub static_loft: f64,
}

impl HeadProperties {
    /// The value of one input.
    pub fn input(&self, input: HeadInput) -> f64 {
        match input {
            HeadInput::Mass => self.mass,
            HeadInput::Com(k) => self.com[k],
            HeadInput::Inertia(k) => self.principal_inertia[k],
            HeadInput::FaceCentreDepth => self.face_centre_depth,
            HeadInput::LoftCos => self.static_loft.cos(),
            HeadInput::LoftSin => self.static_loft.sin(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Generated code names a weight by [`ShaftWeight::name`]: it must be the variant's own.
    #[test]
    fn names_are_the_variants() {
        for w in ShaftWeight::ALL {
            assert_eq!(w.name(), format!("{w:?}"));
        }
    }

    /// A uniform shaft: ∫₀ᴸ c ξᵏ dx = c L/(k + 1) for each weight's constant c.
    #[test]
    fn a_uniform_shaft_has_closed_form_invariants() {
        let (length, density, area, e, g, i) = (1.2, 1500.0, 2e-4, 1e11, 4e10, 3e-9);
        let shaft = ShaftProperties {
            length,
            density,
            area: &[area],
            youngs_modulus: &[e],
            shear_modulus: &[g],
            second_moment: &[i],
            damping: 1e-3,
        };
        let constants = [density * area, density * i, e * area, e * i, 2.0 * g * i];
        for (w, c) in ShaftWeight::ALL.into_iter().zip(constants) {
            for k in 0..6 {
                let exact = c * length / (k + 1) as f64;
                let value = shaft.invariant(Invariant::Moment(w, k));
                // One product, one division and one scaling in another order: a few ulps.
                assert!((value - exact).abs() <= 4.0 * f64::EPSILON * exact, "{w:?} {k}");
            }
        }
        assert_eq!(shaft.invariant(Invariant::Damping), 1e-3);
    }

    /// A linear area: ∫₀¹ (a + b ξ) ξᵏ dξ = a/(k + 1) + b/(k + 2), times ρ L.
    #[test]
    fn products_integrate_exactly() {
        let (a, b) = (3.0, -1.0);
        let shaft = ShaftProperties {
            length: 2.0,
            density: 1.0,
            area: &[a, b],
            youngs_modulus: &[1.0, 1.0],
            shear_modulus: &[1.0],
            second_moment: &[1.0],
            damping: 0.0,
        };
        let m1 = shaft.moment(ShaftWeight::MassPerLength, 1);
        assert!((m1 - 2.0 * (a / 2.0 + b / 3.0)).abs() < 1e-15);
        // EA = (1 + ξ)(3 − ξ) = 3 + 2ξ − ξ²: ∫₀¹ = 3 + 1 − 1/3.
        let ea = shaft.moment(ShaftWeight::AxialStiffness, 0);
        assert!((ea - 2.0 * (3.0 + 1.0 - 1.0 / 3.0)).abs() < 1e-15);
    }
}
