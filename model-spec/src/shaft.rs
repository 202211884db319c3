//! Shaft files: the section properties of a shaft as 6th-order polynomials in ξ = x/L.

use crate::Polynomial;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use shaft_invariants::ShaftProperties;
use std::collections::BTreeMap;

/// A shaft file as written.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShaftFile {
    /// Shaft name (`blue`, …).
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub note: String,
    /// Where the data come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// Length below the hands, grip point to tip (m).
    pub length_m: f64,
    /// Material density ρ (kg/m³).
    pub density_kg_m3: f64,
    /// Reminder of the polynomial variable.
    #[serde(default)]
    pub polynomial_variable: String,
    /// Section properties.
    pub properties: ShaftPropertySet,
    /// Figures derived from the polynomials, for the reader (not used).
    #[serde(
        default,
        skip_serializing_if = "BTreeMap::is_empty",
        deserialize_with = "crate::unique::numbers_by_name"
    )]
    pub derived_from_polynomials: BTreeMap<String, f64>,
    /// Optional stiffness-proportional structural damping coefficient (s).
    #[serde(default)]
    pub damping_s: f64,
}

/// The four section properties.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShaftPropertySet {
    /// Cross-section area A (m²).
    pub area_m2: ShaftProperty,
    /// Young's modulus E (Pa).
    pub youngs_modulus_pa: ShaftProperty,
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: ShaftProperty,
    /// Second moment of area I about a transverse axis (m⁴); the polar moment is 2I.
    pub second_moment_m4: ShaftProperty,
}

/// One property polynomial.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShaftProperty {
    /// Coefficients of ascending powers of ξ.
    pub coefficients_xi_ascending: Vec<f64>,
    /// Largest relative error of the fit against the design profile (informative).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_rel_fit_error: Option<f64>,
}

/// A validated shaft.
#[derive(Debug, Clone, PartialEq)]
pub struct Shaft {
    /// Name.
    pub name: String,
    /// Length L (m).
    pub length: f64,
    /// Density ρ (kg/m³).
    pub density: f64,
    /// A(ξ) (m²).
    pub area: Polynomial,
    /// E(ξ) (Pa).
    pub youngs_modulus: Polynomial,
    /// G(ξ) (Pa).
    pub shear_modulus: Polynomial,
    /// I(ξ) (m⁴).
    pub second_moment: Polynomial,
    /// Stiffness-proportional damping coefficient (s).
    pub damping: f64,
}

impl Shaft {
    /// The shaft's data as the shaft invariants take them: what the generator folds into a
    /// simulator's constants and what a parametric simulator takes at run time.
    pub fn properties(&self) -> ShaftProperties<'_> {
        ShaftProperties {
            length: self.length,
            density: self.density,
            area: &self.area.coefficients,
            youngs_modulus: &self.youngs_modulus.coefficients,
            shear_modulus: &self.shear_modulus.coefficients,
            second_moment: &self.second_moment.coefficients,
            damping: self.damping,
        }
    }
}
