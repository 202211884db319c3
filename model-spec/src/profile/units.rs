//! The units a bend rig reports in, as factors to SI. Every factor is exact by definition:
//! NIST Special Publication 811 (2008), appendix B: the inch is 0.0254 m and the pound
//! 0.45359237 kg (international yard and pound agreement, 1959), standard gravity
//! gₙ = 9.80665 m/s² (3rd CGPM, 1901), so 1 lbf = 0.45359237 kg × gₙ = 4.4482216152605 N and
//! 1 kgf = 9.80665 N.

/// One inch (m).
const INCH: f64 = 0.0254;
/// One pound-force (N).
const POUND_FORCE: f64 = 4.4482216152605;
/// One kilogram-force (N).
const KILOGRAM_FORCE: f64 = 9.80665;

/// What a column measures, which decides the units it may be given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Dimension {
    /// Stations and diameters.
    Length,
    /// EI and GJ.
    Stiffness,
    /// Mass per length.
    LinearDensity,
    /// Density.
    Density,
    /// Area: SI only, as the shaft files write it.
    Area,
    /// Moduli: SI only.
    Modulus,
    /// Second moment of area: SI only.
    SecondMoment,
}

impl Dimension {
    /// The factor to SI of `unit` (the header's unit with separators removed, lower case), or
    /// `None` for a unit this dimension is not given in.
    pub(super) fn factor(self, unit: &str) -> Option<f64> {
        let factor = match (self, unit) {
            (Dimension::Length, "m") => 1.0,
            (Dimension::Length, "mm") => 1e-3,
            (Dimension::Length, "in") => INCH,
            (Dimension::Stiffness, "nm2") => 1.0,
            (Dimension::Stiffness, "lbfin2") => POUND_FORCE * INCH * INCH,
            (Dimension::Stiffness, "kgfmm2") => KILOGRAM_FORCE * 1e-6,
            (Dimension::LinearDensity, "kgm") => 1.0,
            (Dimension::Density, "kgm3") => 1.0,
            (Dimension::Area, "m2") => 1.0,
            (Dimension::Modulus, "pa") => 1.0,
            (Dimension::SecondMoment, "m4") => 1.0,
            _ => return None,
        };
        Some(factor)
    }

    /// The units accepted, as a header spells them, for the error that names an unknown one.
    pub(super) fn units(self) -> &'static str {
        match self {
            Dimension::Length => "m, mm or in",
            Dimension::Stiffness => "N·m² (Nm2), lbf·in² (lbf_in2) or kgf·mm² (kgf_mm2)",
            Dimension::LinearDensity => "kg/m (kg_m)",
            Dimension::Density => "kg/m³ (kg_m3)",
            Dimension::Area => "m² (m2)",
            Dimension::Modulus => "Pa (pa)",
            Dimension::SecondMoment => "m⁴ (m4)",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Dimension;

    /// The measurement notes quote 1 lbf·in² = 2.87e-3 N·m² (three digits).
    #[test]
    fn a_pound_force_square_inch_is_as_quoted() {
        let f = Dimension::Stiffness.factor("lbfin2").unwrap();
        assert!((f - 2.87e-3).abs() < 5e-6, "{f}");
        assert_eq!(Dimension::Length.factor("in"), Some(0.0254));
        assert_eq!(Dimension::Stiffness.factor("psi"), None);
    }
}
